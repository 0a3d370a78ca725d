//! The static-equilibrium start: hull and wheels at rest on the road under the wheels at t = 0
//! (`K q = B z_r(0)`), for every road and method, and the physics it must keep.

use halfcar_core::batch::{Scenario, simulate_lanes};
use halfcar_core::integrate::{Initial, equilibrium, road_at_start};
use halfcar_core::road::{HalfSineBump, Road, Sampled, Step};
use halfcar_core::{
    AxleParams, Channel, LinearModel, Method, Metrics, Model, Paper4x4, Paper6x6, Paper8x8, Params,
    Response, RuntimeModel, SimOptions, SystemMatrices, record,
};
use nalgebra::DVector;
use proptest::prelude::*;

const METHODS: [Method; 3] = [Method::Rk4, Method::Dopri5, Method::Exact];

/// `road` lifted by `by` metres everywhere.
#[derive(Debug)]
struct Shifted<R> {
    road: R,
    by: f64,
}

impl<R: Road> Road for Shifted<R> {
    fn name(&self) -> String {
        format!("{} + {} m", self.road.name(), self.by)
    }
    fn breakpoints(&self) -> &[f64] {
        self.road.breakpoints()
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        self.road.piece_height(piece, x) + self.by
    }
    fn is_piecewise_linear(&self) -> bool {
        self.road.is_piecewise_linear()
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        self.road.piece_is_flat(piece)
    }
}

fn level(h: f64) -> Sampled {
    Sampled::new(vec![-100.0, 1e4], vec![h, h]).unwrap()
}

fn opts(method: Method, t_end: f64) -> SimOptions {
    SimOptions {
        speed: 10.0,
        t_end,
        method,
        ..SimOptions::default()
    }
}

/// Channels that are heights above the datum (shift with the road) against those that are not.
fn is_height(name: &str) -> bool {
    name == "bounce" || name.starts_with("zw") || name.starts_with("zr")
}

#[test]
fn the_equilibrium_solves_the_static_equations() {
    let layouts: [&[f64]; 3] = [&[2.38, -2.38], &[2.38, 0.0, -2.38], &[3.1, 1.2, -0.4, -2.9]];
    for l in layouts {
        let mut p = Params::paper(l.len());
        for i in 0..l.len() {
            p.kb[i] *= 1.0 + 0.3 * i as f64;
            p.kw[i] *= 1.0 - 0.1 * i as f64;
        }
        let zr: Vec<f64> = (0..l.len())
            .map(|i| 0.05 * (i as f64 * 1.7).sin() + 0.01)
            .collect();
        let q = equilibrium(l, &p, &zr);
        let m = SystemMatrices::assemble(l, &p);
        let r = &m.stiffness * DVector::from_column_slice(&q)
            - &m.road * DVector::from_column_slice(&zr);
        // Against forces of Kw · 0.05 m ~ 6e4 N.
        assert!(r.amax() < 1e-9, "{l:?}: residual {}", r.amax());
        // And against an independent LU solve of the full system.
        let lu = m
            .stiffness
            .clone()
            .lu()
            .solve(&(&m.road * DVector::from_column_slice(&zr)))
            .unwrap();
        assert!(
            (lu - DVector::from_column_slice(&q)).amax() < 1e-14,
            "{l:?}"
        );
    }
}

#[test]
fn the_paper_cases_start_at_zero_exactly_and_give_the_same_numbers() {
    // The paper's step is met at t = 1 s: the road is 0 under every wheel at t = 0, so the
    // equilibrium start is the zero start bit for bit, for every method.
    fn same<M: LinearModel>(car: &M) {
        for kmh in [10.0, 40.0, 60.0] {
            let v = kmh / 3.6;
            let step = Step::builder().height(0.1).at_time(1.0, v).unwrap();
            assert!(road_at_start(car, &step, v).iter().all(|&z| z == 0.0));
            for method in [Method::Rk4, Method::Exact] {
                let base = SimOptions {
                    speed: v,
                    t_end: 4.0,
                    method,
                    ..SimOptions::default()
                };
                assert_eq!(base.initial, Initial::Equilibrium);
                let zero = SimOptions {
                    initial: Initial::Zero,
                    ..base.clone()
                };
                let (a, b): (Response, Response) = (
                    record(car, &step, &base).unwrap(),
                    record(car, &step, &zero).unwrap(),
                );
                assert!(a == b, "{kmh} km/h {method:?}");
            }
        }
    }
    same(&Paper4x4::paper());
    same(&Paper6x6::paper());
    same(&Paper8x8::paper());
}

#[test]
fn a_passed_step_starts_at_rest_on_it() {
    // step:t=-5 at 10 m/s: 50 m behind the front wheel, so every wheel stands on top of it.
    let car = Paper8x8::paper();
    let step = Step::builder().height(0.1).at_distance(-50.0).unwrap();
    for method in METHODS {
        let r = record(&car, &step, &opts(method, 3.0)).unwrap();
        for c in [Channel::Bounce, Channel::Wheel(0), Channel::Wheel(3)] {
            let worst = r
                .channel(c)
                .unwrap()
                .iter()
                .map(|z| (z - 0.1).abs())
                .fold(0.0, f64::max);
            assert!(worst < 1e-14, "{method:?} {c}: {worst}");
        }
        let zero = record(
            &car,
            &step,
            &SimOptions {
                initial: Initial::Zero,
                ..opts(method, 3.0)
            },
        )
        .unwrap();
        let jump = zero
            .channel(Channel::TyreForce(0))
            .unwrap()
            .iter()
            .map(|f| f.abs())
            .fold(0.0, f64::max);
        assert!(
            jump > 1e5,
            "{method:?}: the zero start still jumps ({jump} N)"
        );
    }
}

