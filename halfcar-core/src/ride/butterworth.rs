//! The 4th-order Butterworth low-pass of the NRMM shock criterion, designed as
//! `scipy.signal.butter(4, fc, fs=1/dt, output="sos")` designs it and run as its second-order
//! sections, causally, from rest, one sample at a time (what `scipy.signal.sosfilt` does with no
//! initial state).
//!
//! The design is the bilinear transform `s = 2/dt · (1 - z⁻¹)/(1 + z⁻¹)` of the analogue
//! Butterworth filter whose cut-off is pre-warped to `ω_c = 2/dt · tan(π fc dt)`, so that the
//! digital filter is -3 dB exactly at `fc`: its magnitude at `f` is the analogue prototype's at
//! `ω_a = 2/dt · tan(π f dt)`, `1/sqrt(1 + (ω_a/ω_c)^8)`. The sections are laid out as SciPy's:
//! numerators `(1, 2, 1)` (the four zeros at Nyquist), the whole gain in the first, the pole pair
//! farthest from the unit circle first.

use core::f64::consts::PI;
use core::fmt;

use nalgebra::Complex;
use thiserror::Error;

use super::filter::{Biquad, Section};
use crate::check::{FieldNames, Fields, OutOfRange, Refusal, positive};
use crate::error::Num;

/// The order of [`Butterworth`].
pub const BUTTERWORTH_ORDER: usize = 4;

/// A filter that cannot be designed.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum FilterError {
    /// A cut-off or step that is not finite and > 0 (`cutoff_hz`, `dt`).
    #[error(transparent)]
    InvalidOption(#[from] OutOfRange),
    /// A cut-off at or above the Nyquist frequency of the sampling: no digital low-pass has it.
    #[error("{}", self.named_by(&Fields))]
    AboveNyquist {
        /// The cut-off asked for, Hz.
        cutoff_hz: f64,
        /// `1/(2 dt)`, Hz.
        nyquist_hz: f64,
        /// The sampling step, s.
        dt: f64,
    },
}

impl Refusal for FilterError {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        match self {
            FilterError::InvalidOption(r) => r.describe(f, names),
            FilterError::AboveNyquist {
                cutoff_hz,
                nyquist_hz,
                dt,
            } => write!(
                f,
                "{} = {}: allowed range is below the Nyquist frequency 1/(2·{}) = {} Hz ({} = {} s)",
                names.at_fault("cutoff_hz"),
                Num(*cutoff_hz),
                names.quoted("dt"),
                Num(*nyquist_hz),
                names.quoted("dt"),
                Num(*dt)
            ),
        }
    }
}

/// A 4th-order Butterworth low-pass for signals sampled every `dt` s, with its state.
///
/// ```
/// use halfcar_core::ride::Butterworth;
/// let mut f = Butterworth::low_pass(30.0, 1e-3).unwrap();
/// assert!((f.response(30.0).norm() - core::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
/// let y: Vec<f64> = (0..2000).map(|_| f.step(1.0)).collect(); // a unit step settles at 1
/// assert!((y[1999] - 1.0).abs() < 1e-12 && y[0] < 1e-4);
/// assert!(Butterworth::low_pass(500.0, 1e-3).is_err()); // at Nyquist
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Butterworth {
    sections: [Biquad; BUTTERWORTH_ORDER / 2],
    dt: f64,
}

impl Butterworth {
    /// The low-pass with cut-off `cutoff_hz` (Hz, > 0 and below `1/(2 dt)`) for the sampling
    /// step `dt` (s, > 0), at rest.
    pub fn low_pass(cutoff_hz: f64, dt: f64) -> Result<Self, FilterError> {
        let dt = positive("dt", dt, "s")?;
        let cutoff_hz = positive("cutoff_hz", cutoff_hz, "Hz")?;
        let nyquist_hz = 0.5 / dt;
        if cutoff_hz >= nyquist_hz {
            return Err(FilterError::AboveNyquist {
                cutoff_hz,
                nyquist_hz,
                dt,
            });
        }
        // SciPy's order of operations: fs = 1/dt, warped = 2 fs tan(π fc / fs), then the
        // bilinear transform with 2 fs.
        let fs = 1.0 / dt;
        let warped = 2.0 * fs * (PI * cutoff_hz / fs).tan();
        let mut gain = 1.0;
        let sections = core::array::from_fn(|k| {
            // Pole pair k at angle (2k + 1)π/(2N) from the negative real axis; k = 0 is the most
            // damped, whose digital poles are farthest from the unit circle.
            let angle = (2 * k + 1) as f64 * PI / (2 * BUTTERWORTH_ORDER) as f64;
            let q = 1.0 / (2.0 * angle.cos());
            let analogue = Section {
                b: [warped * warped, 0.0, 0.0],
                a: [warped * warped, warped / q, 1.0],
                warp_hz: cutoff_hz,
            };
            let d = analogue.bilinear(2.0 * fs);
            // Its numerator is g (1, 2, 1); the g of every section goes to the first.
            gain *= d.b[0];
            Biquad::new([1.0, 2.0, 1.0], d.a)
        });
        let mut f = Butterworth { sections, dt };
        f.sections[0].b = [gain, 2.0 * gain, gain];
        Ok(f)
    }

