//! ISO 8608 random road profiles: the displacement PSD `Gd(n) = Gd(n0) (n/n0)^-w` with
//! `n0 = 0.1` cycle/m, the classes A to H, and a seeded profile with that PSD, synthesised as a sum
//! of harmonics (random phases, amplitudes from the PSD) and sampled on a fine grid, linear between
//! samples (so every integrator, `exact` included, can run on it).

use crate::error::Num;

use core::f64::consts::PI;

use nalgebra::Complex;

use super::{Road, RoadError, Sampled};
use crate::check::{OutOfRange, above, in_range, non_negative, positive};
use crate::ride::fft::{Direction, fft};

/// The reference spatial frequency of ISO 8608, cycle/m.
pub const N0: f64 = 0.1;

/// The ISO 8608 road classes, A (very good) to H (very poor).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum RoadClass {
    /// Gd(n0) = 16e-6 m³.
    A,
    /// 64e-6 m³.
    B,
    /// 256e-6 m³.
    C,
    /// 1024e-6 m³.
    D,
    /// 4096e-6 m³.
    E,
    /// 16384e-6 m³.
    F,
    /// 65536e-6 m³.
    G,
    /// 262144e-6 m³.
    H,
}

impl RoadClass {
    /// Every class, A first.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// The class's geometric-mean `Gd(n0)`, m³ (m² per cycle/m): `16e-6 · 4^k` for the k-th
    /// class. The class *limits* are half and twice this value; they are not the nominal value.
    ///
    /// ```
    /// use halfcar_core::road::RoadClass;
    /// assert_eq!(RoadClass::C.gd_n0(), 256e-6);
    /// assert_eq!(RoadClass::H.gd_n0(), 262_144e-6);
    /// ```
    pub fn gd_n0(self) -> f64 {
        let k = RoadClass::ALL.iter().position(|c| *c == self).unwrap_or(0);
        16e-6 * 4f64.powi(k as i32)
    }

    /// The class named by one letter, `A` to `H` (either case).
    pub fn from_letter(text: &str) -> Option<RoadClass> {
        let t = text.trim();
        let mut chars = t.chars();
        let c = chars.next()?.to_ascii_uppercase();
        if chars.next().is_some() {
            return None;
        }
        RoadClass::ALL
            .iter()
            .copied()
            .find(|k| format!("{k:?}").starts_with(c))
    }
}

/// A road displacement PSD of the ISO 8608 form, limited to the band `n_min ..= n_max`.
///
/// ```
/// use halfcar_core::road::{RoadClass, RoadPsd};
/// let c = RoadPsd::class(RoadClass::C);
/// assert_eq!(c.gd(0.1), 256e-6);
/// assert!((c.gd(1.0) - 2.56e-6).abs() < 1e-18); // -2 slope: 100 times less a decade up
/// assert_eq!(c.gd(100.0), 0.0);                  // outside the band
/// let rough = RoadPsd::with_rms(0.02, 2.0, c.n_min, c.n_max).unwrap();
/// assert!((rough.rms() - 0.02).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RoadPsd {
    /// `Gd(n0)`, m³.
    pub gd_n0: f64,
    /// Waviness (the slope on log-log axes, negated).
    pub w: f64,
    /// Lowest spatial frequency, cycle/m.
    pub n_min: f64,
    /// Highest spatial frequency, cycle/m.
    pub n_max: f64,
}

/// Default band: from 0.011 cycle/m (ISO 8608's lowest band, 91 m wavelength) to 10 cycle/m
/// (0.1 m, about a tyre's contact length).
pub const DEFAULT_BAND: (f64, f64) = (0.011, 10.0);

/// The band a PSD may span, cycle/m: wavelengths from 1000 km down to 1 µm
/// ([`RoadPsd::validated`]).
///
/// ```
/// use halfcar_core::road::{BAND_LIMITS, RoadPsd};
/// assert!(RoadPsd::with_rms(0.01, 2.0, BAND_LIMITS.0, BAND_LIMITS.1).is_ok());
/// assert!(RoadPsd::with_rms(0.01, 2.0, 1e-300, 10.0).is_err());
/// ```
pub const BAND_LIMITS: (f64, f64) = (1e-6, 1e6);

impl RoadPsd {
    /// Class `class`, w = 2, on [`DEFAULT_BAND`].
    pub fn class(class: RoadClass) -> Self {
        RoadPsd {
            gd_n0: class.gd_n0(),
            w: 2.0,
            n_min: DEFAULT_BAND.0,
            n_max: DEFAULT_BAND.1,
        }
    }

