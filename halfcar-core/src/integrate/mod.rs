//! Time integration of a model over a road: classic RK4 (the paper's method), adaptive
//! Dormand-Prince 5(4), and the exact matrix-exponential solution. All three step from one
//! breakpoint-aware driver and hand their samples to one [`Observer`].

mod dopri5;
pub(crate) mod drive;
mod erased;
pub use drive::SUBSTEPS;
mod exact;
pub use exact::transitions as exact_transitions;
mod initial;
pub(crate) mod rk4;
pub(crate) mod stop;
pub use rk4::{axpy as rk4_axpy, combine as rk4_combine};
mod validity;

pub use initial::{Initial, equilibrium, initial_state, road_at_start};
pub use validity::{
    MIN_FEATURE_STEPS, MIN_PITCH_RATIO, RK4_WARN_FRACTION, Rk4Warning, check_statics,
    pitch_conditioning, rk4_warning, warnings,
};

use crate::check::{Allowed, OutOfRange, in_range, positive};
use crate::error::{Num, SimError};
use crate::matrices::SystemMatrices;
use crate::model::{LinearModel, Model, state_names};
use crate::nonlinear::Contact;
use crate::params::Params;
use crate::response::{Observer, Response};
use crate::road::Road;
use drive::Drive;

/// The most output intervals a run may have (`t_end / dt`): more would not finish in any useful
/// time, and past `usize::MAX` the count itself would overflow. [`SimOptions::validate`] says
/// so; public for the CLI's checks of its own step counts.
#[doc(hidden)]
pub const MAX_STEPS: f64 = 1e10;

/// The largest `rtol` and `atol` of `dopri5`.
pub const MAX_TOLERANCE: f64 = 0.1;

/// The range of `rtol` and `atol`, as messages name it (and the CLI's, which checks its flags
/// before building the options).
#[doc(hidden)]
pub const TOLERANCE_RANGE: &str = "> 0 and <= 0.1";

/// How to integrate the equations of motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Method {
    /// Classic fourth-order Runge-Kutta at the fixed step `dt`, split at every wheel's breakpoint.
    #[default]
    Rk4,
    /// Adaptive Dormand-Prince 5(4) with error control (`rtol`, `atol`) and dense output at `dt`.
    Dopri5,
    /// Matrix-exponential discretisation with a first-order hold on the road: exact to rounding
    /// for roads linear between breakpoints.
    Exact,
}

impl Method {
    /// The method's name as the CLI spells it.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Method::Dopri5.name(), "dopri5");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Exact => "exact",
        }
    }
}

/// What to simulate: speed, duration, output step and method. SI units.
///
/// ```
/// let o = halfcar_core::SimOptions::default();
/// assert_eq!((o.t_end, o.dt), (10.0, 1e-3));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SimOptions {
    /// Vehicle speed, m/s (> 0).
    pub speed: f64,
    /// End time, s; the run starts at 0 (from the state [`SimOptions::initial`] says). At most
    /// 10^10 output steps: `t_end / dt <= 1e10`.
    pub t_end: f64,
    /// Output step (and RK4 step), s.
    pub dt: f64,
    /// Integration method.
    pub method: Method,
    /// Relative tolerance of `dopri5`.
    pub rtol: f64,
    /// Absolute tolerance of `dopri5` (m, rad and their rates).
    pub atol: f64,
    /// The state the run starts from: static equilibrium on the road under the wheels at t = 0
    /// (the default), or zero.
    #[cfg_attr(feature = "serde", serde(default))]
    pub initial: Initial,
    /// How the tyres meet the road: unilateral (the default: a wheel may leave the ground) or
    /// the textbook linear spring. [`simulate`] runs the model under this law whatever the
    /// model's own [`Model::contact`].
    #[cfg_attr(feature = "serde", serde(default))]
    pub contact: Contact,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            speed: 40.0 / 3.6,
            t_end: 10.0,
            dt: 1e-3,
            method: Method::Rk4,
            rtol: 1e-9,
            atol: 1e-12,
            initial: Initial::Equilibrium,
            contact: Contact::Unilateral,
        }
    }
}

