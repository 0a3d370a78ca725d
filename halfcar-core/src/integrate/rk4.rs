//! Classic fourth-order Runge-Kutta at a fixed step, split where a wheel meets a breakpoint.

use super::Drive;
use crate::error::SimError;
use crate::model::Model;
use crate::response::Observer;
use crate::road::Road;

pub(crate) fn run<M: Model, R: Road + ?Sized, O: Observer>(
    d: &mut Drive<'_, M, R>,
    observer: &mut O,
) -> Result<(), SimError> {
    let model = d.model;
    let mut x = d.initial();
    let mut k1 = model.zero_state();
    let mut k2 = model.zero_state();
    let mut k3 = model.zero_state();
    let mut k4 = model.zero_state();
    let mut tmp = model.zero_state();
    let steps = d.opts.steps();
    for k in 0..steps {
        let (a, b) = (d.time(k), d.time(k + 1));
        let mut s = a;
        loop {
            let e = d.stretch_end(s, b);
            d.enter(s, e);
            let e = d.substep_end(s, e);
            d.eval(s, &x, &mut k1);
            if s == a {
                d.emit(a, &x, &k1, observer)?;
            } else {
                // A breakpoint, or a step's end inside a short curved feature: its state is
                // computed anyway, and the peaks should see it.
                d.emit_between(s, &x, &k1, observer)?;
            }
            let h = e - s;
            axpy(&mut tmp, &x, 0.5 * h, &k1);
            d.eval(s + 0.5 * h, &tmp, &mut k2);
            axpy(&mut tmp, &x, 0.5 * h, &k2);
            d.eval(s + 0.5 * h, &tmp, &mut k3);
            axpy(&mut tmp, &x, h, &k3);
            d.eval(e, &tmp, &mut k4);
            let h6 = h / 6.0;
            for ((((xi, a1), a2), a3), a4) in x
                .as_mut()
                .iter_mut()
                .zip(k1.as_ref())
                .zip(k2.as_ref())
                .zip(k3.as_ref())
                .zip(k4.as_ref())
            {
                *xi += h6 * (a1 + 2.0 * (a2 + a3) + a4);
            }
            if e == b {
                break;
            }
            s = e;
        }
    }
    d.emit_at(d.time(steps), &x, &mut k1, observer)
}

/// `out = x + h k`.
#[inline(always)]
fn axpy<S: AsRef<[f64]> + AsMut<[f64]>>(out: &mut S, x: &S, h: f64, k: &S) {
    for ((o, xi), ki) in out.as_mut().iter_mut().zip(x.as_ref()).zip(k.as_ref()) {
        *o = xi + h * ki;
    }
}
