//! The batch against one-at-a-time runs.

use super::*;
use crate::error::SimError;
use crate::integrate::{Method, SimOptions};
use crate::road::Road;
use crate::road::{HalfSineBump, Step};
use crate::{Model, Paper4x4, Paper8x8, Response, record, simulate};

fn opts() -> SimOptions {
    SimOptions {
        t_end: 2.5,
        dt: 1e-3,
        ..SimOptions::default()
    }
}

/// Runs `lanes` batched and one by one; returns the largest difference over every channel
/// and sample.
fn worst<M: LaneModel, R: Road + ?Sized, const L: usize>(lanes: [Scenario<'_, M, R>; L]) -> f64 {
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
    let road = Step::new(0.1, 10.0).unwrap();
    let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
        let mut car = Paper8x8::paper();
        car.set_damping(&[10_000.0 * (j + 1) as f64, 20_000.0, 30_000.0, 5_000.0])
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
    let road = HalfSineBump::new(0.08, 1.5, 12.0).unwrap();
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
    let road = Step::new(0.1, 10.0).unwrap();
    let cars: [Paper8x8; 4] = core::array::from_fn(|j| {
        let mut car = Paper8x8::paper();
        car.set_damping(&[8_000.0 * (j + 1) as f64; 4]).unwrap();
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
            r.column("t").unwrap(),
            r.column("bounce").unwrap(),
            r.column("pitch").unwrap(),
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
        assert_eq!(m.get("bounce").unwrap().max, b);
        assert_eq!(m.get("pitch").unwrap().max_abs(), a);
    }
}

#[test]
fn only_rk4_is_batched() {
    let road = Step::new(0.1, 10.0).unwrap();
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