    /// A PSD of waviness `w` on `n_min ..= n_max` scaled so that the profile's RMS height over the
    /// band is `rms` m.
    pub fn with_rms(rms: f64, w: f64, n_min: f64, n_max: f64) -> Result<Self, RoadError> {
        let unit = RoadPsd {
            gd_n0: 1.0,
            w,
            n_min,
            n_max,
        }
        .validated()?;
        let rms = positive("rms", rms, "m")?;
        let variance = unit.variance();
        if !(variance.is_finite() && variance > 0.0) {
            let allowed = format!(
                "a band nmin..nmax whose unit-PSD variance is finite and > 0 (here {})",
                crate::error::Num(variance)
            );
            return Err(OutOfRange::new("nmin", n_min, allowed).into());
        }
        Ok(RoadPsd {
            gd_n0: rms * rms / variance,
            ..unit
        })
    }

    /// Checks every field: `gd_n0` > 0, `0 < w <= 10`, `n_min < n_max` within [`BAND_LIMITS`].
    pub fn validated(self) -> Result<Self, RoadError> {
        positive("gd", self.gd_n0, "m^3")?;
        // Measured terrain has w from about 1.5 to 3.5 (ISO 8608: 2); far outside, the band's
        // variance over- or underflows and the road is silently flat or infinite.
        in_range("w", self.w, 0.0, 10.0, "0 < w <= 10 (ISO 8608: 2)")?;
        // Wavelengths of 1000 km to 1 µm: beyond any terrain, and narrow enough that the band's
        // variance, `(n/n0)^(1-w)` at either end for w up to 10, stays finite (at nmin = 1e-300
        // it was inf, and every figure of a report null).
        let (lo, hi) = BAND_LIMITS;
        let allowed = format!("{} to {} cycle/m", Num(lo), Num(hi));
        if !(self.n_min >= lo && self.n_min <= hi) {
            return Err(OutOfRange::new("nmin", self.n_min, allowed).into());
        }
        let allowed = format!("finite and > nmin = {} cycle/m", self.n_min);
        above("nmax", self.n_max, self.n_min, allowed)?;
        if self.n_max > hi {
            let allowed = format!("at most {} cycle/m", Num(hi));
            return Err(OutOfRange::new("nmax", self.n_max, allowed).into());
        }
        Ok(self)
    }

    /// `Gd(n)` at `n` cycle/m, m³; 0 outside the band.
    pub fn gd(&self, n: f64) -> f64 {
        if n < self.n_min || n > self.n_max {
            0.0
        } else {
            self.gd_n0 * (n / N0).powf(-self.w)
        }
    }

    /// The PSD in time met at `speed` m/s: `Gd(f/v)/v`, m²/Hz, at `f_hz` Hz.
    pub fn temporal(&self, f_hz: f64, speed: f64) -> f64 {
        self.gd(f_hz / speed) / speed
    }

    /// The profile's variance over the band, m²: `∫ Gd dn`.
    pub fn variance(&self) -> f64 {
        let (a, b) = (self.n_min / N0, self.n_max / N0);
        let integral = if (self.w - 1.0).abs() < 1e-12 {
            (b / a).ln()
        } else {
            (b.powf(1.0 - self.w) - a.powf(1.0 - self.w)) / (1.0 - self.w)
        };
        self.gd_n0 * N0 * integral
    }

    /// The profile's RMS height over the band, m.
    pub fn rms(&self) -> f64 {
        self.variance().sqrt()
    }

    /// The ISO 8608 class whose range (half to twice its geometric mean) holds `gd_n0`, if any.
    pub fn nearest_class(&self) -> Option<RoadClass> {
        RoadClass::ALL.iter().copied().find(|c| {
            let g = c.gd_n0();
            self.gd_n0 >= g / 2.0 && self.gd_n0 < g * 2.0
        })
    }
}

/// How to lay out a generated profile.
///
/// ```
/// let o = halfcar_core::road::ProfileOptions::default();
/// assert_eq!((o.length, o.dx, o.seed, o.lead_in), (2000.0, 0.02, 1, 10.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ProfileOptions {
    /// Length of road generated, m (from x = 0; the height is held after it).
    pub length: f64,
    /// Sampling step, m.
    pub dx: f64,
    /// Seed of the random phases: the same seed gives the same road.
    pub seed: u64,
    /// Length over which the profile fades in from 0 (raised cosine), m, so that a vehicle at rest
    /// on a flat road at x <= 0 meets it without a jump.
    pub lead_in: f64,
}

