//! Damping optimisation: per-axle damping coefficients that minimise the peak of the hull's
//! response to the paper's step, by sequential convex QPs solved with clarabel.
//!
//! The peak `F(c) = max_{speed, term, k} w |y(t_k; c)|` is a max over samples: non-smooth and
//! non-convex in the damping `c`. Each iteration
//! 1. simulates the current point with the forward sensitivities of
//!    [`halfcar_core::sensitivity`] (exact derivatives of the sampled response, no finite
//!    differences),
//! 2. keeps the samples near the current peaks (the active set, `peak`-local maxima of `|y|`),
//! 3. solves the epigraph QP `min s + ½ Δcᵀ B Δc` s.t. `±(y_k + g_k·Δc) <= s`, the linearised
//!    constraints, the box and an ∞-norm trust region (`qp`); `B` starts as `μ I` and learns the
//!    curvature of the Lagrangian by damped BFGS (`bfgs`) from the multipliers clarabel returns,
//!    so that smooth minima are reached at a superlinear rate rather than crawled into,
//! 4. simulates the trial point and accepts it, or shrinks the region, on the true peak
//!    (`trust`, `solve`).
//!
//! Damping is optimised in scaled units `u = (c - c_min) / (c_max - c_min)` and the peak relative
//! to its value at the start, so the QP sees numbers of order one. Several starts
//! (`multistart`) guard against the local minima that larger vehicles show.
//!
//! ```
//! use halfcar_core::RuntimeModel;
//! use halfcar_modal::optimise::{optimise, Settings};
//! let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
//! // A short, coarse run for the example: the bounce peak of the 4x4 at 40 km/h comes within 4 s.
//! let s = Settings { t_end: 4.0, dt: 2e-3, starts: 2, ..Default::default() };
//! let r = optimise(&car, &s).unwrap();
//! assert!(r.peak <= r.initial_peak);
//! assert_eq!(r.damping.len(), 2);
//! ```

mod bfgs;
mod checks;
mod error;
mod front;
mod multistart;
mod peak;
mod problem;
mod qp;
mod report;
mod rms;
mod rms_report;
mod solve;
mod spectrum;
mod trust;
mod verify;

pub use checks::rk4_warnings;
pub use error::OptimiseError;
pub use front::{Front, FrontPoint, pareto_front};
pub use problem::{
    AcrossSpeeds, Figure, MAX_ITERATIONS, MAX_STARTS, MAX_WEIGHT, MIN_WEIGHT, Objective,
    OptimiseRoad, Settings, Term,
};
pub use report::{
    ConstraintCheck, HistoryEntry, Report, SpeedPeak, StartSummary, StartsSummary, Tradeoff,
    change_pct,
};
pub use rms::RMS_POINTS;
pub use rms_report::{RmsReport, SpeedValue};
pub use solve::Progress;
pub use verify::{AGREE_SIGMAS, Verified, VerifiedTerm};

use std::ops::ControlFlow;

use halfcar_core::check::{Allowed, OutOfRange};
use halfcar_core::sensitivity::Sensitivity;
use halfcar_core::{Channel, ChannelMetrics, LinearModel, Metrics, SimError, simulate};

use multistart::{best, start_points};
use peak::{Evaluation, Layout, evaluate_damping};
use problem::Problem;
use solve::{Evaluator, StartRun, run_start, violation};

/// Optimises the damping of `model` as `settings` say; see the [module](self) documentation.
///
/// The model's own damping is the reference of `initial_peak` and, clamped into the box, the
/// first start; its other parameters are kept. An infeasible constraint set is not an error: the report's `feasible` is
/// false and `infeasible` names the constraints, at the best point found.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{optimise, Settings};
/// // Front and rear dampers of the 4x4 tied, travel at most 6.5 cm (short run for the example).
/// let s = Settings { groups: Some(vec![1, 1]), max_travel: Some(0.065), t_end: 4.0, dt: 2e-3, starts: 2, ..Default::default() };
/// let r = optimise(&Paper4x4::paper(), &s).unwrap();
/// assert_eq!(r.damping[0], r.damping[1]);
/// assert!(r.feasible && r.constraints[0].value <= 0.065);
/// ```
pub fn optimise<M: LinearModel>(model: &M, settings: &Settings) -> Result<Report, OptimiseError> {
    optimise_with_progress(model, settings, &mut |_| {})
}

