//! Semantic checks of a parsed [`Layout`]: 2 to [`MAX_AXLES`] finite, distinct positions, strictly
//! decreasing from front to rear. The same rules as `halfcar_core::check_layout`, reported at
//! compile time at the offending token, all of them at once.

use quote::ToTokens;
use syn::Error;

use crate::errors::Errors;
use crate::parse::{Layout, SYNTAX};

pub use halfcar_equations::MAX_AXLES;

/// The positions (m) of a valid layout, or every reason it is not one.
pub fn check(layout: &Layout) -> syn::Result<Vec<f64>> {
    let mut errors = Errors::from(layout.syntax.clone());
    let list = layout.brackets.span.join();
    match layout.entries.len() {
        0 => errors.push(Error::new(
            list,
            format!("empty axle list: a half-car needs at least 2 axles, as in {SYNTAX}"),
        )),
        1 => errors.push(Error::new(
            list,
            format!(
                "one axle leaves the pitch of the hull unrestrained: give at least 2, as in {SYNTAX}"
            ),
        )),
        n if n > MAX_AXLES => {
            let excess: proc_macro2::TokenStream = layout.entries[MAX_AXLES..]
                .iter()
                .flatten()
                .map(ToTokens::to_token_stream)
                .collect();
            let message = format!("too many axles: {n} given, at most {MAX_AXLES} allowed");
            errors.push(if excess.is_empty() {
                Error::new(list, message)
            } else {
                Error::new_spanned(excess, message)
            });
        }
        _ => {}
    }

    // Ordering is checked between neighbours among the readable, finite positions.
    let mut previous: Option<(usize, f64)> = None;
    for (index, axle) in layout.entries.iter().enumerate() {
        let Some(axle) = axle else { continue };
        let value = axle.value;
        if !value.is_finite() {
            errors.push(Error::new_spanned(
                axle,
                format!(
                    "axle {} at `{}` is not a finite number (it overflows f64): expected a distance in m from the centre of gravity",
                    index + 1,
                    axle.to_token_stream().to_string().replace(' ', "")
                ),
            ));
            continue;
        }
        if value == 0.0 && written_nonzero(&axle.to_token_stream().to_string()) {
            errors.push(Error::new_spanned(
                axle,
                format!(
                    "axle {} at `{}` rounds to 0 in f64 (it underflows): expected a distance in m from the centre of gravity, 0 for an axle at it",
                    index + 1,
                    axle.to_token_stream().to_string().replace(' ', "")
                ),
            ));
            continue;
        }
        if let Some((before, prev)) = previous {
            if value == prev {
                errors.push(Error::new_spanned(
                    axle,
                    format!(
                        "duplicate axle position: axle {} at {value} m is where axle {} is; expected distinct positions",
                        index + 1,
                        before + 1
                    ),
                ));
            } else if value > prev {
                errors.push(Error::new_spanned(
                    axle,
                    format!(
                        "axle {} at {value} m is ahead of axle {} at {prev} m: expected positions strictly decreasing from front (+) to rear (-), as in {SYNTAX}",
                        index + 1,
                        before + 1
                    ),
                ));
            }
        }
        previous = Some((index, value));
    }

    // `-0` is the centre of gravity as `0` is: adding +0 drops the sign, so POSITIONS and the
    // equations' text never show a `-0`.
    let positions = layout
        .entries
        .iter()
        .flatten()
        .map(|a| a.value + 0.0)
        .collect();
    errors.finish(positions)
}

