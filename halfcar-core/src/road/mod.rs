//! Road profiles in space, z(x), and how each wheel meets them.
//!
//! A road is a height profile `z(x)` (m) over the distance `x` (m) that the front wheel has
//! travelled from its start. At speed `v` wheel `i` is at `x = v t - (l_1 - l_i)`, so it meets
//! every feature `(l_1 - l_i) / v` after the front wheel (the paper's τ_i, with the sign its
//! eq. 6 misprints).
//!
//! A road is smooth between its *breakpoints* (where the height or its slope jumps). Integrators
//! never step across one: they ask for the smooth *piece* a step lies in and evaluate that piece's
//! formula, so a step at `x = 4.76` that rounding puts at `4.759999999` still sees the right side.
//!
//! Obstacles ([`Step`], [`Ramp`], [`HalfSineBump`], [`CosineBump`], [`HalfRound`], [`Pothole`])
//! are made by a builder with named setters, whose defaults are those of a [`RoadSpec`] of the
//! same kind, and placed as a spec's `x=` or `t=` places them ([`Placement`]): `at_distance(x)` in m of front-wheel
//! travel, or `at_time(t, speed)`, where the front wheel meets it at `t` s at `speed` m/s.
//!
//! A tyre that is not a point is an [`Envelope`]: the road a rigid roller of the tyre's radius
//! sees, itself a road. [`WheelRoads`] gives each wheel a road of its own (an envelope per axle
//! for tyres of different sizes).
//!
//! ```
//! use halfcar_core::{from_kmh, road::{HalfSineBump, Road, RoadSpec}};
//! let v = from_kmh(40.0);
//! let bump = HalfSineBump::builder().height(0.08).length(1.5).at_time(1.0, v).unwrap();
//! let spec: RoadSpec = "bump:h=0.08,length=1.5,t=1".parse().unwrap();
//! assert_eq!(spec.build(v).unwrap().name(), bump.name());
//! ```

mod bump;
mod csv_profile;
mod detrend;
mod envelope;
mod error;
mod excitation;
mod halfround;
mod iso8608;
mod obstacles;
mod place;
mod ramp;
mod sampled;
mod spec;
mod step;
mod tyres;
mod wheels;

pub use bump::{HalfSineBump, HalfSineBumpBuilder};
pub use csv_profile::{parse_csv, read_csv};
pub use detrend::{DETREND_BASELINE, detrended_rms};
pub use envelope::{ENVELOPE_MAX_POINTS, ENVELOPE_SAGITTA, Envelope};
pub use error::RoadError;
pub use excitation::Excitation;
pub use halfround::{HalfRound, HalfRoundBuilder};
pub use iso8608::{
    BAND_LIMITS, DEFAULT_BAND, Iso8608Road, MAX_SAMPLES, N0, ProfileOptions, RoadClass, RoadPsd,
};
pub use obstacles::{CosineBump, CosineBumpBuilder, Pothole, PotholeBuilder};
pub use place::Placement;
pub use ramp::{Ramp, RampBuilder};
pub use sampled::Sampled;
pub use spec::{ROAD_KINDS, RoadSpec};
pub use step::{Step, StepBuilder};
pub use tyres::Tyres;
pub use wheels::WheelRoads;

/// A road height profile z(x), m, over the front wheel's travel x, m.
///
/// Piece `j` is the stretch between `breakpoints()[j-1]` and `breakpoints()[j]` (piece 0 before
/// the first breakpoint, the last piece after the last one); a [`WheelRoads`] numbers its
/// pieces per wheel instead, and is read through the per-wheel calls the integrators make.
///
/// ```
/// use halfcar_core::road::{Road, Step};
/// let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// assert_eq!(step.breakpoints(), &[10.0]);
/// assert_eq!(step.height(9.99), 0.0);
/// assert_eq!(step.height(10.0), 0.1); // right-continuous
/// assert_eq!(step.piece_height(0, 10.0), 0.0); // the left limit, from the piece before
/// ```
pub trait Road: Send + Sync + core::fmt::Debug {
    /// A short name for messages and reports, e.g. `step(h=0.1 m, x=11.1 m)`.
    fn name(&self) -> String;

    /// Positions (m) where the profile is not smooth, strictly increasing.
    fn breakpoints(&self) -> &[f64];

    /// Height (m) at `x` (m) by the formula of piece `piece`, which holds on that piece's closed
    /// stretch; used a little outside it, it extends that formula.
    fn piece_height(&self, piece: usize, x: f64) -> f64;

    /// Whether the profile is linear between breakpoints (what the exact integrator needs).
    fn is_piecewise_linear(&self) -> bool;

    /// Whether piece `piece` is level (one height over its whole stretch). Integrators then
    /// compute a wheel's height there once, not at every stage; `false` is always correct.
    ///
    /// ```
    /// use halfcar_core::road::{Ramp, Road};
    /// let ramp = Ramp::builder().height(0.1).length(2.0).at_distance(5.0).unwrap();
    /// assert!(ramp.piece_is_flat(0) && !ramp.piece_is_flat(1) && ramp.piece_is_flat(2));
    /// ```
    fn piece_is_flat(&self, piece: usize) -> bool {
        let _ = piece;
        false
    }

