//! The numbers the claims share: the nine cases as JSON tables by layout and speed, the sweep
//! of one layout, differences between runs.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use serde_json::{Map, Value, json};

use crate::compute::cases::{CaseRun, CaseRuns};
use crate::compute::sweep::SweepSeries;

/// `{"4x4": {"10": f(run), "40": ..}, ..}` over the nine cases.
pub(crate) fn table(cases: &CaseRuns, f: impl Fn(&CaseRun) -> f64) -> Value {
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

/// The sweep of `layout`.
pub(crate) fn series(sweep: &[SweepSeries; 3], layout: PaperLayout) -> &SweepSeries {
    &sweep[layout.index()]
}

/// Peaks at the paper's three speeds, `f` of the run.
pub(crate) fn at_speeds(
    cases: &CaseRuns,
    layout: PaperLayout,
    f: impl Fn(&CaseRun) -> f64,
) -> [f64; 3] {
    PaperSpeed::ALL.map(|s| f(cases.get(layout, s)))
}

/// max over the samples of |a - b|.
pub(crate) fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}
