//! ISO 2631-1:1997 evaluation of whole-body vibration: the frequency weightings in the filter form
//! of ISO 8041 (band-limiting high-pass `f1` and low-pass `f2`, both with Q = 1/√2;
//! acceleration-velocity transition `f3`, `f4`, `Q4`; upward step `f5`, `Q5`, `f6`, `Q6`),
//! weighted RMS `a_w`, vibration dose value, maximum transient vibration value, crest factor, and
//! the comfort reactions of Annex C.
//!
//! ```text
//! Hh = s² / (s² + ω1 s/Q1 + ω1²)            Hl = ω2² / (s² + ω2 s/Q2 + ω2²)
//! Ht = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²)
//! Hs = (ω5/ω6)² (1 + s/(Q5 ω5) + s²/ω5²) / (1 + s/(Q6 ω6) + s²/ω6²)
//! W  = K · Hh Hl Ht Hs
//! ```

use core::f64::consts::FRAC_1_SQRT_2;

use nalgebra::Complex;

use super::filter::{Cascade, Section};

/// The parameters of one ISO 8041 frequency weighting (Hz and dimensionless); `None` for a stage
/// that is absent (an infinite frequency in the standard's table).
///
/// ```
/// use halfcar_core::ride::{WK, WE};
/// // Wk passes 4-8 Hz (where people are most sensitive to vertical vibration) nearly unchanged.
/// assert!((WK.magnitude(5.0) - 1.039).abs() < 1e-3);
/// assert!(WE.magnitude(1.0) > WE.magnitude(10.0) * 5.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Weighting {
    /// The standard's name: `Wk`, `Wd`, `We`.
    pub name: &'static str,
    /// Band-limiting high-pass corner, Hz.
    pub f1: f64,
    /// Band-limiting low-pass corner, Hz.
    pub f2: f64,
    /// Acceleration-velocity transition: numerator corner `f3` (Hz; `None` for no zero),
    /// denominator corner `f4` (Hz) and its `Q4`.
    pub transition: Option<(Option<f64>, f64, f64)>,
    /// Upward step: `(f5, Q5, f6, Q6)`, Hz and dimensionless.
    pub step: Option<(f64, f64, f64, f64)>,
    /// Gain `K`.
    pub gain: f64,
}

/// Vertical (z) acceleration on a seat, standing or lying: ISO 2631-1 Table 3, ISO 8041 Table 3.
pub const WK: Weighting = Weighting {
    name: "Wk",
    f1: 0.4,
    f2: 100.0,
    transition: Some((Some(12.5), 12.5, 0.63)),
    step: Some((2.37, 0.91, 3.35, 0.91)),
    gain: 1.0,
};

/// Horizontal (x, y) acceleration: ISO 2631-1 Table 3.
pub const WD: Weighting = Weighting {
    name: "Wd",
    f1: 0.4,
    f2: 100.0,
    transition: Some((Some(2.0), 2.0, 0.63)),
    step: None,
    gain: 1.0,
};

/// Rotational (roll, pitch, yaw) acceleration on a seat, rad/s² in, rad/s² out: ISO 2631-1
/// Table 4. For comfort ISO 2631-1 multiplies the weighted pitch (r_y) by
/// [`PITCH_FACTOR`] m/rad before combining it with translations.
pub const WE: Weighting = Weighting {
    name: "We",
    f1: 0.4,
    f2: 100.0,
    transition: Some((Some(1.0), 1.0, 0.63)),
    step: None,
    gain: 1.0,
};

/// ISO 2631-1 (8.2.3, Table 1 note) multiplying factor of weighted seat pitch acceleration for
/// comfort, m/rad.
pub const PITCH_FACTOR: f64 = 0.40;

impl Weighting {
    /// The weighting as a cascade of analogue sections.
    pub fn cascade(&self) -> Cascade {
        let mut sections = vec![
            Section::high_pass(self.f1, FRAC_1_SQRT_2),
            Section::low_pass(self.f2, FRAC_1_SQRT_2),
        ];
        if let Some((f3, f4, q4)) = self.transition {
            let w4 = 2.0 * core::f64::consts::PI * f4;
            let b = match f3 {
                Some(f3) => [1.0, 1.0 / (2.0 * core::f64::consts::PI * f3), 0.0],
                None => [1.0, 0.0, 0.0],
            };
            sections.push(Section {
                b,
                a: [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
                warp_hz: f4,
            });
        }
        if let Some((f5, q5, f6, q6)) = self.step {
            let (w5, w6) = (
                2.0 * core::f64::consts::PI * f5,
                2.0 * core::f64::consts::PI * f6,
            );
            let k = (w5 / w6).powi(2);
            sections.push(Section {
                b: [k, k / (q5 * w5), k / (w5 * w5)],
                a: [1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6)],
                warp_hz: (f5 * f6).sqrt(),
            });
        }
        Cascade::new(self.gain, sections)
    }

    /// The complex weighting at `f_hz` Hz.
    pub fn response(&self, f_hz: f64) -> Complex<f64> {
        self.cascade().response(f_hz)
    }

    /// `|W(f)|` at `f_hz` Hz.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        self.response(f_hz).norm()
    }

    /// Weights `signal` sampled every `dt` s (the bilinear transform of each section, pre-warped
    /// at its own frequency). At 1 kHz the digital Wk is within 0.25 % of the analogue one up to
    /// 31.5 Hz and 1.5 % at 80 Hz; at 500 Hz, 1 % and 6 %.
    pub fn apply(&self, signal: &[f64], dt: f64) -> Vec<f64> {
        self.cascade().apply(signal, dt)
    }
}

