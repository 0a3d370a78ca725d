//! The grammar of `halfcar!`, into a typed [`Input`] that keeps the span of every token it read.
//!
//! ```text
//! expression form:  axles: [2.38, 0.79, -0.79, -2.38]
//! item form:        #[attrs]* vis struct Name { axles: [2.38, -2.38] }
//! ```
//!
//! The form is chosen by lookahead: attributes, a visibility or `struct` start the item form,
//! anything else is read as the expression form. Mistakes inside the layout that still leave its
//! shape readable (an unknown key, a non-number in the list, a stray token after it) are collected
//! in [`Layout::syntax`] and parsing goes on, so the user sees all of them in one compile and the
//! expansion still knows how many axles were meant.

use proc_macro2::{Delimiter, Literal, TokenStream, TokenTree};
use quote::{ToTokens, quote};
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Error, Ident, Lit, Token, Visibility, token};

use crate::attrs;
use crate::errors::Errors;

/// The syntax the messages quote.
pub const SYNTAX: &str =
    "`axles: [2.38, -2.38]` (positions in m from the centre of gravity, front positive)";

/// Everything the macro was given.
pub struct Input {
    /// Expression or item form, with the item's name and attributes.
    pub form: Form,
    /// The `axles: [...]` part; `Err` when its shape could not be read at all.
    pub layout: syn::Result<Layout>,
}

/// Which form the macro was invoked in.
pub enum Form {
    /// `halfcar!(axles: [...])`: a block expression evaluating to a model value.
    Expr,
    /// `halfcar! { #[attrs] pub struct Name { axles: [...] } }`: a nameable type.
    Item {
        /// Outer attributes (doc comments, derives, ...), passed through.
        attrs: Vec<Attribute>,
        /// Visibility of the struct, passed through.
        vis: Visibility,
        /// The struct's name.
        ident: Ident,
    },
}

/// The axle list as written.
pub struct Layout {
    /// The `[...]` around the list (for errors about the list as a whole).
    pub brackets: token::Bracket,
    /// One entry per comma-separated element; `None` for an element that is not a number.
    pub entries: Vec<Option<Axle>>,
    /// Recoverable syntax errors found while reading the layout.
    pub syntax: Option<Error>,
}

/// One axle position as written: an optional `-` and a float or integer literal.
pub struct Axle {
    /// The minus sign, if any.
    pub neg: Option<Token![-]>,
    /// The literal (`Lit::Float` or `Lit::Int`).
    pub lit: Lit,
    /// Its value, m (possibly infinite: `1e999`; checked in `validate`).
    pub value: f64,
}

impl ToTokens for Axle {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        self.neg.to_tokens(tokens);
        self.lit.to_tokens(tokens);
    }
}

impl Parse for Input {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        if input.peek(Token![#]) || input.peek(Token![pub]) || input.peek(Token![struct]) {
            parse_item(input)
        } else {
            Ok(Input {
                form: Form::Expr,
                layout: recover(input),
            })
        }
    }
}

/// `#[attrs]* vis struct Name { layout }`.
fn parse_item(input: ParseStream) -> syn::Result<Input> {
    const ITEM: &str = "`pub struct Name { axles: [2.38, -2.38] }`";
    let attrs = input.call(Attribute::parse_outer)?;
    let vis: Visibility = input.parse()?;
    if !input.peek(Token![struct]) {
        return Err(input.error(format!("expected `struct`: the item form is {ITEM}")));
    }
    input.parse::<Token![struct]>()?;
    if !input.peek(Ident) {
        return Err(input.error(format!(
            "expected the name of the struct: the item form is {ITEM}"
        )));
    }
    let ident: Ident = input.parse()?;
    if input.peek(Token![<]) {
        return Err(input.error(format!(
            "a half-car struct takes no generic parameters: the item form is {ITEM}"
        )));
    }
    if !input.peek(token::Brace) {
        return Err(input.error(format!(
            "expected `{{ axles: [...] }}` after the struct name: the item form is {ITEM}"
        )));
    }
    let mut clashes = Errors::default();
    let attrs = attrs::without_provided(attrs, &ident, &mut clashes);
    let content;
    syn::braced!(content in input);
    let layout = with_errors(recover(&content), clashes);
    if !input.is_empty() {
        let rest: TokenStream = input.parse()?;
        return Err(Error::new_spanned(
            rest,
            format!("unexpected tokens after the struct: `halfcar!` defines exactly one, {ITEM}"),
        ));
    }
    Ok(Input {
        form: Form::Item { attrs, vis, ident },
        layout,
    })
}

