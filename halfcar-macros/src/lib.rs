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
//! Pipeline: [`parse`] (grammar into a `Layout` with spans) -> [`validate`] (2..=64 finite,
//! distinct, strictly decreasing positions) -> [`expand`] (tokens), with the equations held once in
//! [`equations`] and rendered both to code and to the text of the generated `equations()`. Every
//! mistake becomes a `compile_error!` at its token, next to a well-typed stand-in model so that no
//! secondary errors follow.

mod equations;
mod errors;
mod expand;
mod parse;
mod validate;

use proc_macro::TokenStream;

/// Generates a half-car model for one axle layout; see the `halfcar_core` documentation.
///
/// Expression form, `halfcar!(axles: [2.38, -2.38])`: a value of a hidden struct with the
/// parameters of Table 1. Item form, `halfcar! { #[attrs] pub struct Name { axles: [..] } }`: a
/// struct named `Name`. Positions are m from the centre of gravity, front positive, listed front
/// to rear.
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
