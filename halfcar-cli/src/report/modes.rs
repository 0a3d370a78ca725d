//! The modal report (`halfcar modes`) as markdown: the vehicle, its equations, the undamped and
//! damped modes, the mode-shape pictures, the notes and the residuals.

use std::fmt::Write;

use halfcar_core::error::Num;
use halfcar_modal::{ModalReport, RESIDUAL_WARNING};

/// `report` as markdown; `shape_images[k]`, when given, is the file name of undamped mode `k`'s
/// picture, linked under "Mode shapes".
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::{ModalAnalysis, ModalReport};
/// let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
/// let r = ModalReport::new("8x8", &ModalAnalysis::of(&car).unwrap());
/// let md = halfcar_cli::report::modes::markdown(&r, &["mode-1.svg".into()]);
/// assert!(md.starts_with("# Modal analysis: 8x8 (4 axles)"));
/// assert!(md.contains("| 2 | 1.2594 | bounce |"));
/// assert!(md.contains("![mode 1: pitch](mode-1.svg)"));
/// ```
pub fn markdown(report: &ModalReport, shape_images: &[String]) -> String {
    let mut s = String::new();
    let n = report.axles.len();
    let p = &report.params;
    let _ = writeln!(s, "# Modal analysis: {} ({n} axles)\n", report.vehicle);
    let _ = writeln!(
        s,
        "Axles at l = {} m from the centre of gravity (front positive). Hull: mb = {} kg, Iy = {} kg·m².\n",
        list(&report.axles),
        p.mb,
        p.iy
    );
    let _ = writeln!(
        s,
        "| axle | l (m) | Kb (N/m) | Cb (N·s/m) | Kw (N/m) | mw (kg) |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for i in 0..n {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            i + 1,
            report.axles[i],
            p.kb[i],
            p.cb[i],
            p.kw[i],
            p.mw[i]
        );
    }
    let _ = writeln!(
        s,
        "\n## Equations of motion\n\n```text\n{}```\n",
        report.equations
    );
    let _ = writeln!(s, "## Undamped modes\n");
    let _ = writeln!(
        s,
        "Natural frequencies of `K φ = ω² M φ`; shapes mass-normalised (`φᵀMφ = 1`, 1/√kg; pitch 1/√(kg·m²)); energy = share of kinetic energy in bounce / pitch / all wheels.\n"
    );
    let wheel_cols: String = (1..=n).map(|i| format!(" Zw{i} |")).collect();
    let _ = writeln!(
        s,
        "| # | f (Hz) | kind | Zb | θ |{wheel_cols} energy b/p/w (%) | residual |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|{}---|---|", "---|".repeat(n));
    for (k, m) in report.undamped.iter().enumerate() {
        let wheels: String = m
            .shape
            .wheels
            .iter()
            .map(|w| format!(" {} |", sci(*w)))
            .collect();
        let _ = writeln!(
            s,
            "| {} | {:.4} | {} | {} | {} |{wheels} {:.1}/{:.1}/{:.1} | {:.1e} |",
            k + 1,
            m.frequency_hz,
            m.kind,
            sci(m.shape.bounce),
            sci(m.shape.pitch),
            100.0 * m.energy.bounce,
            100.0 * m.energy.pitch,
            100.0 * m.energy.wheels_total(),
            m.residual
        );
    }
    let _ = writeln!(s, "\n## Damped modes\n");
    let _ = writeln!(
        s,
        "Eigenvalues `λ = -ζω_n ± iω_d` of the state matrix, one row per conjugate pair.\n"
    );
    let _ = writeln!(
        s,
        "| # | f_n (Hz) | f_d (Hz) | ζ | kind | λ (1/s) | residual |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for (k, m) in report.damped.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {:.4} | {:.4} | {:.4} | {} | {:.4} ± {:.4}i | {:.1e} |",
            k + 1,
            m.natural_frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio,
            m.kind,
            m.eigenvalue[0],
            m.eigenvalue[1],
            m.residual
        );
    }
    if report.real_eigenvalues.is_empty() {
        let _ = writeln!(s, "\nReal eigenvalues: none.");
    } else {
        let _ = writeln!(
            s,
            "\nReal eigenvalues (1/s, overdamped motion): {}.",
            report
                .real_eigenvalues
                .iter()
                .map(|l| format!("{l:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    if !shape_images.is_empty() {
        let _ = writeln!(s, "\n## Mode shapes\n");
        for (k, file) in shape_images.iter().enumerate() {
            let kind = report
                .undamped
                .get(k)
                .map(|m| m.kind.to_string())
                .unwrap_or_default();
            let _ = writeln!(s, "![mode {}: {kind}]({file})", k + 1);
        }
    }
    let _ = writeln!(s, "\n## Notes\n");
    for note in &report.notes {
        let _ = writeln!(s, "- {note}");
    }
    let _ = writeln!(s, "\n## Residuals\n");
    if report.warnings.is_empty() {
        let _ = writeln!(
            s,
            "Every mode's relative residual is at most {:.1e} (warning threshold {RESIDUAL_WARNING:.0e}).",
            report.max_residual
        );
    } else {
        for w in &report.warnings {
            let _ = writeln!(s, "- **warning**: {w}");
        }
    }
    s
}

/// Four significant digits, written as every number halfcar writes (`0.009531`, `125000`,
/// `2.8e-17`: see [`Num`]), `0` for an exact zero.
fn sci(x: f64) -> String {
    Num::sig(x + 0.0, 4).to_string()
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
