//! Modal analysis and frequency response timings.
//!
//! `cargo bench -p halfcar-bench --bench modes`: undamped and damped modes of the paper's 8x8
//! (N = 4) and of a uniform 32-axle vehicle (N = 32), and the 8x8's frequency response over the
//! default 400-point grid.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar_core::RuntimeModel;
use halfcar_modal::{FrfOptions, ModalAnalysis, damped_modes, frequency_response, undamped_modes};

fn layouts() -> [(usize, RuntimeModel); 2] {
    let n32: Vec<f64> = (0..32).map(|i| 4.0 - 8.0 * i as f64 / 31.0).collect();
    [
        (4, RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap()),
        (32, RuntimeModel::paper(&n32).unwrap()),
    ]
}

fn modes(c: &mut Criterion) {
    for (n, car) in layouts() {
        c.bench_function(&format!("undamped modes N={n}"), |b| {
            b.iter(|| undamped_modes(black_box(&car)).unwrap())
        });
        c.bench_function(&format!("damped modes N={n}"), |b| {
            b.iter(|| damped_modes(black_box(&car)).unwrap())
        });
        c.bench_function(&format!("modal analysis N={n}"), |b| {
            b.iter(|| ModalAnalysis::of(black_box(&car)).unwrap())
        });
    }
}

fn frf(c: &mut Criterion) {
    let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
    let options = FrfOptions::default();
    c.bench_function("frf N=4, 400 frequencies", |b| {
        b.iter(|| frequency_response(black_box(&car), &options).unwrap())
    });
}

criterion_group!(benches, modes, frf);
criterion_main!(benches);
