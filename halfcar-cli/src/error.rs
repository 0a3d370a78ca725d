//! How the CLI reports failure: one line on stderr, and an exit code that scripts can test.

use std::fmt;

/// A failure of a command. `Input` (exit 2) is the user's to fix; `Failed` (exit 1) is a result
/// that is not what was asked for (e.g. an infeasible optimisation); `Io` (exit 1) is the system's.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: a flag, a file, a value out of range.
    Input(String),
    /// The computation ran but could not give what was asked.
    Failed(String),
    /// Reading or writing a file failed.
    Io(String),
}

impl CliError {
    /// Bad input, exit code 2.
    pub fn input(msg: impl fmt::Display) -> Self {
        CliError::Input(msg.to_string())
    }

    /// The exit code of this failure.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Input(_) => 2,
            CliError::Failed(_) | CliError::Io(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let msg = match self {
            CliError::Input(m) | CliError::Failed(m) | CliError::Io(m) => m,
        };
        // One line, always: messages from libraries may carry newlines.
        let one_line: Vec<&str> = msg
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        write!(f, "{}", one_line.join(" "))
    }
}

impl From<halfcar_core::SimError> for CliError {
    fn from(e: halfcar_core::SimError) -> Self {
        use halfcar_core::SimError as E;
        match &e {
            E::InvalidOption { .. }
            | E::StepAboveStabilityLimit { .. }
            | E::NotPiecewiseLinear { .. }
            | E::Param(_) => CliError::Input(format!("--{e}")),
            _ => CliError::Failed(e.to_string()),
        }
    }
}

impl From<halfcar_core::road::RoadError> for CliError {
    fn from(e: halfcar_core::road::RoadError) -> Self {
        CliError::Input(format!("--road: {e}"))
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        CliError::Io(e.to_string())
    }
}

/// The result of a command.
pub type CliResult<T = ()> = Result<T, CliError>;
