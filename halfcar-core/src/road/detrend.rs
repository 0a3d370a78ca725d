//! Terrain roughness as the field measures it: the RMS of the elevation profile after its trend
//! (a moving average over a baseline length) is removed.
//!
//! Ride-limited speed curves (the US Army Waterways Experiment Station's ride tests behind the
//! NATO Reference Mobility Model, NRMM II, Ahlvin & Haley 1992) give the terrain's roughness as the
//! RMS elevation of the *detrended* profile, not the RMS over every wavelength: a long swell
//! that the vehicle follows without feeling it is trend, not roughness. Removing a centred
//! moving average of length `L` is a high-pass filter with the gain `1 - sinc(n L)` at `n`
//! cycle/m (`sinc(y) = sin(π y)/(π y)`), so a profile of PSD `Gd(n)` keeps the variance
//! `∫ Gd(n) (1 - sinc(n L))² dn`. For `Gd = Gd(n0) (n/n0)^-2` on `0..∞` that is
//! `Gd(n0) n0² π² L / 6`.

use super::{RoadError, RoadPsd};
use crate::check::{OutOfRange, positive};

/// The baseline over which halfcar removes the trend by default, m. A choice, stated wherever it
/// is used: the NRMM practice removes the long-wavelength trend before taking the RMS, and 10 m
/// (about two wheelbases of the Table 1 vehicles) leaves the wavelengths that pitch and bounce
/// the hull while removing the swells it follows.
pub const DETREND_BASELINE: f64 = 10.0;

/// `1 - sin(π y)/(π y)`, accurate near 0 where the difference cancels.
fn one_minus_sinc(y: f64) -> f64 {
    let x = core::f64::consts::PI * y;
    if x.abs() < 1e-3 {
        let x2 = x * x;
        x2 / 6.0 - x2 * x2 / 120.0
    } else {
        1.0 - x.sin() / x
    }
}

/// The RMS height of the profile `heights` (m, sampled every `dx` m) after removing its centred
/// moving average over `baseline` m (`2m + 1` samples, `m = round(baseline / (2 dx))`), taken where
/// the whole window lies inside the profile.
///
/// ```
/// use halfcar_core::road::detrended_rms;
/// // A sinusoid of 1 m wavelength, 100 samples a period: the 3.01 m window averages it to
/// // almost nothing, so nearly all of its RMS A/√2 stays.
/// let z: Vec<f64> = (0..10_301).map(|i| 0.02 * (2.0 * std::f64::consts::PI * i as f64 / 100.0).sin()).collect();
/// let rms = detrended_rms(&z, 0.01, 3.0).unwrap();
/// assert!((rms - 0.02 / 2f64.sqrt()).abs() < 0.02 * 0.01);
/// // A straight slope is all trend.
/// let slope: Vec<f64> = (0..1000).map(|i| 0.01 * i as f64).collect();
/// assert!(detrended_rms(&slope, 0.1, 5.0).unwrap() < 1e-12);
/// ```
pub fn detrended_rms(heights: &[f64], dx: f64, baseline: f64) -> Result<f64, RoadError> {
    let dx = positive("dx", dx, "m")?;
    let baseline = positive("baseline", baseline, "m")?;
    let m = (baseline / (2.0 * dx)).round().max(1.0) as usize;
    let window = 2 * m + 1;
    if heights.len() < window + 1 {
        let allowed = format!(
            "longer than the detrending baseline of {} samples (m)",
            window + 1
        );
        return Err(OutOfRange::new("profile length", heights.len() as f64 * dx, allowed).into());
    }
    // A running sum over the window: O(n), and the residual stays small against the heights.
    let mut sum: f64 = heights[..window].iter().sum();
    let mut squares = 0.0;
    let count = heights.len() - window + 1;
    for i in 0..count {
        if i > 0 {
            sum += heights[i + window - 1] - heights[i - 1];
        }
        let r = heights[i + m] - sum / window as f64;
        squares += r * r;
    }
    Ok((squares / count as f64).sqrt())
}

