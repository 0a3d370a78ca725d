//! Integration tests of `halfcar-core`, as a user's crate sees it: the generated models against the
//! runtime model and exact solutions, roads, integrators, responses. One test binary (one link),
//! one module per concern.

mod equilibrium;
mod validity;
