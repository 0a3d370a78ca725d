//! The half-sine bump, and its builder.

use super::place::placed;
use super::{Road, RoadError};
use crate::check::{finite, positive};
use crate::error::Num;

/// A half-sine bump of `height` m and `length` m starting at `x0` m: `h sin(π (x - x0) / L)`.
///
/// ```
/// use halfcar_core::road::{HalfSineBump, Road};
/// let b = HalfSineBump::builder().height(0.1).length(2.0).at_distance(5.0).unwrap();
/// assert!((b.height(6.0) - 0.1).abs() < 1e-15);
/// assert_eq!(b.height(8.0), 0.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HalfSineBump {
    height: f64,
    length: f64,
    at: [f64; 2],
}

/// The shape of a [`HalfSineBump`] before it is placed; defaults are the road spec's (`bump`:
/// `h = 0.1` m, `length = 0.5` m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
pub struct HalfSineBumpBuilder {
    height: f64,
    length: f64,
}

impl Default for HalfSineBumpBuilder {
    fn default() -> Self {
        HalfSineBumpBuilder {
            height: 0.1,
            length: 0.5,
        }
    }
}

impl HalfSineBump {
    /// A bump of the spec's defaults, to set and then place.
    pub fn builder() -> HalfSineBumpBuilder {
        HalfSineBumpBuilder::default()
    }
}

impl HalfSineBumpBuilder {
    /// Height, m (finite; negative is a dip; spec `h`).
    pub fn height(mut self, height: f64) -> Self {
        self.height = height;
        self
    }

    /// Length along the road, m (finite, > 0).
    pub fn length(mut self, length: f64) -> Self {
        self.length = length;
        self
    }

    pub(super) fn check(&self) -> Result<(), RoadError> {
        finite("h", self.height, "m")?;
        positive("length", self.length, "m")?;
        Ok(())
    }

    fn build(self, x0: f64) -> HalfSineBump {
        HalfSineBump {
            height: self.height,
            length: self.length,
            at: [x0, x0 + self.length],
        }
    }
}
placed!(HalfSineBumpBuilder => HalfSineBump);

impl Road for HalfSineBump {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("bump length", self.length))
    }
    fn name(&self) -> String {
        format!(
            "bump(h={} m, length={} m, x={} m)",
            Num(self.height),
            Num(self.length),
            Num::sig(self.at[0], 3)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        if piece == 1 {
            self.height * (core::f64::consts::PI * (x - self.at[0]) / self.length).sin()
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
}