impl RoadPsd {
    /// The variance, m², that a profile of this PSD keeps after a centred moving average over
    /// `baseline` m (> 0) is removed: `∫ Gd(n) (1 - sinc(n baseline))² dn` over the band
    /// (the moving average passes `sinc(n baseline)` of each wavenumber; see [`detrended_rms`]),
    /// by Simpson's rule in `ln n`.
    ///
    /// ```
    /// use halfcar_core::road::RoadPsd;
    /// // w = 2 over a band wide enough to be 0..∞: Gd(n0) n0² π² L / 6.
    /// let psd = RoadPsd { gd_n0: 1e-4, w: 2.0, n_min: 1e-6, n_max: 1e4 };
    /// let closed = 1e-4 * 0.01 * std::f64::consts::PI.powi(2) * 10.0 / 6.0;
    /// assert!((psd.detrended_variance(10.0) / closed - 1.0).abs() < 1e-4);
    /// // A long baseline removes nothing, a short one nearly everything.
    /// let c = RoadPsd::class(halfcar_core::road::RoadClass::C);
    /// assert!((c.detrended_variance(1e6) / c.variance() - 1.0).abs() < 1e-3);
    /// assert!(c.detrended_variance(0.01) < 1e-3 * c.variance());
    /// ```
    pub fn detrended_variance(&self, baseline: f64) -> f64 {
        let (a, b) = (self.n_min.ln(), self.n_max.ln());
        // Enough points per decade for the PSD and per oscillation of the sinc (period 1/L).
        let oscillations = (self.n_max - self.n_min) * baseline;
        let intervals = ((b - a) * 400.0 + 24.0 * oscillations)
            .ceil()
            .clamp(200.0, 2e6) as usize;
        let intervals = intervals + intervals % 2;
        let h = (b - a) / intervals as f64;
        let f = |u: f64| {
            let n = u.exp();
            let g = one_minus_sinc(n * baseline);
            self.gd(n) * g * g * n
        };
        let mut s = f(a) + f(b);
        for k in 1..intervals {
            s += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    /// The RMS height, m, of a profile of this PSD after its trend over `baseline` m is removed
    /// (the square root of [`RoadPsd::detrended_variance`]).
    pub fn detrended_rms(&self, baseline: f64) -> f64 {
        self.detrended_variance(baseline).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{Iso8608Road, ProfileOptions, RoadClass};

    /// A sampled sinusoid through a window of `2m + 1` samples keeps the amplitude
    /// `A (1 - D)` with `D = sin((2m+1) π dx/λ) / ((2m+1) sin(π dx/λ))` (the discrete
    /// moving average's gain), so its detrended RMS is `A |1 - D| / √2` over whole periods.
    #[test]
    fn a_sinusoid_keeps_its_closed_form_share() {
        let (a, lambda, dx, m): (f64, f64, f64, usize) = (0.03, 2.0, 0.01, 60);
        let per = (lambda / dx).round() as usize;
        let window = 2 * m + 1;
        // 50 whole periods where the window fits, so the mean square is exactly half the
        // amplitude squared.
        let n = 50 * per + window - 1;
        let z: Vec<f64> = (0..n)
            .map(|i| a * (2.0 * std::f64::consts::PI * i as f64 * dx / lambda).sin())
            .collect();
        let got = detrended_rms(&z, dx, (2 * m) as f64 * dx).unwrap();
        let t = std::f64::consts::PI * dx / lambda;
        let d = (window as f64 * t).sin() / (window as f64 * t.sin());
        let want = a * (1.0 - d).abs() / 2f64.sqrt();
        assert!((got - want).abs() < 1e-12 * a, "{got} vs {want}");
        // And the continuous gain 1 - sinc(L/λ) is what the PSD form uses; here they agree to
        // the sampling's order.
        let cont = a * one_minus_sinc(window as f64 * dx / lambda) / 2f64.sqrt();
        assert!((got - cont).abs() < 1e-3 * a, "{got} vs {cont}");
    }

    /// The profile measure and the PSD measure of one random road agree to its statistical
    /// spread: 20 km of class D, detrended over 10 m.
    #[test]
    fn a_generated_road_detrends_as_its_psd_says() {
        let psd = RoadPsd::class(RoadClass::D);
        let road = Iso8608Road::generate(
            psd,
            ProfileOptions {
                length: 20_000.0,
                lead_in: 0.0,
                ..Default::default()
            },
        )
        .unwrap();
        let z = road.profile().heights();
        let dx = road.options().dx;
        let from_profile = detrended_rms(z, dx, DETREND_BASELINE).unwrap();
        let from_psd = psd.detrended_rms(DETREND_BASELINE);
        assert!(
            (from_profile / from_psd - 1.0).abs() < 0.05,
            "{from_profile} m vs {from_psd} m"
        );
        // Detrending removes most of the variance of a w = 2 road over ISO 8608's band.
        assert!(from_psd < 0.5 * psd.rms(), "{from_psd} vs {}", psd.rms());
    }

    #[test]
    fn a_profile_shorter_than_the_baseline_is_refused() {
        assert!(detrended_rms(&[0.0; 10], 1.0, 20.0).is_err());
        assert!(detrended_rms(&[0.0; 100], 0.0, 20.0).is_err());
    }
}
