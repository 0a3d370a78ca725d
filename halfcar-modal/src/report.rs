//! The modal report: JSON with the keys of the issue's contract, and markdown for people.
//!
//! JSON (lists ascending in frequency; keys beyond these are additions):
//!
//! ```text
//! {"undamped": [{"frequency_hz", "kind", "shape": {"bounce", "pitch", "wheels": [..]}}],
//!  "damped": [{"natural_frequency_hz", "damped_frequency_hz", "damping_ratio", "kind"}],
//!  "real_eigenvalues": [..]}
//! ```

use core::fmt::Write;

use serde::Serialize;

use crate::analysis::{ModalAnalysis, RESIDUAL_WARNING};
use crate::damped::ComplexShape;
use crate::kind::EnergyFractions;
use crate::modes::ModeShape;

/// One undamped mode as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct UndampedEntry {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Kind, as displayed (`bounce`, `pitch`, `wheel-hop (...)`, `coupled (...)`).
    pub kind: String,
    /// Mass-normalised shape.
    pub shape: ModeShape,
    /// Kinetic-energy shares.
    pub energy: EnergyFractions,
    /// Relative residual.
    pub residual: f64,
}

/// One damped mode (a conjugate pair) as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DampedEntry {
    /// `|λ|/2π`, Hz.
    pub natural_frequency_hz: f64,
    /// `|Im λ|/2π`, Hz.
    pub damped_frequency_hz: f64,
    /// `-Re λ/|λ|`.
    pub damping_ratio: f64,
    /// Kind, as displayed.
    pub kind: String,
    /// `[Re λ, Im λ]`, 1/s.
    pub eigenvalue: [f64; 2],
    /// Amplitude and phase (degrees) per degree of freedom `[Zb, θ, Zw..]`.
    pub shape: ComplexShape,
    /// Relative residual.
    pub residual: f64,
}

/// A modal report of one vehicle.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::{ModalAnalysis, ModalReport};
/// let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
/// let r = ModalReport::new("8x8", &ModalAnalysis::of(&car).unwrap(), None);
/// let json: serde_json::Value = serde_json::to_value(&r).unwrap();
/// assert_eq!(json["undamped"][0]["kind"], "pitch");
/// assert!(json["damped"][0]["damping_ratio"].as_f64().unwrap() > 0.0);
/// assert!(json["real_eigenvalues"].as_array().unwrap().is_empty());
/// assert!(r.to_markdown(&[]).contains("| 2 | 1.2594 | bounce |"));
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModalReport {
    /// Undamped modes, ascending.
    pub undamped: Vec<UndampedEntry>,
    /// Damped modes, ascending in natural frequency.
    pub damped: Vec<DampedEntry>,
    /// Real eigenvalues of the state matrix, 1/s, ascending in magnitude.
    pub real_eigenvalues: Vec<f64>,
    /// The vehicle's name (`8x8`, a file name).
    pub vehicle: String,
    /// Axle positions, m from the centre of gravity, front positive.
    pub axles: Vec<f64>,
    /// The equations of motion, as text.
    pub equations: String,
    /// Parameters, SI units.
    pub params: halfcar_core::Params,
    /// Observations.
    pub notes: Vec<String>,
    /// Residual warnings (empty when every residual is below 1e-9).
    pub warnings: Vec<String>,
    /// The largest relative residual over every mode.
    pub max_residual: f64,
}

impl ModalReport {
    /// The report of `analysis` for the vehicle `name`; `equations` as the generated model's
    /// `equations()` gives them, or `None` to write them from the layout.
    pub fn new(name: &str, analysis: &ModalAnalysis, equations: Option<&str>) -> Self {
        ModalReport {
            undamped: analysis
                .undamped
                .iter()
                .map(|m| UndampedEntry {
                    frequency_hz: m.frequency_hz,
                    kind: m.kind.to_string(),
                    shape: m.shape.clone(),
                    energy: m.energy.clone(),
                    residual: m.residual,
                })
                .collect(),
            damped: analysis
                .damped
                .pairs
                .iter()
                .map(|m| DampedEntry {
                    natural_frequency_hz: m.natural_frequency_hz,
                    damped_frequency_hz: m.damped_frequency_hz,
                    damping_ratio: m.damping_ratio,
                    kind: m.kind.to_string(),
                    eigenvalue: m.eigenvalue,
                    shape: m.shape.clone(),
                    residual: m.residual,
                })
                .collect(),
            real_eigenvalues: analysis.damped.real.iter().map(|r| r.eigenvalue).collect(),
            vehicle: name.to_string(),
            axles: analysis.positions.clone(),
            equations: equations
                .map(str::to_string)
                .unwrap_or_else(|| equations_text(&analysis.positions)),
            params: analysis.params.clone(),
            notes: analysis.notes(),
            warnings: analysis.warnings(),
            max_residual: analysis.max_residual(),
        }
    }

