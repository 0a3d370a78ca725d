//! What an RMS optimisation returns: a typed, serialisable report (the CLI's JSON contract);
//! its markdown is the CLI's.

use super::report::{ConstraintCheck, HistoryEntry, StartSummary, StartsSummary};
use super::verify::Verified;

/// The result of [`optimise_rms`](super::optimise_rms). Serialises to the CLI's JSON contract:
/// `damping`, `value`, `initial_value`, `objective`, `per_speed`, `constraints`, `verified`,
/// `iterations`, `stop_reason`, `starts`, `per_start`, followed by further keys.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RmsReport {
    /// Damping per axle at the best point, N·s/m.
    pub damping: Vec<f64>,
    /// Objective at the best point (unit in `unit`), frequency domain.
    pub value: f64,
    /// Objective at the model's damping.
    pub initial_value: f64,
    /// The objective as the CLI spells it, e.g. `accel_wk_rms`.
    pub objective: String,
    /// The objective at each speed.
    pub per_speed: Vec<SpeedValue>,
    /// Each constraint at the best point (RMS over speeds and wheels).
    pub constraints: Vec<ConstraintCheck>,
    /// The objective at the best point from a simulated record of the same road.
    pub verified: Verified,
    /// QP iterations of the best start.
    pub iterations: usize,
    /// Why the best start stopped.
    pub stop_reason: String,
    /// Multistart summary.
    pub starts: StartsSummary,
    /// Every start's outcome (`peak`: its objective).
    pub per_start: Vec<StartSummary>,
    /// Unit of `value`.
    pub unit: String,
    /// `worst` or `mean` over the speeds.
    pub over: String,
    /// The road.
    pub road: String,
    /// Seat of `accel_wk_rms`, m ahead of the centre of gravity.
    pub seat: f64,
    /// Whether every constraint holds at the best point.
    pub feasible: bool,
    /// The names of the constraints that do not hold.
    pub infeasible: Vec<String>,
    /// The model's damping per axle, N·s/m.
    pub initial_damping: Vec<f64>,
    /// `100 (initial_value - value) / initial_value`.
    pub reduction_pct: f64,
    /// Axle positions, m from the centre of gravity, front positive.
    pub positions: Vec<f64>,
    /// The axles (1-based) sharing each optimised value.
    pub groups: Vec<Vec<usize>>,
    /// Damping bounds, N·s/m.
    pub c_min: f64,
    /// Upper damping bound, N·s/m.
    pub c_max: f64,
    /// The iterations of the best start (`peak`: the objective).
    pub history: Vec<HistoryEntry>,
}

/// The objective at one speed.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SpeedValue {
    /// Speed, m/s (written as km/h, under `speed_kmh`).
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speed_kmh", serialize_with = "crate::kmh_key::value")
    )]
    pub speed: f64,
    /// Objective at the best point.
    pub value: f64,
    /// Objective at the model's damping.
    pub initial_value: f64,
}
