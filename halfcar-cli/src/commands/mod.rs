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

/// The most values (f64 numbers) a command keeps in memory at once: 400 MB, a few GB once
/// rendered. Every command that keeps results in proportion to its flags checks its estimate
/// against it before it starts: `simulate --format json` or `--plot`, `ride` (samples x
/// channels), `optimise` (sampled responses and their sensitivities), `paper` (its nine cases),
/// `frf` and `ride-limit` (grid or sweep points x channels).
pub const MAX_KEPT_VALUES: f64 = 5e7;

/// Checks that keeping `samples` samples of `channels` channels stays within
/// [`MAX_KEPT_VALUES`]; the error names `what` keeps them and ends with `(instead)`, what to do
/// about it (the flags to change).
pub fn check_kept(samples: u64, channels: usize, what: &str, instead: &str) -> CliResult {
    check_values(
        samples as f64 * channels as f64,
        &format!("{what} keeps every sample in memory: {samples} samples x {channels} channels"),
        instead,
    )
}

/// Checks an estimate of `values` kept in memory against [`MAX_KEPT_VALUES`]; `what` says what
/// they are, `instead` which flags to change.
pub fn check_values(values: f64, what: &str, instead: &str) -> CliResult {
    if values.is_nan() || values > MAX_KEPT_VALUES {
        return Err(CliError::input(format!(
            "{what} = {values:.3e} values: allowed is at most {MAX_KEPT_VALUES:e} values ({instead})"
        )));
    }
    Ok(())
}
