//! One module per subcommand; shared flags live here.

pub mod frf;
pub mod modes;
pub mod optimise;
pub mod paper;
pub mod ride;
pub mod ride_limit;
pub mod simulate;

use crate::error::{CliError, CliResult};

/// Parses a speed in km/h: finite and > 0.
pub fn speed_kmh(text: &str) -> Result<f64, String> {
    let v: f64 = text.trim().parse().map_err(|_| {
        format!("`{text}` is not a number; allowed is a speed in km/h, finite and > 0")
    })?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v}: allowed is a speed in km/h, finite and > 0"))
    }
}

/// Parses a positive, finite number of seconds.
pub fn seconds(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number; allowed is a time in s, finite and > 0"))?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v}: allowed is a time in s, finite and > 0"))
    }
}

/// The most values (samples x channels) a run keeps in memory (`simulate --format json` or
/// `--plot`, `ride`): 400 MB of samples, a few GB once rendered.
pub const MAX_KEPT_VALUES: f64 = 5e7;

/// Checks that keeping `samples` samples of `channels` channels stays within
/// [`MAX_KEPT_VALUES`]; the error names `what` keeps them and ends with `(instead)`, what to do
/// about it.
pub fn check_kept(samples: u64, channels: usize, what: &str, instead: &str) -> CliResult {
    let values = samples as f64 * channels as f64;
    if values > MAX_KEPT_VALUES {
        return Err(CliError::input(format!(
            "{what} keeps every sample in memory: {samples} samples x {channels} channels = {values:e} values: allowed is at most {MAX_KEPT_VALUES:e} values ({instead})"
        )));
    }
    Ok(())
}

/// Parses a road spec (see `halfcar_core::road::RoadSpec`).
pub fn road(text: &str) -> Result<halfcar_core::road::RoadSpec, String> {
    text.parse()
        .map_err(|e: halfcar_core::road::RoadError| e.to_string())
}

/// The extension of a plot path: `svg` or `png`.
pub fn plot_format(path: &std::path::Path) -> CliResult<&'static str> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => Ok("svg"),
        Some("png") => Ok("png"),
        _ => Err(CliError::input(format!(
            "--plot {}: allowed is a file name ending in .svg or .png",
            path.display()
        ))),
    }
}
