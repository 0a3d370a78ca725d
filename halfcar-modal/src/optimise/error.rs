//! Typed errors of the damping optimisation.

use halfcar_core::sensitivity::GroupError;
use halfcar_core::{LayoutError, SimError};
use thiserror::Error;

/// Why an optimisation could not run. An infeasible constraint set is *not* an error: the
/// [`Report`](super::Report) says which constraint cannot be met, at the best point found.
///
/// ```
/// use halfcar_modal::optimise::OptimiseError;
/// let e = OptimiseError::InvalidSetting { field: "c-min", value: "9e4".into(), allowed: "< c-max = 80000 N·s/m".into() };
/// assert_eq!(e.to_string(), "c-min = 9e4: allowed is < c-max = 80000 N·s/m");
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
pub enum OptimiseError {
    /// A setting outside its range; `field` is spelled as the CLI flag.
    #[error("{field} = {value}: allowed is {allowed}")]
    InvalidSetting {
        /// Setting name (`c-min`, `speeds`, `objective`, `groups`, ...).
        field: &'static str,
        /// The value as given.
        value: String,
        /// What is allowed, with its unit.
        allowed: String,
    },
    /// The damping groups do not partition the axles.
    #[error(transparent)]
    Groups(#[from] GroupError),
    /// A damping value the model refused.
    #[error(transparent)]
    Layout(#[from] LayoutError),
    /// A simulation failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// Clarabel did not solve a trust-region subproblem (which is always feasible and bounded, so
    /// this is a numerical failure).
    #[error("QP of start {start}, iteration {iteration} not solved: clarabel status {status}")]
    Qp {
        /// 1-based start.
        start: usize,
        /// 1-based iteration.
        iteration: usize,
        /// Clarabel's status, e.g. `NumericalError`.
        status: String,
    },
    /// The progress callback of [`optimise_until`](super::optimise_until) asked to stop.
    #[error("stopped by its caller")]
    Stopped,
}