/// Whether a literal's digits (before any exponent) are not all zeros: `1e-400` is written
/// non-zero even where it is 0 in f64.
fn written_nonzero(literal: &str) -> bool {
    let digits = literal.split(['e', 'E']).next().unwrap_or("");
    digits.chars().any(|c| ('1'..='9').contains(&c))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse::Input;

    fn checked(text: &str) -> Result<Vec<f64>, Vec<String>> {
        let layout = syn::parse_str::<Input>(text).unwrap().layout.unwrap();
        check(&layout).map_err(|e| e.into_iter().map(|e| e.to_string()).collect())
    }

    #[test]
    fn paper_layouts_pass_unchanged() {
        assert_eq!(checked("axles: [2.38, -2.38]").unwrap(), [2.38, -2.38]);
        assert_eq!(
            checked("axles: [2.38, 0, -2.38]").unwrap(),
            [2.38, 0.0, -2.38]
        );
        assert_eq!(
            checked("axles: [2.38, 0.79, -0.79, -2.38]").unwrap(),
            [2.38, 0.79, -0.79, -2.38]
        );
        // Both ends may be on one side of the centre of gravity.
        assert_eq!(checked("axles: [-1, -2]").unwrap(), [-1.0, -2.0]);
    }

    #[test]
    fn counts_outside_2_to_64_are_rejected() {
        assert!(checked("axles: []").unwrap_err()[0].starts_with("empty axle list"));
        assert!(checked("axles: [1.0]").unwrap_err()[0].contains("pitch of the hull unrestrained"));
        let list = |n: usize| {
            let v: Vec<String> = (0..n).map(|i| format!("{}.5", 100 - i as i64)).collect();
            format!("axles: [{}]", v.join(", "))
        };
        assert_eq!(checked(&list(64)).unwrap().len(), 64);
        assert_eq!(
            checked(&list(65)).unwrap_err(),
            ["too many axles: 65 given, at most 64 allowed"]
        );
    }

    #[test]
    fn non_finite_duplicate_and_unsorted_positions_are_each_reported() {
        let e = checked("axles: [1e999, 2.0, 2.0, 3.0, 1.0, -1e999]").unwrap_err();
        assert_eq!(e.len(), 4, "{e:?}");
        assert!(
            e[0].starts_with("axle 1 at `1e999` is not a finite number"),
            "{}",
            e[0]
        );
        assert!(e[1].starts_with("duplicate axle position: axle 3 at 2 m is where axle 2 is"));
        assert!(
            e[2].starts_with("axle 4 at 3 m is ahead of axle 3 at 2 m"),
            "{}",
            e[2]
        );
        assert!(
            e[3].starts_with("axle 6 at `-1e999` is not a finite number"),
            "{}",
            e[3]
        );
        // +0 and -0 are one position.
        assert!(checked("axles: [0.0, -0.0]").unwrap_err()[0].starts_with("duplicate"));
    }

    #[test]
    fn a_literal_that_underflows_is_refused_and_minus_zero_is_zero() {
        let e = checked("axles: [1.0, 1e-400, -1.0]").unwrap_err();
        assert_eq!(e.len(), 1, "{e:?}");
        assert!(
            e[0].starts_with("axle 2 at `1e-400` rounds to 0 in f64"),
            "{}",
            e[0]
        );
        assert!(checked("axles: [1.0, -1e-400, -1.0]").is_err());
        // Zero as written, in any spelling, is the centre of gravity, with no sign.
        for zero in ["0", "0.0", "-0", "-0.0", "0e5", "00.000"] {
            let p = checked(&format!("axles: [1.0, {zero}, -1.0]")).unwrap();
            assert!(p[1] == 0.0 && p[1].is_sign_positive(), "{zero}: {p:?}");
        }
        // Small but representable positions stay.
        assert_eq!(checked("axles: [1e-300, -1.0]").unwrap()[0], 1e-300);
    }

    #[test]
    fn syntax_errors_come_first_and_do_not_hide_the_others() {
        let e = checked(r#"axle: ["a", 1.0, 2.0]"#).unwrap_err();
        assert_eq!(e.len(), 3, "{e:?}");
        assert!(e[0].starts_with("unknown key `axle`"));
        assert!(e[1].contains("found `\"a\"`"));
        assert!(e[2].starts_with("axle 3 at 2 m is ahead of axle 2 at 1 m"));
    }
}
