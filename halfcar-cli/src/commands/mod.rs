//! One module per subcommand; the flags they share (value parsers, flag types, help texts) are
//! in [`flags`]; here the steps every command takes alike (report folders, memory estimates).

pub mod flags;
pub mod fmu;
pub mod frf;
pub mod modes;
pub mod optimise;
pub mod paper;
pub mod ride;
pub mod ride_limit;
pub mod shock_limit;
pub mod simulate;
pub mod speed_table;

use std::path::Path;

use crate::error::{CliError, CliResult};
use crate::output::{Console, OutDir, emit, write_file};

pub use flags::ReportFormat;

/// Prints `text` on stdout (`out` is `None`), or writes it as `report.md`/`report.json` into the
/// folder `out` (replaced as a whole, see [`OutDir::replace`]) and then whatever `extras` writes
/// into it.
pub fn write_report(
    con: &mut Console<'_>,
    out: Option<OutDir<'_>>,
    format: ReportFormat,
    text: &str,
    extras: impl FnOnce(&mut Console<'_>, &Path) -> CliResult,
) -> CliResult {
    match out {
        None => emit(con, None, |w| w.write_all(text.as_bytes())),
        Some(dir) => dir.replace(|d| {
            write_file(con, &d.join(format.file_name()), text.as_bytes())?;
            extras(con, d)
        }),
    }
}

/// The report folder of a command with `--out DIR` and `--force`, checked before any work
/// (see [`OutDir::check`]), and checked apart from the command's `inputs`.
pub fn out_dir<'a>(
    out: Option<&'a Path>,
    command: &'static str,
    force: bool,
    inputs: &[(&str, &Path)],
) -> CliResult<Option<OutDir<'a>>> {
    let Some(path) = out else {
        if force {
            return Err(CliError::input(
                "--force: allowed only with --out DIR (it lets --out replace a folder that halfcar did not write)",
            ));
        }
        return Ok(None);
    };
    let dir = OutDir::new(path, command, force);
    dir.check()?;
    crate::output::check_apart(inputs, &[], Some(("--out", path)))?;
    Ok(Some(dir))
}

/// The most bytes a command keeps in memory at once for its results: 400 MB. Every command
/// that keeps results in proportion to its flags checks its estimate against it before it
/// starts: `simulate --format json` or `--plot`, `ride` (samples x channels), `optimise` (sampled
/// responses and their sensitivities), `paper` (its nine cases), `frf` and `ride-limit` (grid or
/// sweep points x channels). The estimate is of what is kept (8 bytes a number), and what is
/// written is streamed from there, never rendered into a copy first, so a run's peak memory is
/// this and a few MB (`halfcar-bench/memory.sh` measures it).
pub const MAX_KEPT_BYTES: f64 = 4e8;

/// Bytes of one kept number (an `f64`).
const VALUE_BYTES: usize = 8;

/// Checks that keeping `samples` samples of `channels` channels (numbers of 8 bytes) stays
/// within [`MAX_KEPT_BYTES`]; the error names `what` keeps them and ends with `(instead)`,
/// what to do about it (the flags to change).
///
/// ```
/// use halfcar_cli::commands::check_kept;
/// assert!(check_kept(1_000_000, 21, "simulate", "lower --t-end").is_ok());
/// let e = check_kept(100_000_001, 21, "simulate", "lower --t-end").unwrap_err();
/// assert_eq!(e.to_string(), "simulate keeps every sample in memory: 100000001 samples x 21 channels x 8 bytes = 16.8 GB: allowed is at most 400 MB (lower --t-end)");
/// ```
pub fn check_kept(samples: u64, channels: usize, what: &str, instead: &str) -> CliResult {
    check_bytes(
        samples as f64 * (channels * VALUE_BYTES) as f64,
        &format!(
            "{what} keeps every sample in memory: {samples} samples x {channels} channels x {VALUE_BYTES} bytes"
        ),
        instead,
    )
}

/// Checks an estimate of `values` numbers (of 8 bytes) kept in memory against
/// [`MAX_KEPT_BYTES`]; `what` says what they are, `instead` which flags to change.
pub fn check_values(values: f64, what: &str, instead: &str) -> CliResult {
    check_bytes(
        values * VALUE_BYTES as f64,
        &format!("{what}: {values:.3e} values x {VALUE_BYTES} bytes"),
        instead,
    )
}

/// Checks an estimate of `bytes` kept in memory against [`MAX_KEPT_BYTES`]; `what` says what
/// they are (and how they were counted), `instead` which flags to change.
fn check_bytes(bytes: f64, what: &str, instead: &str) -> CliResult {
    if bytes.is_nan() || bytes > MAX_KEPT_BYTES {
        return Err(CliError::input(format!(
            "{what} = {}: allowed is at most {} ({instead})",
            size(bytes),
            size(MAX_KEPT_BYTES)
        )));
    }
    Ok(())
}

/// A size for a message: three significant digits, in MB below 1 GB, else in GB.
fn size(bytes: f64) -> String {
    use halfcar_core::error::Num;
    if bytes < 1e9 {
        format!("{} MB", Num::sig(bytes / 1e6, 3))
    } else {
        format!("{} GB", Num::sig(bytes / 1e9, 3))
    }
}

