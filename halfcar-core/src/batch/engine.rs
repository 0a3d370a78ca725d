//! The batch engine: `L` scenarios of one layout stepped by classic RK4 in [`Lanes<L>`], their
//! roads split at the union of every lane's breakpoints, compiled for AVX2 where the CPU has it.

use super::observer::{LaneObserver, LaneSample};
use super::scenario::Scenario;
use crate::error::SimError;
use crate::integrate::SimOptions;
use crate::integrate::drive::{HeightCache, Stretches};
use crate::integrate::rk4::{axpy, combine};
use crate::integrate::stop::Stop;
use crate::lanes::{Lanes, flat, flat_mut};
use crate::model::{LaneModel, state_names};
use crate::road::{Excitation, Road};

/// The road side of a batch: every lane's excitation, pieces and heights, and the union of
/// their breakpoints.
pub(super) struct Batch<'a, M: LaneModel, R: Road + ?Sized, const L: usize> {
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
    pub(super) fn new(lanes: &[Scenario<'a, M, R>; L], opts: &SimOptions) -> Self {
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
        let mut start = model.lane_zero::<Lanes<L>>();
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
    ) -> Result<(), Stop> {
        let all_finite = |v: &[Lanes<L>]| flat(v).iter().fold(true, |ok, c| ok & c.is_finite());
        if !(all_finite(x.as_ref()) & all_finite(rate.as_ref())) {
            return Err(self.non_finite(t, x.as_ref(), rate.as_ref()).into());
        }
        let sample = LaneSample {
            t,
            state: x.as_ref(),
            rate: rate.as_ref(),
            road: self.road.as_ref(),
            positions: self.models[0].positions(),
            tyre_stiffness: self.models.map(|m| m.tyre_stiffness()),
            tyre_floor: self.models.map(|m| m.tyre_floor()),
        };
        if on_grid {
            observer.observe_lanes(&sample);
        } else {
            observer.observe_lanes_between(&sample);
        }
        if observer.done() {
            return Err(Stop::Done);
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
    pub(super) fn rk4_dispatch<O: LaneObserver<L>>(
        &mut self,
        observer: &mut O,
    ) -> Result<(), Stop> {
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
    unsafe fn rk4_avx2<O: LaneObserver<L>>(&mut self, observer: &mut O) -> Result<(), Stop> {
        self.rk4(observer)
    }

    #[inline(always)]
    fn rk4<O: LaneObserver<L>>(&mut self, observers: &mut O) -> Result<(), Stop> {
        let mut x = self.start.clone();
        let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
            (x.clone(), x.clone(), x.clone(), x.clone(), x.clone());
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
    use crate::road::HalfSineBump;
    use crate::{Paper4x4, Response};

    fn opts() -> SimOptions {
        SimOptions {
            t_end: 2.5,
            dt: 1e-3,
            ..SimOptions::default()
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
        let road = HalfSineBump::builder()
            .height(0.08)
            .length(1.5)
            .at_distance(12.0)
            .unwrap();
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
}
