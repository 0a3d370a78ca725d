//! The half-round: a semicircle standing on flat ground, the standard obstacle of the
//! shock-limited speed (the CRG set `halfround_{2..30}in`), and its builder.

use super::place::placed;
use super::{Road, RoadError};
use crate::check::positive;
use crate::error::Num;

/// A semicircle of radius `h` m standing on flat ground from `x0` m:
/// `z = sqrt(h² - (s - h)²)` for `s = x - x0` in `0..2h`, 0 elsewhere.
///
/// Its slope is vertical where it starts and ends: a point contact meets it as a wall, a tyre
/// ([`Envelope`](super::Envelope)) rolls over it.
///
/// ```
/// use halfcar_core::road::{HalfRound, Road};
/// let r = HalfRound::builder().height(0.254).at_distance(10.0).unwrap();
/// assert_eq!(r.breakpoints(), &[10.0, 10.508]);
/// assert!((r.height(10.254) - 0.254).abs() < 1e-15); // the crest
/// assert_eq!((r.height(10.0), r.height(10.508), r.height(12.0)), (0.0, 0.0, 0.0));
/// assert_eq!(r.shortest_feature(), Some(("half-round length", 0.508)));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HalfRound {
    height: f64,
    at: [f64; 2],
}

/// The shape of a [`HalfRound`] before it is placed; the default is the road spec's
/// (`halfround`: `h = 0.1` m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
pub struct HalfRoundBuilder {
    height: f64,
}

impl Default for HalfRoundBuilder {
    fn default() -> Self {
        HalfRoundBuilder { height: 0.1 }
    }
}

impl HalfRound {
    /// A half-round of the spec's default, to set and then place.
    ///
    /// ```
    /// use halfcar_core::road::{HalfRound, Road};
    /// let r = HalfRound::builder().height(0.2).at_time(1.0, 10.0).unwrap();
    /// assert_eq!(r.breakpoints(), &[10.0, 10.4]);
    /// ```
    pub fn builder() -> HalfRoundBuilder {
        HalfRoundBuilder::default()
    }

    /// Radius, which is also the height, m (not `height`: [`Road::height`] is the profile).
    ///
    /// ```
    /// use halfcar_core::road::HalfRound;
    /// assert_eq!(HalfRound::builder().at_distance(0.0).unwrap().radius(), 0.1);
    /// ```
    pub fn radius(&self) -> f64 {
        self.height
    }
}

impl HalfRoundBuilder {
    /// Height, which is also the radius, m (finite, > 0; spec `h`).
    pub fn height(mut self, height: f64) -> Self {
        self.height = height;
        self
    }

    pub(super) fn check(&self) -> Result<(), RoadError> {
        positive("h", self.height, "m")?;
        Ok(())
    }

    fn build(self, x0: f64) -> HalfRound {
        HalfRound {
            height: self.height,
            at: [x0, x0 + 2.0 * self.height],
        }
    }
}
placed!(HalfRoundBuilder => HalfRound);

impl Road for HalfRound {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("half-round length", 2.0 * self.height))
    }
    fn name(&self) -> String {
        format!(
            "halfround(h={} m, x={} m)",
            Num(self.height),
            Num::sig(self.at[0], 3)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        if piece == 1 {
            // h² - (s - h)² as s (2h - s): exactly 0 at both feet, no cancellation near them.
            let s = x - self.at[0];
            (s * (2.0 * self.height - s)).max(0.0).sqrt()
        } else {
            0.0
        }
    }
    fn is_piecewise_linear(&self) -> bool {
        false
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        piece != 1
    }
    fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
        (piece == 1).then(|| [self.at[0] + self.height, 0.0, self.height])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(r: &HalfRound, x: f64) -> f64 {
        let (h, c) = (r.height, r.at[0] + r.height);
        if (r.at[0]..=r.at[1]).contains(&x) {
            (h * h - (x - c) * (x - c)).max(0.0).sqrt()
        } else {
            0.0
        }
    }

    #[test]
    fn the_profile_is_the_semicircle_and_level_ground_around_it() {
        for (h, x0) in [(0.0508, 0.0), (0.254, 10.0), (0.762, -3.3), (1e-4, 1e3)] {
            let r = HalfRound::builder().height(h).at_distance(x0).unwrap();
            assert_eq!(r.height(x0), 0.0, "start");
            assert_eq!(r.height(x0 + 2.0 * h), 0.0, "end");
            // Positions are rounded to the ulp of x0; near the feet the slope is vertical, so
            // a rounding δ of s moves z by up to sqrt(2 h δ).
            let tol = (4.0 * h * f64::EPSILON * (x0.abs() + 2.0 * h)).sqrt() + 1e-15;
            assert!((r.height(x0 + h) - h).abs() <= 4.0 * f64::EPSILON * (x0.abs() + h));
            for k in 0..=200 {
                let s = 2.0 * h * k as f64 / 200.0;
                let z = r.height(x0 + s);
                assert!((z - circle(&r, x0 + s)).abs() <= tol, "s = {s}");
                // Symmetric about the crest (to the rounding of x0 + s).
                let mirror = r.piece_height(1, x0 + 2.0 * h - s);
                assert!((z - mirror).abs() <= tol, "s = {s}");
                // On the circle: (s - h)² + z² = h².
                let on = (s - h).powi(2) + z * z;
                assert!((on - h * h).abs() <= 1e-12 * h.max(1.0), "s = {s}");
            }
            for x in [x0 - 1.0, x0 - 1e-9, x0 + 2.0 * h + 1e-9, x0 + 5.0] {
                assert_eq!(r.height(x), 0.0, "outside at {x}");
            }
        }
    }

    #[test]
    fn pieces_and_flags() {
        let r = HalfRound::builder().height(0.3).at_distance(2.0).unwrap();
        assert!(!r.is_piecewise_linear());
        assert!(r.piece_is_flat(0) && !r.piece_is_flat(1) && r.piece_is_flat(2));
        assert_eq!(r.name(), "halfround(h=0.3 m, x=2 m)");
        // The formula of the arc a little outside it stays finite (the integrators use it so).
        assert_eq!(r.piece_height(1, 1.999), 0.0);
        assert_eq!(r.piece_height(1, 2.601), 0.0);
    }

    #[test]
    fn heights_that_are_not_positive_and_finite_are_refused() {
        for h in [0.0, -0.1, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let e = HalfRound::builder().height(h).at_distance(0.0).unwrap_err();
            assert!(
                matches!(e, RoadError::OutOfRange(ref r) if r.field == "h"),
                "{e}"
            );
        }
    }
}
