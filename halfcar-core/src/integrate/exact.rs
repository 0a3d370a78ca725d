//! The exact solution of the linear system for a road linear between breakpoints: over a step of
//! length h with the road going from u to u + h w,
//! `x(h) = Φ x(0) + Γ₀ u + Γ₁ w`, read off the exponential of the augmented matrix
//! `[[A, B, 0], [0, 0, I], [0, 0, 0]] h` (Van Loan's block form of the first-order hold).

use nalgebra::{DMatrix, DVector};

use super::Drive;
use super::stop::Stop;
use crate::model::LinearModel;
use crate::response::Observer;
use crate::road::Road;

/// The transition matrices of one step length.
struct Transition {
    phi: DMatrix<f64>,
    gamma0: DMatrix<f64>,
    gamma1: DMatrix<f64>,
}

/// What a run did that its output does not show.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Work {
    /// Transitions built (matrix exponentials): one for the output step, one for each part of
    /// a step that a breakpoint cuts.
    pub transitions: usize,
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
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma0: e.view((0, n), (n, m)).into_owned(),
            gamma1: e.view((0, n + m), (n, m)).into_owned(),
        }
    }
}

pub(crate) fn run<M: LinearModel, R: Road + ?Sized, O: Observer>(
    d: &mut Drive<'_, M, R>,
    observer: &mut O,
) -> Result<Work, Stop> {
    let model = d.model;
    let (a, b) = model.matrices().state_space();
    let full = Transition::new(&a, &b, d.opts.dt);
    let mut work = Work { transitions: 1 };
    let mut x = d.initial();
    let mut rate = model.zero_state();
    let wheels = model.axles();
    let mut u = DVector::zeros(wheels);
    let mut w = DVector::zeros(wheels);
    let mut next = DVector::zeros(x.as_ref().len());
    // Stepped about a datum, the road height under the front wheel at the start: a level road
    // of height d has the equilibrium d·e (bounce and wheels d), and `Φ (x - d e) + Γ₀ (u - d)`
    // keeps the digits that `Φ x + Γ₀ u` loses to cancellation when d is large. Exact
    // arithmetic gives the same; on a road at 0 at the start (the paper's) it is the same bits.
    let datum = super::road_at_start(model, d.road(), d.opts.speed)[0];
    let mut shifted = DVector::zeros(x.as_ref().len());
    let datum_of = |j: usize| {
        if j == 0 || (2..2 + wheels).contains(&j) {
            datum
        } else {
            0.0
        }
    };
    let steps = d.opts.steps();
    for k in 0..steps {
        let (t0, t1) = (d.time(k), d.time(k + 1));
        let mut s = t0;
        loop {
            let e = d.stretch_end(s, t1);
            d.enter(s, e);
            d.eval(s, &x, &mut rate);
            // Off the grid at a breakpoint: the peaks should see the road after it.
            d.emit(s, &x, &rate, observer, s == t0)?;
            u.copy_from_slice(d.road.as_ref());
            u.add_scalar_mut(-datum);
            d.road_at(e);
            let h = e - s;
            for (wi, (ue, us)) in w.iter_mut().zip(d.road.as_ref().iter().zip(u.iter())) {
                *wi = (ue - datum - us) / h;
            }
            // A whole output step is known by its ends, never by its float length: (k+1)·dt -
            // k·dt drifts from dt by ulps of t, and a length test rebuilt a matrix exponential
            // at nearly every step past t = 100 s. The transition of dt is exact to the same
            // rounding. Sub-steps cut at a breakpoint are rare: theirs are built on the spot.
            let local;
            let tr = if s == t0 && e == t1 {
                &full
            } else {
                local = Transition::new(&a, &b, h);
                work.transitions += 1;
                &local
            };
            for (j, (sj, &xj)) in shifted.iter_mut().zip(x.as_ref()).enumerate() {
                *sj = xj - datum_of(j);
            }
            next.gemv(1.0, &tr.phi, &shifted, 0.0);
            next.gemv(1.0, &tr.gamma0, &u, 1.0);
            next.gemv(1.0, &tr.gamma1, &w, 1.0);
            for (j, (xj, &nj)) in x.as_mut().iter_mut().zip(next.iter()).enumerate() {
                *xj = nj + datum_of(j);
            }
            if e == t1 {
                break;
            }
            s = e;
        }
    }
    d.emit_at(d.time(steps), &x, &mut rate, observer)?;
    Ok(work)
}

#[cfg(test)]
mod tests {
    use super::{Drive, run};
    use crate::road::Step;
    use crate::{Channel, Method, Metrics, Observer, Paper4x4, SimOptions};

    /// Over 1000 s, where `(k+1)·dt - k·dt` is 1e-11 dt away from dt, the whole steps share one
    /// transition: one for dt, and one for each part of a step a wheel's breakpoint cuts.
    #[test]
    fn whole_steps_share_one_transition_however_long_the_run() {
        let car = Paper4x4::paper();
        let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
        let opts = SimOptions {
            speed: 10.0,
            t_end: 1000.0,
            dt: 1e-2,
            method: Method::Exact,
            ..SimOptions::default()
        };
        opts.validate(&car).unwrap();
        let mut m = Metrics::default();
        let work = run(&mut Drive::new(&car, &step, &opts), &mut m).unwrap();
        m.finish();
        let built = work.transitions;
        // Two wheels, each cutting one step in two where it meets the step.
        assert!(built <= 1 + 2 * 2, "{built} transitions for 100 000 steps");
        assert!((m.channel(Channel::Bounce).unwrap().last - 0.1).abs() < 1e-9);
    }
}
