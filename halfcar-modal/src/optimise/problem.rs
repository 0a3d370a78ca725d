//! What to optimise: settings as a plain struct, the objective, and their checked form.

use core::fmt;
use core::str::FromStr;

use halfcar_core::check::{
    Allowed, OutOfRange, above, count_in, finite, in_range, non_negative, positive,
};
use halfcar_core::error::Num;
use halfcar_core::road::{Road, RoadError, RoadPsd, RoadSpec, Step};
use halfcar_core::{LinearModel, Method, SimOptions};

use super::OptimiseError;

/// The most starting points a run takes.
///
/// ```
/// use halfcar_modal::optimise::{MAX_STARTS, Settings};
/// let too_many = Settings { starts: MAX_STARTS + 1, ..Settings::default() };
/// let car = halfcar_core::Paper4x4::paper();
/// let e = halfcar_modal::optimise::optimise(&car, &too_many).unwrap_err();
/// assert_eq!(e.to_string(), "starts = 1001: allowed range is 1 to 1000");
/// ```
pub const MAX_STARTS: usize = 1000;
/// The most QP iterations a start takes.
pub const MAX_ITERATIONS: usize = 10_000;

/// A figure (a peak or an RMS value of a hull or wheel quantity) that an objective minimises.
///
/// ```
/// use halfcar_modal::optimise::Figure;
/// assert_eq!((Figure::Accel.name(), Figure::Accel.unit()), ("accel", "m/s^2"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Figure {
    /// Hull bounce at the centre of gravity, m.
    Bounce,
    /// Hull pitch, rad.
    Pitch,
    /// Hull vertical acceleration at the centre of gravity, m/s².
    Accel,
    /// RMS hull bounce on a random road, m.
    BounceRms,
    /// RMS hull pitch on a random road, rad.
    PitchRms,
    /// RMS hull vertical acceleration at the centre of gravity on a random road, m/s².
    AccelRms,
    /// RMS ISO 2631-1 Wk-weighted vertical acceleration at the seat on a random road, m/s².
    AccelWkRms,
    /// The largest wheel's RMS dynamic tyre force on a random road, N.
    TyreLoadRms,
    /// The largest axle's RMS suspension deflection on a random road, m.
    TravelRms,
}

/// Every output with its CLI name, peaks first.
const FIGURES: [Figure; 9] = [
    Figure::Bounce,
    Figure::Pitch,
    Figure::Accel,
    Figure::BounceRms,
    Figure::PitchRms,
    Figure::AccelRms,
    Figure::AccelWkRms,
    Figure::TyreLoadRms,
    Figure::TravelRms,
];

impl Figure {
    /// The name the CLI uses: `bounce`, `pitch`, `accel`, `bounce_rms`, `pitch_rms`,
    /// `accel_rms`, `accel_wk_rms`, `tyre_load_rms`, `travel_rms`.
    pub fn name(self) -> &'static str {
        match self {
            Figure::Bounce => "bounce",
            Figure::Pitch => "pitch",
            Figure::Accel => "accel",
            Figure::BounceRms => "bounce_rms",
            Figure::PitchRms => "pitch_rms",
            Figure::AccelRms => "accel_rms",
            Figure::AccelWkRms => "accel_wk_rms",
            Figure::TyreLoadRms => "tyre_load_rms",
            Figure::TravelRms => "travel_rms",
        }
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Figure::Bounce | Figure::BounceRms | Figure::TravelRms => "m",
            Figure::Pitch | Figure::PitchRms => "rad",
            Figure::Accel | Figure::AccelRms | Figure::AccelWkRms => "m/s^2",
            Figure::TyreLoadRms => "N",
        }
    }

    /// Whether it is an RMS on a random road (else a peak on an obstacle or profile road).
    ///
    /// ```
    /// use halfcar_modal::optimise::Figure;
    /// assert!(Figure::AccelWkRms.is_rms() && !Figure::Accel.is_rms());
    /// ```
    pub fn is_rms(self) -> bool {
        !matches!(self, Figure::Bounce | Figure::Pitch | Figure::Accel)
    }

    /// The output named `name` (as [`Figure::name`] spells it).
    ///
    /// ```
    /// use halfcar_modal::optimise::Figure;
    /// assert_eq!(Figure::from_name("tyre_load_rms"), Some(Figure::TyreLoadRms));
    /// assert_eq!(Figure::from_name("roll"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Figure> {
        FIGURES.into_iter().find(|o| o.name() == name)
    }
}

