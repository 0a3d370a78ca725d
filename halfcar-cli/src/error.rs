//! How the CLI reports failure: one line on stderr, and an exit code that scripts can test.

use std::ffi::OsStr;
use std::fmt;
use std::marker::PhantomData;

use clap::builder::{PossibleValue, TypedValueParser};
use clap::{Arg, Command, ValueEnum};
use halfcar_core::check::OutOfRange;

/// A failure of a command. `Input` (exit 2) is the user's to fix; `Failed` (exit 1) is a result
/// that is not what was asked for (e.g. an infeasible optimisation); `Io` (exit 1) is the system's.
/// `ClosedPipe` and `Interrupted` end a run early on the user's word: `main` exits 0 silently for
/// the first (the reader has what it wanted) and 130 for the second.
#[derive(Debug)]
#[non_exhaustive]
pub enum CliError {
    /// Bad input: a flag, a file, a value out of range.
    Input(String),
    /// The computation ran but could not give what was asked.
    Failed(String),
    /// Reading or writing a file failed.
    Io(String),
    /// The reader of stdout (or of a FIFO written to) closed it, e.g. `| head`.
    ClosedPipe,
    /// SIGINT or SIGTERM arrived; the run stopped and removed its temporaries.
    Interrupted,
}

/// The exit status of an interrupted run (128 + SIGINT, what shells report for Ctrl-C).
pub const EXIT_INTERRUPTED: i32 = 130;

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
            CliError::ClosedPipe => 0,
            CliError::Interrupted => EXIT_INTERRUPTED,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let msg = match self {
            CliError::Input(m) | CliError::Failed(m) | CliError::Io(m) => m,
            CliError::ClosedPipe => "stdout closed by its reader",
            CliError::Interrupted => "interrupted",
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

/// The libraries name a setting by its struct field (`t_end`, `f_min_hz`, `road_input`); the
/// command line by its flag. The fields whose flag is not the field with `-` for `_`:
const FLAG_OF_FIELD: &[(&str, &str)] = &[
    ("f_min_hz", "f-min"),
    ("f_max_hz", "f-max"),
    ("road_input", "road"),
];

/// The fields with an `_` that library messages mention besides the one at fault ("<= t_end =
/// 1 s"): those, and only those, are rewritten in the text, so that names such as the objective
/// `accel_wk_rms` or the CSV column `x_m` stay as they are.
const FIELDS_IN_TEXT: &[&str] = &[
    "t_end",
    "c_min",
    "c_max",
    "step_time",
    "step_height",
    "f_min_hz",
    "f_max_hz",
    "road_input",
    "max_travel",
    "max_tyre_force",
    "max_accel",
    "max_travel_rms",
    "max_tyre_load_rms",
    "max_tyre_load_ratio",
    "initial_radius",
    "step_tolerance",
    "decrease_tolerance",
    "max_iterations",
];

/// The flag (without `--`) that sets the library field `field`.
///
/// ```
/// use halfcar_cli::error::flag_of;
/// assert_eq!(flag_of("t_end"), "t-end");
/// assert_eq!(flag_of("f_max_hz"), "f-max");
/// assert_eq!(flag_of("dt"), "dt");
/// ```
pub fn flag_of(field: &str) -> String {
    FLAG_OF_FIELD
        .iter()
        .find(|(f, _)| *f == field)
        .map_or_else(|| field.replace('_', "-"), |(_, flag)| flag.to_string())
}

/// A library message's text with its field names as flags: `` `field` `` (a setting named as
/// one to set) becomes `--flag`, and a bare field name the CLI knows (`t_end`, `c_max`, ...: a
/// setting whose value the text quotes) becomes `flag`.
///
/// ```
/// use halfcar_cli::error::flags_in;
/// assert_eq!(flags_in("<= t_end = 1 s"), "<= t-end = 1 s");
/// assert_eq!(flags_in("either `groups` or `symmetric`, not both"), "either --groups or --symmetric, not both");
/// assert_eq!(flags_in("bounce_rms, accel_wk_rms"), "bounce_rms, accel_wk_rms");
/// ```
pub fn flags_in(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_alphanumeric() || c == '_' || c == '`') {
        out.push_str(&rest[..start]);
        rest = &rest[start..];
        if let Some(quoted) = rest.strip_prefix('`')
            && let Some(end) = quoted.find('`')
            && is_field(&quoted[..end])
        {
            out.push_str("--");
            out.push_str(&flag_of(&quoted[..end]));
            rest = &quoted[end + 1..];
            continue;
        }
        let end = rest[1..]
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .map_or(rest.len(), |e| e + 1);
        let word = &rest[..end];
        if FIELDS_IN_TEXT.contains(&word) {
            out.push_str(&flag_of(word));
        } else {
            out.push_str(word);
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// A snake_case identifier, as struct fields are.
fn is_field(text: &str) -> bool {
    !text.is_empty() && text.chars().all(|c| c.is_ascii_lowercase() || c == '_')
}

/// An out-of-range setting as the user reads it: named by its flag, other fields too.
///
/// ```
/// use halfcar_core::check::OutOfRange;
/// let e = OutOfRange::new("dt", 2.0, "<= t_end = 1 s");
/// assert_eq!(halfcar_cli::error::flag_message(&e), "--dt = 2: allowed range is <= t-end = 1 s");
/// ```
pub fn flag_message(e: &OutOfRange) -> String {
    let flagged = OutOfRange {
        allowed: flags_in(&e.allowed).into(),
        ..e.clone()
    };
    flagged
        .named(&format!("--{}", flag_of(e.field)))
        .to_string()
}

/// How a modal failure reaches the user: an option is theirs to fix (exit 2), a solver failure
/// is not (exit 1).
impl From<halfcar_modal::ModalError> for CliError {
    fn from(e: halfcar_modal::ModalError) -> Self {
        use halfcar_modal::ModalError as E;
        match e {
            E::InvalidOption(r) => CliError::Input(flag_message(&r)),
            E::Road(r) => r.into(),
            E::Undamped { .. } => CliError::Input(e.to_string()),
            _ => CliError::Failed(e.to_string()),
        }
    }
}

impl From<halfcar_core::SimError> for CliError {
    fn from(e: halfcar_core::SimError) -> Self {
        use halfcar_core::SimError as E;
        match &e {
            E::InvalidOption(r) => CliError::Input(flag_message(r)),
            // Their messages start with the name of the field at fault, which is its flag's.
            E::StepAboveStabilityLimit { .. }
            | E::NotPiecewiseLinear { .. }
            | E::ExactNonlinear { .. } => CliError::Input(format!("--{e}")),
            // What the inputs ask cannot be answered by the method or contact asked for.
            E::NonFiniteModel { .. }
            | E::IllConditionedPitch { .. }
            | E::AxleLoad { .. }
            | E::ExactContactLost { .. }
            | E::UnloadedContact { .. } => CliError::Input(e.to_string()),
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

/// A value parser for a [`ValueEnum`] flag whose error names every allowed value on its one
/// line (clap's own lists them on a second line, which the one-line report drops). Help texts
/// still list the values, with their descriptions.
///
/// ```
/// use clap::Parser;
/// #[derive(Clone, Debug, PartialEq, clap::ValueEnum)]
/// enum Colour { Red, Green }
/// #[derive(Parser)]
/// struct Cli {
///     #[arg(long, value_parser = halfcar_cli::error::OneOf::<Colour>::new(), default_value = "red")]
///     colour: Colour,
/// }
/// let e = Cli::try_parse_from(["x", "--colour", "blue"]).err().unwrap().to_string();
/// assert!(e.starts_with("error: invalid value 'blue' for '--colour <COLOUR>': allowed is one of red, green"));
/// ```
pub struct OneOf<T>(PhantomData<fn() -> T>);

impl<T> OneOf<T> {
    /// The parser.
    pub fn new() -> Self {
        OneOf(PhantomData)
    }
}

impl<T> Default for OneOf<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> Clone for OneOf<T> {
    fn clone(&self) -> Self {
        Self::new()
    }
}

impl<T: ValueEnum + Clone + Send + Sync + 'static> TypedValueParser for OneOf<T> {
    type Value = T;

    fn parse_ref(&self, cmd: &Command, arg: Option<&Arg>, value: &OsStr) -> Result<T, clap::Error> {
        let text = value.to_string_lossy();
        T::from_str(&text, false).map_err(|_| {
            let names: Vec<String> = T::value_variants()
                .iter()
                .filter_map(ValueEnum::to_possible_value)
                .filter(|p| !p.is_hide_set())
                .map(|p| p.get_name().to_string())
                .collect();
            let flag = arg.map_or_else(|| "value".to_string(), |a| a.to_string());
            clap::Error::raw(
                clap::error::ErrorKind::InvalidValue,
                format!(
                    "invalid value '{text}' for '{flag}': allowed is one of {}\n",
                    names.join(", ")
                ),
            )
            .with_cmd(cmd)
        })
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(
            T::value_variants()
                .iter()
                .filter_map(ValueEnum::to_possible_value),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The names the translation knows are fields of the settings the libraries check: a field
    /// renamed there fails here, not as a message that names a field no flag has.
    #[test]
    fn the_translated_names_are_fields_of_the_library_settings() {
        // `Settings::road_input` is a field that its JSON skips (a road is given as its spec).
        let mut fields: Vec<String> = vec!["road_input".into()];
        for value in [
            serde_json::to_value(halfcar_modal::optimise::Settings::default()),
            serde_json::to_value(halfcar_core::SimOptions::default()),
            serde_json::to_value(halfcar_modal::FrfOptions::default()),
        ] {
            let value = value.expect("settings serialize");
            fields.extend(value.as_object().expect("a struct").keys().cloned());
        }
        for name in FIELDS_IN_TEXT
            .iter()
            .chain(FLAG_OF_FIELD.iter().map(|(f, _)| f))
        {
            assert!(fields.iter().any(|f| f == name), "{name} is not a field");
        }
    }

    #[test]
    fn messages_name_flags_and_leave_other_names_alone() {
        let e = OutOfRange::new(
            "max_travel",
            0.1,
            "not with `objective` accel_wk_rms (its limits: `max_travel_rms`); t_end = 2 s, x_m",
        );
        assert_eq!(
            flag_message(&e),
            "--max-travel = 0.1: allowed range is not with --objective accel_wk_rms (its limits: --max-travel-rms); t-end = 2 s, x_m"
        );
        let none = OutOfRange::without_value("speeds", "at least one speed in km/h");
        assert_eq!(
            flag_message(&none),
            "--speeds: allowed is at least one speed in km/h"
        );
        // A backticked word that is not a field name stays as written.
        assert_eq!(flags_in("`x=1` or `Q`"), "`x=1` or `Q`");
    }
}
