//! Analogue filters as cascades of second-order sections, their frequency response, and their
//! digital form by the bilinear transform with pre-warping (what the weighting filters of
//! ISO 2631-1 / ISO 8041 and the absorbed-power filter are built from).

use core::f64::consts::PI;

use nalgebra::Complex;

/// One analogue section `H(s) = (b2 s² + b1 s + b0) / (a2 s² + a1 s + a0)` (`s` in rad/s).
///
/// `warp_hz` is the frequency (Hz) at which its digital form matches it exactly (the section's
/// characteristic frequency).
///
/// ```
/// use halfcar_core::ride::Section;
/// let lp = Section::low_pass(10.0, core::f64::consts::FRAC_1_SQRT_2);
/// assert!((lp.response(10.0).norm() - core::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12); // -3 dB
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Numerator `[b0, b1, b2]`.
    pub b: [f64; 3],
    /// Denominator `[a0, a1, a2]`.
    pub a: [f64; 3],
    /// Pre-warping frequency of the digital form, Hz.
    pub warp_hz: f64,
}

fn omega(f_hz: f64) -> f64 {
    2.0 * PI * f_hz
}

impl Section {
    /// Second-order high-pass at `f` Hz with quality factor `q`: `s² / (s² + ω s / q + ω²)`.
    pub fn high_pass(f: f64, q: f64) -> Self {
        let w = omega(f);
        Section {
            b: [0.0, 0.0, 1.0],
            a: [w * w, w / q, 1.0],
            warp_hz: f,
        }
    }

    /// Second-order low-pass at `f` Hz with quality factor `q`: `ω² / (s² + ω s / q + ω²)`.
    pub fn low_pass(f: f64, q: f64) -> Self {
        let w = omega(f);
        Section {
            b: [w * w, 0.0, 0.0],
            a: [w * w, w / q, 1.0],
            warp_hz: f,
        }
    }

    /// The `H(s)` of this section at `f_hz` Hz (`s = 2πi f`).
    pub fn response(&self, f_hz: f64) -> Complex<f64> {
        let s = Complex::new(0.0, omega(f_hz));
        let num = s * s * self.b[2] + s * self.b[1] + self.b[0];
        let den = s * s * self.a[2] + s * self.a[1] + self.a[0];
        num / den
    }

    /// Digital biquad for sampling step `dt` (s): bilinear transform pre-warped at `warp_hz`
    /// (clamped below the Nyquist frequency).
    pub fn digital(&self, dt: f64) -> Biquad {
        let nyquist = 0.5 / dt;
        let fw = self.warp_hz.min(0.45 / dt).max(1e-9);
        // s = c (1 - z⁻¹)/(1 + z⁻¹) with c chosen so that s(e^{iω dt}) = iω at ω = 2π fw.
        let c = if fw < nyquist {
            omega(fw) / (PI * fw * dt).tan()
        } else {
            2.0 / dt
        };
        self.bilinear(c)
    }

    /// The biquad of the substitution `s = c (1 - z⁻¹)/(1 + z⁻¹)`, normalised to `a0 = 1`: the
    /// one bilinear transform of the filters here (the Butterworth design picks its own `c`).
    pub(super) fn bilinear(&self, c: f64) -> Biquad {
        let [b0, b1, b2] = self.b;
        let [a0, a1, a2] = self.a;
        let c2 = c * c;
        let nb = [
            b2 * c2 + b1 * c + b0,
            2.0 * (b0 - b2 * c2),
            b2 * c2 - b1 * c + b0,
        ];
        let na = [
            a2 * c2 + a1 * c + a0,
            2.0 * (a0 - a2 * c2),
            a2 * c2 - a1 * c + a0,
        ];
        Biquad {
            b: [nb[0] / na[0], nb[1] / na[0], nb[2] / na[0]],
            a: [na[1] / na[0], na[2] / na[0]],
            s: [0.0; 2],
        }
    }
}

/// A digital second-order section in transposed direct form II, with its state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    pub(super) b: [f64; 3],
    pub(super) a: [f64; 2],
    s: [f64; 2],
}

impl Biquad {
    /// A section `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)` at rest.
    pub(super) fn new(b: [f64; 3], a: [f64; 2]) -> Self {
        Biquad { b, a, s: [0.0; 2] }
    }

    /// The response at `f_hz` Hz of this section sampled every `dt` s: its transfer function at
    /// `z = e^{2πi f dt}`.
    ///
    /// ```
    /// use halfcar_core::ride::Section;
    /// let q = Section::low_pass(10.0, 0.7).digital(1e-3);
    /// assert!((q.response(0.0, 1e-3).norm() - 1.0).abs() < 1e-12); // DC gain of a low-pass
    /// assert!(q.response(500.0, 1e-3).norm() < 1e-12); // the bilinear zero at Nyquist
    /// ```
    pub fn response(&self, f_hz: f64, dt: f64) -> Complex<f64> {
        let zi = Complex::from_polar(1.0, -omega(f_hz) * dt);
        let num = self.b[0] + zi * (self.b[1] + zi * self.b[2]);
        let den = 1.0 + zi * (self.a[0] + zi * self.a[1]);
        num / den
    }

    /// Filters one sample.
    #[inline]
    pub fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s[0];
        self.s[0] = self.b[1] * x - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// An analogue filter: a gain times a cascade of sections.
///
/// ```
/// use halfcar_core::ride::{Cascade, Section};
/// let f = Cascade::new(2.0, vec![Section::low_pass(5.0, 0.7)]);
/// assert!((f.response(0.0).norm() - 2.0).abs() < 1e-12);
/// let y = f.apply(&vec![1.0; 5000], 1e-3); // a step settles at the DC gain
/// assert!((y[4999] - 2.0).abs() < 1e-6);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Cascade {
    /// Overall gain.
    pub gain: f64,
    /// The sections, applied in order.
    pub sections: Vec<Section>,
}

impl Cascade {
    /// `gain` times `sections`.
    pub fn new(gain: f64, sections: Vec<Section>) -> Self {
        Cascade { gain, sections }
    }

    /// The analogue response at `f_hz` Hz.
    pub fn response(&self, f_hz: f64) -> Complex<f64> {
        self.sections
            .iter()
            .fold(Complex::new(self.gain, 0.0), |h, s| h * s.response(f_hz))
    }

    /// Filters `signal`, sampled every `dt` s, from rest, by the digital form of the cascade.
    pub fn apply(&self, signal: &[f64], dt: f64) -> Vec<f64> {
        let mut stages: Vec<Biquad> = self.sections.iter().map(|s| s.digital(dt)).collect();
        signal
            .iter()
            .map(|&x| {
                stages
                    .iter_mut()
                    .fold(x * self.gain, |v, stage| stage.step(v))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_digital_section_matches_its_analogue_response_at_the_warping_frequency() {
        let dt = 1e-3;
        for s in [
            Section::high_pass(0.4, 0.707),
            Section::low_pass(100.0, 0.707),
        ] {
            let f = s.warp_hz;
            let n = (40.0 / (f * dt)) as usize;
            let x: Vec<f64> = (0..n)
                .map(|k| (2.0 * PI * f * k as f64 * dt).sin())
                .collect();
            let y = Cascade::new(1.0, vec![s]).apply(&x, dt);
            // Amplitude over the last cycles.
            let tail = &y[n / 2..];
            let amp = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!((amp - s.response(f).norm()).abs() < 2e-3, "{f}: {amp}");
        }
    }
}
