//! The nonlinear model (unilateral tyres, bump and rebound stops, rebound damping) against an
//! independent solution of its definitions (`halfcar_core::nonlinear`), written in `definitions`
//! over plain `Vec<f64>` without the library's derivative, forces, static loads or integrators:
//!
//! ```text
//! defl_i = Zb + l_i θ - Zw_i                           (extension +)
//! F_i    = Kb defl + (defl' < 0 ? Cb : Cb_rebound) defl'
//!          + rebound_k max(0, defl - rebound_gap) - bump_k max(0, -defl - bump_gap)
//! T_i    = max(Kw (z_i - Zw_i), -P_i),   K q = -g [mb, 0, mw..], P_i = -Kw_i q_{2+i}
//! mb Zb'' = -Σ F_i,   Iy θ'' = -Σ l_i F_i,   mw_i Zw_i'' = F_i + T_i
//! ```
//!
//! with wheel `i` at `x = v t - (l_1 - l_i)`, g = 9.80665 m/s². The reference is fixed-step RK4
//! at 1 µs that never steps across the time a wheel meets a jump or kink of the road (its own
//! road formulas, checked equal to the library's roads).
//!
//! - On the Table 1 8x8 and an 8x8 with rebound damping and both stops on every axle, generated
//!   and runtime, over a 0.2 m half-sine bump, a 0.254 m half-round, the paper's 0.1 m step
//!   and a 0.1 m pothole with vertical walls at 60 km/h (40 and 90 km/h in the slow tier): RK4
//!   at dt = 1e-4 within 1e-4 of each channel's peak, Dopri5 at rtol 1e-10 within 1e-6, `zr`
//!   the road to the bit, generated = runtime; the wheels lift and the stops are met where the
//!   reference says (`AxleEvents`), and the model without its elements is far off.
//! - Closed forms: in the air the mass centre falls at exactly g; a flying wheel feels `F - P`;
//!   a stop adds `k e` past its gap; each damping acts in its own direction; linear contact
//!   is `A x + B z`; the exact method refuses what it cannot solve.
//! - Batched lanes with elements are their single runs.
//! - Proptests: the derivative is the definitions and loses energy only to the dampers; over
//!   a road gone still the energy never rises and its loss is the dampers'; where no element
//!   engages the response superposes (and scales, with rebound damping of its own).

use halfcar_core::batch::{Scenario, simulate_lanes};
use halfcar_core::road::{HalfRound, HalfSineBump, Pothole, Road, Step};
use halfcar_core::{
    AxleEvents, Channel, Contact, LinearModel, Method, Metrics, Model, Nonlinear, Observer,
    Paper8x8, Params, Response, RuntimeModel, Sample, SimError, SimOptions, record, simulate,
};
use proptest::prelude::*;

use crate::definitions::{Car, G, Rk4};
use crate::properties::{Combo, Feature, config, feature, layout, params, span};

/// Axle positions of the Table 1 8x8, m.
const L8: [f64; 4] = [2.38, 0.79, -0.79, -2.38];

// ---------------------------------------------------------------------------------------------
// Roads, from their definitions.

/// An obstacle as a formula of its own, beside the library's road it should equal.
#[derive(Clone, Copy, Debug)]
enum Profile {
    /// `h sin(π (x - x0) / len)` on `[x0, x0 + len]`.
    Bump { x0: f64, len: f64, h: f64 },
    /// `h` from `x0` on.
    Step { x0: f64, h: f64 },
    /// `-depth` on `[x0, x0 + len)`: vertical walls.
    Pit { x0: f64, len: f64, depth: f64 },
    /// `sqrt(h² - (s - h)²)`, `s = x - x0`, on `[x0, x0 + 2h]`: a semicircle of radius `h` on
    /// flat ground, with vertical tangents at its feet.
    HalfRound { x0: f64, h: f64 },
}

impl Profile {
    /// Where the height or its slope jumps, m.
    fn knots(&self) -> Vec<f64> {
        match *self {
            Profile::Bump { x0, len, .. } | Profile::Pit { x0, len, .. } => vec![x0, x0 + len],
            Profile::Step { x0, .. } => vec![x0],
            Profile::HalfRound { x0, h } => vec![x0, x0 + 2.0 * h],
        }
    }

    /// The height at `x` by the formula of the stretch that holds `at` (a knot with the
    /// stretch after it): a step that ends on a knot sees the road before it.
    fn z(&self, x: f64, at: f64) -> f64 {
        match *self {
            Profile::Bump { x0, len, h } => {
                if (x0..x0 + len).contains(&at) {
                    h * (std::f64::consts::PI * (x - x0) / len).sin()
                } else {
                    0.0
                }
            }
            Profile::Step { x0, h } => {
                if at >= x0 {
                    h
                } else {
                    0.0
                }
            }
            Profile::Pit { x0, len, depth } => {
                if (x0..x0 + len).contains(&at) {
                    -depth
                } else {
                    0.0
                }
            }
            Profile::HalfRound { x0, h } => {
                if (x0..x0 + 2.0 * h).contains(&at) {
                    // h² - (s - h)² written as s (2h - s), the same number without the
                    // cancellation at the feet; a stage a rounding past a foot stands on 0.
                    let s = x - x0;
                    (s * (2.0 * h - s)).max(0.0).sqrt()
                } else {
                    0.0
                }
            }
        }
    }

    /// Whether it is linear between its knots (what the exact method needs).
    fn is_piecewise_linear(&self) -> bool {
        !matches!(self, Profile::Bump { .. } | Profile::HalfRound { .. })
    }

