//! The batch against one-at-a-time runs.

use super::*;
use crate::error::SimError;
use crate::integrate::{Method, SimOptions};
use crate::road::Road;
use crate::road::{HalfSineBump, Step};
use crate::{
    Channel, LinearModel, Model, Paper4x4, Paper8x8, Response, RuntimeModel, record, simulate,
};

fn opts() -> SimOptions {
    SimOptions {
        t_end: 2.5,
        dt: 1e-3,
        ..SimOptions::default()
    }
}

/// Runs `lanes` batched and one by one; returns the largest difference over every channel
/// and sample.
fn worst<M: LaneModel + LinearModel, R: Road + ?Sized, const L: usize>(
    lanes: [Scenario<'_, M, R>; L],
) -> f64 {
    let mut batched: [Response; L] = core::array::from_fn(|_| Response::default());
    simulate_lanes(lanes, &opts(), &mut batched).unwrap();
    let mut worst = 0.0f64;
    for (lane, got) in lanes.iter().zip(&batched) {
        let own = SimOptions {
            speed: lane.speed,
            ..opts()
        };
        let want = record(lane.model, lane.road, &own).unwrap();
        assert_eq!(got.len(), want.len());
        for (a, b) in got.rows().zip(want.rows()) {
            for (x, y) in a.iter().zip(b) {
                worst = worst.max((x - y).abs() / y.abs().max(1e-3));
            }
        }
    }
    worst
}

#[test]
fn a_damping_sweep_at_one_speed_gives_the_one_at_a_time_numbers_exactly() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
        let mut car = Paper8x8::paper();
        car.set_damping([10_000.0 * (j + 1) as f64, 20_000.0, 30_000.0, 5_000.0])
            .unwrap();
        car
    });
    let lanes: [Scenario<'_, Paper8x8, Step>; 4] = core::array::from_fn(|j| Scenario {
        model: &cars[j],
        road: &road,
        speed: 10.0,
    });
    assert_eq!(worst(lanes), 0.0);
}

#[test]
fn a_speed_sweep_matches_one_at_a_time_runs_to_the_error_of_the_method() {
    let road = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(12.0)
        .unwrap();
    let car = Paper4x4::paper();
    let lanes: [Scenario<'_, Paper4x4, HalfSineBump>; 3] =
        [7.0, 11.0, 19.0].map(|speed| Scenario {
            model: &car,
            road: &road,
            speed,
        });
    let w = worst(lanes);
    assert!(w < 1e-7, "{w}"); // RK4 at dt = 1e-3 is itself accurate to ~1e-8 here
}

#[test]
fn lane_peaks_are_the_peaks_of_each_lanes_samples() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
        let mut car = Paper8x8::paper();
        car.set_damping([8_000.0 * (j + 1) as f64; 4]).unwrap();
        car
    });
    let lanes: [Scenario<'_, Paper8x8, Step>; 4] = core::array::from_fn(|j| Scenario {
        model: &cars[j],
        road: &road,
        speed: 10.0,
    });
    let mut peaks = LanePeaks::default();
    simulate_lanes(lanes, &opts(), &mut peaks).unwrap();
    for (j, car) in cars.iter().enumerate() {
        let r = record(
            car,
            &road,
            &SimOptions {
                speed: 10.0,
                ..opts()
            },
        )
        .unwrap();
        let (t, z, p) = (
            r.channel(Channel::Time).unwrap(),
            r.channel(Channel::Bounce).unwrap(),
            r.channel(Channel::Pitch).unwrap(),
        );
        let max_bounce = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let k = (0..p.len()).fold(0, |k, i| if p[i].abs() > p[k].abs() { i } else { k });
        // Refined between samples: at or above the sampled peaks, by less than
        // max|y''| dt² / 8 (|y''| < 10 m/s², rad/s² here), within a step of them, and the
        // very figures Metrics gives.
        let slack = 10.0 * 1e-6 / 8.0;
        let (b, a) = (peaks.max_bounce.0[j], peaks.max_abs_pitch.0[j]);
        assert!(
            b >= max_bounce && b - max_bounce < slack,
            "{b} {max_bounce}"
        );
        assert!(a >= p[k].abs() && a - p[k].abs() < slack, "{a} {}", p[k]);
        assert!((peaks.t_max_abs_pitch.0[j] - t[k]).abs() <= 1e-3);
        let mut m = crate::Metrics::default();
        simulate(
            car,
            &road,
            &SimOptions {
                speed: 10.0,
                ..opts()
            },
            &mut m,
        )
        .unwrap();
        assert_eq!(m.channel(Channel::Bounce).unwrap().max, b);
        assert_eq!(m.channel(Channel::Pitch).unwrap().max_abs(), a);
    }
}

