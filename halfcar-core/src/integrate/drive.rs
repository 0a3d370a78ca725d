//! What every integrator shares: the output grid, the breakpoints it must not step across, the
//! road under each wheel, and the hand-over of samples to the observer.

use super::stop::Stop;
use crate::error::SimError;
use crate::integrate::SimOptions;
use crate::model::{Model, state_names};
use crate::response::{Observer, Sample};
use crate::road::{Excitation, Road};

/// Steps at least taken over a curved stretch of road shorter than this many output steps:
/// with 16, a cosine crest is sampled within `1 - cos(π/16) ≈ 2 %` of its height's
/// curvature term and RK4's error per step there is `(ω h)⁵ / 120` with `h ≤ dt / 16`.
pub const SUBSTEPS: usize = 16;

/// The breakpoint times a run must not step across (a wheel meets a kink or a jump of the road),
/// walked forward once, and how long the road pieces last found stay valid. Shared by [`Drive`]
/// and the batched lanes.
#[derive(Debug)]
pub(crate) struct Stretches {
    breakpoints: Vec<f64>,
    cursor: usize,
    /// Breakpoints closer than this to a step's end are taken as on it.
    tol: f64,
    /// The pieces hold for steps ending no later than this (the next breakpoint after the one
    /// they were found at): between breakpoints no wheel changes piece, so they are not looked
    /// up again (a binary search per wheel per step on a sampled road).
    pieces_until: f64,
}

impl Stretches {
    /// Over sorted, distinct `breakpoints` (s), for steps of `dt` s.
    pub fn new(breakpoints: Vec<f64>, dt: f64) -> Self {
        Stretches {
            breakpoints,
            cursor: 0,
            tol: 1e-9 * dt,
            pieces_until: f64::NEG_INFINITY,
        }
    }

    /// The end of the smooth stretch that starts at `s`, no later than `b`: the first breakpoint
    /// clearly inside `(s, b)`, else `b`. Calls must come with `s` non-decreasing.
    #[inline(always)]
    pub fn end(&mut self, s: f64, b: f64) -> f64 {
        while self.cursor < self.breakpoints.len() && self.breakpoints[self.cursor] <= s + self.tol
        {
            self.cursor += 1;
        }
        match self.breakpoints.get(self.cursor) {
            Some(&t) if t < b - self.tol => t,
            _ => b,
        }
    }

    /// The start of the stretch of the last [`Stretches::end`] call and the longest step (s)
    /// on it when its road is curved: a smooth stretch between breakpoints shorter than
    /// [`SUBSTEPS`] output steps `dt` (a short bump) is stepped at the [`SUBSTEPS`] equal
    /// divisions of its whole length, so a crest that one output step would jump over is
    /// stepped through (and the crest of a symmetric bump is a step's end).
    #[inline(always)]
    fn short_stretch(&self, dt: f64) -> Option<(f64, f64)> {
        let next = *self.breakpoints.get(self.cursor)?;
        let prev = *self.breakpoints.get(self.cursor.checked_sub(1)?)?;
        (next - prev < SUBSTEPS as f64 * dt).then(|| (prev, (next - prev) / SUBSTEPS as f64))
    }

    /// The end of a step from `s` towards `e` (from the last [`Stretches::end`]) on a curved
    /// road: the next division of a short stretch ([`Stretches::short_stretch`]), else `e`.
    #[inline(always)]
    pub fn substep_end(&self, s: f64, e: f64, dt: f64) -> f64 {
        let Some((start, h)) = self.short_stretch(dt) else {
            return e;
        };
        // Divisions from the stretch's start, never accumulated; `s` on a division counts as it.
        let node = start + (((s - start) / h + 1e-6).floor() + 1.0) * h;
        if node < e - self.tol { node } else { e }
    }

    /// Whether a step ending at `b`, from the `s` of the last [`Stretches::end`] call, needs
    /// the road pieces looked up again; if it does, they then hold until the next breakpoint.
    #[inline(always)]
    pub fn pieces_stale(&mut self, b: f64) -> bool {
        if b <= self.pieces_until + self.tol {
            return false;
        }
        // `end` has moved the cursor past every breakpoint at or before `s`.
        self.pieces_until = self
            .breakpoints
            .get(self.cursor)
            .copied()
            .unwrap_or(f64::INFINITY);
        true
    }
}

