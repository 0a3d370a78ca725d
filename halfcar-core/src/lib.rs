//! # halfcar-core
//!
//! The runtime of halfcar: ride dynamics of a longitudinal half-car with N axles (de Carvalho et
//! al., CNMAC 2017, eqs. 1-6). A rigid hull (bounce `Zb`, pitch `θ`) rides on N independent
//! passive suspensions (spring `Kb_i`, damper `Cb_i`) and wheels (mass `mw_i`, tyre spring
//! `Kw_i`) at distances `l_i` from its centre of gravity (front positive):
//!
//! ```text
//! F_i      = Kb_i (Zb + l_i θ - Zw_i) + Cb_i (Zb' + l_i θ' - Zw_i')
//! mb  Zb'' = -Σ F_i
//! Iy  θ''  = -Σ l_i F_i
//! mw_i Zw_i'' = F_i - Kw_i (Zw_i - z_ri),    z_ri(t) = z_r1(t - (l_1 - l_i)/v)
//! ```
//!
//! ## Where to start
//!
//! 1. **A model.** [`halfcar!`] for a layout known when you compile (its equations unrolled),
//!    [`RuntimeModel`] for one computed or read at run time (any N up to [`MAX_AXLES`]), or
//!    the paper's [`Paper4x4`], [`Paper6x6`] and [`Paper8x8`]; [`Vehicle`] holds any of them
//!    when the choice is made at run time. All implement [`Model`] (and [`LinearModel`]).
//! 2. **A road.** The profiles of [`road`] (a step, bumps, ramps, potholes, ISO 8608 random
//!    roads, sampled profiles), or your own [`road::Road`].
//! 3. **A run.** [`simulate`] with [`SimOptions`] (speed in m/s: [`from_kmh`] converts) hands every
//!    output sample to an [`Observer`]: [`Metrics`] keeps peaks, their times, RMS and final
//!    values without storing the history; [`Response`] (what [`record`] returns) keeps every
//!    sample, one slice per [`Channel`]; or write your own on [`Sample`].
//! 4. **Beyond one run.** [`batch`] runs many scenarios of one layout at once (lanes, sweeps),
//!    [`ride`] judges ride quality (ISO 2631-1, absorbed power, road holding), [`sensitivity`]
//!    differentiates the response with respect to the damping, and `halfcar-modal` (a crate of
//!    its own) gives modes, frequency responses and damping optimisation.
//!
//! Errors are typed: [`LayoutError`] and [`ParamError`] for a model that cannot be built,
//! [`SimError`] for a run; each names the field at fault and what is allowed.
//!
//! ```
//! use halfcar_core::{halfcar, record, road::Step, simulate, Channel, Metrics, SimOptions};
//! let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);
//! let v = halfcar_core::from_kmh(40.0); // m/s: every speed of the library
//! // 0.1 m high, met by the front wheel at 1 s
//! let step = Step::builder().height(0.1).at_time(1.0, v).unwrap();
//! let opts = SimOptions { speed: v, ..Default::default() };
//!
//! // Every sample: one borrowed slice per channel.
//! let r = record(&car, &step, &opts).unwrap();
//! let bounce: &[f64] = r.channel(Channel::Bounce).unwrap();
//! assert!((bounce[bounce.len() - 1] - 0.1).abs() < 1e-3); // the hull ends up on the step
//!
//! // Or only the figures, streamed.
//! let mut m = Metrics::default();
//! simulate(&car, &step, &opts, &mut m).unwrap();
//! let rear_tyre = m.channel(Channel::TyreForce(3)).unwrap(); // axles count from 0, front first
//! assert!(rear_tyre.max > 0.0);
//! ```
//!
//! ## Features
//!
//! - `faer` (default): faer's eigenvalue solver behind [`SystemMatrices::eigenvalues`] (and so
//!   the RK4 step limit); without it nalgebra's, which gives up on some heavily damped layouts.
//! - `serde`: `Serialize` on the results ([`Response`], [`Metrics`], [`Channel`], the ride
//!   figures, ...) and `Deserialize` on [`Params`] and [`SimOptions`].
//! - `rayon`: `batch::par_sweep`, a sweep's batches spread over the cores.

// The code `halfcar!` generates names `::halfcar_core::__private`; this makes that path resolve
// inside this crate too (for the presets).
extern crate self as halfcar_core;

pub mod batch;
// The paper's nine reference problems: for halfcar's own tests and benchmarks and for
// halfcar-paper, which re-exports what a user meets (`Case`, `PaperSpeed`) where they meet it.
#[doc(hidden)]
pub mod cases;
pub mod check;
/// The equations of motion of a layout as an IR and as text: the one renderer behind the
/// generated models' `equations()`, [`RuntimeModel::equations`] and [`Vehicle::equations`].
pub use halfcar_equations as equations;
pub mod error;
mod fixed;
mod forces;
pub mod grid;
pub mod integrate;
mod lanes;
mod limits;
mod matrices;
pub mod model;
pub mod nonlinear;
mod num;
mod params;
pub mod presets;
pub mod response;
pub mod ride;
// The generator behind the ISO 8608 phases and the optimiser's starts: public for the other
// halfcar crates, not part of the API a user needs.
#[doc(hidden)]
pub mod rng;
pub mod road;
mod runtime;
pub mod sensitivity;
pub mod units;