/// A run estimated to take longer than this (s) is said so before it starts.
pub const LONG_RUN_S: f64 = 60.0;

/// CPU seconds per step and axle of an RK4 step with its sample kept in the metrics (the
/// runtime model on one core: 64 axles over 100 s took 0.21 s of CPU, the 8x8 over 1000 s 0.14
/// s; `docs/performance.md`, "Peak memory and run time").
const STEP_S_PER_AXLE: f64 = 3e-8;

/// CPU seconds per number written as CSV or JSON text (64 axles over 100 s as CSV, 2.6e7
/// numbers: 4.6 s).
const WRITTEN_S_PER_VALUE: f64 = 1.8e-7;

/// CPU seconds per `n³` of one matrix exponential of order `n` (64 axles, exact, over 1 s of
/// an ISO 8608 road: 889 exponentials of order 260 in 14 to 17.5 s of CPU).
const EXPONENTIAL_S_PER_N3: f64 = 1e-9;

/// What a run of `model` over `road` with `opts` will cost, in CPU seconds on one core, from
/// its axles, method and steps: the steps (each in proportion to the axles, and to the channels
/// when every sample is `written` as text), and for the exact method its matrix exponentials
/// ([`halfcar_core::integrate::exact_transitions`] of them, each of order states + 2 x wheels,
/// in proportion to its cube), which dominate on a road with many breakpoints. The figure and
/// what it counts, for a message. An estimate to within a factor of about 2 (the machine, its
/// load, dopri5's own step count): enough to tell seconds from minutes.
///
/// ```
/// use halfcar_core::{Method, Paper4x4, SimOptions, road::Step};
/// let opts = SimOptions { method: Method::Exact, ..SimOptions::default() };
/// let step = Step::builder().height(0.1).at_distance(1.0).unwrap();
/// let (s, how) = halfcar_cli::commands::run_cost(&Paper4x4::paper(), &step, &opts, true);
/// assert!(s < 1.0, "{s} s: {how}");
/// assert!(how.contains("matrix exponentials of order 12"), "{how}");
/// ```
pub fn run_cost<M: halfcar_core::LinearModel>(
    model: &M,
    road: &dyn halfcar_core::road::Road,
    opts: &halfcar_core::SimOptions,
    written: bool,
) -> (f64, String) {
    use halfcar_core::Method;
    let steps = opts.steps() as f64 + 1.0;
    let axles = model.axles();
    let mut stepping = steps * axles as f64 * STEP_S_PER_AXLE;
    let mut how = format!("{} steps of {axles} axles", format_args!("{steps:.0}"));
    if written {
        let channels = halfcar_core::channels(axles).len();
        stepping += steps * channels as f64 * WRITTEN_S_PER_VALUE;
        how.push_str(&format!(", {channels} numbers of each written"));
    }
    if opts.method != Method::Exact {
        return (stepping, how);
    }
    let transitions = halfcar_core::integrate::exact_transitions(model, road, opts);
    let order = halfcar_core::states(axles) + 2 * axles;
    let exponentials = transitions as f64 * (order as f64).powi(3) * EXPONENTIAL_S_PER_N3;
    (
        stepping + exponentials,
        format!(
            "{transitions} matrix exponentials of order {order}, one for each part of a step a wheel's breakpoint cuts, and {how}"
        ),
    )
}

/// The warning, said before the run starts, that a run of `model` over `road` with `opts`
/// (every sample `written` as text, or not) will take minutes ([`run_cost`] above
/// [`LONG_RUN_S`]), ending with what to change (`shorter`: the command's flag for a shorter
/// run); `None` for a shorter one.
///
/// ```
/// use halfcar_core::{Paper4x4, SimOptions, road::Step};
/// let step = Step::builder().height(0.1).at_distance(1.0).unwrap();
/// let car = Paper4x4::paper();
/// assert!(halfcar_cli::commands::warn_long_run(&car, &step, &SimOptions::default(), true, "lower --t-end").is_none());
/// let long = SimOptions { t_end: 1e6, ..SimOptions::default() };
/// let w = halfcar_cli::commands::warn_long_run(&car, &step, &long, true, "lower --t-end").unwrap();
/// assert!(w.ends_with("(raise --dt or lower --t-end)"), "{w}");
/// assert!(w.starts_with("this run will take about "), "{w}");
/// ```
pub fn warn_long_run<M: halfcar_core::LinearModel>(
    model: &M,
    road: &dyn halfcar_core::road::Road,
    opts: &halfcar_core::SimOptions,
    written: bool,
    shorter: &str,
) -> Option<String> {
    let (s, how) = run_cost(model, road, opts, written);
    if s <= LONG_RUN_S {
        return None;
    }
    let instead = if opts.method == halfcar_core::Method::Exact {
        format!("use --method rk4 or dopri5, or {shorter}")
    } else {
        format!("raise --dt or {shorter}")
    };
    let minutes = halfcar_core::error::Num::sig(s / 60.0, 2);
    Some(format!(
        "this run will take about {minutes} min of one core ({how}; Ctrl-C stops it) ({instead})"
    ))
}
