//! The item form's outer attributes. They are passed through to the struct, except derives of
//! the traits the macro implements itself: those would fail as conflicting implementations
//! (E0119) naming the hidden `FixedParams<N>` field, so they are refused at their own token
//! instead, with what the macro provides.

use quote::quote;
use syn::punctuated::Punctuated;
use syn::{Attribute, Error, Ident, Meta, Path, Token};

use crate::errors::Errors;

/// The traits every generated struct already has: `Clone`, `Debug` and `PartialEq` derived, and
/// `Default` implemented with the paper's parameters.
const PROVIDED: [&str; 4] = ["Clone", "Debug", "PartialEq", "Default"];

/// `attrs` without the derives of [`PROVIDED`] traits; each one removed is an error at its path.
pub fn without_provided(
    attrs: Vec<Attribute>,
    ident: &Ident,
    errors: &mut Errors,
) -> Vec<Attribute> {
    attrs
        .into_iter()
        .filter_map(|mut attr| {
            let Meta::List(list) = &mut attr.meta else {
                return Some(attr);
            };
            if !list.path.is_ident("derive") {
                return Some(attr);
            }
            // A derive list that does not parse is the compiler's to report, as written.
            let Ok(paths) = list.parse_args_with(Punctuated::<Path, Token![,]>::parse_terminated)
            else {
                return Some(attr);
            };
            let mut kept: Vec<&Path> = Vec::new();
            for path in &paths {
                let name = path.segments.last().map(|s| s.ident.to_string());
                match name.as_deref() {
                    Some(name) if PROVIDED.contains(&name) => errors.push(Error::new_spanned(
                        path,
                        format!(
                            "`halfcar!` already implements `{name}` for `{ident}` (it derives \
                             Clone, Debug and PartialEq, and implements Default with the paper's \
                             parameters): remove `{name}` from this derive"
                        ),
                    )),
                    _ => kept.push(path),
                }
            }
            if kept.is_empty() {
                return None;
            }
            list.tokens = quote!(#(#kept),*);
            Some(attr)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(attrs: &str) -> (Vec<String>, Option<String>) {
        let item: syn::ItemStruct = syn::parse_str(&format!("{attrs} struct Car;")).unwrap();
        let mut errors = Errors::default();
        let kept = without_provided(item.attrs, &item.ident, &mut errors);
        let kept = kept.iter().map(|a| quote!(#a).to_string()).collect();
        (kept, errors.finish(()).err().map(|e| e.to_string()))
    }

    #[test]
    fn derives_of_provided_traits_are_refused_and_the_rest_kept() {
        let (kept, error) =
            check("/// docs\n#[derive(Clone, Copy, ::core::hash::Hash)] #[derive(Default)]");
        assert_eq!(
            kept,
            [
                "# [doc = \" docs\"]",
                "# [derive (Copy , :: core :: hash :: Hash)]"
            ]
        );
        let error = error.unwrap();
        assert!(
            error.contains("already implements `Clone` for `Car`"),
            "{error}"
        );
        assert!(error.contains("remove `Clone` from this derive"), "{error}");
    }

    #[test]
    fn attributes_without_provided_derives_pass_unchanged() {
        let (kept, error) = check("#[derive(Copy)] #[allow(dead_code)]");
        assert_eq!(kept, ["# [derive (Copy)]", "# [allow (dead_code)]"]);
        assert!(error.is_none());
    }
}
