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
use crate::output::{OutDir, emit, write_file};

pub use flags::ReportFormat;

/// Prints `text` on stdout (`out` is `None`), or writes it as `report.md`/`report.json` into the
/// folder `out` (replaced as a whole, see [`OutDir::replace`]) and then whatever `extras` writes
/// into it.
pub fn write_report(
    out: Option<OutDir<'_>>,
    format: ReportFormat,
    text: &str,
    extras: impl FnOnce(&Path) -> CliResult,
) -> CliResult {
    match out {
        None => emit(None, |w| w.write_all(text.as_bytes())),
        Some(dir) => dir.replace(|d| {
            write_file(&d.join(format.file_name()), text.as_bytes())?;
            extras(d)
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
