//! Damping optimisation of the paper's 8x8: four independent dampers, worst peak bounce over
//! 10, 40 and 60 km/h, default settings (dt = 1 ms, T = 10 s, four starts). Target: under 2 s.
//!
//! ```text
//! cargo bench -p halfcar-bench --bench optimise
//! ```

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar_core::Paper8x8;
use halfcar_modal::optimise::{Settings, optimise};

fn settings() -> Settings {
    Settings {
        speeds: vec![
            halfcar_core::from_kmh(10.0),
            halfcar_core::from_kmh(40.0),
            halfcar_core::from_kmh(60.0),
        ],
        ..Default::default()
    }
}

fn eight_by_eight(c: &mut Criterion) {
    let car = Paper8x8::paper();
    let s = settings();
    // What is timed must converge: check once, outside the measurement.
    let r = optimise(&car, &s).expect("valid settings");
    assert!(
        !r.stop_reason.starts_with("iteration cap"),
        "{}",
        r.stop_reason
    );
    eprintln!(
        "8x8, 3 speeds: peak {:.6} -> {:.6} m, {} iterations (best start), {}/{} starts at the best; {}",
        r.initial_peak, r.peak, r.iterations, r.starts.reached_best, r.starts.count, r.stop_reason
    );
    let mut g = c.benchmark_group("optimise");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("8x8_four_dampers_three_speeds", |b| {
        b.iter(|| optimise(black_box(&car), black_box(&s)).expect("valid settings"))
    });
    g.finish();
}

criterion_group!(benches, eight_by_eight);
criterion_main!(benches);
