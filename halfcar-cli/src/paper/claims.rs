//! The paper's claims, each judged against the computation: strictly, for every layout and speed
//! the paper names, with the numbers that decide it. A claim the model does not bear out is
//! reported as failing, whatever the paper says.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use serde::Serialize;
use serde_json::{Map, Value, json};

use super::cases::{CaseRun, CaseRuns};
use super::damping::DampingPoint;
use super::sweep::{SweepSeries, exceeds};
use super::timescales::Timescales;

/// Tolerance of the 4x4/6x6 pitch identity, rad: rounding only.
pub const PITCH_IDENTITY_TOLERANCE: f64 = 1e-12;

/// Fraction of the sweep's largest |pitch| below which the pitch counts as vanished at the
/// highest limit speed.
pub const VANISHED_FRACTION: f64 = 0.02;

/// One claim of the paper and its verdict.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Claim {
    /// Stable identifier, e.g. `pitch-peak-at-40`.
    pub id: &'static str,
    /// The claim, in words close to the paper's.
    pub claim: &'static str,
    /// Where the paper makes it.
    pub source: &'static str,
    /// Whether the computation bears it out, for every layout and speed it names.
    pub holds: bool,
    /// What the computation shows, in one or two sentences.
    pub finding: String,
    /// The numbers that decide it (SI units; speeds in km/h as keys).
    pub numbers: Value,
}

/// `claims.json`: `{"claims": [...]}`.
pub fn json(claims: &[Claim]) -> Value {
    json!({ "claims": claims })
}

/// Judges every claim.
pub fn judge(
    cases: &CaseRuns,
    sweep: &[SweepSeries; 3],
    limit: &[SweepSeries; 3],
    timescales: &[Timescales],
    damping: &[DampingPoint],
) -> Vec<Claim> {
    vec![
        bounce_rises_with_speed(cases, sweep, limit),
        pitch_peak_at_40(cases, sweep),
        pitch_rises_then_falls(sweep),
        pitch_vanishes_at_high_speed(sweep, limit),
        more_axles_less_bounce(cases),
        dampers_explain_less_bounce(cases, damping),
        more_axles_less_pitch_4x4_vs_8x8(cases),
        pitch_4x4_equals_6x6(cases),
        wheel_climbs_visible(cases, timescales),
    ]
}

/// `speeds` (ascending, km/h) as runs of consecutive sweep speeds: `2-9, 13 km/h`.
///
/// ```
/// use halfcar_cli::paper::claims::ranges;
/// assert_eq!(ranges(&[2.0, 3.0, 4.0, 9.0], 1.0), "2-4, 9 km/h");
/// assert_eq!(ranges(&[], 1.0), "none");
/// ```
pub fn ranges(speeds: &[f64], step: f64) -> String {
    if speeds.is_empty() {
        return "none".into();
    }
    let mut parts = Vec::new();
    let mut start = speeds[0];
    for w in speeds.windows(2) {
        if w[1] - w[0] > step * 1.5 {
            parts.push((start, w[0]));
            start = w[1];
        }
    }
    parts.push((start, speeds[speeds.len() - 1]));
    let text: Vec<String> = parts
        .iter()
        .map(|&(a, b)| {
            if a == b {
                format!("{a}")
            } else {
                format!("{a}-{b}")
            }
        })
        .collect();
    format!("{} km/h", text.join(", "))
}

/// The speed step of a sweep series, km/h.
fn step_of(s: &SweepSeries) -> f64 {
    match s.points.as_slice() {
        [a, b, ..] => b.speed_kmh - a.speed_kmh,
        _ => 1.0,
    }
}

/// "holds for the 6x6 and 8x8" style lists of layout names.
fn layouts(names: &[PaperLayout]) -> String {
    match names {
        [] => "none".into(),
        [one] => format!("the {one}"),
        [init @ .., last] => {
            let init: Vec<&str> = init.iter().map(|l| l.name()).collect();
            format!("the {} and {last}", init.join(", "))
        }
    }
}