impl SimOptions {
    /// Number of output intervals: samples are at `k dt` for `k = 0 ..= steps()`.
    ///
    /// A `t_end` that is a whole number of steps counts as one even when `t_end / dt` rounds
    /// just below it (1000 / 1e-5 is 99999999.99999999 in f64):
    ///
    /// ```
    /// let o = halfcar_core::SimOptions { t_end: 1000.0, dt: 1e-5, ..Default::default() };
    /// assert_eq!(o.steps(), 100_000_000);
    /// ```
    pub fn steps(&self) -> usize {
        let ratio = self.t_end / self.dt;
        (ratio + 1e-9 + 1e-12 * ratio).floor() as usize
    }

    /// Checks the options against `model`: speed, dt and t_end positive and finite, dt <= t_end,
    /// tolerances in (0, 0.1], the model's matrices finite, every axle loaded at rest under
    /// unilateral contact, no nonlinear suspension element for the exact method, and for RK4
    /// dt within the model's stability limit. Whether the hull can stand on the layout is [`check_model`]'s (and
    /// [`check_statics`]') question; what is allowed but inaccurate is in [`warnings`].
    pub fn validate<M: Model>(&self, model: &M) -> Result<(), SimError> {
        positive("speed", self.speed, "m/s")?;
        positive("t_end", self.t_end, "s")?;
        positive("dt", self.dt, "s")?;
        if self.dt > self.t_end {
            let allowed = Allowed::from("<= ")
                .value_of("t_end")
                .then(format!(" = {} s", Num(self.t_end)));
            return Err(OutOfRange::new("dt", self.dt, allowed).into());
        }
        if self.t_end / self.dt > MAX_STEPS {
            let allowed = Allowed::default()
                .value_of("t_end")
                .then(" / ")
                .value_of("dt")
                .then(format!(" <= {MAX_STEPS:e} steps, i.e. "))
                .value_of("dt")
                .then(format!(" >= {} s for ", Num(self.t_end / MAX_STEPS)))
                .value_of("t_end")
                .then(format!(" = {} s", Num(self.t_end)));
            return Err(OutOfRange::new("dt", self.dt, allowed).into());
        }
        if self.method == Method::Dopri5 {
            // Above 0.1 the error control controls nothing: rtol = atol = 1 gave 36 m of bounce
            // on a 0.1 m step.
            in_range("rtol", self.rtol, 0.0, MAX_TOLERANCE, TOLERANCE_RANGE)?;
            in_range("atol", self.atol, 0.0, MAX_TOLERANCE, TOLERANCE_RANGE)?;
        }
        let m = vehicle_matrices(model);
        // Not `check_statics`: the equations of motion are well posed for any layout (the
        // generated-model tests use layouts wholly ahead of the centre of gravity); whether a
        // hull can stand on it is `check_model`'s question, which every CLI command asks.
        check_matrices(&m, model.axles())?;
        if self.method == Method::Exact
            && let Some(element) = exact_refuses(&model.params())
        {
            return Err(SimError::ExactNonlinear { element });
        }
        if model.contact() == Contact::Unilateral
            && let Some(i) = model
                .tyre_floor()
                .iter()
                .position(|f| f.is_nan() || *f >= 0.0)
        {
            return Err(SimError::UnloadedContact {
                axle: i + 1,
                load: -model.tyre_floor()[i],
            });
        }
        if self.method == Method::Rk4 {
            // The norm bound settles the usual case (dt far below the limit) without the
            // eigenvalues, which cost as much as a short run.
            if self.dt > m.rk4_stability_bound() {
                let limit = m.rk4_stability_limit();
                if self.dt > limit {
                    return Err(SimError::StepAboveStabilityLimit { dt: self.dt, limit });
                }
            }
        }
        Ok(())
    }
}

/// Checks that the state-space matrices of `model` are finite: parameters that are each finite
/// can still overflow in their ratios (`kb/mw`, `kb·l²/iy`, ...), and no integrator, eigenvalue
/// search (which would not return) or frequency response can use such a model.
///
/// ```
/// use halfcar_core::{integrate::check_model, Params, RuntimeModel, SimError};
/// check_model(&RuntimeModel::paper(&[2.38, -2.38]).unwrap()).unwrap();
/// let mut p = Params::paper(2);
/// p.mw = vec![1e-305; 2];
/// let e = check_model(&RuntimeModel::new(vec![2.38, -2.38], p).unwrap()).unwrap_err();
/// assert!(matches!(e, SimError::NonFiniteModel { .. }));
/// ```
pub fn check_model<M: Model>(model: &M) -> Result<(), SimError> {
    check_matrices(&vehicle_matrices(model), model.axles())?;
    check_statics(model.positions(), &model.params())
}