/// The names the objective accepts, for messages.
const OBJECTIVE_NAMES: &str = "bounce, pitch, accel (peaks), bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms (RMS on a random road)";

/// The smallest weight of an objective's term.
pub const MIN_WEIGHT: f64 = 1e-12;
/// The largest weight of an objective's term. A weight converts its output's unit (1/m, 1/rad,
/// s²/m, 1/N); past `MAX_WEIGHT / MIN_WEIGHT` apart one term is below the other's rounding, and
/// at 1e308 the weighted peak overflows (clarabel then reports the QP dual infeasible).
pub const MAX_WEIGHT: f64 = 1e12;

const WEIGHT_RANGE: &str = "weights from 1e-12 to 1e12 (a weight converts its output's unit; further apart, one term is lost in the other's rounding)";

/// One weighted output of the objective.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Term {
    /// The output.
    pub output: Figure,
    /// Its weight (> 0), in 1/(unit of the output) if outputs of several units are mixed.
    pub weight: f64,
}

/// The objective: the largest, over the terms, the speeds and the samples, of `weight |y(t_k)|`.
///
/// Parsed from the CLI's spelling: `bounce`, or `bounce=1,pitch=10` (a name alone weighs 1).
///
/// ```
/// use halfcar_modal::optimise::{Objective, Figure};
/// let o: Objective = "bounce=1,pitch=10".parse().unwrap();
/// assert_eq!(o.terms[1].output, Figure::Pitch);
/// assert_eq!(o.terms[1].weight, 10.0);
/// assert_eq!(o.to_string(), "bounce=1,pitch=10");
/// assert!("bounce,bounce=2".parse::<Objective>().is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Objective {
    /// The terms, each output at most once.
    pub terms: Vec<Term>,
}

impl Objective {
    /// The peak of one output, weight 1.
    ///
    /// ```
    /// use halfcar_modal::optimise::{Objective, Figure};
    /// assert_eq!(Objective::single(Figure::Accel).to_string(), "accel");
    /// ```
    pub fn single(output: Figure) -> Self {
        Objective {
            terms: vec![Term {
                output,
                weight: 1.0,
            }],
        }
    }

    /// The unit of the objective: the output's for one term of weight 1, else `weighted`.
    pub fn unit(&self) -> &'static str {
        match self.terms.as_slice() {
            [t] if t.weight == 1.0 => t.output.unit(),
            _ => "weighted",
        }
    }

    /// Whether its terms are RMS values on a random road (they are all of one kind).
    ///
    /// ```
    /// use halfcar_modal::optimise::Objective;
    /// assert!("accel_wk_rms=1,tyre_load_rms=1e-4".parse::<Objective>().unwrap().is_rms());
    /// assert!("bounce,pitch_rms".parse::<Objective>().is_err()); // peaks and RMS do not mix
    /// ```
    pub fn is_rms(&self) -> bool {
        self.terms.first().is_some_and(|t| t.output.is_rms())
    }

    pub(crate) fn check(&self) -> Result<(), OptimiseError> {
        match self.flaw() {
            None => Ok(()),
            Some(flaw) => Err(OptimiseError::InvalidSetting {
                field: "objective",
                value: self.to_string(),
                allowed: flaw.allowed().into(),
            }),
        }
    }

    /// What is wrong with the terms, the first thing found.
    fn flaw(&self) -> Option<Flaw> {
        if self.terms.is_empty() {
            return Some(Flaw::Empty);
        }
        for (k, t) in self.terms.iter().enumerate() {
            if !(t.weight.is_finite() && t.weight > 0.0) {
                return Some(Flaw::Weight);
            }
            if !(MIN_WEIGHT..=MAX_WEIGHT).contains(&t.weight) {
                return Some(Flaw::WeightRange);
            }
            if self.terms[..k].iter().any(|u| u.output == t.output) {
                return Some(Flaw::Repeated);
            }
            if t.output.is_rms() != self.terms[0].output.is_rms() {
                return Some(Flaw::Mixed);
            }
        }
        None
    }
}

/// Why an objective's terms are refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Flaw {
    Empty,
    Weight,
    WeightRange,
    Repeated,
    Mixed,
}

