//! placeholder
use proc_macro::TokenStream;
#[proc_macro]
pub fn halfcar(_input: TokenStream) -> TokenStream {
    "compile_error!(\"todo\")".parse().unwrap()
}
