//! Sweeps a user can call: any number of scenarios, run four at a time in SIMD lanes (the rest,
//! and any four that do not share a layout, one lane each), keeping each run's [`Peaks`]; with
//! the `rayon` feature, [`par_sweep`] spreads the batches over the cores.

use super::peaks::{LanePeaks, Peaks};
use super::run::simulate_lanes;
use super::scenario::Scenario;
use crate::error::SimError;
use crate::integrate::SimOptions;
use crate::model::LaneModel;
use crate::road::Road;

/// Lanes per batch of a sweep: one AVX2 register of `f64` (`docs/performance.md`, batched
/// lanes: 4 lanes measured faster than 2 and as fast as 8 per core).
pub const SWEEP_LANES: usize = 4;

/// Peak bounce and |pitch| of every scenario, in order, by RK4 (`opts.method` must be
/// [`Method::Rk4`](crate::Method::Rk4); `opts.speed` is each scenario's own). Scenarios go four
/// at a time into SIMD lanes ([`simulate_lanes`]); the last `len % 4`, and any four whose
/// vehicles do not share one axle layout (runtime models), run in lanes of one, which give the
/// numbers of [`simulate`](crate::simulate) to the bit. Within a batch of four each lane's steps
/// are split at the breakpoints of all four, so where their roads' breakpoints differ (a speed
/// sweep) the peaks differ from one-at-a-time runs by the method's local error (~1e-9 m at
/// dt = 1 ms); where they coincide (a damping sweep at one speed) by rounding at most.
///
/// ```
/// use halfcar_core::batch::{Scenario, sweep};
/// use halfcar_core::{Paper4x4, SimOptions, road::Step};
/// let car = Paper4x4::paper();
/// let roads: Vec<Step> = (1..=5).map(|k| Step::builder().height(0.1).at_distance(3.0 * k as f64).unwrap()).collect();
/// let runs: Vec<_> = roads
///     .iter()
///     .enumerate()
///     .map(|(k, road)| Scenario { model: &car, road, speed: 3.0 * (k + 1) as f64 })
///     .collect();
/// let peaks = sweep(&runs, &SimOptions { t_end: 4.0, ..SimOptions::default() }).unwrap();
/// assert_eq!(peaks.len(), 5); // four in lanes, one alone
/// assert!(peaks.iter().all(|p| p.max_bounce > 0.1));
/// ```
///
/// Errors as [`simulate_lanes`] does, for the first batch that fails.
pub fn sweep<M: LaneModel, R: Road + ?Sized>(
    scenarios: &[Scenario<'_, M, R>],
    opts: &SimOptions,
) -> Result<Vec<Peaks>, SimError> {
    let mut out = Vec::with_capacity(scenarios.len());
    for chunk in scenarios.chunks(SWEEP_LANES) {
        out.extend(batch(chunk, opts)?);
    }
    Ok(out)
}

/// [`sweep`] with its batches spread over the cores (rayon's global pool): the same batches,
/// so the same numbers to the bit, in the same order.
///
/// ```
/// use halfcar_core::batch::{Scenario, par_sweep, sweep};
/// use halfcar_core::{Paper8x8, SimOptions, road::Step};
/// let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// let cars: Vec<Paper8x8> = (1..=6)
///     .map(|k| Paper8x8::with_params(&{
///         let mut p = halfcar_core::Params::paper(4);
///         p.cb = vec![7_000.0 * k as f64; 4];
///         p
///     }).unwrap())
///     .collect();
/// let runs: Vec<_> = cars.iter().map(|car| Scenario { model: car, road: &road, speed: 10.0 }).collect();
/// let opts = SimOptions { t_end: 3.0, ..SimOptions::default() };
/// assert_eq!(par_sweep(&runs, &opts).unwrap(), sweep(&runs, &opts).unwrap());
/// ```
#[cfg(feature = "rayon")]
pub fn par_sweep<M: LaneModel, R: Road + ?Sized>(
    scenarios: &[Scenario<'_, M, R>],
    opts: &SimOptions,
) -> Result<Vec<Peaks>, SimError> {
    use rayon::prelude::*;
    let batches: Vec<Vec<Peaks>> = scenarios
        .par_chunks(SWEEP_LANES)
        .map(|chunk| batch(chunk, opts))
        .collect::<Result<_, _>>()?;
    Ok(batches.into_iter().flatten().collect())
}

/// One batch of a sweep: the four lanes together when they are four of one layout, else each
/// alone.
fn batch<M: LaneModel, R: Road + ?Sized>(
    chunk: &[Scenario<'_, M, R>],
    opts: &SimOptions,
) -> Result<Vec<Peaks>, SimError> {
    if let Ok(lanes) = <[Scenario<'_, M, R>; SWEEP_LANES]>::try_from(chunk)
        && lanes
            .iter()
            .all(|s| s.model.positions() == lanes[0].model.positions())
    {
        let mut peaks = LanePeaks::<SWEEP_LANES>::default();
        simulate_lanes(lanes, opts, &mut peaks)?;
        return Ok((0..SWEEP_LANES).map(|j| peaks.lane(j)).collect());
    }
    chunk
        .iter()
        .map(|&s| {
            let mut peaks = LanePeaks::<1>::default();
            simulate_lanes([s], opts, &mut peaks)?;
            Ok(peaks.lane(0))
        })
        .collect()
}
