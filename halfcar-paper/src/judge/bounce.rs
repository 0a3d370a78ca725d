//! Claims on the bounce: it rises with speed; it falls with more axles; the dampers explain why.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use serde_json::{Map, Value, json};

use super::claim::Claim;
use super::numbers::{at_speeds, series, table};
use super::words::{layouts, list, ranges, step_of};
use crate::compute::cases::{CaseRun, CaseRuns};
use crate::compute::damping::DampingPoint;
use crate::compute::resolution::Resolution;
use crate::compute::sweep::SweepSeries;

pub(crate) fn rises_with_speed(
    cases: &CaseRuns,
    sweep: &[SweepSeries; 3],
    limit: &[SweepSeries; 3],
    r: &Resolution,
) -> Claim {
    let bounce = |c: &CaseRun| c.metrics.max_bounce;
    let (mut pass, mut fail, mut failures) = (Vec::new(), Vec::new(), Vec::new());
    let mut numbers = Map::new();
    numbers.insert("max_bounce".into(), table(cases, bounce));
    let mut sweep_notes = Map::new();
    let mut falls_text = Vec::new();
    for v in PaperLayout::ALL {
        let [b10, b40, b60] = at_speeds(cases, v, bounce);
        if r.bounce_exceeds(b40, b10) && r.bounce_exceeds(b60, b40) {
            pass.push(v);
        } else {
            fail.push(v);
            failures.push(format!(
                "{v}: {b10:.5} m at 10, {b40:.5} m at 40, {b60:.5} m at 60 km/h"
            ));
        }
        let s = series(sweep, v);
        let falls: Vec<f64> = s
            .points
            .windows(2)
            .filter(|w| r.bounce_exceeds(w[0].max_bounce, w[1].max_bounce))
            .map(|w| w[1].speed_kmh())
            .collect();
        if !falls.is_empty() {
            falls_text.push(format!("{v} at {}", ranges(&falls, step_of(s))));
        }
        let far = series(limit, v).points.last();
        sweep_notes.insert(
            v.to_string(),
            json!({
                "speeds_where_the_peak_falls": falls,
                "far_speed_kmh": far.map(|p| p.speed_kmh()),
                "far_speed_max_bounce": far.map(|p| p.max_bounce),
            }),
        );
    }
    numbers.insert("sweep".into(), Value::Object(sweep_notes));
    let holds = fail.is_empty();
    let verdict = if holds {
        "Yes: for each of the 4x4, 6x6 and 8x8 the bounce peak rises from 10 to 40 to 60 km/h."
            .to_string()
    } else {
        format!(
            "No for {} ({}); it holds for {}.",
            layouts(&fail),
            list(&failures),
            layouts(&pass)
        )
    };
    let sweep_text = if falls_text.is_empty() {
        "Over the sweep the peak bounce never falls with speed.".to_string()
    } else {
        format!(
            "Over the sweep the peak bounce is not monotonic: it falls with speed for the {}.",
            falls_text.join("; ")
        )
    };
    Claim {
        id: "bounce-rises-with-speed",
        claim: "Increasing the vehicle velocity, the bounce maximum values are also increased \
                (10 < 40 < 60 km/h, for each configuration).",
        source: "Section 3, on Figures 1-6; Section 4",
        holds,
        finding: format!(
            "{verdict} {sweep_text} In the model the speed enters only through the delays τ_i \
             between the wheels (every wheel gets the same 0.1 m step at any speed): the bounce \
             grows as the wheels' inputs come closer together and approach the all-at-once \
             step, not because more energy is put in per wheel."
        ),
        numbers: Value::Object(numbers),
    }
}

pub(crate) fn more_axles_less_bounce(cases: &CaseRuns, r: &Resolution) -> Claim {
    let mut failures = Vec::new();
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let b = PaperLayout::ALL.map(|v| cases.get(v, speed).metrics.max_bounce);
        if !(r.bounce_exceeds(b[0], b[1]) && r.bounce_exceeds(b[1], b[2])) {
            failures.push(format!(
                "{s} km/h: 4x4 {:.4}, 6x6 {:.4}, 8x8 {:.4} m",
                b[0], b[1], b[2]
            ));
        }
    }
    let holds = failures.is_empty();
    Claim {
        id: "more-axles-less-bounce",
        claim: "Increasing the number of axles, the bounce is reduced (4x4 > 6x6 > 8x8 at each \
                velocity).",
        source: "Section 3, on Figures 1, 3 and 5; Section 4",
        holds,
        finding: if holds {
            "Yes: at 10, 40 and 60 km/h the bounce peak falls from the 4x4 to the 6x6 to the 8x8."
                .into()
        } else {
            format!("No: {}.", list(&failures))
        },
        numbers: json!({ "max_bounce": table(cases, |c| c.metrics.max_bounce) }),
    }
}

pub(crate) fn dampers_explain_less_bounce(
    cases: &CaseRuns,
    damping: &[DampingPoint],
    r: &Resolution,
) -> Claim {
    let (mut kept, mut lost) = (Vec::new(), Vec::new());
    let mut rows = Vec::new();
    for d in damping {
        let b4 = cases
            .get(PaperLayout::FourByFour, d.speed)
            .metrics
            .max_bounce;
        let b8 = cases
            .get(PaperLayout::EightByEight, d.speed)
            .metrics
            .max_bounce;
        // The explanation holds where the 8x8's advantage goes with its extra damping.
        if r.bounce_exceeds(b4, d.max_bounce_8x8_with_4x4_total) {
            kept.push(format!(
                "{} km/h: 4x4 {b4:.5} m, 8x8 with the 4x4's total damping {:.5} m",
                d.speed.kmh(),
                d.max_bounce_8x8_with_4x4_total
            ));
        } else {
            lost.push(format!("{}", d.speed.kmh()));
        }
        rows.push(json!({
            "speed_kmh": d.speed.kmh(),
            "max_bounce_4x4": b4,
            "max_bounce_8x8": b8,
            "cb_per_axle_8x8_with_4x4_total": d.cb_8x8,
            "max_bounce_8x8_with_4x4_total": d.max_bounce_8x8_with_4x4_total,
            "cb_per_axle_4x4_with_8x8_total": d.cb_4x4,
            "max_bounce_4x4_with_8x8_total": d.max_bounce_4x4_with_8x8_total,
        }));
    }
    let holds = kept.is_empty();
    Claim {
        id: "dampers-explain-less-bounce",
        claim: "The bounce is reduced with more axles because of the dampers: each wheel has one, \
                so configurations with more dampers dissipate more energy.",
        source: "Section 3, on Figures 1, 3 and 5",
        holds,
        finding: if holds {
            "Yes, as far as this check goes: given only the 4x4's total damping (C_b halved on \
             each of its four axles), the 8x8 bounces at least as much as the 4x4 at 10, 40 and \
             60 km/h, so its lower bounce goes with its extra dampers, not with its extra springs."
                .into()
        } else {
            format!(
                "Not at every speed: with no more total damping than the 4x4 (C_b halved on each \
                 of its four axles), the 8x8 still bounces less ({}), so there the extra springs \
                 and the spread of the axles, not the dampers, make the difference.{}",
                list(&kept),
                if lost.is_empty() {
                    String::new()
                } else {
                    format!(
                        " At {} km/h the re-damped 8x8 bounces at least as much as the 4x4: \
                         there the dampers do explain it.",
                        lost.join(" and ")
                    )
                }
            )
        },
        numbers: json!({ "by_speed": rows }),
    }
}
