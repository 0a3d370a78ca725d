//! Typed errors of the damping optimisation.

use core::fmt;

use halfcar_core::check::{Allowed, FieldNames, Fields, OutOfRange, Refusal};
use halfcar_core::road::RoadError;
use halfcar_core::sensitivity::GroupError;
use halfcar_core::{LayoutError, SimError};
use thiserror::Error;

use crate::ModalError;

/// Why an optimisation could not run. An infeasible constraint set is *not* an error: the
/// [`Report`](super::Report) says which constraint cannot be met, at the best point found.
///
/// ```
/// use halfcar_core::check::OutOfRange;
/// use halfcar_modal::optimise::{OptimiseError, Settings, optimise};
/// let car = halfcar_core::Paper4x4::paper();
/// let e = optimise(&car, &Settings { c_min: 9e4, ..Default::default() }).unwrap_err();
/// assert!(matches!(e, OptimiseError::OutOfRange(OutOfRange { field: "c_min", .. })));
/// assert_eq!(e.to_string(), "c_min = 90000: allowed range is < c_max = 80000 N·s/m");
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum OptimiseError {
    /// A numeric setting outside its range, named as its [`Settings`](super::Settings) field
    /// (`c_min`, `t_end`, `max_travel`, `starts`, ...).
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    /// A setting that is not a number (an objective, groups, a method) and is not allowed,
    /// named as its [`Settings`](super::Settings) field, as are the other settings `allowed`
    /// names (in backticks: `` `symmetric` ``).
    #[error("{}", self.named_by(&Fields))]
    InvalidSetting {
        /// Setting name (`objective`, `groups`, `symmetric`, `method`, `over`, ...).
        field: &'static str,
        /// The value as given.
        value: String,
        /// What is allowed, with its unit.
        allowed: Allowed,
    },
    /// The damping groups do not partition the axles.
    #[error(transparent)]
    Groups(#[from] GroupError),
    /// A damping value the model refused.
    #[error(transparent)]
    Layout(#[from] LayoutError),
    /// The road could not be built at one of the speeds.
    #[error(transparent)]
    Road(#[from] RoadError),
    /// The random response of a road at one of the speeds could not be set up.
    #[error(transparent)]
    Modal(#[from] ModalError),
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

/// Settings are named as `names` does, in this error's own messages and in those of the
/// simulations and frequency responses it carries.
impl Refusal for OptimiseError {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        match self {
            OptimiseError::OutOfRange(r) => r.describe(f, names),
            OptimiseError::InvalidSetting {
                field,
                value,
                allowed,
            } => write!(
                f,
                "{} = {value}: allowed is {}",
                names.at_fault(field),
                allowed.named_by(names)
            ),
            OptimiseError::Sim(e) => e.describe(f, names),
            OptimiseError::Modal(e) => e.describe(f, names),
            other => fmt::Display::fmt(other, f),
        }
    }
}
