//! The bounds the checks enforce and their messages quote: the largest layout and the smallest
//! pitch conditioning. A leaf, so that the error types (which print them) and the modules that
//! check them (`model`, `integrate`) share them without depending on each other.

/// The largest number of axles a layout may have (defined with the equations, which the macro
/// shares: one limit for compile-time and run-time layouts).
pub use halfcar_equations::MAX_AXLES;

/// Below this ratio of the pitch stiffness (about the elastic centre, over the pitch inertia) to
/// the largest stiffness-to-mass ratio of the model, rounding in any eigenvalue or linear solve
/// is larger than 1e-6 of the pitch stiffness: its frequency would be noise.
pub const MIN_PITCH_RATIO: f64 = 1e-10;
