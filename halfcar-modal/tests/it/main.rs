//! Integration tests of `halfcar-modal`: modes, frequency responses, random-road responses and the
//! damping optimiser against independent references. One test binary, one module per concern.
