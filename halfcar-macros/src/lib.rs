//! # halfcar-macros
//!
//! The `halfcar!` procedural macro: the equations of motion of an N-axle half-car (de Carvalho et
//! al., CNMAC 2017, eqs. 1-3) unrolled at compile time for one axle layout. Use it through
//! `halfcar_core`, which re-exports it and provides the runtime it names.
//!
//! ```text
//! let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);       // a value of a hidden type
//! halfcar! { /// docs
//!            pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] } }   // a nameable type
//! ```
//!
//! Pipeline: `parse` (grammar into a `Layout` with spans) -> `validate` (2..=64 finite,
//! distinct, strictly decreasing positions) -> `expand` (tokens), with the equations held once in
//! `equations` and rendered both to code and to the text of the generated `equations()`. Every
//! mistake becomes a `compile_error!` at its token, next to a well-typed stand-in model so that no
//! secondary errors follow.

mod equations;
mod errors;
mod expand;
mod parse;
mod validate;

use proc_macro::TokenStream;

/// Generates a half-car model for one axle layout, with its equations of motion unrolled.
///
/// Positions are in m from the hull's centre of gravity, front positive, listed front to rear
/// (strictly decreasing), 2 to 64 of them; each is a float or integer literal with an optional
/// `-` (`2.38`, `-0.79`, `0`), and a trailing comma is allowed.
///
/// **Expression form**, a value of a hidden struct with the parameters of Table 1:
///
/// ```text
/// let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);
/// ```
///
/// **Item form**, a struct you can name; outer attributes (doc comments, extra derives) and the
/// visibility are passed through, and `Clone`, `Debug` and `PartialEq` are always derived:
///
/// ```text
/// halfcar! {
///     /// An 8x8 carrier.
///     #[derive(Copy)]
///     pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
/// }
/// ```
///
/// The struct gets `AXLES`, `POSITIONS`, `STATES` and `DOFS` constants; `paper()`, `new()`,
/// `with_params(&Params)`, `fixed_params()`, `mass_matrix()`, `damping_matrix()`,
/// `stiffness_matrix()`, `road_matrix()` (fixed-size copies of `Model::matrices`) and
/// `equations()` (the text of the generated equations); `Default`; and `halfcar_core::Model`, with
/// `State = [f64; 2(N+2)]`, `Wheels<T> = [T; N]` and a straight-line `derivative`.
///
/// A mistake in the invocation is a compile error at the offending token; next to it the macro
/// still emits a model of the same number of axles, so code that uses it shows no further errors.
#[proc_macro]
pub fn halfcar(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as parse::Input);
    let checked = input
        .layout
        .as_ref()
        .map_err(Clone::clone)
        .and_then(validate::check);
    match checked {
        Ok(positions) => expand::model(&input.form, &positions),
        Err(errors) => {
            let written = input.layout.as_ref().map_or(0, |l| l.entries.len());
            let axles = if (2..=validate::MAX_AXLES).contains(&written) {
                written
            } else {
                2
            };
            expand::fallback(&input.form, axles, &errors)
        }
    }
    .into()
}
