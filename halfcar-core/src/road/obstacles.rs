//! Discrete obstacles: a cosine bump (smooth at both ends) and a pothole (a pit with sloped or
//! vertical walls).

use crate::error::Num;

use core::f64::consts::PI;

use super::place::{height_over_length, placed};
use super::{Road, RoadError};
use crate::check::{OutOfRange, finite, positive};

/// A cosine (haversine) bump of `height` m over `length` m from `x0` m:
/// `h/2 (1 - cos(2π (x - x0)/L))`, whose slope is zero where it starts and ends.
///
/// ```
/// use halfcar_core::road::{CosineBump, Road};
/// let b = CosineBump::builder().height(0.1).length(2.0).at_distance(5.0).unwrap();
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

height_over_length!(CosineBump, CosineBumpBuilder, spec "cosine", length 0.5, height: "Height, m (finite; negative is a dip; spec `h`).");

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
/// let p = Pothole::builder().depth(0.1).length(1.0).edge(0.1).at_distance(20.0).unwrap();
/// assert_eq!(p.breakpoints(), &[20.0, 20.1, 20.9, 21.0]);
/// assert_eq!(p.height(20.5), -0.1);
/// assert!((p.height(20.05) + 0.05).abs() < 1e-12);
/// // Walls longer than the pit:
/// let e = Pothole::builder().length(1.0).edge(0.6).at_distance(0.0).unwrap_err();
/// assert_eq!(e.to_string(), "road edge = 0.6: allowed range is 0 to length/2 = 0.5 m");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Pothole {
    depth: f64,
    length: f64,
    edge: f64,
    at: Vec<f64>,
}

/// The shape of a [`Pothole`] before it is placed; defaults are the road spec's (`pothole`:
/// `depth = 0.1` m, `length = 0.5` m, `edge = 0`: vertical walls).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
pub struct PotholeBuilder {
    depth: f64,
    length: f64,
    edge: f64,
}

impl Default for PotholeBuilder {
    fn default() -> Self {
        PotholeBuilder {
            depth: 0.1,
            length: 0.5,
            edge: 0.0,
        }
    }
}

impl Pothole {
    /// A pothole of the spec's defaults, to set and then place.
    pub fn builder() -> PotholeBuilder {
        PotholeBuilder::default()
    }
}

impl PotholeBuilder {
    /// Depth, m (finite, > 0: the pit goes down by it).
    pub fn depth(mut self, depth: f64) -> Self {
        self.depth = depth;
        self
    }

    /// Length from rim to rim, m (finite, > 0).
    pub fn length(mut self, length: f64) -> Self {
        self.length = length;
        self
    }

    /// Length each wall slopes over, m (0 <= 2 edge <= length; 0: vertical walls).
    pub fn edge(mut self, edge: f64) -> Self {
        self.edge = edge;
        self
    }

    pub(super) fn check(&self) -> Result<(), RoadError> {
        positive("depth", self.depth, "m")?;
        let length = positive("length", self.length, "m")?;
        let edge = finite("edge", self.edge, "m")?;
        if !(edge >= 0.0 && 2.0 * edge <= length) {
            let allowed = format!("0 to length/2 = {} m", length / 2.0);
            return Err(OutOfRange::new("edge", edge, allowed).into());
        }
        Ok(())
    }

    fn build(self, x0: f64) -> Pothole {
        let PotholeBuilder {
            depth,
            length,
            edge,
        } = self;
        let at = if edge > 0.0 && 2.0 * edge < length {
            vec![x0, x0 + edge, x0 + length - edge, x0 + length]
        } else if edge > 0.0 {
            vec![x0, x0 + edge, x0 + length]
        } else {
            vec![x0, x0 + length]
        };
        Pothole {
            depth,
            length,
            edge,
            at,
        }
    }
}
placed!(PotholeBuilder => Pothole);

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
