//! What the model can answer: checks that refuse a vehicle the linear half-car cannot describe
//! (errors), and warnings about runs whose numbers lose accuracy (returned, for the caller to
//! show).

use nalgebra::Complex;

use crate::error::{Num, SimError};
use crate::integrate::{Method, SimOptions};
use crate::model::Model;
use crate::params::Params;
use crate::ride::{GRAVITY, static_loads};
use crate::road::Road;

pub use crate::limits::MIN_PITCH_RATIO;

/// RK4 steps above this fraction of the stability limit get a warning with the accuracy lost.
pub const RK4_WARN_FRACTION: f64 = 0.5;

/// A road feature (obstacle length, shortest wavelength) shorter than this many output steps of
/// travel gets a warning: the output samples cannot show it (the peaks still do: the
/// integrators step through short curved features and report the states between samples).
pub const MIN_FEATURE_STEPS: f64 = 3.0;

/// The pitch stiffness about the elastic centre over the pitch inertia, divided by the largest
/// stiffness-to-mass ratio of the model (`Σ kb / mb`, `Σ kb l² / Iy`, `(kb + kw) / mw`): how far
/// the pitch mode sits below the rounding of the model's matrices. 4.5e-3 for the paper's 4x4;
/// about `1e-3 (wheelbase / 2.4 m)²` for Table 1 values.
///
/// ```
/// use halfcar_core::{integrate::pitch_conditioning, Params};
/// let good = pitch_conditioning(&[2.38, -2.38], &Params::paper(2));
/// let bad = pitch_conditioning(&[1e-9, 0.0], &Params::paper(2));
/// assert!(good > 1e-3 && bad < 1e-20);
/// ```
pub fn pitch_conditioning(positions: &[f64], p: &Params) -> f64 {
    let k: Vec<f64> = (0..positions.len())
        .map(|i| p.kb[i] * p.kw[i] / (p.kb[i] + p.kw[i]))
        .collect();
    let sk: f64 = k.iter().sum();
    let c = k.iter().zip(positions).map(|(k, l)| k * l).sum::<f64>() / sk;
    let centred: f64 = k
        .iter()
        .zip(positions)
        .map(|(k, l)| k * (l - c) * (l - c))
        .sum();
    let mut fastest = p.kb.iter().sum::<f64>() / p.mb;
    fastest = fastest.max(
        p.kb.iter()
            .zip(positions)
            .map(|(k, l)| k * l * l)
            .sum::<f64>()
            / p.iy,
    );
    for i in 0..positions.len() {
        fastest = fastest.max((p.kb[i] + p.kw[i]) / p.mw[i]);
    }
    centred / p.iy / fastest
}

/// Checks that the hull can stand on the layout: its pitch stiffness is above rounding
/// ([`MIN_PITCH_RATIO`], else [`SimError::IllConditionedPitch`]) and every axle carries a
/// positive static load under gravity (else [`SimError::AxleLoad`] naming the first axle that
/// does not). Part of [`check_model`](crate::integrate::check_model), which every command of
/// the CLI runs on its vehicle; not of `SimOptions::validate`, since the equations of motion
/// themselves are well posed for any layout.
///
/// ```
/// use halfcar_core::{integrate::check_statics, Params, SimError};
/// check_statics(&[2.38, -2.38], &Params::paper(2)).unwrap();
/// let e = check_statics(&[-1.0, -2.0], &Params::paper(2)).unwrap_err();
/// assert!(matches!(e, SimError::AxleLoad { axle: 2, .. }), "{e}");
/// ```
pub fn check_statics(positions: &[f64], p: &Params) -> Result<(), SimError> {
    let ratio = pitch_conditioning(positions, p);
    if ratio.is_nan() || ratio < MIN_PITCH_RATIO {
        let wheelbase = positions[0] - positions[positions.len() - 1];
        return Err(SimError::IllConditionedPitch {
            wheelbase,
            ratio,
            // The ratio grows as the square of the spacing (for spacings about the CG).
            needed: wheelbase * (MIN_PITCH_RATIO / ratio).sqrt(),
        });
    }
    let loads = static_loads(positions, p, GRAVITY);
    if let Some(i) = loads.iter().position(|&w| w.is_nan() || w <= 0.0) {
        return Err(SimError::AxleLoad {
            axle: i + 1,
            load: loads[i],
            weight: GRAVITY * (p.mb + p.mw.iter().sum::<f64>()),
        });
    }
    Ok(())
}