#[test]
fn only_rk4_is_batched() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let car = Paper4x4::paper();
    let lanes = [Scenario {
        model: &car,
        road: &road,
        speed: 10.0,
    }];
    for method in [Method::Exact, Method::Dopri5] {
        let opts = SimOptions { method, ..opts() };
        let mut out = [Response::default()];
        let e = simulate_lanes(lanes, &opts, &mut out).unwrap_err();
        assert!(matches!(e, SimError::Unsupported { .. }), "{e:?}");
        // The message names the method asked for, not a number.
        assert_eq!(
            e.to_string(),
            format!(
                "method {} in batched lanes: lanes step by rk4 only: run other methods one at a time with simulate",
                method.name()
            )
        );
    }
}

/// `simulate`'s peaks of one scenario, through `Metrics`.
fn metrics_peaks<M: LinearModel, R: Road + ?Sized>(
    s: &Scenario<'_, M, R>,
    opts: &SimOptions,
) -> Peaks {
    let mut m = crate::Metrics::default();
    let own = SimOptions {
        speed: s.speed,
        ..opts.clone()
    };
    simulate(s.model, s.road, &own, &mut m).unwrap();
    let (bounce, pitch) = (
        m.channel(Channel::Bounce).unwrap(),
        m.channel(Channel::Pitch).unwrap(),
    );
    Peaks {
        max_bounce: bounce.max,
        max_abs_pitch: pitch.max_abs(),
        t_max_abs_pitch: pitch.t_max_abs(),
    }
}

/// Seven 8x8s of seven damping sets, one road, one speed.
fn damping_set(k: usize) -> [f64; 4] {
    [
        6_000.0 * (k + 1) as f64,
        20_000.0,
        30_000.0 - 2_000.0 * k as f64,
        5_000.0,
    ]
}

#[test]
fn a_sweep_of_seven_is_seven_simulate_runs_where_the_breakpoints_coincide() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let cars: Vec<Paper8x8> = (0..7)
        .map(|k| {
            let mut car = Paper8x8::paper();
            car.set_damping(damping_set(k)).unwrap();
            car
        })
        .collect();
    let runs: Vec<_> = cars
        .iter()
        .map(|model| Scenario {
            model,
            road: &road,
            speed: 10.0,
        })
        .collect();
    let got = sweep(&runs, &opts()).unwrap();
    assert_eq!(got.len(), 7);
    for (s, p) in runs.iter().zip(&got) {
        let want = metrics_peaks(s, &opts());
        assert!(
            (p.max_bounce - want.max_bounce).abs() <= 1e-12,
            "{p:?} {want:?}"
        );
        assert!(
            (p.max_abs_pitch - want.max_abs_pitch).abs() <= 1e-12,
            "{p:?} {want:?}"
        );
        assert!(
            (p.t_max_abs_pitch - want.t_max_abs_pitch).abs() <= 1e-12,
            "{p:?} {want:?}"
        );
    }
    // The damping matters: the seven runs are not one run seven times.
    assert!(got.windows(2).all(|w| w[0] != w[1]));
}

#[test]
fn a_speed_sweep_of_seven_matches_simulate_to_the_error_of_the_method() {
    let road = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(12.0)
        .unwrap();
    let car = Paper4x4::paper();
    let runs: Vec<_> = [5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0]
        .map(|speed| Scenario {
            model: &car,
            road: &road,
            speed,
        })
        .to_vec();
    let got = sweep(&runs, &opts()).unwrap();
    for (k, (s, p)) in runs.iter().zip(&got).enumerate() {
        let want = metrics_peaks(s, &opts());
        let d = (p.max_bounce - want.max_bounce)
            .abs()
            .max((p.max_abs_pitch - want.max_abs_pitch).abs());
        if k < 4 {
            assert!(d < 1e-9, "lane {k}: {d}"); // split at the other lanes' breakpoints
        } else {
            assert_eq!(*p, want, "the remainder runs alone"); // lanes of one are simulate's
        }
    }
}

