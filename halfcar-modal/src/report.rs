//! The modal report: what `halfcar modes` reports, typed and serialisable (the JSON keys of the
//! issue's contract); its markdown is the CLI's.
//!
//! JSON (lists ascending in frequency; keys beyond these are additions):
//!
//! ```text
//! {"undamped": [{"frequency_hz", "kind", "shape": {"bounce", "pitch", "wheels": [..]}}],
//!  "damped": [{"natural_frequency_hz", "damped_frequency_hz", "damping_ratio", "kind"}],
//!  "real_eigenvalues": [..]}
//! ```

use crate::analysis::ModalAnalysis;
use crate::damped::ComplexShape;
use crate::kind::{EnergyFractions, ModeKind};
use crate::modes::ModeShape;

/// One undamped mode as reported.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct UndampedEntry {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Kind (written as displayed: `bounce`, `pitch`, `wheel-hop (...)`, `coupled (...)`).
    pub kind: ModeKind,
    /// Mass-normalised shape.
    pub shape: ModeShape,
    /// Kinetic-energy shares.
    pub energy: EnergyFractions,
    /// Relative residual.
    pub residual: f64,
}

/// One damped mode (a conjugate pair) as reported.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DampedEntry {
    /// `|λ|/2π`, Hz.
    pub natural_frequency_hz: f64,
    /// `|Im λ|/2π`, Hz.
    pub damped_frequency_hz: f64,
    /// `-Re λ/|λ|`.
    pub damping_ratio: f64,
    /// Kind (written as displayed).
    pub kind: ModeKind,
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
/// let r = ModalReport::new("8x8", &ModalAnalysis::of(&car).unwrap());
/// assert_eq!(r.equations, halfcar_core::Paper8x8::equations());
/// # #[cfg(feature = "serde")] { // the JSON is serde's, with the `serde` feature
/// let json: serde_json::Value = serde_json::to_value(&r).unwrap();
/// assert_eq!(json["undamped"][0]["kind"], "pitch");
/// assert!(json["damped"][0]["damping_ratio"].as_f64().unwrap() > 0.0);
/// assert!(json["real_eigenvalues"].as_array().unwrap().is_empty());
/// assert!((json["undamped"][1]["frequency_hz"].as_f64().unwrap() - 1.2594).abs() < 5e-5);
/// # }
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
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
    /// The report of `analysis` for the vehicle `name`, with the equations of motion of its
    /// layout as every model of it prints them ([`halfcar_core::equations`]).
    pub fn new(name: &str, analysis: &ModalAnalysis) -> Self {
        ModalReport {
            undamped: analysis
                .undamped
                .iter()
                .map(|m| UndampedEntry {
                    frequency_hz: m.frequency_hz,
                    kind: m.kind.clone(),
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
                    kind: m.kind.clone(),
                    eigenvalue: m.eigenvalue,
                    shape: m.shape.clone(),
                    residual: m.residual,
                })
                .collect(),
            real_eigenvalues: analysis.damped.real.iter().map(|r| r.eigenvalue).collect(),
            vehicle: name.to_string(),
            axles: analysis.positions.clone(),
            equations: halfcar_core::equations::System::new(&analysis.positions).text(),
            params: analysis.params.clone(),
            notes: analysis.notes(),
            warnings: analysis.warnings(),
            max_residual: analysis.max_residual(),
        }
    }
}