/// [`optimise`], calling `progress` after every iteration of every start.
///
/// Starts run in parallel (one thread per available core, at most one per start), so calls
/// for different starts interleave; the result does not depend on their order.
///
/// ```
/// use halfcar_modal::optimise::{optimise_with_progress, Settings};
/// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let s = Settings { t_end: 3.0, dt: 2e-3, starts: 1, max_iterations: 3, ..Default::default() };
/// let mut seen = 0;
/// optimise_with_progress(&car, &s, &mut |p| seen = seen.max(p.iteration)).unwrap();
/// assert!(seen >= 1);
/// ```
pub fn optimise_with_progress<M: LinearModel>(
    model: &M,
    settings: &Settings,
    progress: &mut (dyn FnMut(&Progress) + Send),
) -> Result<Report, OptimiseError> {
    optimise_until(model, settings, &mut |p| {
        progress(p);
        ControlFlow::Continue(())
    })
}

/// [`optimise_with_progress`], with a callback that may stop the run: once it returns
/// `ControlFlow::Break`, every start ends at its next iteration and the result is
/// [`OptimiseError::Stopped`] (the CLI stops so on SIGINT).
///
/// ```
/// use std::ops::ControlFlow;
/// use halfcar_modal::optimise::{optimise_until, OptimiseError, Settings};
/// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let s = Settings { t_end: 3.0, dt: 2e-3, starts: 1, ..Default::default() };
/// let stopped = optimise_until(&car, &s, &mut |p| {
///     if p.iteration >= 1 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
/// });
/// assert_eq!(stopped.unwrap_err(), OptimiseError::Stopped);
/// ```
pub fn optimise_until<M: LinearModel>(
    model: &M,
    settings: &Settings,
    progress: &mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send),
) -> Result<Report, OptimiseError> {
    if settings.objective.is_rms() {
        return Err(OptimiseError::InvalidSetting {
            field: "objective",
            value: settings.objective.to_string(),
            allowed: "a peak (bounce, pitch, accel); RMS objectives run with optimise_rms".into(),
        });
    }
    let mut problem = settings.resolve(model)?;
    check_stability(&problem, model)?;
    checks::check_response(&problem, model)?;
    let sens = Sensitivity::new(model.clone(), problem.groups.clone())?;
    let layout = Layout::new(&problem, model.axles());
    let (points, workers) = plan_starts(&mut problem);
    let evaluate = |u: &[f64]| peak::evaluate(&problem, &layout, &sens, u);
    let runs = run_starts(&problem, &layout, &evaluate, &points, workers, progress)?;
    let (b, reached) = best(&problem, &runs);
    // The reference is the vehicle as given; start 1 is that point clamped into the box.
    let initial = if problem.damping(&runs[0].first.u) == problem.nominal {
        runs[0].first.clone()
    } else {
        evaluate_damping(&problem, &layout, &sens, &runs[0].first.u, &problem.nominal)?
    };
    build_report(&problem, model, &runs, &initial, b, reached)
}

/// Optimises the damping of `model` for an RMS objective on a random road
/// ([`OptimiseRoad::Random`]), in the frequency domain with analytic gradients, by the same
/// trust-region SQP as [`optimise`]; the optimum is then verified on a simulated record of the
/// road ([`Verified`]).
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{optimise_rms, OptimiseRoad, Settings};
/// let s = Settings {
///     road_input: OptimiseRoad::from_spec("iso8608:C,length=600".parse().unwrap()),
///     objective: "accel_wk_rms".parse().unwrap(),
///     speeds: vec![halfcar_core::from_kmh(60.0)],
///     starts: 2,
///     ..Default::default()
/// };
/// let r = optimise_rms(&Paper4x4::paper(), &s).unwrap();
/// assert!(r.value <= r.initial_value);
/// assert!(r.verified.agrees, "{:?}", r.verified);
/// ```
pub fn optimise_rms<M: LinearModel>(
    model: &M,
    settings: &Settings,
) -> Result<RmsReport, OptimiseError> {
    optimise_rms_until(model, settings, &mut |_| ControlFlow::Continue(()))
}

