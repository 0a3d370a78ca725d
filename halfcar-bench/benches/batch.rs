//! A sweep of the paper's 8x8 (N = 4) over 8 speeds x 8 damping sets, 64 runs of 2 s at
//! dt = 1e-4, each keeping its peak bounce and pitch: one run at a time through `simulate`, then
//! `L` runs at a time in SIMD lanes (`batch::simulate_lanes`), then lanes on both cores (rayon);
//! then the library's own `batch::sweep` and `batch::par_sweep` over the same 64 scenarios, and
//! the runtime (loop) model of the layout one at a time and through `sweep`.
//!
//! `cargo bench -p halfcar-bench --bench batch`. Single-thread cases are timed in thread CPU time
//! (throughput per core); the rayon cases in wall time (their point is the second core).

mod common;

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use halfcar_core::batch::{LaneModel, LanePeaks, Scenario, par_sweep, simulate_lanes, sweep};
use halfcar_core::road::Step;
use halfcar_core::{Channel, LinearModel, Metrics, Model, RuntimeModel, SimOptions, simulate};
use rayon::prelude::*;

/// The sweep: speeds 10 .. 80 km/h, damping 14 .. 42 kN·s/m on every axle.
fn runs() -> Vec<(common::Gen4, Step, f64)> {
    let mut runs = Vec::new();
    for s in 0..8 {
        let speed = (10.0 + 10.0 * s as f64) / 3.6;
        for d in 0..8 {
            let mut car = common::Gen4::paper();
            car.set_damping([14_000.0 + 4_000.0 * d as f64; 4]).unwrap();
            runs.push((
                car,
                Step::builder().height(0.1).at_time(1.0, speed).unwrap(),
                speed,
            ));
        }
    }
    runs
}

fn opts() -> SimOptions {
    SimOptions {
        t_end: 2.0,
        dt: 1e-4,
        ..SimOptions::default()
    }
}

/// The same sweep on the runtime model of the layout.
fn runtime_sweep(runs: &[(common::Gen4, Step, f64)]) -> Vec<(RuntimeModel, Step, f64)> {
    runs.iter()
        .map(|(car, road, speed)| {
            let mut runtime = RuntimeModel::paper(car.positions()).unwrap();
            runtime.set_params(&car.params()).unwrap();
            (runtime, road.clone(), *speed)
        })
        .collect()
}

/// The sweep as the library's `sweep` takes it.
fn as_scenarios<M>(runs: &[(M, Step, f64)]) -> Vec<Scenario<'_, M, Step>> {
    runs.iter()
        .map(|(model, road, speed)| Scenario {
            model,
            road,
            speed: *speed,
        })
        .collect()
}

fn one_at_a_time<M: LinearModel>(runs: &[(M, Step, f64)]) -> Vec<common::Peaks> {
    runs.iter()
        .map(|(car, road, speed)| {
            let mut peaks = common::Peaks::default();
            let opts = SimOptions {
                speed: *speed,
                ..opts()
            };
            simulate(car, road, &opts, &mut peaks).unwrap();
            peaks
        })
        .collect()
}

/// The first `L` runs of `chunk` as the lanes of one batch.
fn scenarios<M, const L: usize>(chunk: &[(M, Step, f64)]) -> [Scenario<'_, M, Step>; L] {
    core::array::from_fn(|j| Scenario {
        model: &chunk[j].0,
        road: &chunk[j].1,
        speed: chunk[j].2,
    })
}

/// `L` runs in lanes, their peaks kept in lanes ([`LanePeaks`]).
fn lanes<M: LaneModel, const L: usize>(chunk: &[(M, Step, f64)]) -> [common::Peaks; L] {
    let mut peaks = LanePeaks::<L>::default();
    simulate_lanes(scenarios(chunk), &opts(), &mut peaks).unwrap();
    core::array::from_fn(|j| common::Peaks {
        bounce: peaks.max_bounce.0[j],
        pitch: peaks.max_abs_pitch.0[j],
    })
}

/// `L` runs in lanes, each lane's samples handed to its own scalar observer (transposed).
fn lanes_transposed<M: LaneModel, const L: usize>(chunk: &[(M, Step, f64)]) -> [common::Peaks; L] {
    let mut peaks = [common::Peaks::default(); L];
    simulate_lanes(scenarios(chunk), &opts(), &mut peaks).unwrap();
    peaks
}