impl Flaw {
    /// The allowed range its refusal names.
    fn allowed(self) -> String {
        match self {
            Flaw::Empty => format!("at least one of {OBJECTIVE_NAMES}"),
            Flaw::Weight => "weights finite and > 0".into(),
            Flaw::WeightRange => WEIGHT_RANGE.into(),
            Flaw::Repeated => "each output at most once".into(),
            Flaw::Mixed => {
                "peaks (bounce, pitch, accel) or RMS values (the _rms names), not both".into()
            }
        }
    }
}

impl Default for Objective {
    fn default() -> Self {
        Objective::single(Figure::Bounce)
    }
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let [t] = self.terms.as_slice()
            && t.weight == 1.0
        {
            return f.write_str(t.output.name());
        }
        for (k, t) in self.terms.iter().enumerate() {
            if k > 0 {
                f.write_str(",")?;
            }
            write!(f, "{}={}", t.output.name(), t.weight)?;
        }
        Ok(())
    }
}

impl FromStr for Objective {
    type Err = OptimiseError;

    fn from_str(s: &str) -> Result<Self, OptimiseError> {
        let bad = |allowed: &str| OptimiseError::InvalidSetting {
            field: "objective",
            value: s.into(),
            allowed: allowed.to_string().into(),
        };
        let mut terms = Vec::new();
        for part in s.split(',') {
            let (name, weight) = match part.split_once('=') {
                Some((n, w)) => (
                    n.trim(),
                    w.trim()
                        .parse::<f64>()
                        .map_err(|_| bad("name=weight with a number as weight"))?,
                ),
                None => (part.trim(), 1.0),
            };
            let Some(output) = Figure::from_name(name) else {
                return Err(bad(&format!(
                    "{OBJECTIVE_NAMES}, or a list like bounce=1,pitch=10"
                )));
            };
            terms.push(Term { output, weight });
        }
        let o = Objective { terms };
        match o.flaw() {
            None => Ok(o),
            // The typed text's own words: a mix, or a weight out of range, named as such.
            Some(flaw @ (Flaw::Mixed | Flaw::WeightRange)) => Err(bad(&flaw.allowed())),
            Some(_) => Err(bad(
                "each of bounce, pitch, accel at most once, weights finite and > 0",
            )),
        }
    }
}

/// The road an optimisation drives.
///
/// ```
/// use halfcar_modal::optimise::OptimiseRoad;
/// let r = OptimiseRoad::from_spec("iso8608:C".parse().unwrap());
/// assert!(r.psd().is_some());
/// assert!(OptimiseRoad::from_spec("bump:h=0.05,length=1".parse().unwrap()).psd().is_none());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub enum OptimiseRoad {
    /// The paper's step: [`Settings::step_height`] m, met by the front wheel at
    /// [`Settings::step_time`] s.
    #[default]
    PaperStep,
    /// An obstacle or a profile (any [`RoadSpec`] but a random one): peak objectives.
    Deterministic(RoadSpec),
    /// An ISO 8608 random road: RMS objectives in the frequency domain over its band; the spec's
    /// generated profile is the record the optimum is verified on.
    Random(RoadSpec),
}

impl OptimiseRoad {
    /// A random spec as [`OptimiseRoad::Random`], any other as [`OptimiseRoad::Deterministic`].
    pub fn from_spec(spec: RoadSpec) -> Self {
        if spec.psd().is_some() {
            OptimiseRoad::Random(spec)
        } else {
            OptimiseRoad::Deterministic(spec)
        }
    }

    /// The displacement PSD of a random road.
    pub fn psd(&self) -> Option<RoadPsd> {
        match self {
            OptimiseRoad::Random(spec) => spec.psd(),
            _ => None,
        }
    }
}

/// Which speeds an objective counts, across the speeds it is evaluated at.
///
/// ```
/// use halfcar_modal::optimise::AcrossSpeeds;
/// assert_eq!("mean".parse::<AcrossSpeeds>().unwrap(), AcrossSpeeds::Mean);
/// assert!("median".parse::<AcrossSpeeds>().is_err());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum AcrossSpeeds {
    /// The worst speed.
    #[default]
    Worst,
    /// The mean over the speeds (RMS objectives only).
    Mean,
}

impl FromStr for AcrossSpeeds {
    type Err = OptimiseError;