    /// The report as markdown; `shape_images[k]`, when given, is the file name of undamped
    /// mode `k`'s picture, linked under "Mode shapes".
    pub fn to_markdown(&self, shape_images: &[String]) -> String {
        let mut s = String::new();
        let n = self.axles.len();
        let p = &self.params;
        let _ = writeln!(s, "# Modal analysis: {} ({n} axles)\n", self.vehicle);
        let _ = writeln!(
            s,
            "Axles at l = {} m from the centre of gravity (front positive). Hull: mb = {} kg, Iy = {} kg·m².\n",
            list(&self.axles),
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
                self.axles[i],
                p.kb[i],
                p.cb[i],
                p.kw[i],
                p.mw[i]
            );
        }
        let _ = writeln!(
            s,
            "\n## Equations of motion\n\n```text\n{}```\n",
            self.equations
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
        for (k, m) in self.undamped.iter().enumerate() {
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
        for (k, m) in self.damped.iter().enumerate() {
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
        if self.real_eigenvalues.is_empty() {
            let _ = writeln!(s, "\nReal eigenvalues: none.");
        } else {
            let _ = writeln!(
                s,
                "\nReal eigenvalues (1/s, overdamped motion): {}.",
                self.real_eigenvalues
                    .iter()
                    .map(|l| format!("{l:.4}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        if !shape_images.is_empty() {
            let _ = writeln!(s, "\n## Mode shapes\n");
            for (k, file) in shape_images.iter().enumerate() {
                let kind = self.undamped.get(k).map(|m| m.kind.as_str()).unwrap_or("");
                let _ = writeln!(s, "![mode {}: {kind}]({file})", k + 1);
            }
        }
        let _ = writeln!(s, "\n## Notes\n");
        for note in &self.notes {
            let _ = writeln!(s, "- {note}");
        }
        let _ = writeln!(s, "\n## Residuals\n");
        if self.warnings.is_empty() {
            let _ = writeln!(
                s,
                "Every mode's relative residual is at most {:.1e} (warning threshold {RESIDUAL_WARNING:.0e}).",
                self.max_residual
            );
        } else {
            for w in &self.warnings {
                let _ = writeln!(s, "- **warning**: {w}");
            }
        }
        s
    }
}

/// The equations of motion of the layout `positions` (m), in the form the generated models'
/// `equations()` use: unit levers dropped, zero levers dropping their pitch terms.
///
/// ```
/// let text = halfcar_modal::equations_text(&[2.38, 0.0, -2.38]);
/// assert!(text.contains("F2 = Kb2·(Zb − Zw2) + Cb2·(Zb' − Zw2')"));
/// assert!(text.contains("Iy·θ'' = −(2.38·F1 − 2.38·F3)"));
/// ```
pub fn equations_text(positions: &[f64]) -> String {
    let n = positions.len();
    let mut out = format!(
        "Equations of motion of a {n}-axle half-car, axles at l = {positions:?} m (front positive);\n\
         state [Zb, θ, Zw1..Zw{n}, Zb', θ', Zw1'..Zw{n}'], road heights Zr1..Zr{n}:\n"
    );
    let lever = |l: f64, var: &str| -> String {
        match l {
            0.0 => String::new(),
            1.0 => format!(" + {var}"),
            -1.0 => format!(" − {var}"),
            l if l > 0.0 => format!(" + {l}·{var}"),
            l => format!(" − {}·{var}", -l),
        }
    };
    for (i, &l) in positions.iter().enumerate() {
        let a = i + 1;
        let _ = writeln!(
            out,
            "F{a} = Kb{a}·(Zb{} − Zw{a}) + Cb{a}·(Zb'{} − Zw{a}')",
            lever(l, "θ"),
            lever(l, "θ'")
        );
    }
    let forces: Vec<String> = (1..=n).map(|a| format!("F{a}")).collect();
    let _ = writeln!(out, "mb·Zb'' = −({})", forces.join(" + "));
    let mut moment = String::new();
    for (i, &l) in positions.iter().enumerate() {
        moment.push_str(&lever(l, &format!("F{}", i + 1)));
    }
    let moment = match moment.strip_prefix(" + ") {
        Some(rest) => rest.to_string(),
        None => moment
            .strip_prefix(' ')
            .map(str::to_string)
            .unwrap_or_else(|| "0".into()),
    };
    let _ = writeln!(out, "Iy·θ'' = −({moment})");
    for a in 1..=n {
        let _ = writeln!(out, "mw{a}·Zw{a}'' = F{a} − Kw{a}·(Zw{a} − Zr{a})");
    }
    let _ = writeln!(out, "(Zb, θ, Zw1..Zw{n})' = (Zb', θ', Zw1'..Zw{n}')");
    out
}

/// Four significant digits, written as every number halfcar writes (`0.009531`, `125000`,
/// `2.8e-17`: see `halfcar_core::error::Num`), `0` for an exact zero.
fn sci(x: f64) -> String {
    halfcar_core::error::Num::sig(x + 0.0, 4).to_string()
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
