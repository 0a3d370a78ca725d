//! The step: the paper's input (eq. 5), and its builder.

use super::place::placed;
use super::{Road, RoadError};
use crate::check::finite;
use crate::error::Num;

/// A step of height `h` (m) at `x0` (m): the paper's bump, eq. 5.
///
/// Built by [`Step::builder`], placed by distance or by the time the front wheel meets it:
///
/// ```
/// use halfcar_core::{from_kmh, road::{Road, Step}};
/// // The paper's input: h = 0.1 m met by the front wheel at t = 1 s, here at 40 km/h.
/// let v = from_kmh(40.0);
/// let s = Step::builder().height(0.1).at_time(1.0, v).unwrap();
/// assert_eq!(s.breakpoints(), &[v]);
/// assert_eq!(s.height(v), 0.1);
/// assert_eq!(Step::builder().at_distance(v).unwrap(), s); // the same road
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    height: f64,
    at: [f64; 1],
}

/// The shape of a [`Step`] before it is placed; defaults are the road spec's (`step`:
/// `h = 0.1` m, the paper's).
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
pub struct StepBuilder {
    height: f64,
}

impl Default for StepBuilder {
    fn default() -> Self {
        StepBuilder { height: 0.1 }
    }
}

impl Step {
    /// A step of the spec's defaults, to set and then place.
    pub fn builder() -> StepBuilder {
        StepBuilder::default()
    }
}

impl StepBuilder {
    /// Height, m (finite, either sign: negative is a step down; spec `h`).
    pub fn height(mut self, height: f64) -> Self {
        self.height = height;
        self
    }

    pub(super) fn check(&self) -> Result<(), RoadError> {
        finite("h", self.height, "m")?;
        Ok(())
    }

    fn build(self, x0: f64) -> Step {
        Step {
            height: self.height,
            at: [x0],
        }
    }
}
placed!(StepBuilder => Step);

impl Road for Step {
    fn name(&self) -> String {
        format!(
            "step(h={} m, x={} m)",
            Num(self.height),
            Num::sig(self.at[0], 3)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, _x: f64) -> f64 {
        if piece == 0 { 0.0 } else { self.height }
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
    fn piece_is_flat(&self, _piece: usize) -> bool {
        true
    }
}