/// The matrices of the half-car that `model`'s positions and parameters describe: what the
/// checks of options and models read. For a [`LinearModel`] its own
/// [`matrices`](LinearModel::matrices); for a sensitivity system, those of its base vehicle,
/// whose eigenvalues (and so RK4 stability limit) the augmented system shares.
fn vehicle_matrices<M: Model>(model: &M) -> SystemMatrices {
    SystemMatrices::assemble(model.positions(), &model.params())
}

/// [`check_model`] on matrices already assembled, of an `axles`-axle model.
fn check_matrices(m: &SystemMatrices, axles: usize) -> Result<(), SimError> {
    let (a, b) = m.state_space();
    let names = || state_names(axles);
    let (row, column, value) = if let Some((row, column, value)) = first_non_finite(&a) {
        (row, names()[column].clone(), value)
    } else if let Some((row, column, value)) = first_non_finite(&b) {
        (row, format!("zr{}", column + 1), value)
    } else {
        return Ok(());
    };
    Err(SimError::NonFiniteModel {
        row: names()[row].clone(),
        column,
        value,
    })
}

/// The first non-finite entry of `m` in column-major order, as (row, column, value).
fn first_non_finite(m: &nalgebra::DMatrix<f64>) -> Option<(usize, usize, f64)> {
    let k = m.iter().position(|v| !v.is_finite())?;
    Some((k % m.nrows(), k / m.nrows(), m[k]))
}

/// Simulates `model` from equilibrium over `road` and hands each output sample, at `t = k dt`, to
/// `observer`, by any [`Method`]. The exact method steps the `[q, q̇]` of the model's matrices,
/// which is what [`LinearModel`] promises; a model that is not one (a sensitivity system) runs
/// through [`simulate_explicit`].
///
/// ```
/// use halfcar_core::{simulate, Channel, Metrics, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
/// let mut peaks = Metrics::default();
/// simulate(&car, &Step::builder().height(0.1).at_distance(10.0).unwrap(), &SimOptions { speed: 10.0, ..Default::default() }, &mut peaks).unwrap();
/// assert!(peaks.channel(Channel::Bounce).unwrap().max > 0.1);
/// ```
pub fn simulate<M: LinearModel, R: Road + ?Sized, O: Observer>(
    model: &M,
    road: &R,
    opts: &SimOptions,
    observer: &mut O,
) -> Result<(), SimError> {
    if model.contact() != opts.contact {
        let mut model = model.clone();
        model.set_contact(opts.contact);
        if model.contact() == opts.contact {
            return simulate(&model, road, opts, observer);
        }
    }
    if opts.method != Method::Exact {
        return simulate_explicit(model, road, opts, observer);
    }
    opts.validate(model)?;
    if !road.is_piecewise_linear() {
        return Err(SimError::NotPiecewiseLinear { road: road.name() });
    }
    // Compiled once for all models, not once per layout: its cost is matrix algebra, and the
    // view calls the model's own right-hand side (the same bits).
    let view = erased::Erased(model);
    let mut drive = Drive::new(&view, road, opts);
    // The linear solution holds while every tyre pushes: a wheel that would leave the ground
    // ends the run with an error, never with the linear model's answer.
    drive.refuse_tension(opts.contact == Contact::Unilateral);
    stop::outcome(exact::run(&mut drive, observer).map(drop))?;
    observer.finish();
    Ok(())
}

