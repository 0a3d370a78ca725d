//! # halfcar-modal
//!
//! Modal analysis, frequency and random-road responses, and damping optimisation of halfcar
//! models, with faer doing the linear algebra. Everything is written once against
//! [`halfcar_core::LinearModel`] and reads the model's `M q̈ + C q̇ + K q = B z_r` from
//! [`LinearModel::matrices`](halfcar_core::LinearModel::matrices), so a `halfcar!` layout, a
//! `RuntimeModel` and a `Vehicle` all work.
//!
//! ## Where to start
//!
//! - [`ModalAnalysis::of`]: both eigenproblems at once, with residual warnings and notes;
//!   [`ModalReport`] is its report (the JSON of `halfcar modes`). Alone:
//!   [`undamped_modes`] (natural frequencies, Hz ascending, mass-normalised shapes and their
//!   [`ModeKind`] from `K φ = ω² M φ`) and [`damped_modes`] (natural and damped frequencies,
//!   damping ratios, complex shapes; real, overdamped eigenvalues apart).
//! - [`frequency_response`]: road-to-response transfer functions at a speed, each wheel's input
//!   delayed by `(l_1 - l_i)/v`.
//! - [`random_response`]: RMS responses and PSDs on a random road (ISO 8608), and
//!   [`ride_limits`], the ride-limited speed per roughness.
//! - [`optimise::optimise`]: per-axle damping for the least peak bounce, pitch or acceleration
//!   over a set of speeds, under limits; [`optimise::optimise_rms`] on a random road.
//!
//! ```
//! use halfcar_core::RuntimeModel;
//! use halfcar_modal::{ModalAnalysis, ModeKind};
//! let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
//! let modes = ModalAnalysis::of(&car).unwrap();
//! let first = &modes.undamped[0];
//! assert_eq!(first.kind, ModeKind::Bounce); // 0.89 Hz, just below pitch at 0.93 Hz
//! assert!((first.frequency_hz - 0.89).abs() < 0.01);
//! ```
//!
//! ## Features
//!
//! - `serde`: `Serialize` on every report (and on the core results they hold). Off by default.

pub mod analysis;
mod cluster;
pub mod damped;
pub mod error;
pub mod frf;
pub mod kind;
#[cfg(feature = "serde")]
mod kmh_key;
pub mod modes;
pub mod optimise;
pub mod random;
pub mod report;
pub mod ride_limit;

pub use analysis::{ModalAnalysis, RESIDUAL_WARNING};
pub use damped::{ComplexShape, DampedMode, DampedModes, RealMode, damped_modes, damped_modes_of};
pub use error::ModalError;
pub use frf::{Frf, FrfOptions, frequency_response, frequency_response_at, phase_deg};
pub use kind::{EnergyFractions, ModeKind, WheelPhase};
pub use modes::{ModeShape, UndampedMode, undamped_modes, undamped_modes_of};
/// The complex numbers of [`Frf`] and [`ComplexShape`] (nalgebra's, i.e. `num_complex::Complex`).
pub use nalgebra::Complex;
pub use random::{RandomOptions, RandomResponse, RandomRms, random_response};
pub use report::{DampedEntry, ModalReport, UndampedEntry};
pub use ride_limit::{RideLimit, RideLimitOptions, RideLimits, Roughness, ride_limits};
