//! What an optimisation returns: a typed, serialisable report (the CLI's JSON contract); its
//! markdown is the CLI's.

/// The result of [`optimise`](super::optimise). Serialises to the CLI's JSON contract: `damping`,
/// `peak`, `initial_peak`, `iterations`, `stop_reason`, `per_speed`, `history`, `constraints`,
/// followed by further keys.
///
/// `initial_*` values are at the model's own damping (the first start is that point, clamped
/// into the box); everything else at the best point found.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Report {
    /// Damping per axle at the best point, N·s/m.
    pub damping: Vec<f64>,
    /// Objective at the best point (unit in `unit`).
    pub peak: f64,
    /// Objective at the model's damping.
    pub initial_peak: f64,
    /// QP iterations of the best start.
    pub iterations: usize,
    /// Why the best start stopped.
    pub stop_reason: String,
    /// The objective at each speed.
    pub per_speed: Vec<SpeedPeak>,
    /// The iterations of the best start.
    pub history: Vec<HistoryEntry>,
    /// Each constraint, checked on the true response at the best point.
    pub constraints: Vec<ConstraintCheck>,
    /// Whether every constraint holds at the best point.
    pub feasible: bool,
    /// The names of the constraints that do not hold (empty when feasible).
    pub infeasible: Vec<String>,
    /// The model's damping per axle, N·s/m.
    pub initial_damping: Vec<f64>,
    /// `100 (initial_peak - peak) / initial_peak`.
    pub reduction_pct: f64,
    /// The objective as the CLI spells it, e.g. `bounce` or `bounce=1,pitch=10`.
    pub objective: String,
    /// Unit of `peak`.
    pub unit: String,
    /// The road the peaks are of: `the paper's step`, or the road's name (at each speed where
    /// the name differs, e.g. an obstacle placed by time).
    pub road: String,
    /// Axle positions, m from the centre of gravity, front positive.
    pub positions: Vec<f64>,
    /// The axles (1-based) sharing each optimised value.
    pub groups: Vec<Vec<usize>>,
    /// Damping bounds, N·s/m.
    pub c_min: f64,
    /// Upper damping bound, N·s/m.
    pub c_max: f64,
    /// Output step, s.
    pub dt: f64,
    /// Simulated time, s.
    pub t_end: f64,
    /// Integrator.
    pub method: String,
    /// Multistart summary.
    pub starts: StartsSummary,
    /// Every start's outcome.
    pub per_start: Vec<StartSummary>,
    /// Peaks of every hull and suspension quantity before and after, per speed: what the
    /// optimum trades.
    pub tradeoff: Vec<Tradeoff>,
}

/// The objective at one speed.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SpeedPeak {
    /// Speed, m/s (written as km/h, under `speed_kmh`).
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speed_kmh", serialize_with = "crate::kmh_key::value")
    )]
    pub speed: f64,
    /// Objective at the best point.
    pub peak: f64,
    /// Objective at the model's damping.
    pub initial_peak: f64,
}

/// One iteration of the best start (iteration 0 is its starting point).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct HistoryEntry {
    /// Iteration, 0 for the start.
    pub iteration: usize,
    /// Objective at the current point after the iteration.
    pub peak: f64,
    /// ∞-norm of the accepted step, N·s/m; 0 when the step was rejected.
    pub step: f64,
    /// Trust radius after the iteration, N·s/m.
    pub radius: f64,
    /// Whether the trial step was accepted.
    pub accepted: bool,
}

/// A constraint checked on the true (simulated) response.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ConstraintCheck {
    /// Flag name: `max-travel` (m), `max-tyre-force` (N), `max-accel` (m/s²).
    pub name: String,
    /// The unit of the limit and the value: `m`, `N` or `m/s^2`.
    pub unit: String,
    /// The limit.
    pub limit: f64,
    /// The peak at the best point, over speeds (and axles).
    pub value: f64,
    /// `value <= limit`.
    pub holds: bool,
    /// The peak at the model's damping.
    pub initial_value: f64,
}

/// How the starts went.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StartsSummary {
    /// Number of starts.
    pub count: usize,
    /// How many ended at the best objective (within 0.1 %).
    pub reached_best: usize,
    /// Which start (1-based) is reported.
    pub best: usize,
}

/// One start's outcome.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StartSummary {
    /// 1-based.
    pub start: usize,
    /// Damping per axle it started from, N·s/m.
    pub from: Vec<f64>,
    /// Damping per axle it ended at, N·s/m.
    pub damping: Vec<f64>,
    /// Objective at its end.
    pub peak: f64,
    /// Whether its end meets every constraint.
    pub feasible: bool,
    /// Its QP iterations.
    pub iterations: usize,
    /// Why it stopped.
    pub stop_reason: String,
}

/// The peak of one quantity at one speed, before and after.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Tradeoff {
    /// `bounce` (m), `pitch` (rad), `accel` (m/s²), `travel` (m, worst axle), `tyre_force`
    /// (N, worst wheel).
    pub quantity: String,
    /// Unit.
    pub unit: String,
    /// Speed, m/s (written as km/h, under `speed_kmh`).
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speed_kmh", serialize_with = "crate::kmh_key::value")
    )]
    pub speed: f64,
    /// Peak at the model's damping.
    pub before: f64,
    /// Peak at the best point.
    pub after: f64,
    /// `100 (after - before) / before`.
    pub change_pct: f64,
}

/// The change from `before` to `after` in percent of `before`, `100 (after - before) / before`;
/// 0 when `before` is 0.
///
/// ```
/// use halfcar_modal::optimise::change_pct;
/// assert_eq!(change_pct(200.0, 150.0), -25.0);
/// assert_eq!(change_pct(0.0, 1.0), 0.0);
/// ```
pub fn change_pct(before: f64, after: f64) -> f64 {
    if before == 0.0 {
        0.0
    } else {
        100.0 * (after - before) / before
    }
}

pub(crate) fn tradeoff_entry(
    quantity: &str,
    unit: &str,
    speed: f64,
    before: f64,
    after: f64,
) -> Tradeoff {
    Tradeoff {
        quantity: quantity.into(),
        unit: unit.into(),
        speed,
        before,
        after,
        change_pct: change_pct(before, after),
    }
}
