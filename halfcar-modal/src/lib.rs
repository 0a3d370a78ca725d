//! # halfcar-modal
//!
//! Modal analysis and frequency response of halfcar models, with faer doing the linear algebra.
//! Everything is written once against [`halfcar_core::Model`] and reads the model's
//! `M q̈ + C q̇ + K q = B z_r` from [`LinearModel::matrices`](halfcar_core::LinearModel::matrices).
//!
//! - [`undamped_modes`]: natural frequencies (Hz, ascending), mass-normalised shapes and their kind
//!   (bounce, pitch, wheel-hop, coupled) from `K φ = ω² M φ`.
//! - [`damped_modes`]: natural and damped frequencies, damping ratios and complex shapes from the
//!   eigenvalues of the state matrix; real (overdamped) eigenvalues apart.
//! - [`frequency_response`]: road-to-response transfer functions at a speed, each wheel's input
//!   delayed by `(l_1 - l_i)/v`.
//! - [`ModalAnalysis`] and [`ModalReport`]: both eigenproblems, residual warnings and notes, as
//!   typed and serialisable (the JSON keys of the issue's contract; the markdown is the CLI's).
//!
//! ```
//! use halfcar_core::RuntimeModel;
//! let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
//! let modes = halfcar_modal::undamped_modes(&car).unwrap();
//! assert_eq!(modes[0].kind.to_string(), "bounce"); // 0.89 Hz, just below pitch at 0.93 Hz
//! ```

pub mod analysis;
mod cluster;
pub mod damped;
pub mod error;
pub mod frf;
pub mod kind;
mod kmh_key;
pub mod modes;
pub mod optimise;
pub mod random;
pub mod report;
pub mod ride_limit;

pub use analysis::{ModalAnalysis, RESIDUAL_WARNING};
pub use damped::{ComplexShape, DampedMode, DampedModes, RealMode, damped_modes, damped_modes_of};
pub use error::ModalError;
pub use frf::{Frf, FrfChannel, FrfOptions, frequency_response, frequency_response_at, phase_deg};
pub use kind::{EnergyFractions, ModeKind, WheelPhase};
// Thresholds and helpers of the classification, at the crate root for the crates that used
// them there; their home modules document them.
#[doc(hidden)]
pub use analysis::STILL_WHEEL;
#[doc(hidden)]
pub use damped::REAL_TOLERANCE;
#[doc(hidden)]
pub use kind::{DOMINANT_SHARE, WHEEL_SHARE, axle_list};
pub use modes::{ModeShape, UndampedMode, undamped_modes, undamped_modes_of};
/// The complex numbers of [`Frf`] and [`ComplexShape`] (nalgebra's, i.e. `num_complex::Complex`).
pub use nalgebra::Complex;
pub use random::{RandomOptions, RandomResponse, RandomRms, random_response};
pub use report::{DampedEntry, ModalReport, UndampedEntry};
pub use ride_limit::{RideLimit, RideLimitOptions, RideLimits, Roughness, ride_limits};
