//! What an optimisation returns: a serialisable report (the CLI's JSON contract) and its
//! markdown form.

use core::fmt::Write;
use halfcar_core::error::Num;

use serde::Serialize;

/// The result of [`optimise`](super::optimise). Serialises to the CLI's JSON contract: `damping`,
/// `peak`, `initial_peak`, `iterations`, `stop_reason`, `per_speed`, `history`, `constraints`,
/// followed by further keys.
///
/// `initial_*` values are at the model's own damping (the first start is that point, clamped
/// into the box); everything else at the best point found.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpeedPeak {
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Objective at the best point.
    pub peak: f64,
    /// Objective at the model's damping.
    pub initial_peak: f64,
}

/// One iteration of the best start (iteration 0 is its starting point).
#[derive(Clone, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StartsSummary {
    /// Number of starts.
    pub count: usize,
    /// How many ended at the best objective (within 0.1 %).
    pub reached_best: usize,
    /// Which start (1-based) is reported.
    pub best: usize,
}

/// One start's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Tradeoff {
    /// `bounce` (m), `pitch` (rad), `accel` (m/s²), `travel` (m, worst axle), `tyre_force`
    /// (N, worst wheel).
    pub quantity: String,
    /// Unit.
    pub unit: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Peak at the model's damping.
    pub before: f64,
    /// Peak at the best point.
    pub after: f64,
    /// `100 (after - before) / before`.
    pub change_pct: f64,
}

fn pct(before: f64, after: f64) -> f64 {
    if before == 0.0 {
        0.0
    } else {
        100.0 * (after - before) / before
    }
}

impl Report {
    /// The trade-off in one sentence, from the worst case over the speeds of each quantity:
    /// what went down and what went up (changes under 0.5 % are left out).
    ///
    /// ```
    /// use halfcar_modal::optimise::{optimise, Settings};
    /// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    /// let s = Settings { t_end: 4.0, dt: 2e-3, starts: 1, ..Default::default() };
    /// let r = optimise(&car, &s).unwrap();
    /// assert!(r.tradeoff_sentence().contains("bounce"));
    /// ```
    pub fn tradeoff_sentence(&self) -> String {
        let mut names: Vec<&str> = Vec::new();
        for t in &self.tradeoff {
            if !names.contains(&t.quantity.as_str()) {
                names.push(&t.quantity);
            }
        }
        let (mut down, mut up) = (Vec::new(), Vec::new());
        for name in names {
            let worst = |f: fn(&Tradeoff) -> f64| {
                self.tradeoff
                    .iter()
                    .filter(|t| t.quantity == name)
                    .map(f)
                    .fold(0.0, f64::max)
            };
            let change = pct(worst(|t| t.before), worst(|t| t.after));
            let text = format!("{} {:+.1} %", label(name), change);
            if change <= -0.5 {
                down.push(text);
            } else if change >= 0.5 {
                up.push(text);
            }
        }
        match (down.is_empty(), up.is_empty()) {
            (true, true) => "No quantity changed by 0.5 % or more.".into(),
            (false, true) => format!("Lower {} with nothing higher.", down.join(", ")),
            (true, false) => format!("Higher {} with nothing lower.", up.join(", ")),
            (false, false) => format!(
                "Lower {} against higher {}.",
                down.join(", "),
                up.join(", ")
            ),
        }
    }

