//! A measured profile read from CSV: one `x_m,z_m` pair per line (an optional header line with
//! those names, blank lines and `#` comments allowed), x strictly increasing, linear between
//! points. Every bad row is an error that names its line.

use std::path::Path;

use super::{RoadError, Sampled};
use crate::check::OutOfRange;

/// Reads the profile in the CSV file `path` (see [`parse_csv`]).
pub fn read_csv(path: &Path) -> Result<Sampled, RoadError> {
    let text = std::fs::read_to_string(path).map_err(|e| RoadError::Unreadable {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    parse_csv(&text, &path.display().to_string())
}

/// Parses CSV text `text` (from `source`, named in errors) into a profile.
///
/// ```
/// use halfcar_core::road::{parse_csv, Road};
/// let r = parse_csv("x_m,z_m\n0,0\n1,0.02\n# a comment\n2,0\n", "p.csv").unwrap();
/// assert!((r.height(1.5) - 0.01).abs() < 1e-15);
/// let e = parse_csv("x_m,z_m\n0,0\n1,NaN\n", "p.csv").unwrap_err();
/// assert_eq!(e.to_string(), "road csv `p.csv` line 3: z_m = NaN: allowed range is a finite height in m");
/// // A UTF-8 byte-order mark before the header (as spreadsheets write it) is skipped.
/// assert!(parse_csv("\u{feff}x_m,z_m\n0,0\n1,0\n", "p.csv").is_ok());
/// ```
pub fn parse_csv(text: &str, source: &str) -> Result<Sampled, RoadError> {
    let at = |line: usize, range: OutOfRange| RoadError::CsvValue {
        file: source.to_string(),
        line,
        range,
    };
    // Spreadsheets save UTF-8 CSV with a byte-order mark; it is not part of the first field.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let (mut x, mut z) = (Vec::new(), Vec::new());
    let mut seen_data = false;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let row = raw.trim();
        if row.is_empty() || row.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if !seen_data
            && x.is_empty()
            && fields.len() == 2
            && fields[0].eq_ignore_ascii_case("x_m")
            && fields[1].eq_ignore_ascii_case("z_m")
        {
            seen_data = true;
            continue;
        }
        seen_data = true;
        if fields.len() != 2 {
            return Err(RoadError::CsvRow {
                file: source.to_string(),
                line,
                fields: fields.len(),
            });
        }
        let mut values = [0.0; 2];
        for (k, (name, unit)) in [("x_m", "position"), ("z_m", "height")]
            .into_iter()
            .enumerate()
        {
            let v: f64 = fields[k].parse().map_err(|_| {
                let allowed = format!("a number (got `{}`)", fields[k]);
                at(line, OutOfRange::without_value(name, allowed))
            })?;
            if !v.is_finite() {
                let allowed = format!("a finite {unit} in m");
                return Err(at(line, OutOfRange::new(name, v, allowed)));
            }
            values[k] = v;
        }
        if let Some(&prev) = x.last()
            && values[0] <= prev
        {
            let allowed = format!("strictly greater than the previous row's x_m = {prev} m");
            return Err(at(line, OutOfRange::new("x_m", values[0], allowed)));
        }
        x.push(values[0]);
        z.push(values[1]);
    }
    if x.len() < 2 {
        return Err(RoadError::CsvTooShort {
            file: source.to_string(),
            rows: x.len(),
        });
    }
    Sampled::new(x, z)
}