    /// The shortest feature of the profile that a run should resolve, as (what it is, length in
    /// m): an obstacle's length, a pothole's wall, a random road's shortest wavelength. `None`
    /// for a profile with no length of its own (a step, a measured profile).
    ///
    /// ```
    /// use halfcar_core::road::{CosineBump, Road, Step};
    /// let bump = CosineBump::builder().length(0.5).at_distance(3.0).unwrap();
    /// assert_eq!(bump.shortest_feature(), Some(("bump length", 0.5)));
    /// assert_eq!(Step::builder().at_distance(3.0).unwrap().shortest_feature(), None);
    /// ```
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        None
    }

    /// The circle of piece `piece` when that piece is exactly an upper arc of one, as
    /// `[cx, cz, r]`: `z = cz + sqrt(r² - (x - cx)²)` over the piece's stretch. The tyre
    /// [`Envelope`] rolls over such a piece in closed form instead of sampling it; hidden, as only
    /// round obstacles ([`HalfRound`], an envelope's own arcs) override it.
    #[doc(hidden)]
    fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
        let _ = piece;
        None
    }

    /// The breakpoints wheel `wheel` (0-based, front first) meets: all of them, but for a
    /// [`WheelRoads`], its own road's. Hidden, as only a road per wheel overrides it: it keeps
    /// the integrators from stopping each wheel at every other wheel's breakpoints.
    #[doc(hidden)]
    fn wheel_breakpoints(&self, wheel: usize) -> &[f64] {
        let _ = wheel;
        self.breakpoints()
    }

    /// The piece that holds `x`, taking a breakpoint itself with the piece after it.
    fn piece_at(&self, x: f64) -> usize {
        self.breakpoints().partition_point(|&b| b <= x)
    }

    /// Height at `x` (m), right-continuous at breakpoints.
    fn height(&self, x: f64) -> f64 {
        self.piece_height(self.piece_at(x), x)
    }

    /// The road itself at `x` (m) beneath an effective profile the tyres meet ([`Tyres`]):
    /// `None` for a road that is its own profile. What the outputs' `zr` columns show.
    #[doc(hidden)]
    fn profile_height(&self, x: f64) -> Option<f64> {
        let _ = x;
        None
    }

    /// [`Road::piece_at`] for wheels at `x_i = front - lags[i]` (m), into `out`. One call for
    /// all wheels, so that through `&dyn Road` only this call is dynamic and the loop runs on
    /// the concrete type. A speed hook of the integrators with a correct default: hidden from
    /// the docs, as no road needs to override it.
    #[doc(hidden)]
    #[inline]
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        for (piece, &lag) in out.iter_mut().zip(lags) {
            *piece = self.piece_at(front - lag);
        }
    }

    /// [`Road::piece_height`] for wheels at `x_i = front - lags[i]` (m) on `pieces`, into `out`:
    /// one call for all wheels, as `Road::pieces_behind` (hidden, as it is).
    #[doc(hidden)]
    #[inline]
    fn piece_heights_behind(&self, front: f64, lags: &[f64], pieces: &[usize], out: &mut [f64]) {
        for ((z, &piece), &lag) in out.iter_mut().zip(pieces).zip(lags) {
            *z = self.piece_height(piece, front - lag);
        }
    }
}

/// `Road` for the ways a road is held (`&R`, `Box<R>`): every method forwarded, so that a
/// concrete road's overrides (say, a cheaper `pieces_behind`) survive the indirection.
macro_rules! forward_road {
    ($($holder:ty),*) => {$(
        impl<R: Road + ?Sized> Road for $holder {
            fn name(&self) -> String {
                (**self).name()
            }
            fn breakpoints(&self) -> &[f64] {
                (**self).breakpoints()
            }
            fn piece_height(&self, piece: usize, x: f64) -> f64 {
                (**self).piece_height(piece, x)
            }
            fn is_piecewise_linear(&self) -> bool {
                (**self).is_piecewise_linear()
            }
            fn piece_is_flat(&self, piece: usize) -> bool {
                (**self).piece_is_flat(piece)
            }
            fn piece_at(&self, x: f64) -> usize {
                (**self).piece_at(x)
            }
            fn shortest_feature(&self) -> Option<(&'static str, f64)> {
                (**self).shortest_feature()
            }
            fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
                (**self).piece_circle(piece)
            }
            fn wheel_breakpoints(&self, wheel: usize) -> &[f64] {
                (**self).wheel_breakpoints(wheel)
            }
            fn height(&self, x: f64) -> f64 {
                (**self).height(x)
            }
            fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
                (**self).pieces_behind(front, lags, out)
            }
            fn profile_height(&self, x: f64) -> Option<f64> {
                (**self).profile_height(x)
            }
            fn piece_heights_behind(&self, front: f64, lags: &[f64], pieces: &[usize], out: &mut [f64]) {
                (**self).piece_heights_behind(front, lags, pieces, out)
            }
        }
    )*};
}
forward_road!(&R, Box<R>);

/// [`Road::pieces_behind`] on a road whose breakpoints are `breaks`, trying each wheel's piece
/// of the last look-up (held in `out`) and the next before the binary search: between look-ups
/// a wheel moves on by a piece or so of a long profile. The same pieces as [`Road::piece_at`].
pub(super) fn pieces_from_hints(breaks: &[f64], front: f64, lags: &[f64], out: &mut [usize]) {
    let n = breaks.len();
    let holds = |p: usize, x: f64| (p == 0 || breaks[p - 1] <= x) && (p >= n || x < breaks[p]);
    for (piece, &lag) in out.iter_mut().zip(lags) {
        let x = front - lag;
        let hint = *piece;
        *piece = if hint <= n && holds(hint, x) {
            hint
        } else if hint < n && holds(hint + 1, x) {
            hint + 1
        } else {
            breaks.partition_point(|&b| b <= x)
        };
    }
}
