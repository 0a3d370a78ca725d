//! The shock-limited speed per obstacle height (NRMM's VEHDYN curve): the lowest speed at which
//! the driver's filtered vertical acceleration ([`ShockMeter`]) peaks at a limit (2.5 g in
//! NRMM), over an obstacle of each height, by a time-domain run per speed.
//!
//! Per height the grid speeds run in batches (in parallel with the `rayon` feature) until one
//! reaches the limit; the crossing is then bisected between it and the grid speed before
//! ([`first_crossing`]). Heights run in parallel too. Every run is independent: batched SIMD
//! lanes are not used, as they offer RK4 only and split each lane's steps at the other lanes'
//! breakpoints, which a speed sweep over one obstacle has at different times.

use core::fmt;
use core::ops::ControlFlow;

use thiserror::Error;

use super::FilterError;
use super::crossing::{Bound, bisections, first_crossing};
use super::shock::{ShockMeter, ShockPeak};
use crate::check::{FieldNames, OutOfRange, Refusal, positive};
use crate::error::{Num, SimError};
use crate::integrate::SimOptions;
use crate::model::LinearModel;
use crate::road::{Road, RoadError};

/// NRMM's shock limit: 2.5 g at the driver.
pub const SHOCK_LIMIT_G: f64 = 2.5;

/// NRMM's low-pass cut-off, Hz.
pub const SHOCK_CUTOFF_HZ: f64 = 30.0;

/// Time each run goes on after the rear wheel has left the obstacle, s: the hull's bounce and
/// pitch periods are around 1 s, the wheel hop a tenth of that, so the filtered acceleration's
/// peak, which comes at a wheel's impact or landing, is over well before.
pub const SHOCK_SETTLE: f64 = 2.0;

/// The obstacle heights of Project Chrono's `halfround_{2..30}in.crg` (2, 4, .. 30 in), m.
pub const CRG_HEIGHTS: [f64; 15] = {
    let mut h = [0.0; 15];
    let mut k = 0;
    while k < 15 {
        h[k] = (2 * (k + 1)) as f64 * 0.0254;
        k += 1;
    }
    h
};

/// Why a shock-limit search could not run.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum ShockError {
    /// An option outside its range (`heights`, `speeds`, `limit_g`, `resolution`, `settle`).
    #[error(transparent)]
    InvalidOption(#[from] OutOfRange),
    /// The low-pass cannot be designed for the run's step.
    #[error(transparent)]
    Filter(#[from] FilterError),
    /// An obstacle that cannot be built.
    #[error(transparent)]
    Road(#[from] RoadError),
    /// A run failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The caller's progress callback asked to stop.
    #[error("stopped")]
    Stopped,
}

impl Refusal for ShockError {
    fn describe(&self, f: &mut fmt::Formatter<'_>, names: &dyn FieldNames) -> fmt::Result {
        match self {
            ShockError::InvalidOption(r) => r.describe(f, names),
            ShockError::Filter(e) => e.describe(f, names),
            ShockError::Sim(e) => e.describe(f, names),
            other => fmt::Display::fmt(other, f),
        }
    }
}

/// What the search runs and what counts as reaching the limit.
#[derive(Clone, Debug, PartialEq)]
pub struct ShockOptions {
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// Limit of the peak filtered seat acceleration, g (> 0).
    pub limit_g: f64,
    /// Cut-off of the low-pass, Hz (below the Nyquist frequency of `sim.dt`).
    pub cutoff_hz: f64,
    /// Grid speeds, m/s, increasing ([`speed_grid`](super::speed_grid) makes one).
    pub speeds: Vec<f64>,
    /// Width to which the bisection narrows the crossing, m/s.
    pub resolution: f64,
    /// Time after the rear wheel leaves the obstacle, s.
    pub settle: f64,
    /// The runs' settings (method, output and RK4 step, tolerances, start); `speed` and `t_end`
    /// are each run's own.
    pub sim: SimOptions,
}

impl ShockOptions {
    /// The progress units of a search over `heights` obstacles: per height, every grid speed and
    /// the most bisections ([`shock_limits`] reports exactly this many in all).
    pub fn work(&self, heights: usize) -> u64 {
        let step = self
            .speeds
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(0.0, f64::max);
        (heights * (self.speeds.len() + bisections(step, self.resolution))) as u64
    }
}

/// One run's peak and which wheel's crossing produced it.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ShockRun {
    /// Speed, m/s.
    pub speed: f64,
    /// The peak.
    pub peak: ShockPeak,
    /// Time each axle (front first) meets the obstacle's start, s.
    pub met_at: Vec<f64>,
    /// The axle (0-based, front first) that met the obstacle most recently before the peak;
    /// `None` when the peak came before any (or there is none).
    pub axle: Option<usize>,
}

/// The shock-limited speed over one obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct ShockLimit {
    /// Obstacle height, m.
    pub height: f64,
    /// Shock-limited speed, m/s: the first crossing, bisected; the grid's lowest speed for
    /// [`Bound::BelowVmin`]; `None` for [`Bound::AboveVmax`].
    pub speed: Option<f64>,
    /// Where the limit was found.
    pub bound: Bound,
    /// Grid speeds run, m/s, up to and with the first crossing (the whole grid when none).
    pub speeds: Vec<f64>,
    /// Their peaks, g.
    pub peak_g: Vec<f64>,
    /// The run at `speed` (for [`Bound::AboveVmax`], the grid run of the largest peak): what
    /// the report explains.
    pub run: ShockRun,
}

