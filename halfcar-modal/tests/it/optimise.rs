//! Damping optimisation end to end: sensitivities against finite differences, the optimum against
//! a brute-force grid, constraints and infeasibility, the report's JSON contract.
//!
//! Runs are shortened where the physics allows, to keep the debug build quick: the 4x4 at 40 km/h
//! meets the step at 1 s (front) and 1.43 s (rear) and its largest bounce lobe comes at about
//! 1.8 s, after which every lobe is smaller (the lightest damping in the box, 5000 N·s/m per
//! axle, still gives the bounce mode a damping ratio of about 7 %), so T = 4 s holds every peak
//! that the 10 s of the paper would; dt = 2 ms is well inside the RK4 stability limit at
//! c_max (about 6 ms) and moves the sampled peaks by parts in 10^5. The grid and the optimiser
//! use the same dt and T, so they minimise the same function.

use halfcar_core::sensitivity::Sensitivity;
use halfcar_core::{
    Channel, LinearModel, Metrics, Model, Observer, Paper4x4, Paper8x8, RuntimeModel, Sample,
    SimOptions, from_kmh, integrate::simulate_explicit, road::Step, simulate,
};
use halfcar_modal::optimise::{Figure, Objective, Report, Settings, optimise};

/// Every sample's state and rate.
struct Keep(Vec<Vec<f64>>, Vec<Vec<f64>>);

impl Observer for Keep {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.push(s.state.to_vec());
        self.1.push(s.rate.to_vec());
    }
}

fn step_at(v: f64) -> Step {
    Step::builder().height(0.1).at_time(1.0, v).unwrap()
}

fn run<M: Model>(m: &M, opts: &SimOptions) -> Keep {
    let mut k = Keep(Vec::new(), Vec::new());
    simulate_explicit(m, &step_at(opts.speed), opts, &mut k).unwrap();
    k
}

/// The hull and suspension outputs of a sample whose state/rate are `x`/`dx`: bounce, pitch,
/// accel, deflection and tyre force of every axle (road zero: for sensitivities, whose road
/// derivative is zero, and for differences of two runs on the same road, where it cancels).
fn outputs(positions: &[f64], kw: &[f64], x: &[f64], dx: &[f64]) -> Vec<f64> {
    let n = positions.len();
    let mut y = vec![x[0], x[1], dx[n + 2]];
    for i in 0..n {
        y.push(x[0] + positions[i] * x[1] - x[2 + i]);
        y.push(-kw[i] * x[2 + i]);
    }
    y
}

/// Sensitivities of every output at every sample against central differences of the same
/// (RK4-sampled) response. The sensitivities are the exact derivatives of the discrete solution,
/// so the only error is the differences' own, O(h²) (h = 1 N·s/m on ~3e4) and rounding.
fn check_gradients<M: LinearModel>(base: M, groups: Vec<Vec<usize>>, speed_kmh: f64) {
    let opts = SimOptions {
        speed: from_kmh(speed_kmh),
        t_end: 3.0,
        ..Default::default()
    };
    let positions = base.positions().to_vec();
    let kw = base.tyre_stiffness().to_vec();
    let sens = Sensitivity::new(base.clone(), groups.clone()).unwrap();
    let nb = sens.block_len();
    let aug = run(&sens, &opts);
    let cb = base.params().cb;
    for (j, axles) in groups.iter().enumerate() {
        let h = 1.0;
        let shifted = |d: f64| {
            let mut m = base.clone();
            let mut c = cb.clone();
            for &i in axles {
                c[i] += d;
            }
            m.set_damping(&c).unwrap();
            run(&m, &opts)
        };
        let (up, down) = (shifted(h), shifted(-h));
        let rows = aug.0.len();
        let exact: Vec<Vec<f64>> = (0..rows)
            .map(|k| {
                let b = (j + 1) * nb..(j + 2) * nb;
                outputs(&positions, &kw, &aug.0[k][b.clone()], &aug.1[k][b])
            })
            .collect();
        let fd: Vec<Vec<f64>> = (0..rows)
            .map(|k| {
                let yu = outputs(&positions, &kw, &up.0[k], &up.1[k]);
                let yd = outputs(&positions, &kw, &down.0[k], &down.1[k]);
                yu.iter()
                    .zip(&yd)
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect()
            })
            .collect();
        for c in 0..exact[0].len() {
            let scale = exact.iter().map(|e| e[c].abs()).fold(0.0, f64::max);
            let worst = (0..rows)
                .map(|k| (exact[k][c] - fd[k][c]).abs())
                .fold(0.0, f64::max);
            eprintln!(
                "parameter {j}, output {c}: max |exact - fd| = {worst:.1e}, max |exact| = {scale:.1e}"
            );
            // A zero sensitivity is physics, not a bug, when the differences agree: the centre
            // axle of the symmetric 6x6 (l = 0) cannot pitch the hull.
            assert!(
                worst <= 1e-5 * scale.max(1e-9),
                "parameter {j}, output {c}: |exact - fd| = {worst:e} against {scale:e}"
            );
        }
    }
}

