//! The other integrators on the cases of `rk4`: a 2 s run (output every 1e-4 s; the front wheel
//! meets the paper's step at t = 1 s) of the generated model with `exact` (matrix exponential), `dopri5`
//! (adaptive, rtol 1e-9) and `rk4` beside them, N = 2 .. 32.
//!
//! `cargo bench -p halfcar-bench --bench methods`

mod common;

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use halfcar_core::{Method, SimOptions, simulate};

fn methods(c: &mut Criterion) {
    let road = common::road();
    for method in [Method::Exact, Method::Dopri5, Method::Rk4] {
        let mut g = c.benchmark_group(format!("{}_2s", method.name()));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(200))
            .measurement_time(Duration::from_secs(3));
        let opts = SimOptions {
            speed: common::SPEED,
            t_end: 2.0,
            dt: 1e-4,
            method,
            ..SimOptions::default()
        };
        for_each_layout!(model, N, S => {
            let _ = S;
            g.bench_function(BenchmarkId::new("generated", N), |b| {
                b.iter_custom(|n| common::cpu(n, || {
                    let mut o = common::Null::default();
                    simulate(&model, &road, &opts, &mut o).unwrap();
                    o.0
                }))
            });
        });
        g.finish();
    }
}

criterion_group!(benches, methods);
criterion_main!(benches);
