//! Typed errors of the runtime: each names the field at fault (as its struct spells it) and what
//! is allowed, so that a caller can match it and a front end can name it its own way. Their
//! messages write numbers as [`Num`] does, the number format of every halfcar text output
//! (messages, CSV, reports), public for the crates and front ends that write their own.

use thiserror::Error;

use std::fmt;

use crate::check::{FieldNames, Fields, OutOfRange, Refusal};
pub use crate::num::Num;

/// A parameter set that is not physical.
///
/// Axles are reported 1-based, as in the paper and in every report.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum ParamError {
    /// A value outside its physical range; `range.field` is `mb`, `iy`, `kb`, `cb`, `kw` or `mw`.
    #[error("{}", range.named(&match axle { Some(i) => format!("{}[{}]", range.field, i + 1), None => range.field.to_string() }))]
    OutOfRange {
        /// 0-based axle, for per-axle fields.
        axle: Option<usize>,
        /// The field, its value and its allowed range (with its unit).
        range: OutOfRange,
    },
    /// A per-axle list whose length is not the number of axles.
    #[error("{field} has {found} values: allowed is exactly one per axle ({expected})")]
    Length {
        /// Field name.
        field: &'static str,
        /// Number of axles.
        expected: usize,
        /// Length found.
        found: usize,
    },
}

