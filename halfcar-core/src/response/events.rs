//! What each axle's nonlinear elements did in a run: when its wheel left the ground and for how
//! long, and how far it went into its bump and rebound stops. Streamed like [`Metrics`]
//! (nothing of the history is kept).
//!
//! [`Metrics`]: super::Metrics

use super::{Observer, Sample};
use crate::model::Model;
use crate::nonlinear::Contact;
use crate::ride::{GRAVITY, static_loads};

/// The events of every axle of one run, front first.
///
/// ```
/// use halfcar_core::{simulate, AxleEvents, Paper8x8, SimOptions, road::HalfSineBump};
/// let car = Paper8x8::paper();
/// let bump = HalfSineBump::builder().height(0.2).length(0.5).at_distance(5.0).unwrap();
/// let opts = SimOptions { speed: 60.0 / 3.6, t_end: 3.0, ..SimOptions::default() };
/// let mut events = AxleEvents::new(&car, opts.dt);
/// simulate(&car, &bump, &opts, &mut events).unwrap();
/// let front = &events.axles[0];
/// assert!(front.lift_off_at.is_some() && front.airborne_s > 0.0); // 20 cm at 60 km/h
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AxleEvents {
    /// The tyre law of the run: under linear contact "airborne" means the tyre pulled.
    pub contact: Contact,
    /// One entry per axle.
    pub axles: Vec<AxleEvent>,
    #[cfg_attr(feature = "serde", serde(skip))]
    dt: f64,
    #[cfg_attr(feature = "serde", serde(skip))]
    static_load: Vec<f64>,
    #[cfg_attr(feature = "serde", serde(skip))]
    stops: Vec<[(f64, f64); 2]>,
    /// Some axle has a stop: without one the per-sample pass skips them (it runs on every
    /// sample of every run of the CLI, beside the metrics).
    #[cfg_attr(feature = "serde", serde(skip))]
    any_stop: bool,
}

/// What one axle did.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AxleEvent {
    /// Axle, 1-based from the front.
    pub axle: usize,
    /// Static tyre load, N.
    pub static_load: f64,
    /// First output time with the wheel off the ground (its tyre force at or below zero: under
    /// linear contact, the tyre pulling), s.
    pub lift_off_at: Option<f64>,
    /// Time off the ground over the output grid, s (samples off it times `dt`).
    pub airborne_s: f64,
    /// The bump stop's contact, if it touched.
    pub bump_stop: Option<StopContact>,
    /// The rebound stop's contact, if it touched.
    pub rebound_stop: Option<StopContact>,
}

/// How a stop was met.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StopContact {
    /// First time in contact, s.
    pub first_at: f64,
    /// Largest penetration past the gap, m.
    pub peak_penetration_m: f64,
    /// Its time, s.
    pub t_peak: f64,
    /// The stop's force there, N.
    pub peak_force_n: f64,
}

impl AxleEvents {
    /// For a run of `model` with output step `dt` (s).
    pub fn new<M: Model>(model: &M, dt: f64) -> Self {
        let p = model.params();
        let static_load = static_loads(model.positions(), &p, GRAVITY);
        let stops: Vec<[(f64, f64); 2]> = (0..p.axles())
            .map(|i| {
                let e = p.nonlinear.axle(i, p.cb[i]);
                [(e.bump_gap, e.bump_k), (e.rebound_gap, e.rebound_k)]
            })
            .collect();
        let any_stop = stops
            .iter()
            .flatten()
            .any(|&(gap, k)| k > 0.0 && gap.is_finite());
        AxleEvents {
            contact: model.contact(),
            axles: static_load
                .iter()
                .enumerate()
                .map(|(i, &load)| AxleEvent {
                    axle: i + 1,
                    static_load: load,
                    ..AxleEvent::default()
                })
                .collect(),
            dt,
            static_load,
            stops,
            any_stop,
        }
    }

    /// Whether any wheel left the ground or any stop was touched.
    pub fn any(&self) -> bool {
        self.axles
            .iter()
            .any(|a| a.lift_off_at.is_some() || a.bump_stop.is_some() || a.rebound_stop.is_some())
    }

