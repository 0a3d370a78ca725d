//! One start: sequential QPs in a trust region, on an exact-penalty merit.
//!
//! The merit of a point is `F / F₀ + ρ max(0, max_c P_c / L_c - target)`: the objective `F` scaled
//! by its value `F₀` at the start, plus the worst constraint peak `P_c` over its limit `L_c`. Each
//! iteration linearises the peaks near their maxima, solves the QP of [`super::qp`], simulates the
//! trial point and accepts it or shrinks the region on the true merit. A point that stops while
//! still violating a constraint raises `ρ` tenfold (up to a cap) and goes on, so that a feasible
//! point is found whenever the constraints allow one.

use std::ops::ControlFlow;

use super::OptimiseError;
use super::bfgs::Bfgs;
use super::peak::{Evaluation, Layout, Row};
use super::problem::Problem;
use super::qp::{Subproblem, solve};
use super::trust::{TrustRegion, Verdict};

/// Samples within this fraction of the current peak (or of a limit) enter the QP.
const ACTIVE_FRACTION: f64 = 0.5;
/// Constraints aim this far inside their limit (relative), so the returned point meets them.
const MARGIN: f64 = 1e-4;
/// First and largest penalty weight.
const RHO: (f64, f64) = (10.0, 1e4);
/// Initial curvature of the QP, `μ I` in scaled units: keeps it strictly convex until the BFGS
/// updates have seen the true curvature.
const MU: f64 = 1e-3;
/// Largest trust radius, as a fraction of the box.
const MAX_RADIUS: f64 = 0.5;

/// Where the optimisation is, handed to a callback after every iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Start being run, 1-based.
    pub start: usize,
    /// Number of starts.
    pub starts: usize,
    /// Iteration of this start, 1-based (0: the start point was just evaluated).
    pub iteration: usize,
    /// The objective at the current point.
    pub peak: f64,
    /// The trust radius, N·s/m.
    pub radius: f64,
}

/// One iteration in the history.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Iterate {
    pub iteration: usize,
    /// Objective at the current point after the iteration.
    pub peak: f64,
    /// ∞-norm of the accepted step, N·s/m (0 when rejected).
    pub step: f64,
    /// Trust radius after the iteration, N·s/m.
    pub radius: f64,
    pub accepted: bool,
}

/// What one start gives.
#[derive(Clone, Debug)]
pub(crate) struct StartRun {
    /// 1-based.
    pub start: usize,
    pub first: Evaluation,
    pub last: Evaluation,
    pub history: Vec<Iterate>,
    pub iterations: usize,
    pub stop_reason: String,
}