/// An axle layout that does not define a half-car.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum LayoutError {
    /// Fewer than two axles: the pitch of the hull would be unrestrained.
    #[error("axles: {found} given, allowed is 2 to {max} (one axle leaves the pitch unrestrained)", max = crate::limits::MAX_AXLES)]
    Count {
        /// Number of axles given.
        found: usize,
    },
    /// A position that is NaN or infinite.
    #[error("axles[{}] = {value}: allowed is a finite distance from the centre of gravity in m", index + 1)]
    NonFinite {
        /// 0-based index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// Two axles at one position.
    #[error("axles[{}] = {} m repeats axles[{}]: allowed is distinct positions", index + 1, Num(*value), index)]
    Duplicate {
        /// 0-based index of the second of the pair.
        index: usize,
        /// The position.
        value: f64,
    },
    /// Positions not listed front to rear.
    #[error("axles[{}] = {} m is ahead of axles[{}] = {} m: allowed is strictly decreasing positions, front (+) to rear (-)", index + 1, Num(*value), index, Num(*previous))]
    Unsorted {
        /// 0-based index.
        index: usize,
        /// The position.
        value: f64,
        /// The position before it.
        previous: f64,
    },
    /// Per-axle parameters for another number of axles.
    #[error("parameters are for {params} axles but the layout has {axles}")]
    ParamsMismatch {
        /// Axles in the layout.
        axles: usize,
        /// Axles in the parameters.
        params: usize,
    },
    /// The parameters themselves are not physical.
    #[error(transparent)]
    Param(#[from] ParamError),
}

/// Why a simulation could not run, or stopped.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum SimError {
    /// An option outside its range, named as its [`SimOptions`](crate::SimOptions) field
    /// (`speed`, `dt`, `t_end`, `rtol`, ...).
    #[error(transparent)]
    InvalidOption(#[from] OutOfRange),
    /// An RK4 step past the stability limit of the model: the numbers would grow without bound.
    #[error("{}", self.named_by(&Fields))]
    StepAboveStabilityLimit {
        /// The step asked for, s.
        dt: f64,
        /// The largest stable step, s.
        limit: f64,
    },
    /// The exact method needs a road that is linear between breakpoints.
    #[error("{}", self.named_by(&Fields))]
    NotPiecewiseLinear {
        /// The road's name.
        road: String,
    },
    /// A method or setting that is valid elsewhere but that this entry point does not offer
    /// (a method other than RK4 in batched lanes): what was asked and why it cannot be.
    #[error("{what}: {why}")]
    Unsupported {
        /// What was asked (`method dopri5 in batched lanes`).
        what: String,
        /// Why not, and what to use instead.
        why: &'static str,
    },
    /// The exact method was asked for a vehicle with a nonlinear element it cannot solve.
    #[error("{}", self.named_by(&Fields))]
    ExactNonlinear {
        /// The element (`a bump stop on axle 2`, `rebound damping`, ...).
        element: String,
    },
    /// A wheel left the ground in a run by the exact method, which solves the linear model.
    #[error(
        "the tyre of axle {axle} would pull at t = {} s (the wheel leaves the ground), and method exact solves the linear model: allowed are methods rk4 and dopri5 for this run, or contact linear for the textbook tyre that pulls",
        Num(*t)
    )]
    ExactContactLost {
        /// 1-based axle.
        axle: usize,
        /// Time of the first output sample with the tyre in tension, s.
        t: f64,
    },
    /// Unilateral contact on an axle that carries no load at rest: its wheel would never touch.
    #[error(
        "axle {axle} carries a static load of {} N: unilateral contact needs every axle loaded at rest; allowed is contact linear for this layout",
        Num::sig(*load, 4)
    )]
    UnloadedContact {
        /// 1-based axle.
        axle: usize,
        /// Its static load, N.
        load: f64,
    },
    /// The road cannot be enveloped by the vehicle's tyres.
    #[error("under the tyre envelope: {0}")]
    Envelope(crate::road::RoadError),
    /// The adaptive integrator could not meet its tolerance.
    #[error("dopri5 step size fell to {} s at t = {} s: the tolerance cannot be met", Num::sig(*h, 4), Num(*t))]
    StepSizeUnderflow {
        /// Time reached, s.
        t: f64,
        /// Step size, s.
        h: f64,
    },
    /// The parameters are finite but their ratios are not: the state matrix overflows, so no
    /// integrator (nor the stability limit) can be computed.
    #[error(
        "vehicle parameters overflow: the state matrix entry of d({row})/dt in {column} is {value}: allowed is masses, inertia, stiffnesses, damping and positions whose ratios (kb/mw, kw/mw, kb·l²/iy, cb/mb, ...) are finite"
    )]
    NonFiniteModel {
        /// State component whose rate overflows (`vw1`, `pitch_rate`, ...).
        row: String,
        /// State component it multiplies.
        column: String,
        /// The entry.
        value: f64,
    },
    /// Axles so close together (for their distance from the centre of gravity) that the pitch
    /// stiffness is below the rounding of the model's matrices: any pitch figure would be noise.
    #[error(
        "wheelbase {} m gives a pitch stiffness {} of the model's stiffest (below {:e} its pitch frequency is rounding noise): allowed is axles further apart, a wheelbase of about {} m or more for these parameters",
        Num::sig(*wheelbase, 4), Num::sig(*ratio, 3), crate::limits::MIN_PITCH_RATIO, Num::sig(*needed, 2)
    )]
    IllConditionedPitch {
        /// Front to rear axle, m.
        wheelbase: f64,
        /// [`crate::integrate::pitch_conditioning`].
        ratio: f64,
        /// About the smallest wheelbase (m, same positions scaled) that passes.
        needed: f64,
    },
    /// An axle with a static load that is not positive: the hull cannot stand on the layout
    /// (every axle on one side of the centre of gravity, say).
    #[error(
        "static load on axle {axle} is {} N (of the vehicle's weight {} N): allowed is every axle carrying a positive load, i.e. axles on both sides of the centre of gravity",
        Num::sig(*load, 4), Num::sig(*weight, 4)
    )]
    AxleLoad {
        /// 1-based axle, front first.
        axle: usize,
        /// Its static tyre load, N (compression positive).
        load: f64,
        /// Hull and wheels' weight, N.
        weight: f64,
    },
    /// An output figure that is not finite although the state was (a tyre force or RMS beyond
    /// the range of f64).
    #[error(
        "{figure} of {channel} is {value}: allowed is a finite result (the inputs are beyond the range of f64 for this output)"
    )]
    NonFiniteOutput {
        /// Channel name.
        channel: String,
        /// `max`, `min`, `rms` or `final value`.
        figure: &'static str,
        /// The value.
        value: f64,
    },
    /// The state stopped being finite.
    #[error("state {component} became {value} at t = {} s", Num(*t))]
    NonFinite {
        /// Time, s.
        t: f64,
        /// State component name (`bounce`, `zw2`, ...).
        component: String,
        /// The value.
        value: f64,
    },
}

/// The messages that name a [`SimOptions`](crate::SimOptions) field (`dt`, `method`) name it as
/// `names` does; the rest are the same for every front end.
impl Refusal for SimError {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        match self {
            SimError::InvalidOption(r) => r.describe(f, names),
            SimError::StepAboveStabilityLimit { dt, limit } => write!(
                f,
                "{} = {} s is above the RK4 stability limit of this model, {} s (from its fastest eigenvalue): allowed is {} <= {} s",
                names.at_fault("dt"),
                Num(*dt),
                Num::sig(*limit, 5),
                names.quoted("dt"),
                Num::sig(*limit, 5)
            ),
            SimError::NotPiecewiseLinear { road } => write!(
                f,
                "{} exact needs a piecewise-linear road (step, ramp, sampled); road `{road}` is not: use rk4 or dopri5",
                names.at_fault("method")
            ),
            SimError::ExactNonlinear { element } => write!(
                f,
                "{} exact solves the linear model, and this vehicle has {element}: allowed are methods rk4 and dopri5 for it",
                names.at_fault("method")
            ),
            other => fmt::Display::fmt(other, f),
        }
    }
}
