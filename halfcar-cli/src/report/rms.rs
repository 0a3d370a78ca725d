//! The RMS-objective optimisation report (`halfcar optimise` on a random road) as markdown:
//! damping, the objective per speed, its check on a simulated record, constraints.

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;
use halfcar_modal::optimise::{AGREE_SIGMAS, RmsReport};

/// `report` of the vehicle `label` as markdown. Figures are the caller's to append.
///
/// ```
/// use halfcar_modal::optimise::{optimise_rms, OptimiseRoad, Settings};
/// let s = Settings {
///     road_input: OptimiseRoad::from_spec("iso8608:C,length=600".parse().unwrap()),
///     objective: "travel_rms".parse().unwrap(),
///     max_tyre_load_ratio: Some(0.2),
///     speeds: vec![halfcar_core::from_kmh(60.0)],
///     starts: 1,
///     ..Default::default()
/// };
/// let r = optimise_rms(&halfcar_core::Paper4x4::paper(), &s).unwrap();
/// let md = halfcar_cli::report::rms::markdown(&r, "4x4");
/// assert!(md.starts_with("# Damping optimisation on a random road: 4x4\n"));
/// assert!(md.contains("travel_rms") && md.contains("| --max-tyre-load-ratio | 0.2 1 |"));
/// ```
pub fn markdown(report: &RmsReport, label: &str) -> String {
    let mut s = String::new();
    let u = &report.unit;
    let _ = writeln!(s, "# Damping optimisation on a random road: {label}\n");
    let _ = writeln!(
        s,
        "Objective: **{}** ({u}, {} over the speeds) on {}, in the frequency domain; seat {} m ahead of the CG.\n",
        report.objective, report.over, report.road, report.seat
    );
    let _ = writeln!(
        s,
        "{} -> **{}** {u} ({:.1} % lower). Best of {} starts ({} reached it); {} iterations, stopped on {}.\n",
        Num::sig(report.initial_value, 5),
        Num::sig(report.value, 5),
        report.reduction_pct,
        report.starts.count,
        report.starts.reached_best,
        report.iterations,
        report.stop_reason
    );
    let _ = writeln!(
        s,
        "| axle | position (m) | damping before (N·s/m) | damping after (N·s/m) |\n|---:|---:|---:|---:|"
    );
    for (i, (&l, (&a, &b))) in report
        .positions
        .iter()
        .zip(report.initial_damping.iter().zip(&report.damping))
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
    for p in &report.per_speed {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            report_kmh(p.speed),
            Num::sig(p.initial_value, 5),
            Num::sig(p.value, 5)
        );
    }
    let v = &report.verified;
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
            report_kmh(t.speed),
            Num::sig(t.frequency_domain, 5),
            Num::sig(t.time_domain, 5),
            Num::sig(t.spread, 2)
        );
    }
    if !report.constraints.is_empty() {
        let _ = writeln!(
            s,
            "\n## Constraints\n\n| constraint | limit | before | after | holds |\n|---|---:|---:|---:|---|"
        );
        for c in &report.constraints {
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