/// [`optimise_rms`] with a callback after every iteration that may stop the run, as
/// [`optimise_until`].
pub fn optimise_rms_until<M: LinearModel>(
    model: &M,
    settings: &Settings,
    progress: &mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send),
) -> Result<RmsReport, OptimiseError> {
    // The record's road does not depend on the damping: generated beside the starts, on the
    // core that the last start leaves idle.
    let (runs, roads) = std::thread::scope(|scope| {
        let roads = scope.spawn(|| verify::roads(settings));
        let runs = rms_runs(model, settings, None, None, progress);
        (
            runs,
            roads.join().expect("generating a road does not panic"),
        )
    });
    let (problem, setup, runs, b, reached) = runs?;
    let initial = if problem.damping(&runs[0].first.u) == problem.nominal {
        runs[0].first.clone()
    } else {
        rms::evaluate_rms(&problem, &setup, model, &runs[0].first.u, &problem.nominal)?
    };
    let damping = problem.damping(&runs[b].last.u);
    let verified = verify::verify(&problem, &setup, model, &damping, &roads, None)?;
    Ok(build_rms_report(
        &problem, model, &runs, &initial, b, reached, verified,
    ))
}

/// What an RMS run gives: the resolved problem, its bands, the runs, the best and how many
/// reached it.
pub(crate) type RmsRuns = (Problem, rms::RmsSetup, Vec<StartRun>, usize, usize);

/// The starts of an RMS run, with `bound` (an output and its limit) added to the constraints,
/// and from `starts` (scaled points) instead of the multistart's when given.
pub(crate) fn rms_runs<M: LinearModel>(
    model: &M,
    settings: &Settings,
    bound: Option<(Figure, f64)>,
    starts: Option<Vec<Vec<f64>>>,
    progress: &mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send),
) -> Result<RmsRuns, OptimiseError> {
    if !settings.objective.is_rms() {
        return Err(OptimiseError::InvalidSetting {
            field: "objective",
            value: settings.objective.to_string(),
            allowed: "an RMS objective (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms); peaks run with optimise".into(),
        });
    }
    let mut problem = settings.resolve(model)?;
    if let Some((output, limit)) = bound {
        problem.limits.push((problem::Limit::Bound(output), limit));
    }
    let setup = rms::RmsSetup::new(&problem, model)?;
    let layout = Layout::new(&problem, model.axles());
    let (mut points, mut workers) = plan_starts(&mut problem);
    if let Some(starts) = starts {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        workers = cores.min(starts.len());
        problem.parallel_speeds = workers <= 1 && cores > 1;
        points = starts;
    }
    let evaluate = |u: &[f64]| rms::evaluate_rms(&problem, &setup, model, u, &problem.damping(u));
    let runs = run_starts(&problem, &layout, &evaluate, &points, workers, progress)?;
    let (b, reached) = best(&problem, &runs);
    Ok((problem, setup, runs, b, reached))
}

fn build_rms_report<M: LinearModel>(
    problem: &Problem,
    model: &M,
    runs: &[StartRun],
    first: &Evaluation,
    b: usize,
    reached: usize,
    verified: Verified,
) -> RmsReport {
    let s = &problem.settings;
    let run = &runs[b];
    let constraints = constraint_checks(problem, &run.last, first);
    let infeasible: Vec<String> = constraints
        .iter()
        .filter(|c| !c.holds)
        .map(|c| c.name.clone())
        .collect();
    RmsReport {
        damping: problem.damping(&run.last.u),
        value: run.last.objective,
        initial_value: first.objective,
        objective: s.objective.to_string(),
        per_speed: per_speed(
            s,
            &run.last.per_speed,
            &first.per_speed,
            |v, value, initial| SpeedValue {
                speed: v,
                value,
                initial_value: initial,
            },
        ),
        constraints,
        verified,
        iterations: run.iterations,
        stop_reason: run.stop_reason.clone(),
        starts: StartsSummary {
            count: runs.len(),
            reached_best: reached,
            best: run.start,
        },
        per_start: start_summaries(problem, runs),
        unit: s.objective.unit().into(),
        over: match s.over {
            AcrossSpeeds::Worst => "worst".into(),
            AcrossSpeeds::Mean => "mean".into(),
        },
        road: match &s.road_input {
            OptimiseRoad::Random(spec) => spec
                .psd()
                .map(|p| format!("ISO 8608 random road, Gd(n0) = {} m³, w = {}", p.gd_n0, p.w))
                .unwrap_or_default(),
            _ => String::new(),
        },
        seat: s.seat,
        feasible: infeasible.is_empty(),
        infeasible,
        initial_damping: problem.nominal.clone(),
        reduction_pct: if first.objective > 0.0 {
            100.0 * (first.objective - run.last.objective) / first.objective
        } else {
            0.0
        },
        positions: model.positions().to_vec(),
        groups: problem
            .groups
            .iter()
            .map(|g| g.iter().map(|i| i + 1).collect())
            .collect(),
        c_min: s.c_min,
        c_max: s.c_max,
        history: history(run),
    }
}