/// Which time the road heights held are for. RK4 evaluates its two middle stages at one time
/// and ends a step where the next starts, so half of its road evaluations are repeats; on level
/// pieces the heights found once hold until the pieces change.
#[derive(Clone, Copy, Debug)]
pub(crate) struct HeightCache {
    /// NaN when no heights are held for the current pieces.
    t: f64,
    /// Every wheel is on a level piece.
    flat: bool,
    /// Heights are held and every wheel is on a level piece: they serve at any time (one
    /// test per evaluation, four per step).
    level: bool,
}

impl HeightCache {
    pub fn new() -> Self {
        HeightCache {
            t: f64::NAN,
            flat: false,
            level: false,
        }
    }

    /// The pieces changed; `flat` says whether they are all level.
    #[inline(always)]
    pub fn pieces_changed(&mut self, flat: bool) {
        self.t = f64::NAN;
        self.flat = flat;
        self.level = false;
    }

    /// Whether the heights held serve at `t`.
    #[inline(always)]
    pub fn holds(&self, t: f64) -> bool {
        self.level || t == self.t
    }

    /// The heights held are now those at `t`.
    #[inline(always)]
    pub fn set(&mut self, t: f64) {
        self.t = t;
        self.level = self.flat;
    }
}

pub(crate) struct Drive<'a, M: Model, R: Road + ?Sized> {
    pub model: &'a M,
    pub opts: &'a SimOptions,
    exc: Excitation<'a, R>,
    pieces: M::Wheels<usize>,
    pub road: M::Wheels<f64>,
    heights: HeightCache,
    stretches: Stretches,
    /// Some wheel is on a piece that is neither level nor straight.
    curved: bool,
    /// A sample with a tyre in tension is an error ([`Drive::refuse_tension`]).
    refuse_tension: bool,
}

impl<'a, M: Model, R: Road + ?Sized> Drive<'a, M, R> {
    pub fn new(model: &'a M, road: &'a R, opts: &'a SimOptions) -> Self {
        let exc = Excitation::new(road, opts.speed, model.positions());
        let t_last = opts.steps() as f64 * opts.dt;
        Drive {
            stretches: Stretches::new(exc.breakpoint_times(0.0, t_last + opts.dt), opts.dt),
            exc,
            pieces: model.zero_wheels(),
            road: model.zero_wheels(),
            heights: HeightCache::new(),
            curved: false,
            refuse_tension: false,
            model,
            opts,
        }
    }

    /// Makes every sample with a tyre in tension (its force change below its floor, the wheel
    /// in the air) end the run with [`SimError::ExactContactLost`]: for the exact method, whose
    /// linear solution holds only while every tyre pushes.
    pub fn refuse_tension(&mut self, on: bool) {
        self.refuse_tension = on;
    }