impl Default for ProfileOptions {
    fn default() -> Self {
        ProfileOptions {
            length: 2000.0,
            dx: 0.02,
            seed: 1,
            lead_in: 10.0,
        }
    }
}

/// The most samples a generated profile may have.
pub const MAX_SAMPLES: usize = 1 << 24;

/// A seeded random road with an ISO 8608 PSD.
///
/// The profile is `z(x) = Σ_k A_k cos(2π n_k x + φ_k)` over the harmonics `n_k = k / L_p` of the
/// band (`L_p` >= `length`, a power of two times `dx`), with `A_k = √(2 Gd(n_k) / L_p)` and phases
/// `φ_k` uniform on [0, 2π) from the seed, evaluated at `x = j dx` by one inverse FFT, faded in
/// over `lead_in`, flat (0) before x = 0 and held after `length`.
///
/// ```
/// use halfcar_core::road::{Iso8608Road, ProfileOptions, Road, RoadClass, RoadPsd};
/// let opts = ProfileOptions { length: 500.0, ..Default::default() };
/// let a = Iso8608Road::generate(RoadPsd::class(RoadClass::C), opts).unwrap();
/// let b = Iso8608Road::generate(RoadPsd::class(RoadClass::C), opts).unwrap();
/// assert_eq!(a.height(123.45), b.height(123.45)); // reproducible from the seed
/// assert_eq!(a.height(-1.0), 0.0);
/// assert!(a.is_piecewise_linear());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Iso8608Road {
    psd: RoadPsd,
    options: ProfileOptions,
    profile: Sampled,
}

impl Iso8608Road {
    /// Generates the profile of `psd` laid out by `options`.
    pub fn generate(psd: RoadPsd, options: ProfileOptions) -> Result<Self, RoadError> {
        let psd = psd.validated()?;
        let length = positive("length", options.length, "m")?;
        let dx = positive("dx", options.dx, "m")?;
        non_negative("lead", options.lead_in, "m")?;
        // A fade-in as long as the road leaves none of it at the roughness asked for (lead=1e100
        // gave a road identically 0, still called class C).
        if options.lead_in >= length {
            let allowed = format!("< length = {} m, the road faded in", Num(length));
            return Err(OutOfRange::new("lead", options.lead_in, allowed).into());
        }
        // Compared as f64: length / dx can be far past usize (length=1e300 or dx=1e-300).
        let intervals = (length / dx).ceil();
        if intervals.is_nan() || intervals >= MAX_SAMPLES as f64 {
            return Err(OutOfRange::new(
                "length",
                length,
                format!(
                    "at most {} samples of dx = {} m, i.e. length <= {} m",
                    MAX_SAMPLES,
                    crate::error::Num(dx),
                    crate::error::Num((MAX_SAMPLES - 1) as f64 * dx)
                ),
            )
            .into());
        }
        // The band must be one the profile can hold: wavelengths down to 1/nmax need at least
        // two samples each (Nyquist), and the longest, 1/nmin, must fit in the record. Past
        // either, the harmonics are silently dropped (dx = 1000 m gave a road identically 0,
        // still called class C).
        let nyquist = 0.5 / dx;
        if psd.n_max > nyquist {
            return Err(OutOfRange::new(
                "nmax",
                psd.n_max,
                format!(
                    "<= 1/(2 dx) = {} cycle/m, the shortest wavelength that samples dx = {} m apart can hold (lower dx to {} m or less, or nmax)",
                    crate::error::Num::sig(nyquist, 4),
                    crate::error::Num(dx),
                    crate::error::Num::sig(0.5 / psd.n_max, 4)
                ),
            )
            .into());
        }
        if psd.n_min * length < 1.0 {
            return Err(OutOfRange::new(
                "nmin",
                psd.n_min,
                format!(
                    ">= 1/length = {} cycle/m, the longest wavelength a road of length = {} m holds (raise length to {} m or more, or nmin)",
                    crate::error::Num::sig(1.0 / length, 4),
                    crate::error::Num(length),
                    crate::error::Num::sig(1.0 / psd.n_min, 4)
                ),
            )
            .into());
        }
        let samples = intervals as usize + 1;
        let n = samples.next_power_of_two().max(16);
        let period = n as f64 * dx;
        // The profile is a sum of harmonics k / period: a band between two of them holds none,
        // and the road would be identically 0 and still called rough (nmin = 1, nmax = 1.0001
        // over 300 m gave a_w = 0 beside a prediction of 1.55 m/s²).
        let first = (psd.n_min * period).ceil().max(1.0);
        let last = (psd.n_max * period).floor().min((n / 2 - 1) as f64);
        if first > last {
            return Err(OutOfRange::new(
                "nmax",
                psd.n_max,
                format!(
                    "a band nmin..nmax = {}..{} cycle/m holding at least one harmonic of the generated record, which are 1/{} m = {} cycle/m apart (raise length to {} m or more, or widen the band)",
                    Num(psd.n_min),
                    Num(psd.n_max),
                    Num(period),
                    Num::sig(1.0 / period, 4),
                    Num::sig(1.0 / (psd.n_max - psd.n_min), 4)
                ),
            )
            .into());
        }
        let mut rng = crate::rng::SplitMix64::new(options.seed);
        let mut spectrum = vec![Complex::new(0.0, 0.0); n];
        for (k, slot) in spectrum.iter_mut().enumerate().take(n / 2).skip(1) {
            // One phase per harmonic, drawn whether or not the harmonic is in the band, so a
            // harmonic's phase depends only on the seed and k.
            let phase = 2.0 * PI * rng.uniform();
            let nk = k as f64 / period;
            let g = psd.gd(nk);
            if g > 0.0 {
                *slot = Complex::from_polar((2.0 * g / period).sqrt(), phase);
            }
        }
        fft(&mut spectrum, Direction::Inverse);
        let x: Vec<f64> = (0..samples).map(|j| j as f64 * dx).collect();
        let z: Vec<f64> = x
            .iter()
            .zip(&spectrum)
            .map(|(&x, s)| {
                let fade = if x < options.lead_in {
                    0.5 - 0.5 * (PI * x / options.lead_in).cos()
                } else {
                    1.0
                };
                s.re * fade
            })
            .collect();
        let profile = Sampled::new(x, z)?;
        Ok(Iso8608Road {
            psd,
            options: ProfileOptions {
                length,
                dx,
                ..options
            },
            profile,
        })
    }