    fn from_str(s: &str) -> Result<Self, OptimiseError> {
        match s {
            "worst" => Ok(AcrossSpeeds::Worst),
            "mean" => Ok(AcrossSpeeds::Mean),
            _ => Err(OptimiseError::InvalidSetting {
                field: "over",
                value: s.into(),
                allowed: "worst or mean".into(),
            }),
        }
    }
}

/// Everything an optimisation run needs besides the model, in SI units (speeds in m/s:
/// [`from_kmh`](halfcar_core::from_kmh) converts).
///
/// The road is [`Settings::road`]: the paper's step by default (`step_height` m, met by the
/// front wheel at `step_time` s), any obstacle or profile, or an ISO 8608 random road for the RMS
/// objectives.
///
/// ```
/// use halfcar_modal::optimise::Settings;
/// let s = Settings { speeds: vec![halfcar_core::from_kmh(10.0), halfcar_core::from_kmh(40.0), halfcar_core::from_kmh(60.0)], max_travel: Some(0.08), ..Default::default() };
/// assert_eq!((s.c_min, s.c_max, s.dt, s.t_end), (5000.0, 80_000.0, 1e-3, 10.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Settings {
    /// Lower bound of every damping coefficient, N·s/m (>= 0).
    pub c_min: f64,
    /// Upper bound of every damping coefficient, N·s/m (> `c_min`).
    pub c_max: f64,
    /// A group label per axle (`[1, 1, 2, 2]`: front pair and rear pair share a value); label 0
    /// keeps that axle's damping fixed at the model's. `None`: one value per axle.
    pub groups: Option<Vec<usize>>,
    /// Tie each axle to its mirror image about the centre of gravity (`l_j = -l_i`), nothing
    /// else. Not together with `groups`.
    pub symmetric: bool,
    /// What to minimise.
    pub objective: Objective,
    /// Vehicle speeds, m/s; the objective is the worst case (or the mean, `over`) over them.
    pub speeds: Vec<f64>,
    /// Output (and RK4) step, s.
    pub dt: f64,
    /// Simulated time, s.
    pub t_end: f64,
    /// Integrator: `Rk4` (the paper's) or `Dopri5`.
    pub method: Method,
    /// Step height, m.
    pub step_height: f64,
    /// Time at which the front wheel meets the step, s.
    pub step_time: f64,
    /// Bound on the peak suspension deflection `|Zb + l θ - Zw|` of every axle, m.
    pub max_travel: Option<f64>,
    /// Bound on the peak tyre force change `|Kw (z_r - Zw)|` of every wheel, N.
    pub max_tyre_force: Option<f64>,
    /// Bound on the peak hull vertical acceleration at the centre of gravity, m/s².
    pub max_accel: Option<f64>,
    /// The road driven (not serialised: the report names it).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub road_input: OptimiseRoad,
    /// Worst case or mean over the speeds (the mean for RMS objectives only).
    pub over: AcrossSpeeds,
    /// Seat position for `accel_wk_rms`, m ahead of the centre of gravity.
    pub seat: f64,
    /// Bound on the RMS suspension deflection of every axle on a random road, m.
    pub max_travel_rms: Option<f64>,
    /// Bound on the RMS dynamic tyre force of every wheel on a random road, N.
    pub max_tyre_load_rms: Option<f64>,
    /// Bound on every wheel's RMS dynamic tyre force over its static load on a random road.
    pub max_tyre_load_ratio: Option<f64>,
    /// Number of starting points (>= 1): the model's damping, then mixes of the box corners,
    /// then a seeded spread.
    pub starts: usize,
    /// Seed of the spread of starting points.
    pub seed: u64,
    /// Iteration cap per start.
    pub max_iterations: usize,
    /// Initial trust radius, as a fraction of `c_max - c_min`.
    pub initial_radius: f64,
    /// Stop when the step (or the trust radius) falls below this fraction of `c_max - c_min`.
    pub step_tolerance: f64,
    /// Stop when the QP predicts a relative decrease of the peak below this.
    pub decrease_tolerance: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            c_min: 5000.0,
            c_max: 80_000.0,
            groups: None,
            symmetric: false,
            objective: Objective::default(),
            speeds: vec![halfcar_core::from_kmh(40.0)],
            dt: 1e-3,
            t_end: 10.0,
            method: Method::Rk4,
            step_height: 0.1,
            step_time: 1.0,
            max_travel: None,
            max_tyre_force: None,
            max_accel: None,
            road_input: OptimiseRoad::PaperStep,
            over: AcrossSpeeds::Worst,
            seat: 0.0,
            max_travel_rms: None,
            max_tyre_load_rms: None,
            max_tyre_load_ratio: None,
            starts: 4,
            seed: 1,
            max_iterations: 50,
            initial_radius: 0.1,
            step_tolerance: 1e-4,
            decrease_tolerance: 1e-6,
        }
    }
}

