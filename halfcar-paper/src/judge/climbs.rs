//! The claim on Figure 1: each wheel's climb of the step shows as a local maximum of the bounce.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use serde_json::{Map, Value, json};

use super::claim::Claim;
use super::words::list;
use crate::compute::cases::CaseRuns;
use crate::compute::timescales::Timescales;

/// Local maxima `(t, y)` of `y` with `from <= t <= to`: samples above the one before and not
/// below the one after.
pub fn local_maxima(t: &[f64], y: &[f64], from: f64, to: f64) -> Vec<(f64, f64)> {
    (1..y.len().saturating_sub(1))
        .filter(|&k| t[k] >= from && t[k] <= to && y[k] > y[k - 1] && y[k] >= y[k + 1])
        .map(|k| (t[k], y[k]))
        .collect()
}

pub(crate) fn wheel_climbs_visible(cases: &CaseRuns, timescales: &[Timescales]) -> Claim {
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