/// The ISO 2631-1 single-number values of a weighted acceleration history.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Exposure {
    /// Weighted RMS acceleration a_w, m/s² (rad/s² for a rotation).
    pub a_w: f64,
    /// Vibration dose value `(∫ a_w⁴ dt)^¼`, m/s^1.75.
    pub vdv: f64,
    /// Maximum transient vibration value: the largest 1 s running RMS (linear integration), m/s².
    pub mtvv: f64,
    /// Largest |a_w(t)|, m/s².
    pub peak: f64,
    /// Crest factor `peak / a_w` (ISO 2631-1 trusts the RMS method up to 9).
    pub crest: f64,
    /// Duration evaluated, s.
    pub duration: f64,
}

/// The running-RMS integration time of ISO 2631-1 6.3.1, s.
pub const MTVV_WINDOW: f64 = 1.0;

/// The single-number values of the weighted history `aw` sampled every `dt` s.
///
/// ```
/// use halfcar_core::ride::exposure;
/// let aw: Vec<f64> = (0..100_000).map(|k| (k as f64 * 0.01).sin()).collect(); // dt = 1 ms
/// let e = exposure(&aw, 1e-3);
/// assert!((e.a_w - 0.5f64.sqrt()).abs() < 1e-3);
/// assert!((e.crest - 2f64.sqrt()).abs() < 1e-2);
/// ```
pub fn exposure(aw: &[f64], dt: f64) -> Exposure {
    let n = aw.len();
    let duration = n as f64 * dt;
    let ms = aw.iter().map(|a| a * a).sum::<f64>() / n.max(1) as f64;
    let vdv = (aw.iter().map(|a| a.powi(4)).sum::<f64>() * dt).powf(0.25);
    let peak = aw.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let window = ((MTVV_WINDOW / dt).round() as usize).clamp(1, n.max(1));
    let mut sum = 0.0;
    let mut mtvv_ms = 0.0f64;
    for k in 0..n {
        sum += aw[k] * aw[k];
        if k >= window {
            sum -= aw[k - window] * aw[k - window];
        }
        if k + 1 >= window {
            mtvv_ms = mtvv_ms.max(sum / window as f64);
        }
    }
    let a_w = ms.sqrt();
    Exposure {
        a_w,
        vdv,
        mtvv: mtvv_ms.max(0.0).sqrt(),
        peak,
        crest: if a_w > 0.0 { peak / a_w } else { 0.0 },
        duration,
    }
}

/// The likely reactions to a_w in public transport, ISO 2631-1 Annex C.2.3. The bands overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum ComfortBand {
    /// Below 0.315 m/s².
    NotUncomfortable,
    /// 0.315 to 0.63 m/s².
    ALittleUncomfortable,
    /// 0.5 to 1 m/s².
    FairlyUncomfortable,
    /// 0.8 to 1.6 m/s².
    Uncomfortable,
    /// 1.25 to 2.5 m/s².
    VeryUncomfortable,
    /// Above 2 m/s².
    ExtremelyUncomfortable,
}

impl ComfortBand {
    /// Every band with its range, m/s² (upper bound infinite for the last).
    pub const ALL: [(ComfortBand, f64, f64); 6] = [
        (ComfortBand::NotUncomfortable, 0.0, 0.315),
        (ComfortBand::ALittleUncomfortable, 0.315, 0.63),
        (ComfortBand::FairlyUncomfortable, 0.5, 1.0),
        (ComfortBand::Uncomfortable, 0.8, 1.6),
        (ComfortBand::VeryUncomfortable, 1.25, 2.5),
        (ComfortBand::ExtremelyUncomfortable, 2.0, f64::INFINITY),
    ];

    /// The words of Annex C.
    pub fn label(self) -> &'static str {
        match self {
            ComfortBand::NotUncomfortable => "not uncomfortable",
            ComfortBand::ALittleUncomfortable => "a little uncomfortable",
            ComfortBand::FairlyUncomfortable => "fairly uncomfortable",
            ComfortBand::Uncomfortable => "uncomfortable",
            ComfortBand::VeryUncomfortable => "very uncomfortable",
            ComfortBand::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}

/// The bands `a_w` (m/s²) falls in, in increasing order (one or two, as the bands overlap).
///
/// ```
/// use halfcar_core::ride::{comfort_bands, comfort_verdict, ComfortBand};
/// assert_eq!(comfort_bands(0.2), [ComfortBand::NotUncomfortable]);
/// assert_eq!(comfort_verdict(0.55), "a little uncomfortable to fairly uncomfortable");
/// assert_eq!(comfort_verdict(3.0), "extremely uncomfortable");
/// ```
pub fn comfort_bands(a_w: f64) -> Vec<ComfortBand> {
    ComfortBand::ALL
        .iter()
        .filter(|(_, lo, hi)| a_w >= *lo && a_w < *hi)
        .map(|(b, _, _)| *b)
        .collect()
}

/// The comfort reaction to `a_w` (m/s²) in words, e.g. `fairly uncomfortable`.
pub fn comfort_verdict(a_w: f64) -> String {
    comfort_bands(a_w)
        .iter()
        .map(|b| b.label())
        .collect::<Vec<_>>()
        .join(" to ")
}
