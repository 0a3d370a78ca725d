//! Classic fourth-order Runge-Kutta at a fixed step, split where a wheel meets a breakpoint.

use super::Drive;
use super::stop::Stop;
use crate::model::Model;
use crate::response::Observer;
use crate::road::Road;

pub(crate) fn run<M: Model, R: Road + ?Sized, O: Observer>(
    d: &mut Drive<'_, M, R>,
    observer: &mut O,
) -> Result<(), Stop> {
    let model = d.model;
    let mut x = d.initial();
    let mut k1 = model.zero_state();
    let mut k2 = model.zero_state();
    let mut k3 = model.zero_state();
    let mut k4 = model.zero_state();
    let mut tmp = model.zero_state();
    let steps = d.opts.steps();
    // Each output time once, from its index counted in a float (exact below 2^53, so
    // [`Drive::time`]'s value): converting an integer per time took 23 of a step's 573
    // instructions (callgrind, the 8x8's long run).
    let (mut index, mut b) = (0.0, d.time(0));
    for _ in 0..steps {
        let a = b;
        index += 1.0;
        b = index * d.opts.dt;
        let mut s = a;
        loop {
            let e = d.stretch_end(s, b);
            d.enter(s, e);
            let e = d.substep_end(s, e);
            d.eval(s, &x, &mut k1);
            // Off the grid: a breakpoint, or a step's end inside a short curved feature; its
            // state is computed anyway, and the peaks should see it.
            d.emit(s, &x, &k1, observer, s == a)?;
            let h = e - s;
            axpy(tmp.as_mut(), x.as_ref(), 0.5 * h, k1.as_ref());
            d.eval(s + 0.5 * h, &tmp, &mut k2);
            axpy(tmp.as_mut(), x.as_ref(), 0.5 * h, k2.as_ref());
            d.eval(s + 0.5 * h, &tmp, &mut k3);
            axpy(tmp.as_mut(), x.as_ref(), h, k3.as_ref());
            d.eval(e, &tmp, &mut k4);
            combine(
                x.as_mut(),
                h,
                [k1.as_ref(), k2.as_ref(), k3.as_ref(), k4.as_ref()],
            );
            if e == b {
                break;
            }
            s = e;
        }
    }
    d.emit_at(d.time(steps), &x, &mut k1, observer)
}

/// `out = x + h k`, over flat slices: the stage state of RK4, shared by the single run, the
/// batched lanes (whose states are flat `f64`s too) and the FMU's Co-Simulation.
///
/// ```
/// let mut out = [0.0; 2];
/// halfcar_core::integrate::rk4_axpy(&mut out, &[1.0, 2.0], 0.5, &[2.0, -2.0]);
/// assert_eq!(out, [2.0, 1.0]);
/// ```
#[inline(always)]
pub fn axpy(out: &mut [f64], x: &[f64], h: f64, k: &[f64]) {
    for ((o, xi), ki) in out.iter_mut().zip(x).zip(k) {
        *o = xi + h * ki;
    }
}

/// The RK4 update `x += h/6 (k1 + 2 k2 + 2 k3 + k4)` over flat slices, for one vehicle and for
/// lanes of them alike (over `Lanes` the vectoriser would pair components, not lanes).
///
/// ```
/// // y' = 1: every stage is 1, and one step of h adds h.
/// let mut x = [0.0];
/// halfcar_core::integrate::rk4_combine(&mut x, 0.1, [&[1.0], &[1.0], &[1.0], &[1.0]]);
/// assert!((x[0] - 0.1).abs() < 1e-15);
/// ```
#[inline(always)]
pub fn combine(x: &mut [f64], h: f64, [k1, k2, k3, k4]: [&[f64]; 4]) {
    let h6 = h / 6.0;
    for ((((xi, a1), a2), a3), a4) in x.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *xi += h6 * (a1 + 2.0 * (a2 + a3) + a4);
    }
}