/// Peak filtered seat acceleration of `model` crossing `road` at `speed` m/s.
///
/// The run lasts until [`ShockOptions::settle`] after the rear wheel passes the road's last
/// breakpoint; wheel `i` meets the first breakpoint (the obstacle's start) at
/// `(x0 + l_1 - l_i)/v`.
///
/// ```
/// use halfcar_core::ride::{ShockOptions, shock_run, speed_grid};
/// use halfcar_core::{from_kmh, Paper8x8, SimOptions, road::HalfSineBump};
/// let bump = HalfSineBump::builder().height(0.1).length(0.2).at_distance(1.0).unwrap();
/// let options = ShockOptions {
///     seat: 1.2, limit_g: 2.5, cutoff_hz: 30.0, speeds: vec![], resolution: from_kmh(0.1),
///     settle: 2.0, sim: SimOptions::default(),
/// };
/// let run = shock_run(&Paper8x8::paper(), &bump, from_kmh(30.0), &options).unwrap();
/// assert_eq!(run.met_at.len(), 4);
/// assert!(run.axle.is_some() && run.peak.peak_g > 0.0);
/// ```
pub fn shock_run<M: LinearModel, R: Road + ?Sized>(
    model: &M,
    road: &R,
    speed: f64,
    options: &ShockOptions,
) -> Result<ShockRun, ShockError> {
    let l = model.positions();
    let bp = road.breakpoints();
    let (start, end) = match (bp.first(), bp.last()) {
        (Some(&a), Some(&b)) => (a, b),
        _ => (0.0, 0.0),
    };
    let met_at: Vec<f64> = l.iter().map(|li| (start + l[0] - li) / speed).collect();
    let opts = SimOptions {
        speed,
        t_end: (end + l[0] - l[l.len() - 1]) / speed + options.settle,
        ..options.sim
    };
    let mut meter = ShockMeter::new(options.seat, options.cutoff_hz, opts.dt)?;
    crate::simulate(model, road, &opts, &mut meter)?;
    let peak = meter.peak();
    let axle = peak.t.and_then(|t| met_at.iter().rposition(|&m| m <= t));
    Ok(ShockRun {
        speed,
        peak,
        met_at,
        axle,
    })
}