#[test]
fn runtime_models_in_lanes_are_the_generated_model_in_lanes() {
    let road = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(12.0)
        .unwrap();
    let mut generated: [Paper8x8; 4] = Default::default();
    let mut runtime: [RuntimeModel; 4] =
        core::array::from_fn(|_| RuntimeModel::paper(&Paper8x8::POSITIONS).unwrap());
    for k in 0..4 {
        generated[k].set_damping(damping_set(k)).unwrap();
        runtime[k].set_damping(&damping_set(k)).unwrap();
    }
    let speeds = [7.0, 11.0, 19.0, 23.0];
    let mut a: [Response; 4] = Default::default();
    let mut b: [Response; 4] = Default::default();
    let lanes = |k: usize| (k, speeds[k]);
    simulate_lanes(
        core::array::from_fn(|k| {
            let (k, speed) = lanes(k);
            Scenario {
                model: &generated[k],
                road: &road,
                speed,
            }
        }),
        &opts(),
        &mut a,
    )
    .unwrap();
    simulate_lanes(
        core::array::from_fn(|k| {
            let (k, speed) = lanes(k);
            Scenario {
                model: &runtime[k],
                road: &road,
                speed,
            }
        }),
        &opts(),
        &mut b,
    )
    .unwrap();
    // Each channel to its own scale over the run (a tyre force is a stiffness times a small
    // difference, so its rounding is not relative to its value), as the generated and the
    // runtime model are compared one at a time (tests/it/properties.rs).
    let mut worst = 0.0f64;
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.len(), y.len());
        let mut scale = vec![0.0f64; x.names().len()];
        for r in x.rows() {
            for (m, v) in scale.iter_mut().zip(r) {
                *m = m.max(v.abs());
            }
        }
        for (r, s) in x.rows().zip(y.rows()) {
            for ((u, v), m) in r.iter().zip(s).zip(&scale) {
                worst = worst.max((u - v).abs() / m.max(1e-300));
            }
        }
    }
    // The two evaluate one set of equations; the generated one multiplies by 1/mb where the
    // runtime one divides by mb, so they agree to rounding, not to the bit.
    assert!(worst < 1e-12, "{worst}");
}

#[test]
fn runtime_lanes_sharing_their_breakpoints_give_simulates_numbers_exactly() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let cars: [RuntimeModel; 4] = core::array::from_fn(|k| {
        let mut car = RuntimeModel::paper(&[2.38, 0.4, -2.38]).unwrap();
        car.set_damping(&damping_set(k)[..3]).unwrap();
        car
    });
    let lanes: [Scenario<'_, RuntimeModel, Step>; 4] = core::array::from_fn(|k| Scenario {
        model: &cars[k],
        road: &road,
        speed: 10.0,
    });
    assert_eq!(worst(lanes), 0.0);
}

#[test]
fn lanes_of_two_layouts_are_refused_and_a_sweep_runs_them_alone() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let (four, six) = (
        RuntimeModel::paper(&[2.38, -2.38]).unwrap(),
        RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap(),
    );
    let at = |model| Scenario {
        model,
        road: &road,
        speed: 10.0,
    };
    let mut out: [Response; 2] = Default::default();
    let e = simulate_lanes([at(&four), at(&six)], &opts(), &mut out).unwrap_err();
    assert!(matches!(e, SimError::Unsupported { .. }), "{e:?}");
    assert_eq!(
        e.to_string(),
        "lane 2 with axles [2.38, 0.0, -2.38] in a batch whose lane 1 has axles [2.38, -2.38]: \
         the lanes of a batch share one axle layout: run other layouts in batches of their own"
    );
    let runs = [at(&four), at(&six), at(&four), at(&six), at(&four)];
    let got = sweep(&runs, &opts()).unwrap();
    for (s, p) in runs.iter().zip(&got) {
        assert_eq!(*p, metrics_peaks(s, &opts()));
    }
}

#[test]
fn a_sweep_refuses_what_lanes_do_not_run_and_takes_no_scenarios() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let car = Paper4x4::paper();
    let runs = [Scenario {
        model: &car,
        road: &road,
        speed: 10.0,
    }];
    let dopri5 = SimOptions {
        method: Method::Dopri5,
        ..opts()
    };
    assert!(matches!(
        sweep(&runs, &dopri5),
        Err(SimError::Unsupported { .. })
    ));
    let bad_speed = [Scenario {
        speed: -1.0,
        ..runs[0]
    }];
    assert!(matches!(
        sweep(&bad_speed, &opts()),
        Err(SimError::InvalidOption(crate::check::OutOfRange {
            field: "speed",
            ..
        }))
    ));
    let none: [Scenario<'_, Paper4x4, Step>; 0] = [];
    assert_eq!(sweep(&none, &opts()).unwrap(), []);
}

#[test]
#[cfg(feature = "rayon")]
fn the_parallel_sweep_gives_the_serial_numbers() {
    let road = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(12.0)
        .unwrap();
    let car = Paper8x8::paper();
    let runs: Vec<_> = (1..=11)
        .map(|k| Scenario {
            model: &car,
            road: &road,
            speed: 2.0 * k as f64,
        })
        .collect();
    assert_eq!(
        par_sweep(&runs, &opts()).unwrap(),
        sweep(&runs, &opts()).unwrap()
    );
}
