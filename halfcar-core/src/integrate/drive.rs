//! What every integrator shares: the output grid, the breakpoints it must not step across, the
//! road under each wheel, and the hand-over of samples to the observer.

use crate::error::SimError;
use crate::integrate::SimOptions;
use crate::model::{Model, state_names};
use crate::response::{Observer, Sample};
use crate::road::{Excitation, Road};

pub(crate) struct Drive<'a, M: Model, R: Road + ?Sized> {
    pub model: &'a M,
    pub opts: &'a SimOptions,
    exc: Excitation<'a, R>,
    pieces: M::Wheels<usize>,
    pub road: M::Wheels<f64>,
    /// The time `road` holds the heights for, on the current pieces; NaN when it holds none.
    /// RK4 evaluates its two middle stages at one time and ends a step where the next starts, so
    /// half of its road evaluations are repeats.
    road_t: f64,
    /// Every wheel is on a level piece: `road` then holds for any time until the pieces change.
    flat: bool,
    /// The pieces hold for steps ending no later than this (the next breakpoint after the one
    /// they were found at): between breakpoints no wheel changes piece, so they are not looked
    /// up again (a binary search per wheel per step on a sampled road).
    pieces_until: f64,
    breakpoints: Vec<f64>,
    cursor: usize,
    /// Breakpoints closer than this to a step's end are taken as on it.
    tol: f64,
}

impl<'a, M: Model, R: Road + ?Sized> Drive<'a, M, R> {
    pub fn new(model: &'a M, road: &'a R, opts: &'a SimOptions) -> Self {
        let exc = Excitation::new(road, opts.speed, model.positions());
        let t_last = opts.steps() as f64 * opts.dt;
        Drive {
            breakpoints: exc.breakpoint_times(0.0, t_last + opts.dt),
            exc,
            pieces: model.zero_wheels(),
            road: model.zero_wheels(),
            road_t: f64::NAN,
            flat: false,
            pieces_until: f64::NEG_INFINITY,
            model,
            opts,
            cursor: 0,
            tol: 1e-9 * opts.dt,
        }
    }

    /// Output time `k`: computed, never accumulated.
    #[inline]
    pub fn time(&self, k: usize) -> f64 {
        k as f64 * self.opts.dt
    }

    /// The end of the smooth stretch that starts at `s`, no later than `b`: the first breakpoint
    /// clearly inside `(s, b)`, else `b`. Calls must come with `s` non-decreasing.
    #[inline]
    pub fn stretch_end(&mut self, s: f64, b: f64) -> f64 {
        while self.cursor < self.breakpoints.len() && self.breakpoints[self.cursor] <= s + self.tol
        {
            self.cursor += 1;
        }
        match self.breakpoints.get(self.cursor) {
            Some(&t) if t < b - self.tol => t,
            _ => b,
        }
    }

    /// Fixes the road piece of every wheel for a step from `a` to `b` that crosses no breakpoint.
    #[inline]
    pub fn enter(&mut self, a: f64, b: f64) {
        if b <= self.pieces_until + self.tol {
            return;
        }
        let next = self.breakpoints.partition_point(|&t| t <= a + self.tol);
        self.pieces_until = self.breakpoints.get(next).copied().unwrap_or(f64::INFINITY);
        if self.exc.pieces_changed(a, b, self.pieces.as_mut()) || self.road_t.is_nan() {
            self.road_t = f64::NAN;
            let road = self.exc.road();
            self.flat = self.pieces.as_ref().iter().all(|&p| road.piece_is_flat(p));
        }
    }

    /// Road heights at `t` on the current pieces, into `self.road`.
    #[inline]
    pub fn road_at(&mut self, t: f64) {
        // On level pieces the heights found once hold until the pieces change (which sets
        // `road_t` to NaN).
        if t != self.road_t && (!self.flat || self.road_t.is_nan()) {
            self.exc
                .heights(t, self.pieces.as_ref(), self.road.as_mut());
            self.road_t = t;
        }
    }

    /// `ẋ` at `t` on the current pieces.
    #[inline]
    pub fn eval(&mut self, t: f64, x: &M::State, dx: &mut M::State) {
        self.road_at(t);
        self.model.derivative(x, &self.road, dx);
    }

    /// Hands a sample to the observer after checking that the state and its rate (whence the
    /// accelerations and tyre forces) are finite. `self.road` must hold the heights at `t` that
    /// `rate` was computed with.
    pub fn emit<O: Observer>(
        &self,
        t: f64,
        x: &M::State,
        rate: &M::State,
        observer: &mut O,
    ) -> Result<(), SimError> {
        let state = x.as_ref();
        // One pass without early exit (it vectorises; this runs once per output sample); the
        // component is looked for only when something is not finite.
        let all_finite = |v: &[f64]| v.iter().fold(true, |ok, v| ok & v.is_finite());
        let finite = all_finite(state) & all_finite(rate.as_ref());
        if !finite {
            return Err(self.non_finite(t, state, rate.as_ref()));
        }
        observer.observe(&Sample {
            t,
            state,
            rate: rate.as_ref(),
            road: self.road.as_ref(),
            positions: self.model.positions(),
            tyre_stiffness: self.model.tyre_stiffness(),
        });
        Ok(())
    }

    /// The error naming the first non-finite component of `state`, else of `rate`.
    #[cold]
    fn non_finite(&self, t: f64, state: &[f64], rate: &[f64]) -> SimError {
        // Augmented states (sensitivities) are longer than the model's own: name by index there.
        let name = |j: usize| {
            state_names(self.model.axles())
                .get(j)
                .cloned()
                .unwrap_or_else(|| format!("state[{j}]"))
        };
        if let Some(j) = state.iter().position(|v| !v.is_finite()) {
            return SimError::NonFinite {
                t,
                component: name(j),
                value: state[j],
            };
        }
        let j = rate.iter().position(|v| !v.is_finite()).unwrap_or(0);
        SimError::NonFinite {
            t,
            component: format!("d({})/dt", name(j)),
            value: rate[j],
        }
    }

    /// Emits the sample at output time `t` with the road just after `t`.
    pub fn emit_at<O: Observer>(
        &mut self,
        t: f64,
        x: &M::State,
        rate: &mut M::State,
        observer: &mut O,
    ) -> Result<(), SimError> {
        let e = self.stretch_end(t, t + self.opts.dt);
        self.enter(t, e);
        self.eval(t, x, rate);
        self.emit(t, x, rate, observer)
    }
}
