//! A run's ride record: the histories that the ride metrics need, kept as a simulation streams
//! by, and the metrics computed from them.

use super::absorbed::absorbed_power;
use super::holding::{AxleHolding, HoldingStats};
use super::iso2631::{Exposure, PITCH_FACTOR, WE, WK, comfort_verdict, exposure};
use crate::response::{Observer, Sample};

/// Keeps, from time `settle` on, the hull's bounce, pitch and accelerations (at the centre of
/// gravity, at a seat, in pitch) and the road-holding statistics of every axle.
///
/// ```
/// use halfcar_core::{simulate, Model, RuntimeModel, SimOptions, road::HalfSineBump};
/// use halfcar_core::ride::{RideRecorder, static_loads, GRAVITY};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let loads = static_loads(car.positions(), &car.params(), GRAVITY);
/// let mut rec = RideRecorder::new(1.2, 0.0, loads);
/// let opts = SimOptions { speed: 10.0, t_end: 5.0, ..Default::default() };
/// simulate(&car, &HalfSineBump::builder().height(0.05).length(1.0).at_distance(10.0).unwrap(), &opts, &mut rec).unwrap();
/// let m = rec.metrics();
/// assert!(m.seat_wk.a_w > 0.0 && m.axles.len() == 2);
/// ```
#[derive(Clone, Debug, Default)]
pub struct RideRecorder {
    seat: f64,
    settle: f64,
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Hull bounce at the centre of gravity, m.
    pub bounce: Vec<f64>,
    /// Hull pitch, rad.
    pub pitch: Vec<f64>,
    /// Vertical acceleration at the centre of gravity, m/s².
    pub accel_cg: Vec<f64>,
    /// Vertical acceleration at the seat, m/s².
    pub accel_seat: Vec<f64>,
    /// Pitch acceleration, rad/s².
    pub pitch_accel: Vec<f64>,
    holding: Option<HoldingStats>,
    loads: Vec<f64>,
    forces: Vec<f64>,
    deflections: Vec<f64>,
}

impl RideRecorder {
    /// A record of the seat `seat` m ahead of the centre of gravity, from time `settle` s on, for
    /// axles with static tyre loads `loads` (N, see [`static_loads`](super::static_loads)).
    pub fn new(seat: f64, settle: f64, loads: Vec<f64>) -> Self {
        RideRecorder {
            seat,
            settle,
            loads,
            ..Default::default()
        }
    }

    /// The seat position, m ahead of the centre of gravity.
    pub fn seat(&self) -> f64 {
        self.seat
    }

    /// Output step, s (from the first two samples kept; 0 with fewer).
    pub fn dt(&self) -> f64 {
        if self.t.len() >= 2 {
            self.t[1] - self.t[0]
        } else {
            0.0
        }
    }

    /// The Wk-weighted vertical acceleration at the seat, m/s².
    pub fn weighted_seat(&self) -> Vec<f64> {
        WK.apply(&self.accel_seat, self.dt())
    }

    /// Every ride metric of the record.
    pub fn metrics(&self) -> RideMetrics {
        let dt = self.dt();
        let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt();
        let seat_wk = exposure(&self.weighted_seat(), dt);
        let cg_wk = exposure(&WK.apply(&self.accel_cg, dt), dt);
        let pitch_we = exposure(&WE.apply(&self.pitch_accel, dt), dt);
        let total = (seat_wk.a_w.powi(2) + (PITCH_FACTOR * pitch_we.a_w).powi(2)).sqrt();
        let axles = self
            .holding
            .as_ref()
            .map(|h| h.finish())
            .unwrap_or_default();
        let lift_off = axles.iter().any(|a| a.lift_off_samples > 0);
        RideMetrics {
            seat: self.seat,
            settle: self.settle,
            duration: self.t.len() as f64 * dt,
            dt,
            bounce_rms: rms(&self.bounce),
            pitch_rms: rms(&self.pitch),
            accel_cg_rms: rms(&self.accel_cg),
            accel_seat_rms: rms(&self.accel_seat),
            pitch_accel_rms: rms(&self.pitch_accel),
            cg_wk,
            seat_wk,
            pitch_we,
            seat_total: total,
            verdict: comfort_verdict(total),
            absorbed_power_seat: absorbed_power(&self.accel_seat, dt, 0.0),
            absorbed_power_cg: absorbed_power(&self.accel_cg, dt, 0.0),
            lift_off,
            axles,
        }
    }
}

impl Observer for RideRecorder {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t + 1e-12 < self.settle {
            return;
        }
        let n = s.axles();
        if self.holding.is_none() {
            let loads = if self.loads.len() == n {
                self.loads.clone()
            } else {
                vec![f64::INFINITY; n]
            };
            self.holding = Some(HoldingStats::new(loads));
            self.forces = vec![0.0; n];
            self.deflections = vec![0.0; n];
        }
        self.t.push(s.t);
        self.bounce.push(s.bounce());
        self.pitch.push(s.pitch());
        self.accel_cg.push(s.bounce_accel());
        self.accel_seat.push(s.accel_at(self.seat));
        self.pitch_accel.push(s.pitch_accel());
        for i in 0..n {
            self.forces[i] = s.tyre_force(i);
            self.deflections[i] = s.deflection(i);
        }
        if let Some(h) = &mut self.holding {
            h.add(s.t, &self.forces, &self.deflections);
        }
    }
}

/// The ride metrics of one run. Accelerations in m/s² (pitch: rad/s²), SI throughout.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RideMetrics {
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// Start of the evaluated stretch, s.
    pub settle: f64,
    /// Duration evaluated, s.
    pub duration: f64,
    /// Output step, s.
    pub dt: f64,
    /// RMS hull bounce, m.
    pub bounce_rms: f64,
    /// RMS hull pitch, rad.
    pub pitch_rms: f64,
    /// RMS vertical acceleration at the centre of gravity (unweighted).
    pub accel_cg_rms: f64,
    /// RMS vertical acceleration at the seat (unweighted).
    pub accel_seat_rms: f64,
    /// RMS pitch acceleration (unweighted), rad/s².
    pub pitch_accel_rms: f64,
    /// Wk-weighted vertical acceleration at the centre of gravity.
    pub cg_wk: Exposure,
    /// Wk-weighted vertical acceleration at the seat.
    pub seat_wk: Exposure,
    /// We-weighted pitch acceleration, rad/s².
    pub pitch_we: Exposure,
    /// Vibration total value at the seat, `√(a_wz² + (0.4 a_w,ry)²)` (ISO 2631-1 8.2, the two
    /// axes a half-car has), m/s².
    pub seat_total: f64,
    /// The comfort reaction to `seat_total` (ISO 2631-1 Annex C).
    pub verdict: String,
    /// Absorbed power at the seat, W.
    pub absorbed_power_seat: f64,
    /// Absorbed power at the centre of gravity, W.
    pub absorbed_power_cg: f64,
    /// Whether some wheel left the ground (the linear model is then invalid there).
    pub lift_off: bool,
    /// Road holding and working space per axle.
    pub axles: Vec<AxleHolding>,
}