#[test]
fn every_wheel_sees_its_own_delayed_height_at_the_start() {
    // Wheel i stands at x = -(l1 - li) at t = 0: of the 8x8's wheels (0, 1.59, 3.17, 4.76 m
    // behind the front one) only those less than 1 m back are on a step 1 m behind the front.
    let car = Paper8x8::paper();
    let step = Step::builder().height(0.1).at_distance(-1.0).unwrap();
    assert_eq!(road_at_start(&car, &step, 10.0), [0.1, 0.0, 0.0, 0.0]);
    let close = Step::builder().height(0.1).at_distance(-2.0).unwrap(); // 2 m back: wheels 1 and 2 (1.59 m)
    assert_eq!(road_at_start(&car, &close, 10.0), [0.1, 0.1, 0.0, 0.0]);
    // Starting there gives no motion until wheel 3 reaches the step (at 0.117 s).
    let r = record(&car, &close, &opts(Method::Exact, 0.1)).unwrap();
    let q0 = equilibrium(car.positions(), &car.params(), &[0.1, 0.1, 0.0, 0.0]);
    let row = r.row(0);
    assert_eq!(&row[1..3], &q0[..2]);
    let drift = r
        .channel(Channel::Bounce)
        .unwrap()
        .iter()
        .map(|z| (z - q0[0]).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-12, "{drift}");
}

#[test]
fn batched_lanes_start_from_each_lanes_equilibrium() {
    let car = Paper4x4::paper();
    let (a, b) = (level(0.3), level(-2.0));
    let lanes = [
        Scenario {
            model: &car,
            road: &a,
            speed: 10.0,
        },
        Scenario {
            model: &car,
            road: &b,
            speed: 20.0,
        },
    ];
    let mut out = [Metrics::default(), Metrics::default()];
    simulate_lanes(lanes, &opts(Method::Rk4, 2.0), &mut out).unwrap();
    for (m, h) in out.iter().zip([0.3, -2.0]) {
        let b = m.channel(Channel::Bounce).unwrap();
        assert!(
            (b.max - h).abs() < 1e-12 && (b.min - h).abs() < 1e-12,
            "{b:?}"
        );
        assert!(m.channel(Channel::TyreForce(0)).unwrap().max_abs() < 1e-6);
    }
}

proptest! {
    #![proptest_config(crate::properties::config(24))]

    /// At rest on a level road of any height, nothing moves, whatever the method.
    #[test]
    fn a_level_road_of_any_height_gives_no_motion(h in -1e3f64..1e3, m in 0usize..3, axles in 0usize..3) {
        let road = level(h);
        let layouts: [&[f64]; 3] = [&[2.38, -2.38], &[2.38, 0.0, -2.38], &[3.0, 0.9, -1.1, -2.6]];
        let car = RuntimeModel::paper(layouts[axles]).unwrap();
        let r = record(&car, &road, &opts(METHODS[m], 2.0)).unwrap();
        let scale = 1e-12 * h.abs().max(1.0);
        for (j, name) in r.names().iter().enumerate().skip(1) {
            let expected = if is_height(name) { h } else { 0.0 };
            let tol = if name.starts_with("ftyre") { 1.25e6 * scale } else if name.ends_with("accel") { 1e4 * scale } else { scale };
            for row in r.rows() {
                prop_assert!((row[j] - expected).abs() <= tol, "{}: {} vs {}", name, row[j], expected);
            }
        }
    }

    /// Lifting the road by a constant lifts every height channel by it and leaves pitch,
    /// deflections, tyre forces and accelerations as they were.
    #[test]
    fn a_road_lifted_by_a_constant_lifts_the_heights_only(
        c in -100.0f64..100.0, h in -0.2f64..0.2, x0 in -30.0f64..30.0, m in 0usize..3,
    ) {
        let car = Paper8x8::paper();
        let bump = HalfSineBump::builder().height(h).length(1.5).at_distance(x0).unwrap();
        let method = [Method::Rk4, Method::Dopri5, Method::Rk4][m];
        let o = opts(method, 4.0);
        let base = record(&car, &bump, &o).unwrap();
        let lifted = record(&car, &Shifted { road: HalfSineBump::builder().height(h).length(1.5).at_distance(x0).unwrap(), by: c }, &o).unwrap();
        prop_assert_eq!(base.len(), lifted.len());
        // With RK4's fixed steps, lifting the state by c costs rounding of order ulp(c) per
        // step. Dopri5 scales its error test by rtol |y|, so lifting changes its steps and the
        // two runs agree only to the error it controls. A tyre force is Kw times the difference
        // of two heights, a wheel's acceleration the difference of two forces over its mass:
        // each bound follows from the one before, so no bound is met by luck.
        let height = match method {
            Method::Dopri5 => 10.0 * (o.atol + o.rtol * (c.abs() + h.abs())),
            _ => 10.0 * 1e-12 * (1.0 + c.abs()),
        };
        let axle = AxleParams::paper();
        let force = 2.0 * axle.kw * height;
        let accel = 2.0 * force / axle.mw;
        for (j, name) in base.names().iter().enumerate().skip(1) {
            let shift = if is_height(name) { c } else { 0.0 };
            let tol = if name.starts_with("ftyre") { force } else if name.ends_with("accel") { accel } else { height };
            for (a, b) in base.rows().zip(lifted.rows()) {
                prop_assert!((b[j] - a[j] - shift).abs() <= tol, "{} at t = {}: {} vs {} + {}", name, a[0], b[j], a[j], shift);
            }
        }
    }
}
