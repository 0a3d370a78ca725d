//! Integration tests of `halfcar-core`, as a user's crate sees it: the generated models against the
//! runtime model and exact solutions, roads, integrators, responses, physics invariants. One test
//! binary (one link), one module per concern.

mod alloc_free;
mod definitions;
mod equilibrium;
mod integrate;
mod layout_gen;
// Generated text, checked against its generator byte for byte: rustfmt must leave it alone.
#[macro_use]
#[rustfmt::skip]
mod layouts;
// After `layouts`: it uses `with_generated!`, which is in scope only below its module.
mod equations;
mod lcg;
mod macro_expand;
mod nonlinear;
mod numeric;
mod properties;
mod rel;
mod ride;
mod road_builders;
mod roads;
mod shock_limit;
mod validity;
