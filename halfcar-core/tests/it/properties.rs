//! Physics invariants as property tests, on random but physical layouts, parameters, roads and
//! speeds (proptest; `PROPTEST_CASES=n` runs n cases of each):
//!
//! - the response is linear in the road, and superposes;
//! - the same road met later gives the same response later (time-shift invariance);
//! - after a step, the hull and every wheel settle on it: `Zb = h`, `θ = 0`, `Zw_i = h`;
//! - passivity: once the road is still, the mechanical energy (kinetic, suspension springs, tyres)
//!   never increases, its rate is exactly minus the damper power, and the energy lost is the energy
//!   the dampers dissipated;
//! - mirror symmetry: the mirrored layout over a road moves as the mirror image of the original
//!   layout whose wheels meet the road rear first (it driven in reverse over the mirrored road),
//!   the latter from an independent matrix-exponential oracle;
//! - a layout symmetric about the centre of gravity pitches the same with or without an axle at
//!   the centre of gravity;
//! - generated and runtime models agree on layouts of 2 to 12 axles that `layout_gen.rs`
//!   generates, with random per-axle parameters.
use halfcar_core::Contact;

use crate::layouts::*;
use crate::lcg::Lcg;
use halfcar_core::road::{HalfSineBump, Ramp, Road, Step};
use halfcar_core::{
    Channel, LinearModel, Method, Model, Observer, Params, Response, RuntimeModel, Sample,
    SimOptions, SystemMatrices, record, simulate,
};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// `cases` cases, or `PROPTEST_CASES` if set; a fixed seed unless `PROPTEST_RNG_SEED` is set.
pub(crate) fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    let base = Config::default(); // reads PROPTEST_* from the environment
    let rng_seed = if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
        base.rng_seed
    } else {
        RngSeed::Fixed(2017) // the same cases on every run unless asked otherwise
    };
    Config {
        cases,
        max_shrink_iters: 64,
        rng_seed,
        failure_persistence: None, // the failure message carries the minimal input
        ..base
    }
}

// ---------------------------------------------------------------------------------------------
// Random vehicles and roads.

