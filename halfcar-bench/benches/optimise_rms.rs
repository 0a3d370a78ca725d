//! RMS damping optimisation of the paper's 8x8 on a class C random road at 60 km/h: four
//! independent dampers, `accel_wk_rms` with `max_travel_rms`, default multistart (four starts);
//! and the 21-point comfort / road-holding front (every point verified on a record). Targets:
//! under 0.3 s and under 3 s.
//!
//! ```text
//! cargo bench -p halfcar-bench --bench optimise_rms
//! ```

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar_core::Paper8x8;
use halfcar_modal::optimise::{Figure, OptimiseRoad, Settings, optimise_rms, pareto_front};

fn settings() -> Settings {
    Settings {
        road_input: OptimiseRoad::from_spec("iso8608:C".parse().expect("a road spec")),
        objective: "accel_wk_rms".parse().expect("an objective"),
        max_travel_rms: Some(0.015),
        speeds: vec![halfcar_core::from_kmh(60.0)],
        ..Default::default()
    }
}

fn eight_by_eight(c: &mut Criterion) {
    let car = Paper8x8::paper();
    let s = settings();
    // What is timed must converge and verify: check once, outside the measurement.
    let r = optimise_rms(&car, &s).expect("valid settings");
    assert!(
        !r.stop_reason.starts_with("iteration cap"),
        "{}",
        r.stop_reason
    );
    assert!(r.verified.agrees, "{:?}", r.verified);
    eprintln!(
        "8x8, class C, 60 km/h: accel_wk_rms {:.4} -> {:.4} m/s^2 (record {:.4} ± {:.4}), {} iterations, {}/{} starts at the best",
        r.initial_value,
        r.value,
        r.verified.time_domain,
        r.verified.spread,
        r.iterations,
        r.starts.reached_best,
        r.starts.count
    );
    let mut g = c.benchmark_group("optimise_rms");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.bench_function("8x8_four_dampers_accel_wk_rms_max_travel_rms", |b| {
        b.iter(|| optimise_rms(black_box(&car), black_box(&s)).expect("valid settings"))
    });
    let front = Settings {
        max_travel_rms: None,
        ..settings()
    };
    g.bench_function("8x8_front_accel_wk_rms_tyre_load_rms_21_points", |b| {
        b.iter(|| {
            pareto_front(
                black_box(&car),
                black_box(&front),
                [Figure::AccelWkRms, Figure::TyreLoadRms],
                21,
            )
            .expect("valid settings")
        })
    });
    g.finish();
}

criterion_group!(benches, eight_by_eight);
criterion_main!(benches);
