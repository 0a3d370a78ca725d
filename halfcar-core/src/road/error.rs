//! Why a road could not be built: a parameter out of its range, road text that does not parse,
//! a profile file that cannot be read or has a bad row. Each case is a variant a caller can
//! match; every message starts with `road`.

use std::path::PathBuf;

use thiserror::Error;

use super::ROAD_KINDS;
use crate::check::OutOfRange;

/// A road parameter outside its range, or road text that does not parse.
///
/// ```
/// use halfcar_core::road::{RoadError, RoadSpec};
/// let e = "step:h=nan".parse::<RoadSpec>().unwrap_err();
/// assert_eq!(e.to_string(), "road h = NaN: allowed range is finite, in m");
/// assert!(matches!(e, RoadError::OutOfRange(ref r) if r.field == "h"));
/// let e = "puddle".parse::<RoadSpec>().unwrap_err();
/// assert!(matches!(e, RoadError::UnknownKind { ref kind } if kind == "puddle"));
/// assert!(e.to_string().starts_with("road kind `puddle`: allowed is one of step"));
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum RoadError {
    /// A parameter outside its range, named as the road text spells it (`h`, `length`, `edge`,
    /// `nmin`, `t`, ...).
    #[error("road {0}")]
    OutOfRange(#[from] OutOfRange),
    /// A point of a [`Sampled`](super::Sampled) profile: `range.field` is `x` or `z`.
    #[error("road {}", range.named(&format!("{}[{}]", range.field, index + 1)))]
    Point {
        /// 0-based index of the point.
        index: usize,
        /// The coordinate, its value and what is allowed.
        range: OutOfRange,
    },
    /// A kind that is not one of [`ROAD_KINDS`].
    #[error("road kind `{kind}`: allowed is one of {ROAD_KINDS}")]
    UnknownKind {
        /// The kind as given.
        kind: String,
    },
    /// A parameter without `=`.
    #[error("road parameter `{text}`: allowed is key=value")]
    NotKeyValue {
        /// The parameter as given.
        text: String,
    },
    /// A key the kind does not have.
    #[error("road parameter `{key}` of {kind}: allowed is {allowed}")]
    UnknownParameter {
        /// The kind as given (`step`, `half-sine`, `iso8608`, ...).
        kind: String,
        /// The key as given.
        key: String,
        /// The keys the kind has.
        allowed: String,
    },
    /// A value that is not a number.
    #[error("road {key}: allowed is a number (got `{text}`)")]
    NotANumber {
        /// The key.
        key: String,
        /// The value as given.
        text: String,
    },
    /// A random road's seed that is not an unsigned 64-bit integer.
    #[error("road seed: allowed is an integer 0 to 2^64-1 (got `{text}`)")]
    NotASeed {
        /// The value as given.
        text: String,
    },
    /// An ISO 8608 class that is not a letter A to H.
    #[error(
        "road iso8608 class `{text}`: allowed is a class letter A to H, or gd=M3,w=W, or rms=M"
    )]
    UnknownClass {
        /// The class as given.
        text: String,
    },
    /// A random road with no roughness, or more than one (class, `gd`, `rms`).
    #[error(
        "road iso8608 roughness = {given}: allowed range is exactly one of a class letter A to H, gd=M3 or rms=M"
    )]
    Roughness {
        /// How many of the three were given.
        given: usize,
    },
    /// `csv:` without a path.
    #[error("road csv path: allowed is csv:PATH to a file of x_m,z_m rows")]
    MissingPath,
    /// A profile file that cannot be read.
    #[error("road csv `{}`: allowed is a readable file ({reason})", path.display())]
    Unreadable {
        /// The file.
        path: PathBuf,
        /// Why, as the system says it.
        reason: String,
    },
    /// A profile row without exactly two fields.
    #[error("road csv `{file}` line {line}: row of {fields} field{}: allowed is exactly 2 fields, x_m,z_m", if *fields == 1 { "" } else { "s" })]
    CsvRow {
        /// The file, as named in messages.
        file: String,
        /// 1-based line.
        line: usize,
        /// Fields found.
        fields: usize,
    },
    /// A profile value that is not a number, not finite, or not past the row before it:
    /// `range.field` is `x_m` or `z_m`.
    #[error("road csv `{file}` line {line}: {range}")]
    CsvValue {
        /// The file, as named in messages.
        file: String,
        /// 1-based line.
        line: usize,
        /// The column, its value and what is allowed.
        range: OutOfRange,
    },
    /// A road a tyre [`Envelope`](super::Envelope) cannot roll on: one that is not level
    /// before its first breakpoint or after its last (the roller's reach must end somewhere).
    #[error(
        "road `{road}`: allowed under a tyre envelope is a road level before its first breakpoint and after its last"
    )]
    NotLevelAtEnds {
        /// The road's name.
        road: String,
    },
    /// A profile of fewer than two rows.
    #[error("road csv `{file}` with {rows} row{}: allowed is at least 2 rows of x_m,z_m", if *rows == 1 { "" } else { "s" })]
    CsvTooShort {
        /// The file, as named in messages.
        file: String,
        /// Rows found.
        rows: usize,
    },
}
