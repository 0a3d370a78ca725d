//! An accumulator of `syn::Error`s, so one compile reports every mistake at its own token.

/// Errors found so far, combined with [`syn::Error::combine`].
#[derive(Default)]
pub struct Errors(Option<syn::Error>);

impl Errors {
    /// Records one more error.
    pub fn push(&mut self, error: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(error),
            None => self.0 = Some(error),
        }
    }

    /// `Ok(value)` if nothing was recorded, else every recorded error.
    pub fn finish<T>(self, value: T) -> syn::Result<T> {
        match self.0 {
            Some(all) => Err(all),
            None => Ok(value),
        }
    }
}

impl From<Option<syn::Error>> for Errors {
    fn from(error: Option<syn::Error>) -> Self {
        Errors(error)
    }
}