/// The shock-limited speed of `model` over the obstacle `obstacle(h)` of each height of
/// `heights` (m), by [`first_crossing`] on `options.speeds`; `progress` is told the work done
/// (runs, in the units of [`ShockOptions::work`]) and may stop the search
/// ([`ShockError::Stopped`]).
///
/// ```
/// use core::ops::ControlFlow;
/// use halfcar_core::ride::{Bound, ShockOptions, shock_limits, speed_grid};
/// use halfcar_core::{from_kmh, Paper8x8, SimOptions, road::HalfSineBump};
/// let options = ShockOptions {
///     seat: 1.2, limit_g: 1.5, cutoff_hz: 30.0,
///     speeds: speed_grid(10.0, 60.0, 10.0).into_iter().map(from_kmh).collect(),
///     resolution: from_kmh(0.1), settle: 1.0, sim: SimOptions::default(),
/// };
/// let bump = |h: f64| HalfSineBump::builder().height(h).length(2.0 * h).at_distance(1.0);
/// let found = shock_limits(&Paper8x8::paper(), &[0.1, 0.2], bump, &options, &|_| ControlFlow::Continue(())).unwrap();
/// // 10 cm never reaches 1.5 g up to 60 km/h; 20 cm does between the first two grid speeds.
/// assert_eq!((found[0].bound, found[0].speed, found[0].peak_g.len()), (Bound::AboveVmax, None, 6));
/// assert_eq!((found[1].bound, found[1].speeds.len()), (Bound::Reached, 2));
/// let v = found[1].speed.unwrap();
/// assert!(from_kmh(10.0) < v && v < from_kmh(20.0) && found[1].run.peak.peak_g >= 1.5);
/// ```
pub fn shock_limits<M, R, F>(
    model: &M,
    heights: &[f64],
    obstacle: F,
    options: &ShockOptions,
    progress: &(dyn Fn(u64) -> ControlFlow<()> + Sync),
) -> Result<Vec<ShockLimit>, ShockError>
where
    M: LinearModel,
    R: Road,
    F: Fn(f64) -> Result<R, RoadError> + Sync,
{
    check(heights, options)?;
    // The filter is checked once, before any run.
    super::Butterworth::low_pass(options.cutoff_hz, options.sim.dt)?;
    let budget = options.work(1);
    each(heights, |&h| {
        let road = obstacle(h)?;
        let mut used = 0;
        let eval = |speeds: &[f64]| -> Result<Vec<ShockRun>, ShockError> {
            each(speeds, |&v| {
                let run = shock_run(model, &road, v, options)?;
                if progress(1).is_break() {
                    return Err(ShockError::Stopped);
                }
                Ok(run)
            })
        };
        let counted = |speeds: &[f64]| {
            used += speeds.len() as u64;
            eval(speeds)
        };
        let found = first_crossing(
            &options.speeds,
            options.limit_g,
            options.resolution,
            BATCH,
            counted,
            |r| r.peak.peak_g,
        )?;
        if progress(budget.saturating_sub(used)).is_break() {
            return Err(ShockError::Stopped);
        }
        let run = match found.at {
            Some(run) => run,
            None => found
                .grid
                .iter()
                .map(|(_, r)| r)
                .fold(None::<&ShockRun>, |best, r| match best {
                    Some(b) if b.peak.peak_g >= r.peak.peak_g => Some(b),
                    _ => Some(r),
                })
                .expect("a grid has a speed")
                .clone(),
        };
        Ok(ShockLimit {
            height: h,
            speed: found.speed,
            bound: found.bound,
            speeds: found.grid.iter().map(|(v, _)| *v).collect(),
            peak_g: found.grid.iter().map(|(_, r)| r.peak.peak_g).collect(),
            run,
        })
    })
}

/// Grid speeds per batch: a batch's runs go to the cores together, and at most `BATCH - 1` run
/// past the first crossing.
const BATCH: usize = 4;

/// The tallest obstacle the search takes on `positions` (m, front to rear): half the smallest
/// axle spacing, so that an obstacle (a half-round of radius h is 2h long) is never under two
/// adjacent wheels at once, and each peak is one wheel's crossing.
///
/// ```
/// assert_eq!(halfcar_core::ride::max_obstacle_height(&[2.38, 0.79, -0.79, -2.38]), 0.79);
/// ```
pub fn max_obstacle_height(positions: &[f64]) -> f64 {
    positions
        .windows(2)
        .map(|w| w[0] - w[1])
        .fold(f64::INFINITY, f64::min)
        / 2.0
}

fn check(heights: &[f64], o: &ShockOptions) -> Result<(), ShockError> {
    if heights.is_empty() {
        return Err(OutOfRange::without_value("heights", "at least one height").into());
    }
    for &h in heights {
        positive("heights", h, "m")?;
    }
    if o.speeds.is_empty() {
        return Err(OutOfRange::without_value("speeds", "at least one speed").into());
    }
    for &v in &o.speeds {
        positive("speeds", v, "m/s")?;
    }
    if let Some(w) = o.speeds.windows(2).find(|w| w[1] <= w[0]) {
        let allowed = format!("increasing speeds (after {} m/s)", Num(w[0]));
        return Err(OutOfRange::new("speeds", w[1], allowed).into());
    }
    positive("limit_g", o.limit_g, "g")?;
    positive("resolution", o.resolution, "m/s")?;
    positive("settle", o.settle, "s")?;
    crate::check::finite("seat", o.seat, "m")?;
    Ok(())
}

/// `f` over `items`, results in order, on rayon's pool with the `rayon` feature; on failure one
/// of the errors.
fn each<T: Sync, U: Send>(
    items: &[T],
    f: impl Fn(&T) -> Result<U, ShockError> + Sync + Send,
) -> Result<Vec<U>, ShockError> {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        items.iter().map(f).collect()
    }
}