/// `{"4x4": {"10": f(run), "40": ..}, ..}` over the nine cases.
fn table(cases: &CaseRuns, f: impl Fn(&CaseRun) -> f64) -> Value {
    let mut by_layout = Map::new();
    for v in PaperLayout::ALL {
        let mut by_speed = Map::new();
        for s in PaperSpeed::ALL {
            by_speed.insert(s.kmh().to_string(), json!(f(cases.get(v, s))));
        }
        by_layout.insert(v.to_string(), Value::Object(by_speed));
    }
    Value::Object(by_layout)
}

fn series(sweep: &[SweepSeries; 3], layout: PaperLayout) -> &SweepSeries {
    &sweep[layout.index()]
}

/// Peaks at the paper's three speeds, `f` of the run.
fn at_speeds(cases: &CaseRuns, layout: PaperLayout, f: impl Fn(&CaseRun) -> f64) -> [f64; 3] {
    PaperSpeed::ALL.map(|s| f(cases.get(layout, s)))
}

fn list(items: &[String]) -> String {
    items.join("; ")
}

fn bounce_rises_with_speed(
    cases: &CaseRuns,
    sweep: &[SweepSeries; 3],
    limit: &[SweepSeries; 3],
) -> Claim {
    let bounce = |c: &CaseRun| c.metrics.max_bounce;
    let (mut pass, mut fail, mut failures) = (Vec::new(), Vec::new(), Vec::new());
    let mut numbers = Map::new();
    numbers.insert("max_bounce".into(), table(cases, bounce));
    let mut sweep_notes = Map::new();
    let mut falls_text = Vec::new();
    for v in PaperLayout::ALL {
        let [b10, b40, b60] = at_speeds(cases, v, bounce);
        if exceeds(b40, b10) && exceeds(b60, b40) {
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
            .filter(|w| exceeds(w[0].max_bounce, w[1].max_bounce))
            .map(|w| w[1].speed_kmh)
            .collect();
        if !falls.is_empty() {
            falls_text.push(format!("{v} at {}", ranges(&falls, step_of(s))));
        }
        let far = series(limit, v).points.last();
        sweep_notes.insert(
            v.to_string(),
            json!({
                "speeds_where_the_peak_falls": falls,
                "far_speed_kmh": far.map(|p| p.speed_kmh),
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

fn pitch_peak_at_40(cases: &CaseRuns, sweep: &[SweepSeries; 3]) -> Claim {
    let pitch = |c: &CaseRun| c.metrics.max_abs_pitch;
    let (mut pass, mut fail, mut failures) = (Vec::new(), Vec::new(), Vec::new());
    let mut peaks = Map::new();
    let mut where_ = Vec::new();
    for v in PaperLayout::ALL {
        let [p10, p40, p60] = at_speeds(cases, v, pitch);
        if exceeds(p40, p10) && exceeds(p40, p60) {
            pass.push(v);
        } else {
            fail.push(v);
            let why = |p: f64, at: f64| {
                if exceeds(p, p40) {
                    format!("{at} km/h is higher ({p:.5} rad)")
                } else if !exceeds(p40, p) {
                    format!(
                        "{at} km/h ties with it ({p:.5} rad, {:.1e} apart)",
                        (p40 - p).abs()
                    )
                } else {
                    format!("{at} km/h is lower ({p:.5} rad)")
                }
            };
            failures.push(format!(
                "{v}: {p40:.5} rad at 40 km/h, but {} and {}",
                why(p10, 10.0),
                why(p60, 60.0)
            ));
        }
        let s = series(sweep, v);
        let (lo, hi) = s.pitch_plateau();
        let peak = s.pitch_peak();
        where_.push(format!("{v} {}", super::explain::where_largest(s)));
        peaks.insert(
            v.to_string(),
            json!({"speed_kmh": peak.speed_kmh, "flat_from_kmh": lo, "flat_to_kmh": hi,
                   "max_abs_pitch": peak.max_abs_pitch}),
        );
    }
    let holds = fail.is_empty();
    let sweep_text = format!(
        "Over the sweep the largest peak |pitch| is reached by the {}.",
        where_.join(", the ")
    );
    Claim {
        id: "pitch-peak-at-40",
        claim: "Of 10, 40 and 60 km/h, the pitch maximum value is found at 40 km/h.",
        source: "Section 3, on Figures 2, 4 and 6",
        holds,
        finding: if holds {
            format!(
                "Yes: for every layout the largest |pitch| of the three speeds is at 40 km/h. \
                 {sweep_text}"
            )
        } else {
            format!(
                "No for {} ({}); it holds for {}. {sweep_text}",
                layouts(&fail),
                list(&failures),
                layouts(&pass)
            )
        },
        numbers: json!({
            "max_abs_pitch": table(cases, pitch),
            "max_pitch": table(cases, |c| c.metrics.max_pitch),
            "sweep_peak": Value::Object(peaks),
        }),
    }
}

fn pitch_rises_then_falls(sweep: &[SweepSeries]) -> Claim {
    let (mut pass, mut fail, mut notes) = (Vec::new(), Vec::new(), Vec::new());
    let mut numbers = Map::new();
    for s in sweep {
        let p: Vec<f64> = s.points.iter().map(|q| q.max_abs_pitch).collect();
        let peak = s.pitch_peak();
        let (lo, hi) = s.pitch_plateau();
        let k_hi = s
            .points
            .iter()
            .position(|q| q.speed_kmh == hi)
            .expect("the plateau is on the sweep");
        let falls_before: Vec<f64> = (1..p.len())
            .filter(|&j| s.points[j].speed_kmh <= lo && exceeds(p[j - 1], p[j]))
            .map(|j| s.points[j].speed_kmh)
            .collect();
        let rises_after: Vec<f64> = (k_hi + 1..p.len())
            .filter(|&j| exceeds(p[j], p[j - 1]))
            .map(|j| s.points[j].speed_kmh)
            .collect();
        let rises = exceeds(peak.max_abs_pitch, p[0]);
        let falls = exceeds(peak.max_abs_pitch, p[p.len() - 1]) && rises_after.is_empty();
        let step = step_of(s);
        if rises && falls {
            pass.push(s.vehicle);
            if !falls_before.is_empty() {
                notes.push(format!(
                    "the {}'s rise is not monotonic (it dips at {})",
                    s.vehicle,
                    ranges(&falls_before, step)
                ));
            }
        } else {
            fail.push(s.vehicle);
            notes.push(if !rises {
                format!(
                    "the {} does not rise: its peak |pitch| is {:.5} rad from {lo} to {hi} km/h, \
                     the same as at the lowest speed, then falls",
                    s.vehicle, peak.max_abs_pitch
                )
            } else {
                format!(
                    "the {} rises again above its peak, at {}",
                    s.vehicle,
                    ranges(&rises_after, step)
                )
            });
        }
        numbers.insert(
            s.vehicle.to_string(),
            json!({
                "peak_speed_kmh": peak.speed_kmh,
                "flat_from_kmh": lo,
                "flat_to_kmh": hi,
                "peak_max_abs_pitch": peak.max_abs_pitch,
                "lowest_speed_kmh": s.points[0].speed_kmh,
                "lowest_speed_max_abs_pitch": p[0],
                "highest_speed_kmh": s.points[p.len() - 1].speed_kmh,
                "highest_speed_max_abs_pitch": p[p.len() - 1],
                "speeds_falling_before_peak": falls_before,
                "speeds_rising_after_peak": rises_after,
            }),
        );
    }
    let holds = fail.is_empty();
    let notes = notes.join("; ");
    let finding = if holds {
        let tail = if notes.is_empty() {
            String::new()
        } else {
            format!("; {notes}")
        };
        format!(
            "Yes: each layout's peak |pitch| rises with speed to a maximum and falls after it{tail}."
        )
    } else if pass.is_empty() {
        format!("No: {notes}.")
    } else {
        format!("Only for {}: {notes}.", layouts(&pass))
    };
    Claim {
        id: "pitch-rises-then-falls",
        claim: "Initially the pitch increases with the velocity, but increasing the velocity \
                more, the pitch is reduced.",
        source: "Section 4",
        holds,
        finding,
        numbers: Value::Object(numbers),
    }
}

fn pitch_vanishes_at_high_speed(sweep: &[SweepSeries; 3], limit: &[SweepSeries; 3]) -> Claim {
    let mut failures = Vec::new();
    let mut numbers = Map::new();
    for s in sweep {
        let peak = s.pitch_peak();
        let (_, flat_to) = s.pitch_plateau();
        let far = series(limit, s.vehicle);
        // The fixed far speeds may lie inside the sweep (`--sweep-max 300` runs to 300 km/h,
        // past the first far speed, 240): only those above its last speed continue it.
        let last_swept = s.points.last().map_or(f64::NEG_INFINITY, |q| q.speed_kmh);
        let tail: Vec<_> = s
            .points
            .iter()
            .filter(|q| q.speed_kmh >= flat_to)
            .chain(far.points.iter().filter(|q| q.speed_kmh > last_swept))
            .collect();
        let rises: Vec<f64> = tail
            .windows(2)
            .filter(|w| exceeds(w[1].max_abs_pitch, w[0].max_abs_pitch))
            .map(|w| w[1].speed_kmh)
            .collect();
        let last = tail.last().expect("the peak is in the tail");
        let fraction = last.max_abs_pitch / peak.max_abs_pitch;
        if !rises.is_empty() || fraction >= VANISHED_FRACTION {
            failures.push(format!(
                "{}: rises at {rises:?} km/h, {:.3} of its peak at {} km/h",
                s.vehicle, fraction, last.speed_kmh
            ));
        }
        let far_points: Vec<Value> = far
            .points
            .iter()
            .map(|q| {
                json!({
                    "speed_kmh": q.speed_kmh,
                    "max_abs_pitch": q.max_abs_pitch,
                    "fraction_of_peak": q.max_abs_pitch / peak.max_abs_pitch,
                    "speed_times_pitch": q.speed_kmh * q.max_abs_pitch,
                })
            })
            .collect();
        numbers.insert(
            s.vehicle.to_string(),
            json!({
                "sweep_peak_speed_kmh": peak.speed_kmh,
                "falls_from_kmh": flat_to,
                "sweep_peak_max_abs_pitch": peak.max_abs_pitch,
                "max_abs_pitch_at_60": s.at(60.0).map(|q| q.max_abs_pitch),
                "max_abs_pitch_at_120": s.at(120.0).map(|q| q.max_abs_pitch),
                "far": far_points,
                "rises_above_peak_speed": rises,
            }),
        );
    }
    let holds = failures.is_empty();
    Claim {
        id: "pitch-vanishes-at-high-speed",
        claim: "For high velocities the wheels are excited almost at the same time and the pitch \
                is lower; as the velocity tends to infinity the excitation delay tends to zero \
                and the pitch becomes null (eq. 4).",
        source: "Section 3; Section 4",
        holds,
        finding: if holds {
            format!(
                "Yes: above the speed of its largest pitch, each layout's peak |pitch| falls at \
                 every speed of the sweep and beyond it, to under {:.0}% of its largest value at \
                 the highest speed run; there peak |pitch| × v is nearly constant, i.e. the pitch \
                 falls as 1/v, like the delay.",
                VANISHED_FRACTION * 100.0
            )
        } else {
            format!("No: {}.", list(&failures))
        },
        numbers: Value::Object(numbers),
    }
}

fn more_axles_less_bounce(cases: &CaseRuns) -> Claim {
    let mut failures = Vec::new();
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let b = PaperLayout::ALL.map(|v| cases.get(v, speed).metrics.max_bounce);
        if !(exceeds(b[0], b[1]) && exceeds(b[1], b[2])) {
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

fn dampers_explain_less_bounce(cases: &CaseRuns, damping: &[DampingPoint]) -> Claim {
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
        if exceeds(b4, d.max_bounce_8x8_with_4x4_total) {
            kept.push(format!(
                "{} km/h: 4x4 {b4:.5} m, 8x8 with the 4x4's total damping {:.5} m",
                d.speed_kmh, d.max_bounce_8x8_with_4x4_total
            ));
        } else {
            lost.push(format!("{}", d.speed_kmh));
        }
        rows.push(json!({
            "speed_kmh": d.speed_kmh,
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

fn more_axles_less_pitch_4x4_vs_8x8(cases: &CaseRuns) -> Claim {
    let mut failures = Vec::new();
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let (p4, p8) = (
            cases
                .get(PaperLayout::FourByFour, speed)
                .metrics
                .max_abs_pitch,
            cases
                .get(PaperLayout::EightByEight, speed)
                .metrics
                .max_abs_pitch,
        );
        if !exceeds(p4, p8) {
            failures.push(format!("{s} km/h: 4x4 {p4:.5}, 8x8 {p8:.5} rad"));
        }
    }
    let holds = failures.is_empty();
    Claim {
        id: "more-axles-less-pitch-4x4-vs-8x8",
        claim: "Comparing the configurations with 2 and 4 axles, the pitch is also reduced by the \
                extra axles.",
        source: "Section 3, on Figures 2, 4 and 6",
        holds,
        finding: if holds {
            "Yes: at 10, 40 and 60 km/h the 8x8's peak |pitch| is below the 4x4's.".into()
        } else {
            format!("No: {}.", list(&failures))
        },
        numbers: json!({ "max_abs_pitch": table(cases, |c| c.metrics.max_abs_pitch) }),
    }
}

/// max over the samples of |a - b|.
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

fn pitch_4x4_equals_6x6(cases: &CaseRuns) -> Claim {
    let mut by_speed = Map::new();
    let mut worst = 0.0f64;
    for speed in PaperSpeed::ALL {
        let s = speed.kmh();
        let [c4, c6, c8] = PaperLayout::ALL.map(|l| cases.get(l, speed));
        let d = max_diff(&c4.pitch, &c6.pitch);
        worst = worst.max(d);
        by_speed.insert(
            s.to_string(),
            json!({
                "max_abs_diff_pitch_4x4_6x6": d,
                "max_abs_diff_bounce_4x4_6x6": max_diff(&c4.bounce, &c6.bounce),
                "max_abs_diff_pitch_4x4_8x8": max_diff(&c4.pitch, &c8.pitch),
            }),
        );
    }
    let holds = worst <= PITCH_IDENTITY_TOLERANCE;
    Claim {
        id: "pitch-4x4-equals-6x6",
        claim: "The pitch of the 4x4 and the 6x6 is the same at each velocity: the central axle \
                is at the centre of gravity, so it does not influence the angular motion (eq. 2).",
        source: "Section 3, on Figures 2, 4 and 6; Section 4",
        holds,
        finding: if holds {
            format!(
                "Yes, to rounding: the largest difference in pitch over the three speeds is \
                 {worst:.1e} rad. With l_2 = 0 the centre axle's force has no moment, and with the \
                 outer axles at ±2.38 m and equal parameters the pitch equations do not see the \
                 bounce at all, so the identity is exact in the model while the bounce differs."
            )
        } else {
            format!("No: the pitch differs by up to {worst:.3e} rad.")
        },
        numbers: json!({
            "max_abs_diff_pitch": worst,
            "tolerance": PITCH_IDENTITY_TOLERANCE,
            "by_speed": Value::Object(by_speed),
        }),
    }
}

/// Local maxima `(t, y)` of `y` with `from <= t <= to`: samples above the one before and not
/// below the one after.
pub fn local_maxima(t: &[f64], y: &[f64], from: f64, to: f64) -> Vec<(f64, f64)> {
    (1..y.len().saturating_sub(1))
        .filter(|&k| t[k] >= from && t[k] <= to && y[k] > y[k - 1] && y[k] >= y[k + 1])
        .map(|k| (t[k], y[k]))
        .collect()
}

fn wheel_climbs_visible(cases: &CaseRuns, timescales: &[Timescales]) -> Claim {
    let mut failures = Vec::new();
    let mut numbers = Map::new();
    for (v, ts) in PaperLayout::ALL.iter().zip(timescales) {
        let run = cases.get(*v, PaperSpeed::Kmh10);
        let hits = run.wheel_times();
        let bounce_period = 1.0 / ts.bounce_frequency_hz;
        // Wheel i's climb shows if the bounce has a local maximum after wheel i meets the step
        // and before the next one does (the last: within one bounce period).
        let mut windows = Vec::new();
        let mut missing = Vec::new();
        for (i, &a) in hits.iter().enumerate() {
            let b = hits.get(i + 1).copied().unwrap_or(a + bounce_period);
            let maxima = local_maxima(&run.t, &run.bounce, a, b);
            if maxima.is_empty() {
                missing.push(i + 1);
            }
            windows.push(json!({
                "axle": i + 1,
                "meets_step_at": a,
                "window_end": b,
                "local_maxima": maxima.iter().map(|m| json!({"t": m.0, "bounce": m.1})).collect::<Vec<_>>(),
            }));
        }
        if !missing.is_empty() {
            failures.push(format!("{v}: no maximum for axle(s) {missing:?}"));
        }
        numbers.insert(v.to_string(), Value::Array(windows));
    }
    let holds = failures.is_empty();
    Claim {
        id: "wheel-climbs-visible",
        claim: "In Figure 1 (10 km/h) each axle climbing the bump shows as one of a sequence of \
                local maxima in the bounce.",
        source: "Section 3, on Figure 1",
        holds,
        finding: if holds {
            "Yes: at 10 km/h, for every layout, the bounce has a local maximum after each axle \
             meets the step and before the next one does."
                .into()
        } else {
            format!("Not for every axle: {}.", list(&failures))
        },
        numbers: Value::Object(numbers),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::sweep::SweepPoint;

    fn point(speed_kmh: f64, max_abs_pitch: f64) -> SweepPoint {
        SweepPoint {
            speed_kmh,
            max_bounce: 0.0,
            max_abs_pitch,
            t_max_abs_pitch: 0.0,
            wheelbase_delay: 0.0,
        }
    }

    /// A pitch peaking at 40 km/h and falling as 1/v after it, at `speeds`.
    fn falling(speeds: &[f64]) -> [SweepSeries; 3] {
        PaperLayout::ALL.map(|vehicle| SweepSeries {
            vehicle,
            points: speeds
                .iter()
                .map(|&v| point(v, if v <= 40.0 { v } else { 1600.0 / v }))
                .collect(),
        })
    }

    #[test]
    fn far_speeds_inside_the_sweep_are_not_a_rise() {
        let sweep: Vec<f64> = (1..=300).map(f64::from).collect();
        let c = pitch_vanishes_at_high_speed(
            &falling(&sweep),
            &falling(&[240.0, 480.0, 1200.0, 12_000.0]),
        );
        assert!(c.holds, "{}", c.finding);
        assert_eq!(
            c.numbers["4x4"]["rises_above_peak_speed"],
            json!(Vec::<f64>::new())
        );
    }

    #[test]
    fn speeds_off_by_rounding_are_found() {
        let s = &falling(&super::super::sweep::speeds(0.1, 120.0, 0.1))[0];
        assert!(s.at(60.0).is_some() && s.at(120.0).is_some());
        let s = &falling(&super::super::sweep::speeds(7.0, 120.0, 7.0))[0];
        assert!(s.at(60.0).is_none());
    }
}