#[test]
fn sensitivities_match_central_differences_on_generated_and_runtime_models() {
    check_gradients(Paper4x4::paper(), vec![vec![0], vec![1]], 40.0);
    check_gradients(Paper8x8::paper(), vec![vec![0, 1], vec![2, 3]], 60.0);
    let six = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
    check_gradients(six.clone(), vec![vec![0, 2], vec![1]], 10.0);
    // And that zero is exact: no pitch at all from the centre damper.
    let opts = SimOptions {
        speed: from_kmh(10.0),
        t_end: 3.0,
        ..Default::default()
    };
    let aug = run(&Sensitivity::new(six, vec![vec![1]]).unwrap(), &opts);
    assert!(aug.0.iter().all(|x| x[10 + 1] == 0.0));
}

/// Peak |bounce| of the 4x4 with damping `cb`.
/// The peak |bounce| as `Metrics` gives it: refined between samples.
fn peak_bounce(cb: [f64; 2], opts: &SimOptions) -> f64 {
    let mut car = Paper4x4::paper();
    car.set_damping(cb).unwrap();
    let mut m = Metrics::default();
    simulate(&car, &step_at(opts.speed), opts, &mut m).unwrap();
    m.channel(Channel::Bounce).unwrap().max_abs()
}

fn short() -> Settings {
    Settings {
        t_end: 4.0,
        dt: 2e-3,
        ..Default::default()
    }
}

#[test]
fn optimum_of_the_4x4_at_40_kmh_beats_a_dense_grid_and_the_start() {
    let settings = Settings {
        speeds: vec![halfcar_core::from_kmh(40.0)],
        ..short()
    };
    let report = optimise(&Paper4x4::paper(), &settings).unwrap();
    let opts = SimOptions {
        speed: from_kmh(40.0),
        t_end: settings.t_end,
        dt: settings.dt,
        ..Default::default()
    };
    // The reported peak is the true peak at the reported damping.
    let at = peak_bounce([report.damping[0], report.damping[1]], &opts);
    assert!(
        (at - report.peak).abs() <= 1e-12 * at,
        "{at} vs {}",
        report.peak
    );
    // 41 x 41 grid over [c_min, c_max]^2: 1875 N·s/m apart.
    let n = 41;
    let c =
        |i: usize| settings.c_min + (settings.c_max - settings.c_min) * i as f64 / (n - 1) as f64;
    let mut grid = (f64::INFINITY, [0.0, 0.0]);
    for i in 0..n {
        for j in 0..n {
            let p = peak_bounce([c(i), c(j)], &opts);
            if p < grid.0 {
                grid = (p, [c(i), c(j)]);
            }
        }
    }
    eprintln!(
        "optimum {:.7} m at {:?} ({} iterations, {}/{} starts); grid {:.7} m at {:?}; start {:.7} m",
        report.peak,
        report.damping,
        report.iterations,
        report.starts.reached_best,
        report.starts.count,
        grid.0,
        grid.1,
        report.initial_peak
    );
    assert!(
        report.peak <= 1.005 * grid.0,
        "optimum {} at {:?}, grid {} at {:?}",
        report.peak,
        report.damping,
        grid.0,
        grid.1
    );
    assert!(
        report.peak <= grid.0 * (1.0 + 1e-9),
        "the optimum should not lose to the grid at all here"
    );
    assert!(report.peak <= report.initial_peak);
    assert!(report.history.windows(2).all(|w| w[1].peak <= w[0].peak));
    assert_eq!(report.initial_damping, vec![28_000.0; 2]);
    assert!(report.starts.reached_best >= 1 && report.starts.reached_best <= report.starts.count);
}

