//! The exact solution of the linear system for a road linear between breakpoints: over a step of
//! length h with the road going from u to u + h w,
//! `x(h) = Φ x(0) + Γ₀ u + Γ₁ w`, read off the exponential of the augmented matrix
//! `[[A, B, 0], [0, 0, I], [0, 0, 0]] h` (Van Loan's block form of the first-order hold).

use nalgebra::{DMatrix, DVector, DVectorView};

use super::Drive;
use crate::error::SimError;
use crate::model::Model;
use crate::response::Observer;
use crate::road::Road;

/// The transition matrices of one step length.
struct Transition {
    h: f64,
    phi: DMatrix<f64>,
    gamma0: DMatrix<f64>,
    gamma1: DMatrix<f64>,
}

impl Transition {
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Self {
        let (n, m) = (a.nrows(), b.ncols());
        let mut big = DMatrix::zeros(n + 2 * m, n + 2 * m);
        big.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        big.view_mut((0, n), (n, m)).copy_from(&(b * h));
        big.view_mut((n, n + m), (m, m)).fill_diagonal(h);
        let e = big.exp();
        Transition {
            h,
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma0: e.view((0, n), (n, m)).into_owned(),
            gamma1: e.view((0, n + m), (n, m)).into_owned(),
        }
    }
}

pub(crate) fn run<M: Model, R: Road + ?Sized, O: Observer>(
    d: &mut Drive<'_, M, R>,
    observer: &mut O,
) -> Result<(), SimError> {
    let model = d.model;
    let (a, b) = model.matrices().state_space();
    let full = Transition::new(&a, &b, d.opts.dt);
    let mut x = model.zero_state();
    let mut rate = model.zero_state();
    let wheels = model.axles();
    let mut u = DVector::zeros(wheels);
    let mut w = DVector::zeros(wheels);
    let mut next = DVector::zeros(x.as_ref().len());
    let steps = d.opts.steps();
    for k in 0..steps {
        let (t0, t1) = (d.time(k), d.time(k + 1));
        let mut s = t0;
        loop {
            let e = d.stretch_end(s, t1);
            d.enter(s, e);
            d.eval(s, &x, &mut rate);
            if s == t0 {
                d.emit(t0, &x, &rate, observer)?;
            }
            u.copy_from_slice(d.road.as_ref());
            d.road_at(e);
            let h = e - s;
            for (wi, (ue, us)) in w.iter_mut().zip(d.road.as_ref().iter().zip(u.iter())) {
                *wi = (ue - us) / h;
            }
            // Sub-steps cut at a breakpoint are rare: their transitions are built on the spot.
            // A whole step's length, (k+1)·dt - k·dt, differs from dt by rounding only: the
            // transition of dt is then exact to the same rounding.
            let local;
            let tr = if (h - full.h).abs() <= 1e-12 * full.h {
                &full
            } else {
                local = Transition::new(&a, &b, h);
                &local
            };
            let xs = DVectorView::from_slice(x.as_ref(), x.as_ref().len());
            next.gemv(1.0, &tr.phi, &xs, 0.0);
            next.gemv(1.0, &tr.gamma0, &u, 1.0);
            next.gemv(1.0, &tr.gamma1, &w, 1.0);
            x.as_mut().copy_from_slice(next.as_slice());
            if e == t1 {
                break;
            }
            s = e;
        }
    }
    d.emit_at(d.time(steps), &x, &mut rate, observer)
}
