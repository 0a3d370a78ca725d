//! The ramp: a linear rise (or fall) to a new level, and its builder.

use super::place::placed;
use super::{Road, RoadError};
use crate::check::{finite, positive};
use crate::error::Num;

/// A ramp rising (or falling) by `height` m over `length` m from `x0` m, flat after.
///
/// ```
/// use halfcar_core::road::{Ramp, Road};
/// let r = Ramp::builder().height(0.2).length(4.0).at_distance(10.0).unwrap();
/// assert_eq!(r.height(12.0), 0.1);
/// assert_eq!(r.height(20.0), 0.2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Ramp {
    height: f64,
    length: f64,
    at: [f64; 2],
}

/// The shape of a [`Ramp`] before it is placed; defaults are the road spec's (`ramp`:
/// `h = 0.1` m over `length = 1` m).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
pub struct RampBuilder {
    height: f64,
    length: f64,
}

impl Default for RampBuilder {
    fn default() -> Self {
        RampBuilder {
            height: 0.1,
            length: 1.0,
        }
    }
}

impl Ramp {
    /// A ramp of the spec's defaults, to set and then place.
    pub fn builder() -> RampBuilder {
        RampBuilder::default()
    }
}

impl RampBuilder {
    /// Rise, m (finite; negative falls; spec `h`).
    pub fn height(mut self, height: f64) -> Self {
        self.height = height;
        self
    }

    /// Length of the slope, m (finite, > 0).
    pub fn length(mut self, length: f64) -> Self {
        self.length = length;
        self
    }

    pub(super) fn check(&self) -> Result<(), RoadError> {
        finite("h", self.height, "m")?;
        positive("length", self.length, "m")?;
        Ok(())
    }

    fn build(self, x0: f64) -> Ramp {
        Ramp {
            height: self.height,
            length: self.length,
            at: [x0, x0 + self.length],
        }
    }
}
placed!(RampBuilder => Ramp);

impl Road for Ramp {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("ramp length", self.length))
    }
    fn name(&self) -> String {
        format!(
            "ramp(h={} m, length={} m, x={} m)",
            Num(self.height),
            Num(self.length),
            Num::sig(self.at[0], 3)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        match piece {
            0 => 0.0,
            1 => self.height * (x - self.at[0]) / self.length,
            _ => self.height,
        }
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        piece != 1
    }
}
