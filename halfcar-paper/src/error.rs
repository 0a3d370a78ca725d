//! Why a reproduction could not be computed.

use halfcar_core::SimError;
use halfcar_modal::ModalError;
use thiserror::Error;

/// Why [`compute`](crate::compute()) gave no [`Reproduction`](crate::Reproduction).
///
/// ```
/// use halfcar_paper::{PaperError, Settings, compute};
/// let e = compute(&Settings { dt: 0.0, ..Settings::default() }).unwrap_err();
/// assert!(matches!(e, PaperError::InvalidSettings { field: "dt", .. }));
/// assert_eq!(e.to_string(), "dt = 0: allowed is finite and > 0 s");
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum PaperError {
    /// A field of [`Settings`](crate::Settings) outside its range.
    #[error("{field} = {value}: allowed is {allowed}")]
    InvalidSettings {
        /// The field of `Settings`: `dt`, `sweep_speeds` or `limit_speeds`.
        field: &'static str,
        /// Its value, as text (a speed list is shown whole).
        value: String,
        /// The allowed range, with its unit.
        allowed: &'static str,
    },
    /// A simulation refused its options or failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The modal analysis behind the time scales failed.
    #[error("modal analysis: {0}")]
    Modal(#[from] ModalError),
    /// [`Progress::stopped`](crate::Progress::stopped) asked to stop; the sweep was cut short.
    #[error("stopped before the sweep was complete")]
    Stopped,
}
