//! How the CLI reports failure: one line on stderr, and an exit code that scripts can test.
//!
//! The libraries name a setting by its struct field (`t_end`, `f_min_hz`), the command line by
//! its flag (`--t-end`, `--f-min`): a library error is kept as it is, typed, and shown with its
//! fields named by [`Flags`], never by editing its text.

use std::borrow::Cow;
use std::ffi::OsStr;
use std::fmt;
use std::io;
use std::marker::PhantomData;

use clap::builder::{PossibleValue, TypedValueParser};
use clap::{Arg, Command, ValueEnum};
use halfcar_core::check::{FieldNames, OutOfRange, Refusal};
use halfcar_core::ride::ShockError;
use halfcar_core::road::RoadError;
use halfcar_core::{LayoutError, SimError};
use halfcar_modal::ModalError;
use halfcar_modal::optimise::OptimiseError;
use thiserror::Error;

/// A failure of a command. Bad input (exit 2) is the user's to fix; a failed run (exit 1) is a
/// result that is not what was asked for (e.g. an infeasible optimisation), or the system's
/// (a file that cannot be written). `ClosedPipe` and `Interrupted` end a run early on the
/// user's word: `main` exits 0 silently for the first (the reader has what it wanted) and 130
/// for the second.
///
/// A library's error is kept as the [`source`](std::error::Error::source) of its variant; the
/// message (always one line) is the library's, with its fields named by their flags.
///
/// ```
/// use halfcar_cli::CliError;
/// let e = CliError::from(halfcar_core::check::OutOfRange::new("t_end", 0.0, "finite and > 0 s"));
/// assert_eq!(e.to_string(), "--t-end = 0: allowed range is finite and > 0 s");
/// assert_eq!(e.exit_code(), 2);
/// assert!(std::error::Error::source(&e).is_some());
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum CliError {
    /// Bad input the CLI itself found: a flag, a file, a combination of flags.
    #[error("{}", one_line(.0))]
    Input(String),
    /// The computation ran but could not give what was asked, in the CLI's words.
    #[error("{}", one_line(.0))]
    Failed(String),
    /// Reading or writing failed: what was being done (`cannot write run.csv`), and why.
    #[error("{}", one_line(format_args!("{what}: {source}")))]
    Io {
        /// What was being done.
        what: String,
        /// The system's reason.
        #[source]
        source: io::Error,
    },
    /// A report that could not be written as JSON.
    #[error("{}", one_line(.0))]
    Json(#[from] serde_json::Error),
    /// A setting a library refused, named by its flag.
    #[error("{}", one_line(.0.named_by(&Flags)))]
    Setting(#[from] OutOfRange),
    /// A simulation that refused its options or failed.
    #[error("{}", one_line(.0.named_by(&Flags)))]
    Sim(#[from] SimError),
    /// A road that could not be built; `From` says it is `--road`'s, as it is but for the
    /// commands that take a road's parameters as flags of their own.
    #[error("{}", one_line(.0))]
    Road(RoadError),
    /// A vehicle (`--vehicle`, `--axles`) that is not a half-car.
    #[error("{}", one_line(.0))]
    Layout(LayoutError),
    /// A modal analysis, frequency or random response that refused its options or failed.
    #[error("{}", one_line(.0.named_by(&Flags)))]
    Modal(ModalError),
    /// An optimisation that refused its settings or failed.
    #[error("{}", one_line(.0.named_by(&Flags)))]
    Optimise(OptimiseError),
    /// A shock-limit search that refused its options.
    #[error("{}", one_line(.0.named_by(&Flags)))]
    Shock(ShockError),
    /// A failure, with what the command was doing when it came (`random response`).
    #[error("{}", one_line(format_args!("{context}: {source}")))]
    Within {
        /// What the command was doing.
        context: String,
        /// The failure; its exit code is this error's.
        #[source]
        source: Box<CliError>,
    },
    /// The reader of stdout (or of a FIFO written to) closed it, e.g. `| head`.
    #[error("stdout closed by its reader")]
    ClosedPipe,
    /// SIGINT or SIGTERM arrived; the run stopped and removed its temporaries.
    #[error("interrupted")]
    Interrupted,
}

/// The exit status of an interrupted run (128 + SIGINT, what shells report for Ctrl-C).
pub const EXIT_INTERRUPTED: i32 = 130;

/// Bad input, and a failed run.
const INPUT: i32 = 2;
const FAILED: i32 = 1;

impl CliError {
    /// Bad input, exit code 2.
    pub fn input(msg: impl fmt::Display) -> Self {
        CliError::Input(msg.to_string())
    }

    /// A read or write that failed: `what` was being done (`cannot write run.csv`).
    pub fn io(what: impl fmt::Display, source: io::Error) -> Self {
        CliError::Io {
            what: what.to_string(),
            source,
        }
    }

    /// `self`, with what the command was doing when it came.
    ///
    /// ```
    /// use halfcar_cli::CliError;
    /// let e = CliError::Failed("no answer".into()).within("random response");
    /// assert_eq!(e.to_string(), "random response: no answer");
    /// assert_eq!(e.exit_code(), 1);
    /// ```
    pub fn within(self, context: impl fmt::Display) -> Self {
        CliError::Within {
            context: context.to_string(),
            source: Box::new(self),
        }
    }

    /// The exit code of this failure: 2 for what the user gave (a setting out of range, a
    /// method or contact that cannot answer what the inputs ask), 1 for a run that failed.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Input(_) | CliError::Setting(_) | CliError::Road(_) | CliError::Layout(_) => {
                INPUT
            }
            CliError::Failed(_) | CliError::Io { .. } | CliError::Json(_) => FAILED,
            CliError::Sim(e) => sim_code(e),
            CliError::Modal(e) => modal_code(e),
            CliError::Optimise(e) => match e {
                OptimiseError::OutOfRange(_)
                | OptimiseError::InvalidSetting { .. }
                | OptimiseError::Groups(_)
                | OptimiseError::Layout(_)
                | OptimiseError::Road(_) => INPUT,
                OptimiseError::Sim(e) => sim_code(e),
                OptimiseError::Modal(e) => modal_code(e),
                OptimiseError::Stopped => EXIT_INTERRUPTED,
                _ => FAILED,
            },
            CliError::Shock(e) => match e {
                ShockError::InvalidOption(_) | ShockError::Filter(_) | ShockError::Road(_) => INPUT,
                ShockError::Sim(e) => sim_code(e),
                ShockError::Stopped => EXIT_INTERRUPTED,
                _ => FAILED,
            },
            CliError::Within { source, .. } => source.exit_code(),
            CliError::ClosedPipe => 0,
            CliError::Interrupted => EXIT_INTERRUPTED,
        }
    }
}