pub use error::{LayoutError, ParamError, SimError};
pub use fixed::FixedParams;
pub use integrate::{Method, SimOptions, record, simulate};
pub use matrices::SystemMatrices;
pub use model::{LinearModel, MAX_AXLES, Model, check_layout, dofs, state_names, states};
pub use nonlinear::{AxleElements, Contact, Nonlinear};
pub use params::{AxleParams, Params};
pub use presets::{Paper4x4, Paper6x6, Paper8x8, PaperLayout, UnknownLayout, Vehicle};
pub use response::{
    AxleEvent, AxleEvents, Channel, ChannelInfo, ChannelMetrics, Metrics, Observer, Response,
    Sample, StopContact, UnknownChannel, channels,
};
pub use runtime::RuntimeModel;
pub use units::from_kmh;

/// Generates a half-car model for one axle layout, with its equations of motion unrolled.
///
/// Positions are in m from the hull's centre of gravity, front positive, listed front to rear
/// (strictly decreasing), 2 to 64 of them; each is a float or integer literal with an optional
/// `-` (`2.38`, `-0.79`, `0`), and a trailing comma is allowed. `-0` is the centre of gravity as
/// `0` is (no signed zero reaches `POSITIONS`); a literal written non-zero that rounds to 0 in
/// `f64` (`1e-400`) is an error, as one that overflows (`1e999`).
///
/// **Expression form**, a value of a hidden struct with the parameters of Table 1:
///
/// ```
/// use halfcar_core::{halfcar, Model};
/// let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);
/// assert_eq!(car.axles(), 4);
/// ```
///
/// **Item form**, a struct you can name; outer attributes (doc comments, extra derives) and the
/// visibility are passed through, and `Clone`, `Debug` and `PartialEq` are always derived and
/// `Default` implemented (deriving any of them again is an error that says so):
///
/// ```
/// halfcar_core::halfcar! {
///     /// An 8x8 carrier.
///     #[derive(Copy)]
///     pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
/// }
/// assert_eq!(Apc8x8::POSITIONS, [2.38, 0.79, -0.79, -2.38]);
/// assert!(Apc8x8::equations().contains("Kw4"));
/// let mut firm = Apc8x8::paper();
/// firm.set_damping([41e3, 33e3, 27e3, 19e3]).unwrap(); // exactly AXLES values
/// ```
///
/// Three coefficients for four axles do not compile:
///
/// ```compile_fail,E0277
/// halfcar_core::halfcar! { pub struct Apc8x8 { axles: [2.38, 0.79, -0.79, -2.38] } }
/// Apc8x8::paper().set_damping([30e3; 3]).unwrap();
/// ```
///
/// The list holds numbers, not names: a `const` or an expression is an error pointing to
/// [`RuntimeModel`], the model for a layout computed or read at run time.
///
/// The struct gets `AXLES`, `POSITIONS`, `STATES` and `DOFS` constants; `paper()`, `new()`,
/// `with_params(&Params)`, `set_damping([f64; AXLES])`, `fixed_params()`, `mass_matrix()`, `damping_matrix()`,
/// `stiffness_matrix()`, `road_matrix()` (fixed-size copies of `LinearModel::matrices`) and
/// `equations()` (the text of the generated equations); `Default`; [`LinearModel`] and
/// [`LaneModel`](crate::batch::LaneModel) (lanes); and [`Model`], with
/// `State = [f64; 2(N+2)]`, `Wheels<T> = [T; N]` and a straight-line `derivative`.
///
/// A mistake in the invocation is a compile error at the offending token; next to it the macro
/// still emits a model of the same number of axles, so code that uses it shows no further errors:
///
/// ```compile_fail
/// let car = halfcar_core::halfcar!(axles: [2.38, 2.38]); // error: duplicate axle position
/// ```
///
/// The generated code names this crate through the `$crate` this wrapper hands the procedural
/// macro, so it works under a renamed dependency (`hc = { package = "halfcar-core", .. }`, then
/// `hc::halfcar!`) and through a crate that re-exports this one.
#[macro_export]
macro_rules! halfcar {
    ($($input:tt)*) => {
        $crate::__private::halfcar_impl! { $crate; $($input)* }
    };
}

/// Items the code generated by [`halfcar!`] names by absolute path. Not a public API.
#[doc(hidden)]
pub mod __private {
    pub use crate::fixed::Coefficients;
    pub use crate::fixed::FixedParams;
    pub use crate::forces::{Elements, suspension_force, tyre_force};
    pub use crate::lanes::{Lane, Lanes};
    pub use crate::model::LaneModel;
    pub use crate::{Contact, LayoutError, LinearModel, Model, Params, SystemMatrices};
    pub use ::core;
    pub use halfcar_macros::halfcar_impl;
    pub use nalgebra::SMatrix;
}