/// The worst constraint peak over its limit, minus `target`; <= 0 when all hold with the margin.
pub(crate) fn violation(problem: &Problem, e: &Evaluation, target: f64) -> f64 {
    problem
        .limits
        .iter()
        .zip(&e.limits)
        .map(|(&(_, limit), &value)| value / limit - target)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Within this (scaled) distance of a bound, a point is on it: the interior-point QP stops a
/// hair inside its bounds, and `c_max` reads better than `c_max - 0.002 N·s/m`.
const SNAP: f64 = 1e-7;

/// `u` clamped into [0, 1] and snapped onto a bound it is within [`SNAP`] of.
fn snap(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    if u < SNAP {
        0.0
    } else if u > 1.0 - SNAP {
        1.0
    } else {
        u
    }
}

/// `Σ λ_k (g_k(trial) - g_k)` over the rows of the QP just solved (objective and constraints).
fn lagrangian_change(
    trial: &Evaluation,
    width: f64,
    objective: &[Row],
    objective_duals: &[f64],
    limits: &[Row],
    limit_duals: &[f64],
) -> Vec<f64> {
    let m = trial.u.len();
    let mut dg = vec![0.0; m];
    for (rows, duals) in [(objective, objective_duals), (limits, limit_duals)] {
        for (row, &lambda) in rows.iter().zip(duals) {
            if lambda <= 0.0 {
                continue;
            }
            if let Some(g) = trial.gradient_like(row, width) {
                for j in 0..m {
                    dg[j] += lambda * (g[j] - row.grad[j]);
                }
            }
        }
    }
    dg
}

/// Evaluates the objective and the constraints at a scaled point: by simulation with
/// sensitivities (peaks) or in the frequency domain (RMS values).
pub(crate) type Evaluator<'a> = dyn Fn(&[f64]) -> Result<Evaluation, OptimiseError> + Sync + 'a;

/// Runs start number `start` (1-based) from the scaled point `u0`.
pub(crate) fn run_start(
    problem: &Problem,
    layout: &Layout,
    evaluate: &Evaluator<'_>,
    (start, starts): (usize, usize),
    u0: &[f64],
    progress: &mut dyn FnMut(&Progress) -> ControlFlow<()>,
) -> Result<StartRun, OptimiseError> {
    let s = &problem.settings;
    let width = problem.width();
    let limits: Vec<f64> = problem.limits.iter().map(|&(_, l)| l).collect();
    let target = 1.0 - MARGIN;
    let weights = problem.epigraph_weights();
    let first = evaluate(u0)?;
    let scale = if first.objective > 0.0 {
        first.objective
    } else {
        1.0
    };
    let mut rho = RHO.0;
    let merit = |e: &Evaluation, rho: f64| {
        e.objective / scale + rho * violation(problem, e, target).max(0.0)
    };
    let mut tr = TrustRegion::new(s.initial_radius, MAX_RADIUS);
    let mut hessian = Bfgs::new(problem.groups.len(), MU);
    let mut current = first.clone();
    let mut history = vec![Iterate {
        iteration: 0,
        peak: current.objective,
        step: 0.0,
        radius: tr.radius * width,
        accepted: true,
    }];
    if progress(&Progress {
        start,
        starts,
        iteration: 0,
        peak: current.objective,
        radius: tr.radius * width,
    })
    .is_break()
    {
        return Err(OptimiseError::Stopped);
    }
    let mut stop_reason = format!("iteration cap ({} iterations)", s.max_iterations);
    let mut iterations = 0;
    for it in 1..=s.max_iterations {
        iterations = it;
        let objective = current.objective_rows(layout, scale, width, ACTIVE_FRACTION);
        let limit_rows = current.limit_rows(layout, &limits, target, width, ACTIVE_FRACTION);
        let lo: Vec<f64> = current.u.iter().map(|&u| -tr.radius.min(u)).collect();
        let hi: Vec<f64> = current.u.iter().map(|&u| tr.radius.min(1.0 - u)).collect();
        let step = match solve(&Subproblem {
            objective: &objective,
            weights: &weights,
            limits: &limit_rows,
            lo: &lo,
            hi: &hi,
            hessian: hessian.matrix(),
            rho,
        }) {
            Ok(step) => step,
            // A limit missed by orders of magnitude (a tyre force of 1e-3 N against 125 kN)
            // makes the elastic rows too large for clarabel, which then calls the QP
            // infeasible: the point reached is the answer, reported as infeasible.
            Err(status) if violation(problem, &current, target) > 0.0 => {
                stop_reason = format!(
                    "constraints out of reach (the QP of iteration {it} could not be solved: clarabel status {status})"
                );
                break;
            }
            Err(status) => {
                return Err(OptimiseError::Qp {
                    start,
                    iteration: it,
                    status,
                });
            }
        };
        let phi = merit(&current, rho);
        // The model at the current point: its lobes' interpolated peaks, a hair above the
        // sampled ones; the prediction is the model's own decrease.
        let model_here = weights
            .iter()
            .enumerate()
            .map(|(g, w)| {
                w * objective
                    .iter()
                    .filter(|r| r.group == g)
                    .map(|r| r.value)
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .sum::<f64>()
            + rho * limit_rows.iter().map(|r| r.value).fold(0.0, f64::max);
        let predicted = model_here - step.model;
        let norm = step.du.iter().fold(0.0f64, |a, d| a.max(d.abs()));
        let mut stop = None;
        let mut accepted = false;
        if predicted <= s.decrease_tolerance * phi || norm < 0.1 * s.step_tolerance {
            stop = Some(format!(
                "small predicted decrease ({:.1e} < {:.0e} of the peak)",
                predicted.max(0.0) / phi,
                s.decrease_tolerance
            ));
        } else {
            let trial_u: Vec<f64> = current
                .u
                .iter()
                .zip(&step.du)
                .map(|(u, d)| snap(u + d))
                .collect();
            let trial = evaluate(&trial_u)?;
            let actual = phi - merit(&trial, rho);
            // Curvature from the step, accepted or not: the change of the gradient of the
            // Lagrangian over the same lobes, weighed by the QP's multipliers.
            let ds: Vec<f64> = trial_u.iter().zip(&current.u).map(|(a, b)| a - b).collect();
            let dg = lagrangian_change(
                &trial,
                width,
                &objective,
                &step.objective_duals,
                &limit_rows,
                &step.limit_duals,
            );
            hessian.update(&ds, &dg);
            if tr.judge(predicted, actual, norm) == Verdict::Accept {
                current = trial;
                accepted = true;
                if norm < s.step_tolerance {
                    stop = Some(format!(
                        "small step ({:.3} N·s/m < {:.3} N·s/m)",
                        norm * width,
                        s.step_tolerance * width
                    ));
                }
            }
            if stop.is_none() && tr.radius < s.step_tolerance {
                stop = Some(format!(
                    "small step (trust radius {:.3} N·s/m < {:.3} N·s/m)",
                    tr.radius * width,
                    s.step_tolerance * width
                ));
            }
        }
        history.push(Iterate {
            iteration: it,
            peak: current.objective,
            step: if accepted { norm * width } else { 0.0 },
            radius: tr.radius * width,
            accepted,
        });
        if progress(&Progress {
            start,
            starts,
            iteration: it,
            peak: current.objective,
            radius: tr.radius * width,
        })
        .is_break()
        {
            return Err(OptimiseError::Stopped);
        }
        if let Some(reason) = stop {
            // Stopped outside the constraints: weigh them more and go on, while the cap allows.
            if violation(problem, &current, target) > 0.0 && rho < RHO.1 {
                rho *= 10.0;
                tr = TrustRegion::new(s.initial_radius, MAX_RADIUS);
                continue;
            }
            stop_reason = reason;
            break;
        }
    }
    Ok(StartRun {
        start,
        first,
        last: current,
        history,
        iterations,
        stop_reason,
    })
}
