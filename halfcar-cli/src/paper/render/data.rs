//! The report's numbers as data files: `summary.json` (the nine cases, the time scales),
//! `claims.json`, `sweep.json` and `sweep.csv` (the speed sweep).

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;
use halfcar_paper::{CaseRun, Claim, Reproduction};
use serde_json::{Value, json};

/// One case as a JSON object: `vehicle`, `axles` (count), `positions` (m), `speed_kmh`, the peaks
/// of [`halfcar_paper::cases::CaseMetrics`] and the RK4-exact differences.
pub fn case_json(c: &CaseRun) -> Value {
    let m = &c.metrics;
    json!({
        "vehicle": c.case.layout,
        "axles": c.axles(),
        "positions": c.positions,
        "speed_kmh": report_kmh(c.case.speed),
        "max_bounce": m.max_bounce,
        "t_max_bounce": m.t_max_bounce,
        "max_pitch": m.max_pitch,
        "min_pitch": m.min_pitch,
        "max_abs_pitch": m.max_abs_pitch,
        "t_max_abs_pitch": m.t_max_abs_pitch,
        "max_bounce_accel": m.max_bounce_accel,
        "wheel_times": c.wheel_times(),
        "rk4_vs_exact": {
            "max_abs_diff_bounce": c.rk4_exact_bounce,
            "max_abs_diff_pitch": c.rk4_exact_pitch,
        },
    })
}

/// `summary.json`: `{"cases": [...], ...}` with units and the run's settings.
pub fn summary_json(r: &Reproduction) -> Value {
    json!({
        "cases": r.cases.iter().map(case_json).collect::<Vec<_>>(),
        "units": {
            "max_bounce": "m", "t_max_bounce": "s", "max_pitch": "rad", "min_pitch": "rad",
            "max_abs_pitch": "rad", "t_max_abs_pitch": "s", "max_bounce_accel": "m/s^2",
            "positions": "m", "wheel_times": "s", "speed_kmh": "km/h",
        },
        "run": {
            "method": "rk4",
            "dt": r.settings.dt,
            "t_end": 10.0,
            "road": "step of 0.1 m met by the front wheel at t = 1 s",
            "checked_against": "exact (matrix exponential, first-order hold)",
            "exact_compared_every": r.settings.dt,
            "integration_error": r.resolution,
        },
        "timescales": r.timescales,
    })
}

/// `claims.json`: `{"claims": [...]}`.
pub fn claims_json(claims: &[Claim]) -> Value {
    json!({ "claims": claims })
}

/// `sweep.json`: each layout's peaks against speed, and the far-speed checks.
pub fn sweep_json(r: &Reproduction) -> Value {
    json!({
        "units": {"speed_kmh": "km/h", "max_bounce": "m", "max_abs_pitch": "rad",
                  "t_max_abs_pitch": "s", "wheelbase_delay": "s"},
        "sweep": r.sweep,
        "limit": r.limit,
        "timescales": r.timescales,
    })
}

/// `sweep.csv`: `vehicle,speed_kmh,max_bounce,max_abs_pitch,t_max_abs_pitch,wheelbase_delay`.
pub fn sweep_csv(r: &Reproduction) -> String {
    let mut s = String::from(
        "vehicle,speed_kmh,max_bounce,max_abs_pitch,t_max_abs_pitch,wheelbase_delay\n",
    );
    for series in &r.sweep {
        for p in &series.points {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{}",
                series.vehicle,
                Num(p.speed_kmh()),
                Num(p.max_bounce),
                Num(p.max_abs_pitch),
                Num(p.t_max_abs_pitch),
                Num(p.wheelbase_delay)
            );
        }
    }
    s
}
