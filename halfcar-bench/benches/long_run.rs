//! The long run a user feels, against the shape a C programmer would write (issue 19):
//! `halfcar simulate --vehicle 8x8 --speed 40 --t-end 1000 --dt 1e-4 --format summary` is
//! `simulate` of the generated 8x8 over the paper's step with [`Metrics`] watching every sample.
//! Here 100 s (10^6 steps) of it, timed in thread CPU time, beside:
//!
//! - `reference`: the hand-written 8x8 (`common::Reference8x8`) in a plain RK4 loop over the
//!   same step road, keeping the peaks and the RMS of bounce and pitch at every step (what the
//!   C program of the issue records);
//! - `driver`: `simulate` of the generated model with an observer that looks at one number, so
//!   that the cost of the integration loop and the cost of the 20 channels' metrics separate.
//!
//! `cargo bench -p halfcar-bench --bench long_run`; the ratio `metrics / reference` is one of
//! the figures `docs/performance.md` quotes (medians of one run of this bench, so both sides share the
//! machine's load). The other is the CLI's whole run against the same run in C, timed in turns
//! by `halfcar-bench/long-run.sh` (`halfcar-bench/reference/long_run.c`, which `cc -O2` makes
//! slower than this straight-line Rust `reference`).

mod common;

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar_core::{Method, Metrics, Paper8x8, SimOptions, simulate};

const DT: f64 = 1e-4;
const T_END: f64 = 100.0;

/// Positions of the 8x8, m (Table 1).
const L: [f64; 4] = [2.38, 0.79, -0.79, -2.38];

fn opts() -> SimOptions {
    SimOptions {
        speed: common::SPEED,
        t_end: T_END,
        dt: DT,
        method: Method::Rk4,
        ..SimOptions::default()
    }
}

/// The straight-line RK4 over the step (0.1 m, front wheel at 1 s), from rest: wheel `i` meets
/// it `(l_1 - l_i) / v` later. Returns the bounce and pitch figures so nothing is dropped.
fn reference_run(car: &common::Reference8x8, steps: usize) -> [f64; 6] {
    let tau = L.map(|l| 1.0 + (L[0] - l) / common::SPEED);
    let heights = |t: f64, zr: &mut [f64; 4]| {
        for (z, &t0) in zr.iter_mut().zip(&tau) {
            *z = if t >= t0 { 0.1 } else { 0.0 };
        }
    };
    let mut x = [0.0; 12];
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
        ([0.0; 12], [0.0; 12], [0.0; 12], [0.0; 12], [0.0; 12]);
    let mut zr = [0.0; 4];
    let (mut max_b, mut min_b, mut sq_b) = (f64::NEG_INFINITY, f64::INFINITY, 0.0);
    let (mut max_p, mut min_p, mut sq_p) = (f64::NEG_INFINITY, f64::INFINITY, 0.0);
    for k in 0..steps {
        let t = k as f64 * DT;
        heights(t, &mut zr);
        car.rhs(&x, &zr, &mut k1);
        for i in 0..12 {
            tmp[i] = x[i] + 0.5 * DT * k1[i];
        }
        heights(t + 0.5 * DT, &mut zr);
        car.rhs(&tmp, &zr, &mut k2);
        for i in 0..12 {
            tmp[i] = x[i] + 0.5 * DT * k2[i];
        }
        car.rhs(&tmp, &zr, &mut k3);
        for i in 0..12 {
            tmp[i] = x[i] + DT * k3[i];
        }
        heights(t + DT, &mut zr);
        car.rhs(&tmp, &zr, &mut k4);
        for i in 0..12 {
            x[i] += DT / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        let (b, p) = (x[0], x[1]);
        max_b = max_b.max(b);
        min_b = min_b.min(b);
        sq_b += b * b;
        max_p = max_p.max(p);
        min_p = min_p.min(p);
        sq_p += p * p;
    }
    let n = steps as f64;
    [
        max_b,
        min_b,
        (sq_b / n).sqrt(),
        max_p,
        min_p,
        (sq_p / n).sqrt(),
    ]
}

fn long_run(c: &mut Criterion) {
    let mut g = c.benchmark_group("long_run_8x8_100s");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(8));
    let car = Paper8x8::paper();
    let road = common::road();
    let opts = opts();
    let reference = common::Reference8x8::paper();
    g.bench_function("reference", |b| {
        b.iter_custom(|n| common::cpu(n, || reference_run(black_box(&reference), opts.steps())))
    });
    g.bench_function("driver", |b| {
        b.iter_custom(|n| {
            common::cpu(n, || {
                let mut o = common::Null::default();
                simulate(&car, black_box(&road), &opts, &mut o).unwrap();
                o.0
            })
        })
    });
    g.bench_function("metrics", |b| {
        b.iter_custom(|n| {
            common::cpu(n, || {
                let mut m = Metrics::default();
                simulate(&car, black_box(&road), &opts, &mut m).unwrap();
                m.channels[0].rms
            })
        })
    });
    g.finish();
}

criterion_group!(benches, long_run);
criterion_main!(benches);
