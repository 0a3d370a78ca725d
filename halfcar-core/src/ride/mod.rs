//! Ride quality and road holding: ISO 2631-1 weighted acceleration, VDV, MTVV and comfort
//! reactions; absorbed power and the ride-limited speed; the NRMM shock measure and the
//! shock-limited speed per obstacle height; dynamic tyre loads, wheel lift-off and
//! suspension working space; the warnings where these numbers do not hold; and Welch PSD
//! estimates.
//!
//! Everything reads the histories of a simulation ([`RideRecorder`] keeps them as it runs) or,
//! for frequency-domain analyses, the weightings' transfer functions ([`Weighting::response`],
//! [`absorbed_power_gain`]).
//!
//! ```
//! use halfcar_core::ride::{comfort_verdict, WK};
//! let a_w = 0.4 * WK.magnitude(5.0); // 0.4 m/s² RMS at 5 Hz
//! assert_eq!(comfort_verdict(a_w), "a little uncomfortable");
//! ```

mod absorbed;
mod butterworth;
mod crossing;
pub(crate) mod fft;
mod filter;
mod holding;
mod iso2631;
mod psd;
mod record;
mod shock;
mod shock_limit;
mod warnings;

pub use absorbed::{
    FT_PER_M, RIDE_LIMIT_W, absorbed_power, absorbed_power_filter, absorbed_power_gain,
    absorbed_power_of_psd, absorbed_power_response, ride_limited_speed, trapezoid,
};
pub use butterworth::{BUTTERWORTH_ORDER, Butterworth, FilterError};
pub use crossing::{Bound, Crossing, bisections, first_crossing, speed_grid};
pub use filter::{Biquad, Cascade, Section};
pub use holding::{AxleHolding, GRAVITY, HoldingStats, static_loads};
pub use iso2631::{
    ComfortBand, Exposure, MTVV_WINDOW, PITCH_FACTOR, WD, WE, WK, Weighting, comfort_bands,
    comfort_verdict, exposure,
};
pub use psd::{Psd, welch};
pub use record::{RideMetrics, RideRecorder};
pub use shock::{ShockMeter, ShockPeak};
pub use shock_limit::{
    CRG_HEIGHTS, SHOCK_CUTOFF_HZ, SHOCK_LIMIT_G, SHOCK_SETTLE, ShockError, ShockLimit,
    ShockOptions, ShockRun, max_obstacle_height, shock_limits, shock_run,
};
pub use warnings::{CREST_FACTOR_LIMIT, RideWarning};