fn batched<const L: usize>(runs: &[(common::Gen4, Step, f64)]) -> Vec<common::Peaks> {
    runs.chunks_exact(L).flat_map(lanes::<_, L>).collect()
}

fn parallel<const L: usize>(runs: &[(common::Gen4, Step, f64)]) -> Vec<common::Peaks> {
    runs.par_chunks_exact(L)
        .flat_map_iter(lanes::<_, L>)
        .collect()
}

fn bench(c: &mut Criterion) {
    let runs = runs();
    let mut g = c.benchmark_group("sweep64_n4");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(4))
        .throughput(Throughput::Elements(runs.len() as u64));
    g.bench_function("one_at_a_time", |b| {
        b.iter_custom(|n| common::cpu(n, || one_at_a_time(&runs)))
    });
    g.bench_function(BenchmarkId::new("lanes", 2), |b| {
        b.iter_custom(|n| common::cpu(n, || batched::<2>(&runs)))
    });
    g.bench_function(BenchmarkId::new("lanes", 4), |b| {
        b.iter_custom(|n| common::cpu(n, || batched::<4>(&runs)))
    });
    g.bench_function(BenchmarkId::new("lanes", 8), |b| {
        b.iter_custom(|n| common::cpu(n, || batched::<8>(&runs)))
    });
    g.bench_function(BenchmarkId::new("lanes_transposed", 4), |b| {
        b.iter_custom(|n| {
            common::cpu(n, || {
                runs.chunks_exact(4)
                    .flat_map(lanes_transposed::<_, 4>)
                    .collect::<Vec<_>>()
            })
        })
    });
    g.bench_function("one_at_a_time_rayon", |b| {
        b.iter(|| {
            runs.par_iter()
                .map(|r| one_at_a_time(core::slice::from_ref(r))[0])
                .collect::<Vec<_>>()
        })
    });
    g.bench_function(BenchmarkId::new("lanes_rayon", 4), |b| {
        b.iter(|| parallel::<4>(&runs))
    });
    g.bench_function(BenchmarkId::new("lanes_rayon", 8), |b| {
        b.iter(|| parallel::<8>(&runs))
    });
    let scenarios = as_scenarios(&runs);
    g.bench_function("sweep", |b| {
        b.iter_custom(|n| common::cpu(n, || sweep(&scenarios, &opts()).unwrap()))
    });
    g.bench_function("par_sweep", |b| {
        b.iter(|| par_sweep(&scenarios, &opts()).unwrap())
    });
    let runtime = runtime_sweep(&runs);
    let runtime_scenarios = as_scenarios(&runtime);
    g.bench_function("runtime_one_at_a_time", |b| {
        b.iter_custom(|n| common::cpu(n, || one_at_a_time(&runtime)))
    });
    g.bench_function("runtime_sweep", |b| {
        b.iter_custom(|n| common::cpu(n, || sweep(&runtime_scenarios, &opts()).unwrap()))
    });
    g.finish();
    // The library's sweep is the hand-made batches of four.
    let swept = sweep(&scenarios, &opts()).unwrap();
    for (a, b) in swept.iter().zip(&batched::<4>(&runs)) {
        assert!(a.max_bounce == b.bounce && a.max_abs_pitch == b.pitch);
    }
    // The lanes give the peaks of one-at-a-time runs as `Metrics` refines them between samples
    // (`common::Peaks` keeps the samples' only, up to max|y''| dt^2 / 8 ~ 1e-8 lower); each
    // batch of four shares one speed, so its lanes share their breakpoints.
    for (p, (car, road, speed)) in swept.iter().zip(&runs) {
        let mut m = Metrics::default();
        let opts = SimOptions {
            speed: *speed,
            ..opts()
        };
        simulate(car, road, &opts, &mut m).unwrap();
        let (bounce, pitch) = (
            m.channel(Channel::Bounce).unwrap(),
            m.channel(Channel::Pitch).unwrap(),
        );
        assert!((p.max_bounce - bounce.max).abs() < 1e-12);
        assert!((p.max_abs_pitch - pitch.max_abs()).abs() < 1e-12);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
