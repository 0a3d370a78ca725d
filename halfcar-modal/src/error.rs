//! Typed errors of modal analysis and frequency response.

use core::fmt;

use halfcar_core::check::{FieldNames, OutOfRange, Refusal};
use halfcar_core::road::RoadError;
use thiserror::Error;

/// Why a modal analysis or a frequency response could not be computed.
///
/// ```
/// use halfcar_core::check::OutOfRange;
/// use halfcar_modal::{FrfOptions, ModalError};
/// let e = FrfOptions { speed: -1.0, ..Default::default() }.validate().unwrap_err();
/// assert!(matches!(e, ModalError::InvalidOption(OutOfRange { field: "speed", .. })));
/// assert_eq!(e.to_string(), "speed = -1: allowed range is finite and > 0 m/s");
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum ModalError {
    /// An eigensolver reached its iteration limit.
    #[error("the {problem} eigensolver did not converge")]
    NoConvergence {
        /// Which problem: `undamped (symmetric)` or `damped (state matrix)`.
        problem: &'static str,
    },
    /// A mass-matrix diagonal entry that is not finite and positive: `M^-1/2` does not exist.
    #[error("mass[{index}] = {value}: allowed range is finite and > 0 (kg or kg·m²)")]
    NonPositiveMass {
        /// 0-based degree of freedom (0 bounce, 1 pitch, 2.. wheels).
        index: usize,
        /// The diagonal entry.
        value: f64,
    },
    /// A mass matrix with an off-diagonal entry: the reduction to a standard problem assumes a
    /// diagonal `M`.
    #[error("mass[({row}, {col})] = {value}: allowed is a diagonal mass matrix")]
    MassNotDiagonal {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// The entry.
        value: f64,
    },
    /// An option outside its range, named as its options struct's field (`speed`,
    /// `f_min_hz`, `f_max_hz`, `points`, `seat`).
    #[error(transparent)]
    InvalidOption(#[from] OutOfRange),
    /// The road's spectral density is not one a profile can have.
    #[error(transparent)]
    Road(#[from] RoadError),
    /// The dynamic stiffness `K - ω²M + iωC` was singular (undamped resonance hit exactly).
    #[error(
        "the dynamic stiffness is singular at f = {} Hz (an undamped resonance on the grid): move the grid or add damping",
        halfcar_core::error::Num(*f_hz)
    )]
    Singular {
        /// Frequency, Hz.
        f_hz: f64,
    },
    /// A mode without damping inside the band of a random road: its resonance makes the
    /// spectral integral of the response diverge, so no RMS value exists.
    #[error(
        "the mode at {} Hz has damping ratio {}, inside the road's band {}..{} Hz: the random response diverges at an undamped resonance: allowed is a vehicle with damping (cb > 0)",
        halfcar_core::error::Num::sig(*f_hz, 4), halfcar_core::error::Num::sig(*zeta, 2),
        halfcar_core::error::Num::sig(band.0, 4), halfcar_core::error::Num::sig(band.1, 4)
    )]
    Undamped {
        /// Natural frequency of the mode, Hz.
        f_hz: f64,
        /// Its damping ratio.
        zeta: f64,
        /// The band, Hz.
        band: (f64, f64),
    },
}

/// Options are named as `names` does; the other messages are the same for every front end.
impl Refusal for ModalError {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        match self {
            ModalError::InvalidOption(r) => r.describe(f, names),
            other => fmt::Display::fmt(other, f),
        }
    }
}
