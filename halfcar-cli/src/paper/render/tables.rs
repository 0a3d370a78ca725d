//! The report's tables as cells, built once for both back-ends ([`super::markdown`] and
//! [`super::html`]), which add their own headers and markup.

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;
use halfcar_paper::{CaseRun, Resolution, SweepSeries, Timescales};

/// One case's cells, as in `summary.md` and `index.html`: speed (km/h), then its peaks and the
/// RK4-exact differences (the vehicle, and in Markdown its axle count, go before them).
pub fn case_cells(c: &CaseRun) -> Vec<String> {
    let m = &c.metrics;
    vec![
        format!("{}", report_kmh(c.case.speed)),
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
/// speed where the first rear wheel arrives at t_p (the vehicle goes before them). Peaks within
/// `r` of the largest count as the largest.
pub fn timescale_cells(t: &Timescales, sw: &SweepSeries, r: &Resolution) -> Vec<String> {
    vec![
        format!("{:.2}", t.wheelbase),
        format!("{:.3}", t.pitch_frequency_hz),
        format!("{:.3}", t.pitch_period),
        format!("{:.3}", t.pitch_damping_ratio),
        format!("{:.3}", t.bounce_frequency_hz),
        format!("{:.3}", t.bounce_damping_ratio),
        format!("{:.1}", t.half_period_speed_kmh),
        sw.plateau_label(r),
        format!("{:.3}", t.front_swing_time),
        format!("{:.1}", t.cut_speed_kmh),
    ]
}
