//! RMS damping optimisation on random roads: the optimum against a brute-force grid of the
//! frequency-domain random response, and the Pareto front.

use halfcar_core::Paper4x4;
use halfcar_core::road::{RoadClass, RoadPsd};
use halfcar_modal::optimise::{
    Figure, OptimiseRoad, Settings, optimise, optimise_rms, pareto_front,
};
use halfcar_modal::{RandomOptions, random_response};

/// 31 values across the box, 5000 to 80 000 N·s/m.
fn box_axis() -> [f64; 31] {
    std::array::from_fn(|k| 5000.0 + 75_000.0 * k as f64 / 30.0)
}

/// 21 values `step` apart centred on `c0`.
fn local_axis(c0: f64, step: f64) -> [f64; 21] {
    std::array::from_fn(|k| c0 + step * (k as f64 - 10.0))
}

/// The least `f` over the grid of the two axes' values (`None`: a point that does not count).
fn grid_min<const N: usize>(axes: &[[f64; N]; 2], f: impl Fn([f64; 2]) -> Option<f64>) -> f64 {
    let mut best = f64::INFINITY;
    for &a in &axes[0] {
        for &b in &axes[1] {
            if let Some(v) = f([a, b]) {
                best = best.min(v);
            }
        }
    }
    best
}

fn class_c() -> Settings {
    Settings {
        road_input: OptimiseRoad::from_spec("iso8608:C,length=600".parse().unwrap()),
        speeds: vec![halfcar_core::from_kmh(60.0)],
        ..Default::default()
    }
}

/// `random_response`'s seat Wk RMS and worst travel RMS of the 4x4 with damping `cb`.
fn response(cb: [f64; 2]) -> (f64, f64) {
    let mut car = Paper4x4::paper();
    car.set_damping(cb).unwrap();
    let r = random_response(
        &car,
        &RoadPsd::class(RoadClass::C),
        &RandomOptions {
            speed: 60.0 / 3.6,
            seat: 0.0,
            points: 4000,
        },
    )
    .unwrap();
    (
        r.rms.accel_seat_wk,
        r.rms.deflection.iter().copied().fold(0.0, f64::max),
    )
}

#[test]
fn the_rms_optimum_of_the_4x4_beats_a_brute_force_grid() {
    // Comfort with the travel bounded: softer is better for a_w until the travel limit bites.
    let limit = 0.0125;
    let s = Settings {
        objective: "accel_wk_rms".parse().unwrap(),
        max_travel_rms: Some(limit),
        ..class_c()
    };
    let r = optimise_rms(&Paper4x4::paper(), &s).unwrap();
    assert!(r.feasible, "{:?}", r.constraints);
    let (aw, travel) = response([r.damping[0], r.damping[1]]);
    assert!((aw - r.value).abs() <= 1e-9 * aw, "{aw} vs {}", r.value);
    assert!(travel <= limit * (1.0 + 1e-9));
    // The best feasible point of a 31 x 31 grid over the box is no better (the grid's own
    // resolution aside: it comes within 1 % of the optimum).
    let feasible = |cb: [f64; 2]| {
        let (a, t) = response(cb);
        (t <= limit).then_some(a)
    };
    let grid_best = grid_min(&[box_axis(), box_axis()], feasible);
    assert!(
        r.value <= grid_best * (1.0 + 1e-9),
        "{} > grid {grid_best}",
        r.value
    );
    // And no feasible point of a fine 21 x 21 grid around it (±1500 N·s/m, 150 N·s/m apart)
    // beats it by more than the tolerance of the stop.
    let fine = |c0: f64| local_axis(c0, 150.0).map(|c| c.clamp(5000.0, 80_000.0));
    let fine_best = grid_min(&[fine(r.damping[0]), fine(r.damping[1])], feasible);
    assert!(
        r.value <= fine_best * (1.0 + 1e-5),
        "{} > fine grid {fine_best}",
        r.value
    );
    // The constraint is active: the optimum sits on the travel limit.
    assert!(travel >= limit * 0.999, "{travel}");
}

