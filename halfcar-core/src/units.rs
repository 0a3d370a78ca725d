//! The one unit convention: every library speed is m/s. km/h is how the paper and the CLI give
//! speeds and how reports name them (`speed_kmh`), so the two conversions live here, once.

/// Converts a speed in km/h (as the paper and the CLI give it) to m/s.
///
/// ```
/// assert_eq!(halfcar_core::from_kmh(36.0), 10.0);
/// ```
pub const fn from_kmh(speed_kmh: f64) -> f64 {
    speed_kmh / 3.6
}

/// A speed of `speed` m/s in km/h, as a report writes it: the km/h number the user gave back.
///
/// `from_kmh` then `* 3.6` is off by an ulp for most speeds (60 km/h comes back as
/// 60.00000000000001), which a report would print. Rounding to 12 significant digits removes
/// that error, a few ulps at most, and keeps every speed written with 12 digits or fewer exactly
/// as written; no speed a vehicle drives needs more.
///
/// ```
/// use halfcar_core::{from_kmh, units::report_kmh};
/// assert_eq!(from_kmh(60.0) * 3.6, 60.00000000000001);
/// assert_eq!(report_kmh(from_kmh(60.0)), 60.0);
/// assert_eq!(report_kmh(from_kmh(33.3)), 33.3);
/// assert_eq!(report_kmh(10.0), 36.0);
/// ```
pub fn report_kmh(speed: f64) -> f64 {
    if !speed.is_finite() || speed == 0.0 {
        return speed * 3.6;
    }
    // Through decimal text: the f64 nearest the 12-digit decimal, which arithmetic rounding
    // (scale, round, unscale) would miss by an ulp of its own.
    format!("{:.11e}", speed * 3.6)
        .parse()
        .expect("a formatted f64 parses")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_half_kmh_to_300_comes_back_as_given() {
        for k in 0..=600 {
            let v = k as f64 / 2.0;
            assert_eq!(report_kmh(from_kmh(v)), v, "{v} km/h");
        }
    }

    #[test]
    fn odd_speeds_and_non_finite_values_pass_through() {
        for v in [0.1, 0.25, 47.5, 99.99, 123.456789, 1e-3, 2e5] {
            assert_eq!(report_kmh(from_kmh(v)), v, "{v} km/h");
        }
        assert_eq!(report_kmh(-from_kmh(40.0)), -40.0);
        assert!(report_kmh(f64::NAN).is_nan());
        assert_eq!(report_kmh(f64::INFINITY), f64::INFINITY);
        assert_eq!(report_kmh(0.0), 0.0);
    }
}
