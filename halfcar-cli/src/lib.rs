//! The `halfcar` command line as a library: every subcommand, the shared flags, output and
//! plotting helpers. The binary (`main.rs`) only calls [`main`]; tests drive the same code.
//!
//! Nothing here prints with `print!`/`eprintln!` (they panic on a closed or full stdout): output
//! goes through [`output`], and only [`main`] turns an error into a line on stderr and an exit
//! status. [`run`] never exits the process.
#![warn(clippy::print_stdout, clippy::print_stderr)]

pub mod commands;
pub mod error;
pub mod output;
pub mod paper;
pub mod plot;
pub mod progress;
pub mod report;
pub mod vehicle;

use clap::{Parser, Subcommand};

pub use error::{CliError, CliResult};

/// Ride dynamics of multi-axle wheeled vehicles (4x4, 6x6, 8x8, any N) on a longitudinal
/// half-car model: hull bounce and pitch on N passive suspensions and tyres.
///
/// Units are SI everywhere (m, rad, s, N, N/m, N·s/m) except speeds, which are km/h as in the
/// paper this model comes from (de Carvalho et al., CNMAC 2017).
#[derive(Parser)]
#[command(
    name = "halfcar",
    version,
    propagate_version = true,
    max_term_width = 100
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Simulate(commands::simulate::Args),
    Ride(commands::ride::Args),
    RideLimit(commands::ride_limit::Args),
    ShockLimit(commands::shock_limit::Args),
    SpeedTable(commands::speed_table::Args),
    Paper(commands::paper::Args),
    Modes(commands::modes::Args),
    Frf(commands::frf::Args),
    Optimise(commands::optimise::Args),
    Fmu(commands::fmu::Args),
}

/// Runs the command line `args` (the first item is the program name) with the process's
/// stdout and stderr.
pub fn run<I, T>(args: I) -> CliResult
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    output::Console::process(|con| run_with(args, con))
}

/// Runs the command line `args` (the first item is the program name), writing what is not a
/// named file to `con`.
///
/// ```
/// let (mut out, mut err) = (Vec::new(), Vec::new());
/// let mut con = halfcar_cli::output::Console::new(&mut out, &mut err, false);
/// let result = halfcar_cli::run_with(["halfcar", "modes", "--vehicle", "4x4"], &mut con);
/// assert!(result.is_ok() && String::from_utf8(out).unwrap().contains("Hz"));
/// ```
pub fn run_with<I, T>(args: I, con: &mut output::Console<'_>) -> CliResult
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let text = e.render().to_string();
                return if e.use_stderr() {
                    output::say(con, &text);
                    Err(CliError::input("a subcommand is needed (see --help)"))
                } else {
                    output::print(con, &text)
                };
            }
            // One line: clap's own text, without its usage block; a first line that ends in a
            // colon introduces a list (the missing arguments), which is kept, on the same line.
            let text = e.render().to_string();
            let mut lines = text.lines();
            let mut first = lines.next().unwrap_or("invalid arguments").to_string();
            if first.ends_with(':') {
                let listed: Vec<&str> = lines
                    .take_while(|l| !l.trim().is_empty())
                    .map(str::trim)
                    .collect();
                first = format!("{first} {}", listed.join(", "));
            }
            return Err(CliError::input(format!(
                "{} (see --help)",
                first.trim_start_matches("error: ")
            )));
        }
    };
    match cli.command {
        Command::Simulate(args) => commands::simulate::run(con, args),
        Command::Ride(args) => commands::ride::run(con, args),
        Command::RideLimit(args) => commands::ride_limit::run(con, args),
        Command::ShockLimit(args) => commands::shock_limit::run(con, args),
        Command::SpeedTable(args) => commands::speed_table::run(con, args),
        Command::Paper(args) => commands::paper::run(con, args),
        Command::Modes(args) => commands::modes::run(con, args),
        Command::Frf(args) => commands::frf::run(con, args),
        Command::Optimise(args) => commands::optimise::run(con, args),
        Command::Fmu(args) => commands::fmu::run(con, args),
    }
}

/// The exit status of a run's result, as the binary ends with it: 0 done (or the reader closed
/// stdout), 2 bad input, 1 the run failed, 130 interrupted.
///
/// ```
/// use halfcar_cli::{CliError, exit_code};
/// assert_eq!(exit_code(&Ok(())), 0);
/// assert_eq!(exit_code(&Err(CliError::ClosedPipe)), 0);
/// assert_eq!(exit_code(&Err(CliError::input("--speed = 0"))), 2);
/// ```
pub fn exit_code(result: &CliResult) -> i32 {
    match result {
        Ok(()) | Err(CliError::ClosedPipe) => 0,
        Err(e) => e.exit_code(),
    }
}

