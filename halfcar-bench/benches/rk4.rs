//! One RK4 step and a full 10 s run (dt = 1e-4, 10^5 steps) for N = 2 .. 32 axles: the generated
//! model, the runtime model, the `SMatrix` state-space baseline `ẋ = A x + B u` as a user would
//! write it, and (N = 4) a hand-written straight-line right-hand side.
//!
//! `cargo bench -p halfcar-bench --bench rk4`; times are thread CPU time (see `common::cpu_now`),
//! and ratios are read within one group (one process).

mod common;

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use halfcar_core::road::Road;
use halfcar_core::{LinearModel, Model, RuntimeModel, SimOptions, simulate};
use nalgebra::{SMatrix, SVector};

const DT: f64 = 1e-4;

/// The `SMatrix` baseline: `A` and `B` of `ẋ = A x + B z_r` for the layout of `model`.
struct StateSpace<const S: usize, const N: usize> {
    a: SMatrix<f64, S, S>,
    b: SMatrix<f64, S, N>,
}

impl<const S: usize, const N: usize> StateSpace<S, N> {
    fn of<M: LinearModel>(model: &M) -> Box<Self> {
        let (a, b) = model.matrices().state_space();
        Box::new(StateSpace {
            a: SMatrix::from_column_slice(a.as_slice()),
            b: SMatrix::from_column_slice(b.as_slice()),
        })
    }

    /// A textbook RK4 step on nalgebra vectors.
    #[inline]
    fn step(&self, x: &mut SVector<f64, S>, u: &SVector<f64, N>, h: f64) {
        let f = |x: &SVector<f64, S>| self.a * x + self.b * u;
        let k1 = f(x);
        let k2 = f(&(*x + k1 * (0.5 * h)));
        let k3 = f(&(*x + k2 * (0.5 * h)));
        let k4 = f(&(*x + k3 * h));
        *x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    }

    /// 10 s over the road, the road read at each stage through `Road::height`.
    fn run(&self, positions: &[f64], road: &dyn Road, speed: f64, steps: usize) -> f64 {
        let mut x = SVector::<f64, S>::zeros();
        let mut u = SVector::<f64, N>::zeros();
        let mut peak = 0.0f64;
        let h = DT;
        let heights = |t: f64, u: &mut SVector<f64, N>| {
            for (i, ui) in u.iter_mut().enumerate() {
                *ui = road.height(speed * t - (positions[0] - positions[i]));
            }
        };
        for k in 0..steps {
            let t = k as f64 * h;
            let f = |x: &SVector<f64, S>, u: &SVector<f64, N>| self.a * x + self.b * u;
            heights(t, &mut u);
            let k1 = f(&x, &u);
            heights(t + 0.5 * h, &mut u);
            let k2 = f(&(x + k1 * (0.5 * h)), &u);
            let k3 = f(&(x + k2 * (0.5 * h)), &u);
            heights(t + h, &mut u);
            let k4 = f(&(x + k3 * h), &u);
            x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
            peak = peak.max(x[0].abs());
        }
        peak
    }
}

fn opts() -> SimOptions {
    SimOptions {
        speed: common::SPEED,
        t_end: 10.0,
        dt: DT,
        ..SimOptions::default()
    }
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4_step");
    g.sample_size(30)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for_each_layout!(model, N, S => {
        let road = [0.1; N];
        let k = core::array::from_fn(|_| model.zero_state());
        let x0 = common::initial(model.zero_state());
        g.bench_function(BenchmarkId::new("generated", N), |b| {
            let mut k = k;
            let f = |x: &[f64; S], dx: &mut [f64; S]| model.derivative(x, &road, dx);
            b.iter_custom(|n| common::chained(n, &x0, |x| common::rk4_step(&f, x, DT, &mut k)));
        });
        let runtime = RuntimeModel::paper(model.positions()).unwrap();
        g.bench_function(BenchmarkId::new("runtime", N), |b| {
            let road = road.to_vec();
            let mut k = core::array::from_fn(|_| runtime.zero_state());
            let x0 = x0.to_vec();
            let f = |x: &Vec<f64>, dx: &mut Vec<f64>| runtime.derivative(x, &road, dx);
            b.iter_custom(|n| common::chained(n, &x0, |x| common::rk4_step(&f, x, DT, &mut k)));
        });
        let ss = StateSpace::<S, N>::of(&model);
        g.bench_function(BenchmarkId::new("smatrix", N), |b| {
            let u = SVector::<f64, N>::from_element(0.1);
            let x0 = SVector::<f64, S>::from_column_slice(&x0);
            b.iter_custom(|n| common::chained(n, &x0, |x| ss.step(x, &u, DT)));
        });
        if N == 4 {
            let reference = common::Reference8x8::paper();
            g.bench_function(BenchmarkId::new("reference", N), |b| {
                let road = [0.1; 4];
                let mut k = [[0.0; 12]; 5];
                let x0: [f64; 12] = common::initial([0.0; 12]);
                let f = |x: &[f64; 12], dx: &mut [f64; 12]| reference.rhs(x, &road, dx);
                b.iter_custom(|n| common::chained(n, &x0, |x| common::rk4_step(&f, x, DT, &mut k)));
            });
        }
    });
    g.finish();
}

fn run(c: &mut Criterion) {
    let mut g = c.benchmark_group("rk4_10s");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_secs(3));
    let road = common::road();
    let opts = opts();
    for_each_layout!(model, N, S => {
        g.bench_function(BenchmarkId::new("generated", N), |b| {
            b.iter_custom(|n| common::cpu(n, || {
                let mut o = common::Null::default();
                simulate(&model, &road, &opts, &mut o).unwrap();
                o.0
            }))
        });
        let runtime = RuntimeModel::paper(model.positions()).unwrap();
        g.bench_function(BenchmarkId::new("runtime", N), |b| {
            b.iter_custom(|n| common::cpu(n, || {
                let mut o = common::Null::default();
                simulate(&runtime, &road, &opts, &mut o).unwrap();
                o.0
            }))
        });
        let ss = StateSpace::<S, N>::of(&model);
        g.bench_function(BenchmarkId::new("smatrix", N), |b| {
            b.iter_custom(|n| {
                common::cpu(n, || ss.run(model.positions(), black_box(&road), common::SPEED, opts.steps()))
            })
        });
    });
    g.finish();
}

criterion_group!(benches, step, run);
criterion_main!(benches);
