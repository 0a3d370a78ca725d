//! How halfcar writes a number in every message, table and CSV: the shortest text that reads
//! back as the same `f64`, in plain decimals from 1e-3 to 1e6 and in exponent form outside.
//! A leaf: errors, checks and reports all format through it.

use core::fmt;

/// A number as halfcar writes it in every text output (messages, CSV, Markdown, summaries,
/// plot labels): plain decimals for `1e-3 <= |v| < 1e6` (`0.001`, `-2.38`, `125000`), exponent
/// form outside (`1e-4`, `2.5e20`), so that no cell spells out a row of zeros and no message
/// three hundred digits. `Num(v)` writes the shortest text that reads back as exactly `v` (what
/// CSV data needs); [`Num::sig`] rounds first, for reports. JSON keeps its own full-precision
/// numbers.
///
/// ```
/// use halfcar_core::error::Num;
/// assert_eq!(Num(0.001).to_string(), "0.001");
/// assert_eq!(Num(-2.38).to_string(), "-2.38");
/// assert_eq!(Num(125_000.0).to_string(), "125000");
/// assert_eq!(Num(2.7777777777777777).to_string(), "2.7777777777777777"); // round-trips
/// assert_eq!(Num(2.5e-4).to_string(), "2.5e-4");
/// assert_eq!(Num(1e6).to_string(), "1e6");
/// assert_eq!(Num(1e-300).to_string(), "1e-300");
/// assert_eq!(Num(0.0).to_string(), "0");
/// assert_eq!(Num(f64::NAN).to_string(), "NaN");
/// let v = 0.1 + 0.2;
/// assert_eq!(Num(v).to_string().parse::<f64>().unwrap(), v);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl Num {
    /// The smallest magnitude written in plain decimals.
    pub const PLAIN_MIN: f64 = 1e-3;
    /// The magnitude from which numbers are written in exponent form.
    pub const PLAIN_MAX: f64 = 1e6;

    /// `value` rounded to `digits` significant digits, for figures in messages and reports
    /// (written as [`Num`] writes every number; trailing zeros are not written).
    ///
    /// ```
    /// use halfcar_core::error::Num;
    /// assert_eq!(Num::sig(0.067875123, 4).to_string(), "0.06788");
    /// assert_eq!(Num::sig(11.11111111111111, 3).to_string(), "11.1");
    /// assert_eq!(Num::sig(0.000123456, 3).to_string(), "1.23e-4");
    /// assert_eq!(Num::sig(125_000.0, 4).to_string(), "125000");
    /// assert_eq!(Num::sig(7.502561280000009e-15, 4).to_string(), "7.503e-15");
    /// ```
    pub fn sig(value: f64, digits: usize) -> Num {
        let text = format!("{:.*e}", digits.max(1) - 1, value);
        Num(text.parse().unwrap_or(value))
    }

    /// `value` with `decimals` decimals, as a report's column or sentence reads best (`1.000 s`,
    /// `-40 %`), below [`Num::PLAIN_MAX`] in magnitude; beyond, [`Num::sig`] to 4 digits
    /// (`{:.0}` of 1e300 is three hundred digits).
    ///
    /// ```
    /// use halfcar_core::error::Num;
    /// assert_eq!(Num::fixed(1.0, 3), "1.000");
    /// assert_eq!(Num::fixed(-40.4, 0), "-40");
    /// assert_eq!(Num::fixed(-4.2e12, 0), "-4.2e12");
    /// assert_eq!(Num::fixed(f64::INFINITY, 1), "inf");
    /// ```
    pub fn fixed(value: f64, decimals: usize) -> String {
        if value.abs() < Num::PLAIN_MAX {
            format!("{value:.decimals$}")
        } else {
            Num::sig(value, 4).to_string()
        }
    }
}

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (Num::PLAIN_MIN..Num::PLAIN_MAX).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}
