//! The state a run starts from: at rest in static equilibrium on the road under the wheels at
//! t = 0 (the default), or at zero whatever the road.

use crate::model::{Model, dofs};
use crate::params::Params;
use crate::road::{Excitation, Road};

/// The state a run starts from.
///
/// ```
/// use halfcar_core::integrate::Initial;
/// assert_eq!(Initial::default(), Initial::Equilibrium);
/// assert_eq!(Initial::Zero.name(), "zero");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Initial {
    /// Hull and wheels at rest in static equilibrium on the road heights under the wheels at
    /// t = 0 (wheel `i` at `x = -(l_1 - l_i)`): the solution of `K q = B z_r(0)`, velocities 0.
    /// On a road that is 0 under every wheel at t = 0 (the paper's cases) this is the zero
    /// state, exactly.
    #[default]
    Equilibrium,
    /// Every displacement and velocity 0 whatever the road: a road that does not start at 0
    /// under a wheel then begins with a jump (the behaviour before equilibrium starts).
    Zero,
}

impl Initial {
    /// The name as the CLI spells it.
    pub fn name(self) -> &'static str {
        match self {
            Initial::Equilibrium => "equilibrium",
            Initial::Zero => "zero",
        }
    }
}

/// Road height (m) under each wheel of `model` at t = 0 at `speed` (m/s): wheel `i` is then at
/// `x = -(l_1 - l_i)` on the road, so it sees `z_r1(-τ_i)`. Left-continuous: the road just
/// before t = 0, so that a feature starting under a wheel at t = 0 is met at t = 0 (a step at
/// `t=0` is climbed, as at `t=1e-9`), not stood on from the start.
///
/// ```
/// use halfcar_core::{integrate::road_at_start, road::Step, Paper4x4};
/// let passed = Step::builder().height(0.1).at_distance(-1.0).unwrap(); // a step 1 m behind the front wheel
/// assert_eq!(road_at_start(&Paper4x4::paper(), &passed, 10.0), [0.1, 0.0]);
/// let here = Step::builder().height(0.1).at_distance(0.0).unwrap(); // under the front wheel
/// assert_eq!(road_at_start(&Paper4x4::paper(), &here, 10.0), [0.0, 0.0]);
/// ```
pub fn road_at_start<M: Model, R: Road + ?Sized>(model: &M, road: &R, speed: f64) -> Vec<f64> {
    // Just before each wheel's place (an obstacle that starts there is met at t = 0, not stood
    // on), through the per-wheel calls: each wheel of a `WheelRoads` (tyres of different
    // radii) stands on its own road.
    Excitation::new(road, speed, model.positions()).heights_before(0.0)
}

/// Displacements `q = [Zb, θ, Zw_1 .. Zw_N]` (m, rad, m) at rest in static equilibrium on road
/// heights `zr` (m, one per wheel): the solution of `K q = B z_r`.
///
/// The wheel degrees of freedom are condensed out (each suspension in series with its tyre,
/// `k_i = Kb_i Kw_i / (Kb_i + Kw_i)`), leaving a 2 x 2 system for the hull that is solved about
/// the elastic centre. Heights are taken relative to the front wheel's, so that a level road of
/// any height gives `Zb = Zw_i = z_r` and `θ = 0` exactly, and an all-zero road gives exactly 0.
///
/// ```
/// use halfcar_core::{integrate::equilibrium, Params, SystemMatrices};
/// let (l, p) = ([2.38, 0.79, -0.79, -2.38], Params::paper(4));
/// let zr = [0.03, 0.01, -0.02, 0.05];
/// let q = equilibrium(&l, &p, &zr);
/// let m = SystemMatrices::assemble(&l, &p);
/// let residual = &m.stiffness * nalgebra::DVector::from_column_slice(&q) - &m.road * nalgebra::DVector::from_column_slice(&zr);
/// assert!(residual.amax() < 1e-9 * 1.25e6 * 0.05);
/// assert_eq!(equilibrium(&l, &p, &[7.0; 4]), [7.0, 0.0, 7.0, 7.0, 7.0, 7.0]);
/// ```
#[track_caller]
pub fn equilibrium(positions: &[f64], p: &Params, zr: &[f64]) -> Vec<f64> {
    let n = positions.len();
    assert!(zr.len() == n && p.axles() == n, "one road height per axle");
    let mut q = vec![0.0; dofs(n)];
    let base = zr[0];
    if zr.iter().all(|&z| z == base) {
        // Level under every wheel: everything stands at that height, exactly.
        q[0] = base;
        q[2..].fill(base);
        return q;
    }
    let d: Vec<f64> = zr.iter().map(|z| z - base).collect();
    let k: Vec<f64> = (0..n).map(|i| series(p.kb[i], p.kw[i])).collect();
    // Hull statics: Σ k_i (Zb + l_i θ - d_i) = 0 and Σ k_i l_i (Zb + l_i θ - d_i) = 0, written
    // about the elastic centre c = Σ k l / Σ k so that the pitch equation does not lose its
    // digits to cancellation: Zb + c θ = Σ k d / Σ k, θ Σ k (l - c)² = Σ k (l - c) d.
    let sk: f64 = k.iter().sum();
    let c = k.iter().zip(positions).map(|(k, l)| k * l).sum::<f64>() / sk;
    let (mut pitch_stiffness, mut pitch_load, mut load) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let r = positions[i] - c;
        pitch_stiffness += k[i] * r * r;
        pitch_load += k[i] * r * d[i];
        load += k[i] * d[i];
    }
    let theta = pitch_load / pitch_stiffness;
    let zb = load / sk - c * theta;
    q[0] = base + zb;
    q[1] = theta;
    for i in 0..n {
        // The tyre carries the suspension force: Kw (Zw - zr) = Kb (Zb + l θ - Zw).
        let hull = zb + positions[i] * theta;
        q[2 + i] = base + (p.kb[i] * hull + p.kw[i] * d[i]) / (p.kb[i] + p.kw[i]);
    }
    q
}

/// Two springs in series, N/m.
fn series(a: f64, b: f64) -> f64 {
    a / (1.0 + a / b)
}

/// The state `model` starts from over `road` at `speed` (m/s): the zero state, with the
/// displacements of [`equilibrium`] on [`road_at_start`] in its first `N + 2` entries for
/// [`Initial::Equilibrium`]. Components past the model's own `[q, q']` (sensitivities to the
/// damping, which the statics do not depend on) stay 0.
pub fn initial_state<M: Model, R: Road + ?Sized>(
    model: &M,
    road: &R,
    speed: f64,
    initial: Initial,
) -> M::State {
    let mut x = model.zero_state();
    if initial == Initial::Equilibrium {
        let zr = road_at_start(model, road, speed);
        if zr.iter().any(|&z| z != 0.0) {
            let q = equilibrium(model.positions(), &model.params(), &zr);
            x.as_mut()[..q.len()].copy_from_slice(&q);
        }
    }
    x
}