/// Peaks of the true response of the 4x4 at `damping`: (max |travel|, max |tyre force|, max |accel|).
fn true_peaks(damping: &[f64], settings: &Settings, speed_kmh: f64) -> (f64, f64, f64) {
    let mut car = Paper4x4::paper();
    Model::set_damping(&mut car, damping).unwrap();
    let opts = SimOptions {
        speed: from_kmh(speed_kmh),
        t_end: settings.t_end,
        dt: settings.dt,
        ..Default::default()
    };
    let mut m = Metrics::default();
    simulate(&car, &step_at(opts.speed), &opts, &mut m).unwrap();
    let worst = |per_axle: fn(usize) -> Channel| {
        (0..2)
            .map(|i| m.channel(per_axle(i)).unwrap().max_abs())
            .fold(0.0, f64::max)
    };
    (
        worst(Channel::Deflection),
        worst(Channel::TyreForce),
        m.channel(Channel::BounceAccel).unwrap().max_abs(),
    )
}

#[test]
fn active_constraints_hold_at_the_returned_point() {
    // Least acceleration wants soft dampers, which lets the suspension travel further: a travel
    // limit below the nominal damping's 78 mm binds.
    let settings = Settings {
        objective: Objective::single(Figure::Accel),
        max_travel: Some(0.07),
        ..short()
    };
    let r = optimise(&Paper4x4::paper(), &settings).unwrap();
    assert!(r.feasible, "{:?}", r.constraints);
    let (travel, _, accel) = true_peaks(&r.damping, &settings, 40.0);
    assert!(travel <= 0.07, "travel {travel}");
    assert!(
        travel >= 0.07 * 0.99,
        "the limit should bind: travel {travel}"
    );
    assert_eq!(r.constraints[0].name, "max-travel");
    assert!((r.constraints[0].value - travel).abs() < 1e-12);
    assert!((r.peak - accel).abs() < 1e-9 * accel);
    // Bounce against an acceleration limit: stiff dampers lower the bounce and raise the
    // acceleration.
    let settings = Settings {
        max_accel: Some(9.0),
        ..short()
    };
    let r = optimise(&Paper4x4::paper(), &settings).unwrap();
    let (_, _, accel) = true_peaks(&r.damping, &settings, 40.0);
    assert!(r.feasible && accel <= 9.0 && accel > 8.9, "accel {accel}");
    assert!(r.peak <= r.initial_peak);
}

#[test]
fn an_impossible_travel_limit_is_reported_infeasible_at_the_best_point() {
    let settings = Settings {
        max_travel: Some(0.001),
        starts: 2,
        ..short()
    };
    let r = optimise(&Paper4x4::paper(), &settings).unwrap();
    assert!(!r.feasible);
    assert_eq!(r.infeasible, vec!["max-travel".to_string()]);
    assert!(!r.constraints[0].holds);
    // The best point found is the one with the least travel: the stiffest dampers.
    let (travel, _, _) = true_peaks(&r.damping, &settings, 40.0);
    let (stiff, _, _) = true_peaks(&[80_000.0, 80_000.0], &settings, 40.0);
    assert!(
        travel <= stiff * 1.001,
        "travel {travel} vs {stiff} at c_max"
    );
}

