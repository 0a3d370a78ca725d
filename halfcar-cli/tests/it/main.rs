//! Process-level tests of the `halfcar` binary: every command as a user runs it, its files, its
//! refusals (`docs/errors.md` is rendered from these cases) and its behaviour under signals and
//! closed pipes. One test binary, one module per concern.

mod initial;
mod support;
mod validity;