/// `n` axles, strictly decreasing, 0.3 to 2 m apart, the CG somewhere between them (or a little
/// ahead of or behind all of them).
fn layout(axles: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<f64>> {
    axles
        .prop_flat_map(|n| (prop::collection::vec(0.3..2.0f64, n - 1), -0.15..1.15f64))
        .prop_map(|(gaps, share)| {
            let span: f64 = gaps.iter().sum();
            let mut l = vec![span * share];
            for g in gaps {
                l.push(l[l.len() - 1] - g);
            }
            l
        })
}

/// Physical parameters for `n` axles, every axle different.
fn params(n: usize) -> impl Strategy<Value = Params> {
    let each = |r: std::ops::Range<f64>| prop::collection::vec(r, n);
    (
        3e3..3e4f64,
        1e4..1e5f64,
        each(5e4..5e5),
        each(2e3..6e4),
        each(4e5..2e6),
        each(80.0..500.0),
    )
        .prop_map(|(mb, iy, kb, cb, kw, mw)| Params {
            mb,
            iy,
            kb,
            cb,
            kw,
            mw,
            nonlinear: Default::default(),
        })
}

/// A layout and its parameters.
fn vehicle(axles: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = (Vec<f64>, Params)> {
    layout(axles).prop_flat_map(|l| {
        let n = l.len();
        (Just(l), params(n))
    })
}

/// One road feature: height (m, either sign), length (m), start (m of front-wheel travel).
#[derive(Clone, Debug)]
enum Feature {
    Step { h: f64, x: f64 },
    Ramp { h: f64, len: f64, x: f64 },
    Bump { h: f64, len: f64, x: f64 },
}

impl Feature {
    fn road(&self) -> Box<dyn Road> {
        match *self {
            Feature::Step { h, x } => Box::new(Step::builder().height(h).at_distance(x).unwrap()),
            Feature::Ramp { h, len, x } => Box::new(
                Ramp::builder()
                    .height(h)
                    .length(len)
                    .at_distance(x)
                    .unwrap(),
            ),
            Feature::Bump { h, len, x } => Box::new(
                HalfSineBump::builder()
                    .height(h)
                    .length(len)
                    .at_distance(x)
                    .unwrap(),
            ),
        }
    }

    /// The same feature `dx` m further on.
    fn shifted(&self, dx: f64) -> Feature {
        match *self {
            Feature::Step { h, x } => Feature::Step { h, x: x + dx },
            Feature::Ramp { h, len, x } => Feature::Ramp { h, len, x: x + dx },
            Feature::Bump { h, len, x } => Feature::Bump { h, len, x: x + dx },
        }
    }

    /// Where the road is still again, m.
    fn end(&self) -> f64 {
        match *self {
            Feature::Step { x, .. } => x,
            Feature::Ramp { len, x, .. } | Feature::Bump { len, x, .. } => x + len,
        }
    }

    /// The feature linear between breakpoints (a bump becomes a ramp), for `Method::Exact`.
    fn linear(&self) -> Feature {
        match *self {
            Feature::Bump { h, len, x } => Feature::Ramp { h, len, x },
            ref f => f.clone(),
        }
    }
}

fn feature() -> impl Strategy<Value = Feature> {
    let h = -0.15..0.15f64;
    let x = 1.0..25.0f64;
    let len = 0.2..6.0f64;
    prop_oneof![
        (h.clone(), x.clone()).prop_map(|(h, x)| Feature::Step { h, x }),
        (h.clone(), len.clone(), x.clone()).prop_map(|(h, len, x)| Feature::Ramp { h, len, x }),
        (h, len, x).prop_map(|(h, len, x)| Feature::Bump { h, len, x }),
    ]
}

fn features() -> impl Strategy<Value = Vec<Feature>> {
    prop::collection::vec(feature(), 1..4)
}

/// A weighted sum of roads, `Σ c_k r_k(x)`: its breakpoints are all of theirs, and on each of its
/// pieces every term is on one piece of its own.
#[derive(Debug)]
struct Combo {
    terms: Vec<(f64, Box<dyn Road>)>,
    at: Vec<f64>,
    /// For each piece of the sum, the piece of each term.
    pieces: Vec<Vec<usize>>,
}

impl Combo {
    fn new(terms: Vec<(f64, Box<dyn Road>)>) -> Self {
        let mut at: Vec<f64> = terms
            .iter()
            .flat_map(|(_, r)| r.breakpoints().iter().copied())
            .collect();
        at.sort_by(f64::total_cmp);
        at.dedup();
        let probe = |j: usize| match j {
            0 => at.first().map_or(0.0, |a| a - 1.0),
            j if j == at.len() => at[j - 1] + 1.0,
            j => 0.5 * (at[j - 1] + at[j]),
        };
        let pieces = (0..=at.len())
            .map(|j| terms.iter().map(|(_, r)| r.piece_at(probe(j))).collect())
            .collect();
        Combo { terms, at, pieces }
    }

    /// `Σ c_k f_k` over groups of features, each group a term of weight `c_k`.
    fn of(groups: &[(f64, &[Feature])]) -> Self {
        let terms = groups
            .iter()
            .flat_map(|(c, fs)| fs.iter().map(move |f| (*c, f.road())))
            .collect();
        Combo::new(terms)
    }
}

impl Road for Combo {
    fn name(&self) -> String {
        format!("combo of {} terms", self.terms.len())
    }
    fn breakpoints(&self) -> &[f64] {
        &self.at
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        self.terms
            .iter()
            .zip(&self.pieces[piece])
            .map(|((c, r), &p)| c * r.piece_height(p, x))
            .sum()
    }
    fn is_piecewise_linear(&self) -> bool {
        self.terms.iter().all(|(_, r)| r.is_piecewise_linear())
    }
}

// ---------------------------------------------------------------------------------------------
// Running and comparing.

/// An output step for `method` on `car`: `want`, or half the RK4 stability limit if lower.
fn step_for<M: LinearModel>(car: &M, method: Method, want: f64) -> f64 {
    if method == Method::Rk4 {
        want.min(0.5 * car.matrices().rk4_stability_limit())
    } else {
        want
    }
}

fn run<M: LinearModel>(
    car: &M,
    road: &dyn Road,
    speed: f64,
    t_end: f64,
    dt: f64,
    m: Method,
) -> Response {
    let opts = SimOptions {
        speed,
        t_end,
        dt,
        method: m,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    record(car, road, &opts).unwrap_or_else(|e| panic!("{e}"))
}

/// Largest |value| of each column but `t`.
fn scales(r: &Response) -> Vec<f64> {
    let w = r.names().len();
    let mut s = vec![0.0f64; w];
    for row in r.rows() {
        for (m, v) in s.iter_mut().zip(row) {
            *m = m.max(v.abs());
        }
    }
    s
}

/// `got` and `want` (rows of the same columns) agree to `rel` of each column's scale (with a
/// floor so that columns that stay ~0 compare absolutely). Rows are offset: `got[k + shift]`
/// against `want[k]`.
fn assert_rows_close(got: &Response, want: &[Vec<f64>], shift: usize, rel: f64, what: &str) {
    let names = got.names();
    let mut scale = vec![0.0f64; names.len()];
    for row in want {
        for (m, v) in scale.iter_mut().zip(row) {
            *m = m.max(v.abs());
        }
    }
    for (m, g) in scale.iter_mut().zip(scales(got)) {
        *m = m.max(g).max(1e-12);
    }
    // t-end / dt may round to one sample fewer in one of the runs.
    let common = want.len().min(got.len().saturating_sub(shift));
    assert!(
        common + 2 >= want.len(),
        "{what}: {} rows vs {}",
        got.len(),
        want.len()
    );
    for (k, w) in want.iter().enumerate().take(common) {
        let g = got.row(k + shift);
        for j in 1..names.len() {
            let tol = rel * scale[j];
            assert!(
                (g[j] - w[j]).abs() <= tol,
                "{what}: {} at row {} (t = {}): {} vs {} (tolerance {tol:e})",
                names[j],
                k + shift,
                g[0],
                g[j],
                w[j]
            );
        }
    }
}

fn rows(r: &Response) -> Vec<Vec<f64>> {
    r.rows().collect()
}

/// The span of a layout, front axle to rear axle, m.
fn span(l: &[f64]) -> f64 {
    l[0] - l[l.len() - 1]
}

// ---------------------------------------------------------------------------------------------
// Linearity, superposition, time shift.

proptest! {
    #![proptest_config(config(24))]

    /// `r(a z1 + b z2) = a r(z1) + b r(z2)`: every channel, RK4 (bumps included) or exact. All
    /// three runs see the same breakpoints (the sum's), so RK4 is the same linear map in each.
    #[test]
    fn the_response_is_linear_and_superposes(
        (l, p) in vehicle(2..=8),
        f1 in features(),
        f2 in features(),
        a in -2.0..2.0f64,
        b in -2.0..2.0f64,
        speed in 3.0..30.0f64,
        exact in any::<bool>(),
    ) {
        let method = if exact { Method::Exact } else { Method::Rk4 };
        let lin = |f: &[Feature]| -> Vec<Feature> {
            f.iter().map(|f| if exact { f.linear() } else { f.clone() }).collect()
        };
        let (f1, f2) = (lin(&f1), lin(&f2));
        let car = RuntimeModel::new(l.clone(), p).unwrap();
        let end = f1.iter().chain(&f2).map(Feature::end).fold(0.0, f64::max);
        let t_end = ((end + span(&l)) / speed + 1.0).min(6.0);
        let dt = step_for(&car, method, 2e-3);
        let both = run(&car, &Combo::of(&[(a, &f1), (b, &f2)]), speed, t_end, dt, method);
        let one = run(&car, &Combo::of(&[(1.0, &f1), (0.0, &f2)]), speed, t_end, dt, method);
        let two = run(&car, &Combo::of(&[(0.0, &f1), (1.0, &f2)]), speed, t_end, dt, method);
        let want: Vec<Vec<f64>> = one
            .rows()
            .zip(two.rows())
            .map(|(x, y)| {
                x.iter()
                    .zip(y)
                    .enumerate()
                    .map(|(j, (u, v))| if j == 0 { *u } else { a * u + b * v })
                    .collect()
            })
            .collect();
        assert_rows_close(&both, &want, 0, 1e-9, "superposition");
    }

    /// The same road `k dt` later: the same response `k` samples later, and rest before.
    #[test]
    fn the_same_road_met_later_gives_the_same_response_later(
        (l, p) in vehicle(2..=8),
        f in features(),
        delay_steps in 1usize..400,
        speed in 3.0..30.0f64,
        exact in any::<bool>(),
    ) {
        let method = if exact { Method::Exact } else { Method::Rk4 };
        let f: Vec<Feature> = f.iter().map(|f| if exact { f.linear() } else { f.clone() }).collect();
        let car = RuntimeModel::new(l.clone(), p).unwrap();
        let dt = step_for(&car, method, 2e-3);
        let delay = delay_steps as f64 * dt;
        let later: Vec<Feature> = f.iter().map(|g| g.shifted(speed * delay)).collect();
        let end = f.iter().map(Feature::end).fold(0.0, f64::max);
        let t_end = ((end + span(&l)) / speed + 1.0).min(5.0);
        let now = run(&car, &Combo::of(&[(1.0, &f)]), speed, t_end, dt, method);
        let then = run(&car, &Combo::of(&[(1.0, &later)]), speed, t_end + delay, dt, method);
        assert_rows_close(&then, &rows(&now), delay_steps, 1e-8, "shifted");
        // Nothing reaches the car before the delay (every feature starts past x = 1 m): rest.
        for k in 0..delay_steps.min(then.len()) {
            prop_assert!(
                then.row(k)[1..].iter().all(|v| *v == 0.0),
                "motion at t = {} before the road arrives", then.row(k)[0]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Steady state after a step.

/// Slowest decay rate of the free motion, 1/s: `min |Re λ|` over the state matrix.
fn slowest_decay(m: &SystemMatrices) -> f64 {
    m.eigenvalues()
        .expect("the eigenvalues converge")
        .iter()
        .map(|l| -l.re)
        .fold(f64::INFINITY, f64::min)
}

proptest! {
    #![proptest_config(config(32))]

    /// Long after a step of height h has reached every wheel, everything sits on it: `Zb = h`,
    /// `θ = 0`, `Zw_i = h`, no deflection, no tyre force change, no acceleration.
    #[test]
    fn after_a_step_the_vehicle_settles_on_it(
        (l, p) in vehicle(2..=12),
        h in prop_oneof![-0.2..-0.01f64, 0.01..0.2f64],
        x in 0.5..20.0f64,
        speed in 1.0..30.0f64,
    ) {
        let car = RuntimeModel::new(l.clone(), p).unwrap();
        let sigma = slowest_decay(&car.matrices());
        prop_assume!(sigma > 0.05, "decays too slowly to settle in a test: {}", sigma);
        let arrive = (x + span(&l)) / speed;
        // e^{-σ t} < 1e-12 after the last wheel meets the step.
        let t_end = arrive + 28.0 / sigma;
        let dt = t_end / 2000.0;
        let r = run(&car, &Step::builder().height(h).at_distance(x).unwrap(), speed, t_end, dt, Method::Exact);
        let last = r.row(r.len() - 1);
        let names = r.names();
        let n = l.len();
        for (j, name) in names.iter().enumerate().skip(1) {
            let want = if name == "bounce" || name.starts_with("zw") || name.starts_with("zr") {
                h
            } else {
                0.0
            };
            // Forces (N) and accelerations scale with the stiffnesses; lengths with h.
            let unit = if name.starts_with("ftyre") {
                2e6
            } else if name.ends_with("accel") {
                1e3
            } else if name == "pitch" {
                1.0 / span(&l)
            } else {
                1.0
            };
            let tol = 1e-7 * h.abs() * unit;
            prop_assert!(
                (last[j] - want).abs() <= tol,
                "{name} = {} at t = {} (n = {n}, sigma = {sigma}): want {want}",
                last[j], last[0]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Passivity.

/// Mechanical energy and damper power at each sample from `from` on.
struct Energy {
    p: Params,
    from: f64,
    /// (t, E, P, dE/dt, scale of the dE/dt terms).
    at: Vec<(f64, f64, f64, f64, f64)>,
}

impl Observer for Energy {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t < self.from {
            return;
        }
        let p = &self.p;
        let n = s.axles();
        let (x, dx) = (s.state, s.rate);
        let (q, v) = x.split_at(n + 2);
        let a = &dx[n + 2..];
        let mut e = 0.5 * p.mb * v[0] * v[0] + 0.5 * p.iy * v[1] * v[1];
        let mut de = p.mb * v[0] * a[0] + p.iy * v[1] * a[1];
        let mut scale = (p.mb * v[0] * a[0]).abs() + (p.iy * v[1] * a[1]).abs();
        let mut power = 0.0;
        for i in 0..n {
            let l = s.positions[i];
            let defl = q[0] + l * q[1] - q[2 + i];
            let rate = v[0] + l * v[1] - v[2 + i];
            let tyre = q[2 + i] - s.road[i];
            e += 0.5 * p.mw[i] * v[2 + i] * v[2 + i]
                + 0.5 * p.kb[i] * defl * defl
                + 0.5 * p.kw[i] * tyre * tyre;
            let terms = [
                p.mw[i] * v[2 + i] * a[2 + i],
                p.kb[i] * defl * rate,
                p.kw[i] * tyre * v[2 + i],
            ];
            de += terms.iter().sum::<f64>();
            scale += terms.iter().map(|t| t.abs()).sum::<f64>();
            power += p.cb[i] * rate * rate;
        }
        self.at.push((s.t, e, power, de, scale));
    }
}

proptest! {
    #![proptest_config(config(32))]

    /// Once every wheel is past the last feature, the energy (kinetic + suspension springs +
    /// tyres, about the new rest state) never increases, its rate is exactly `-Σ Cb_i δ'_i²`, and
    /// what it loses over the rest of the run is what the dampers dissipated (Simpson's rule
    /// over the samples). Exact solution, so the samples are the motion itself.
    #[test]
    fn with_the_road_still_energy_only_goes_into_the_dampers(
        (l, p) in vehicle(2..=10),
        f in features(),
        speed in 2.0..30.0f64,
    ) {
        let f: Vec<Feature> = f.iter().map(Feature::linear).collect();
        let road = Combo::of(&[(1.0, &f)]);
        let car = RuntimeModel::new(l.clone(), p.clone()).unwrap();
        let still = (f.iter().map(Feature::end).fold(0.0, f64::max) + span(&l)) / speed;
        let dt = 1e-3;
        // From the first output time at which every wheel is past the last breakpoint.
        let from = (still / dt).ceil() * dt + dt;
        let opts = SimOptions { speed, t_end: from + 2.0, dt, method: Method::Exact, contact: Contact::Linear, ..SimOptions::default() };
        let mut energy = Energy { p, from, at: Vec::new() };
        simulate(&car, &road, &opts, &mut energy).unwrap();
        let at = &energy.at;
        let e0 = at[0].1;
        prop_assume!(e0 > 1e-9, "nothing moves: E = {}", e0);
        for w in at.windows(2) {
            prop_assert!(
                w[1].1 <= w[0].1 + 1e-10 * e0,
                "energy rose from {} to {} J at t = {}", w[0].1, w[1].1, w[1].0
            );
        }
        for &(t, _, power, de, scale) in at {
            prop_assert!(
                (de + power).abs() <= 1e-9 * (scale + power) + 1e-12 * e0,
                "dE/dt = {de} but the dampers take {power} W at t = {t}"
            );
        }
        // Simpson over an even number of intervals.
        let m = (at.len() - 1) / 2 * 2;
        let dissipated: f64 = (0..m / 2)
            .map(|k| dt / 3.0 * (at[2 * k].2 + 4.0 * at[2 * k + 1].2 + at[2 * k + 2].2))
            .sum();
        let lost = e0 - at[m].1;
        prop_assert!(
            (dissipated - lost).abs() <= 2e-3 * lost + 1e-9 * e0,
            "lost {lost} J, dampers dissipated {dissipated} J"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Mirror symmetry, against an oracle.

/// The exact state of the linear system from rest at `times` when wheel `i` meets a step of
/// height `h` at `arrive[i]`: `x(t) = Σ_i H(t - τ_i) ∫_0^{t-τ_i} e^{Aσ} dσ b_i h`, each integral
/// the top-right column of `exp([[A, b_i], [0, 0]] s)` (Van Loan). Nothing here shares code with
/// the integrators.
fn step_oracle(m: &SystemMatrices, arrive: &[f64], h: f64, times: &[f64]) -> Vec<DVector<f64>> {
    let (a, b) = m.state_space();
    let n = a.nrows();
    times
        .iter()
        .map(|&t| {
            let mut x = DVector::zeros(n);
            for (i, &tau) in arrive.iter().enumerate() {
                let s = t - tau;
                if s <= 0.0 {
                    continue;
                }
                let mut big = DMatrix::zeros(n + 1, n + 1);
                big.view_mut((0, 0), (n, n)).copy_from(&(&a * s));
                big.view_mut((0, n), (n, 1)).copy_from(&(b.column(i) * s));
                let e = big.exp();
                x += e.view((0, n), (n, 1)) * h;
            }
            x
        })
        .collect()
}

proptest! {
    #![proptest_config(config(24))]

    /// Mirror the layout front to back (`l → -l`, axle order and per-axle parameters reversed)
    /// and drive it over a step: its hull bounces as the original's, pitches the opposite way,
    /// and its wheel j moves as the original's wheel N+1-j, when the original's wheels meet the
    /// step rear first (the original driven in reverse over the mirrored road). The original's
    /// side comes from the oracle, which is checked on the forward drive too.
    #[test]
    fn the_mirrored_layout_gives_the_mirrored_response(
        (l, p) in vehicle(2..=8),
        h in -0.15..0.15f64,
        x0 in 0.5..10.0f64,
        speed in 2.0..30.0f64,
    ) {
        let n = l.len();
        let rev = |v: &[f64]| v.iter().rev().copied().collect::<Vec<f64>>();
        let mirrored_l: Vec<f64> = l.iter().rev().map(|v| -v).collect();
        let mirrored_p = Params {
            mb: p.mb,
            iy: p.iy,
            kb: rev(&p.kb),
            cb: rev(&p.cb),
            kw: rev(&p.kw),
            mw: rev(&p.mw),
            nonlinear: Default::default(),
        };
        let car = RuntimeModel::new(l.clone(), p.clone()).unwrap();
        let mirror = RuntimeModel::new(mirrored_l, mirrored_p).unwrap();
        let t_end = (x0 + span(&l)) / speed + 1.5;
        let dt = 0.01;
        let road = Step::builder().height(h).at_distance(x0).unwrap();
        let forward = run(&car, &road, speed, t_end, dt, Method::Exact);
        let mirrored = run(&mirror, &road, speed, t_end, dt, Method::Exact);
        let times: Vec<f64> = (0..forward.len()).step_by(7).map(|k| forward.row(k)[0]).collect();
        let m = car.matrices();
        // Forward: axle i meets the step (l_1 - l_i)/v after the front. Mirrored: the mirror of
        // axle i meets it (l_i - l_N)/v after the mirrored front.
        let fwd_arrive: Vec<f64> = l.iter().map(|li| (x0 + l[0] - li) / speed).collect();
        let rev_arrive: Vec<f64> = l.iter().map(|li| (x0 + li - l[n - 1]) / speed).collect();
        let fwd_oracle = step_oracle(&m, &fwd_arrive, h, &times);
        let rev_oracle = step_oracle(&m, &rev_arrive, h, &times);
        let scale = h.abs().max(1e-6);
        fn col(r: &Response, c: Channel) -> &[f64] {
            r.channel(c).unwrap()
        }
        let tol = 1e-8 * scale;
        for (k, (xf, xr)) in fwd_oracle.iter().zip(&rev_oracle).enumerate() {
            let row = 7 * k;
            prop_assert!((col(&forward, Channel::Bounce)[row] - xf[0]).abs() <= tol, "oracle bounce");
            prop_assert!((col(&forward, Channel::Pitch)[row] - xf[1]).abs() <= tol, "oracle pitch");
            prop_assert!((col(&mirrored, Channel::Bounce)[row] - xr[0]).abs() <= tol, "bounce at t = {}", times[k]);
            prop_assert!((col(&mirrored, Channel::Pitch)[row] + xr[1]).abs() <= tol, "pitch at t = {}", times[k]);
            for j in 0..n {
                let zw = col(&mirrored, Channel::Wheel(j))[row];
                prop_assert!((zw - xr[2 + n - 1 - j]).abs() <= tol, "zw{} at t = {}", j + 1, times[k]);
            }
        }
    }

    /// A layout symmetric about the CG, with mirrored axles alike, pitches exactly the same with
    /// an extra axle at the CG (any parameters) as without it: bounce and pitch decouple, and the
    /// centre axle only bounces (the paper's 4x4 and 6x6, on random layouts and roads).
    #[test]
    fn a_centre_axle_does_not_change_the_pitch_of_a_symmetric_layout(
        half in prop::collection::vec(0.3..2.0f64, 1..=5),
        hull in (3e3..3e4f64, 1e4..1e5f64),
        pairs in prop::collection::vec((5e4..5e5f64, 2e3..6e4f64, 4e5..2e6f64, 80.0..500.0f64), 5),
        centre in (5e4..5e5f64, 0.0..6e4f64, 4e5..2e6f64, 80.0..500.0f64),
        f in features(),
        speed in 2.0..30.0f64,
    ) {
        // Half-spans: from the CG out, cumulative gaps.
        let mut out = Vec::new();
        let mut at = 0.0;
        for g in &half {
            at += g;
            out.push(at);
        }
        let k = out.len();
        let front: Vec<f64> = out.iter().rev().copied().collect(); // a_k .. a_1
        let positions: Vec<f64> = front.iter().copied().chain(out.iter().map(|a| -a)).collect();
        let per_pair = |j: usize| pairs[k - 1 - j.min(2 * k - 1 - j)];
        let side = |f: fn(&(f64, f64, f64, f64)) -> f64| (0..2 * k).map(|j| f(&per_pair(j))).collect::<Vec<f64>>();
        let params = Params {
            mb: hull.0,
            iy: hull.1,
            kb: side(|p| p.0),
            cb: side(|p| p.1),
            kw: side(|p| p.2),
            mw: side(|p| p.3),
            nonlinear: Default::default(),
        };
        let mut with_l = front.clone();
        with_l.push(0.0);
        with_l.extend(out.iter().map(|a| -a));
        let insert = |v: &[f64], c: f64| {
            let mut w = v[..k].to_vec();
            w.push(c);
            w.extend_from_slice(&v[k..]);
            w
        };
        let with_p = Params {
            mb: hull.0,
            iy: hull.1,
            kb: insert(&params.kb, centre.0),
            cb: insert(&params.cb, centre.1),
            kw: insert(&params.kw, centre.2),
            mw: insert(&params.mw, centre.3),
            nonlinear: Default::default(),
        };
        let without = RuntimeModel::new(positions.clone(), params).unwrap();
        let with = RuntimeModel::new(with_l, with_p).unwrap();
        let f: Vec<Feature> = f.iter().map(Feature::linear).collect();
        let road = Combo::of(&[(1.0, &f)]);
        let t_end = ((f.iter().map(Feature::end).fold(0.0, f64::max) + span(&positions)) / speed + 1.0).min(6.0);
        let (a, b) = (run(&without, &road, speed, t_end, 2e-3, Method::Exact), run(&with, &road, speed, t_end, 2e-3, Method::Exact));
        let (a, b) = (a.channel(Channel::Pitch).unwrap(), b.channel(Channel::Pitch).unwrap());
        prop_assert_eq!(a.len(), b.len());
        let scale = a.iter().fold(1e-12f64, |m, v| m.max(v.abs()));
        for (t, (x, y)) in a.iter().zip(b).enumerate() {
            prop_assert!((x - y).abs() <= 1e-9 * scale, "pitch at sample {t}: {x} vs {y}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Generated against runtime models, on the layouts layout_gen.rs generated.

/// `|a - b| <= rel · max(|a|, |b|, floor · scale)` entry by entry.
fn close(a: &[f64], b: &[f64], rel: f64) -> bool {
    let scale = a.iter().chain(b).fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= rel * x.abs().max(y.abs()).max(1e-6 * scale))
}

/// The generated model with parameters `p` against a runtime model of its layout: right-hand
/// sides on random states and roads, matrices, and a whole RK4 run over a bump.
fn generated_matches_runtime<M: LinearModel>(
    mut generated: M,
    p: &Params,
    seed: u64,
) -> Result<(), String> {
    let positions = generated.positions().to_vec();
    generated.set_params(p).map_err(|e| e.to_string())?;
    let runtime = RuntimeModel::new(positions.clone(), p.clone()).map_err(|e| e.to_string())?;
    let mut rng = Lcg(seed);
    for _ in 0..20 {
        let mut x = generated.zero_state();
        for v in x.as_mut() {
            *v = rng.uniform() - 0.5;
        }
        let mut z = generated.zero_wheels::<f64>();
        for v in z.as_mut() {
            *v = 0.2 * (rng.uniform() - 0.5);
        }
        let mut dg = generated.zero_state();
        generated.derivative(&x, &z, &mut dg);
        let xr = x.as_ref().to_vec();
        let zr = z.as_ref().to_vec();
        let mut dr = runtime.zero_state();
        runtime.derivative(&xr, &zr, &mut dr);
        if !close(dg.as_ref(), &dr, 1e-12) {
            return Err(format!(
                "{positions:?}: derivative {:?} vs {dr:?}",
                dg.as_ref()
            ));
        }
    }
    let (mg, mr) = (generated.matrices(), runtime.matrices());
    for (name, g, r) in [
        ("mass", &mg.mass, &mr.mass),
        ("damping", &mg.damping, &mr.damping),
        ("stiffness", &mg.stiffness, &mr.stiffness),
        ("road", &mg.road, &mr.road),
    ] {
        if g.shape() != r.shape() || !close(g.as_slice(), r.as_slice(), 1e-12) {
            return Err(format!("{positions:?}: {name} matrices differ"));
        }
    }
    let road = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(5.0)
        .unwrap();
    let speed = 5.0 + 20.0 * rng.uniform();
    let t_end = (5.0 + span(&positions) + 1.5) / speed + 0.5;
    let dt = step_for(&runtime, Method::Rk4, 2e-3);
    let a = run(&generated, &road, speed, t_end, dt, Method::Rk4);
    let b = run(&runtime, &road, speed, t_end, dt, Method::Rk4);
    // Each channel to 1e-10 of its own scale over the run (a tyre force is a stiffness times a
    // small difference, so its rounding is not relative to its value).
    let scale: Vec<f64> = scales(&a)
        .iter()
        .zip(scales(&b))
        .map(|(x, y)| x.max(y).max(1e-300))
        .collect();
    for (ra, rb) in a.rows().zip(b.rows()) {
        for (j, (x, y)) in ra.iter().zip(rb).enumerate() {
            if (x - y).abs() > 1e-10 * scale[j] {
                return Err(format!(
                    "{positions:?}: {} differs at t = {}: {x} vs {y}",
                    a.names()[j],
                    ra[0]
                ));
            }
        }
    }
    Ok(())
}

/// Every generated layout, with Table 1 parameters and with one set of uneven ones.
#[test]
fn every_generated_layout_matches_the_runtime_model() {
    assert_eq!(GENERATED, 22);
    let mut counts = std::collections::BTreeSet::new();
    for index in 0..GENERATED {
        with_generated!(index, m => {
            counts.insert(m.axles());
            let paper = m.params();
            generated_matches_runtime(m.clone(), &paper, index as u64).unwrap();
            let mut rng = Lcg(index as u64 + 99);
            let mut uneven = paper.clone();
            for i in 0..uneven.axles() {
                uneven.kb[i] *= 0.5 + rng.uniform();
                uneven.cb[i] *= 0.2 + 1.5 * rng.uniform();
                uneven.kw[i] *= 0.5 + rng.uniform();
                uneven.mw[i] *= 0.5 + rng.uniform();
            }
            generated_matches_runtime(m, &uneven, index as u64).unwrap();
        });
    }
    assert_eq!(
        counts.into_iter().collect::<Vec<_>>(),
        (2..=12).collect::<Vec<_>>()
    );
}

proptest! {
    #![proptest_config(config(32))]

    /// A random generated layout with random per-axle parameters.
    #[test]
    fn generated_and_runtime_models_agree_on_random_parameters(
        (index, p) in (0..GENERATED).prop_flat_map(|i| {
            let n = with_generated!(i, m => m.axles());
            (Just(i), params(n))
        }),
        seed in any::<u64>(),
    ) {
        let result = with_generated!(index, m => generated_matches_runtime(m, &p, seed));
        prop_assert!(result.is_ok(), "layout {index}: {}", result.unwrap_err());
    }
}

/// The case proptest once shrank a failure to (it was saved in `properties.proptest-regressions`,
/// which nothing read since persistence is off): layout 21 (12 axles) with these parameters and
/// this seed, checked as the property above checks it.
#[test]
fn the_saved_proptest_case_of_layout_21_matches_the_runtime_model() {
    let p = Params {
        mb: 20787.35966475488,
        iy: 38029.178842157744,
        kb: vec![
            232395.86145098167,
            115137.66843236465,
            447828.04377203423,
            273084.77641733905,
            444725.81867895543,
            241689.64232914374,
            294556.5379795548,
            165449.8984196342,
            260433.94904690934,
            486086.7834894771,
            248361.0981351556,
            69980.49537906652,
        ],
        cb: vec![
            2000.0,
            5303.529204935357,
            3172.9694678607043,
            21029.098228684783,
            17951.43996077467,
            27040.375289048843,
            37017.78954389187,
            59570.63483354984,
            58083.32669522643,
            18717.03726287747,
            5355.669096710058,
            42323.21192271747,
        ],
        kw: vec![
            1019379.3313605879,
            1554129.8616568763,
            1530963.1114636322,
            406677.42998930806,
            560924.0461143223,
            1290506.8961434034,
            962629.6210579426,
            657722.7672555981,
            1179013.8799753536,
            1023441.353556999,
            1027015.0781688989,
            1555286.5843006244,
        ],
        mw: vec![
            169.91345813106378,
            299.00016064275775,
            195.83015601569784,
            299.67100495200947,
            287.4592413121566,
            460.1629590453499,
            93.47777885005235,
            328.7013311624213,
            344.36516154177065,
            488.06414367654844,
            166.14894891552333,
            453.05071451723654,
        ],
        nonlinear: Default::default(),
    };
    let index = 21;
    assert_eq!(with_generated!(index, m => m.axles()), p.axles());
    let result =
        with_generated!(index, m => generated_matches_runtime(m, &p, 12540261535572263382));
    assert!(result.is_ok(), "layout {index}: {}", result.unwrap_err());
}
