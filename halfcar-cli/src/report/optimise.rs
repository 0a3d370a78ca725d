//! The peak-objective optimisation report (`halfcar optimise` on a deterministic road) as
//! markdown: the result, damping before and after, peaks per speed, constraints, the trade-off
//! in a sentence and a table, the history of the best start and every start.

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;
use halfcar_modal::optimise::{Report, change_pct};

/// `report` of the vehicle `label` as markdown. Figures are the caller's to append.
///
/// ```
/// use halfcar_modal::optimise::{optimise, Settings};
/// let car = halfcar_core::Paper4x4::paper();
/// let s = Settings { t_end: 4.0, dt: 2e-3, starts: 1, max_accel: Some(1.0), ..Default::default() };
/// let md = halfcar_cli::report::optimise::markdown(&optimise(&car, &s).unwrap(), "4x4");
/// assert!(md.starts_with("# Damping optimisation: 4x4\n"));
/// assert!(md.contains("**Infeasible: max-accel = 1 m/s^2 cannot be met**"));
/// ```
pub fn markdown(report: &Report, label: &str) -> String {
    let mut md = String::new();
    let u = &report.unit;
    let _ = writeln!(md, "# Damping optimisation: {label}\n");
    let speeds: Vec<String> = report
        .per_speed
        .iter()
        .map(|s| format!("{}", report_kmh(s.speed)))
        .collect();
    let _ = writeln!(
        md,
        "Objective: peak `{}` ({u}), worst case over {} km/h, after {}; damping in [{}, {}] N·s/m; {} ({}, dt = {} s, T = {} s).\n",
        report.objective,
        speeds.join(", "),
        report.road,
        report.c_min,
        report.c_max,
        groups_text(&report.groups),
        report.method,
        report.dt,
        report.t_end,
    );
    let change = if report.reduction_pct >= 0.0 {
        format!("{:.2} % lower", report.reduction_pct)
    } else {
        format!("{:.2} % higher", -report.reduction_pct)
    };
    let _ = writeln!(
        md,
        "**Peak {:.6} {u} -> {:.6} {u} ({change}).** Stop: {}. Best of {} starts reached by {}.\n",
        report.initial_peak,
        report.peak,
        report.stop_reason,
        report.starts.count,
        report.starts.reached_best
    );
    if report
        .initial_damping
        .iter()
        .any(|&c| c < report.c_min || c > report.c_max)
    {
        let _ = writeln!(
            md,
            "The vehicle's own damping lies outside [{}, {}] N·s/m: \"before\" is the vehicle as given, start 1 that point clamped into the box.\n",
            report.c_min, report.c_max
        );
    }
    if !report.feasible {
        for c in report.constraints.iter().filter(|c| !c.holds) {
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
    for (i, (b, a)) in report
        .initial_damping
        .iter()
        .zip(&report.damping)
        .enumerate()
    {
        let _ = writeln!(
            md,
            "| {} | {} | {:.0} | {:.0} | {:+.1} % |",
            i + 1,
            report.positions[i],
            b,
            a,
            change_pct(*b, *a)
        );
    }
    let _ = writeln!(md, "\n## Peak per speed ({u})\n");
    let _ = writeln!(
        md,
        "| speed (km/h) | before | after | change |\n|---|---|---|---|"
    );
    for s in &report.per_speed {
        let _ = writeln!(
            md,
            "| {} | {:.6} | {:.6} | {:+.2} % |",
            report_kmh(s.speed),
            s.initial_peak,
            s.peak,
            change_pct(s.initial_peak, s.peak)
        );
    }
    let _ = writeln!(md, "\n## Constraints\n");
    if report.constraints.is_empty() {
        let _ = writeln!(md, "None.");
    } else {
        let _ = writeln!(
            md,
            "| constraint | limit | before | after | holds |\n|---|---|---|---|---|"
        );
        for c in &report.constraints {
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
    let _ = writeln!(md, "\n## Trade-off\n\n{}\n", tradeoff_sentence(report));
    let _ = writeln!(
        md,
        "| quantity | speed (km/h) | before | after | change |\n|---|---|---|---|---|"
    );
    for t in &report.tradeoff {
        let _ = writeln!(
            md,
            "| {} ({}) | {} | {:.6} | {:.6} | {:+.1} % |",
            t.quantity,
            t.unit,
            report_kmh(t.speed),
            t.before,
            t.after,
            t.change_pct
        );
    }
    let _ = writeln!(md, "\n## History (start {})\n", report.starts.best);
    let _ = writeln!(
        md,
        "| iteration | peak ({u}) | step (N·s/m) | radius (N·s/m) | accepted |\n|---|---|---|---|---|"
    );
    for h in &report.history {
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
    for s in &report.per_start {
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

/// The trade-off in one sentence, from the worst case over the speeds of each quantity: what
/// went down and what went up (changes under 0.5 % are left out).
///
/// ```
/// use halfcar_modal::optimise::{optimise, Settings};
/// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let s = Settings { t_end: 4.0, dt: 2e-3, starts: 1, ..Default::default() };
/// let r = optimise(&car, &s).unwrap();
/// assert!(halfcar_cli::report::optimise::tradeoff_sentence(&r).contains("bounce"));
/// ```
pub fn tradeoff_sentence(report: &Report) -> String {
    let mut names: Vec<&str> = Vec::new();
    for t in &report.tradeoff {
        if !names.contains(&t.quantity.as_str()) {
            names.push(&t.quantity);
        }
    }
    let (mut down, mut up) = (Vec::new(), Vec::new());
    for name in names {
        let worst = |f: fn(&halfcar_modal::optimise::Tradeoff) -> f64| {
            report
                .tradeoff
                .iter()
                .filter(|t| t.quantity == name)
                .map(f)
                .fold(0.0, f64::max)
        };
        let change = change_pct(worst(|t| t.before), worst(|t| t.after));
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

/// A trade-off quantity's name in a sentence.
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

/// How the dampers are optimised: independently, or which axles share a value.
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
