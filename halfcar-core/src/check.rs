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
/// is missing or conflicts with another). A front end whose names differ (the CLI's flags) shows
/// it with [`Refusal::named_by`]: the field and the fields `allowed` names are data, never text
/// to rewrite.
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
#[error("{}", self.named_by(&Fields))]
pub struct OutOfRange {
    /// The field at fault, as the library spells it (`t_end`, `c_min`, `length`, ...).
    pub field: &'static str,
    /// The value given; `None` when there is no number to show.
    pub value: Option<f64>,
    /// What is allowed, with its unit; the other fields it names are [`Piece`]s of their own.
    pub allowed: Allowed,
}

impl OutOfRange {
    /// An error for `field` = `value`, allowed `allowed`.
    pub fn new(field: &'static str, value: f64, allowed: impl Into<Allowed>) -> Self {
        OutOfRange {
            field,
            value: Some(value),
            allowed: allowed.into(),
        }
    }

    /// An error for `field` with no number to show.
    pub fn without_value(field: &'static str, allowed: impl Into<Allowed>) -> Self {
        OutOfRange {
            field,
            value: None,
            allowed: allowed.into(),
        }
    }

    /// The message with the field at fault called `name` instead (an index appended, `kb[2]`);
    /// the fields `allowed` names keep their library names.
    ///
    /// ```
    /// use halfcar_core::check::positive;
    /// let e = positive("kb", 0.0, "N/m").unwrap_err();
    /// assert_eq!(e.named("kb[2]").to_string(), "kb[2] = 0: allowed range is finite and > 0 N/m");
    /// ```
    pub fn named<'a>(&'a self, name: &'a str) -> impl fmt::Display + 'a {
        Head {
            error: self,
            head: name,
            names: &Fields,
        }
    }
}

impl Refusal for OutOfRange {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        let head = names.at_fault(self.field);
        let shown = Head {
            error: self,
            head: &head,
            names,
        };
        fmt::Display::fmt(&shown, f)
    }
}

struct Head<'a> {
    error: &'a OutOfRange,
    head: &'a str,
    names: &'a dyn FieldNames,
}

impl fmt::Display for Head<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let allowed = self.error.allowed.named_by(self.names);
        match self.error.value {
            Some(v) => write!(f, "{} = {}: allowed range is {allowed}", self.head, Num(v)),
            None => write!(f, "{}: allowed is {allowed}", self.head),
        }
    }
}

/// What a field allows, as text with the other fields it names kept apart, so that each front
/// end names them its own way: `<= t_end = 1 s` reads `<= t-end = 1 s` on the command line.
///
/// ```
/// use halfcar_core::check::{Allowed, Piece};
/// let a = Allowed::from("<= ").value_of("t_end").then(" = 1 s");
/// assert_eq!(a.to_string(), "<= t_end = 1 s");
/// assert_eq!(a.pieces()[1], Piece::Value("t_end"));
/// let b = Allowed::from("either ").setting("groups").then(" or ").setting("symmetric");
/// assert_eq!(b.to_string(), "either `groups` or `symmetric`");
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Allowed(Vec<Piece>);

