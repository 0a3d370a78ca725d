//! Claims on the pitch against speed: largest at 40 km/h of the paper's three speeds; rising then
//! falling over the sweep; vanishing as the speed grows without bound.

use halfcar_core::{PaperLayout, from_kmh};
use serde_json::{Map, Value, json};

use super::claim::Claim;
use super::numbers::{at_speeds, series, table};
use super::words::{layouts, list, ranges, step_of, where_largest};
use crate::compute::cases::{CaseRun, CaseRuns};
use crate::compute::resolution::Resolution;
use crate::compute::sweep::SweepSeries;

/// Fraction of the sweep's largest |pitch| below which the pitch counts as vanished at the
/// highest limit speed.
pub const VANISHED_FRACTION: f64 = 0.02;

pub(crate) fn peak_at_40(cases: &CaseRuns, sweep: &[SweepSeries; 3], r: &Resolution) -> Claim {
    let pitch = |c: &CaseRun| c.metrics.max_abs_pitch;
    let (mut pass, mut fail, mut failures) = (Vec::new(), Vec::new(), Vec::new());
    let mut peaks = Map::new();
    let mut where_ = Vec::new();
    for v in PaperLayout::ALL {
        let [p10, p40, p60] = at_speeds(cases, v, pitch);
        if r.pitch_exceeds(p40, p10) && r.pitch_exceeds(p40, p60) {
            pass.push(v);
        } else {
            fail.push(v);
            let why = |p: f64, at: f64| {
                if r.pitch_exceeds(p, p40) {
                    format!("{at} km/h is higher ({p:.5} rad)")
                } else if !r.pitch_exceeds(p40, p) {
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
        let (lo, hi) = s.pitch_plateau_kmh(r);
        let peak = s.pitch_peak();
        where_.push(format!("{v} {}", where_largest(s, r)));
        peaks.insert(
            v.to_string(),
            json!({"speed_kmh": peak.speed_kmh(), "flat_from_kmh": lo, "flat_to_kmh": hi,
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

pub(crate) fn rises_then_falls(sweep: &[SweepSeries], r: &Resolution) -> Claim {
    let (mut pass, mut fail, mut notes) = (Vec::new(), Vec::new(), Vec::new());
    let mut numbers = Map::new();
    for s in sweep {
        let p: Vec<f64> = s.points.iter().map(|q| q.max_abs_pitch).collect();
        let peak = s.pitch_peak();
        let (lo, hi) = s.pitch_plateau_kmh(r);
        let k_hi = s
            .points
            .iter()
            .position(|q| q.speed_kmh() == hi)
            .expect("the plateau is on the sweep");
        let falls_before: Vec<f64> = (1..p.len())
            .filter(|&j| s.points[j].speed_kmh() <= lo && r.pitch_exceeds(p[j - 1], p[j]))
            .map(|j| s.points[j].speed_kmh())
            .collect();
        let rises_after: Vec<f64> = (k_hi + 1..p.len())
            .filter(|&j| r.pitch_exceeds(p[j], p[j - 1]))
            .map(|j| s.points[j].speed_kmh())
            .collect();
        let rises = r.pitch_exceeds(peak.max_abs_pitch, p[0]);
        let falls = r.pitch_exceeds(peak.max_abs_pitch, p[p.len() - 1]) && rises_after.is_empty();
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
                "peak_speed_kmh": peak.speed_kmh(),
                "flat_from_kmh": lo,
                "flat_to_kmh": hi,
                "peak_max_abs_pitch": peak.max_abs_pitch,
                "lowest_speed_kmh": s.points[0].speed_kmh(),
                "lowest_speed_max_abs_pitch": p[0],
                "highest_speed_kmh": s.points[p.len() - 1].speed_kmh(),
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

pub(crate) fn vanishes_at_high_speed(
    sweep: &[SweepSeries; 3],
    limit: &[SweepSeries; 3],
    r: &Resolution,
) -> Claim {
    let mut failures = Vec::new();
    let mut numbers = Map::new();
    for s in sweep {
        let peak = s.pitch_peak();
        let (_, flat_to) = s.pitch_plateau_kmh(r);
        let far = series(limit, s.vehicle);
        // The fixed far speeds may lie inside the sweep (`--sweep-max 300` runs to 300 km/h,
        // past the first far speed, 240): only those above its last speed continue it.
        let last_swept = s.points.last().map_or(f64::NEG_INFINITY, |q| q.speed_kmh());
        let tail: Vec<_> = s
            .points
            .iter()
            .filter(|q| q.speed_kmh() >= flat_to)
            .chain(far.points.iter().filter(|q| q.speed_kmh() > last_swept))
            .collect();
        let rises: Vec<f64> = tail
            .windows(2)
            .filter(|w| r.pitch_exceeds(w[1].max_abs_pitch, w[0].max_abs_pitch))
            .map(|w| w[1].speed_kmh())
            .collect();
        let last = tail.last().expect("the peak is in the tail");
        let fraction = last.max_abs_pitch / peak.max_abs_pitch;
        if !rises.is_empty() || fraction >= VANISHED_FRACTION {
            failures.push(format!(
                "{}: rises at {rises:?} km/h, {:.3} of its peak at {} km/h",
                s.vehicle,
                fraction,
                last.speed_kmh()
            ));
        }
        let far_points: Vec<Value> = far
            .points
            .iter()
            .map(|q| {
                json!({
                    "speed_kmh": q.speed_kmh(),
                    "max_abs_pitch": q.max_abs_pitch,
                    "fraction_of_peak": q.max_abs_pitch / peak.max_abs_pitch,
                    "speed_times_pitch": q.speed_kmh() * q.max_abs_pitch,
                })
            })
            .collect();
        numbers.insert(
            s.vehicle.to_string(),
            json!({
                "sweep_peak_speed_kmh": peak.speed_kmh(),
                "falls_from_kmh": flat_to,
                "sweep_peak_max_abs_pitch": peak.max_abs_pitch,
                "max_abs_pitch_at_60": s.at(from_kmh(60.0)).map(|q| q.max_abs_pitch),
                "max_abs_pitch_at_120": s.at(from_kmh(120.0)).map(|q| q.max_abs_pitch),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compute::sweep::SweepPoint;

    fn point(speed_kmh: f64, max_abs_pitch: f64) -> SweepPoint {
        SweepPoint {
            speed: from_kmh(speed_kmh),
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
        let c = vanishes_at_high_speed(
            &falling(&sweep),
            &falling(&[240.0, 480.0, 1200.0, 12_000.0]),
            &Resolution::EXACT,
        );
        assert!(c.holds, "{}", c.finding);
        assert_eq!(
            c.numbers["4x4"]["rises_above_peak_speed"],
            json!(Vec::<f64>::new())
        );
    }
}
