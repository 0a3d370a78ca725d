//! What can go wrong in an FMU call or while writing an FMU.

/// An error of the FMI glue or of FMU packaging. Inside an instance every one of these reaches
/// the importer through its logger (category `logStatusError`) and the call returns
/// `fmi2Error`.
///
/// ```
/// let e = halfcar_fmi::FmiError::UnknownReference { function: "fmi2GetReal", vr: 9999, kind: "Real" };
/// assert_eq!(e.to_string(), "fmi2GetReal: no Real variable has value reference 9999");
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FmiError {
    /// A value reference that names no variable of that type.
    #[error("{function}: no {kind} variable has value reference {vr}")]
    UnknownReference {
        /// The FMI function called.
        function: &'static str,
        /// The value reference given.
        vr: u32,
        /// `Real`, `Integer`, `Boolean` or `String`.
        kind: &'static str,
    },
    /// A variable that cannot be set now (or ever).
    #[error("{function}: `{name}` {why}")]
    NotSettable {
        /// The FMI function called.
        function: &'static str,
        /// The variable.
        name: String,
        /// Why, and when it can be set if ever.
        why: &'static str,
    },
    /// A call the FMI 2.0 state machine does not allow in the instance's current state.
    #[error("{function}: not allowed {phase}")]
    Phase {
        /// The FMI function called.
        function: &'static str,
        /// Where the instance is, e.g. `before fmi2EnterInitializationMode`.
        phase: &'static str,
    },
    /// An optional FMI function this FMU does not provide.
    #[error("{function} is not supported by this FMU ({why})")]
    Unsupported {
        /// The FMI function called.
        function: &'static str,
        /// What the modelDescription says about it.
        why: &'static str,
    },
    /// A bad argument (a null pointer, a wrong length, a time that is not the instance's).
    #[error("{function}: {message}")]
    Argument {
        /// The FMI function called.
        function: &'static str,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// A parameter value the model refuses (e.g. a negative mass).
    #[error("{function}: {source}")]
    Param {
        /// The FMI function called.
        function: &'static str,
        /// What the model said.
        #[source]
        source: halfcar_core::LayoutError,
    },
    /// The FMU's resources could not be read or do not describe a valid vehicle.
    #[error("resources {path}: {message}")]
    Resources {
        /// The file or folder.
        path: String,
        /// What was wrong.
        message: String,
    },
    /// The state stopped being finite during a step.
    #[error("{function}: the state is no longer finite at t = {t} s")]
    NonFinite {
        /// The FMI function called.
        function: &'static str,
        /// Time reached, s.
        t: f64,
    },
    /// A vehicle with a tyre envelope, which an FMU cannot carry.
    #[error(
        "tyre_radius: an FMU cannot envelop its road, which is the input zr1.. known only up to now; allowed is no tyre_radius (an importer can feed the enveloped profile as zr1..)"
    )]
    Envelope,
    /// A panic inside the FMU (a bug): caught at the C boundary.
    #[error("{function}: internal error (a bug in halfcar-fmi): {message}")]
    Panic {
        /// The FMI function called.
        function: &'static str,
        /// The panic's message.
        message: String,
    },
}
