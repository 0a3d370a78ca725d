//! The trust-region subproblem: a convex QP in epigraph form, solved by clarabel.
//!
//! Over the step `Δu` (scaled damping), the epigraph variable `s` of the peak and an elastic
//! variable `σ >= 0` of the constraints:
//!
//! ```text
//! min  s + ρ σ + ½ Δuᵀ B Δu
//! s.t. y_k + g_k · Δu <= s           every active sample of the objective (y_k = w |y(t_k)|)
//!      z_k + h_k · Δu <= σ           every active sample of a constraint (z_k = |z(t_k)|/limit - target)
//!      σ >= 0,   lo <= Δu <= hi      box bounds intersected with the trust region
//! ```
//!
//! `B` is a positive definite (quasi-Newton) model of the curvature of the Lagrangian, at least
//! `μ I`: with `B = μ I` this is the proximal epigraph QP `min s + (μ/2)‖Δu‖²`.
//!
//! A mean over speeds of each speed's largest piece (`AcrossSpeeds::Mean`) has one epigraph variable per
//! speed, `min Σ_s s_s / S + ρ σ + ...` with each row bounded by its own speed's `s_s`: exact
//! where the largest piece of a speed switches, where one linearised piece per speed is not.
//!
//! The elastic `σ` (an exact ℓ∞ penalty) keeps every subproblem feasible, so a constraint that the
//! linearisation cannot meet shows as `σ > 0` rather than as a solver failure.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

use super::peak::Row;

/// One subproblem.
pub(crate) struct Subproblem<'a> {
    pub objective: &'a [Row],
    /// The weight of each epigraph variable (the objective rows' groups): `[1]` for a worst
    /// case, `1/S` each for a mean over `S` speeds.
    pub weights: &'a [f64],
    pub limits: &'a [Row],
    /// Lower and upper bounds of the step, per parameter (`lo <= 0 <= hi`).
    pub lo: &'a [f64],
    pub hi: &'a [f64],
    /// The curvature model `B`, `m x m` row-major, symmetric positive definite.
    pub hessian: &'a [f64],
    /// Weight of the constraint violation.
    pub rho: f64,
}

/// The minimiser of a subproblem.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Step {
    pub du: Vec<f64>,
    /// The model of the merit at the step, `Σ w_g s_g + ρ σ + ½ Δuᵀ B Δu`.
    pub model: f64,
    /// Its constraint part, `σ`.
    pub sigma: f64,
    /// Multipliers of the objective rows (summing to each group's weight) and of the constraint
    /// rows.
    pub objective_duals: Vec<f64>,
    pub limit_duals: Vec<f64>,
}

