//! Many scenarios of one generated layout advanced together, one per SIMD lane.
//!
//! A sweep (speeds, damping sets, the optimiser's candidates) runs the same equations of motion
//! many times. [`simulate_lanes`] steps `L` of them at once: the state holds [`Lanes<L>`] instead
//! of `f64` (lane `j` is scenario `j`), and the right-hand side is the very code that `halfcar!`
//! generates for `Model::derivative`, instantiated for `Lanes<L>` ([`LaneModel`]), so one
//! multiply works on `L` vehicles.
//!
//! Each lane keeps its own parameters, road and speed. The classic RK4 step is the one of
//! [`simulate`](crate::simulate), split at the breakpoints of *every* lane: a lane whose own road
//! is smooth at a split sees two shorter steps there instead of one (a difference at the level of
//! the method's local error, ~h⁵). Lanes that share their breakpoints (a damping sweep at one
//! speed) get the numbers of [`simulate`](crate::simulate) exactly.
//!
//! ```
//! use halfcar_core::batch::{Scenario, simulate_lanes};
//! use halfcar_core::{Metrics, Model, Paper8x8, SimOptions, road::Step};
//! let road = Step::new(0.1, 10.0).unwrap();
//! let soft = Paper8x8::paper();
//! let mut firm = Paper8x8::paper();
//! firm.set_damping(&[40_000.0; 4]).unwrap();
//! let lanes = [Scenario { model: &soft, road: &road, speed: 10.0 }, Scenario { model: &firm, road: &road, speed: 10.0 }];
//! let opts = SimOptions { t_end: 3.0, ..SimOptions::default() };
//! let mut out = [Metrics::default(), Metrics::default()];
//! simulate_lanes(lanes, &opts, &mut out).unwrap();
//! assert!(out[1].get("bounce").unwrap().max < out[0].get("bounce").unwrap().max);
//! ```

use core::fmt::Debug;
use core::ops::{Add, Mul, Neg, Sub};

use crate::error::SimError;
pub use crate::fixed::Coefficients;
use crate::integrate::drive::{HeightCache, Stretches};
use crate::integrate::rk4::{axpy, combine};
use crate::integrate::{Method, SimOptions};
use crate::model::{Model, state_names};
use crate::response::hermite::{hermite_turning_point, opposite};
use crate::response::{Observer, Sample};
use crate::road::{Excitation, Road};

/// `L` values of `f64`, one per scenario, with elementwise arithmetic (which the compiler maps to
/// SIMD registers: 2 lanes per SSE2 register, 4 per AVX2 one).
///
/// ```
/// use halfcar_core::batch::Lanes;
/// let a = Lanes([1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(2.0 * a - a * a, Lanes([1.0, 0.0, -3.0, -8.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> Lanes<L> {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        Lanes([v; L])
    }
}

/// `lanes` as one slice of `f64`, lane values of a component side by side.
#[inline(always)]
fn flat<const L: usize>(lanes: &[Lanes<L>]) -> &[f64] {
    // SAFETY: `Lanes<L>` is `repr(transparent)` over `[f64; L]`, so a slice of `n` of them is
    // `n * L` contiguous, aligned, initialised `f64`s borrowed for the same lifetime.
    unsafe { core::slice::from_raw_parts(lanes.as_ptr().cast::<f64>(), lanes.len() * L) }
}

/// As [`flat`], mutably.
#[inline(always)]
fn flat_mut<const L: usize>(lanes: &mut [Lanes<L>]) -> &mut [f64] {
    // SAFETY: as in `flat`; the borrow is unique because `lanes` is.
    unsafe { core::slice::from_raw_parts_mut(lanes.as_mut_ptr().cast::<f64>(), lanes.len() * L) }
}

impl<const L: usize> Default for Lanes<L> {
    #[inline(always)]
    fn default() -> Self {
        Lanes([0.0; L])
    }
}

macro_rules! elementwise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(mut self, rhs: Self) -> Self {
                // An indexed loop over the array in place: `array::from_fn` or `map` build a
                // new array through a closure, which LLVM left scalar and through the stack.
                for j in 0..L {
                    self.0[j] $op rhs.0[j];
                }
                self
            }
        }
    };
}
elementwise!(Add, add, +=);
elementwise!(Sub, sub, -=);
elementwise!(Mul, mul, *=);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(mut self) -> Self {
        for j in 0..L {
            self.0[j] = -self.0[j];
        }
        self
    }
}