    /// The road.
    pub fn road(&self) -> &'a R {
        self.exc.road()
    }

    /// The state the run starts from ([`SimOptions::initial`]).
    pub fn initial(&self) -> M::State {
        super::initial_state(
            self.model,
            self.exc.road(),
            self.opts.speed,
            self.opts.initial,
        )
    }

    /// Output time `k`: computed, never accumulated.
    #[inline]
    pub fn time(&self, k: usize) -> f64 {
        k as f64 * self.opts.dt
    }

    /// [`Stretches::end`].
    #[inline]
    pub fn stretch_end(&mut self, s: f64, b: f64) -> f64 {
        self.stretches.end(s, b)
    }

    /// Fixes the road piece of every wheel for a step from `a` to `b` that crosses no
    /// breakpoint; `a` is the `s` of the last [`Drive::stretch_end`] call.
    #[inline]
    pub fn enter(&mut self, a: f64, b: f64) {
        if self.stretches.pieces_stale(b) {
            self.exc.pieces(a, b, self.pieces.as_mut());
            let road = self.exc.road();
            let flat = self.pieces.as_ref().iter().all(|&p| road.piece_is_flat(p));
            self.heights.pieces_changed(flat);
            self.curved = !flat && !road.is_piecewise_linear();
        }
    }

    /// Where a step from `s` towards `e` (the last [`Drive::enter`]) ends: `e`, or sooner on
    /// a short curved stretch ([`Stretches::substep_end`]).
    #[inline]
    pub fn substep_end(&self, s: f64, e: f64) -> f64 {
        if self.curved {
            self.stretches.substep_end(s, e, self.opts.dt)
        } else {
            e
        }
    }

    /// Road heights at `t` on the current pieces, into `self.road`.
    #[inline]
    pub fn road_at(&mut self, t: f64) {
        if !self.heights.holds(t) {
            self.exc
                .heights(t, self.pieces.as_ref(), self.road.as_mut());
            self.heights.set(t);
        }
    }

    /// `ẋ` at `t` on the current pieces.
    #[inline]
    pub fn eval(&mut self, t: f64, x: &M::State, dx: &mut M::State) {
        self.road_at(t);
        self.model.derivative(x, &self.road, dx);
    }

    /// Hands the state at `t` to the observer after checking that it and its rate (whence the
    /// accelerations and tyre forces) are finite: as a sample of the output grid (`on_grid`), or
    /// as a state between output times ([`Observer::observe_between`]). `self.road` must hold
    /// the heights at `t` that `rate` was computed with.
    #[inline]
    pub fn emit<O: Observer>(
        &self,
        t: f64,
        x: &M::State,
        rate: &M::State,
        observer: &mut O,
        on_grid: bool,
    ) -> Result<(), Stop> {
        let state = x.as_ref();
        // A sum is finite only if every term is: one add per value, in pairs (this runs once
        // per output sample; a test per value took 33 of the 8x8's 540 instructions a step).
        // Finite values whose sum overflows are checked one by one, and pass.
        if !finite(state, rate.as_ref()) {
            return Err(self.non_finite(t, state, rate.as_ref()).into());
        }
        if self.refuse_tension
            && let Some(axle) = self.in_tension(state)
        {
            return Err(SimError::ExactContactLost { axle, t }.into());
        }
        let sample = Sample {
            t,
            state,
            rate: rate.as_ref(),
            road: self.road.as_ref(),
            envelope: self.road.as_ref(),
            positions: self.model.positions(),
            tyre_stiffness: self.model.tyre_stiffness(),
            tyre_floor: self.model.tyre_floor(),
        };
        if on_grid {
            observer.observe(&sample);
        } else {
            observer.observe_between(&sample);
        }
        if observer.done() {
            return Err(Stop::Done);
        }
        Ok(())
    }

    /// The first axle (1-based) whose tyre would pull in `state`.
    fn in_tension(&self, state: &[f64]) -> Option<usize> {
        let (kw, floor) = (self.model.tyre_stiffness(), self.model.tyre_floor());
        let road = self.road.as_ref();
        (0..road.len())
            .find(|&i| kw[i] * (road[i] - state[2 + i]) < floor[i])
            .map(|i| i + 1)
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
    ) -> Result<(), Stop> {
        let e = self.stretch_end(t, t + self.opts.dt);
        self.enter(t, e);
        self.eval(t, x, rate);
        self.emit(t, x, rate, observer, true)
    }
}

/// Whether every value of both is finite: from their sum, or one by one where it is not
/// (finite values whose sum overflows).
#[inline(always)]
fn finite(state: &[f64], rate: &[f64]) -> bool {
    (sum(state) + sum(rate)).is_finite() || all_finite(state, rate)
}

/// The sum of `v`, in two running sums (one add per pair of values, where one running sum
/// would be a chain of adds in sequence).
#[inline(always)]
fn sum(v: &[f64]) -> f64 {
    let mut pairs = v.chunks_exact(2);
    let mut acc = [0.0; 2];
    for p in &mut pairs {
        acc[0] += p[0];
        acc[1] += p[1];
    }
    acc[0] + acc[1] + pairs.remainder().iter().sum::<f64>()
}

/// Whether every value of both is finite, one by one.
#[cold]
fn all_finite(state: &[f64], rate: &[f64]) -> bool {
    state.iter().chain(rate).all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::finite;

    #[test]
    fn finiteness_is_every_values_not_the_sums() {
        let ones = [1.0; 12];
        assert!(finite(&ones, &ones));
        // Sums that overflow, of finite values (in the pairs, across them, in the odd one).
        assert!(finite(
            &[f64::MAX, f64::MAX, 1.0],
            &[-f64::MAX, -f64::MAX, f64::MAX]
        ));
        for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            for i in 0..3 {
                let mut v = [1.0, -1e308, 2.0];
                v[i] = bad;
                assert!(!finite(&v, &ones) && !finite(&ones, &v), "{bad} at {i}");
            }
        }
        // Infinities of both signs, whose sum is NaN.
        assert!(!finite(&[f64::INFINITY], &[f64::NEG_INFINITY]));
    }
}