/// Solves `sub`; `Err` carries clarabel's status when it did not solve it.
pub(crate) fn solve(sub: &Subproblem<'_>) -> Result<Step, String> {
    let m = sub.lo.len();
    let ng = sub.weights.len();
    let (is, isig) = (m, m + ng);
    let nvar = m + ng + 1;
    // P: B on the step only, upper triangle (clarabel reads no other part).
    let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..m {
        for i in 0..=j {
            pi.push(i);
            pj.push(j);
            pv.push(sub.hessian[i * m + j]);
        }
    }
    let p = CscMatrix::new_from_triplets(nvar, nvar, pi, pj, pv);
    let mut q = vec![0.0; nvar];
    q[is..isig].copy_from_slice(sub.weights);
    q[isig] = sub.rho;
    let (mut rows, mut cols, mut vals, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut r = 0;
    let mut push = |grad: &[f64], extra: Option<usize>, rhs: f64, b: &mut Vec<f64>| {
        for (j, &g) in grad.iter().enumerate() {
            if g != 0.0 {
                rows.push(r);
                cols.push(j);
                vals.push(g);
            }
        }
        if let Some(e) = extra {
            rows.push(r);
            cols.push(e);
            vals.push(-1.0);
        }
        b.push(rhs);
        r += 1;
    };
    for row in sub.objective {
        push(&row.grad, Some(is + row.group), -row.value, &mut b);
    }
    for row in sub.limits {
        push(&row.grad, Some(isig), -row.value, &mut b);
    }
    push(&[], Some(isig), 0.0, &mut b); // -σ <= 0
    let mut unit = vec![0.0; m];
    for j in 0..m {
        unit.fill(0.0);
        unit[j] = 1.0;
        push(&unit, None, sub.hi[j], &mut b);
        unit[j] = -1.0;
        push(&unit, None, -sub.lo[j], &mut b);
    }
    let a = CscMatrix::new_from_triplets(r, nvar, rows, cols, vals);
    let cones = [NonnegativeConeT(r)];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(200)
        .build()
        .map_err(|e| format!("settings: {e:?}"))?;
    let mut solver =
        DefaultSolver::new(&p, &q, &a, &b, &cones, settings).map_err(|e| format!("{e:?}"))?;
    solver.solve();
    let sol = &solver.solution;
    match sol.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            // Clip the step into its bounds: an interior-point solution sits a hair inside or out.
            let du: Vec<f64> = (0..m)
                .map(|j| sol.x[j].clamp(sub.lo[j], sub.hi[j]))
                .collect();
            let sigma = sol.x[isig].max(0.0);
            let quad: f64 = (0..m)
                .map(|i| {
                    (0..m)
                        .map(|j| du[i] * sub.hessian[i * m + j] * du[j])
                        .sum::<f64>()
                })
                .sum();
            let (no, nl) = (sub.objective.len(), sub.limits.len());
            let epigraphs: f64 = (0..ng).map(|g| sub.weights[g] * sol.x[is + g]).sum();
            Ok(Step {
                model: epigraphs + sub.rho * sigma + 0.5 * quad,
                objective_duals: sol.z[..no].iter().map(|z| z.max(0.0)).collect(),
                limit_duals: sol.z[no..no + nl].iter().map(|z| z.max(0.0)).collect(),
                du,
                sigma,
            })
        }
        other => Err(format!("{other:?}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(value: f64, grad: &[f64]) -> Row {
        Row {
            value,
            grad: grad.to_vec(),
            lobe: None,
            group: 0,
        }
    }

    #[test]
    fn minimax_of_two_lines_balances_them() {
        // max(1 + x, 1 - 2x): minimised at x = 0 with value 1; from the rows at Δ = 0 both are 1.
        // Shifted: max(2 + x, 0.5 - 2x) over |x| <= 1: minimum at x = -0.5, value 1.5.
        let obj = [row(2.0, &[1.0]), row(0.5, &[-2.0])];
        let s = solve(&Subproblem {
            objective: &obj,
            weights: &[1.0],
            limits: &[],
            lo: &[-1.0],
            hi: &[1.0],
            hessian: &[1e-9],
            rho: 10.0,
        })
        .unwrap();
        assert!((s.du[0] + 0.5).abs() < 1e-6, "{s:?}");
        assert!((s.model - 1.5).abs() < 1e-6);
        // Both rows active, multipliers 2/3 and 1/3 balance the slopes: 2/3 - 2/3 = 0.
        assert!((s.objective_duals[0] - 2.0 / 3.0).abs() < 1e-6, "{s:?}");
        assert!((s.objective_duals[1] - 1.0 / 3.0).abs() < 1e-6);
    }

    #[test]
    fn trust_region_and_constraints_bind() {
        // min x subject to the box [-0.1, 0.1] and 0.2 - ... : a constraint 0.05 + (-1) x <= 0
        // (x >= 0.05) keeps the step at 0.05 instead of the box's -0.1.
        let obj = [row(1.0, &[1.0])];
        let lim = [row(0.05, &[-1.0])];
        let sub = Subproblem {
            objective: &obj,
            weights: &[1.0],
            limits: &lim,
            lo: &[-0.1],
            hi: &[0.1],
            hessian: &[1e-6],
            rho: 100.0,
        };
        let s = solve(&sub).unwrap();
        assert!((s.du[0] - 0.05).abs() < 1e-6 && s.sigma < 1e-7, "{s:?}");
        // A constraint the box cannot meet (x >= 0.3): σ takes up the rest, never a failure.
        let lim = [row(0.3, &[-1.0])];
        let s = solve(&Subproblem {
            limits: &lim,
            ..sub
        })
        .unwrap();
        assert!(
            (s.du[0] - 0.1).abs() < 1e-6 && (s.sigma - 0.2).abs() < 1e-6,
            "{s:?}"
        );
    }
}
