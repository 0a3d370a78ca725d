//! Validation of numeric inputs: the one place that decides what "finite", "positive",
//! "non-negative" and "in range" mean, and the one error shape every crate reports them in.
//!
//! Every check returns the value it accepted, so that a constructor reads
//! `let length = positive("length", length, "m")?;`, and on failure an [`OutOfRange`] that
//! names the field (as the struct or road spec spells it, never as a CLI flag), the value, and
//! what is allowed. Error enums of the library embed it (`SimError::InvalidOption`,
//! `ModalError::InvalidOption`, `RoadError::OutOfRange`, ...), so a caller can match the field.

use std::borrow::Cow;
use std::fmt;

use thiserror::Error;

use crate::num::Num;

/// A value outside what its field allows.
///
/// Shown as `{field} = {value}: allowed range is {allowed}`, or `{field}: allowed is {allowed}`
/// when there is no number to show (`value` is `None`: text that is not a number, a setting that
/// is missing or conflicts with another).
///
/// ```
/// use halfcar_core::check::{OutOfRange, positive};
/// let e = positive("dt", -1e-3, "s").unwrap_err();
/// assert_eq!(e, OutOfRange { field: "dt", value: Some(-1e-3), allowed: "finite and > 0 s".into() });
/// assert_eq!(e.to_string(), "dt = -0.001: allowed range is finite and > 0 s");
/// let none = OutOfRange { field: "method", value: None, allowed: "rk4".into() };
/// assert_eq!(none.to_string(), "method: allowed is rk4");
/// ```
#[derive(Clone, Debug, Error, PartialEq)]
#[error("{}", self.named(self.field))]
pub struct OutOfRange {
    /// The field at fault, as the library spells it (`t_end`, `c_min`, `length`, ...).
    pub field: &'static str,
    /// The value given; `None` when there is no number to show.
    pub value: Option<f64>,
    /// What is allowed, with its unit; may name other fields as `field` names them.
    pub allowed: Cow<'static, str>,
}

impl OutOfRange {
    /// An error for `field` = `value`, allowed `allowed`.
    pub fn new(field: &'static str, value: f64, allowed: impl Into<Cow<'static, str>>) -> Self {
        OutOfRange {
            field,
            value: Some(value),
            allowed: allowed.into(),
        }
    }

    /// An error for `field` with no number to show.
    pub fn without_value(field: &'static str, allowed: impl Into<Cow<'static, str>>) -> Self {
        OutOfRange {
            field,
            value: None,
            allowed: allowed.into(),
        }
    }

    /// The message with the field called `name` instead, for a front end whose names differ
    /// (the CLI's flags, an index appended): the rest of the message is the same.
    ///
    /// ```
    /// use halfcar_core::check::positive;
    /// let e = positive("t_end", 0.0, "s").unwrap_err();
    /// assert_eq!(e.named("--t-end").to_string(), "--t-end = 0: allowed range is finite and > 0 s");
    /// ```
    pub fn named<'a>(&'a self, name: &'a str) -> impl fmt::Display + 'a {
        Named { error: self, name }
    }
}

struct Named<'a> {
    error: &'a OutOfRange,
    name: &'a str,
}

impl fmt::Display for Named<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.error.value {
            Some(v) => write!(
                f,
                "{} = {}: allowed range is {}",
                self.name,
                Num(v),
                self.error.allowed
            ),
            None => write!(f, "{}: allowed is {}", self.name, self.error.allowed),
        }
    }
}

/// `value` if it is finite (not NaN, not infinite); `unit` is the field's.
///
/// ```
/// use halfcar_core::check::finite;
/// assert_eq!(finite("x", -3.0, "m"), Ok(-3.0));
/// assert_eq!(finite("x", f64::NAN, "m").unwrap_err().to_string(), "x = NaN: allowed range is finite, in m");
/// ```
pub fn finite(field: &'static str, value: f64, unit: &str) -> Result<f64, OutOfRange> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(field, value, format!("finite, in {unit}")))
    }
}