/// `layout` with `more` errors added: to its recoverable ones, or to the fatal one.
fn with_errors(layout: syn::Result<Layout>, more: Errors) -> syn::Result<Layout> {
    let Err(more) = more.finish(()) else {
        return layout;
    };
    match layout {
        Ok(mut layout) => {
            let mut all = Errors::from(layout.syntax.take());
            all.push(more);
            layout.syntax = all.finish(()).err();
            Ok(layout)
        }
        Err(mut fatal) => {
            fatal.combine(more);
            Err(fatal)
        }
    }
}

/// Parses a layout from all of `input`; on a fatal error, skips the rest so the enclosing parse
/// still succeeds and keeps the form.
fn recover(input: ParseStream) -> syn::Result<Layout> {
    let layout = input.parse::<Layout>();
    if layout.is_err() {
        let _rest: TokenStream = input.parse().expect("a token stream always parses");
    }
    layout
}

impl Parse for Layout {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut errors = Errors::default();
        if input.peek(token::Bracket) {
            let list = input.fork().parse::<TokenTree>()?;
            errors.push(Error::new_spanned(
                list,
                format!("missing key `axles:` before the list: expected {SYNTAX}"),
            ));
        } else if input.peek(Ident) {
            let key: Ident = input.parse()?;
            if key != "axles" {
                let hint = if key == "axle" {
                    " (did you mean `axles`?)"
                } else {
                    ""
                };
                errors.push(Error::new_spanned(
                    &key,
                    format!("unknown key `{key}`{hint}: the only key is `axles`, as in {SYNTAX}"),
                ));
            }
            if input.peek(Token![:]) {
                input.parse::<Token![:]>()?;
            } else if input.peek(token::Bracket) {
                errors.push(input.error(format!("expected `:` after `{key}`, as in {SYNTAX}")));
            } else {
                return Err(input.error(format!("expected `:` after `{key}`, as in {SYNTAX}")));
            }
        } else {
            return Err(input.error(format!("expected {SYNTAX}")));
        }

        if !input.peek(token::Bracket) {
            return Err(input.error(format!(
                "expected `[`: the axle positions are a bracketed list, as in {SYNTAX}"
            )));
        }
        let content;
        let brackets = syn::bracketed!(content in input);
        let list: TokenStream = content.parse()?;
        let entries = elements(list, &mut errors);

        if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
        }
        if !input.is_empty() {
            let rest: TokenStream = input.parse()?;
            let first = rest.clone().into_iter().next().map(|t| t.to_string());
            errors.push(Error::new_spanned(
                rest,
                format!(
                    "unexpected `{}` after the axle list: `halfcar!` takes exactly one {SYNTAX}",
                    first.unwrap_or_default()
                ),
            ));
        }
        Ok(Layout {
            brackets,
            entries,
            syntax: errors.finish(()).err(),
        })
    }
}

/// Splits the bracket contents at top-level commas (one trailing comma allowed) and reads each
/// element as a number, recording a spanned error for each one that is not.
fn elements(list: TokenStream, errors: &mut Errors) -> Vec<Option<Axle>> {
    let mut entries = Vec::new();
    let mut element: Vec<TokenTree> = Vec::new();
    let mut tokens = list.into_iter().peekable();
    while let Some(token) = tokens.next() {
        match token {
            TokenTree::Punct(p) if p.as_char() == ',' => {
                if element.is_empty() {
                    errors.push(Error::new_spanned(
                        &p,
                        format!("expected an axle position before `,`, as in {SYNTAX}"),
                    ));
                    entries.push(None);
                } else {
                    entries.push(number(&std::mem::take(&mut element), errors));
                }
            }
            other => element.push(other),
        }
        if tokens.peek().is_none() && !element.is_empty() {
            entries.push(number(&std::mem::take(&mut element), errors));
        }
    }
    entries
}

