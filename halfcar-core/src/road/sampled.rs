use super::{Road, RoadError, pieces_from_hints};
use crate::check::{OutOfRange, finite};
use crate::error::Num;

/// A measured profile: heights at strictly increasing positions, linear between them, held flat
/// at the first height before the first point and at the last height after the last.
///
/// ```
/// use halfcar_core::road::{Road, Sampled};
/// let r = Sampled::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.02, -0.02]).unwrap();
/// assert_eq!(r.height(2.0), 0.0);
/// assert_eq!(r.height(10.0), -0.02);
/// assert!(Sampled::new(vec![0.0, 0.0], vec![0.0, 1.0]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Sampled {
    x: Vec<f64>,
    z: Vec<f64>,
}

impl Sampled {
    /// A profile through the points `(x[k], z[k])` (m): at least two, finite, x strictly increasing.
    pub fn new(x: Vec<f64>, z: Vec<f64>) -> Result<Self, RoadError> {
        if x.len() != z.len() || x.len() < 2 {
            let found = x.len().min(z.len()) as f64;
            return Err(OutOfRange::new("points", found, "at least 2 (x, z) pairs").into());
        }
        let point = |index, range| RoadError::Point { index, range };
        for k in 0..x.len() {
            finite("x", x[k], "m").map_err(|r| point(k, r))?;
            finite("z", z[k], "m").map_err(|r| point(k, r))?;
            if k > 0 && x[k] <= x[k - 1] {
                let allowed = format!("strictly greater than x[{}] = {} m", k, x[k - 1]);
                return Err(point(k, OutOfRange::new("x", x[k], allowed)));
            }
        }
        Ok(Sampled { x, z })
    }

    /// Positions of the points, m.
    pub fn positions(&self) -> &[f64] {
        &self.x
    }

    /// Heights of the points, m.
    pub fn heights(&self) -> &[f64] {
        &self.z
    }
}

impl Road for Sampled {
    fn name(&self) -> String {
        format!(
            "sampled({} points, x={}..{} m)",
            self.x.len(),
            Num::sig(self.x[0], 4),
            Num::sig(self.x[self.x.len() - 1], 4)
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.x
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        let n = self.x.len();
        if piece == 0 {
            self.z[0]
        } else if piece >= n {
            self.z[n - 1]
        } else {
            let (x0, x1) = (self.x[piece - 1], self.x[piece]);
            let (z0, z1) = (self.z[piece - 1], self.z[piece]);
            z0 + (z1 - z0) * (x - x0) / (x1 - x0)
        }
    }
    fn is_piecewise_linear(&self) -> bool {
        true
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        let n = self.x.len();
        piece == 0 || piece >= n || self.z[piece - 1] == self.z[piece]
    }
    /// Between look-ups a wheel moves on by a piece or so of a long profile, so each wheel is
    /// tried on its last piece and the next before the binary search (`pieces_from_hints`);
    /// a profile of 10⁵ points had the search at a third of a verification run.
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        pieces_from_hints(&self.x, front, lags, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_from_any_hint_are_those_of_piece_at() {
        let x: Vec<f64> = (0..50).map(|k| k as f64 * 0.5).collect();
        let road = Sampled::new(x.clone(), x.iter().map(|v| v.sin()).collect()).unwrap();
        let lags = [0.0, 1.3, 7.9];
        for front in [-1.0, 0.0, 0.25, 0.5, 3.1, 12.0, 24.5, 30.0, f64::NAN] {
            for hint in [0, 1, 5, 30, 49, 50] {
                let mut out = [hint; 3];
                road.pieces_behind(front, &lags, &mut out);
                for (p, lag) in out.iter().zip(lags) {
                    assert_eq!(*p, road.piece_at(front - lag), "front {front}, hint {hint}");
                }
            }
        }
    }
}