/// A part of an [`Allowed`].
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Piece {
    /// Words, numbers and units, the same for every front end.
    Text(Cow<'static, str>),
    /// Another field whose value the text quotes (`t_end` in `<= t_end = 1 s`).
    Value(&'static str),
    /// Another setting, named as one to give or to leave out (`groups` in "either `groups` or
    /// `symmetric`").
    Setting(&'static str),
}

impl Allowed {
    /// `self` followed by the words `text`.
    pub fn then(mut self, text: impl Into<Cow<'static, str>>) -> Self {
        self.0.push(Piece::Text(text.into()));
        self
    }

    /// `self` followed by the name of the field `field`, whose value the text goes on to quote.
    pub fn value_of(mut self, field: &'static str) -> Self {
        self.0.push(Piece::Value(field));
        self
    }

    /// `self` followed by the name of the setting `field`.
    pub fn setting(mut self, field: &'static str) -> Self {
        self.0.push(Piece::Setting(field));
        self
    }

    /// The parts, in order.
    pub fn pieces(&self) -> &[Piece] {
        &self.0
    }

    /// The text with the fields named as `names` names them.
    ///
    /// ```
    /// use halfcar_core::check::{Allowed, Fields};
    /// let a = Allowed::from("> ").value_of("f_min_hz");
    /// assert_eq!(a.named_by(&Fields).to_string(), "> f_min_hz");
    /// ```
    pub fn named_by<'a>(&'a self, names: &'a dyn FieldNames) -> impl fmt::Display + 'a {
        struct Shown<'a>(&'a Allowed, &'a dyn FieldNames);
        impl fmt::Display for Shown<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                for piece in &self.0.0 {
                    match piece {
                        Piece::Text(t) => f.write_str(t)?,
                        Piece::Value(field) => f.write_str(&self.1.quoted(field))?,
                        Piece::Setting(field) => f.write_str(&self.1.setting(field))?,
                    }
                }
                Ok(())
            }
        }
        Shown(self, names)
    }
}

impl fmt::Display for Allowed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.named_by(&Fields), f)
    }
}

impl From<&'static str> for Allowed {
    fn from(text: &'static str) -> Self {
        Allowed(vec![Piece::Text(text.into())])
    }
}

impl From<String> for Allowed {
    fn from(text: String) -> Self {
        Allowed(vec![Piece::Text(text.into())])
    }
}

impl From<Cow<'static, str>> for Allowed {
    fn from(text: Cow<'static, str>) -> Self {
        Allowed(vec![Piece::Text(text)])
    }
}

/// How a front end names the fields of the library's settings in a message. The library's own
/// names are [`Fields`]; the CLI names each field by its flag, in one table.
pub trait FieldNames {
    /// The field at fault, first in its message (`dt` in `dt = 2: allowed range is ...`).
    fn at_fault(&self, field: &'static str) -> Cow<'static, str> {
        field.into()
    }

    /// Another field whose value a message quotes (`t_end` in `<= t_end = 1 s`).
    fn quoted(&self, field: &'static str) -> Cow<'static, str> {
        field.into()
    }

    /// Another setting, named as one to give or to leave out: `` `groups` ``.
    fn setting(&self, field: &'static str) -> Cow<'static, str> {
        format!("`{field}`").into()
    }
}

/// The fields named as the library's structs spell them: what every `Display` shows.
///
/// ```
/// use halfcar_core::check::{FieldNames, Fields};
/// assert_eq!(Fields.at_fault("t_end"), "t_end");
/// assert_eq!(Fields.setting("groups"), "`groups`");
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Fields;

impl FieldNames for Fields {}

/// An error whose message names fields of the library's settings: a front end shows it with
/// its own names for them, and `Display` with the library's ([`Fields`]).
///
/// ```
/// use std::borrow::Cow;
/// use halfcar_core::check::{FieldNames, Refusal, positive};
/// struct Upper;
/// impl FieldNames for Upper {
///     fn at_fault(&self, field: &'static str) -> Cow<'static, str> {
///         field.to_uppercase().into()
///     }
/// }
/// let e = positive("dt", 0.0, "s").unwrap_err();
/// assert_eq!(e.named_by(&Upper).to_string(), "DT = 0: allowed range is finite and > 0 s");
/// ```
pub trait Refusal {
    /// Writes the message, naming fields as `names` does.
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result;

    /// The message with fields named as `names` does.
    fn named_by<'a>(&'a self, names: &'a dyn FieldNames) -> NamedBy<'a, Self> {
        NamedBy { error: self, names }
    }
}

/// A [`Refusal`] shown with a front end's names ([`Refusal::named_by`]).
pub struct NamedBy<'a, E: ?Sized> {
    error: &'a E,
    names: &'a dyn FieldNames,
}

impl<E: Refusal + ?Sized> fmt::Display for NamedBy<'_, E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.error.describe(f, self.names)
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
    allowed: impl Into<Allowed>,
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
    allowed: impl Into<Allowed>,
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
