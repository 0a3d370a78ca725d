//! Each wheel on a road of its own (wheel i sees road i), as one [`Road`]: what wheels with
//! different tyre radii need (each axle's [`Envelope`](super::Envelope) of one road), through
//! the [`Excitation`](super::Excitation) that every integrator already uses.

use super::{Road, RoadError};
use crate::check::OutOfRange;

/// Wheel `i` (0-based, front first) on road `i`: one road per wheel, seen by the integrators as
/// one road.
///
/// The integrators meet a road only through [`Road::pieces_behind`] and
/// [`Road::piece_heights_behind`], called with every wheel in order: here wheel `i` looks up
/// its piece on road `i`, and the piece is numbered globally (road `i`'s pieces come after those
/// of the roads before it), so [`Road::piece_height`], [`Road::piece_is_flat`] and the rest
/// answer for the right road. Its [`breakpoints`](Road::breakpoints) are the sorted union of all
/// roads', so that no step straddles any wheel's breakpoint (a wheel is stopped at the others'
/// too, which is harmless). Asked without a wheel ([`Road::piece_at`], [`Road::height`]), it
/// answers with the front wheel's road.
///
/// ```
/// use halfcar_core::road::{Envelope, Excitation, HalfRound, Road, WheelRoads};
/// let bump = HalfRound::builder().height(0.254).at_distance(10.0).unwrap();
/// let front = Envelope::new(&bump, 0.55).unwrap(); // a big front tyre
/// let rear = Envelope::new(&bump, 0.45).unwrap();
/// let (fz, rz) = (front.height(10.2), rear.height(10.2));
/// let wheels = WheelRoads::new(vec![Box::new(front), Box::new(rear)]).unwrap();
/// let v = 10.0;
/// let exc = Excitation::new(&wheels, v, &[2.0, 0.0]); // the rear wheel 2 m behind
/// let mut pieces = [0; 2];
/// let (tf, tr) = (10.2 / v, 12.2 / v); // each wheel at x = 10.2
/// exc.pieces(tf, tf, &mut pieces);
/// let mut z = [0.0; 2];
/// exc.heights(tf, &pieces, &mut z);
/// assert_eq!(z[0], fz);
/// exc.pieces(tr, tr, &mut pieces);
/// exc.heights(tr, &pieces, &mut z);
/// assert_eq!(z[1], rz);
/// ```
#[derive(Debug)]
pub struct WheelRoads {
    roads: Vec<Box<dyn Road>>,
    /// Road `i`'s pieces are `first[i]..first[i + 1]`.
    first: Vec<usize>,
    breaks: Vec<f64>,
}

impl WheelRoads {
    /// Wheel `i` on `roads[i]` (at least one road; as many as the vehicle has wheels when it
    /// runs).
    ///
    /// ```
    /// use halfcar_core::road::{Road, Step, WheelRoads};
    /// let a = Step::builder().at_distance(1.0).unwrap();
    /// let b = Step::builder().at_distance(2.0).unwrap();
    /// let w = WheelRoads::new(vec![Box::new(a), Box::new(b)]).unwrap();
    /// assert_eq!(w.breakpoints(), &[1.0, 2.0]);
    /// assert!(WheelRoads::new(vec![]).is_err());
    /// ```
    pub fn new(roads: Vec<Box<dyn Road>>) -> Result<WheelRoads, RoadError> {
        if roads.is_empty() {
            return Err(OutOfRange::new("roads", 0.0, "at least 1, one per wheel").into());
        }
        let mut first = vec![0];
        for road in &roads {
            first.push(first.last().unwrap_or(&0) + road.breakpoints().len() + 1);
        }
        let mut breaks: Vec<f64> = roads
            .iter()
            .flat_map(|r| r.breakpoints())
            .copied()
            .collect();
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        Ok(WheelRoads {
            roads,
            first,
            breaks,
        })
    }

    /// The roads, wheel by wheel.
    ///
    /// ```
    /// use halfcar_core::road::{Road, Step, WheelRoads};
    /// let w = WheelRoads::new(vec![Box::new(Step::builder().at_distance(1.0).unwrap())]).unwrap();
    /// assert_eq!(w.roads()[0].breakpoints(), &[1.0]);
    /// ```
    pub fn roads(&self) -> &[Box<dyn Road>] {
        &self.roads
    }

    /// The road and its own piece of global piece `piece` (the last road's last beyond).
    #[inline]
    fn local(&self, piece: usize) -> (&dyn Road, usize) {
        let i = (self.first.partition_point(|&f| f <= piece) - 1).min(self.roads.len() - 1);
        (&*self.roads[i], piece - self.first[i])
    }

    /// Wheel `i`'s global piece `piece` as a piece of road `i` (0 if it is another road's).
    #[inline]
    fn own(&self, i: usize, piece: usize) -> usize {
        piece
            .checked_sub(self.first[i])
            .filter(|&p| p < self.first[i + 1] - self.first[i])
            .unwrap_or(0)
    }
}

impl Road for WheelRoads {
    /// The roads' name if they are all the same road, else each wheel's.
    fn name(&self) -> String {
        let names: Vec<String> = self.roads.iter().map(|r| r.name()).collect();
        if names.iter().all(|n| *n == names[0]) {
            return names[0].clone();
        }
        let each: Vec<String> = names
            .iter()
            .enumerate()
            .map(|(i, n)| format!("wheel {}: {n}", i + 1))
            .collect();
        each.join("; ")
    }
    fn breakpoints(&self) -> &[f64] {
        &self.breaks
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        let (road, p) = self.local(piece);
        road.piece_height(p, x)
    }
    fn is_piecewise_linear(&self) -> bool {
        self.roads.iter().all(|r| r.is_piecewise_linear())
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        let (road, p) = self.local(piece);
        road.piece_is_flat(p)
    }
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        self.roads
            .iter()
            .filter_map(|r| r.shortest_feature())
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }
    fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
        let (road, p) = self.local(piece);
        road.piece_circle(p)
    }
    /// The front wheel's piece (a global piece, of road 0).
    fn piece_at(&self, x: f64) -> usize {
        self.roads[0].piece_at(x)
    }
    /// The front wheel's road.
    fn height(&self, x: f64) -> f64 {
        self.roads[0].height(x)
    }
    /// Wheel `i` on road `i`, from its last piece (each road's own hints kept).
    ///
    /// # Panics
    /// With more wheels than roads: a vehicle must be given one road per wheel.
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        assert!(
            lags.len() <= self.roads.len(),
            "{} wheels on {} wheel roads: one road per wheel",
            lags.len(),
            self.roads.len()
        );
        for (i, (piece, lag)) in out.iter_mut().zip(lags).enumerate() {
            let mut own = [self.own(i, *piece)];
            self.roads[i].pieces_behind(front, core::slice::from_ref(lag), &mut own);
            *piece = self.first[i] + own[0];
        }
    }
    fn piece_heights_behind(&self, front: f64, lags: &[f64], pieces: &[usize], out: &mut [f64]) {
        for (i, ((z, &piece), &lag)) in out.iter_mut().zip(pieces).zip(lags).enumerate() {
            let x = front - lag;
            let own = piece.wrapping_sub(self.first[i]);
            *z = if own < self.first[i + 1] - self.first[i] {
                self.roads[i].piece_height(own, x)
            } else {
                // Not a piece of wheel i's road (one of `piece_at`'s): its own road's formula.
                self.piece_height(piece, x)
            };
        }
    }
}

#[cfg(test)]
mod tests;
