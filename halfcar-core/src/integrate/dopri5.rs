//! Adaptive Dormand-Prince 5(4) (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.5) with its
//! fourth-order dense output, integrated stretch by stretch between breakpoints so that the
//! error control never sees a jump in the road.

use super::Drive;
use super::stop::Stop;
use crate::error::SimError;
use crate::model::Model;
use crate::response::Observer;
use crate::road::Road;

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus embedded fourth-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense-output coefficients (Shampine's, as in Hairer's `contd5`).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

pub(crate) fn run<M: Model, R: Road + ?Sized, O: Observer>(
    d: &mut Drive<'_, M, R>,
    observer: &mut O,
) -> Result<(), Stop> {
    let model = d.model;
    let (rtol, atol, dt) = (d.opts.rtol, d.opts.atol, d.opts.dt);
    let steps = d.opts.steps();
    let t_last = d.time(steps);
    let mut x = d.initial();
    let mut y = model.zero_state();
    let mut tmp = model.zero_state();
    let mut dense = model.zero_state();
    let mut rate = model.zero_state();
    let mut k: [M::State; 7] = core::array::from_fn(|_| model.zero_state());
    let mut next = 0; // next output index
    let mut h = dt;
    let mut s = 0.0;
    while s < t_last {
        let stretch = d.stretch_end(s, t_last);
        // Output at the start of the stretch: the road just after it.
        if next <= steps && d.time(next) <= s + 1e-9 * dt {
            d.emit_at(d.time(next), &x, &mut rate, observer)?;
            next += 1;
        }
        let on_grid = next > 0 && (d.time(next - 1) - s).abs() <= 1e-9 * dt;
        d.enter(s, stretch);
        let mut t = s;
        let (k0, _) = k.split_at_mut(1);
        d.eval(t, &x, &mut k0[0]);
        if s > 0.0 && !on_grid {
            // A breakpoint between output times: the peaks should see the road just after it.
            d.emit(s, &x, &k0[0], observer, false)?;
        }
        while t < stretch {
            if stretch - t < 1e-9 * dt {
                break;
            }
            // Never across a division of a short curved stretch: each is a step's end.
            h = h.min(d.substep_end(t, stretch) - t);
            if stretch - (t + h) < 1e-9 * dt {
                h = stretch - t;
            }
            for stage in 1..7 {
                {
                    let out = tmp.as_mut();
                    out.copy_from_slice(x.as_ref());
                    for (j, kj) in k.iter().enumerate().take(stage) {
                        let a = A[stage][j] * h;
                        if a != 0.0 {
                            for (o, v) in out.iter_mut().zip(kj.as_ref()) {
                                *o += a * v;
                            }
                        }
                    }
                }
                if stage == 6 {
                    y.clone_from(&tmp);
                }
                let te = if stage >= 5 { t + h } else { t + C[stage] * h };
                let (done, rest) = k.split_at_mut(stage);
                let _ = done;
                d.eval(te, &tmp, &mut rest[0]);
            }
            let mut err = 0.0;
            for i in 0..x.as_ref().len() {
                let e: f64 = (0..7).map(|j| E[j] * k[j].as_ref()[i]).sum::<f64>() * h;
                let sc = atol + rtol * x.as_ref()[i].abs().max(y.as_ref()[i].abs());
                err += (e / sc) * (e / sc);
            }
            let err = (err / x.as_ref().len() as f64).sqrt();
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            if err <= 1.0 {
                // Outputs strictly inside this step, or at its end when the end is not a breakpoint.
                while next <= steps {
                    let tk = d.time(next);
                    let at_end_of_stretch = tk >= stretch - 1e-9 * dt;
                    if tk > t + h + 1e-9 * dt || at_end_of_stretch {
                        break;
                    }
                    let theta = ((tk - t) / h).clamp(0.0, 1.0);
                    interpolate(&mut dense, &x, &y, &k, h, theta);
                    d.eval(tk, &dense, &mut rate);
                    d.emit(tk, &dense, &rate, observer, true)?;
                    next += 1;
                }
                t += h;
                x.clone_from(&y);
                let (first, last) = k.split_at_mut(6);
                first[0].clone_from(&last[0]);
                if stretch - t >= 1e-9 * dt && next <= steps && d.time(next) > t + 1e-9 * dt {
                    // An accepted step's end inside the stretch, off the output grid: its
                    // state and rate (the last stage) are known, and the peaks should see them.
                    d.road_at(t);
                    d.emit(t, &x, &first[0], observer, false)?;
                }
                h *= fac;
            } else {
                h *= fac;
                if h < 1e-14 * t.max(1.0) {
                    return Err(SimError::StepSizeUnderflow { t, h }.into());
                }
            }
        }
        s = stretch;
    }
    while next <= steps {
        d.emit_at(d.time(next), &x, &mut rate, observer)?;
        next += 1;
    }
    Ok(())
}

/// Dense output at `t + θ h` from a step `x -> y` with stages `k`.
fn interpolate<S: AsRef<[f64]> + AsMut<[f64]>>(
    out: &mut S,
    x: &S,
    y: &S,
    k: &[S; 7],
    h: f64,
    theta: f64,
) {
    let th1 = 1.0 - theta;
    for (i, o) in out.as_mut().iter_mut().enumerate() {
        let (x0, y1) = (x.as_ref()[i], y.as_ref()[i]);
        let diff = y1 - x0;
        let bspl = h * k[0].as_ref()[i] - diff;
        let r4 = diff - h * k[6].as_ref()[i] - bspl;
        let r5: f64 = h * (0..7).map(|j| D[j] * k[j].as_ref()[i]).sum::<f64>();
        *o = x0 + theta * (diff + th1 * (bspl + theta * (r4 + th1 * r5)));
    }
}