    /// The library's road of the same shape.
    fn road(&self) -> Box<dyn Road> {
        match *self {
            Profile::Bump { x0, len, h } => Box::new(
                HalfSineBump::builder()
                    .height(h)
                    .length(len)
                    .at_distance(x0)
                    .unwrap(),
            ),
            Profile::Step { x0, h } => Box::new(Step::builder().height(h).at_distance(x0).unwrap()),
            Profile::Pit { x0, len, depth } => Box::new(
                Pothole::builder()
                    .depth(depth)
                    .length(len)
                    .edge(0.0)
                    .at_distance(x0)
                    .unwrap(),
            ),
            Profile::HalfRound { x0, h } => {
                Box::new(HalfRound::builder().height(h).at_distance(x0).unwrap())
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The reference solution.

/// Samples of a run at `t = k dt`, one column per channel, as the library names them.
#[derive(Clone, Debug)]
struct Table {
    columns: Vec<(Channel, Vec<f64>)>,
}

impl Table {
    fn channel(&self, c: Channel) -> &[f64] {
        &self.columns.iter().find(|(k, _)| *k == c).unwrap().1
    }
}

/// The channels compared: hull, wheels, deflections, tyre forces, road.
fn compared(n: usize) -> Vec<Channel> {
    let mut c = vec![Channel::Bounce, Channel::Pitch];
    for f in [
        Channel::Wheel as fn(usize) -> Channel,
        Channel::Deflection,
        Channel::TyreForce,
        Channel::Road,
    ] {
        c.extend((0..n).map(f));
    }
    c
}

/// Fixed-step RK4 at about `h` s from rest, sampled every `dt` s for `steps` steps; every step
/// ends where a wheel meets a knot of the road.
fn reference(car: &Car, road: &Profile, speed: f64, dt: f64, steps: usize, h: f64) -> Table {
    let n = car.n();
    let lag: Vec<f64> = car.l.iter().map(|l| car.l[0] - l).collect();
    let mut meets: Vec<f64> = road
        .knots()
        .iter()
        .flat_map(|b| lag.iter().map(move |d| (b + d) / speed))
        .collect();
    meets.sort_by(f64::total_cmp);
    let channels = compared(n);
    let mut columns: Vec<(Channel, Vec<f64>)> = channels
        .iter()
        .map(|&c| (c, Vec::with_capacity(steps + 1)))
        .collect();
    let mut x = vec![0.0; 2 * (n + 2)];
    let mut rk4 = Rk4::new(car);
    let keep = |t: f64, x: &[f64], columns: &mut Vec<(Channel, Vec<f64>)>| {
        let zr: Vec<f64> = (0..n)
            .map(|i| {
                let xi = speed * t - lag[i];
                road.z(xi, xi)
            })
            .collect();
        for (c, v) in columns.iter_mut() {
            v.push(match *c {
                Channel::Bounce => x[0],
                Channel::Pitch => x[1],
                Channel::Wheel(i) => x[2 + i],
                Channel::Deflection(i) => car.defl(x, i),
                Channel::TyreForce(i) => car.tyre(x, &zr, i),
                Channel::Road(i) => zr[i],
                _ => unreachable!(),
            });
        }
    };
    keep(0.0, &x, &mut columns);
    let mut next = 0;
    for k in 0..steps {
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        let mut a = t0;
        while a < t1 {
            while next < meets.len() && meets[next] <= a {
                next += 1;
            }
            let b = if next < meets.len() && meets[next] < t1 {
                meets[next]
            } else {
                t1
            };
            // Every wheel stays on one stretch of the road from a to b: the one at mid-step.
            let at: Vec<f64> = lag.iter().map(|d| speed * 0.5 * (a + b) - d).collect();
            let m = ((b - a) / h).ceil().max(1.0) as usize;
            let hs = (b - a) / m as f64;
            let road_at = |t: f64, z: &mut [f64]| {
                for i in 0..n {
                    z[i] = road.z(speed * t - lag[i], at[i]);
                }
            };
            for j in 0..m {
                rk4.step(car, &mut x, a + j as f64 * hs, hs, &road_at);
            }
            a = b;
        }
        keep(t1, &x, &mut columns);
    }
    Table { columns }
}

/// The largest `|run - reference|` of each compared channel over its peak `max |reference|`,
/// asserted at most `tol`; returns the worst ratio.
#[track_caller]
fn agree(what: &str, run: &Response, reference: &Table, tol: f64) -> f64 {
    let mut worst = 0.0f64;
    for (c, want) in &reference.columns {
        let got = run.channel(*c).unwrap();
        assert_eq!(got.len(), want.len(), "{what}: samples of {c:?}");
        let peak = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let (k, diff) = got
            .iter()
            .zip(want)
            .map(|(g, w)| (g - w).abs())
            .enumerate()
            .fold(
                (0, 0.0f64),
                |(bk, b), (k, d)| if d > b { (k, d) } else { (bk, b) },
            );
        let ratio = diff / peak;
        assert!(
            diff <= tol * peak,
            "{what}: {c:?} differs by {diff:e} (at sample {k}: {} vs {}) over its peak {peak:e}: {ratio:e} > {tol:e}",
            got[k],
            want[k]
        );
        worst = worst.max(ratio);
    }
    worst
}

// ---------------------------------------------------------------------------------------------
// Vehicles and roads of the comparisons.

/// 60 km/h, m/s.
const V60: f64 = 60.0 / 3.6;

/// Where the obstacles start, m of front-wheel travel: no wheel meets a knot on a sample time.
const X0: f64 = 2.01234;

fn bump() -> Profile {
    Profile::Bump {
        x0: X0,
        len: 0.5,
        h: 0.2,
    }
}

fn step() -> Profile {
    Profile::Step { x0: X0, h: 0.1 }
}

/// The shock-limit issue's 10-inch obstacle.
fn half_round() -> Profile {
    Profile::HalfRound { x0: X0, h: 0.254 }
}

fn pit() -> Profile {
    Profile::Pit {
        x0: X0,
        len: 0.5,
        depth: 0.1,
    }
}

/// The Table 1 8x8 with every element, each axle its own values.
fn every_element() -> Params {
    let mut p = Params::paper(4);
    p.nonlinear = Nonlinear {
        cb_rebound: Some(vec![45e3, 40e3, 50e3, 42e3]),
        bump_gap: Some(vec![0.04, 0.05, 0.045, 0.035]),
        bump_k: Some(vec![2e6, 1.5e6, 2.5e6, 1e6]),
        rebound_gap: Some(vec![0.03, 0.012, 0.01, 0.04]),
        rebound_k: Some(vec![1e6, 8e5, 1.2e6, 9e5]),
        tyre_radius: None,
    };
    p.validate().unwrap();
    p
}

/// The every-element 8x8 with one kind of stop taken off.
fn without(p: &Params, bump: bool) -> Params {
    let mut q = p.clone();
    if bump {
        (q.nonlinear.bump_gap, q.nonlinear.bump_k) = (None, None);
    } else {
        (q.nonlinear.rebound_gap, q.nonlinear.rebound_k) = (None, None);
    }
    q
}

// ---------------------------------------------------------------------------------------------
// Running the library.

/// Output step and end of the comparisons, s, and the reference's step.
const DT: f64 = 1e-4;
const T_END: f64 = 1.2;
const H: f64 = 1e-6;

fn opts(method: Method, speed: f64) -> SimOptions {
    SimOptions {
        speed,
        t_end: T_END,
        dt: DT,
        method,
        rtol: 1e-10,
        atol: 1e-12,
        ..SimOptions::default()
    }
}

/// `ẋ` of the Table 1 layout with parameters `p` and with `q` at state `x` over road `z`, for
/// the generated and for the runtime model: `(which, with p, with q)`.
fn rates_of_both(
    p: &Params,
    q: &Params,
    x: &[f64],
    z: &[f64],
) -> [(&'static str, Vec<f64>, Vec<f64>); 2] {
    let generated = |p: &Params| rate_of(&Paper8x8::with_params(p).unwrap(), x, z);
    let runtime = |p: &Params| rate_of(&RuntimeModel::new(L8.to_vec(), p.clone()).unwrap(), x, z);
    [
        ("generated", generated(p), generated(q)),
        ("runtime", runtime(p), runtime(q)),
    ]
}

/// The model's `ẋ` at state `x` over road heights `z`.
fn rate_of<M: Model>(m: &M, x: &[f64], z: &[f64]) -> Vec<f64> {
    let mut s = m.zero_state();
    s.as_mut().copy_from_slice(x);
    let mut w = m.zero_wheels::<f64>();
    w.as_mut().copy_from_slice(z);
    let mut dx = m.zero_state();
    m.derivative(&s, &w, &mut dx);
    dx.as_ref().to_vec()
}

/// The largest `|a - b|` of any channel but time, over that channel's peak in either.
fn largest_difference(a: &Response, b: &Response) -> (f64, String) {
    let mut worst = (0.0f64, String::new());
    for c in a.channels().skip(1) {
        let (x, y) = (a.channel(c).unwrap(), b.channel(c).unwrap());
        assert_eq!(x.len(), y.len());
        let peak = x.iter().chain(y).fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = x
            .iter()
            .zip(y)
            .fold(0.0f64, |m, (u, v)| m.max((u - v).abs()));
        if diff > 0.0 && diff / peak > worst.0 {
            worst = (diff / peak, c.name());
        }
    }
    worst
}

/// The worst `|run - reference|` over the reference channel's peak, and the channel.
fn worst(run: &Response, reference: &Table) -> (f64, Channel) {
    let mut w = (0.0f64, Channel::Bounce);
    for (c, want) in &reference.columns {
        let got = run.channel(*c).unwrap();
        let peak = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = got
            .iter()
            .zip(want)
            .fold(0.0f64, |m, (g, v)| m.max((g - v).abs()));
        if diff / peak > w.0 {
            w = (diff / peak, *c);
        }
    }
    w
}

/// The road channels are the road itself, `road.height(v t - (l_1 - l_i))` at each sample.
#[track_caller]
fn road_channels_are_the_road(what: &str, run: &Response, road: &dyn Road, l: &[f64], v: f64) {
    let t = run.channel(Channel::Time).unwrap();
    for i in 0..l.len() {
        let zr = run.channel(Channel::Road(i)).unwrap();
        for (k, (&t, &z)) in t.iter().zip(zr).enumerate() {
            let want = road.height(v * t - (l[0] - l[i]));
            assert_eq!(z, want, "{what}: zr{} at sample {k} (t = {t})", i + 1);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The comparisons.

/// What must happen in a run: some wheel lifts, some bump stop or rebound stop is met.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Acts {
    lift: bool,
    bump: bool,
    rebound: bool,
}

/// Per axle, what the reference did: wheel in the air (tyre at its floor), into each stop.
fn acted(car: &Car, r: &Table) -> Vec<Acts> {
    (0..car.n())
        .map(|i| {
            let (d, f) = (
                r.channel(Channel::Deflection(i)),
                r.channel(Channel::TyreForce(i)),
            );
            Acts {
                lift: f.iter().any(|&f| f <= -car.load[i]),
                bump: car.bump[i].1 > 0.0 && d.iter().any(|&d| -d > car.bump[i].0),
                rebound: car.rebound[i].1 > 0.0 && d.iter().any(|&d| d > car.rebound[i].0),
            }
        })
        .collect()
}

/// The Table 1 layout with `p` over `road` at `speed`: the library's RK4 and Dopri5 runs of the
/// generated and the runtime model against the reference, and the elements each run meets.
fn case(p: &Params, road: Profile, speed: f64, expect: Acts) {
    let car = Car::new(&L8, p, Contact::Unilateral);
    let steps = (T_END / DT).round() as usize;
    let want = reference(&car, &road, speed, DT, steps, H);
    let lib_road = road.road();
    let generated = Paper8x8::with_params(p).unwrap();
    let runtime = RuntimeModel::new(L8.to_vec(), p.clone()).unwrap();
    for (floor, load) in generated.tyre_floor().iter().zip(&car.load) {
        assert!(
            (floor + load).abs() <= 1e-12 * load,
            "static load {load} N, floor {floor} N"
        );
    }
    assert_eq!(generated.tyre_floor(), runtime.tyre_floor());

    // What the reference itself meets: the run is beyond the linear model.
    let acts = acted(&car, &want);
    let any = Acts {
        lift: acts.iter().any(|a| a.lift),
        bump: acts.iter().any(|a| a.bump),
        rebound: acts.iter().any(|a| a.rebound),
    };
    assert_eq!(any, expect, "the reference, per axle: {acts:?}");
    // Our roads are the library's.
    for k in 0..=2000 {
        let x = -5.0 + 0.01 * k as f64 + 1e-7;
        assert_eq!(road.z(x, x), lib_road.height(x), "road at x = {x}");
    }

    let rk4 = opts(Method::Rk4, speed);
    let g = record(&generated, &*lib_road, &rk4).unwrap();
    let r = record(&runtime, &*lib_road, &rk4).unwrap();
    let rk4_worst = agree("rk4, generated", &g, &want, 1e-4);
    agree("rk4, runtime", &r, &want, 1e-4);
    let (diff, channel) = largest_difference(&g, &r);
    assert!(
        diff <= 1e-12,
        "generated and runtime differ by {diff:e} of the peak of {channel}"
    );
    road_channels_are_the_road("rk4", &g, &*lib_road, &L8, speed);

    let dopri5 = opts(Method::Dopri5, speed);
    let g5 = record(&generated, &*lib_road, &dopri5).unwrap();
    let r5 = record(&runtime, &*lib_road, &dopri5).unwrap();
    let dopri5_worst = agree("dopri5, generated", &g5, &want, 1e-6);
    agree("dopri5, runtime", &r5, &want, 1e-6);
    road_channels_are_the_road("dopri5", &g5, &*lib_road, &L8, speed);
    eprintln!("{road:?}: worst rk4 {rk4_worst:.2e}, dopri5 {dopri5_worst:.2e} of a peak");

    // The library's account of the run is the reference's.
    let mut events = AxleEvents::new(&generated, DT);
    simulate(&generated, &*lib_road, &rk4, &mut events).unwrap();
    for (e, a) in events.axles.iter().zip(&acts) {
        let got = Acts {
            lift: e.lift_off_at.is_some(),
            bump: e.bump_stop.is_some(),
            rebound: e.rebound_stop.is_some(),
        };
        assert_eq!(got, *a, "axle {}: events {e:?}", e.axle);
        if let Some(t) = e.lift_off_at {
            let f = want.channel(Channel::TyreForce(e.axle - 1));
            let first = f.iter().position(|&f| f <= -car.load[e.axle - 1]).unwrap();
            assert!(
                (t - first as f64 * DT).abs() <= 1.5 * DT,
                "axle {} lifts at {t} s",
                e.axle
            );
            let air = f.iter().filter(|&&f| f <= -car.load[e.axle - 1]).count() as f64 * DT;
            assert!(
                (e.airborne_s - air).abs() <= 4.0 * DT,
                "axle {}: {} s in the air, the reference {air} s",
                e.axle,
                e.airborne_s
            );
        }
        let d = want.channel(Channel::Deflection(e.axle - 1));
        let scale = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let i = e.axle - 1;
        for (contact, (gap, k), sign) in [
            (e.bump_stop, car.bump[i], -1.0),
            (e.rebound_stop, car.rebound[i], 1.0),
        ] {
            let Some(c) = contact else { continue };
            let deepest = d.iter().fold(0.0f64, |m, v| m.max(sign * v - gap));
            assert!(
                (c.peak_penetration_m - deepest).abs() <= 1e-4 * scale,
                "axle {}: {} m into a stop, the reference {deepest} m",
                e.axle,
                c.peak_penetration_m
            );
            assert!((c.peak_force_n - k * c.peak_penetration_m).abs() <= 1e-9 * c.peak_force_n);
        }
    }

    // The figures of a run (the CLI's summary) never put a tyre in tension.
    let mut figures = Metrics::default();
    simulate(&generated, &*lib_road, &rk4, &mut figures).unwrap();
    for i in 0..4 {
        let tyre = figures.channel(Channel::TyreForce(i)).unwrap();
        let lowest = want
            .channel(Channel::TyreForce(i))
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        assert!(
            tyre.min >= -car.load[i],
            "axle {}: tyre force {} N below -{} N",
            i + 1,
            tyre.min,
            car.load[i]
        );
        assert!(
            (tyre.min - lowest).abs() <= 1e-4 * tyre.max_abs(),
            "axle {}: lowest tyre force {} N, the reference's {lowest} N",
            i + 1,
            tyre.min
        );
    }

    // The exact method solves only the linear model, and says so rather than answer with it.
    if road.is_piecewise_linear() {
        let exact = record(&generated, &*lib_road, &opts(Method::Exact, speed));
        if !p.nonlinear.is_none() {
            assert!(
                matches!(exact, Err(SimError::ExactNonlinear { .. })),
                "{exact:?}"
            );
        } else if let Some(axle) = acts.iter().position(|a| a.lift) {
            let f = want.channel(Channel::TyreForce(axle));
            let first = f.iter().position(|&f| f <= -car.load[axle]).unwrap() as f64 * DT;
            let first_axle = |e: &SimError| matches!(*e, SimError::ExactContactLost { axle: a, t } if a == axle + 1 && (t - first).abs() <= DT);
            assert!(
                exact.as_ref().is_err_and(first_axle),
                "{exact:?}, the reference lifts axle {} at {first} s",
                axle + 1
            );
        } else {
            agree("exact", &exact.unwrap(), &want, 1e-6);
        }
    }

    // Without the elements (the linear tyre, no stops, one damping) the answer is another.
    let mut linear = p.clone();
    linear.nonlinear = Nonlinear::default();
    let lin = record(
        &Paper8x8::with_params(&linear).unwrap(),
        &*lib_road,
        &SimOptions {
            contact: Contact::Linear,
            ..rk4.clone()
        },
    )
    .unwrap();
    let (off, channel) = worst(&lin, &want);
    if expect == NOTHING {
        // Nothing engaged: the unilateral model is the linear one, to the bit.
        assert_eq!(largest_difference(&g, &lin), (0.0, String::new()));
    } else {
        assert!(
            off > 1e-2,
            "the linear model is only {off:e} off ({channel:?})"
        );
    }
}

const NOTHING: Acts = Acts {
    lift: false,
    bump: false,
    rebound: false,
};
const LIFTS: Acts = Acts {
    lift: true,
    ..NOTHING
};
const EVERYTHING: Acts = Acts {
    lift: true,
    bump: true,
    rebound: true,
};

#[test]
fn table1_8x8_over_a_20cm_bump_lifts_its_wheels_as_the_definitions_say() {
    case(&Params::paper(4), bump(), V60, LIFTS);
}

#[test]
fn table1_8x8_over_the_paper_step_keeps_its_wheels_down() {
    // The paper's cases never lift a wheel: the unilateral model is the linear one there.
    case(&Params::paper(4), step(), V60, NOTHING);
}

#[test]
fn table1_8x8_over_a_pothole_with_vertical_walls_flies_over_it() {
    case(&Params::paper(4), pit(), V60, LIFTS);
}

#[test]
fn table1_8x8_over_a_10_inch_half_round_lifts_its_wheels() {
    case(&Params::paper(4), half_round(), V60, LIFTS);
}

#[test]
fn every_element_8x8_over_a_10_inch_half_round_meets_all_its_elements() {
    case(&every_element(), half_round(), V60, EVERYTHING);
}

#[test]
fn every_element_8x8_over_a_20cm_bump_meets_all_its_elements() {
    case(&every_element(), bump(), V60, EVERYTHING);
}

#[test]
fn every_element_8x8_over_the_paper_step_meets_both_stops() {
    let both = Acts {
        lift: false,
        ..EVERYTHING
    };
    case(&every_element(), step(), V60, both);
}

#[test]
fn every_element_8x8_over_a_pothole_hangs_its_wheels_on_the_rebound_stops() {
    let hangs = Acts {
        lift: true,
        bump: false,
        rebound: true,
    };
    case(&every_element(), pit(), V60, hangs);
}

/// The reference itself: halving its step changes no channel by more than 1e-9 of its peak
/// (5e-8 on the half-round), so its own error is far below the tolerances it judges. The
/// half-round's slope is infinite at its feet: there `z ~ sqrt(s)` and RK4's error falls only
/// as `h^1.5`, 1.3e-8 of the bounce's peak at 1 µs, still 75 times below Dopri5's 1e-6.
#[test]
#[ignore = "slow: 16 reference runs"]
fn the_reference_converges() {
    for p in [Params::paper(4), every_element()] {
        let car = Car::new(&L8, &p, Contact::Unilateral);
        for road in [bump(), half_round(), step(), pit()] {
            let fine = reference(&car, &road, V60, DT, 12_000, H / 2.0);
            let coarse = reference(&car, &road, V60, DT, 12_000, H);
            for ((c, a), (_, b)) in fine.columns.iter().zip(&coarse.columns) {
                let peak = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let diff = a
                    .iter()
                    .zip(b)
                    .fold(0.0f64, |m, (u, v)| m.max((u - v).abs()));
                let bound = match road {
                    Profile::HalfRound { .. } => 5e-8,
                    _ => 1e-9,
                };
                assert!(
                    diff <= bound * peak,
                    "{road:?}: {c:?} by {diff:e} of {peak:e}"
                );
            }
        }
    }
}

/// The comparisons at other speeds: slower, where the wheels stay longer on the obstacles, and
/// faster, where they fly further.
#[test]
#[ignore = "slow: 16 reference runs"]
fn the_model_is_its_definitions_at_40_and_90_kmh() {
    for kmh in [40.0, 90.0] {
        for p in [Params::paper(4), every_element()] {
            let car = Car::new(&L8, &p, Contact::Unilateral);
            for road in [bump(), half_round(), step(), pit()] {
                let want = reference(&car, &road, kmh / 3.6, DT, 12_000, H);
                let a = acted(&car, &want);
                let expect = Acts {
                    lift: a.iter().any(|a| a.lift),
                    bump: a.iter().any(|a| a.bump),
                    rebound: a.iter().any(|a| a.rebound),
                };
                eprintln!("{kmh} km/h {road:?}: {expect:?}");
                case(&p, road, kmh / 3.6, expect);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Closed forms.

/// Both 8x8s, generated and at run time.
fn both_models(p: &Params) -> (Paper8x8, RuntimeModel) {
    (
        Paper8x8::with_params(p).unwrap(),
        RuntimeModel::new(L8.to_vec(), p.clone()).unwrap(),
    )
}

/// `got` equals `want` entry by entry, to `rel` of the largest entry of `want` of its kind
/// (positions' rates and accelerations each).
#[track_caller]
fn same_rate(what: &str, got: &[f64], want: &[f64], rel: f64) {
    let half = want.len() / 2;
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        let of_kind = if k < half {
            &want[..half]
        } else {
            &want[half..]
        };
        let scale = of_kind.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            (g - w).abs() <= rel * scale,
            "{what}: entry {k}: {g} vs {w} (scale {scale})"
        );
    }
}

/// Once every wheel is off the ground, nothing but internal forces and the static loads act,
/// and the static loads add up to the weight: the mass centre of hull and wheels falls with
/// exactly `g`, whatever the suspension does (RK4 integrates that quadratic exactly).
#[test]
fn in_the_air_the_mass_centre_falls_on_a_parabola() {
    let road = Step::builder().height(-3.0).at_distance(X0).unwrap();
    for p in [Params::paper(4), every_element()] {
        let (generated, runtime) = both_models(&p);
        let weight = G * (p.mb + p.mw.iter().sum::<f64>());
        let loads: f64 = generated.tyre_floor().iter().map(|f| -f).sum();
        assert!(
            (loads - weight).abs() <= 1e-12 * weight,
            "{loads} N vs {weight} N"
        );
        let o = SimOptions {
            t_end: 1.0,
            ..opts(Method::Rk4, V60)
        };
        for run in [
            record(&generated, &road, &o).unwrap(),
            record(&runtime, &road, &o).unwrap(),
        ] {
            let floor = generated.tyre_floor();
            let tyre: Vec<&[f64]> = (0..4)
                .map(|i| run.channel(Channel::TyreForce(i)).unwrap())
                .collect();
            let flying: Vec<bool> = (0..run.len())
                .map(|k| (0..4).all(|i| tyre[i][k] == floor[i]))
                .collect();
            let first = flying.iter().position(|&f| f).unwrap();
            let last = first + flying[first..].iter().take_while(|&&f| f).count() - 1;
            assert!(
                last - first >= 4000,
                "in the air from sample {first} to {last} only"
            );
            let zb = run.channel(Channel::Bounce).unwrap();
            let zw: Vec<&[f64]> = (0..4)
                .map(|i| run.channel(Channel::Wheel(i)).unwrap())
                .collect();
            let mass = p.mb + p.mw.iter().sum::<f64>();
            let centre =
                |k: usize| (p.mb * zb[k] + (0..4).map(|i| p.mw[i] * zw[i][k]).sum::<f64>()) / mass;
            let want = -G * DT * DT;
            for k in first + 2..last - 1 {
                let second = centre(k + 1) - 2.0 * centre(k) + centre(k - 1);
                assert!(
                    (second - want).abs() <= 1e-6 * want.abs(),
                    "second difference {second:e} m at sample {k}, want {want:e}"
                );
            }
        }
    }
}

/// A wheel above the road feels its suspension force and its share of the weight:
/// `mw Zw'' = F - P`, whatever the road below it; as soon as the tyre touches, `Kw (z - Zw)`
/// more.
#[test]
fn a_wheel_in_the_air_feels_its_suspension_and_its_static_load() {
    for p in [Params::paper(4), every_element()] {
        let car = Car::new(&L8, &p, Contact::Unilateral);
        let (generated, runtime) = both_models(&p);
        let n = 4;
        let mut x = vec![0.0; 12];
        x[0] = -0.02;
        x[1] = 0.01;
        x[2 + 1] = 0.1; // wheel 2 10 cm up
        x[n + 2] = 0.3;
        x[n + 3] = -0.2;
        x[n + 4 + 1] = 0.8;
        let touch = x[3] - car.load[1] / car.kw[1]; // road height where its tyre just pushes
        for (z, in_air) in [
            (0.0, true),
            (-0.3, true),
            (touch - 1e-3, true),
            (touch + 1e-3, false),
        ] {
            let road = [0.0, z, 0.0, 0.0];
            let f = car.suspension(&x, 1);
            let tyre = if in_air {
                -car.load[1]
            } else {
                car.kw[1] * (z - x[3])
            };
            let want = (f + tyre) / car.mw[1];
            let mut all = vec![0.0; 12];
            car.derivative(&x, &road, &mut all);
            for (what, got) in [
                ("generated", rate_of(&generated, &x, &road)),
                ("runtime", rate_of(&runtime, &x, &road)),
            ] {
                let a = got[n + 4 + 1];
                assert!(
                    (a - want).abs() <= 1e-12 * want.abs(),
                    "{what}, road at {z} m: Zw'' = {a}, want (F - P)/mw = {want}"
                );
                same_rate(what, &got, &all, 1e-12);
            }
        }
    }
}

/// Past its gap a stop adds exactly its stiffness times the penetration: on the wheel
/// `∓ k e / mw`, on the hull `± k e / mb` and `± l k e / Iy`; short of its gap, nothing at all.
#[test]
fn a_stop_adds_its_stiffness_past_its_gap_and_nothing_before() {
    let p = every_element();
    let car = Car::new(&L8, &p, Contact::Unilateral);
    let n = 4;
    for bump in [true, false] {
        let bare = without(&p, bump);
        for i in 0..n {
            let (gap, k) = if bump { car.bump[i] } else { car.rebound[i] };
            for e in [0.01, 0.002, -1e-3] {
                // The hull still, the wheel moved by gap + e (up into a bump stop, down into a
                // rebound stop), the road under it so its tyre is at its static load.
                let mut x = vec![0.0; 12];
                x[2 + i] = if bump { gap + e } else { -(gap + e) };
                let mut road = [0.0; 4];
                road[i] = x[2 + i];
                let pushes = if bump { 1.0 } else { -1.0 };
                let force = k * e.max(0.0); // pushing hull and wheel apart for a bump stop
                for (what, with, plain) in rates_of_both(&p, &bare, &x, &road) {
                    let mut added = [0.0; 12];
                    added[n + 2] = pushes * force / car.mb;
                    added[n + 3] = pushes * car.l[i] * force / car.iy;
                    added[n + 4 + i] = -pushes * force / car.mw[i];
                    for s in 0..12 {
                        let d = with[s] - plain[s];
                        let tol = 1e-12 * (with[s].abs() + plain[s].abs());
                        assert!(
                            (d - added[s]).abs() <= tol,
                            "{what}, axle {}, {} stop, {e} m in: entry {s} changes by {d}, want {}",
                            i + 1,
                            if bump { "bump" } else { "rebound" },
                            added[s]
                        );
                        if e < 0.0 {
                            assert_eq!(with[s], plain[s], "{what}: short of the gap");
                        }
                    }
                }
            }
        }
    }
}

/// `cb` damps compression and only compression, `cb_rebound` extension and only extension:
/// the force is `c defl'` with the coefficient of the direction, and the other coefficient
/// changes nothing.
#[test]
fn each_damping_works_only_in_its_own_direction() {
    let p = every_element();
    let car = Car::new(&L8, &p, Contact::Unilateral);
    let n = 4;
    for i in 0..n {
        for rate in [-0.7, 0.7, -1e-3, 1e-3] {
            let mut x = vec![0.0; 12];
            x[n + 4 + i] = -rate; // defl' = -Zw'
            let c = if rate < 0.0 {
                p.cb[i]
            } else {
                p.nonlinear.cb_rebound.as_ref().unwrap()[i]
            };
            let f = c * rate;
            let mut want = vec![0.0; 12];
            want[2 + i] = -rate;
            want[n + 2] = -f / car.mb;
            want[n + 3] = -car.l[i] * f / car.iy;
            want[n + 4 + i] = f / car.mw[i];
            // The other direction's coefficient tripled.
            let mut other = p.clone();
            if rate < 0.0 {
                other.nonlinear.cb_rebound.as_mut().unwrap()[i] *= 3.0;
            } else {
                other.cb[i] *= 3.0;
            }
            let road = [0.0; 4];
            for (what, got, again) in rates_of_both(&p, &other, &x, &road) {
                let what = format!("{what}, axle {}, defl' = {rate}", i + 1);
                same_rate(&what, &got, &want, 1e-14);
                same_rate(
                    &format!("{what}, the other coefficient tripled"),
                    &again,
                    &want,
                    1e-14,
                );
            }
        }
    }
}

/// Under `Contact::Linear` the model is the textbook one, `ẋ = A x + B z` of its matrices,
/// tyres pulling included; and its runs are the linear definitions' (RK4 over the bump, where
/// every tyre pulls) and the exact method's (over the pothole).
#[test]
fn linear_contact_is_the_textbook_model() {
    let mut rng = crate::lcg::Lcg(28);
    let p = Params::paper(4);
    let car = Car::new(&L8, &p, Contact::Linear);
    let (mut generated, mut runtime) = both_models(&p);
    generated.set_contact(Contact::Linear);
    runtime.set_contact(Contact::Linear);
    let (a, b) = generated.matrices().state_space();
    for _ in 0..50 {
        let x: Vec<f64> = (0..12).map(|_| 0.2 * rng.signed()).collect();
        let z: Vec<f64> = (0..4).map(|_| 0.2 * rng.signed()).collect();
        let textbook = &a * nalgebra::DVector::from_column_slice(&x)
            + &b * nalgebra::DVector::from_column_slice(&z);
        let mut definition = vec![0.0; 12];
        car.derivative(&x, &z, &mut definition);
        same_rate("definitions", textbook.as_slice(), &definition, 1e-12);
        same_rate(
            "generated",
            &rate_of(&generated, &x, &z),
            &definition,
            1e-12,
        );
        same_rate("runtime", &rate_of(&runtime, &x, &z), &definition, 1e-12);
    }

    let linear = |method| SimOptions {
        contact: Contact::Linear,
        ..opts(method, V60)
    };
    let want = reference(&car, &bump(), V60, DT, 12_000, H);
    let floor = want
        .channel(Channel::TyreForce(0))
        .iter()
        .copied()
        .fold(0.0, f64::min);
    assert!(floor < -2.0 * car.load[0], "the front tyre pulls {floor} N");
    agree(
        "rk4",
        &record(&generated, &*bump().road(), &linear(Method::Rk4)).unwrap(),
        &want,
        1e-4,
    );
    agree(
        "rk4",
        &record(&runtime, &*bump().road(), &linear(Method::Rk4)).unwrap(),
        &want,
        1e-4,
    );
    let want = reference(&car, &pit(), V60, DT, 12_000, H);
    let exact = record(&generated, &*pit().road(), &linear(Method::Exact)).unwrap();
    agree("exact", &exact, &want, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Batched lanes.

/// Four vehicles (every element, Table 1, softer stops, other rebound damping) in one batch:
/// over one road at one speed each lane is its single run to the bit (the same steps); over
/// four roads at four speeds (steps split where any lane's wheel meets a
/// knot) to RK4's own error, 1e-5.
fn lanes_equal_single_runs<M: halfcar_core::batch::LaneModel + LinearModel>(
    make: impl Fn(&Params) -> M,
    contact: Contact,
) {
    let mut soft = every_element();
    for g in soft.nonlinear.bump_gap.as_mut().unwrap() {
        *g *= 0.7;
    }
    soft.nonlinear.rebound_k = Some(vec![3e6; 4]);
    let mut damped = every_element();
    damped.nonlinear.cb_rebound = Some(vec![80e3, 20e3, 60e3, 30e3]);
    let models: Vec<M> = [every_element(), Params::paper(4), soft, damped]
        .iter()
        .map(&make)
        .collect();
    let o = SimOptions {
        contact,
        ..opts(Method::Rk4, V60)
    };
    let mut events = Vec::new();
    let mut batch = |roads: [&dyn Road; 4], speeds: [f64; 4], tol: f64| {
        let lanes = core::array::from_fn(|j| Scenario {
            model: &models[j],
            road: roads[j],
            speed: speeds[j],
        });
        let mut out: [Response; 4] = core::array::from_fn(|_| Response::new(4));
        simulate_lanes(lanes, &o, &mut out).unwrap();
        for j in 0..4 {
            let own = SimOptions {
                speed: speeds[j],
                ..o.clone()
            };
            let single = record(&models[j], roads[j], &own).unwrap();
            let (diff, channel) = largest_difference(&out[j], &single);
            assert!(
                diff <= tol,
                "{contact:?}, lane {} over {}: {channel} differs by {diff:e} of its peak",
                j + 1,
                roads[j].name()
            );
            let mut e = AxleEvents::new(&models[j], DT);
            simulate(&models[j], roads[j], &own, &mut e).unwrap();
            events.push(e);
        }
    };
    let roads: Vec<Box<dyn Road>> = [bump(), pit(), step()].iter().map(Profile::road).collect();
    for road in &roads {
        batch([&**road; 4], [V60; 4], 0.0);
    }
    let long = Profile::Bump {
        x0: 3.3,
        len: 1.2,
        h: 0.15,
    }
    .road();
    batch(
        [&*roads[0], &*roads[1], &*roads[2], &*long],
        [V60, 40.0 / 3.6, 75.0 / 3.6, 25.0 / 3.6],
        1e-5,
    );
    // The batches do meet the elements.
    let axles = || events.iter().flat_map(|e| &e.axles);
    assert!(axles().any(|a| a.lift_off_at.is_some()));
    assert!(axles().any(|a| a.bump_stop.is_some()));
    assert!(axles().any(|a| a.rebound_stop.is_some()));
}

#[test]
fn batched_lanes_with_elements_are_their_single_runs() {
    lanes_equal_single_runs(|p| Paper8x8::with_params(p).unwrap(), Contact::Unilateral);
    lanes_equal_single_runs(
        |p| RuntimeModel::new(L8.to_vec(), p.clone()).unwrap(),
        Contact::Unilateral,
    );
}

/// `SimOptions::contact` says the law a run uses "whatever the model's own": in a batch too.
#[test]
fn batched_lanes_run_under_the_options_contact() {
    lanes_equal_single_runs(|p| Paper8x8::with_params(p).unwrap(), Contact::Linear);
}

// ---------------------------------------------------------------------------------------------
// Properties on random vehicles.

impl Car {
    /// Mechanical energy over a road standing at `z`: kinetic, springs, stops, and the tyres'
    /// potential, whose force is `T_i` (quadratic while the tyre pushes, linear beyond: a wheel
    /// in the air lifts its share of the weight).
    fn energy(&self, x: &[f64], z: &[f64]) -> f64 {
        let n = self.n();
        let mut e = 0.5 * self.mb * x[n + 2].powi(2) + 0.5 * self.iy * x[n + 3].powi(2);
        for i in 0..n {
            let d = self.defl(x, i);
            let (bg, bk) = self.bump[i];
            let (rg, rk) = self.rebound[i];
            e += 0.5 * self.mw[i] * x[n + 4 + i].powi(2) + 0.5 * self.kb[i] * d * d;
            e += 0.5 * bk * (-d - bg).max(0.0).powi(2) + 0.5 * rk * (d - rg).max(0.0).powi(2);
            let up = x[2 + i] - z[i]; // the wheel above the road
            let (kw, p) = (self.kw[i], self.load[i]);
            let lift = p / kw; // where the tyre stops pushing
            e += if self.unilateral && up > lift {
                0.5 * kw * lift * lift + p * (up - lift)
            } else {
                0.5 * kw * up * up
            };
        }
        e
    }

    /// Power the dampers take, W.
    fn dissipation(&self, x: &[f64]) -> f64 {
        (0..self.n())
            .map(|i| {
                let r = self.defl_rate(x, i);
                self.damping(i, r) * r * r
            })
            .sum()
    }

    /// `dE/dt` at state `x` with rate `dx` over a road standing at `z`, and the sum of the
    /// magnitudes of its terms: kinetic, elastic (springs and stops) and tyre powers.
    fn energy_rate(&self, x: &[f64], dx: &[f64], z: &[f64]) -> (f64, f64) {
        let n = self.n();
        let mut terms = vec![
            self.mb * x[n + 2] * dx[n + 2],
            self.iy * x[n + 3] * dx[n + 3],
        ];
        for i in 0..n {
            let r = self.defl_rate(x, i);
            let elastic = self.suspension(x, i) - self.damping(i, r) * r;
            terms.push(self.mw[i] * x[n + 4 + i] * dx[n + 4 + i]);
            terms.push(elastic * (dx[0] + self.l[i] * dx[1] - dx[2 + i]));
            terms.push(-self.tyre(x, z, i) * dx[2 + i]);
        }
        (terms.iter().sum(), terms.iter().map(|t| t.abs()).sum())
    }

    /// The magnitude each entry of `ẋ` is computed from: the sums of `derivative` with every
    /// term made positive (the scale of its rounding).
    fn magnitudes(&self, x: &[f64], z: &[f64]) -> Vec<f64> {
        let n = self.n();
        let mut m: Vec<f64> = x[n + 2..].iter().map(|v| v.abs()).collect();
        m.extend(vec![0.0; n + 2]);
        for i in 0..n {
            let (d, r) = (self.defl(x, i), self.defl_rate(x, i));
            let (bg, bk) = self.bump[i];
            let (rg, rk) = self.rebound[i];
            let f = (self.kb[i] * d).abs()
                + (self.damping(i, r) * r).abs()
                + rk * (d - rg).max(0.0)
                + bk * (-d - bg).max(0.0);
            m[n + 2] += f / self.mb;
            m[n + 3] += (self.l[i] * f).abs() / self.iy;
            m[n + 4 + i] = (f + self.tyre(x, z, i).abs()) / self.mw[i];
        }
        m
    }
}

/// Rebound damping and both stops on every axle, random.
fn elements(n: usize) -> impl Strategy<Value = Nonlinear> {
    let each = |r: std::ops::Range<f64>| prop::collection::vec(r, n);
    (
        each(2e3..8e4),
        each(0.0..0.08),
        each(0.0..3e6),
        each(0.0..0.08),
        each(0.0..2e6),
    )
        .prop_map(|(cbr, bg, bk, rg, rk)| Nonlinear {
            cb_rebound: Some(cbr),
            bump_gap: Some(bg),
            bump_k: Some(bk),
            rebound_gap: Some(rg),
            rebound_k: Some(rk),
            tyre_radius: None,
        })
}

/// A random layout and parameters with every element.
fn vehicle(axles: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = (Vec<f64>, Params)> {
    layout(axles)
        .prop_flat_map(|l| {
            let n = l.len();
            (Just(l), params(n), elements(n))
        })
        .prop_map(|(l, mut p, e)| {
            p.nonlinear = e;
            (l, p)
        })
}

/// A vehicle, a state (displacements to 12 cm, velocities to 1.5 m/s: wheels in the air and
/// into their stops) and road heights (to 10 cm).
fn vehicle_in_motion(
    axles: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = (Vec<f64>, Params, Vec<f64>, Vec<f64>)> {
    vehicle(axles).prop_flat_map(|(l, p)| {
        let n = l.len();
        (
            Just(l),
            Just(p),
            prop::collection::vec(-1.0..1.0f64, 2 * (n + 2)),
            prop::collection::vec(-0.1..0.1f64, n),
        )
            .prop_map(move |(l, p, mut x, z)| {
                for (k, v) in x.iter_mut().enumerate() {
                    *v *= if k < n + 2 { 0.12 } else { 1.5 };
                }
                (l, p, x, z)
            })
    })
}

/// `derivative` of `m` is the definitions' at `x` over `z`, to rounding.
fn is_the_definitions<M: Model>(
    m: &M,
    car: &Car,
    x: &[f64],
    z: &[f64],
) -> Result<(), TestCaseError> {
    let got = rate_of(m, x, z);
    let mut want = vec![0.0; x.len()];
    car.derivative(x, z, &mut want);
    for (k, ((g, w), s)) in got.iter().zip(&want).zip(car.magnitudes(x, z)).enumerate() {
        prop_assert!(
            (g - w).abs() <= 1e-13 * s,
            "entry {}: {} vs {} (of terms {})",
            k,
            g,
            w,
            s
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(64))]

    /// At any state, wheels in the air and stops engaged included, the runtime model's and the
    /// generated 8x8's right-hand sides are the definitions, and with the road still the
    /// energy changes at exactly minus the dampers' power.
    #[test]
    fn the_derivative_is_the_definitions_and_loses_energy_only_to_the_dampers(
        (l, p, x, z) in vehicle_in_motion(2..=8),
        (p8, x8, z8) in vehicle_in_motion(4..=4).prop_map(|(_, p, x, z)| (p, x, z)),
        linear in any::<bool>(),
    ) {
        let contact = if linear { Contact::Linear } else { Contact::Unilateral };
        let car = Car::new(&l, &p, contact);
        let mut runtime = RuntimeModel::new(l.clone(), p.clone()).unwrap();
        runtime.set_contact(contact);
        is_the_definitions(&runtime, &car, &x, &z)?;
        let car8 = Car::new(&L8, &p8, contact);
        let mut generated = Paper8x8::with_params(&p8).unwrap();
        generated.set_contact(contact);
        is_the_definitions(&generated, &car8, &x8, &z8)?;
        for (car, dx, x, z) in [(&car, rate_of(&runtime, &x, &z), &x, &z), (&car8, rate_of(&generated, &x8, &z8), &x8, &z8)] {
            let (de, scale) = car.energy_rate(x, &dx, z);
            let power = car.dissipation(x);
            prop_assert!(
                (de + power).abs() <= 1e-12 * (scale + power),
                "dE/dt = {} but the dampers take {} W", de, power
            );
        }
    }
}

/// Energy, its rate and the dampers' power at each sample from `from` s on, by the definitions
/// (the rate from the model's own `ẋ`).
struct Energy<'a> {
    car: &'a Car,
    from: f64,
    /// (t, E, power, dE/dt, scale of the dE/dt terms).
    at: Vec<(f64, f64, f64, f64, f64)>,
    /// Whether a stop was engaged at some sample (its potential then counts).
    stopped: bool,
}

impl Observer for Energy<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t < self.from {
            return;
        }
        let car = self.car;
        let (e, (de, scale)) = (
            car.energy(s.state, s.road),
            car.energy_rate(s.state, s.rate, s.road),
        );
        self.at.push((s.t, e, car.dissipation(s.state), de, scale));
        self.stopped |= (0..car.n()).any(|i| {
            let d = car.defl(s.state, i);
            (car.bump[i].1 > 0.0 && -d > car.bump[i].0)
                || (car.rebound[i].1 > 0.0 && d > car.rebound[i].0)
        });
    }
}

/// A run of `model` (the vehicle `car`) over `road` at `speed`, from the first sample with
/// every wheel past `still` m of road on: the energy never rises (beyond the integrator's
/// 1e-8 of it), its rate is minus the dampers' power at every sample, and what it loses is what
/// they dissipated (Simpson's rule over the samples). Returns whether a stop was engaged.
fn energy_only_goes_into_the_dampers<M: LinearModel>(
    model: &M,
    car: &Car,
    road: &dyn Road,
    speed: f64,
    still: f64,
) -> Result<bool, TestCaseError> {
    let dt = 1e-3;
    let from = ((still + car.l[0] - car.l[car.n() - 1]) / speed / dt).ceil() * dt + dt;
    let o = SimOptions {
        speed,
        t_end: from + 1.5,
        dt,
        method: Method::Dopri5,
        rtol: 1e-10,
        atol: 1e-12,
        ..SimOptions::default()
    };
    let mut energy = Energy {
        car,
        from,
        at: Vec::new(),
        stopped: false,
    };
    simulate(model, road, &o, &mut energy).unwrap();
    let at = &energy.at;
    let e0 = at[0].1;
    prop_assume!(e0 > 1e-6, "nothing moves: E = {}", e0);
    for w in at.windows(2) {
        prop_assert!(
            w[1].1 <= w[0].1 + 1e-8 * e0,
            "energy rose from {} to {} J at t = {}",
            w[0].1,
            w[1].1,
            w[1].0
        );
    }
    for &(t, _, power, de, scale) in at {
        prop_assert!(
            (de + power).abs() <= 1e-11 * (scale + power) + 1e-12 * e0,
            "dE/dt = {} but the dampers take {} W at t = {}",
            de,
            power,
            t
        );
    }
    let m = (at.len() - 1) / 2 * 2;
    let dissipated: f64 = (0..m / 2)
        .map(|k| dt / 3.0 * (at[2 * k].2 + 4.0 * at[2 * k + 1].2 + at[2 * k + 2].2))
        .sum();
    let lost = e0 - at[m].1;
    prop_assert!(
        (dissipated - lost).abs() <= 2e-3 * lost + 1e-9 * e0,
        "lost {} J, dampers dissipated {} J",
        lost,
        dissipated
    );
    Ok(energy.stopped)
}

proptest! {
    #![proptest_config(config(24))]

    /// Over a random obstacle, once the road under every wheel is still: wheels in the air,
    /// stops engaged (their potential counted) or not, the mechanical energy only goes into the
    /// dampers.
    #[test]
    fn with_the_road_still_energy_only_goes_into_the_dampers(
        (l, p) in vehicle(2..=6),
        f in feature(),
        speed in 3.0..30.0f64,
    ) {
        let car = Car::new(&l, &p, Contact::Unilateral);
        prop_assume!(car.load.iter().all(|&p| p > 0.0), "an axle without load: {:?}", car.load);
        let model = RuntimeModel::new(l.clone(), p.clone()).unwrap();
        energy_only_goes_into_the_dampers(&model, &car, &*f.road(), speed, f.end())?;
    }
}

/// The same on the every-element 8x8 after the bump, where its wheels fly and its stops are
/// met after the road is still.
#[test]
fn after_the_bump_the_every_element_8x8_loses_energy_only_to_its_dampers() {
    let p = every_element();
    let car = Car::new(&L8, &p, Contact::Unilateral);
    let road = bump();
    let Profile::Bump { x0, len, .. } = road else {
        unreachable!()
    };
    for stopped in [
        energy_only_goes_into_the_dampers(
            &Paper8x8::with_params(&p).unwrap(),
            &car,
            &*road.road(),
            V60,
            x0 + len,
        ),
        energy_only_goes_into_the_dampers(
            &RuntimeModel::new(L8.to_vec(), p.clone()).unwrap(),
            &car,
            &*road.road(),
            V60,
            x0 + len,
        ),
    ] {
        assert!(stopped.unwrap(), "no stop engaged once the road is still");
    }
}

/// `f` with its height times `s`.
fn scaled(f: &Feature, s: f64) -> Feature {
    match *f {
        Feature::Step { h, x } => Feature::Step { h: s * h, x },
        Feature::Ramp { h, len, x } => Feature::Ramp { h: s * h, len, x },
        Feature::Bump { h, len, x } => Feature::Bump { h: s * h, len, x },
    }
}

/// A run under `contact` and what its axles met.
fn run_with_events<M: LinearModel>(
    m: &M,
    road: &dyn Road,
    speed: f64,
    t_end: f64,
    contact: Contact,
) -> (Response, AxleEvents) {
    let o = SimOptions {
        speed,
        t_end,
        dt: 2e-3,
        contact,
        ..SimOptions::default()
    };
    let mut out = (Response::new(m.axles()), AxleEvents::new(m, o.dt));
    simulate(m, road, &o, &mut out).unwrap();
    out
}

/// `got` is `Σ c_k r_k` channel by channel, to `rel` of each channel's peak.
fn is_combination(
    got: &Response,
    terms: &[(f64, &Response)],
    rel: f64,
) -> Result<(), TestCaseError> {
    for c in got.channels().skip(1) {
        let g = got.channel(c).unwrap();
        let want: Vec<f64> = (0..g.len())
            .map(|k| {
                terms
                    .iter()
                    .map(|(a, r)| a * r.channel(c).unwrap()[k])
                    .sum()
            })
            .collect();
        let peak = g.iter().chain(&want).fold(1e-300f64, |m, v| m.max(v.abs()));
        for (k, (x, y)) in g.iter().zip(&want).enumerate() {
            prop_assert!(
                (x - y).abs() <= rel * peak,
                "{} at sample {}: {} vs {} (peak {})",
                c.name(),
                k,
                x,
                y,
                peak
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(24))]

    /// Where no wheel lifts and no stop is met (a road a fifth of the smallest static tyre
    /// deflection high, stops several times further), the model is linear: the unilateral
    /// runs are the linear-contact ones to the bit, responses superpose, and with rebound
    /// damping of its own (a damper positively homogeneous, not linear) they scale with any
    /// positive factor.
    #[test]
    fn where_no_element_engages_the_response_is_linear(
        (l, p) in layout(2..=6).prop_flat_map(|l| {
            let n = l.len();
            (Just(l), params(n))
        }),
        gaps in prop::collection::vec((4.0..10.0f64, 4.0..10.0f64, 1e5..3e6f64, 1e5..2e6f64, 2e3..8e4f64), 6),
        f1 in feature(),
        f2 in feature(),
        a in -1.0..1.0f64,
        b in -1.0..1.0f64,
        alpha in 0.1..2.0f64,
        speed in 3.0..30.0f64,
    ) {
        let n = l.len();
        let car = Car::new(&l, &p, Contact::Unilateral);
        prop_assume!(car.load.iter().all(|&p| p > 0.0), "an axle without load: {:?}", car.load);
        // The highest road: a fifth of the smallest static tyre deflection.
        let high = 0.2 * (0..n).map(|i| car.load[i] / car.kw[i]).fold(f64::INFINITY, f64::min);
        let (f1, f2) = (scaled(&f1, high / 0.3), scaled(&f2, high / 0.3)); // each at most high / 2
        let g = &gaps[..n];
        let mut stops = p.clone();
        stops.nonlinear = Nonlinear {
            bump_gap: Some(g.iter().map(|g| g.0 * high).collect()),
            rebound_gap: Some(g.iter().map(|g| g.1 * high).collect()),
            bump_k: Some(g.iter().map(|g| g.2).collect()),
            rebound_k: Some(g.iter().map(|g| g.3).collect()),
            ..Nonlinear::default()
        };
        let mut rebound = stops.clone();
        rebound.nonlinear.cb_rebound = Some(g.iter().map(|g| g.4).collect());
        let end = f1.end().max(f2.end());
        let t_end = ((end + span(&l)) / speed + 1.0).min(6.0);
        let road = |c1: f64, c2: f64| Combo::new(vec![(c1, f1.road()), (c2, f2.road())]);

        let symmetric = RuntimeModel::new(l.clone(), stops).unwrap();
        let runs: Vec<(Response, AxleEvents)> = [(a, b), (1.0, 0.0), (0.0, 1.0)]
            .iter()
            .map(|&(c1, c2)| run_with_events(&symmetric, &road(c1, c2), speed, t_end, Contact::Unilateral))
            .collect();
        let asymmetric = RuntimeModel::new(l.clone(), rebound).unwrap();
        let one = run_with_events(&asymmetric, &road(1.0, 0.0), speed, t_end, Contact::Unilateral);
        let scaled_run = run_with_events(&asymmetric, &road(alpha, 0.0), speed, t_end, Contact::Unilateral);
        for (r, e) in runs.iter().chain([&one, &scaled_run]) {
            prop_assert!(!e.any(), "an element engaged: {:?}", e.axles);
            prop_assert!(r.len() > 1);
        }
        let linear = run_with_events(&asymmetric, &road(1.0, 0.0), speed, t_end, Contact::Linear).0;
        prop_assert_eq!(largest_difference(&one.0, &linear), (0.0, String::new()));
        is_combination(&runs[0].0, &[(a, &runs[1].0), (b, &runs[2].0)], 1e-9)?;
        is_combination(&scaled_run.0, &[(alpha, &one.0)], 1e-9)?;
    }
}
