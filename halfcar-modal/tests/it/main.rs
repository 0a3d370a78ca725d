//! Integration tests of `halfcar-modal`: modes, frequency responses, random-road responses and the
//! damping optimiser against independent references. One test binary, one module per concern.

mod modes;
mod optimise;
mod optimise_rms;
mod random;