#[test]
fn tied_groups_multiple_speeds_and_the_json_contract() {
    let settings = Settings {
        groups: Some(vec![1, 1, 2, 2]),
        speeds: vec![halfcar_core::from_kmh(10.0), halfcar_core::from_kmh(60.0)],
        starts: 2,
        max_tyre_force: Some(2e5),
        ..short()
    };
    let r: Report = optimise(&Paper8x8::paper(), &settings).unwrap();
    assert_eq!(r.damping[0], r.damping[1]);
    assert_eq!(r.damping[2], r.damping[3]);
    assert_eq!(r.groups, vec![vec![1, 2], vec![3, 4]]);
    assert!(r.peak <= r.initial_peak);
    assert_eq!(r.per_speed.len(), 2);
    let worst = r.per_speed.iter().map(|s| s.peak).fold(0.0, f64::max);
    assert_eq!(worst, r.peak);
    // The JSON is serde's: with the `serde` feature (on in `cargo test --workspace`).
    #[cfg(feature = "serde")]
    {
        let json = serde_json::to_value(&r).unwrap();
        for key in [
            "damping",
            "peak",
            "initial_peak",
            "iterations",
            "stop_reason",
            "per_speed",
            "history",
            "constraints",
        ] {
            assert!(json.get(key).is_some(), "missing {key}");
        }
        for key in ["speed_kmh", "peak"] {
            assert!(json["per_speed"][0].get(key).is_some(), "per_speed.{key}");
        }
        for key in ["iteration", "peak", "step"] {
            assert!(json["history"][0].get(key).is_some(), "history.{key}");
        }
        for key in ["name", "limit", "value", "holds"] {
            assert!(
                json["constraints"][0].get(key).is_some(),
                "constraints.{key}"
            );
        }
        assert_eq!(json["constraints"][0]["name"], "max-tyre-force");
        assert!(json["damping"].as_array().unwrap().len() == 4);
    }
}

#[test]
fn bad_settings_are_errors_naming_the_setting() {
    let car = Paper4x4::paper();
    let bad = |s: Settings| optimise(&car, &s).unwrap_err().to_string();
    assert!(
        bad(Settings {
            c_min: 9e4,
            ..short()
        })
        .starts_with("c_min = 90000: allowed range is < c_max = 80000")
    );
    assert!(
        bad(Settings {
            starts: 0,
            ..short()
        })
        .starts_with("starts = 0")
    );
    assert!(
        bad(Settings {
            dt: 0.05,
            ..short()
        })
        .contains("stability limit with the optimised dampers at c_min")
    );
    // 10 ms is stable with soft dampers, not with stiff ones.
    assert!(
        bad(Settings {
            dt: 0.01,
            ..short()
        })
        .contains("at c_max = 80000")
    );
    assert!("pitch=-1".parse::<Objective>().is_err());
}

#[test]
fn the_reference_is_the_vehicle_as_given_even_outside_the_box() {
    let settings = Settings {
        c_max: 20_000.0,
        starts: 1,
        ..short()
    };
    let r = optimise(&Paper4x4::paper(), &settings).unwrap();
    let opts = SimOptions {
        speed: from_kmh(40.0),
        t_end: settings.t_end,
        dt: settings.dt,
        ..Default::default()
    };
    assert_eq!(r.initial_damping, vec![28_000.0; 2]);
    assert_eq!(r.initial_peak, peak_bounce([28_000.0; 2], &opts));
    assert_eq!(r.per_start[0].from, vec![20_000.0; 2]);
    assert!(r.damping.iter().all(|&c| (5000.0..=20_000.0).contains(&c)));
    // The vehicle as given lies outside the box (the CLI's report says so).
    assert!(r.initial_damping.iter().all(|&c| c > r.c_max));
}
