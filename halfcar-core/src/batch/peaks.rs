//! [`LanePeaks`]: peak bounce and |pitch| of every lane, kept in lanes; [`Peaks`], one lane's.

use super::observer::{LaneObserver, LaneSample};
use crate::lanes::Lanes;
use crate::response::hermite::{hermite_turning_point, opposite};

/// Peak bounce and peak |pitch| of every lane, kept in lanes: what a speed or damping sweep
/// keeps of each run, without taking the lanes apart.
///
/// ```
/// use halfcar_core::batch::{LanePeaks, Scenario, simulate_lanes};
/// use halfcar_core::{Paper4x4, SimOptions, road::Step};
/// let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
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
    /// The peaks of lane `j`.
    ///
    /// # Panics
    /// If `j >= L`.
    #[track_caller]
    pub fn lane(&self, j: usize) -> Peaks {
        Peaks {
            max_bounce: self.max_bounce.0[j],
            max_abs_pitch: self.max_abs_pitch.0[j],
            t_max_abs_pitch: self.t_max_abs_pitch.0[j],
        }
    }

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

/// What a sweep keeps of one run: peak bounce and peak |pitch|, refined between samples as
/// [`Metrics`](crate::Metrics) refines them (so they equal its `bounce` max and `pitch`
/// `max_abs()` for a run of the same numbers).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Peaks {
    /// Largest bounce, m (signed: the highest the hull rises).
    pub max_bounce: f64,
    /// Largest |pitch|, rad.
    pub max_abs_pitch: f64,
    /// Time of the first largest |pitch|, s.
    pub t_max_abs_pitch: f64,
}
