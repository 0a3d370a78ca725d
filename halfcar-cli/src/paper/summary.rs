//! The numbers of the report as files: `summary.json` and `summary.md` (the nine cases, the time
//! scales, the claims), `sweep.json` and `sweep.csv` (the speed sweep).

use std::fmt::Write;

use halfcar_core::error::Num;

use serde_json::{Value, json};

use super::Reproduction;
use super::cases::CaseRun;
use super::sweep::SweepSeries;
use super::timescales::Timescales;

/// One case as a JSON object: `vehicle`, `axles` (count), `positions` (m), `speed_kmh`, the peaks
/// of [`super::cases::CaseMetrics`] and the RK4-exact differences.
pub fn case_json(c: &CaseRun) -> Value {
    let m = &c.metrics;
    json!({
        "vehicle": c.case.layout,
        "axles": c.axles(),
        "positions": c.positions,
        "speed_kmh": c.case.speed_kmh,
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
pub fn json(r: &Reproduction) -> Value {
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
            "exact_compared_every": r.settings.dt * super::cases::EXACT_STRIDE as f64,
        },
        "timescales": r.timescales,
    })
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
                Num(p.speed_kmh),
                Num(p.max_bounce),
                Num(p.max_abs_pitch),
                Num(p.t_max_abs_pitch),
                Num(p.wheelbase_delay)
            );
        }
    }
    s
}

/// One case's cells, as in `summary.md` and `index.html`: speed (km/h), then its peaks and the
/// RK4-exact differences (the vehicle, and in Markdown its axle count, go before them).
pub fn case_cells(c: &CaseRun) -> Vec<String> {
    let m = &c.metrics;
    vec![
        format!("{}", c.case.speed_kmh),
        format!("{:.5}", m.max_bounce),
        format!("{:.3}", m.t_max_bounce),
        format!("{:.5}", m.max_pitch),
        format!("{:.5}", m.min_pitch),
        format!("{:.5}", m.max_abs_pitch),
        format!("{:.3}", m.t_max_abs_pitch),
        format!("{:.3}", m.max_bounce_accel),
        Num::sig(c.rk4_exact_bounce, 2).to_string(),
        Num::sig(c.rk4_exact_pitch, 2).to_string(),
    ]
}

/// One layout's time scales as cells, as in `summary.md` and `index.html`: wheelbase, pitch and
/// bounce modes, the τ = T/2 speed, where the pitch is largest, the front swing time t_p and the
/// speed where the first rear wheel arrives at t_p (the vehicle goes before them).
pub fn timescale_cells(t: &Timescales, sw: &SweepSeries) -> Vec<String> {
    vec![
        format!("{:.2}", t.wheelbase),
        format!("{:.3}", t.pitch_frequency_hz),
        format!("{:.3}", t.pitch_period),
        format!("{:.3}", t.pitch_damping_ratio),
        format!("{:.3}", t.bounce_frequency_hz),
        format!("{:.3}", t.bounce_damping_ratio),
        format!("{:.1}", t.half_period_speed_kmh),
        sw.plateau_label(),
        format!("{:.3}", t.front_swing_time),
        format!("{:.1}", t.cut_speed_kmh),
    ]
}

/// The nine cases as a Markdown table.
pub fn cases_table(r: &Reproduction) -> String {
    let mut s = String::from(
        "| vehicle | axles | speed (km/h) | max bounce (m) | t (s) | max pitch (rad) | min pitch \
         (rad) | max abs pitch (rad) | t (s) | max bounce accel (m/s^2) | RK4-exact bounce (m) | \
         RK4-exact pitch (rad) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in &r.cases {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            c.case.layout,
            c.axles(),
            case_cells(c).join(" | ")
        );
    }
    s
}

/// `summary.md`: the cases, the claims and the time scales.
pub fn markdown(r: &Reproduction) -> String {
    let mut s = String::from(
        "# halfcar paper: summary\n\nde Carvalho et al., *Effects of the number of axles on \
         vehicle behavior traversing bump terrain* (CNMAC 2017), reproduced by halfcar.\n\n",
    );
    let _ = writeln!(
        s,
        "RK4 at dt = {} s, t = 0..10 s; the front wheels meet the 0.1 m step at t = 1 s. The \
         exact (matrix-exponential) solution runs beside each case; its largest difference is in \
         the last two columns.\n",
        r.settings.dt
    );
    s.push_str("## The nine cases\n\n");
    s.push_str(&cases_table(r));
    s.push_str("\n## The paper's claims\n\n| id | holds | finding |\n|---|---|---|\n");
    for c in &r.claims {
        let _ = writeln!(
            s,
            "| `{}` | {} | {} |",
            c.id,
            if c.holds { "yes" } else { "**no**" },
            c.finding.replace('|', "\\|")
        );
    }
    s.push_str(
        "\n## Time scales\n\n| vehicle | wheelbase (m) | pitch f (Hz) | pitch T (s) | pitch ζ | \
         bounce f (Hz) | bounce ζ | speed where τ = T/2 (km/h) | largest pitch at (km/h) | front \
         swing t_p (s) | first rear wheel at t_p (km/h) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (t, sw) in r.timescales.iter().zip(&r.sweep) {
        let _ = writeln!(
            s,
            "| {} | {} |",
            t.vehicle,
            timescale_cells(t, sw).join(" | ")
        );
    }
    s.push_str("\n## Why the pitch peaks where it does\n\n");
    for p in super::explain::pitch_peak(r) {
        s.push_str(&p);
        s.push_str("\n\n");
    }
    s
}
