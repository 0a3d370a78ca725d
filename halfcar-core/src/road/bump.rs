//! The half-sine bump, and its builder.

use super::Road;
use super::place::height_over_length;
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

height_over_length!(HalfSineBump, HalfSineBumpBuilder, spec "bump", length 0.5, height: "Height, m (finite; negative is a dip; spec `h`).");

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