fn constraint_checks(
    problem: &Problem,
    last: &Evaluation,
    first: &Evaluation,
) -> Vec<ConstraintCheck> {
    problem
        .limits
        .iter()
        .enumerate()
        .map(|(c, &(limit, value))| ConstraintCheck {
            name: limit.name().into(),
            unit: limit.unit().into(),
            limit: value,
            value: last.limits[c],
            holds: last.limits[c] <= value,
            initial_value: first.limits[c],
        })
        .collect()
}

fn start_summaries(problem: &Problem, runs: &[StartRun]) -> Vec<StartSummary> {
    runs.iter()
        .map(|r| StartSummary {
            start: r.start,
            from: problem.damping(&r.first.u),
            damping: problem.damping(&r.last.u),
            peak: r.last.objective,
            feasible: violation(problem, &r.last, 1.0) <= 0.0,
            iterations: r.iterations,
            stop_reason: r.stop_reason.clone(),
        })
        .collect()
}

fn history(run: &StartRun) -> Vec<HistoryEntry> {
    run.history
        .iter()
        .map(|h| HistoryEntry {
            iteration: h.iteration,
            peak: h.peak,
            step: h.step,
            radius: h.radius,
            accepted: h.accepted,
        })
        .collect()
}

/// The starting points of `problem` and the threads to run them on (one per core, at most one
/// per start); with one, `problem.parallel_speeds` lets an evaluation share its speeds.
pub(crate) fn plan_starts(problem: &mut Problem) -> (Vec<Vec<f64>>, usize) {
    let s = &problem.settings;
    let points = start_points(&problem.nominal_point(), s.starts, s.seed);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let workers = cores.min(points.len());
    // One level of threads only: across starts when there are several, else across speeds.
    problem.parallel_speeds = workers <= 1 && cores > 1;
    (points, workers)
}

/// Runs a start from each of `points` with `evaluate` on `workers` threads (in turn with one).
pub(crate) fn run_starts(
    problem: &Problem,
    layout: &Layout,
    evaluate: &Evaluator<'_>,
    points: &[Vec<f64>],
    workers: usize,
    progress: &mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send),
) -> Result<Vec<StartRun>, OptimiseError> {
    if workers <= 1 {
        let mut runs = Vec::with_capacity(points.len());
        for (k, u0) in points.iter().enumerate() {
            runs.push(run_start(
                problem,
                layout,
                evaluate,
                (k + 1, points.len()),
                u0,
                progress,
            )?);
        }
        Ok(runs)
    } else {
        run_parallel(problem, layout, evaluate, points, workers, progress)
    }
}

