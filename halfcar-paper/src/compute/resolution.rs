//! How far apart two of the reproduction's numbers must be to count as different: the
//! integration error of its RK4 runs, measured against the exact solution, or rounding where
//! that is larger. Verdicts decided on a finer difference would flip with a legal `dt`.

use serde::Serialize;

use super::cases::CaseRuns;
use super::sweep::TIE;

/// The integration error of the reproduction's RK4 peaks: the largest |RK4 - exact| of the nine
/// cases at any output sample, in bounce and in pitch, taken for every RK4 run of the
/// reproduction (the sweep's too). The sweep runs the same layouts over the same step at the
/// same `dt`, and the error is made where the front wheel meets the step, the same at every
/// speed up to 240 km/h (2.98e-7 m and 1.36e-7 rad for the 4x4 at 1, 10, 60 and 240 km/h,
/// dt = 4 ms); beyond, the far speeds' bounce error grows as the wheels' errors coincide (up to
/// 2.4x at 12 000 km/h), but those speeds are compared only by their pitch, whose error does not
/// grow.
///
/// ```
/// use halfcar_paper::Resolution;
/// let r = Resolution { bounce: 1e-7, pitch: 1e-8 };
/// // Two runs each within 1e-8 rad of their exact values are ordered only beyond 2e-8 rad.
/// assert!(r.pitch_exceeds(0.03 + 3e-8, 0.03));
/// assert!(!r.pitch_exceeds(0.03 + 1e-8, 0.03));
/// // Rounding ties still tie when the runs are exact.
/// assert!(!Resolution::EXACT.bounce_exceeds(0.1 + 1e-15, 0.1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Resolution {
    /// Integration error of a bounce, m.
    pub bounce: f64,
    /// Integration error of a pitch, rad.
    pub pitch: f64,
}

impl Resolution {
    /// No integration error: two numbers differ when they differ by more than a [`TIE`].
    pub const EXACT: Resolution = Resolution {
        bounce: 0.0,
        pitch: 0.0,
    };

    /// The largest |RK4 - exact| of the nine cases, in bounce and in pitch.
    pub fn of_cases(cases: &CaseRuns) -> Resolution {
        cases.iter().fold(Resolution::EXACT, |r, c| Resolution {
            bounce: r.bounce.max(c.rk4_exact_bounce),
            pitch: r.pitch.max(c.rk4_exact_pitch),
        })
    }

    /// Whether bounce `a` is larger than bounce `b` (m) beyond both runs' integration error
    /// and a [`TIE`].
    pub fn bounce_exceeds(&self, a: f64, b: f64) -> bool {
        exceeds_by(a, b, 2.0 * self.bounce)
    }

    /// Whether pitch `a` is larger than pitch `b` (rad) beyond both runs' integration error
    /// and a [`TIE`].
    pub fn pitch_exceeds(&self, a: f64, b: f64) -> bool {
        exceeds_by(a, b, 2.0 * self.pitch)
    }
}

/// Whether `a` is larger than `b` by more than `error` and by more than a [`TIE`] of the larger.
///
/// ```
/// use halfcar_paper::resolution::exceeds_by;
/// assert!(exceeds_by(1.0 + 1e-6, 1.0, 1e-7));
/// assert!(!exceeds_by(1.0 + 1e-6, 1.0, 1e-5));
/// assert!(!exceeds_by(1.0 + 1e-15, 1.0, 0.0));
/// ```
pub fn exceeds_by(a: f64, b: f64, error: f64) -> bool {
    a - b > error.max(TIE * a.abs().max(b.abs()))
}
