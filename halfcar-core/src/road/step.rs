use super::{Road, RoadError};
use crate::check::finite;
use crate::error::Num;

/// A step of height `h` (m) at `x0` (m): the paper's bump, eq. 5.
///
/// ```
/// use halfcar_core::road::{Road, Step};
/// // The paper's input: h = 0.1 m met by the front wheel at t = 1 s, here at 40 km/h.
/// let v = 40.0 / 3.6;
/// let s = Step::new(0.1, v * 1.0).unwrap();
/// assert_eq!(s.height(v), 0.1);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    height: f64,
    at: [f64; 1],
}

impl Step {
    /// A step of `height` m (either sign) at `x0` m.
    pub fn new(height: f64, x0: f64) -> Result<Self, RoadError> {
        Ok(Step {
            height: finite("height", height, "m")?,
            at: [finite("x", x0, "m")?],
        })
    }
}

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
