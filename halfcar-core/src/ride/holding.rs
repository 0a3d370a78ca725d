//! Road holding and packaging: the static tyre loads, the dynamic tyre load ratio per axle, wheel
//! lift-off, and the suspension working space.
//!
//! The model's states are measured from static equilibrium, so a tyre force in a sample is the
//! *change* `ΔF_i = Kw_i (z_ri - Zw_i)` from the static load `P_i`. The tyre leaves the ground
//! when `ΔF_i < -P_i`; the linear model (a tyre that pulls the wheel down) is then no longer
//! valid.

use nalgebra::{DMatrix, DVector};

use crate::matrices::SystemMatrices;
use crate::params::Params;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.806_65;

/// Static tyre load of each axle (N, compression positive): the statics of the hull and wheels on
/// their springs under gravity `g` (m/s²), `K q = -g [mb, 0, mw_1 .. mw_N]` (the hull's weight
/// acts at its centre of gravity, the origin of the axle positions), then `P_i = -Kw_i Zw_i`.
/// For two axles this is the lever rule; for more it depends on the stiffnesses. NaN for a
/// layout whose stiffness matrix is singular.
///
/// ```
/// use halfcar_core::{Params, ride::{static_loads, GRAVITY}};
/// let p = Params::paper(2);
/// let loads = static_loads(&[2.0, -3.0], &p, GRAVITY);
/// // Lever rule: the front axle carries 3/5 of the hull, plus its wheel.
/// let front = p.mb * GRAVITY * 3.0 / 5.0 + p.mw[0] * GRAVITY;
/// assert!((loads[0] - front).abs() < 1e-6 * front);
/// ```
#[track_caller]
pub fn static_loads(positions: &[f64], params: &Params, g: f64) -> Vec<f64> {
    let m = SystemMatrices::assemble(positions, params);
    let n = positions.len();
    let mut f = DVector::zeros(n + 2);
    f[0] = -g * params.mb;
    for i in 0..n {
        f[2 + i] = -g * params.mw[i];
    }
    let k: DMatrix<f64> = m.stiffness;
    // A stiffness matrix that is singular to working precision (a layout the checks of
    // `check_statics` refuse) has no static loads: NaN, which every caller refuses.
    match k.lu().solve(&f) {
        Some(q) => (0..n).map(|i| -params.kw[i] * q[2 + i]).collect(),
        None => vec![f64::NAN; n],
    }
}

/// Road holding and working space of one axle over a run.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AxleHolding {
    /// Axle, 1-based from the front.
    pub axle: usize,
    /// Static tyre load, N.
    pub static_load: f64,
    /// RMS of the tyre force change over the static load (the dynamic load coefficient).
    pub load_ratio_rms: f64,
    /// Largest |tyre force change| over the static load.
    pub load_ratio_peak: f64,
    /// Smallest tyre load over the static load, `1 + min ΔF / P` (below 0: the wheel left the
    /// ground).
    pub min_load_ratio: f64,
    /// Time of the first sample with the wheel off the ground, s.
    pub lift_off_at: Option<f64>,
    /// Samples with the wheel off the ground.
    pub lift_off_samples: usize,
    /// RMS suspension deflection, m.
    pub deflection_rms: f64,
    /// Largest |suspension deflection|, m: the working space needed.
    pub deflection_peak: f64,
}

/// Running road-holding statistics of every axle, fed one sample at a time.
///
/// ```
/// use halfcar_core::ride::HoldingStats;
/// let mut h = HoldingStats::new(vec![10_000.0, 10_000.0]);
/// h.add(0.0, &[2_000.0, -12_000.0], &[0.01, -0.02]);
/// let r = h.finish();
/// assert_eq!(r[1].lift_off_at, Some(0.0));
/// assert!((r[0].load_ratio_peak - 0.2).abs() < 1e-12 && (r[1].deflection_peak - 0.02).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HoldingStats {
    loads: Vec<f64>,
    sum_f2: Vec<f64>,
    max_f: Vec<f64>,
    min_f: Vec<f64>,
    sum_d2: Vec<f64>,
    max_d: Vec<f64>,
    lift_at: Vec<Option<f64>>,
    lift_n: Vec<usize>,
    samples: usize,
}

impl HoldingStats {
    /// Statistics for axles with static tyre loads `loads` (N).
    pub fn new(loads: Vec<f64>) -> Self {
        let n = loads.len();
        HoldingStats {
            loads,
            sum_f2: vec![0.0; n],
            max_f: vec![0.0; n],
            min_f: vec![f64::INFINITY; n],
            sum_d2: vec![0.0; n],
            max_d: vec![0.0; n],
            lift_at: vec![None; n],
            lift_n: vec![0; n],
            samples: 0,
        }
    }

    /// One sample at `t` (s): tyre force changes (N) and suspension deflections (m) per axle.
    pub fn add(&mut self, t: f64, tyre_force: &[f64], deflection: &[f64]) {
        self.samples += 1;
        for i in 0..self.loads.len() {
            let (f, d) = (tyre_force[i], deflection[i]);
            self.sum_f2[i] += f * f;
            self.max_f[i] = self.max_f[i].max(f.abs());
            self.min_f[i] = self.min_f[i].min(f);
            self.sum_d2[i] += d * d;
            self.max_d[i] = self.max_d[i].max(d.abs());
            // At the floor exactly under unilateral contact (the wheel in the air), below it
            // under linear contact (the tyre pulling).
            if f <= -self.loads[i] {
                self.lift_n[i] += 1;
                self.lift_at[i].get_or_insert(t);
            }
        }
    }

    /// The statistics of every axle.
    pub fn finish(&self) -> Vec<AxleHolding> {
        let n = self.samples.max(1) as f64;
        (0..self.loads.len())
            .map(|i| {
                let p = self.loads[i];
                AxleHolding {
                    axle: i + 1,
                    static_load: p,
                    load_ratio_rms: (self.sum_f2[i] / n).sqrt() / p,
                    load_ratio_peak: self.max_f[i] / p,
                    min_load_ratio: if self.samples == 0 {
                        1.0
                    } else {
                        1.0 + self.min_f[i] / p
                    },
                    lift_off_at: self.lift_at[i],
                    lift_off_samples: self.lift_n[i],
                    deflection_rms: (self.sum_d2[i] / n).sqrt(),
                    deflection_peak: self.max_d[i],
                }
            })
            .collect()
    }
}