/// Options are the user's to fix, and so is what the inputs ask that the method or contact
/// asked for cannot answer; the rest is a run that failed.
fn sim_code(e: &SimError) -> i32 {
    use halfcar_core::SimError as E;
    match e {
        E::InvalidOption(_)
        | E::StepAboveStabilityLimit { .. }
        | E::NotPiecewiseLinear { .. }
        | E::ExactNonlinear { .. }
        | E::NonFiniteModel { .. }
        | E::IllConditionedPitch { .. }
        | E::AxleLoad { .. }
        | E::ExactContactLost { .. }
        | E::UnloadedContact { .. }
        | E::Envelope(_) => INPUT,
        _ => FAILED,
    }
}

/// An option, a road or an undamped vehicle is the user's to fix; a solver failure is not.
fn modal_code(e: &ModalError) -> i32 {
    match e {
        ModalError::InvalidOption(_) | ModalError::Road(_) | ModalError::Undamped { .. } => INPUT,
        _ => FAILED,
    }
}

/// `text` on one line: messages from libraries may carry newlines.
fn one_line(text: impl fmt::Display) -> String {
    let text = text.to_string();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    lines.join(" ")
}

/// A road is the `--road`'s.
impl From<RoadError> for CliError {
    fn from(e: RoadError) -> Self {
        CliError::Road(e).within("--road")
    }
}

/// A road carried by a modal error is the `--road`'s.
impl From<ModalError> for CliError {
    fn from(e: ModalError) -> Self {
        match e {
            ModalError::Road(r) => CliError::Road(r),
            e => CliError::Modal(e),
        }
    }
}

/// The simulations, roads and frequency responses an optimisation runs report as they do
/// outside one; the caller's stop is an interrupt.
impl From<OptimiseError> for CliError {
    fn from(e: OptimiseError) -> Self {
        match e {
            OptimiseError::Sim(e) => e.into(),
            OptimiseError::Road(e) => e.into(),
            OptimiseError::Modal(e) => e.into(),
            OptimiseError::Stopped => CliError::Interrupted,
            e => CliError::Optimise(e),
        }
    }
}

/// As for an optimisation: the simulations and roads it runs report as they do alone.
impl From<ShockError> for CliError {
    fn from(e: ShockError) -> Self {
        match e {
            ShockError::Sim(e) => e.into(),
            ShockError::Road(e) => e.into(),
            ShockError::Stopped => CliError::Interrupted,
            e => CliError::Shock(e),
        }
    }
}