/// An RK4 step above [`RK4_WARN_FRACTION`] of the model's stability limit: allowed, but the
/// mode that limits it is stepped with the error given. `Display` gives the sentence without
/// advice (each command adds what its own flags can do about it, as [`warnings`] adds
/// `simulate`'s).
///
/// ```
/// use halfcar_core::{integrate::rk4_warning, Paper4x4};
/// let car = Paper4x4::paper();
/// assert!(rk4_warning(&car, 1e-3).is_none());
/// let w = rk4_warning(&car, 0.03).unwrap();
/// assert!(w.dt / w.limit > 0.5 && w.dt / w.limit < 1.0);
/// assert!(w.to_string().starts_with("dt = 0.03 s is 88 % of the RK4 stability limit 0.03396 s"), "{w}");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rk4Warning {
    /// The step, s.
    pub dt: f64,
    /// The model's RK4 stability limit, s.
    pub limit: f64,
    /// The eigenvalue stepped with the largest error, 1/s (imaginary part >= 0).
    pub eigenvalue: Complex<f64>,
    /// Its relative error per step, `|R(λ dt) e^(-λ dt) - 1|`.
    pub error: f64,
}

impl core::fmt::Display for Rk4Warning {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let lambda = self.eigenvalue;
        write!(
            f,
            "dt = {} s is {:.0} % of the RK4 stability limit {} s: the mode at {} Hz (eigenvalue {}{}{}i 1/s) is stepped with a relative error of {} per step",
            Num(self.dt),
            100.0 * self.dt / self.limit,
            Num::sig(self.limit, 4),
            Num::sig(lambda.norm() / (2.0 * core::f64::consts::PI), 4),
            Num::sig(lambda.re, 4),
            // Num ignores `{:+}`: the sign of the imaginary part written out.
            if lambda.im < 0.0 { "-" } else { "+" },
            Num::sig(lambda.im.abs(), 4),
            Num::sig(self.error, 2)
        )
    }
}

/// The [`Rk4Warning`] of an RK4 run of `model` at step `dt` (s), if the step is above
/// [`RK4_WARN_FRACTION`] of its stability limit: the one test every command that integrates by
/// RK4 makes (through [`warnings`] or directly), so all of them warn alike.
pub fn rk4_warning<M: Model>(model: &M, dt: f64) -> Option<Rk4Warning> {
    let m = super::vehicle_matrices(model);
    // The norm bound settles the usual step without eigenvalues.
    if dt <= RK4_WARN_FRACTION * m.rk4_stability_bound() {
        return None;
    }
    let limit = m.rk4_stability_limit();
    if dt <= RK4_WARN_FRACTION * limit {
        return None;
    }
    let (eigenvalue, error) = m
        .eigenvalues()?
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|&l| (l, rk4_step_error(l * dt)))
        .fold(
            (Complex::new(0.0, 0.0), 0.0),
            |a, b| {
                if b.1 > a.1 { b } else { a }
            },
        );
    Some(Rk4Warning {
        dt,
        limit,
        eigenvalue,
        error,
    })
}

/// Warnings about a run that the model can do but whose numbers lose accuracy, one sentence
/// each: an RK4 step above [`RK4_WARN_FRACTION`] of the stability limit (the [`Rk4Warning`],
/// with `simulate`'s advice), and a road feature shorter than [`MIN_FEATURE_STEPS`] output
/// steps of travel. Empty for the paper's cases.
///
/// ```
/// use halfcar_core::{integrate::warnings, road::CosineBump, Paper4x4, SimOptions};
/// let car = Paper4x4::paper();
/// let opts = SimOptions { speed: 60.0 / 3.6, ..SimOptions::default() };
/// let bump = CosineBump::builder().height(0.1).length(0.005).at_distance(10.0).unwrap(); // 5 mm long
/// assert_eq!(warnings(&car, &bump, &opts).len(), 1);
/// ```
pub fn warnings<M: Model, R: Road + ?Sized>(model: &M, road: &R, opts: &SimOptions) -> Vec<String> {
    let mut out = Vec::new();
    if opts.method == Method::Rk4
        && let Some(w) = rk4_warning(model, opts.dt)
    {
        out.push(format!("{w} (lower --dt, or use --method dopri5 or exact)"));
    }
    if let Some((what, length)) = road.shortest_feature() {
        let travel = opts.speed * opts.dt;
        if length < MIN_FEATURE_STEPS * travel {
            out.push(format!(
                "the road's {what} ({} m) is crossed in {} output steps of {} m (dt = {} s at {} m/s): the output rows and the RMS can miss it (the peaks are stepped through it; lower --dt to see it in the rows)",
                Num::sig(length, 4),
                Num::sig(length / travel, 3),
                Num::sig(travel, 4),
                Num(opts.dt),
                Num::sig(opts.speed, 6)
            ));
        }
    }
    out
}

/// `|R(z) e^-z - 1|`: the relative error of one classic RK4 step on `y' = λ y`, `z = λ h`.
fn rk4_step_error(z: Complex<f64>) -> f64 {
    let r = Complex::new(1.0, 0.0) + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    (r * (-z).exp() - 1.0).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rk4_step_error_is_the_fifth_order_term_for_small_steps() {
        let z = Complex::new(-0.01, 0.0);
        assert!((rk4_step_error(z) - 0.01f64.powi(5) / 120.0).abs() < 1e-13);
    }
}