impl<const L: usize> Mul<Lanes<L>> for f64 {
    type Output = Lanes<L>;
    #[inline(always)]
    fn mul(self, mut rhs: Lanes<L>) -> Lanes<L> {
        for j in 0..L {
            rhs.0[j] *= self;
        }
        rhs
    }
}

/// A number type the generated equations of motion can run on: `f64` (one vehicle) or
/// [`Lanes<L>`] (`L` vehicles). Code generic over it also needs `f64: Mul<T, Output = T>`, for
/// the folded axle positions.
pub trait Lane:
    Copy
    + Default
    + Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
{
}

impl Lane for f64 {}
impl<const L: usize> Lane for Lanes<L> {}

/// A generated model whose right-hand side runs on any [`Lane`] type. `halfcar!` implements it,
/// and its `Model::derivative` is `lane_derivative::<f64>`: one expansion of the equations serves
/// both.
pub trait LaneModel: Model {
    /// The state vector in lanes: `[T; 2(N+2)]`.
    type LaneState<T: Lane>: AsRef<[T]> + AsMut<[T]> + Copy + Debug + Send + Sync;
    /// The coefficients the equations read: [`Coefficients<T, N>`].
    type LaneCoefficients<T: Lane>: Copy + Debug + Send + Sync;

    /// The zero (equilibrium) state.
    fn lane_zero<T: Lane>() -> Self::LaneState<T>;

    /// The coefficients of `models` side by side, lane `j` from `models[j]`.
    fn lane_coefficients<const L: usize>(models: [&Self; L]) -> Self::LaneCoefficients<Lanes<L>>;

    /// The equations of motion: `ẋ` for state `x` and road heights `zr` (m), in lanes.
    fn lane_derivative<T: Lane>(
        c: &Self::LaneCoefficients<T>,
        x: &Self::LaneState<T>,
        zr: &Self::Wheels<T>,
        dx: &mut Self::LaneState<T>,
    ) where
        f64: Mul<T, Output = T>;
}

/// One lane of a batch: a vehicle (its layout is the batch's, its parameters its own), its road
/// and its speed (m/s; replaces [`SimOptions::speed`]).
#[derive(Debug)]
pub struct Scenario<'a, M, R: ?Sized> {
    /// The vehicle.
    pub model: &'a M,
    /// The road it drives over.
    pub road: &'a R,
    /// Speed, m/s.
    pub speed: f64,
}

impl<M, R: ?Sized> Clone for Scenario<'_, M, R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M, R: ?Sized> Copy for Scenario<'_, M, R> {}

