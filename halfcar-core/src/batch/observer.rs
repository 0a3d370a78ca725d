//! What takes the samples of a batch: [`LaneSample`] (every lane at one time) and the
//! [`LaneObserver`] trait, with its implementation for an array of ordinary [`Observer`]s (each
//! fed its own lane, transposed on the stack).

use crate::lanes::Lanes;
use crate::response::{Observer, Sample};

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
    /// Floor of each tyre's force change per axle of each lane, N
    /// ([`Sample::tyre_floor`]).
    pub tyre_floor: [&'a [f64]; L],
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
/// let road = Step::builder().height(0.1).at_distance(5.0).unwrap();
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
                    envelope: &z[..w],
                    positions: s.positions,
                    tyre_stiffness: s.tyre_stiffness[j],
                    tyre_floor: s.tyre_floor[j],
                },
            );
        }
    }
}
