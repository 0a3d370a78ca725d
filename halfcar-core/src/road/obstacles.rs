//! Discrete obstacles: a cosine bump (smooth at both ends) and a pothole (a pit with sloped or
//! vertical walls).

use crate::error::Num;

use core::f64::consts::PI;

use super::{Road, RoadError};
use crate::check::{OutOfRange, finite, positive};

/// A cosine (haversine) bump of `height` m over `length` m from `x0` m:
/// `h/2 (1 - cos(2π (x - x0)/L))`, whose slope is zero where it starts and ends.
///
/// ```
/// use halfcar_core::road::{CosineBump, Road};
/// let b = CosineBump::new(0.1, 2.0, 5.0).unwrap();
/// assert!((b.height(6.0) - 0.1).abs() < 1e-15);
/// assert!(b.height(5.01) < 1e-4); // starts with zero slope
/// assert_eq!(b.height(7.5), 0.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CosineBump {
    height: f64,
    length: f64,
    at: [f64; 2],
}

impl CosineBump {
    /// A bump of `height` m (negative: a dip) and `length` m (> 0) starting at `x0` m.
    pub fn new(height: f64, length: f64, x0: f64) -> Result<Self, RoadError> {
        let x0 = finite("x", x0, "m")?;
        let length = positive("length", length, "m")?;
        Ok(CosineBump {
            height: finite("h", height, "m")?,
            length,
            at: [x0, x0 + length],
        })
    }
}

impl Road for CosineBump {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("bump length", self.length))
    }
    fn name(&self) -> String {
        format!(
            "cosine(h={} m, length={} m, x={} m)",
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
            0.5 * self.height * (1.0 - (2.0 * PI * (x - self.at[0]) / self.length).cos())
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

/// A pothole `depth` m deep and `length` m long from `x0` m, its walls sloping over `edge` m
/// each (0: vertical walls, two steps). Linear between its corners.
///
/// ```
/// use halfcar_core::road::{Pothole, Road};
/// let p = Pothole::new(0.1, 1.0, 0.1, 20.0).unwrap();
/// assert_eq!(p.breakpoints(), &[20.0, 20.1, 20.9, 21.0]);
/// assert_eq!(p.height(20.5), -0.1);
/// assert!((p.height(20.05) + 0.05).abs() < 1e-12);
/// assert!(Pothole::new(0.1, 1.0, 0.6, 0.0).is_err()); // walls longer than the pit
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Pothole {
    depth: f64,
    length: f64,
    edge: f64,
    at: Vec<f64>,
}

impl Pothole {
    /// A pit of `depth` m (> 0) and `length` m (> 0) whose walls slope over `edge` m
    /// (0 <= 2 edge <= length), starting at `x0` m.
    pub fn new(depth: f64, length: f64, edge: f64, x0: f64) -> Result<Self, RoadError> {
        let depth = positive("depth", depth, "m")?;
        let length = positive("length", length, "m")?;
        let x0 = finite("x", x0, "m")?;
        if !(edge.is_finite() && edge >= 0.0 && 2.0 * edge <= length) {
            let allowed = format!("0 to length/2 = {} m", length / 2.0);
            return Err(OutOfRange::new("edge", edge, allowed).into());
        }
        let at = if edge > 0.0 && 2.0 * edge < length {
            vec![x0, x0 + edge, x0 + length - edge, x0 + length]
        } else if edge > 0.0 {
            vec![x0, x0 + edge, x0 + length]
        } else {
            vec![x0, x0 + length]
        };
        Ok(Pothole {
            depth,
            length,
            edge,
            at,
        })
    }
}

impl Road for Pothole {
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("pothole length", self.length))
    }
    fn name(&self) -> String {
        format!(
            "pothole(depth={} m, length={} m, edge={} m, x={} m)",
            Num(self.depth),
            Num(self.length),
            Num(self.edge),
            Num::sig(self.at[0], 3)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        let last = self.at.len();
        if piece == 0 || piece >= last {
            return 0.0;
        }
        if self.edge == 0.0 {
            return -self.depth;
        }
        let (x0, x1) = (self.at[0], self.at[last - 1]);
        match piece {
            1 => -self.depth * (x - x0) / self.edge,
            p if p == last - 1 => -self.depth * (x1 - x) / self.edge,
            _ => -self.depth,
        }
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        let last = self.at.len();
        self.edge == 0.0 || piece == 0 || piece >= last || (piece != 1 && piece != last - 1)
    }
}
