//! halfcar-paper's tests, one binary: the claims and the physics behind them.

mod claims;
mod resolution;