/// A constrained quantity: its CLI name and what it bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Limit {
    Travel,
    TyreForce,
    Accel,
    TravelRms,
    TyreLoadRms,
    TyreLoadRatio,
    /// An RMS output bounded (a Pareto front's second objective).
    Bound(Figure),
}

impl Limit {
    /// The [`Settings`] field that sets it (the bound of a front has none: `front`).
    pub(crate) fn field(self) -> &'static str {
        match self {
            Limit::Travel => "max_travel",
            Limit::TyreForce => "max_tyre_force",
            Limit::Accel => "max_accel",
            Limit::TravelRms => "max_travel_rms",
            Limit::TyreLoadRms => "max_tyre_load_rms",
            Limit::TyreLoadRatio => "max_tyre_load_ratio",
            Limit::Bound(_) => "front",
        }
    }

    pub(crate) fn name(self) -> &'static str {
        match self {
            Limit::Travel => "max-travel",
            Limit::TyreForce => "max-tyre-force",
            Limit::Accel => "max-accel",
            Limit::TravelRms => "max-travel-rms",
            Limit::TyreLoadRms => "max-tyre-load-rms",
            Limit::TyreLoadRatio => "max-tyre-load-ratio",
            Limit::Bound(o) => o.name(),
        }
    }

    pub(crate) fn unit(self) -> &'static str {
        match self {
            Limit::Travel | Limit::TravelRms => "m",
            Limit::TyreForce | Limit::TyreLoadRms => "N",
            Limit::Accel => "m/s^2",
            Limit::TyreLoadRatio => "1",
            Limit::Bound(o) => o.unit(),
        }
    }
}

/// The settings checked against a model and resolved: groups as axle lists, speeds in m/s.
#[derive(Clone, Debug)]
pub(crate) struct Problem {
    pub settings: Settings,
    /// Axles (0-based) of each parameter.
    pub groups: Vec<Vec<usize>>,
    /// Speeds, m/s (those of the settings).
    pub speeds: Vec<f64>,
    /// The constraints and their limits.
    pub limits: Vec<(Limit, f64)>,
    /// The model's damping, N·s/m per axle (kept on axles in no group).
    pub nominal: Vec<f64>,
    /// Whether an evaluation simulates its speeds on threads of its own.
    pub parallel_speeds: bool,
}

impl Problem {
    /// Width of the box, N·s/m: the unit of the scaled variables `u = (c - c_min) / width`.
    pub fn width(&self) -> f64 {
        self.settings.c_max - self.settings.c_min
    }

    /// Damping per axle (N·s/m) for scaled group values `u` in [0, 1].
    pub fn damping(&self, u: &[f64]) -> Vec<f64> {
        let mut cb = self.nominal.clone();
        for (axles, &ui) in self.groups.iter().zip(u) {
            for &i in axles {
                cb[i] = self.settings.c_min + ui * self.width();
            }
        }
        cb
    }

    /// The weights of the objective's epigraph variables: one for a worst case, `1/S` for each
    /// of the `S` speeds of a mean.
    pub fn epigraph_weights(&self) -> Vec<f64> {
        match self.settings.over {
            AcrossSpeeds::Worst => vec![1.0],
            AcrossSpeeds::Mean => vec![1.0 / self.speeds.len() as f64; self.speeds.len()],
        }
    }

    /// The model's damping as a scaled point: each group's mean, clamped into the box.
    pub fn nominal_point(&self) -> Vec<f64> {
        self.groups
            .iter()
            .map(|axles| {
                let mean = axles.iter().map(|&i| self.nominal[i]).sum::<f64>() / axles.len() as f64;
                ((mean - self.settings.c_min) / self.width()).clamp(0.0, 1.0)
            })
            .collect()
    }
}

