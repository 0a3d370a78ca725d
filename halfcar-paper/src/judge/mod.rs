//! The paper's claims, each judged against the computation: strictly, for every layout and speed
//! the paper names, with the numbers that decide it. A claim the model does not bear out is
//! reported as failing, whatever the paper says.
//!
//! One file per family of claims: [`bounce`] (bounce against speed and against the number of
//! axles, and the dampers' part in it), [`pitch_speed`] (pitch against speed), [`pitch_layout`]
//! (pitch against the layout), [`climbs`] (each wheel's climb in the bounce). They share the
//! numbers' helpers of [`numbers`] and the prose helpers of [`words`]; [`explain`] words the
//! sweep's pitch result. Everything reads the results of [`crate::compute()`] and returns text
//! and JSON values, never markup.

pub mod bounce;
mod claim;
pub mod climbs;
pub mod explain;
pub mod numbers;
pub mod pitch_layout;
pub mod pitch_speed;
pub mod words;

use crate::compute::cases::CaseRuns;
use crate::compute::damping::DampingPoint;
use crate::compute::resolution::Resolution;
use crate::compute::sweep::SweepSeries;
use crate::compute::timescales::Timescales;

pub use claim::Claim;
pub use climbs::local_maxima;
pub use pitch_layout::PITCH_IDENTITY_ROUNDING;
pub use pitch_speed::VANISHED_FRACTION;

/// Judges every claim, two numbers counting as different only beyond `resolution`, the runs'
/// integration error.
pub fn judge(
    cases: &CaseRuns,
    sweep: &[SweepSeries; 3],
    limit: &[SweepSeries; 3],
    timescales: &[Timescales],
    damping: &[DampingPoint],
    resolution: &Resolution,
) -> Vec<Claim> {
    let r = resolution;
    vec![
        bounce::rises_with_speed(cases, sweep, limit, r),
        pitch_speed::peak_at_40(cases, sweep, r),
        pitch_speed::rises_then_falls(sweep, r),
        pitch_speed::vanishes_at_high_speed(sweep, limit, r),
        bounce::more_axles_less_bounce(cases, r),
        bounce::dampers_explain_less_bounce(cases, damping, r),
        pitch_layout::more_axles_less_pitch_4x4_vs_8x8(cases, r),
        pitch_layout::pitch_4x4_equals_6x6(cases, r),
        climbs::wheel_climbs_visible(cases, timescales),
    ]
}
