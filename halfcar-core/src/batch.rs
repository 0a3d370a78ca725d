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
use crate::integrate::{Method, SimOptions};
use crate::model::{Model, state_names};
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
            fn $method(self, rhs: Self) -> Self {
                Lanes(core::array::from_fn(|j| self.0[j] $op rhs.0[j]))
            }
        }
    };
}
elementwise!(Add, add, +);
elementwise!(Sub, sub, -);
elementwise!(Mul, mul, *);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Lanes(self.0.map(|v| -v))
    }
}

impl<const L: usize> Mul<Lanes<L>> for f64 {
    type Output = Lanes<L>;
    #[inline(always)]
    fn mul(self, rhs: Lanes<L>) -> Lanes<L> {
        Lanes(rhs.0.map(|v| self * v))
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
/// `opts.speed` is ignored for each lane's own) and hands lane `j`'s samples, at `t = k dt`, to
/// `observers[j]`. Allocates only before the time loop.
///
/// Errors as [`simulate`](crate::simulate) would for the first lane that fails validation, or
/// the first non-finite state.
pub fn simulate_lanes<M: LaneModel, R: Road + ?Sized, O: Observer, const L: usize>(
    lanes: [Scenario<'_, M, R>; L],
    opts: &SimOptions,
    observers: &mut [O; L],
) -> Result<(), SimError> {
    if opts.method != Method::Rk4 {
        return Err(SimError::InvalidOption {
            field: "method",
            value: f64::NAN,
            allowed: "rk4 for batched lanes".into(),
        });
    }
    for lane in &lanes {
        let own = SimOptions {
            speed: lane.speed,
            ..opts.clone()
        };
        own.validate(lane.model)?;
    }
    let mut run = Batch::new(&lanes, opts);
    run.rk4(observers)?;
    for o in observers.iter_mut() {
        o.finish();
    }
    Ok(())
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
    /// Time the heights in `road` are for, on the current pieces (NaN: none).
    road_t: f64,
    breakpoints: Vec<f64>,
    cursor: usize,
    tol: f64,
    dt: f64,
    steps: usize,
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
        Batch {
            coef: M::lane_coefficients(models),
            models,
            exc,
            pieces: core::array::from_fn(|_| model.zero_wheels()),
            scalar: model.zero_wheels(),
            road: model.zero_wheels(),
            road_t: f64::NAN,
            breakpoints,
            cursor: 0,
            tol: 1e-9 * opts.dt,
            dt: opts.dt,
            steps,
        }
    }

    fn time(&self, k: usize) -> f64 {
        k as f64 * self.dt
    }

    /// As `Drive::stretch_end`, over the union of the lanes' breakpoints.
    fn stretch_end(&mut self, s: f64, b: f64) -> f64 {
        while self.cursor < self.breakpoints.len() && self.breakpoints[self.cursor] <= s + self.tol
        {
            self.cursor += 1;
        }
        match self.breakpoints.get(self.cursor) {
            Some(&t) if t < b - self.tol => t,
            _ => b,
        }
    }

    /// Fixes every lane's road pieces for a step from `a` to `b` that crosses no breakpoint of
    /// any lane; heights already computed stay valid if no piece changed.
    fn enter(&mut self, a: f64, b: f64) {
        let mut changed = false;
        for (exc, pieces) in self.exc.iter().zip(self.pieces.iter_mut()) {
            changed |= exc.pieces_changed(a, b, pieces.as_mut());
        }
        if changed {
            self.road_t = f64::NAN;
        }
    }

    fn road_at(&mut self, t: f64) {
        if t == self.road_t {
            return;
        }
        for (j, (exc, pieces)) in self.exc.iter().zip(&self.pieces).enumerate() {
            exc.heights(t, pieces.as_ref(), self.scalar.as_mut());
            for (z, &h) in self.road.as_mut().iter_mut().zip(self.scalar.as_ref()) {
                z.0[j] = h;
            }
        }
        self.road_t = t;
    }

    #[inline]
    fn eval(&mut self, t: f64, x: &M::LaneState<Lanes<L>>, dx: &mut M::LaneState<Lanes<L>>) {
        self.road_at(t);
        M::lane_derivative(&self.coef, x, &self.road, dx);
    }

    /// Hands lane `j` of `x`, `rate` and the current road to `observers[j]`.
    fn emit<O: Observer>(
        &self,
        t: f64,
        x: &M::LaneState<Lanes<L>>,
        rate: &M::LaneState<Lanes<L>>,
        observers: &mut [O; L],
    ) -> Result<(), SimError> {
        let mut xs = self.models[0].zero_state();
        let mut rs = self.models[0].zero_state();
        let mut zs = self.scalar.clone();
        for (j, observer) in observers.iter_mut().enumerate() {
            for (o, v) in xs.as_mut().iter_mut().zip(x.as_ref()) {
                *o = v.0[j];
            }
            for (o, v) in rs.as_mut().iter_mut().zip(rate.as_ref()) {
                *o = v.0[j];
            }
            for (o, v) in zs.as_mut().iter_mut().zip(self.road.as_ref()) {
                *o = v.0[j];
            }
            let state = xs.as_ref();
            if let Some(c) = state.iter().position(|v| !v.is_finite()) {
                return Err(SimError::NonFinite {
                    t,
                    component: state_names(self.models[j].axles())[c].clone(),
                    value: state[c],
                });
            }
            let model = self.models[j];
            observer.observe(&Sample {
                t,
                state,
                rate: rs.as_ref(),
                road: zs.as_ref(),
                positions: model.positions(),
                tyre_stiffness: model.tyre_stiffness(),
            });
        }
        Ok(())
    }

    fn rk4<O: Observer>(&mut self, observers: &mut [O; L]) -> Result<(), SimError> {
        let mut x = M::lane_zero::<Lanes<L>>();
        let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (x, x, x, x, x);
        for k in 0..self.steps {
            let (a, b) = (self.time(k), self.time(k + 1));
            let mut s = a;
            loop {
                let e = self.stretch_end(s, b);
                self.enter(s, e);
                self.eval(s, &x, &mut k1);
                if s == a {
                    self.emit(a, &x, &k1, observers)?;
                }
                let h = e - s;
                axpy::<L>(tmp.as_mut(), x.as_ref(), 0.5 * h, k1.as_ref());
                self.eval(s + 0.5 * h, &tmp, &mut k2);
                axpy::<L>(tmp.as_mut(), x.as_ref(), 0.5 * h, k2.as_ref());
                self.eval(s + 0.5 * h, &tmp, &mut k3);
                axpy::<L>(tmp.as_mut(), x.as_ref(), h, k3.as_ref());
                self.eval(e, &tmp, &mut k4);
                let h6 = h / 6.0;
                for ((((xi, &a1), &a2), &a3), &a4) in x
                    .as_mut()
                    .iter_mut()
                    .zip(k1.as_ref())
                    .zip(k2.as_ref())
                    .zip(k3.as_ref())
                    .zip(k4.as_ref())
                {
                    *xi = *xi + h6 * (a1 + 2.0 * (a2 + a3) + a4);
                }
                if e == b {
                    break;
                }
                s = e;
            }
        }
        let t = self.time(self.steps);
        let e = self.stretch_end(t, t + self.dt);
        self.enter(t, e);
        self.eval(t, &x, &mut k1);
        self.emit(t, &x, &k1, observers)
    }
}

/// `out = x + h k`, lane by lane.
#[inline(always)]
fn axpy<const L: usize>(out: &mut [Lanes<L>], x: &[Lanes<L>], h: f64, k: &[Lanes<L>]) {
    for ((o, &xi), &ki) in out.iter_mut().zip(x).zip(k) {
        *o = xi + h * ki;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{HalfSineBump, Step};
    use crate::{Paper4x4, Paper8x8, Response, record};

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
            car.set_damping(&[10_000.0 * (j + 1) as f64, 20_000.0, 30_000.0, 5_000.0])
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
            Err(SimError::InvalidOption {
                field: "method",
                ..
            })
        ));
    }
}
