//! The default shock-limit table of an 8x8 with every nonlinear element: the 15 half-rounds of
//! 2..30 in, grid 5..100 km/h every 5, first crossing bisected to 0.1 km/h (RK4 at 1 ms,
//! seat 1.2 m, 2.5 g at 30 Hz), on rayon's pool. The target: under 3 s on 2 cores.
//!
//! `cargo bench -p halfcar-bench --bench shock_limit`. Wall time: the search's point is the
//! second core.

use std::ops::ControlFlow;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use halfcar_core::ride::{
    CRG_HEIGHTS, SHOCK_CUTOFF_HZ, SHOCK_LIMIT_G, SHOCK_SETTLE, ShockOptions, shock_limits,
    speed_grid,
};
use halfcar_core::road::HalfRound;
use halfcar_core::{Nonlinear, Paper8x8, Params, SimOptions, from_kmh};

/// Table 1's 8x8 with rebound damping 1.5 x cb, bump and rebound stops 8 cm from static at
/// 1 MN/m, and 0.55 m tyres, on unilateral contact (the default of `SimOptions`).
fn vehicle() -> Paper8x8 {
    let mut p = Params::paper(4);
    p.nonlinear = Nonlinear {
        cb_rebound: Some(p.cb.iter().map(|c| 1.5 * c).collect()),
        bump_gap: Some(vec![0.08; 4]),
        bump_k: Some(vec![1e6; 4]),
        rebound_gap: Some(vec![0.08; 4]),
        rebound_k: Some(vec![1e6; 4]),
        tyre_radius: Some(vec![0.55; 4]),
    };
    Paper8x8::with_params(&p).unwrap()
}

fn table(c: &mut Criterion) {
    let car = vehicle();
    let options = ShockOptions {
        seat: 1.2,
        limit_g: SHOCK_LIMIT_G,
        cutoff_hz: SHOCK_CUTOFF_HZ,
        speeds: speed_grid(5.0, 100.0, 5.0)
            .into_iter()
            .map(from_kmh)
            .collect(),
        resolution: from_kmh(0.1),
        settle: SHOCK_SETTLE,
        sim: SimOptions::default(),
    };
    let road = |h: f64| HalfRound::builder().height(h).at_distance(3.0);
    let mut g = c.benchmark_group("shock_limit");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5));
    g.bench_function("8x8_nonlinear_default_table", |b| {
        b.iter(|| {
            shock_limits(&car, &CRG_HEIGHTS, road, &options, &|_| {
                ControlFlow::Continue(())
            })
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, table);
criterion_main!(benches);
