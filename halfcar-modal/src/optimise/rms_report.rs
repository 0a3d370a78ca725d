//! What an RMS optimisation returns: its JSON contract and its markdown form.

use core::fmt::Write;
use halfcar_core::error::Num;
use serde::Serialize;

use super::report::{ConstraintCheck, HistoryEntry, StartSummary, StartsSummary};
use super::verify::{AGREE_SIGMAS, Verified};

/// The result of [`optimise_rms`](super::optimise_rms). Serialises to the CLI's JSON contract:
/// `damping`, `value`, `initial_value`, `objective`, `per_speed`, `constraints`, `verified`,
/// `iterations`, `stop_reason`, `starts`, `per_start`, followed by further keys.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpeedValue {
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Objective at the best point.
    pub value: f64,
    /// Objective at the model's damping.
    pub initial_value: f64,
}

impl RmsReport {
    /// The report as markdown: damping, objective, verification, constraints, starts.
    ///
    /// ```
    /// use halfcar_modal::optimise::{optimise_rms, OptimiseRoad, Settings};
    /// let s = Settings {
    ///     road_input: OptimiseRoad::from_spec("iso8608:C,length=600".parse().unwrap()),
    ///     objective: "travel_rms".parse().unwrap(),
    ///     max_tyre_load_ratio: Some(0.2),
    ///     speeds: vec![60.0],
    ///     starts: 1,
    ///     ..Default::default()
    /// };
    /// let r = optimise_rms(&halfcar_core::Paper4x4::paper(), &s).unwrap();
    /// let md = r.to_markdown();
    /// assert!(md.contains("travel_rms") && md.contains("| --max-tyre-load-ratio | 0.2 1 |"));
    /// ```
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let u = &self.unit;
        let _ = writeln!(s, "# Damping optimisation on a random road\n");
        let _ = writeln!(
            s,
            "Objective: **{}** ({u}, {} over the speeds) on {}, in the frequency domain; seat {} m ahead of the CG.\n",
            self.objective, self.over, self.road, self.seat
        );
        let _ = writeln!(
            s,
            "{} -> **{}** {u} ({:.1} % lower). Best of {} starts ({} reached it); {} iterations, stopped on {}.\n",
            Num::sig(self.initial_value, 5),
            Num::sig(self.value, 5),
            self.reduction_pct,
            self.starts.count,
            self.starts.reached_best,
            self.iterations,
            self.stop_reason
        );
        let _ = writeln!(
            s,
            "| axle | position (m) | damping before (N·s/m) | damping after (N·s/m) |\n|---:|---:|---:|---:|"
        );
        for (i, (&l, (&a, &b))) in self
            .positions
            .iter()
            .zip(self.initial_damping.iter().zip(&self.damping))
            .enumerate()
        {
            let _ = writeln!(
                s,
                "| {} | {l} | {} | {} |",
                i + 1,
                Num::sig(a, 6),
                Num::sig(b, 6)
            );
        }
        let _ = writeln!(
            s,
            "\n## Per speed\n\n| speed (km/h) | before ({u}) | after ({u}) |\n|---:|---:|---:|"
        );
        for p in &self.per_speed {
            let _ = writeln!(
                s,
                "| {} | {} | {} |",
                p.speed_kmh,
                Num::sig(p.initial_value, 5),
                Num::sig(p.value, 5)
            );
        }
        let v = &self.verified;
        let _ = writeln!(
            s,
            "\n## Verified on a simulated record\n\nFrequency domain {} {u}, time domain {} ± {} {u} (1σ of a {:.0} s record): {}.\n",
            Num::sig(v.frequency_domain, 5),
            Num::sig(v.time_domain, 5),
            Num::sig(v.spread, 2),
            v.record_s,
            if v.agrees {
                format!("they agree within {AGREE_SIGMAS}σ")
            } else {
                format!("**they disagree by more than {AGREE_SIGMAS}σ**")
            }
        );
        let _ = writeln!(
            s,
            "| term | speed (km/h) | frequency domain | time domain | spread (1σ) |\n|---|---:|---:|---:|---:|"
        );
        for t in &v.terms {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                t.name,
                t.speed_kmh,
                Num::sig(t.frequency_domain, 5),
                Num::sig(t.time_domain, 5),
                Num::sig(t.spread, 2)
            );
        }
        if !self.constraints.is_empty() {
            let _ = writeln!(
                s,
                "\n## Constraints\n\n| constraint | limit | before | after | holds |\n|---|---:|---:|---:|---|"
            );
            for c in &self.constraints {
                let _ = writeln!(
                    s,
                    "| --{} | {} {} | {} | {} | {} |",
                    c.name,
                    Num(c.limit),
                    c.unit,
                    Num::sig(c.initial_value, 5),
                    Num::sig(c.value, 5),
                    if c.holds { "yes" } else { "**no**" }
                );
            }
        }
        s
    }
}