    /// The report as markdown: result, damping before and after, peaks per speed, constraints,
    /// trade-off, history and starts. Figures are the caller's to append.
    ///
    /// ```
    /// use halfcar_modal::optimise::{optimise, Settings};
    /// let car = halfcar_core::Paper4x4::paper();
    /// let s = Settings { t_end: 4.0, dt: 2e-3, starts: 1, max_accel: Some(1.0), ..Default::default() };
    /// let md = optimise(&car, &s).unwrap().to_markdown();
    /// assert!(md.contains("**Infeasible: max-accel = 1 m/s^2 cannot be met**"));
    /// ```
    pub fn to_markdown(&self) -> String {
        let mut md = String::new();
        let u = &self.unit;
        let _ = writeln!(md, "# Damping optimisation\n");
        let speeds: Vec<String> = self
            .per_speed
            .iter()
            .map(|s| format!("{}", s.speed_kmh))
            .collect();
        let _ = writeln!(
            md,
            "Objective: peak `{}` ({u}), worst case over {} km/h, after the paper's step; damping in [{}, {}] N·s/m; {} ({}, dt = {} s, T = {} s).\n",
            self.objective,
            speeds.join(", "),
            self.c_min,
            self.c_max,
            groups_text(&self.groups),
            self.method,
            self.dt,
            self.t_end,
        );
        let change = if self.reduction_pct >= 0.0 {
            format!("{:.2} % lower", self.reduction_pct)
        } else {
            format!("{:.2} % higher", -self.reduction_pct)
        };
        let _ = writeln!(
            md,
            "**Peak {:.6} {u} -> {:.6} {u} ({change}).** Stop: {}. Best of {} starts reached by {}.\n",
            self.initial_peak,
            self.peak,
            self.stop_reason,
            self.starts.count,
            self.starts.reached_best
        );
        if self
            .initial_damping
            .iter()
            .any(|&c| c < self.c_min || c > self.c_max)
        {
            let _ = writeln!(
                md,
                "The vehicle's own damping lies outside [{}, {}] N·s/m: \"before\" is the vehicle as given, start 1 that point clamped into the box.\n",
                self.c_min, self.c_max
            );
        }
        if !self.feasible {
            for c in self.constraints.iter().filter(|c| !c.holds) {
                let _ = writeln!(
                    md,
                    "**Infeasible: {} = {} {unit} cannot be met**; the best point found reaches {} {unit}.\n",
                    c.name,
                    Num(c.limit),
                    Num::sig(c.value, 4),
                    unit = c.unit
                );
            }
        }
        let _ = writeln!(md, "## Damping (N·s/m)\n");
        let _ = writeln!(
            md,
            "| axle | position (m) | before | after | change |\n|---|---|---|---|---|"
        );
        for (i, (b, a)) in self.initial_damping.iter().zip(&self.damping).enumerate() {
            let _ = writeln!(
                md,
                "| {} | {} | {:.0} | {:.0} | {:+.1} % |",
                i + 1,
                self.positions[i],
                b,
                a,
                pct(*b, *a)
            );
        }
        let _ = writeln!(md, "\n## Peak per speed ({u})\n");
        let _ = writeln!(
            md,
            "| speed (km/h) | before | after | change |\n|---|---|---|---|"
        );
        for s in &self.per_speed {
            let _ = writeln!(
                md,
                "| {} | {:.6} | {:.6} | {:+.2} % |",
                s.speed_kmh,
                s.initial_peak,
                s.peak,
                pct(s.initial_peak, s.peak)
            );
        }
        let _ = writeln!(md, "\n## Constraints\n");
        if self.constraints.is_empty() {
            let _ = writeln!(md, "None.");
        } else {
            let _ = writeln!(
                md,
                "| constraint | limit | before | after | holds |\n|---|---|---|---|---|"
            );
            for c in &self.constraints {
                let _ = writeln!(
                    md,
                    "| {} | {} | {:.6} | {:.6} | {} |",
                    c.name,
                    c.limit,
                    c.initial_value,
                    c.value,
                    if c.holds { "yes" } else { "**no**" }
                );
            }
        }
        let _ = writeln!(md, "\n## Trade-off\n\n{}\n", self.tradeoff_sentence());
        let _ = writeln!(
            md,
            "| quantity | speed (km/h) | before | after | change |\n|---|---|---|---|---|"
        );
        for t in &self.tradeoff {
            let _ = writeln!(
                md,
                "| {} ({}) | {} | {:.6} | {:.6} | {:+.1} % |",
                t.quantity, t.unit, t.speed_kmh, t.before, t.after, t.change_pct
            );
        }
        let _ = writeln!(md, "\n## History (start {})\n", self.starts.best);
        let _ = writeln!(
            md,
            "| iteration | peak ({u}) | step (N·s/m) | radius (N·s/m) | accepted |\n|---|---|---|---|---|"
        );
        for h in &self.history {
            let _ = writeln!(
                md,
                "| {} | {:.6} | {:.1} | {:.1} | {} |",
                h.iteration,
                h.peak,
                h.step,
                h.radius,
                if h.accepted { "yes" } else { "no" }
            );
        }
        let _ = writeln!(md, "\n## Starts\n");
        let _ = writeln!(
            md,
            "| start | from (N·s/m) | to (N·s/m) | peak ({u}) | feasible | iterations | stop |\n|---|---|---|---|---|---|---|"
        );
        for s in &self.per_start {
            let list = |v: &[f64]| {
                v.iter()
                    .map(|c| format!("{c:.0}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let _ = writeln!(
                md,
                "| {} | {} | {} | {:.6} | {} | {} | {} |",
                s.start,
                list(&s.from),
                list(&s.damping),
                s.peak,
                if s.feasible { "yes" } else { "no" },
                s.iterations,
                s.stop_reason
            );
        }
        md
    }
}

pub(crate) fn tradeoff_entry(
    quantity: &str,
    unit: &str,
    speed_kmh: f64,
    before: f64,
    after: f64,
) -> Tradeoff {
    Tradeoff {
        quantity: quantity.into(),
        unit: unit.into(),
        speed_kmh,
        before,
        after,
        change_pct: pct(before, after),
    }
}

fn label(quantity: &str) -> &str {
    match quantity {
        "bounce" => "peak bounce",
        "accel" => "peak hull acceleration",
        "travel" => "peak suspension travel",
        "tyre_force" => "peak tyre force",
        "pitch" => "peak pitch",
        other => other,
    }
}

fn groups_text(groups: &[Vec<usize>]) -> String {
    if groups.iter().all(|g| g.len() == 1) {
        return format!("{} independent dampers", groups.len());
    }
    let parts: Vec<String> = groups
        .iter()
        .map(|g| {
            let axles: Vec<String> = g.iter().map(|a| a.to_string()).collect();
            format!("[{}]", axles.join(" "))
        })
        .collect();
    format!("tied axles {}", parts.join(", "))
}
