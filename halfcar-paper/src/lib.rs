//! de Carvalho, Caldeira, da Costa Neto & Campos, *Effects of the number of axles on vehicle
//! behavior traversing bump terrain* (CNMAC 2017), reproduced: the nine cases of Figures 1-6, a
//! speed sweep that explains the pitch result, the time scales behind it, and each of the
//! paper's claims judged against the numbers.
//!
//! One way through: [`compute()`] runs the simulations and modal analyses ([`compute`'s
//! modules](mod@crate::compute): cases, sweep, time scales, damping variants), then hands their
//! typed results to [`judge`], which decides the claims and words the findings. Nothing here
//! renders: tables, figures, Markdown and HTML are the caller's (`halfcar paper` writes them).
//! A case is named by two enums, [`PaperLayout`] and [`PaperSpeed`] ([`Case`] holds both);
//! [`CaseRuns::get`] finds its run.
//!
//! ```no_run
//! let r = halfcar_paper::compute(&halfcar_paper::Settings::default()).unwrap();
//! for c in &r.claims {
//!     println!("{} {}", if c.holds { "holds" } else { "fails" }, c.id);
//! }
//! ```

pub mod compute;
mod error;
pub mod judge;
mod progress;

use halfcar_core::{SimError, from_kmh};
use rayon::prelude::*;

pub use compute::cases::{self, CaseRun, CaseRuns};
pub use compute::damping::{self, DampingPoint};
pub use compute::resolution::{self, Resolution};
pub use compute::sweep::{self, SweepPoint, SweepSeries};
pub use compute::timescales::{self, Timescales};
pub use error::PaperError;
pub use halfcar_core::PaperLayout;
/// The paper's nine cases, as core's tests and benchmarks share them.
pub use halfcar_core::cases::{Case, PaperSpeed, paper_cases};
pub use judge::Claim;
pub use progress::{Progress, Silent};

/// How to run the reproduction. [`Settings::default`] is the paper's: RK4 at 1 ms, and a sweep
/// from 1 to 120 km/h every 1 km/h.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// RK4 step, and output step, s.
    pub dt: f64,
    /// Speeds of the sweep, m/s, ascending.
    pub sweep_speeds: Vec<f64>,
    /// Speeds far above the sweep, m/s, ascending, at which the limit v → ∞ of the pitch is
    /// checked (eq. 4: the delays vanish).
    pub limit_speeds: Vec<f64>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            dt: 1e-3,
            sweep_speeds: sweep::speeds(1.0, 120.0, 1.0)
                .into_iter()
                .map(from_kmh)
                .collect(),
            limit_speeds: [240.0, 480.0, 1200.0, 12_000.0].map(from_kmh).to_vec(),
        }
    }
}

impl Settings {
    /// Refuses a step that is not finite and positive, and a speed list that is empty, not
    /// ascending, or not finite and positive.
    ///
    /// ```
    /// let s = halfcar_paper::Settings { limit_speeds: vec![480.0, 240.0], ..Default::default() };
    /// assert_eq!(
    ///     s.validate().unwrap_err().to_string(),
    ///     "limit_speeds = [480.0, 240.0]: allowed is at least one speed, finite, > 0 m/s, ascending"
    /// );
    /// ```
    pub fn validate(&self) -> Result<(), PaperError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(PaperError::InvalidSettings {
                field: "dt",
                value: self.dt.to_string(),
                allowed: "finite and > 0 s",
            });
        }
        // Every model the reproduction runs, checked here at once: checked by each run, the
        // limit quoted was that of whichever failed first (0.034 s, 0.032 s or 0.0100 s for
        // one and the same bound, the re-damped 4x4's).
        let limit = rk4_limit();
        if self.dt > limit {
            return Err(SimError::StepAboveStabilityLimit { dt: self.dt, limit }.into());
        }
        for (field, speeds) in [
            ("sweep_speeds", &self.sweep_speeds),
            ("limit_speeds", &self.limit_speeds),
        ] {
            let ascending = speeds.windows(2).all(|w| w[0] < w[1]);
            if speeds.is_empty() || !ascending || !speeds.iter().all(|v| v.is_finite() && *v > 0.0)
            {
                return Err(PaperError::InvalidSettings {
                    field,
                    value: format!("{speeds:?}"),
                    allowed: "at least one speed, finite, > 0 m/s, ascending",
                });
            }
        }
        Ok(())
    }

    /// The work of the sweep, in the units [`Progress::advance`] counts (RK4 steps).
    pub fn sweep_work(&self) -> u64 {
        PaperLayout::ALL
            .iter()
            .flat_map(|&v| {
                self.sweep_speeds
                    .iter()
                    .map(move |s| sweep::work(v, *s, self.dt))
            })
            .sum()
    }
}