/// The libraries' fields whose flag is not the field with `-` for `_`: the one table from field
/// to flag.
const FLAG_OF_FIELD: &[(&str, &str)] = &[
    ("f_min_hz", "f-min"),
    ("f_max_hz", "f-max"),
    ("road_input", "road"),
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

/// The libraries' fields named as the command line names them: the field at fault, and a
/// setting named as one to give, by its flag (`--t-end`); a field whose value the message quotes
/// by the flag's name (`<= t-end = 1 s`).
///
/// ```
/// use halfcar_cli::error::Flags;
/// use halfcar_core::check::{Allowed, OutOfRange, Refusal};
/// let e = OutOfRange::new("dt", 2.0, Allowed::from("<= ").value_of("t_end").then(" = 1 s"));
/// assert_eq!(e.named_by(&Flags).to_string(), "--dt = 2: allowed range is <= t-end = 1 s");
/// assert_eq!(e.to_string(), "dt = 2: allowed range is <= t_end = 1 s");
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Flags;

impl FieldNames for Flags {
    fn at_fault(&self, field: &'static str) -> Cow<'static, str> {
        format!("--{}", flag_of(field)).into()
    }

    fn quoted(&self, field: &'static str) -> Cow<'static, str> {
        flag_of(field).into()
    }

    fn setting(&self, field: &'static str) -> Cow<'static, str> {
        self.at_fault(field)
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
    use halfcar_core::check::Allowed;

    /// The fields of the table are fields of the settings the libraries check, and their flags
    /// are flags of a command: a field or flag renamed fails here, not as a message that names
    /// a flag no command has.
    #[test]
    fn the_table_maps_library_fields_to_flags_that_exist() {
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
        let command = <crate::Cli as clap::CommandFactory>::command();
        let flags: Vec<String> = command
            .get_subcommands()
            .flat_map(|c| c.get_arguments())
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect();
        for (field, flag) in FLAG_OF_FIELD {
            assert!(fields.iter().any(|f| f == field), "{field} is not a field");
            assert!(flags.iter().any(|f| f == flag), "--{flag} is not a flag");
        }
    }

    #[test]
    fn messages_name_flags_and_leave_other_names_alone() {
        let allowed = Allowed::from("not with ")
            .setting("objective")
            .then(" accel_wk_rms (its limits: ")
            .setting("max_travel_rms")
            .then("); ")
            .value_of("t_end")
            .then(" = 2 s, x_m");
        let e = CliError::from(OutOfRange::new("max_travel", 0.1, allowed));
        assert_eq!(
            e.to_string(),
            "--max-travel = 0.1: allowed range is not with --objective accel_wk_rms (its limits: --max-travel-rms); t-end = 2 s, x_m"
        );
        let none = OutOfRange::without_value("speeds", "at least one speed in km/h");
        assert_eq!(
            CliError::from(none).to_string(),
            "--speeds: allowed is at least one speed in km/h"
        );
        // Text is never read for names: a backticked word stays as written.
        let text = OutOfRange::without_value("road_input", "`x=1` or `f_min_hz`");
        assert_eq!(
            CliError::from(text).to_string(),
            "--road: allowed is `x=1` or `f_min_hz`"
        );
    }

    /// A library error stays the source, and a context keeps the exit code of what it wraps.
    #[test]
    fn sources_are_kept_and_contexts_keep_the_exit_code() {
        use std::error::Error as _;
        let sim = SimError::NotPiecewiseLinear {
            road: "sine".into(),
        };
        let e = CliError::from(sim.clone()).within("probe");
        assert_eq!(e.exit_code(), 2);
        let inner = e.source().expect("the CLI error within");
        let lib = inner.source().expect("the library error");
        assert_eq!(lib.downcast_ref::<SimError>(), Some(&sim));
        assert_eq!(
            e.to_string(),
            "probe: --method exact needs a piecewise-linear road (step, ramp, sampled); road `sine` is not: use rk4 or dopri5"
        );
        let failed = CliError::from(SimError::StepSizeUnderflow { t: 1.0, h: 1e-20 });
        assert_eq!(failed.exit_code(), 1);
        let io = CliError::io(
            "cannot write a.csv",
            io::Error::other("disk full\nsecond line"),
        );
        assert_eq!(io.to_string(), "cannot write a.csv: disk full second line");
        assert_eq!(io.exit_code(), 1);
    }
}