/// Reports a failed run as the binary does: one line on stderr, `halfcar: {error}` (nothing for
/// a closed stdout, where the reader has what it wanted).
fn report(result: &CliResult, con: &mut output::Console<'_>) {
    match result {
        Ok(()) | Err(CliError::ClosedPipe) => {}
        // Not eprintln!: a closed stderr must not turn a refusal into a panic.
        Err(e) => output::say(con, &format!("halfcar: {e}\n")),
    }
}

/// A run of the command line inside this process: its exit status and what it wrote to stdout
/// and stderr, exactly as the binary would have written them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Captured {
    /// Exit status ([`exit_code`]).
    pub code: i32,
    /// Bytes written to stdout.
    pub stdout: Vec<u8>,
    /// Bytes written to stderr: warnings, and the one-line refusal.
    pub stderr: Vec<u8>,
}

/// Runs the command line `args` (the first item is the program name) as the binary does, but
/// inside this process with its stdout and stderr written to memory ([`run_with`]). Output files are written as ever, and relative paths in `args` are
/// taken from the process's current folder. SIGINT and SIGTERM are the caller's own.
///
/// ```
/// let run = halfcar_cli::run_captured(["halfcar", "simulate", "--speed", "0"]);
/// assert_eq!(run.code, 2);
/// let refusal = String::from_utf8(run.stderr).unwrap();
/// assert!(refusal.starts_with("halfcar: ") && refusal.contains("--speed"), "{refusal}");
/// let run = halfcar_cli::run_captured(["halfcar", "modes", "--vehicle", "4x4"]);
/// assert_eq!(run.code, 0);
/// assert!(String::from_utf8(run.stdout).unwrap().contains("Hz"));
/// ```
pub fn run_captured<I, T>(args: I) -> Captured
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let (mut stdout, mut stderr) = (Vec::new(), Vec::new());
    let mut con = output::Console::new(&mut stdout, &mut stderr, false);
    let result = run_with(args, &mut con);
    report(&result, &mut con);
    Captured {
        code: exit_code(&result),
        stdout,
        stderr,
    }
}

/// The binary's entry point: installs the SIGINT/SIGTERM handlers, runs the process's
/// arguments, reports a failure in one line on stderr and exits with its code ([`exit_code`]).
pub fn main() {
    output::interrupt::install();
    let code = output::Console::process(|con| {
        let result = run_with(std::env::args_os(), con);
        report(&result, con);
        exit_code(&result)
    });
    std::process::exit(code);
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::Parser;

    /// Negative numbers in any spelling reach our parsers (and their "allowed is" message), not
    /// clap's "unexpected argument".
    #[test]
    fn negative_numbers_reach_the_value_parsers() {
        let flags = [
            ("frf", &["--speed", "--f-min", "--f-max", "--points"][..]),
            ("ride", &["--speed", "--length", "--dt"]),
            (
                "ride-limit",
                &[
                    "--limit",
                    "--w",
                    "--nmin",
                    "--nmax",
                    "--vmin",
                    "--vmax",
                    "--step",
                    "--baseline",
                ],
            ),
            ("paper", &["--dt", "--sweep-max", "--sweep-step"]),
            (
                "shock-limit",
                &[
                    "--limit-g",
                    "--cutoff-hz",
                    "--vmin",
                    "--vmax",
                    "--step",
                    "--dt",
                    "--rtol",
                    "--atol",
                ],
            ),
        ];
        for (command, flags) in flags {
            for flag in flags {
                for value in ["-1e-1", "-.5", "-1"] {
                    let e = Cli::try_parse_from(["halfcar", command, flag, value])
                        .err()
                        .unwrap_or_else(|| panic!("{command} {flag} {value} parsed"));
                    let text = e.render().to_string();
                    assert!(
                        text.contains("allowed is"),
                        "{command} {flag} {value}: {text}"
                    );
                }
            }
        }
        for command in ["ride", "ride-limit", "shock-limit"] {
            for value in ["-1e-1", "-.5"] {
                assert!(Cli::try_parse_from(["halfcar", command, "--seat", value]).is_ok());
            }
        }
    }
}