/// `value` if it is finite and > 0; `unit` is the field's (empty for a pure number).
///
/// ```
/// use halfcar_core::check::positive;
/// assert_eq!(positive("mb", 11_000.0, "kg"), Ok(11_000.0));
/// assert_eq!(positive("mb", 0.0, "kg").unwrap_err().to_string(), "mb = 0: allowed range is finite and > 0 kg");
/// assert!(positive("mb", f64::INFINITY, "kg").is_err());
/// ```
pub fn positive(field: &'static str, value: f64, unit: &str) -> Result<f64, OutOfRange> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange::new(
            field,
            value,
            with_unit("finite and > 0", unit),
        ))
    }
}

/// `value` if it is finite and >= 0; `unit` is the field's.
///
/// ```
/// use halfcar_core::check::non_negative;
/// assert_eq!(non_negative("cb", 0.0, "N·s/m"), Ok(0.0));
/// assert_eq!(non_negative("cb", -1.0, "N·s/m").unwrap_err().to_string(), "cb = -1: allowed range is finite and >= 0 N·s/m");
/// ```
pub fn non_negative(field: &'static str, value: f64, unit: &str) -> Result<f64, OutOfRange> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange::new(
            field,
            value,
            with_unit("finite and >= 0", unit),
        ))
    }
}

/// `value` if it is finite and above `bound` (exclusive), another field's value: `allowed`
/// says what the bound is, e.g. `format!("finite and > n_min = {} cycle/m", n_min)`.
///
/// ```
/// use halfcar_core::check::above;
/// assert_eq!(above("f_max_hz", 50.0, 0.1, "finite and > f_min_hz (0.1 Hz)"), Ok(50.0));
/// let e = above("f_max_hz", 0.05, 0.1, "finite and > f_min_hz (0.1 Hz)").unwrap_err();
/// assert_eq!(e.to_string(), "f_max_hz = 0.05: allowed range is finite and > f_min_hz (0.1 Hz)");
/// assert!(above("f_max_hz", f64::INFINITY, 0.1, "finite").is_err());
/// ```
pub fn above(
    field: &'static str,
    value: f64,
    bound: f64,
    allowed: impl Into<Cow<'static, str>>,
) -> Result<f64, OutOfRange> {
    if value.is_finite() && value > bound {
        Ok(value)
    } else {
        Err(OutOfRange::new(field, value, allowed))
    }
}

/// `value` if it lies in `lo < value <= hi` (a half-open interval, as tolerances and fractions
/// are); `allowed` says so in the field's words, e.g. `"in (0, 1]"`.
///
/// ```
/// use halfcar_core::check::in_range;
/// assert_eq!(in_range("rtol", 1e-9, 0.0, 0.1, "> 0 and <= 0.1"), Ok(1e-9));
/// assert!(in_range("rtol", 0.0, 0.0, 0.1, "> 0 and <= 0.1").is_err());
/// assert!(in_range("rtol", f64::NAN, 0.0, 0.1, "> 0 and <= 0.1").is_err());
/// assert_eq!(in_range("rtol", 0.5, 0.0, 0.1, "> 0 and <= 0.1").unwrap_err().to_string(), "rtol = 0.5: allowed range is > 0 and <= 0.1");
/// ```
pub fn in_range(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: impl Into<Cow<'static, str>>,
) -> Result<f64, OutOfRange> {
    // Written so that NaN fails: every comparison with NaN is false.
    if value > lo && value <= hi {
        Ok(value)
    } else {
        Err(OutOfRange::new(field, value, allowed))
    }
}

/// `value` if it lies in `lo ..= hi`, for counts (`points`, `starts`, ...); the message is
/// `lo to hi`.
///
/// ```
/// use halfcar_core::check::count_in;
/// assert_eq!(count_in("points", 400, 2, 100_000), Ok(400));
/// assert_eq!(count_in("points", 1, 2, 100_000).unwrap_err().to_string(), "points = 1: allowed range is 2 to 100000");
/// ```
pub fn count_in(
    field: &'static str,
    value: usize,
    lo: usize,
    hi: usize,
) -> Result<usize, OutOfRange> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(OutOfRange::new(
            field,
            value as f64,
            format!("{lo} to {hi}"),
        ))
    }
}

/// "finite and > 0 kg", or "finite and > 0" for a pure number.
fn with_unit(condition: &str, unit: &str) -> String {
    if unit.is_empty() {
        condition.to_string()
    } else {
        format!("{condition} {unit}")
    }
}