impl Settings {
    /// The options of one run at `speed` m/s: every simulation of the optimisation (and of
    /// anything drawn from it) is this run.
    ///
    /// ```
    /// use halfcar_modal::optimise::Settings;
    /// let o = Settings::default().sim_options(10.0);
    /// assert_eq!((o.speed, o.t_end, o.dt), (10.0, 10.0, 1e-3));
    /// ```
    pub fn sim_options(&self, speed: f64) -> SimOptions {
        SimOptions {
            speed,
            t_end: self.t_end,
            dt: self.dt,
            method: self.method,
            ..SimOptions::default()
        }
    }

    /// The road of one run at `speed` m/s, the single place the optimiser takes it from: the
    /// paper's step of `step_height` m that the front wheel meets at `step_time` s, or the
    /// [`road_input`](Settings::road_input) spec built at that speed (a random road's generated
    /// profile: the record its optimum is verified on).
    ///
    /// ```
    /// use halfcar_core::road::Road;
    /// use halfcar_modal::optimise::{OptimiseRoad, Settings};
    /// let road = Settings::default().road(10.0).unwrap();
    /// assert_eq!((road.breakpoints(), road.height(20.0)), (&[10.0][..], 0.1));
    /// let bump = Settings { road_input: OptimiseRoad::from_spec("bump:h=0.05,length=1,x=5".parse().unwrap()), ..Default::default() };
    /// assert_eq!(bump.road(10.0).unwrap().breakpoints(), &[5.0, 6.0]);
    /// ```
    pub fn road(&self, speed: f64) -> Result<Box<dyn Road>, OptimiseError> {
        match &self.road_input {
            OptimiseRoad::PaperStep => Ok(Box::new(
                Step::builder()
                    .height(self.step_height)
                    .at_time(self.step_time, speed)
                    .map_err(|e| match e {
                        // The step's own fields are the settings' `step_height` and `step_time`.
                        RoadError::OutOfRange(r) => OptimiseError::OutOfRange(OutOfRange {
                            field: if r.field == "t" {
                                "step_time"
                            } else {
                                "step_height"
                            },
                            ..r
                        }),
                        e => e.into(),
                    })?,
            )),
            OptimiseRoad::Deterministic(spec) | OptimiseRoad::Random(spec) => {
                Ok(spec.build(speed)?)
            }
        }
    }

    /// Checks the settings against `model` and resolves them.
    pub(crate) fn resolve<M: LinearModel>(&self, model: &M) -> Result<Problem, OptimiseError> {
        let s = self;
        non_negative("c_min", s.c_min, "N·s/m")?;
        finite("c_max", s.c_max, "N·s/m")?;
        if s.c_min >= s.c_max {
            let allowed = Allowed::from("< ")
                .value_of("c_max")
                .then(format!(" = {} N·s/m", s.c_max));
            return Err(OutOfRange::new("c_min", s.c_min, allowed).into());
        }
        self.objective.check()?;
        if s.speeds.is_empty() {
            let allowed = "at least one speed in m/s";
            return Err(OutOfRange::without_value("speeds", allowed).into());
        }
        for &v in &s.speeds {
            positive("speeds", v, "m/s")?;
        }
        positive("dt", s.dt, "s")?;
        self.check_road()?;
        if s.method == Method::Exact {
            return Err(OptimiseError::InvalidSetting {
                field: "method",
                value: "exact".into(),
                allowed: "rk4 or dopri5 (sensitivities need a Runge-Kutta integrator)".into(),
            });
        }
        let mut limits = Vec::new();
        let rms = s.objective.is_rms();
        for (limit, value) in [
            (Limit::Travel, s.max_travel),
            (Limit::TyreForce, s.max_tyre_force),
            (Limit::Accel, s.max_accel),
            (Limit::TravelRms, s.max_travel_rms),
            (Limit::TyreLoadRms, s.max_tyre_load_rms),
            (Limit::TyreLoadRatio, s.max_tyre_load_ratio),
        ] {
            if let Some(v) = value {
                let is_rms_limit = matches!(
                    limit,
                    Limit::TravelRms | Limit::TyreLoadRms | Limit::TyreLoadRatio
                );
                if is_rms_limit != rms {
                    let allowed = if rms {
                        Allowed::from("not with an RMS objective (its limits: ")
                            .setting("max_travel_rms")
                            .then(", ")
                            .setting("max_tyre_load_rms")
                            .then(", ")
                            .setting("max_tyre_load_ratio")
                            .then(")")
                    } else {
                        "only with an RMS objective on a random road (bounce_rms, accel_wk_rms, ...)"
                            .into()
                    };
                    // Not a range: the setting conflicts with the objective, whatever its value.
                    return Err(OptimiseError::InvalidSetting {
                        field: limit.field(),
                        value: Num(v).to_string(),
                        allowed,
                    });
                }
                // A ratio's unit "1" would read as a number after "> 0".
                let unit = match limit {
                    Limit::TyreLoadRatio => "(a fraction of each wheel's static load)",
                    _ => limit.unit(),
                };
                positive(limit.field(), v, unit)?;
                limits.push((limit, v));
            }
        }
        // Each start is a whole optimisation: past these counts a run takes hours, not a typo's
        // worth of extra work.
        count_in("starts", s.starts, 1, MAX_STARTS)?;
        for (field, v) in [
            ("initial_radius", s.initial_radius),
            ("step_tolerance", s.step_tolerance),
            ("decrease_tolerance", s.decrease_tolerance),
        ] {
            in_range(field, v, 0.0, 1.0, "in (0, 1]")?;
        }
        count_in("max_iterations", s.max_iterations, 1, MAX_ITERATIONS)?;
        let groups = self.resolve_groups(model.positions())?;
        Ok(Problem {
            settings: s.clone(),
            groups,
            speeds: s.speeds.clone(),
            limits,
            nominal: model.params().cb,
            parallel_speeds: false,
        })
    }

