//! Many scenarios of one generated layout advanced together, one per SIMD lane.
//!
//! A sweep (speeds, damping sets, the optimiser's candidates) runs the same equations of motion
//! many times. [`simulate_lanes`] steps `L` of them at once: the state holds [`Lanes<L>`] instead
//! of `f64` (lane `j` is scenario `j`), and the right-hand side is the very code that `halfcar!`
//! generates for `Model::derivative`, instantiated for `Lanes<L>` ([`LaneModel`]), so one
//! multiply works on `L` vehicles.
//!
//! Each lane keeps its own parameters, road and speed. The classic RK4 step is the one of
//! [`simulate`](crate::simulate), split at the breakpoints of *every* lane: a lane whose own road
//! is smooth at a split sees two shorter steps there instead of one (a difference at the level of
//! the method's local error, ~h⁵). Lanes that share their breakpoints (a damping sweep at one
//! speed) get the numbers of [`simulate`](crate::simulate) exactly.
//!
//! ```
//! use halfcar_core::batch::{Scenario, simulate_lanes};
//! use halfcar_core::{Channel, Metrics, Model, Paper8x8, SimOptions, road::Step};
//! let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
//! let soft = Paper8x8::paper();
//! let mut firm = Paper8x8::paper();
//! firm.set_damping(&[40_000.0; 4]).unwrap();
//! let lanes = [Scenario { model: &soft, road: &road, speed: 10.0 }, Scenario { model: &firm, road: &road, speed: 10.0 }];
//! let opts = SimOptions { t_end: 3.0, ..SimOptions::default() };
//! let mut out = [Metrics::default(), Metrics::default()];
//! simulate_lanes(lanes, &opts, &mut out).unwrap();
//! assert!(out[1].channel(Channel::Bounce).unwrap().max < out[0].channel(Channel::Bounce).unwrap().max);
//! ```

//!
//! The module is split by concept: the number type [`Lanes`] and [`Lane`] (a leaf module of the
//! crate, re-exported here), the model contract [`LaneModel`] (beside [`Model`](crate::Model)),
//! the API ([`Scenario`], [`simulate_lanes`], and [`sweep`] over any number of scenarios), the
//! observers ([`LaneSample`], [`LaneObserver`],
//! [`LanePeaks`]) and the engine that steps them.

mod engine;
mod observer;
mod peaks;
mod run;
mod scenario;
mod sweep;

// Named by the generated `LaneModel` impls (through `__private`), not by users.
#[doc(hidden)]
pub use crate::fixed::Coefficients;
pub use crate::lanes::{Lane, Lanes};
pub use crate::model::LaneModel;
pub use crate::runtime::RuntimeCoefficients;
pub use observer::{LaneObserver, LaneSample};
pub use peaks::LanePeaks;
pub use peaks::Peaks;
pub use run::simulate_lanes;
pub use scenario::Scenario;
#[cfg(feature = "rayon")]
pub use sweep::par_sweep;
pub use sweep::{SWEEP_LANES, sweep};

#[cfg(test)]
mod tests;