/// Reads `-? literal`, looking through the invisible groups that `macro_rules!` fragments add.
fn number(element: &[TokenTree], errors: &mut Errors) -> Option<Axle> {
    match element {
        [TokenTree::Group(g)] if g.delimiter() == Delimiter::None => {
            let inner: Vec<TokenTree> = g.stream().into_iter().collect();
            number(&inner, errors)
        }
        [TokenTree::Literal(lit)] => literal(None, lit, errors),
        [TokenTree::Punct(minus), TokenTree::Literal(lit)] if minus.as_char() == '-' => {
            literal(Some(Token![-](minus.span())), lit, errors)
        }
        _ => {
            let tokens: TokenStream = element.iter().cloned().collect();
            // A name (a const, a path, an expression over them) cannot be read by a proc macro,
            // which sees tokens, not values: say where a computed layout goes instead.
            let named = element.iter().any(|t| matches!(t, TokenTree::Ident(_)));
            let hint = if named {
                ": the macro folds the positions into the equations at compile time, so they \
                 must be written as numbers; for a layout computed or read at run time, use \
                 `halfcar_core::RuntimeModel::paper(&positions)`"
            } else {
                ""
            };
            errors.push(Error::new_spanned(
                &tokens,
                format!(
                    "expected an axle position (a number such as `2.38` or `-0.79`), found `{tokens}`{hint}"
                ),
            ));
            None
        }
    }
}

