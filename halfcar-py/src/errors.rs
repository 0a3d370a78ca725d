//! How failures cross into Python: the CLI's refusals as `ValueError`, failed runs as
//! `RuntimeError`, with the CLI's text and the flags spelt as this module's keywords; a panic
//! becomes a `RuntimeError` instead of unwinding into the interpreter.

use std::panic::{AssertUnwindSafe, catch_unwind};

use halfcar_cli::CliError;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};

/// Flags whose keyword is not the flag with `_` for `-`: the speeds carry their unit (km/h is
/// not SI).
pub const KEYWORD_OF_FLAG: &[(&str, &str)] = &[
    ("speed", "speed_kmh"),
    ("speeds", "speeds_kmh"),
    ("vmin", "vmin_kmh"),
    ("vmax", "vmax_kmh"),
    ("step", "step_kmh"),
    ("output", "path"),
];

/// The keyword of the flag `flag` (without its `--`).
pub fn keyword_of(flag: &str) -> String {
    KEYWORD_OF_FLAG
        .iter()
        .find(|(f, _)| *f == flag)
        .map_or_else(|| flag.replace('-', "_"), |(_, k)| k.to_string())
}

/// The flag (without `--`) that the keyword `keyword` sets.
pub fn flag_of(keyword: &str) -> String {
    KEYWORD_OF_FLAG
        .iter()
        .find(|(_, k)| *k == keyword)
        .map_or_else(|| keyword.replace('_', "-"), |(f, _)| f.to_string())
}

/// A CLI message as Python shows it: without the `halfcar: ` prefix and clap's ` (see --help)`,
/// every `--flag` (and clap's `<VALUE>` after it) written as its keyword.
pub fn pythonic(message: &str) -> String {
    let message = message.trim();
    let message = message.strip_prefix("halfcar: ").unwrap_or(message);
    let message = message.strip_suffix(" (see --help)").unwrap_or(message);
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find("--") {
        out.push_str(&rest[..at]);
        let after = &rest[at + 2..];
        let end = after
            .find(|c: char| !(c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'))
            .unwrap_or(after.len());
        let flag = &after[..end];
        if flag.is_empty() || !flag.starts_with(|c: char| c.is_ascii_lowercase()) {
            out.push_str("--");
            rest = after;
            continue;
        }
        out.push_str(&keyword_of(flag));
        rest = &after[end..];
        // clap's value name: `'--speed <KM/H>'`.
        if let Some(tail) = rest.strip_prefix(" <")
            && let Some(close) = tail.find('>')
        {
            rest = &tail[close + 1..];
        }
    }
    out.push_str(rest);
    out
}

/// A refusal of the CLI's kind, as the Python exception it maps to.
pub fn to_py(e: CliError) -> PyErr {
    let text = pythonic(&e.to_string());
    match e.exit_code() {
        2 => PyValueError::new_err(text),
        130 => PyKeyboardInterrupt::new_err(text),
        _ => PyRuntimeError::new_err(text),
    }
}

/// A bad value for the keyword `keyword`, in clap's words (`invalid value '0' for 'speed_kmh':
/// 0: allowed is ...`), `message` being the CLI's value parser's.
pub fn invalid(keyword: &str, text: &str, message: &str) -> PyErr {
    PyValueError::new_err(pythonic(&format!(
        "invalid value '{text}' for '{keyword}': {message}"
    )))
}

/// Runs `f`, turning a panic into a `RuntimeError`: nothing unwinds across the boundary.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, PyErr>) -> Result<T, PyErr> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown cause".to_string());
        Err(PyRuntimeError::new_err(format!(
            "halfcar panicked (a bug, please report it): {what}"
        )))
    })
}

/// [`guarded`] for code that gives a CLI result.
pub fn cli<T>(f: impl FnOnce() -> Result<T, CliError>) -> Result<T, PyErr> {
    guarded(|| f().map_err(to_py))
}
