//! The ramp: a linear rise (or fall) to a new level, and its builder.

use super::Road;
use super::place::height_over_length;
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

height_over_length!(Ramp, RampBuilder, spec "ramp", length 1.0, height: "Rise, m (finite; negative falls; spec `h`).");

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
