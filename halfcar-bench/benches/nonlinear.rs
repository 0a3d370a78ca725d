//! The cost of the nonlinear model, in one process so that the ratios are same-session: one RK4
//! step of the generated 8x8 (Table 1) under linear contact (the textbook model), under
//! unilateral contact (the default), and with every element (unilateral contact, bump and
//! rebound stops, rebound damping); and a 10 s run (dt = 1e-4) of each over the benchmarks'
//! road. The target is at most 1.25x the linear step with every element on.
//!
//! `cargo bench -p halfcar-bench --bench nonlinear`; times are thread CPU time (see
//! `common::cpu_now`).

mod common;

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use halfcar_core::{Contact, Model, Nonlinear, Paper8x8, SimOptions, simulate};

const DT: f64 = 1e-4;

/// The Table 1 8x8 as each variant of the model.
fn variants() -> [(&'static str, Paper8x8); 3] {
    let mut linear = Paper8x8::paper();
    linear.set_contact(Contact::Linear);
    let mut p = Paper8x8::paper().params();
    p.nonlinear = Nonlinear {
        cb_rebound: Some(vec![42e3; 4]),
        bump_gap: Some(vec![0.08; 4]),
        bump_k: Some(vec![2e6; 4]),
        rebound_gap: Some(vec![0.1; 4]),
        rebound_k: Some(vec![2e6; 4]),
        tyre_radius: None,
    };
    let every = Paper8x8::with_params(&p).expect("valid elements");
    [
        ("linear", linear),
        ("unilateral", Paper8x8::paper()),
        ("every_element", every),
    ]
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("nonlinear_step");
    g.sample_size(30)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (name, model) in variants() {
        let road = [0.1; 4];
        let mut k = core::array::from_fn(|_| model.zero_state());
        let x0 = common::initial(model.zero_state());
        g.bench_function(BenchmarkId::new(name, 4), |b| {
            let f = |x: &[f64; 12], dx: &mut [f64; 12]| model.derivative(x, &road, dx);
            b.iter_custom(|n| common::chained(n, &x0, |x| common::rk4_step(&f, x, DT, &mut k)));
        });
    }
    g.finish();
}

fn run(c: &mut Criterion) {
    let mut g = c.benchmark_group("nonlinear_10s");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_secs(3));
    let road = common::road();
    for (name, model) in variants() {
        let opts = SimOptions {
            speed: common::SPEED,
            t_end: 10.0,
            dt: DT,
            contact: model.contact(),
            ..SimOptions::default()
        };
        g.bench_function(BenchmarkId::new(name, 4), |b| {
            b.iter_custom(|n| {
                common::cpu(n, || {
                    let mut o = common::Null::default();
                    simulate(&model, &road, &opts, &mut o).unwrap();
                    o.0
                })
            })
        });
    }
    g.finish();
}

criterion_group!(benches, step, run);
criterion_main!(benches);