/// The largest RK4 step every model of the reproduction takes stably, s: the smallest limit of
/// the three layouts and the two re-damped ones.
///
/// ```
/// let limit = halfcar_paper::rk4_limit();
/// assert!(limit > 0.009 && limit < 0.011, "{limit}");
/// let s = halfcar_paper::Settings { dt: 0.03, ..Default::default() };
/// assert!(s.validate().unwrap_err().to_string().contains(&format!("{}", halfcar_core::error::Num::sig(limit, 5))));
/// ```
pub fn rk4_limit() -> f64 {
    use halfcar_core::{LinearModel, Paper4x4, Paper6x6, Paper8x8};
    let (car8, car4) = damping::redamped();
    [
        Paper4x4::paper().matrices(),
        Paper6x6::paper().matrices(),
        Paper8x8::paper().matrices(),
        car8.matrices(),
        car4.matrices(),
    ]
    .iter()
    .map(|m| m.rk4_stability_limit())
    .fold(f64::INFINITY, f64::min)
}

/// `simulate`'s RK4 accuracy warning ([`halfcar_core::integrate::rk4_warning`]) for each model
/// of the reproduction that `dt` steps above half its stability limit, named: the three layouts
/// and the two re-damped ones. Empty at the paper's 1 ms.
///
/// ```
/// assert!(halfcar_paper::rk4_warnings(1e-3).is_empty());
/// let w = halfcar_paper::rk4_warnings(0.0099);
/// assert_eq!(w.len(), 1, "{w:?}");
/// assert!(w[0].starts_with("the 4x4 with the 8x8's total damping: dt = 0.0099 s is 99 % of the RK4 stability limit"), "{}", w[0]);
/// ```
pub fn rk4_warnings(dt: f64) -> Vec<String> {
    use halfcar_core::integrate::rk4_warning;
    use halfcar_core::{Paper4x4, Paper6x6, Paper8x8};
    let (car8, car4) = damping::redamped();
    [
        ("the 4x4", rk4_warning(&Paper4x4::paper(), dt)),
        ("the 6x6", rk4_warning(&Paper6x6::paper(), dt)),
        ("the 8x8", rk4_warning(&Paper8x8::paper(), dt)),
        (
            "the 8x8 with the 4x4's total damping",
            rk4_warning(&car8, dt),
        ),
        (
            "the 4x4 with the 8x8's total damping",
            rk4_warning(&car4, dt),
        ),
    ]
    .into_iter()
    .filter_map(|(name, w)| w.map(|w| format!("{name}: {w} (lower --dt)")))
    .collect()
}

/// Everything the report shows.
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// The settings it was computed with.
    pub settings: Settings,
    /// The nine cases.
    pub cases: CaseRuns,
    /// Peaks against speed, one series per layout, indexed by [`PaperLayout::index`].
    pub sweep: [SweepSeries; 3],
    /// Peaks at [`Settings::limit_speeds`], one series per layout.
    pub limit: [SweepSeries; 3],
    /// Modal periods of each layout, in [`PaperLayout::ALL`] order.
    pub timescales: Vec<Timescales>,
    /// The equal-total-damping check of the paper's explanation of the bounce result.
    pub damping: Vec<DampingPoint>,
    /// The integration error of the runs, which every verdict's tolerance is.
    pub resolution: Resolution,
    /// The paper's claims, judged.
    pub claims: Vec<Claim>,
}

/// Computes the nine cases, the sweep, the time scales and the claims, silently.
pub fn compute(settings: &Settings) -> Result<Reproduction, PaperError> {
    compute_with(settings, &Silent)
}

/// [`compute()`], telling `progress` how the sweep goes and stopping when it says so.
pub fn compute_with(
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<Reproduction, PaperError> {
    settings.validate()?;
    let limit_progress = progress::UnCounted(progress);
    let ((cases, sweep), (limit, timescales)) = rayon::join(
        || {
            rayon::join(
                || cases::run_cases(settings.dt),
                || sweep::run_sweep(&settings.sweep_speeds, settings.dt, progress),
            )
        },
        || {
            rayon::join(
                || sweep::run_sweep(&settings.limit_speeds, settings.dt, &limit_progress),
                || {
                    PaperLayout::ALL
                        .par_iter()
                        .map(|&v| timescales::timescales(v, settings.dt))
                        .collect::<Result<Vec<_>, _>>()
                },
            )
        },
    );
    if progress.stopped() {
        return Err(PaperError::Stopped);
    }
    let (cases, sweep, limit, timescales) = (cases?, sweep?, limit?, timescales?);
    let damping = damping::equal_total_damping(settings.dt)?;
    let resolution = Resolution::of_cases(&cases);
    let claims = judge::judge(&cases, &sweep, &limit, &timescales, &damping, &resolution);
    Ok(Reproduction {
        settings: settings.clone(),
        cases,
        sweep,
        limit,
        timescales,
        damping,
        resolution,
        claims,
    })
}