    /// Checks the road against the objective: peaks on the paper's step or another obstacle or
    /// profile, RMS values on a random road.
    fn check_road(&self) -> Result<(), OptimiseError> {
        let s = self;
        let bad = |field: &'static str, value: String, allowed: Allowed| {
            Err(OptimiseError::InvalidSetting {
                field,
                value,
                allowed,
            })
        };
        let rms = s.objective.is_rms();
        match (&s.road_input, rms) {
            (OptimiseRoad::Random(_), false) => {
                return bad(
                    "objective",
                    s.objective.to_string(),
                    "an RMS objective (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms) on a random road: peaks need an obstacle or profile road".into(),
                );
            }
            (OptimiseRoad::PaperStep | OptimiseRoad::Deterministic(_), true) => {
                return bad(
                    "objective",
                    s.objective.to_string(),
                    Allowed::from("a peak (bounce, pitch, accel) on an obstacle or profile road: the _rms objectives need a random road (")
                        .setting("road_input")
                        .then(" iso8608:CLASS)"),
                );
            }
            _ => {}
        }
        if !rms && s.over == AcrossSpeeds::Mean {
            return bad(
                "over",
                "mean".into(),
                "worst for peak objectives (mean is for RMS objectives on a random road)".into(),
            );
        }
        if !s.seat.is_finite() {
            let allowed = "finite, m ahead of the centre of gravity";
            return Err(OutOfRange::new("seat", s.seat, allowed).into());
        }
        if rms {
            return Ok(());
        }
        if s.road_input != OptimiseRoad::PaperStep {
            above(
                "t_end",
                s.t_end,
                s.dt,
                Allowed::from("finite and > ").value_of("dt"),
            )?;
            return Ok(());
        }
        non_negative("step_time", s.step_time, "s")?;
        let allowed = Allowed::from(format!(
            "finite and past the step at {} s by more than ",
            s.step_time
        ))
        .value_of("dt");
        above("t_end", s.t_end, s.step_time + s.dt, allowed)?;
        if !(s.step_height.is_finite() && s.step_height != 0.0) {
            let allowed = "finite and non-zero m";
            return Err(OutOfRange::new("step_height", s.step_height, allowed).into());
        }
        Ok(())
    }

    fn resolve_groups(&self, positions: &[f64]) -> Result<Vec<Vec<usize>>, OptimiseError> {
        let n = positions.len();
        match (&self.groups, self.symmetric) {
            (Some(_), true) => Err(OptimiseError::InvalidSetting {
                field: "symmetric",
                value: "true".into(),
                allowed: Allowed::from("either ")
                    .setting("groups")
                    .then(" or ")
                    .setting("symmetric")
                    .then(", not both"),
            }),
            (Some(labels), false) => {
                let shown = || {
                    labels
                        .iter()
                        .map(|l| l.to_string())
                        .collect::<Vec<_>>()
                        .join(",")
                };
                if labels.len() != n {
                    return Err(OptimiseError::InvalidSetting {
                        field: "groups",
                        value: shown(),
                        allowed: format!("one label per axle ({n}); 0 keeps an axle fixed").into(),
                    });
                }
                let mut order: Vec<usize> = Vec::new();
                for &l in labels {
                    if l != 0 && !order.contains(&l) {
                        order.push(l);
                    }
                }
                if order.is_empty() {
                    return Err(OptimiseError::InvalidSetting {
                        field: "groups",
                        value: shown(),
                        allowed: "at least one non-zero label".into(),
                    });
                }
                Ok(order
                    .iter()
                    .map(|&g| (0..n).filter(|&i| labels[i] == g).collect())
                    .collect())
            }
            (None, true) => {
                let scale = positions
                    .iter()
                    .fold(0.0f64, |a, l| a.max(l.abs()))
                    .max(1.0);
                let mut groups: Vec<Vec<usize>> = Vec::new();
                let mut taken = vec![false; n];
                for i in 0..n {
                    if taken[i] {
                        continue;
                    }
                    taken[i] = true;
                    let mut g = vec![i];
                    if let Some(j) = (i + 1..n)
                        .find(|&j| !taken[j] && (positions[i] + positions[j]).abs() <= 1e-9 * scale)
                    {
                        taken[j] = true;
                        g.push(j);
                    }
                    groups.push(g);
                }
                Ok(groups)
            }
            (None, false) => Ok((0..n).map(|i| vec![i]).collect()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::RuntimeModel;

    fn car(positions: &[f64]) -> RuntimeModel {
        RuntimeModel::paper(positions).unwrap()
    }

    #[test]
    fn groups_from_labels_symmetry_and_default() {
        let c8 = car(&[2.38, 0.79, -0.79, -2.38]);
        let s = Settings {
            groups: Some(vec![1, 1, 2, 2]),
            ..Default::default()
        };
        assert_eq!(s.resolve(&c8).unwrap().groups, vec![vec![0, 1], vec![2, 3]]);
        let s = Settings {
            groups: Some(vec![2, 0, 0, 2]),
            ..Default::default()
        };
        assert_eq!(s.resolve(&c8).unwrap().groups, vec![vec![0, 3]]);
        let s = Settings {
            symmetric: true,
            ..Default::default()
        };
        assert_eq!(s.resolve(&c8).unwrap().groups, vec![vec![0, 3], vec![1, 2]]);
        let c6 = car(&[2.38, 0.0, -2.38]);
        assert_eq!(s.resolve(&c6).unwrap().groups, vec![vec![0, 2], vec![1]]);
        assert_eq!(Settings::default().resolve(&c6).unwrap().groups.len(), 3);
    }

    #[test]
    fn bad_settings_name_their_field() {
        let c = car(&[2.38, -2.38]);
        let cases: [(Settings, &str); 6] = [
            (
                Settings {
                    c_min: 9e4,
                    ..Default::default()
                },
                "c_min",
            ),
            (
                Settings {
                    c_min: -1.0,
                    ..Default::default()
                },
                "c_min",
            ),
            (
                Settings {
                    speeds: vec![halfcar_core::from_kmh(40.0), halfcar_core::from_kmh(0.0)],
                    ..Default::default()
                },
                "speeds",
            ),
            (
                Settings {
                    groups: Some(vec![1, 1, 2]),
                    ..Default::default()
                },
                "groups",
            ),
            (
                Settings {
                    max_travel: Some(-0.1),
                    ..Default::default()
                },
                "max_travel",
            ),
            (
                Settings {
                    t_end: 0.5,
                    ..Default::default()
                },
                "t_end",
            ),
        ];
        for (s, field) in cases {
            match s.resolve(&c) {
                Err(OptimiseError::InvalidSetting { field: f, .. })
                | Err(OptimiseError::OutOfRange(OutOfRange { field: f, .. })) => {
                    assert_eq!(f, field)
                }
                other => panic!("{field}: {other:?}"),
            }
        }
    }

    #[test]
    fn scaled_points_map_to_damping() {
        let c = car(&[2.38, 0.0, -2.38]);
        let p = Settings {
            groups: Some(vec![1, 0, 1]),
            ..Default::default()
        }
        .resolve(&c)
        .unwrap();
        assert_eq!(p.damping(&[1.0]), vec![80_000.0, 28_000.0, 80_000.0]);
        assert!((p.nominal_point()[0] - 23_000.0 / 75_000.0).abs() < 1e-15);
    }
}
