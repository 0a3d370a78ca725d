//! # halfcar-macros
//!
//! The `halfcar!` procedural macro: the equations of motion of an N-axle half-car (de Carvalho et
//! al., CNMAC 2017, eqs. 1-3) unrolled at compile time for one axle layout. Use it through
//! `halfcar_core::halfcar!`, a `macro_rules!` wrapper that hands this crate's
//! `halfcar_impl!` the `$crate` path of the runtime it names, so that the macro works however
//! the user reached `halfcar_core` (a renamed dependency, a facade crate).
//!
//! ```text
//! let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);       // a value of a hidden type
//! halfcar! { /// docs
//!            pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] } }   // a nameable type
//! ```
//!
//! Pipeline: `parse` (grammar into a `Layout` with spans) -> `validate` (2..=64 finite,
//! distinct, strictly decreasing positions) -> `expand` (tokens), with the equations held once as
//! the IR of the `halfcar-equations` crate and rendered both to code (`equations`) and to the text
//! of the generated `equations()` (that crate's, which `halfcar_core` uses for the runtime model). Every
//! mistake becomes a `compile_error!` at its token, next to a well-typed stand-in model so that no
//! secondary errors follow.

mod attrs;
mod equations;
mod errors;
mod expand;
mod parse;
mod validate;

use proc_macro::TokenStream;

/// The procedural half of `halfcar_core::halfcar!`, which calls it as
/// `halfcar_impl! { $crate; <the user's input> }`: the path before the `;` names the runtime
/// crate however the user reached it (renamed in `Cargo.toml`, or re-exported by a facade
/// crate), and every runtime item of the expansion is named through it. Not for direct use: the
/// grammar, the generated items and the errors are documented on `halfcar_core::halfcar!`.
#[doc(hidden)]
#[proc_macro]
pub fn halfcar_impl(input: TokenStream) -> TokenStream {
    let (krate, input) = match split_path(input.into()) {
        Ok(split) => split,
        Err(e) => return e.to_compile_error().into(),
    };
    let input = match syn::parse2::<parse::Input>(input) {
        Ok(input) => input,
        Err(e) => return e.to_compile_error().into(),
    };
    let checked = input
        .layout
        .as_ref()
        .map_err(Clone::clone)
        .and_then(validate::check);
    match checked {
        Ok(positions) => expand::model(&krate, &input.form, &positions),
        Err(errors) => {
            let written = input.layout.as_ref().map_or(0, |l| l.entries.len());
            let axles = if (2..=validate::MAX_AXLES).contains(&written) {
                written
            } else {
                2
            };
            expand::fallback(&krate, &input.form, axles, &errors)
        }
    }
    .into()
}

/// `path ; rest` into the path of the runtime crate and the rest.
fn split_path(
    input: proc_macro2::TokenStream,
) -> syn::Result<(proc_macro2::TokenStream, proc_macro2::TokenStream)> {
    let mut tokens = input.into_iter();
    let mut path = proc_macro2::TokenStream::new();
    for token in tokens.by_ref() {
        match &token {
            proc_macro2::TokenTree::Punct(p) if p.as_char() == ';' => {
                return Ok((path, tokens.collect()));
            }
            _ => path.extend([token]),
        }
    }
    Err(syn::Error::new(
        proc_macro2::Span::call_site(),
        "halfcar_impl! is called by halfcar_core::halfcar! as `halfcar_impl! { $crate; ... }`: use `halfcar_core::halfcar!`",
    ))
}