/// Simulates `L` scenarios together with classic RK4 (`opts.method` must be [`Method::Rk4`];
/// `opts.speed` is ignored for each lane's own) and hands the samples, at `t = k dt`, to
/// `observer`: an array `[O; L]` of ordinary [`Observer`]s (lane `j`'s samples to `O[j]`), or a
/// [`LaneObserver`] that reads all lanes at once (such as [`LanePeaks`], which keeps them in
/// SIMD lanes too). Allocates only before the time loop.
///
/// Errors as [`simulate`](crate::simulate) would for the first lane that fails validation, or
/// the first non-finite state.
pub fn simulate_lanes<M: LaneModel, R: Road + ?Sized, O: LaneObserver<L>, const L: usize>(
    lanes: [Scenario<'_, M, R>; L],
    opts: &SimOptions,
    observer: &mut O,
) -> Result<(), SimError> {
    if opts.method != Method::Rk4 {
        return Err(
            crate::check::OutOfRange::without_value("method", "rk4 for batched lanes").into(),
        );
    }
    for lane in &lanes {
        let own = SimOptions {
            speed: lane.speed,
            ..opts.clone()
        };
        own.validate(lane.model)?;
    }
    let mut run = Batch::new(&lanes, opts);
    match run.rk4_dispatch(observer) {
        Ok(()) | Err(SimError::ObserverDone) => {}
        Err(e) => return Err(e),
    }
    observer.finish();
    Ok(())
}

/// One output time of a batch, every lane at once: `state[i].0[j]` is state component `i` of
/// lane `j` (see [`crate::model`] for the layout).
#[derive(Clone, Copy, Debug)]
pub struct LaneSample<'a, const L: usize> {
    /// Time, s.
    pub t: f64,
    /// State vector, in lanes.
    pub state: &'a [Lanes<L>],
    /// Its time derivative (road just after `t`, as [`Sample::rate`]).
    pub rate: &'a [Lanes<L>],
    /// Road height under each wheel, m, in lanes.
    pub road: &'a [Lanes<L>],
    /// Axle positions, m (one layout for every lane).
    pub positions: &'a [f64],
    /// Tyre stiffness per axle of each lane, N/m.
    pub tyre_stiffness: [&'a [f64]; L],
}

/// What takes the samples of a batch. `[O; L]` of [`Observer`]s is one (each sees its lane as
/// a [`Sample`]); an observer that works in lanes itself skips that transposition.
///
/// ```
/// use halfcar_core::batch::{LaneObserver, LaneSample, Lanes, Scenario, simulate_lanes};
/// use halfcar_core::{Paper4x4, SimOptions, road::Step};
/// /// The mean bounce of each lane.
/// #[derive(Default)]
/// struct MeanBounce { sum: Lanes<2>, n: usize }
/// impl LaneObserver<2> for MeanBounce {
///     fn observe_lanes(&mut self, s: &LaneSample<'_, 2>) {
///         self.sum = self.sum + s.state[0];
///         self.n += 1;
///     }
/// }
/// let road = Step::new(0.1, 5.0).unwrap();
/// let car = Paper4x4::paper();
/// let lanes = [10.0, 20.0].map(|speed| Scenario { model: &car, road: &road, speed });
/// let mut mean = MeanBounce::default();
/// simulate_lanes(lanes, &SimOptions { t_end: 10.0, ..SimOptions::default() }, &mut mean).unwrap();
/// assert_eq!(mean.n, 10_001);
/// assert!(mean.sum.0[1] > mean.sum.0[0]); // the faster lane is on the step longer
/// ```
pub trait LaneObserver<const L: usize> {
    /// Called once per output time, in order.
    fn observe_lanes(&mut self, s: &LaneSample<'_, L>);
    /// A state between output times, for peaks only, as [`Observer::observe_between`]; a
    /// batch has the breakpoints of all its lanes, so each lane sees the others' too.
    fn observe_lanes_between(&mut self, s: &LaneSample<'_, L>) {
        let _ = s;
    }
    /// Called once after the last sample.
    fn finish(&mut self) {}
    /// As [`Observer::done`]: no more samples wanted, the batch ends after this one.
    fn done(&self) -> bool {
        false
    }
}

impl<O: Observer, const L: usize> LaneObserver<L> for [O; L] {
    fn observe_lanes(&mut self, s: &LaneSample<'_, L>) {
        each_lane(self, s, |o, sample| o.observe(sample));
    }
    fn observe_lanes_between(&mut self, s: &LaneSample<'_, L>) {
        each_lane(self, s, |o, sample| o.observe_between(sample));
    }
    fn finish(&mut self) {
        for o in self.iter_mut() {
            o.finish();
        }
    }
    /// Only when no lane needs more.
    fn done(&self) -> bool {
        self.iter().all(|o| o.done())
    }
}

/// Hands lane `j` of `s` to `observers[j]` through `take`, as a [`Sample`].
#[inline]
fn each_lane<O: Observer, const L: usize>(
    observers: &mut [O; L],
    s: &LaneSample<'_, L>,
    take: impl Fn(&mut O, &Sample<'_>),
) {
    {
        // Transposes on the stack: a generated layout has at most MAX_AXLES axles.
        const MAX: usize = crate::model::dofs(crate::model::MAX_AXLES) * 2;
        let (n, w) = (s.state.len(), s.road.len());
        let (mut x, mut r, mut z) = ([0.0; MAX], [0.0; MAX], [0.0; MAX]);
        for (j, observer) in observers.iter_mut().enumerate() {
            for (o, v) in x[..n].iter_mut().zip(s.state) {
                *o = v.0[j];
            }
            for (o, v) in r[..n].iter_mut().zip(s.rate) {
                *o = v.0[j];
            }
            for (o, v) in z[..w].iter_mut().zip(s.road) {
                *o = v.0[j];
            }
            take(
                observer,
                &Sample {
                    t: s.t,
                    state: &x[..n],
                    rate: &r[..n],
                    road: &z[..w],
                    positions: s.positions,
                    tyre_stiffness: s.tyre_stiffness[j],
                },
            );
        }
    }
}

/// Peak bounce and peak |pitch| of every lane, kept in lanes: what a speed or damping sweep
/// keeps of each run, without taking the lanes apart.
///
/// ```
/// use halfcar_core::batch::{LanePeaks, Scenario, simulate_lanes};
/// use halfcar_core::{Paper4x4, SimOptions, road::Step};
/// let road = Step::new(0.1, 10.0).unwrap();
/// let car = Paper4x4::paper();
/// let lanes = [10.0, 20.0].map(|speed| Scenario { model: &car, road: &road, speed });
/// let mut peaks = LanePeaks::default();
/// simulate_lanes(lanes, &SimOptions { t_end: 4.0, ..SimOptions::default() }, &mut peaks).unwrap();
/// assert!(peaks.max_bounce.0.iter().all(|&b| b > 0.1));
/// assert!(peaks.t_max_abs_pitch.0[1] < peaks.t_max_abs_pitch.0[0]); // the faster lane pitches first
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LanePeaks<const L: usize> {
    /// Largest bounce, m (signed).
    pub max_bounce: Lanes<L>,
    /// Largest |pitch|, rad.
    pub max_abs_pitch: Lanes<L>,
    /// Time of the first largest |pitch|, s.
    pub t_max_abs_pitch: Lanes<L>,
    /// The previous sample's time, bounce, pitch and their rates, for the peaks between
    /// samples (refined as [`Metrics`](crate::Metrics) refines them).
    prev: Option<(f64, [Lanes<L>; 4])>,
}

impl<const L: usize> Default for LanePeaks<L> {
    fn default() -> Self {
        LanePeaks {
            max_bounce: Lanes::splat(f64::NEG_INFINITY),
            max_abs_pitch: Lanes::splat(0.0),
            t_max_abs_pitch: Lanes::splat(0.0),
            prev: None,
        }
    }
}

impl<const L: usize> LanePeaks<L> {
    /// Takes the turning points of the cubic Hermite between the previous sample and `now`
    /// (bounce, pitch and their rates) where a rate changed sign and the point beats the peak.
    #[cold]
    fn refine(&mut self, t: f64, now: &[Lanes<L>; 4]) {
        let Some((t0, before)) = self.prev else {
            return;
        };
        let h = t - t0;
        for j in 0..L {
            let (b0, b1, vb0, vb1) = (before[0].0[j], now[0].0[j], before[2].0[j], now[2].0[j]);
            if opposite(vb0, vb1)
                && let Some((_, y)) = hermite_turning_point(b0, b1, h * vb0, h * vb1)
            {
                self.max_bounce.0[j] = self.max_bounce.0[j].max(y);
            }
            let (p0, p1, vp0, vp1) = (before[1].0[j], now[1].0[j], before[3].0[j], now[3].0[j]);
            if opposite(vp0, vp1)
                && let Some((s, y)) = hermite_turning_point(p0, p1, h * vp0, h * vp1)
                && y.abs() > self.max_abs_pitch.0[j]
            {
                self.max_abs_pitch.0[j] = y.abs();
                self.t_max_abs_pitch.0[j] = t0 + s * h;
            }
        }
    }
}

impl<const L: usize> LaneObserver<L> for LanePeaks<L> {
    /// Peaks are all these keep: a state between output times counts as one on them.
    fn observe_lanes_between(&mut self, s: &LaneSample<'_, L>) {
        self.observe_lanes(s);
    }

    #[inline]
    fn observe_lanes(&mut self, s: &LaneSample<'_, L>) {
        let (bounce, pitch) = (s.state[0], s.state[1]);
        // Rates of bounce and pitch are the first two entries of the state's derivative.
        let now = [bounce, pitch, s.rate[0], s.rate[1]];
        if let Some((_, before)) = &self.prev {
            let mut turning = false;
            for j in 0..L {
                turning |=
                    opposite(before[2].0[j], now[2].0[j]) | opposite(before[3].0[j], now[3].0[j]);
            }
            if turning {
                self.refine(s.t, &now);
            }
        }
        self.prev = Some((s.t, now));
        for j in 0..L {
            self.max_bounce.0[j] = self.max_bounce.0[j].max(bounce.0[j]);
            let p = pitch.0[j].abs();
            let newer = p > self.max_abs_pitch.0[j];
            self.max_abs_pitch.0[j] = if newer { p } else { self.max_abs_pitch.0[j] };
            self.t_max_abs_pitch.0[j] = if newer {
                s.t
            } else {
                self.t_max_abs_pitch.0[j]
            };
        }
    }
}

/// The road side of a batch: every lane's excitation, pieces and heights, and the union of
/// their breakpoints.
struct Batch<'a, M: LaneModel, R: Road + ?Sized, const L: usize> {
    models: [&'a M; L],
    coef: M::LaneCoefficients<Lanes<L>>,
    exc: [Excitation<'a, R>; L],
    pieces: [M::Wheels<usize>; L],
    scalar: M::Wheels<f64>,
    road: M::Wheels<Lanes<L>>,
    heights: HeightCache,
    stretches: Stretches,
    /// Some wheel of some lane is on a piece neither level nor straight (as `Drive`).
    curved: bool,
    dt: f64,
    steps: usize,
    /// The state every lane starts from ([`SimOptions::initial`] on its own road and speed).
    start: M::LaneState<Lanes<L>>,
}

impl<'a, M: LaneModel, R: Road + ?Sized, const L: usize> Batch<'a, M, R, L> {
    fn new(lanes: &[Scenario<'a, M, R>; L], opts: &SimOptions) -> Self {
        let model = lanes[0].model;
        let exc = lanes
            .each_ref()
            .map(|s| Excitation::new(s.road, s.speed, s.model.positions()));
        let steps = opts.steps();
        let t_last = steps as f64 * opts.dt;
        let mut breakpoints: Vec<f64> = exc
            .iter()
            .flat_map(|e| e.breakpoint_times(0.0, t_last + opts.dt))
            .collect();
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        let models = lanes.each_ref().map(|s| s.model);
        let mut start = M::lane_zero::<Lanes<L>>();
        for (j, lane) in lanes.iter().enumerate() {
            let x =
                crate::integrate::initial_state(lane.model, lane.road, lane.speed, opts.initial);
            for (c, v) in start.as_mut().iter_mut().zip(x.as_ref()) {
                c.0[j] = *v;
            }
        }
        Batch {
            start,
            coef: M::lane_coefficients(models),
            models,
            exc,
            pieces: core::array::from_fn(|_| model.zero_wheels()),
            scalar: model.zero_wheels(),
            road: model.zero_wheels(),
            heights: HeightCache::new(),
            stretches: Stretches::new(breakpoints, opts.dt),
            curved: false,
            dt: opts.dt,
            steps,
        }
    }

    fn time(&self, k: usize) -> f64 {
        k as f64 * self.dt
    }

    /// Fixes every lane's road pieces for a step from `a` to `b` that crosses no breakpoint of
    /// any lane (as `Drive::enter`, over the union of the lanes' breakpoints).
    #[inline(always)]
    fn enter(&mut self, a: f64, b: f64) {
        if self.stretches.pieces_stale(b) {
            for (exc, pieces) in self.exc.iter().zip(self.pieces.iter_mut()) {
                exc.pieces(a, b, pieces.as_mut());
            }
            let flat = self.exc.iter().zip(&self.pieces).all(|(exc, pieces)| {
                let road = exc.road();
                pieces.as_ref().iter().all(|&p| road.piece_is_flat(p))
            });
            self.heights.pieces_changed(flat);
            self.curved = !flat && !self.exc.iter().all(|e| e.road().is_piecewise_linear());
        }
    }

    /// As `Drive::substep_end`, over the union of the lanes' breakpoints.
    #[inline(always)]
    fn substep_end(&self, s: f64, e: f64) -> f64 {
        if self.curved {
            self.stretches.substep_end(s, e, self.dt)
        } else {
            e
        }
    }

    #[inline(always)]
    fn road_at(&mut self, t: f64) {
        if self.heights.holds(t) {
            return;
        }
        for (j, (exc, pieces)) in self.exc.iter().zip(&self.pieces).enumerate() {
            exc.heights(t, pieces.as_ref(), self.scalar.as_mut());
            for (z, &h) in self.road.as_mut().iter_mut().zip(self.scalar.as_ref()) {
                z.0[j] = h;
            }
        }
        self.heights.set(t);
    }

    #[inline(always)]
    fn eval(&mut self, t: f64, x: &M::LaneState<Lanes<L>>, dx: &mut M::LaneState<Lanes<L>>) {
        self.road_at(t);
        M::lane_derivative(&self.coef, x, &self.road, dx);
    }

    /// Hands the lanes of `x`, `rate` and the current road to `observer`, after checking that
    /// every lane is finite; `on_grid` false for a state between output times.
    fn emit<O: LaneObserver<L>>(
        &self,
        t: f64,
        x: &M::LaneState<Lanes<L>>,
        rate: &M::LaneState<Lanes<L>>,
        observer: &mut O,
        on_grid: bool,
    ) -> Result<(), SimError> {
        let all_finite = |v: &[Lanes<L>]| flat(v).iter().fold(true, |ok, c| ok & c.is_finite());
        if !(all_finite(x.as_ref()) & all_finite(rate.as_ref())) {
            return Err(self.non_finite(t, x.as_ref(), rate.as_ref()));
        }
        let sample = LaneSample {
            t,
            state: x.as_ref(),
            rate: rate.as_ref(),
            road: self.road.as_ref(),
            positions: self.models[0].positions(),
            tyre_stiffness: self.models.map(|m| m.tyre_stiffness()),
        };
        if on_grid {
            observer.observe_lanes(&sample);
        } else {
            observer.observe_lanes_between(&sample);
        }
        if observer.done() {
            return Err(SimError::ObserverDone);
        }
        Ok(())
    }

    /// The error naming the first non-finite component (state, then rate) of the first lane
    /// that has one.
    #[cold]
    fn non_finite(&self, t: f64, x: &[Lanes<L>], rate: &[Lanes<L>]) -> SimError {
        let names = state_names(self.models[0].axles());
        for j in 0..L {
            if let Some(c) = x.iter().position(|v| !v.0[j].is_finite()) {
                return SimError::NonFinite {
                    t,
                    component: names[c].clone(),
                    value: x[c].0[j],
                };
            }
            if let Some(c) = rate.iter().position(|v| !v.0[j].is_finite()) {
                return SimError::NonFinite {
                    t,
                    component: format!("d({})/dt", names[c]),
                    value: rate[c].0[j],
                };
            }
        }
        SimError::NonFinite {
            t,
            component: "state".into(),
            value: f64::NAN,
        }
    }

    /// [`Batch::rk4`] compiled for AVX2 when the CPU has it, else for the build's target. The
    /// lanes are what SIMD width pays for (four f64 per AVX2 register, two per SSE2 one: 2.5x
    /// against 1.9x one-at-a-time throughput at N = 4), and a portable build would otherwise
    /// never use it. Rust does not contract `a * b + c` into FMA, so both give the same numbers.
    /// (An AVX-512F version measured slower for lanes of 4, 76 against 32 ms, and barely faster
    /// for lanes of 8, 33.8 against 35.4 ms: not worth a third copy.)
    fn rk4_dispatch<O: LaneObserver<L>>(&mut self, observer: &mut O) -> Result<(), SimError> {
        // Two lanes fill an SSE2 register already (and measured slower as AVX2 code: 51 against
        // 43 ms for the benchmark sweep).
        #[cfg(target_arch = "x86_64")]
        if L >= 4 && std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.rk4_avx2(observer) };
        }
        self.rk4(observer)
    }

    /// [`Batch::rk4`] with AVX2 enabled: the RK4 loop, the right-hand side and the lane
    /// arithmetic are all `inline(always)`, so they are compiled for AVX2 here.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn rk4_avx2<O: LaneObserver<L>>(&mut self, observer: &mut O) -> Result<(), SimError> {
        self.rk4(observer)
    }

    #[inline(always)]
    fn rk4<O: LaneObserver<L>>(&mut self, observers: &mut O) -> Result<(), SimError> {
        let mut x = self.start;
        let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (x, x, x, x, x);
        for k in 0..self.steps {
            let (a, b) = (self.time(k), self.time(k + 1));
            let mut s = a;
            loop {
                let e = self.stretches.end(s, b);
                self.enter(s, e);
                let e = self.substep_end(s, e);
                self.eval(s, &x, &mut k1);
                // Between output times: a breakpoint of some lane, or a step inside a short
                // curved feature (as `rk4::run`).
                self.emit(s, &x, &k1, observers, s == a)?;
                let h = e - s;
                axpy(
                    flat_mut(tmp.as_mut()),
                    flat(x.as_ref()),
                    0.5 * h,
                    flat(k1.as_ref()),
                );
                self.eval(s + 0.5 * h, &tmp, &mut k2);
                axpy(
                    flat_mut(tmp.as_mut()),
                    flat(x.as_ref()),
                    0.5 * h,
                    flat(k2.as_ref()),
                );
                self.eval(s + 0.5 * h, &tmp, &mut k3);
                axpy(
                    flat_mut(tmp.as_mut()),
                    flat(x.as_ref()),
                    h,
                    flat(k3.as_ref()),
                );
                self.eval(e, &tmp, &mut k4);
                let stages = [k1.as_ref(), k2.as_ref(), k3.as_ref(), k4.as_ref()].map(flat);
                combine(flat_mut(x.as_mut()), h, stages);
                if e == b {
                    break;
                }
                s = e;
            }
        }
        let t = self.time(self.steps);
        let e = self.stretches.end(t, t + self.dt);
        self.enter(t, e);
        self.eval(t, &x, &mut k1);
        self.emit(t, &x, &k1, observers, true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{HalfSineBump, Step};
    use crate::{Paper4x4, Paper8x8, Response, record, simulate};

    fn opts() -> SimOptions {
        SimOptions {
            t_end: 2.5,
            dt: 1e-3,
            ..SimOptions::default()
        }
    }

    /// Runs `lanes` batched and one by one; returns the largest difference over every channel
    /// and sample.
    fn worst<M: LaneModel, R: Road + ?Sized, const L: usize>(
        lanes: [Scenario<'_, M, R>; L],
    ) -> f64 {
        let mut batched: [Response; L] = core::array::from_fn(|_| Response::default());
        simulate_lanes(lanes, &opts(), &mut batched).unwrap();
        let mut worst = 0.0f64;
        for (lane, got) in lanes.iter().zip(&batched) {
            let own = SimOptions {
                speed: lane.speed,
                ..opts()
            };
            let want = record(lane.model, lane.road, &own).unwrap();
            assert_eq!(got.len(), want.len());
            for (a, b) in got.rows().zip(want.rows()) {
                for (x, y) in a.iter().zip(b) {
                    worst = worst.max((x - y).abs() / y.abs().max(1e-3));
                }
            }
        }
        worst
    }

    #[test]
    fn a_damping_sweep_at_one_speed_gives_the_one_at_a_time_numbers_exactly() {
        let road = Step::new(0.1, 10.0).unwrap();
        let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
            let mut car = Paper8x8::paper();
            car.set_damping([10_000.0 * (j + 1) as f64, 20_000.0, 30_000.0, 5_000.0])
                .unwrap();
            car
        });
        let lanes: [Scenario<'_, Paper8x8, Step>; 4] = core::array::from_fn(|j| Scenario {
            model: &cars[j],
            road: &road,
            speed: 10.0,
        });
        assert_eq!(worst(lanes), 0.0);
    }

    #[test]
    fn a_speed_sweep_matches_one_at_a_time_runs_to_the_error_of_the_method() {
        let road = HalfSineBump::new(0.08, 1.5, 12.0).unwrap();
        let car = Paper4x4::paper();
        let lanes: [Scenario<'_, Paper4x4, HalfSineBump>; 3] =
            [7.0, 11.0, 19.0].map(|speed| Scenario {
                model: &car,
                road: &road,
                speed,
            });
        let w = worst(lanes);
        assert!(w < 1e-7, "{w}"); // RK4 at dt = 1e-3 is itself accurate to ~1e-8 here
    }

    #[test]
    fn lane_peaks_are_the_peaks_of_each_lanes_samples() {
        let road = Step::new(0.1, 10.0).unwrap();
        let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
            let mut car = Paper8x8::paper();
            car.set_damping([8_000.0 * (j + 1) as f64; 4]).unwrap();
            car
        });
        let lanes: [Scenario<'_, Paper8x8, Step>; 4] = core::array::from_fn(|j| Scenario {
            model: &cars[j],
            road: &road,
            speed: 10.0,
        });
        let mut peaks = LanePeaks::default();
        simulate_lanes(lanes, &opts(), &mut peaks).unwrap();
        for (j, car) in cars.iter().enumerate() {
            let r = record(
                car,
                &road,
                &SimOptions {
                    speed: 10.0,
                    ..opts()
                },
            )
            .unwrap();
            let (t, z, p) = (
                r.column("t").unwrap(),
                r.column("bounce").unwrap(),
                r.column("pitch").unwrap(),
            );
            let max_bounce = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let k = (0..p.len()).fold(0, |k, i| if p[i].abs() > p[k].abs() { i } else { k });
            // Refined between samples: at or above the sampled peaks, by less than
            // max|y''| dt² / 8 (|y''| < 10 m/s², rad/s² here), within a step of them, and the
            // very figures Metrics gives.
            let slack = 10.0 * 1e-6 / 8.0;
            let (b, a) = (peaks.max_bounce.0[j], peaks.max_abs_pitch.0[j]);
            assert!(
                b >= max_bounce && b - max_bounce < slack,
                "{b} {max_bounce}"
            );
            assert!(a >= p[k].abs() && a - p[k].abs() < slack, "{a} {}", p[k]);
            assert!((peaks.t_max_abs_pitch.0[j] - t[k]).abs() <= 1e-3);
            let mut m = crate::Metrics::default();
            simulate(
                car,
                &road,
                &SimOptions {
                    speed: 10.0,
                    ..opts()
                },
                &mut m,
            )
            .unwrap();
            assert_eq!(m.get("bounce").unwrap().max, b);
            assert_eq!(m.get("pitch").unwrap().max_abs(), a);
        }
    }

    /// The AVX2 copy of the loop and the build's own give the same numbers to the last bit: no
    /// contraction into FMA, the same operations in the same order. (On a CPU without AVX2 there
    /// is no second copy to compare, and the test says so.)
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_avx2_loop_gives_the_numbers_of_the_plain_one() {
        if !std::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        let road = HalfSineBump::new(0.08, 1.5, 12.0).unwrap();
        let car = Paper4x4::paper();
        let lanes: [Scenario<'_, Paper4x4, HalfSineBump>; 4] =
            [7.0, 11.0, 19.0, 23.0].map(|speed| Scenario {
                model: &car,
                road: &road,
                speed,
            });
        let (mut plain, mut avx2): ([Response; 4], [Response; 4]) = Default::default();
        Batch::new(&lanes, &opts()).rk4(&mut plain).unwrap();
        // SAFETY: the CPU supports AVX2, checked above.
        unsafe { Batch::new(&lanes, &opts()).rk4_avx2(&mut avx2) }.unwrap();
        for (a, b) in plain.iter().zip(&avx2) {
            assert_eq!(a.len(), b.len());
            assert!(a.rows().zip(b.rows()).all(|(x, y)| x == y));
        }
    }

    #[test]
    fn only_rk4_is_batched() {
        let road = Step::new(0.1, 10.0).unwrap();
        let car = Paper4x4::paper();
        let lanes = [Scenario {
            model: &car,
            road: &road,
            speed: 10.0,
        }];
        let opts = SimOptions {
            method: Method::Exact,
            ..opts()
        };
        let mut out = [Response::default()];
        assert!(matches!(
            simulate_lanes(lanes, &opts, &mut out),
            Err(SimError::InvalidOption(crate::check::OutOfRange {
                field: "method",
                ..
            }))
        ));
    }
}