/// A float or integer literal, unsuffixed or `f64`, as an axle position.
fn literal(neg: Option<Token![-]>, token: &Literal, errors: &mut Errors) -> Option<Axle> {
    let lit = Lit::new(token.clone());
    let (parsed, suffix) = match &lit {
        Lit::Float(f) => (f.base10_parse::<f64>(), f.suffix()),
        Lit::Int(i) => (i.base10_parse::<f64>(), i.suffix()),
        _ => {
            errors.push(Error::new_spanned(
                quote!(#neg #lit),
                format!(
                    "expected an axle position (a number such as `2.38` or `-0.79`), found `{}`",
                    quote!(#neg #lit)
                ),
            ));
            return None;
        }
    };
    if !(suffix.is_empty() || suffix == "f64") {
        errors.push(Error::new_spanned(
            quote!(#neg #lit),
            format!("axle positions are `f64` metres: remove the suffix `{suffix}`"),
        ));
        return None;
    }
    match parsed {
        Ok(magnitude) => Some(Axle {
            value: if neg.is_some() { -magnitude } else { magnitude },
            neg,
            lit,
        }),
        Err(e) => {
            errors.push(e);
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(text: &str) -> Layout {
        match syn::parse_str::<Input>(text).expect("input parses").layout {
            Ok(layout) => layout,
            Err(e) => panic!("layout of {text:?} failed: {e}"),
        }
    }

    fn values(layout: &Layout) -> Vec<Option<f64>> {
        layout
            .entries
            .iter()
            .map(|e| e.as_ref().map(|a| a.value))
            .collect()
    }

    fn messages(error: &Error) -> Vec<String> {
        error.clone().into_iter().map(|e| e.to_string()).collect()
    }

    #[test]
    fn expression_form_reads_signed_floats_and_integers() {
        let l = layout("axles: [2.38, 0, -0.79, -2]");
        assert!(l.syntax.is_none());
        assert_eq!(values(&l), [Some(2.38), Some(0.0), Some(-0.79), Some(-2.0)]);
        let neg = l.entries[2].as_ref().unwrap();
        assert!(neg.neg.is_some());
        assert_eq!(neg.to_token_stream().to_string(), "- 0.79");
    }

    #[test]
    fn trailing_commas_and_f64_suffixes_are_accepted() {
        let l = layout("axles: [1.5f64, -1_000.25, 3e-1,],");
        assert!(l.syntax.is_none());
        assert_eq!(values(&l), [Some(1.5), Some(-1000.25), Some(0.3)]);
    }

    #[test]
    fn item_form_keeps_attributes_visibility_and_name() {
        let input = syn::parse_str::<Input>(
            "/// 8x8 carrier\n#[derive(Copy)] pub(crate) struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }",
        )
        .unwrap();
        let Form::Item { attrs, vis, ident } = &input.form else {
            panic!("expected the item form");
        };
        assert_eq!(ident, "Apc8x8");
        assert_eq!(attrs.len(), 2);
        assert!(attrs[0].path().is_ident("doc") && attrs[1].path().is_ident("derive"));
        assert!(matches!(vis, Visibility::Restricted(_)));
        assert_eq!(input.layout.unwrap().entries.len(), 4);
        let bare = syn::parse_str::<Input>("struct A { axles: [1, -1] }").unwrap();
        assert!(matches!(
            bare.form,
            Form::Item {
                vis: Visibility::Inherited,
                ..
            }
        ));
    }

    #[test]
    fn non_numbers_are_reported_each_and_counted() {
        let l = layout(r#"axles: [1.0, "a", x, -y, 2.0f32, 2 + 1]"#);
        assert_eq!(values(&l), [Some(1.0), None, None, None, None, None]);
        let m = messages(l.syntax.as_ref().unwrap());
        assert_eq!(m.len(), 5, "{m:?}");
        assert!(m[0].contains("found `\"a\"`"), "{}", m[0]);
        assert!(m[1].contains("found `x`"), "{}", m[1]);
        assert!(m[3].contains("remove the suffix `f32`"), "{}", m[3]);
        assert!(m[4].contains("found `2 + 1`"), "{}", m[4]);
    }

    #[test]
    fn overflowing_literals_parse_to_infinity_for_validate_to_reject() {
        let l = layout("axles: [1e999, -1e999]");
        assert_eq!(values(&l), [Some(f64::INFINITY), Some(f64::NEG_INFINITY)]);
    }

    #[test]
    fn recoverable_key_and_trailing_mistakes_keep_the_list() {
        for (text, needle) in [
            ("axle: [1.0, -1.0]", "did you mean `axles`"),
            ("wheels: [1.0, -1.0]", "unknown key `wheels`"),
            ("[1.0, -1.0]", "missing key `axles:`"),
            ("axles [1.0, -1.0]", "expected `:` after `axles`"),
            (
                "axles: [1.0, -1.0] junk",
                "unexpected `junk` after the axle list",
            ),
            ("axles: [1.0, -1.0], axles: [2.0]", "unexpected `axles`"),
            ("axles: [1.0,, -1.0]", "before `,`"),
        ] {
            let l = layout(text);
            let m = messages(l.syntax.as_ref().expect(text));
            assert!(m.iter().any(|m| m.contains(needle)), "{text}: {m:?}");
            assert!(values(&l).contains(&Some(-1.0)), "{text}");
        }
    }

    #[test]
    fn unreadable_shapes_are_fatal_but_keep_the_form() {
        for (text, needle) in [
            ("", "expected `axles: [2.38, -2.38]`"),
            ("axles: 2.38, -2.38", "expected `[`"),
            ("axles: (2.38, -2.38)", "expected `[`"),
            ("axles 2.38", "expected `:`"),
            ("enum A { axles: [1, -1] }", "expected `axles"),
            ("pub struct A { }", "expected `axles"),
        ] {
            let input = syn::parse_str::<Input>(text).expect(text);
            let e = input.layout.err().expect(text);
            assert!(e.to_string().contains(needle), "{text}: {e}");
        }
        let item = syn::parse_str::<Input>("pub struct A { axles 1 }").unwrap();
        assert!(matches!(item.form, Form::Item { .. }) && item.layout.is_err());
    }

    #[test]
    fn malformed_item_headers_are_fatal() {
        for (text, needle) in [
            ("pub enum A { axles: [1, -1] }", "expected `struct`"),
            ("pub struct { axles: [1, -1] }", "expected the name"),
            (
                "pub struct A<T> { axles: [1, -1] }",
                "no generic parameters",
            ),
            (
                "pub struct A(axles: [1, -1])",
                "expected `{ axles: [...] }`",
            ),
            (
                "pub struct A { axles: [1, -1] } struct B",
                "unexpected tokens after the struct",
            ),
        ] {
            let e = syn::parse_str::<Input>(text).err().expect(text);
            assert!(e.to_string().contains(needle), "{text}: {e}");
        }
    }
}