/// Runs the starts on `workers` threads, each taking the next start not yet taken; returns them
/// in start order (or the error of the first start that failed).
fn run_parallel(
    problem: &Problem,
    layout: &Layout,
    evaluate: &Evaluator<'_>,
    points: &[Vec<f64>],
    workers: usize,
    progress: &mut (dyn FnMut(&Progress) -> ControlFlow<()> + Send),
) -> Result<Vec<StartRun>, OptimiseError> {
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let progress = Mutex::new(progress);
    let results: Mutex<Vec<Option<Result<StartRun, OptimiseError>>>> =
        Mutex::new((0..points.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= points.len() {
                        break;
                    }
                    let mut report = |p: &Progress| match progress.lock() {
                        Ok(mut f) => f(p),
                        Err(_) => ControlFlow::Continue(()),
                    };
                    let run = run_start(
                        problem,
                        layout,
                        evaluate,
                        (k + 1, points.len()),
                        &points[k],
                        &mut report,
                    );
                    results.lock().expect("no worker panics while holding it")[k] = Some(run);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("workers finished")
        .into_iter()
        .map(|r| r.expect("every start ran"))
        .collect()
}

/// Refuses an RK4 step above the stability limit at either end of the box, before any work,
/// naming the bound where it fails (the limit falls as damping grows: a faster real eigenvalue).
fn check_stability<M: LinearModel>(problem: &Problem, model: &M) -> Result<(), OptimiseError> {
    let s = &problem.settings;
    for (u, bound, value) in [(0.0, "c_min", s.c_min), (1.0, "c_max", s.c_max)] {
        let mut m = model.clone();
        m.set_damping(&problem.damping(&vec![u; problem.groups.len()]))?;
        s.sim_options(problem.speeds[0])
            .validate(&m)
            .map_err(|e| match e {
                SimError::StepAboveStabilityLimit { dt, limit } => {
                    let allowed = Allowed::from(format!(
                        "<= {} s, the RK4 stability limit with the optimised dampers at ",
                        halfcar_core::error::Num::sig(limit, 5)
                    ))
                    .value_of(bound)
                    .then(format!(" = {value} N·s/m"));
                    OptimiseError::OutOfRange(OutOfRange::new("dt", dt, allowed))
                }
                e => e.into(),
            })?;
    }
    Ok(())
}

/// Peaks of the hull and suspension quantities of `model` with damping `cb`, at `speed` (m/s):
/// bounce, pitch, accel, worst travel, worst tyre force.
fn peaks<M: LinearModel>(
    problem: &Problem,
    model: &M,
    cb: &[f64],
    speed: f64,
) -> Result<[f64; 5], OptimiseError> {
    let s = &problem.settings;
    let mut m = model.clone();
    m.set_damping(cb)?;
    let mut metrics = Metrics::default();
    simulate(&m, &*s.road(speed)?, &s.sim_options(speed), &mut metrics)?;
    // Every channel asked for is one of the run's: the hull's, and one per axle of the model.
    let peak = |c: Channel| {
        metrics
            .channel(c)
            .map(ChannelMetrics::max_abs)
            .expect("a finished run has figures for the hull and every axle")
    };
    let worst = |per_axle: fn(usize) -> Channel| {
        (0..model.axles())
            .map(|i| peak(per_axle(i)))
            .fold(0.0, f64::max)
    };
    Ok([
        peak(Channel::Bounce),
        peak(Channel::Pitch),
        peak(Channel::BounceAccel),
        worst(Channel::Deflection),
        worst(Channel::TyreForce),
    ])
}

fn build_report<M: LinearModel>(
    problem: &Problem,
    model: &M,
    runs: &[StartRun],
    first: &Evaluation,
    b: usize,
    reached: usize,
) -> Result<Report, OptimiseError> {
    let s = &problem.settings;
    let run = &runs[b];
    let damping = problem.damping(&run.last.u);
    let constraints = constraint_checks(problem, &run.last, first);
    let infeasible: Vec<String> = constraints
        .iter()
        .filter(|c| !c.holds)
        .map(|c| c.name.clone())
        .collect();
    let mut tradeoff = Vec::new();
    for &v in &problem.speeds {
        let before = peaks(problem, model, &problem.nominal, v)?;
        let after = peaks(problem, model, &damping, v)?;
        for (k, (name, unit)) in [
            ("bounce", "m"),
            ("pitch", "rad"),
            ("accel", "m/s^2"),
            ("travel", "m"),
            ("tyre_force", "N"),
        ]
        .into_iter()
        .enumerate()
        {
            tradeoff.push(report::tradeoff_entry(name, unit, v, before[k], after[k]));
        }
    }
    Ok(Report {
        damping,
        peak: run.last.objective,
        initial_peak: first.objective,
        iterations: run.iterations,
        stop_reason: run.stop_reason.clone(),
        per_speed: per_speed(
            s,
            &run.last.per_speed,
            &first.per_speed,
            |v, peak, initial| SpeedPeak {
                speed: v,
                peak,
                initial_peak: initial,
            },
        ),
        history: history(run),
        feasible: infeasible.is_empty(),
        infeasible,
        constraints,
        initial_damping: problem.nominal.clone(),
        reduction_pct: if first.objective > 0.0 {
            100.0 * (first.objective - run.last.objective) / first.objective
        } else {
            0.0
        },
        objective: s.objective.to_string(),
        unit: s.objective.unit().into(),
        road: checks::road_text(problem)?,
        positions: model.positions().to_vec(),
        groups: problem
            .groups
            .iter()
            .map(|g| g.iter().map(|i| i + 1).collect())
            .collect(),
        c_min: s.c_min,
        c_max: s.c_max,
        dt: s.dt,
        t_end: s.t_end,
        method: s.method.name().into(),
        starts: StartsSummary {
            count: runs.len(),
            reached_best: reached,
            best: run.start,
        },
        per_start: start_summaries(problem, runs),
        tradeoff,
    })
}

/// One report entry per speed of `s`: `make(speed (m/s), value at the optimum, value at the start)`
/// (the peak and the RMS reports name the two values differently).
fn per_speed<T>(
    s: &Settings,
    last: &[f64],
    first: &[f64],
    make: impl Fn(f64, f64, f64) -> T,
) -> Vec<T> {
    s.speeds
        .iter()
        .enumerate()
        .map(|(k, &v)| make(v, last[k], first[k]))
        .collect()
}
