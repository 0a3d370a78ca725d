//! Where the pitch peak of the sweep is largest, and why, in words built from the numbers.
//!
//! The front wheel's step lifts the nose; that swing peaks `t_p` after the step. A wheel behind
//! the centre of gravity pulls the nose down when it meets the step, `(l_1 - l_r)/v` after the
//! front. While that delay is longer than `t_p` the front wheel's swing completes undisturbed;
//! once it is shorter, the nose-down input cuts the swing before its peak, and the faster, the
//! earlier, until at `v → ∞` all wheels rise together and the pitch vanishes like the delay.

use super::words::where_largest;
use crate::compute::resolution::Resolution;
use crate::compute::sweep::SweepSeries;
use crate::compute::timescales::Timescales;

fn layout_paragraph(s: &SweepSeries, t: &Timescales, r: &Resolution) -> String {
    let peak = s.pitch_peak();
    let (_, hi) = s.pitch_plateau_kmh(r);
    let rear_delay = |v: f64| (t.front_axle - t.first_rear_axle) / halfcar_core::from_kmh(v);
    format!(
        "{v}: the largest peak |pitch|, {p:.5} rad, is reached {where_}. The front wheel's step \
         alone swings the nose up to {fp:.5} rad, {tp:.3} s after it ({ratio:.2} of the undamped \
         pitch period T = {period:.3} s, f = {f:.3} Hz, ζ = {z:.2}). The first wheel behind the \
         centre of gravity (l = {lr} m) meets the step (l_1 − l)/v later: {at_hi:.3} s at {hi} \
         km/h, {at_hi_next} The speed where that delay equals the swing time is {cut:.1} km/h. \
         The wheelbase delay (l_1 − l_N)/v at the peak is {tau:.3} s = {tau_t:.2} T; the rule of \
         thumb τ = T/2 would put the peak at {half:.1} km/h.",
        v = s.vehicle,
        p = peak.max_abs_pitch,
        where_ = where_largest(s, r),
        fp = t.front_swing_peak,
        tp = t.front_swing_time,
        ratio = t.front_swing_time / t.pitch_period,
        period = t.pitch_period,
        f = t.pitch_frequency_hz,
        z = t.pitch_damping_ratio,
        lr = t.first_rear_axle,
        at_hi = rear_delay(hi),
        at_hi_next = if rear_delay(hi) >= t.front_swing_time {
            "no sooner than the swing peaks.".to_string()
        } else {
            format!(
                "{:.3} s before the swing peaks.",
                t.front_swing_time - rear_delay(hi)
            )
        },
        cut = t.cut_speed_kmh,
        tau = t.delay(halfcar_core::from_kmh(hi)),
        tau_t = t.delay(halfcar_core::from_kmh(hi)) / t.pitch_period,
        half = t.half_period_speed_kmh,
    )
}

/// The explanation as paragraphs of plain text: the mechanism, then one paragraph per layout of
/// `sweep` with its `timescales` (the same order), speeds whose peaks differ by less than
/// `resolution` taken as one.
pub fn pitch_peak(
    sweep: &[SweepSeries],
    timescales: &[Timescales],
    resolution: &Resolution,
) -> Vec<String> {
    let mut out = vec![
        "The front wheel's step lifts the nose, and that \
         swing peaks a fixed time t_p after the step. A wheel behind the centre of gravity \
         pulls the nose down when it meets the step, (l_1 − l)/v after the front wheel. While \
         that delay is longer than t_p, the front wheel's swing completes undisturbed and sets \
         the peak, whatever the speed; once the delay is shorter, the nose-down input cuts the \
         swing before it peaks, the more the faster; at v → ∞ every wheel rises at once \
         (eq. 4) and the pitch vanishes like the delay, as 1/v. A wheel ahead of the centre of \
         gravity other than the front one (the 8x8's l_2 = 0.79 m) lifts the nose too, and adds \
         the more to the swing the sooner it follows the front wheel: that makes the 8x8's \
         peak rise with speed up to the point where its first rear wheel (l_3 = −0.79 m) starts \
         to cut the swing."
            .to_string(),
    ];
    for (s, t) in sweep.iter().zip(timescales) {
        out.push(layout_paragraph(s, t, resolution));
    }
    out
}