    /// The PSD the profile was generated from.
    pub fn psd(&self) -> &RoadPsd {
        &self.psd
    }

    /// How it was laid out.
    pub fn options(&self) -> &ProfileOptions {
        &self.options
    }

    /// The samples.
    pub fn profile(&self) -> &Sampled {
        &self.profile
    }
}

impl Road for Iso8608Road {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("shortest wavelength 1/nmax", 1.0 / self.psd.n_max))
    }
    fn name(&self) -> String {
        let class = self
            .psd
            .nearest_class()
            .map(|c| format!("class {c:?}, "))
            .unwrap_or_default();
        format!(
            "iso8608({class}Gd(n0)={} m^3, w={}, {} m, seed {})",
            Num::sig(self.psd.gd_n0, 4),
            Num(self.psd.w),
            Num(self.options.length),
            self.options.seed
        )
    }
    fn breakpoints(&self) -> &[f64] {
        self.profile.breakpoints()
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        self.profile.piece_height(piece, x)
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        self.profile.piece_is_flat(piece)
    }
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        self.profile.pieces_behind(front, lags, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_its_reference_stream() {
        // First outputs for seed 1234567 of the reference implementation.
        let mut r = crate::rng::SplitMix64::new(1234567);
        assert_eq!(r.next_u64(), 6457827717110365317);
        assert_eq!(r.next_u64(), 3203168211198807973);
    }

    #[test]
    fn the_profile_variance_is_the_psd_integral() {
        let psd = RoadPsd::class(RoadClass::D);
        let road = Iso8608Road::generate(
            psd,
            ProfileOptions {
                length: 4000.0,
                lead_in: 0.0,
                ..Default::default()
            },
        )
        .unwrap();
        let z = road.profile().heights();
        let ms = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
        // Deterministic amplitudes: the variance over the period is exact; over 4000 of its
        // 5243 m it is close.
        assert!(
            (ms / psd.variance() - 1.0).abs() < 0.15,
            "{ms} vs {}",
            psd.variance()
        );
    }
}
