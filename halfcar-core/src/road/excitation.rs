use super::Road;

/// A road met at a constant speed by the wheels of one layout: maps time to each wheel's
/// position on the road, and finds the times at which a wheel crosses a breakpoint.
///
/// ```
/// use halfcar_core::road::{Excitation, Step};
/// let v = 10.0; // m/s
/// let step = Step::builder().height(0.1).at_time(1.0, v).unwrap(); // front wheel meets it at t = 1 s
/// let e = Excitation::new(&step, v, &[2.38, -2.38]);
/// let times = e.breakpoint_times(0.0, 10.0);
/// assert_eq!(times[0], 1.0);
/// assert!((times[1] - (1.0 + 4.76 / v)).abs() < 1e-15); // the rear wheel, τ = (l1 - l2)/v later
/// ```
#[derive(Debug)]
pub struct Excitation<'r, R: Road + ?Sized> {
    road: &'r R,
    speed: f64,
    lags: Vec<f64>,
}

impl<'r, R: Road + ?Sized> Excitation<'r, R> {
    /// `road` met at `speed` (m/s, > 0) by wheels at `positions` (m, front first).
    pub fn new(road: &'r R, speed: f64, positions: &[f64]) -> Self {
        let front = positions.first().copied().unwrap_or(0.0);
        Excitation {
            road,
            speed,
            lags: positions.iter().map(|l| front - l).collect(),
        }
    }

    /// The road.
    pub fn road(&self) -> &'r R {
        self.road
    }

    /// Speed, m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Number of wheels.
    pub fn wheels(&self) -> usize {
        self.lags.len()
    }

    /// Position on the road (m) of wheel `i` (0-based) at time `t` (s).
    #[inline]
    pub fn wheel_x(&self, i: usize, t: f64) -> f64 {
        self.speed * t - self.lags[i]
    }

    /// Every time in the open interval `(t0, t1)` at which some wheel is on a breakpoint, sorted,
    /// with repeats removed.
    pub fn breakpoint_times(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut times: Vec<f64> = self
            .lags
            .iter()
            .flat_map(|lag| {
                self.road
                    .breakpoints()
                    .iter()
                    .map(move |b| (b + lag) / self.speed)
            })
            .filter(|&t| t > t0 && t < t1)
            .collect();
        times.sort_by(f64::total_cmp);
        times.dedup();
        times
    }

    /// For a step from `a` to `b` (s) that crosses no breakpoint, the piece each wheel is on,
    /// judged at the step's midpoint so that rounding at its ends cannot pick the wrong side.
    #[inline]
    pub fn pieces(&self, a: f64, b: f64, out: &mut [usize]) {
        let mid = 0.5 * (a + b);
        self.road.pieces_behind(self.speed * mid, &self.lags, out);
    }

    /// Heights (m) under each wheel at time `t` (s), right-continuous at breakpoints, each
    /// wheel's piece found and evaluated through the per-wheel hooks as the integrators do (so
    /// that a [`WheelRoads`](super::WheelRoads) gives each wheel its own road, where
    /// [`Road::height`] knows no wheel). Allocates: for a start or a report, not for a step.
    ///
    /// ```
    /// use halfcar_core::road::{Excitation, Road, Step};
    /// let step = Step::builder().height(0.1).at_distance(-1.0).unwrap(); // 1 m behind the front wheel
    /// let e = Excitation::new(&step, 10.0, &[2.38, -2.38]);
    /// assert_eq!(e.heights_at(0.0), [0.1, 0.0]);
    /// assert_eq!(e.heights_at(0.0)[1], step.height(e.wheel_x(1, 0.0)));
    /// ```
    pub fn heights_at(&self, t: f64) -> Vec<f64> {
        let mut pieces = vec![0; self.wheels()];
        self.road
            .pieces_behind(self.speed * t, &self.lags, &mut pieces);
        let mut z = vec![0.0; self.wheels()];
        self.heights(t, &pieces, &mut z);
        z
    }

    /// Heights (m) under each wheel at time `t` (s), each by the formula of its piece in `pieces`.
    #[inline]
    pub fn heights(&self, t: f64, pieces: &[usize], out: &mut [f64]) {
        self.road
            .piece_heights_behind(self.speed * t, &self.lags, pieces, out);
    }
}
