//! The frequency sweep behind the RMS objectives: what does not depend on the damping (the road
//! under each wheel and its forcing) prepared once per band, then per evaluation one
//! factorisation per frequency whose solves give every requested channel's mean square and its
//! damping gradient, integrated as they are solved (no response is stored).
//!
//! The numbers are those of [`frequency_response_at`](crate::frequency_response_at) followed by
//! the trapezoid rule of [`trapezoid`](halfcar_core::ride::trapezoid) over `|H|² G` (and
//! `2 Re(H* dH) G` for the gradient), in the same order of operations: the optimum's value is
//! the random response's to the last bit.

use core::f64::consts::PI;

use halfcar_core::Channel;
use nalgebra::Complex;

use crate::error::ModalError;
use crate::frf::Solver;
use crate::random::{Band, state_response};

/// The road side of a band: `d_i(f)` under each wheel and the forcing `B d(f)`, per frequency.
#[derive(Clone, Debug)]
pub(crate) struct Prepared {
    axles: usize,
    dofs: usize,
    /// `axles` values per frequency.
    road: Vec<Complex<f64>>,
    /// `dofs` values per frequency.
    forcing: Vec<Complex<f64>>,
}

impl Prepared {
    /// The road side of `band` for the layout and road inputs of `solver`.
    pub fn new(solver: &Solver, band: &Band) -> Self {
        let (axles, dofs) = (solver.positions.len(), solver.dofs());
        let nf = band.f_hz.len();
        let mut road = vec![Complex::from(0.0); nf * axles];
        let mut forcing = vec![Complex::from(0.0); nf * dofs];
        for (k, &f) in band.f_hz.iter().enumerate() {
            let d = &mut road[k * axles..(k + 1) * axles];
            solver.phasors(2.0 * PI * f, d);
            solver.forcing(d, &mut forcing[k * dofs..(k + 1) * dofs]);
        }
        Prepared {
            axles,
            dofs,
            road,
            forcing,
        }
    }
}

/// One mean square to integrate: a channel and its weighting gain `|W(f)|²` on the band's grid
/// (none: unweighted).
pub(crate) type Request<'a> = (Channel, Option<&'a [f64]>);

/// The mean square of each of `requests` over `band`, with its derivative by each damping
/// parameter of `groups` (per N·s/m), for the system of `solver` (its damping is the point).
///
/// A frequency where the system is singular is an error naming it.
pub(crate) fn mean_squares(
    band: &Band,
    prepared: &Prepared,
    solver: &mut Solver,
    groups: &[Vec<usize>],
    requests: &[Request<'_>],
) -> Result<Vec<(f64, Vec<f64>)>, ModalError> {
    let (n, axles, ng) = (prepared.dofs, prepared.axles, groups.len());
    debug_assert_eq!((n, axles), (solver.dofs(), solver.positions.len()));
    let nr = requests.len();
    let mut x = vec![Complex::from(0.0); n];
    let mut dx = vec![Complex::from(0.0); n * ng];
    // The derivative columns, each as a response of its own.
    let mut cols = vec![Complex::from(0.0); n * ng];
    let mut ms = vec![0.0; nr];
    let mut grads = vec![0.0; nr * ng];
    // The integrands at the previous frequency (the trapezoid's left ends) and at this one.
    let (mut y0, mut y1) = (vec![0.0; nr], vec![0.0; nr]);
    let (mut d0, mut d1) = (vec![0.0; nr * ng], vec![0.0; nr * ng]);
    let f = &band.f_hz;
    for k in 0..f.len() {
        let w = 2.0 * PI * f[k];
        let road = &prepared.road[k * axles..(k + 1) * axles];
        x.copy_from_slice(&prepared.forcing[k * n..(k + 1) * n]);
        if !solver.solve(w, &mut x) {
            return Err(ModalError::Singular { f_hz: f[k] });
        }
        if ng > 0 {
            solver.derivatives(w, &x, groups, &mut dx);
            for g in 0..ng {
                for r in 0..n {
                    cols[g * n + r] = dx[r * ng + g];
                }
            }
        }
        for (q, &(channel, gain)) in requests.iter().enumerate() {
            let weigh = |p: f64| gain.map_or(p, |wk| p * wk[k]);
            let h = state_response(channel, &x, Some(road), w, solver, band.seat);
            y1[q] = weigh(h.norm_sqr() * band.g[k]);
            for g in 0..ng {
                let dh = state_response(
                    channel,
                    &cols[g * n..(g + 1) * n],
                    None,
                    w,
                    solver,
                    band.seat,
                );
                d1[q * ng + g] = weigh(2.0 * (h.conj() * dh).re * band.g[k]);
            }
        }
        if k > 0 {
            let df = f[k] - f[k - 1];
            for q in 0..nr {
                ms[q] += 0.5 * df * (y0[q] + y1[q]);
            }
            for (j, g) in grads.iter_mut().enumerate() {
                *g += 0.5 * df * (d0[j] + d1[j]);
            }
        }
        core::mem::swap(&mut y0, &mut y1);
        core::mem::swap(&mut d0, &mut d1);
    }
    Ok((0..nr)
        .map(|q| (ms[q], grads[q * ng..(q + 1) * ng].to_vec()))
        .collect())
}
