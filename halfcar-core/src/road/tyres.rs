//! The road as a vehicle's tyres meet it: the road itself under point contact, the envelope
//! of each tyre's rigid roller where the vehicle has a `tyre_radius`
//! ([`Nonlinear::tyre_radius`](crate::Nonlinear::tyre_radius)). What the integrators run on;
//! the road itself stays readable beneath it, for the outputs' `zr` columns.

use super::{Envelope, Road, RoadError, WheelRoads};

/// A road under the tyres of one vehicle: every wheel meets the envelope of its own radius,
/// and [`Road::profile_height`] still gives the road itself.
///
/// ```
/// use halfcar_core::road::{Road, Step, Tyres};
/// let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// let tyres = Tyres::new(&step, &[0.5, 0.5]).unwrap();
/// // 0.2 m before the edge the roller already climbs: 0.1 - 0.5 + sqrt(0.5² - 0.2²).
/// assert!((tyres.height(9.8) - (0.1 - 0.5 + (0.25f64 - 0.04).sqrt())).abs() < 1e-12);
/// assert_eq!(tyres.profile_height(9.8), Some(0.0));
/// ```
#[derive(Debug)]
pub struct Tyres<'a, R: ?Sized> {
    road: &'a R,
    effective: Box<dyn Road>,
}

impl<'a, R: Road + ?Sized> Tyres<'a, R> {
    /// `road` under tyres of `radii` (m, one per wheel, front first): one envelope when they
    /// are all alike, a [`WheelRoads`] of one per wheel otherwise.
    pub fn new(road: &'a R, radii: &[f64]) -> Result<Self, RoadError> {
        let effective: Box<dyn Road> = if radii.iter().all(|&r| r == radii[0]) {
            Box::new(Envelope::new(road, radii[0])?)
        } else {
            let each = radii
                .iter()
                .map(|&r| Envelope::new(road, r).map(|e| Box::new(e) as Box<dyn Road>))
                .collect::<Result<Vec<_>, _>>()?;
            Box::new(WheelRoads::new(each)?)
        };
        Ok(Tyres { road, effective })
    }
}

impl<R: Road + ?Sized> Road for Tyres<'_, R> {
    fn name(&self) -> String {
        self.effective.name()
    }
    fn breakpoints(&self) -> &[f64] {
        self.effective.breakpoints()
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        self.effective.piece_height(piece, x)
    }
    fn is_piecewise_linear(&self) -> bool {
        self.effective.is_piecewise_linear()
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        self.effective.piece_is_flat(piece)
    }
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        self.road.shortest_feature()
    }
    fn piece_at(&self, x: f64) -> usize {
        self.effective.piece_at(x)
    }
    fn height(&self, x: f64) -> f64 {
        self.effective.height(x)
    }
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        self.effective.pieces_behind(front, lags, out)
    }
    fn piece_heights_behind(&self, front: f64, lags: &[f64], pieces: &[usize], out: &mut [f64]) {
        self.effective
            .piece_heights_behind(front, lags, pieces, out)
    }
    fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
        self.effective.piece_circle(piece)
    }
    fn wheel_breakpoints(&self, wheel: usize) -> &[f64] {
        self.effective.wheel_breakpoints(wheel)
    }
    fn profile_height(&self, x: f64) -> Option<f64> {
        Some(self.road.height(x))
    }
}