#[test]
fn peaks_and_rms_values_keep_to_their_roads() {
    let car = Paper4x4::paper();
    // A peak objective on a random road and an RMS one on the paper's step are refused, naming
    // the objective; the peak optimiser refuses RMS objectives.
    for s in [
        Settings {
            objective: "bounce".parse().unwrap(),
            ..class_c()
        },
        Settings {
            objective: "bounce_rms".parse().unwrap(),
            ..Default::default()
        },
    ] {
        let e = optimise_rms(&car, &s).unwrap_err().to_string();
        assert!(e.starts_with("objective = "), "{e}");
    }
    let e = optimise(
        &car,
        &Settings {
            objective: "accel_rms".parse().unwrap(),
            ..class_c()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("optimise_rms"), "{e}");
}

#[test]
fn the_front_of_the_4x4_is_non_dominated_and_ends_at_the_single_optima() {
    let car = Paper4x4::paper();
    let s = class_c();
    let f = pareto_front(&car, &s, [Figure::AccelWkRms, Figure::TyreLoadRms], 7).unwrap();
    assert!(f.front.len() >= 5, "{} points", f.front.len());
    for w in f.front.windows(2) {
        assert!(w[0].values[0] < w[1].values[0] && w[0].values[1] > w[1].values[1]);
    }
    let alone = |o: &str| {
        optimise_rms(
            &car,
            &Settings {
                objective: o.parse().unwrap(),
                ..class_c()
            },
        )
        .unwrap()
        .value
    };
    let (a, b) = (alone("accel_wk_rms"), alone("tyre_load_rms"));
    let (first, last) = (&f.front[0], &f.front[f.front.len() - 1]);
    assert!(
        (first.values[0] - a).abs() <= 1e-4 * a,
        "{} vs {a}",
        first.values[0]
    );
    assert!(
        (last.values[1] - b).abs() <= 2e-3 * b,
        "{} vs {b}",
        last.values[1]
    );
    // Every point verified on the road's record, both objectives at the speed; the vehicle's
    // own damping is not a front point and carries no check.
    for p in &f.front {
        let v = p.verified.as_ref().expect("every front point is verified");
        assert!(v.agrees, "{v:?}");
        assert!((v.frequency_domain - p.values[0]).abs() <= 1e-9 * p.values[0]);
        let names: Vec<&str> = v.terms.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(names, ["accel_wk_rms", "tyre_load_rms"]);
        assert!((v.terms[1].frequency_domain - p.values[1]).abs() <= 1e-9 * p.values[1]);
        assert!(v.terms[1].spread > 0.0);
    }
    assert!(f.vehicle.verified.is_none());
    // The vehicle's own damping is not better than the front in both.
    let v = &f.vehicle;
    assert!(
        !f.front
            .iter()
            .any(|p| p.values[0] > v.values[0] && p.values[1] > v.values[1])
    );
}

/// The mean over `speeds` (km/h) of `a_w + 1e-4 · (largest wheel tyre-force RMS)` of the 4x4
/// with damping `cb`, from `random_response` alone.
fn mean_comfort_and_tyre(cb: [f64; 2], speeds: &[f64]) -> f64 {
    let mut car = Paper4x4::paper();
    car.set_damping(cb).unwrap();
    let at = |v: f64| {
        let opts = RandomOptions {
            speed: v / 3.6,
            seat: 0.0,
            points: 4000,
        };
        let r = random_response(&car, &RoadPsd::class(RoadClass::C), &opts).unwrap();
        r.rms.accel_seat_wk + 1e-4 * r.rms.tyre_force.iter().copied().fold(0.0, f64::max)
    };
    speeds.iter().map(|&v| at(v)).sum::<f64>() / speeds.len() as f64
}

#[test]
fn the_mean_over_speeds_beats_a_brute_force_grid_where_the_largest_wheel_switches() {
    // At this weighting the largest wheel's tyre load switches between front and rear at the
    // optimum: linearising only the current largest wheel per speed stalled 1.7e-6 above it
    // (trust radius collapsing), which the local grid below finds.
    let speeds = [40.0, 90.0];
    let s = Settings {
        objective: "accel_wk_rms=1,tyre_load_rms=1e-4".parse().unwrap(),
        over: halfcar_modal::optimise::AcrossSpeeds::Mean,
        speeds: speeds.map(halfcar_core::from_kmh).to_vec(),
        ..class_c()
    };
    let r = optimise_rms(&Paper4x4::paper(), &s).unwrap();
    let at = |cb: [f64; 2]| mean_comfort_and_tyre(cb, &speeds);
    let value = at([r.damping[0], r.damping[1]]);
    assert!(
        (value - r.value).abs() <= 1e-9 * value,
        "{value} vs {}",
        r.value
    );
    let grid_best = grid_min(&[box_axis(), box_axis()], |cb| Some(at(cb)));
    assert!(
        r.value <= grid_best * (1.0 + 1e-9),
        "{} > grid {grid_best}",
        r.value
    );
    // A local grid (±15 N·s/m, 1.5 apart) finds nothing better beyond the stop's tolerance.
    let local = |c0: f64| local_axis(c0, 1.5);
    let local_best = grid_min(&[local(r.damping[0]), local(r.damping[1])], |cb| {
        Some(at(cb))
    });
    assert!(
        r.value <= local_best * (1.0 + 2e-7),
        "{} > local grid {local_best}",
        r.value
    );
}