    /// Out of line: the callers test `any_stop` first, and the call is not paid without stops.
    #[inline(never)]
    fn stops(&mut self, s: &Sample<'_>) {
        for (i, event) in self.axles.iter_mut().enumerate() {
            let defl = s.deflection(i);
            let [bump, rebound] = self.stops[i];
            for ((gap, k), penetration, contact) in [
                (bump, -defl - bump.0, &mut event.bump_stop),
                (rebound, defl - rebound.0, &mut event.rebound_stop),
            ] {
                if !(penetration > 0.0 && k > 0.0 && gap.is_finite()) {
                    continue;
                }
                let c = contact.get_or_insert(StopContact {
                    first_at: s.t,
                    ..StopContact::default()
                });
                if penetration > c.peak_penetration_m {
                    c.peak_penetration_m = penetration;
                    c.t_peak = s.t;
                    c.peak_force_n = k * penetration;
                }
            }
        }
    }
}

impl Observer for AxleEvents {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        let n = self.axles.len();
        let (kw, ze, zw) = (&s.tyre_stiffness[..n], &s.envelope[..n], &s.state[2..2 + n]);
        let loads = &self.static_load[..n];
        // One branch-free test over every axle first, which the compiler vectorises over the
        // zipped slices (an indexed fold was 26 instructions a sample on the 8x8): a wheel in
        // the air is rare, and this runs on every sample of every CLI run.
        let lifted = kw
            .iter()
            .zip(ze)
            .zip(zw)
            .zip(loads)
            .fold(false, |any, (((k, e), w), p)| any | (k * (e - w) <= -p));
        if lifted {
            for (i, event) in self.axles.iter_mut().enumerate() {
                if kw[i] * (ze[i] - zw[i]) <= -loads[i] {
                    event.lift_off_at.get_or_insert(s.t);
                    event.airborne_s += self.dt;
                }
            }
        }
        if self.any_stop {
            self.stops(s);
        }
    }

    fn observe_between(&mut self, s: &Sample<'_>) {
        if self.any_stop {
            self.stops(s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Nonlinear, Params, RuntimeModel};

    #[test]
    fn a_stop_is_met_past_its_gap_and_the_air_below_the_static_load() {
        let mut p = Params::paper(2);
        p.nonlinear = Nonlinear {
            bump_gap: Some(vec![0.05; 2]),
            bump_k: Some(vec![1e6, 0.0]),
            ..Nonlinear::default()
        };
        let car = RuntimeModel::new(vec![2.0, -2.0], p).unwrap();
        let mut e = AxleEvents::new(&car, 1e-3);
        let load = e.axles[0].static_load;
        // The hull 4 cm down and wheel 1 3 cm up: 7 cm of compression, 2 cm into its stop, on a
        // tyre still loaded (Kw = 1.25e6 N/m takes 3.75 kN of its load). Wheel 2 (no stop of
        // its own) 1 mm higher than its tyre's static deflection: in the air.
        let lift = load / 1.25e6 + 1e-3;
        let state = [-0.04, 0.0, 0.03, lift, 0.0, 0.0, 0.0, 0.0];
        let sample = Sample {
            t: 0.5,
            state: &state,
            rate: &[0.0; 8],
            road: &[0.0; 2],
            envelope: &[0.0; 2],
            positions: &[2.0, -2.0],
            tyre_stiffness: &[1.25e6; 2],
            tyre_floor: &[-load; 2],
        };
        e.observe(&sample);
        let (front, rear) = (&e.axles[0], &e.axles[1]);
        let stop = front.bump_stop.unwrap();
        assert!((stop.peak_penetration_m - 0.02).abs() < 1e-15);
        assert!((stop.peak_force_n - 2e4).abs() < 1e-9);
        assert_eq!((front.lift_off_at, rear.lift_off_at), (None, Some(0.5)));
        assert_eq!(rear.airborne_s, 1e-3);
        assert!(rear.bump_stop.is_none() && e.any());
    }
}