/// [`simulate`] by the methods that need nothing of a model but its right-hand side, RK4 and
/// Dopri5: for any [`Model`], such as the augmented state of a
/// [`Sensitivity`](crate::sensitivity::Sensitivity), which is not a [`LinearModel`].
///
/// ```
/// use halfcar_core::integrate::simulate_explicit;
/// use halfcar_core::sensitivity::Sensitivity;
/// use halfcar_core::{Method, Metrics, RuntimeModel, SimError, SimOptions, road::Step};
/// let sens = Sensitivity::per_axle(RuntimeModel::paper(&[2.38, -2.38]).unwrap());
/// let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// let opts = SimOptions { speed: 10.0, t_end: 2.0, ..Default::default() };
/// simulate_explicit(&sens, &road, &opts, &mut Metrics::default()).unwrap();
/// let exact = SimOptions { method: Method::Exact, ..opts };
/// let e = simulate_explicit(&sens, &road, &exact, &mut Metrics::default()).unwrap_err();
/// assert!(matches!(e, SimError::Unsupported { .. }));
/// ```
///
/// Errors as [`simulate`] does, and [`SimError::Unsupported`] for [`Method::Exact`].
pub fn simulate_explicit<M: Model, R: Road + ?Sized, O: Observer>(
    model: &M,
    road: &R,
    opts: &SimOptions,
    observer: &mut O,
) -> Result<(), SimError> {
    if opts.method == Method::Exact {
        return Err(SimError::Unsupported {
            what: "method exact in simulate_explicit".into(),
            why: "the exact method steps the [q, q'] of a LinearModel's matrices: call simulate with a linear model, or use rk4 or dopri5",
        });
    }
    if model.contact() != opts.contact {
        let mut model = model.clone();
        model.set_contact(opts.contact);
        // A model that keeps its own law (a sensitivity system is linear) says so by not
        // changing: run it as it is rather than again and again.
        if model.contact() == opts.contact {
            return simulate_explicit(&model, road, opts, observer);
        }
    }
    opts.validate(model)?;
    if let Some(radii) = model.params().nonlinear.tyre_radius {
        let tyres = crate::road::Tyres::new(road, &radii).map_err(SimError::Envelope)?;
        return run_explicit(model, &tyres, opts, observer);
    }
    run_explicit(model, road, opts, observer)
}

/// [`simulate_explicit`] on the road the tyres meet.
fn run_explicit<M: Model, R: Road + ?Sized, O: Observer>(
    model: &M,
    road: &R,
    opts: &SimOptions,
    observer: &mut O,
) -> Result<(), SimError> {
    let mut drive = Drive::new(model, road, opts);
    let run = if opts.method == Method::Dopri5 {
        dopri5::run(&mut drive, observer)
    } else {
        rk4::run(&mut drive, observer)
    };
    stop::outcome(run)?;
    observer.finish();
    Ok(())
}

/// The first element of `p` that makes the model nonlinear beyond its tyre contact, which the
/// exact method cannot solve, in words; `None` when the suspension and tyres are linear.
fn exact_refuses(p: &Params) -> Option<String> {
    let n = &p.nonlinear;
    let on = |v: &Option<Vec<f64>>, k: &Option<Vec<f64>>| {
        let (v, k) = (v.as_deref()?, k.as_deref()?);
        (0..v.len()).find(|&i| k[i] > 0.0 && v[i].is_finite())
    };
    if let Some(i) = on(&n.bump_gap, &n.bump_k) {
        return Some(format!("a bump stop on axle {}", i + 1));
    }
    if let Some(i) = on(&n.rebound_gap, &n.rebound_k) {
        return Some(format!("a rebound stop on axle {}", i + 1));
    }
    if let Some(cbr) = &n.cb_rebound
        && let Some(i) = (0..cbr.len()).find(|&i| cbr[i] != p.cb[i])
    {
        return Some(format!(
            "rebound damping on axle {} that differs from cb",
            i + 1
        ));
    }
    if n.tyre_radius.is_some() {
        return Some("a tyre radius (the tyre envelops the road)".into());
    }
    None
}

/// Simulates and keeps every sample: [`simulate`] into a [`Response`].
///
/// ```
/// use halfcar_core::{record, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let r = record(&car, &Step::builder().height(0.1).at_distance(10.0).unwrap(), &SimOptions { speed: 10.0, t_end: 1.0, ..Default::default() }).unwrap();
/// assert_eq!(r.len(), 1001);
/// ```
pub fn record<M: LinearModel, R: Road + ?Sized>(
    model: &M,
    road: &R,
    opts: &SimOptions,
) -> Result<Response, SimError> {
    let mut response = Response::new(model.axles());
    simulate(model, road, opts, &mut response)?;
    Ok(response)
}