    /// The sections as SciPy writes them, one `[b0, b1, b2, a0, a1, a2]` row each (`a0 = 1`).
    ///
    /// ```
    /// use halfcar_core::ride::Butterworth;
    /// let sos = Butterworth::low_pass(30.0, 1e-3).unwrap().sos();
    /// assert_eq!(sos[1][..4], [1.0, 2.0, 1.0, 1.0]);
    /// ```
    pub fn sos(&self) -> [[f64; 6]; BUTTERWORTH_ORDER / 2] {
        self.sections
            .map(|s| [s.b[0], s.b[1], s.b[2], 1.0, s.a[0], s.a[1]])
    }

    /// The sampling step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The response at `f_hz` Hz: the transfer function at `z = e^{2πi f dt}`.
    pub fn response(&self, f_hz: f64) -> Complex<f64> {
        self.sections
            .iter()
            .fold(Complex::new(1.0, 0.0), |h, s| h * s.response(f_hz, self.dt))
    }

    /// Filters the next sample.
    #[inline]
    pub fn step(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, s| s.step(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
    }

    /// SciPy 1.17.1's `scipy.signal.butter(4, fc, fs=fs, output="sos")`, printed with `repr`
    /// (a venv under target/, `pip install scipy`): the design's every coefficient.
    #[test]
    fn the_sections_are_scipys() {
        let cases: [(f64, f64, [[f64; 6]; 2]); 4] = [
            (
                30.0,
                1000.0,
                [
                    [
                        6.23869835484794e-05,
                        0.0001247739670969588,
                        6.23869835484794e-05,
                        1.0,
                        -1.6746609472909773,
                        0.7048586816622795,
                    ],
                    [1.0, 2.0, 1.0, 1.0, -1.8331252600998054, 0.8661804464426682],
                ],
            ),
            (
                30.0,
                10000.0,
                [
                    [
                        7.699098914706358e-09,
                        1.5398197829412716e-08,
                        7.699098914706358e-09,
                        1.0,
                        -1.965419503383591,
                        0.9657687175161379,
                    ],
                    [1.0, 2.0, 1.0, 1.0, -1.9853245870936218, 0.9856773379451893],
                ],
            ),
            (
                450.0,
                1000.0,
                [
                    [
                        0.6620158372026177,
                        1.3240316744052354,
                        0.6620158372026177,
                        1.0,
                        1.479674216931193,
                        0.5558215432824886,
                    ],
                    [1.0, 2.0, 1.0, 1.0, 1.7009643319435255, 0.7884997398152976],
                ],
            ),
            (
                30.0,
                100.0,
                [
                    [
                        0.16717926860848992,
                        0.33435853721697983,
                        0.16717926860848992,
                        1.0,
                        0.3289756773709529,
                        0.06458765491644301,
                    ],
                    [1.0, 2.0, 1.0, 1.0, 0.4531195206523844, 0.46632557076323666],
                ],
            ),
        ];
        for (fc, fs, want) in cases {
            let got = Butterworth::low_pass(fc, 1.0 / fs).unwrap().sos();
            for (g, w) in got.iter().flatten().zip(want.iter().flatten()) {
                assert!(close(*g, *w, 1e-12), "fc {fc} fs {fs}: {g} vs {w}");
            }
        }
    }

    /// `scipy.signal.sosfilt(sos, x)` of the 30 Hz / 1 kHz design on a 7 Hz sine plus a unit
    /// step at sample 50, same SciPy: the streaming form, from rest.
    #[test]
    fn filtering_is_scipys_sosfilt() {
        let mut f = Butterworth::low_pass(30.0, 1e-3).unwrap();
        let y: Vec<f64> = (0..200)
            .map(|k| {
                let x =
                    (2.0 * PI * 7.0 * k as f64 / 1000.0).sin() + if k >= 50 { 1.0 } else { 0.0 };
                f.step(x)
            })
            .collect();
        let want = [
            (0, 0.0),
            (1, 2.7430382741542337e-06),
            (5, 0.0010706991994267545),
            (20, 0.23517868157879512),
            (60, 1.1037636288312225),
            (120, 0.006636226923696233),
            (199, 1.9594376527939203),
        ];
        for (k, w) in want {
            assert!((y[k] - w).abs() < 1e-13, "y[{k}] = {} vs {w}", y[k]);
        }
    }

    /// The analogue prototype at the pre-warped frequency: magnitude `1/sqrt(1 + Ω^8)` and
    /// phase `-Σ atan2(Ω/Q_k, 1 - Ω²)` (unwrapped, the two pole pairs' sum), `Ω = ω_a/ω_c`.
    fn prototype(f: f64, fc: f64, dt: f64) -> (f64, f64) {
        let big = (PI * f * dt).tan() / (PI * fc * dt).tan();
        let magnitude = 1.0 / (1.0 + big.powi(8)).sqrt();
        let phase = -[PI / 8.0, 3.0 * PI / 8.0]
            .iter()
            .map(|a| (2.0 * a.cos() * big).atan2(1.0 - big * big))
            .sum::<f64>();
        (magnitude, phase)
    }

    #[test]
    fn magnitude_and_phase_are_the_prewarped_prototypes() {
        for (fc, dt) in [(30.0, 1e-3), (30.0, 1e-4), (30.0, 5e-3), (200.0, 1e-3)] {
            let f = Butterworth::low_pass(fc, dt).unwrap();
            assert!(close(f.response(0.0).re, 1.0, 1e-12), "DC gain");
            assert!(f.response(0.0).im.abs() < 1e-12);
            for ratio in [0.1, 0.5, 0.9, 1.0, 1.3, 2.0, 4.0] {
                let hz = ratio * fc;
                if hz >= 0.5 / dt {
                    continue;
                }
                let (m, p) = prototype(hz, fc, dt);
                let h = f.response(hz);
                assert!(
                    close(h.norm(), m, 1e-9),
                    "{fc} Hz at {hz}: {} vs {m}",
                    h.norm()
                );
                // Unwrapped phase runs to -2π; compare on the circle.
                let d = (h.arg() - p).rem_euclid(2.0 * PI);
                assert!(
                    d.min(2.0 * PI - d) < 1e-9,
                    "{fc} Hz at {hz}: {} vs {p}",
                    h.arg()
                );
            }
        }
    }

    /// A sine through the streaming filter comes out with the magnitude and phase of the
    /// response (steady state over the last cycles), so `step` is the filter `response` says.
    #[test]
    fn a_sine_comes_out_scaled_and_shifted() {
        let dt = 1e-3;
        for hz in [10.0, 30.0, 45.0] {
            let mut f = Butterworth::low_pass(30.0, dt).unwrap();
            let h = f.response(hz);
            let w = 2.0 * PI * hz;
            let n = 4000;
            let mut worst = 0.0f64;
            for k in 0..n {
                let t = k as f64 * dt;
                let y = f.step((w * t).sin());
                if k > n / 2 {
                    worst = worst.max((y - h.norm() * (w * t + h.arg()).sin()).abs());
                }
            }
            assert!(worst < 1e-9, "{hz} Hz: {worst}");
        }
    }

    #[test]
    fn a_cutoff_at_or_above_nyquist_is_refused() {
        let e = Butterworth::low_pass(500.0, 1e-3).unwrap_err();
        assert!(matches!(e, FilterError::AboveNyquist { nyquist_hz, .. } if nyquist_hz == 500.0));
        assert_eq!(
            e.to_string(),
            "cutoff_hz = 500: allowed range is below the Nyquist frequency 1/(2·dt) = 500 Hz (dt = 0.001 s)"
        );
        assert!(Butterworth::low_pass(499.0, 1e-3).is_ok());
        assert!(matches!(
            Butterworth::low_pass(0.0, 1e-3),
            Err(FilterError::InvalidOption(OutOfRange {
                field: "cutoff_hz",
                ..
            }))
        ));
        assert!(Butterworth::low_pass(30.0, f64::NAN).is_err());
    }
}
