//! Beyond the paper: peak bounce and peak |pitch| of each layout against speed, over the paper's
//! step, by RK4 at the paper's step. Runs in parallel (rayon), telling a [`Progress`] each run's
//! work.

use halfcar_core::cases::{Case, PAPER_STEP_TIME};
use halfcar_core::response::turning_point;
use halfcar_core::units::report_kmh;
use halfcar_core::{LinearModel, Method, Observer, PaperLayout, Sample, SimError, simulate};
use rayon::prelude::*;
use serde::Serialize;

use super::resolution::{Resolution, exceeds_by};
use crate::error::PaperError;
use crate::progress::Progress;

/// Time the sweep runs on after the rear wheel meets the step, s. The peaks come within about a
/// second of the last wheel's step; with the hull damping ratios of Table 1 (0.35 to 0.5) what
/// is left 3 s later is under 1% of them.
pub const SETTLE_TIME: f64 = 3.0;

/// The peaks of one run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Speed, m/s (`speed_kmh`, in km/h, when serialised).
    #[serde(rename = "speed_kmh", serialize_with = "as_kmh")]
    pub speed: f64,
    /// Largest hull bounce, m.
    pub max_bounce: f64,
    /// Largest |pitch|, rad.
    pub max_abs_pitch: f64,
    /// Time of `max_abs_pitch`, s.
    pub t_max_abs_pitch: f64,
    /// Wheelbase delay `(l_1 - l_N)/v` between the front and the rear wheel meeting the step, s.
    pub wheelbase_delay: f64,
}

impl SweepPoint {
    /// The speed in km/h, as the reports name it: the km/h value the sweep was given
    /// ([`report_kmh`]).
    pub fn speed_kmh(&self) -> f64 {
        report_kmh(self.speed)
    }
}

fn as_kmh<S: serde::Serializer>(speed: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(report_kmh(*speed))
}

/// One layout across the speeds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepSeries {
    /// Which layout (serialised as its name, `4x4`, `6x6`, `8x8`).
    pub vehicle: PaperLayout,
    /// One point per speed, in the order asked.
    pub points: Vec<SweepPoint>,
}

impl SweepSeries {
    /// The first point (lowest speed) of largest `max_abs_pitch`.
    pub fn pitch_peak(&self) -> &SweepPoint {
        let largest = self
            .points
            .iter()
            .map(|p| p.max_abs_pitch)
            .fold(f64::NEG_INFINITY, f64::max);
        self.points
            .iter()
            .find(|p| p.max_abs_pitch == largest)
            .expect("a sweep has points")
    }

    /// The lowest and highest speed (km/h) at which `max_abs_pitch` is the largest to within
    /// the integration error `resolution` (and a [`TIE`]): where the peak is flat, both ends of
    /// the flat.
    pub fn pitch_plateau_kmh(&self, resolution: &Resolution) -> (f64, f64) {
        let largest = self.pitch_peak().max_abs_pitch;
        let on: Vec<f64> = self
            .points
            .iter()
            .filter(|p| !resolution.pitch_exceeds(largest, p.max_abs_pitch))
            .map(SweepPoint::speed_kmh)
            .collect();
        (on[0], on[on.len() - 1])
    }

    /// Where the largest peak |pitch| is, in km/h: `40`, or `1-40` where it is flat (see
    /// [`SweepSeries::pitch_plateau_kmh`]).
    pub fn plateau_label(&self, resolution: &Resolution) -> String {
        let (lo, hi) = self.pitch_plateau_kmh(resolution);
        if lo == hi {
            format!("{hi}")
        } else {
            format!("{lo}-{hi}")
        }
    }

    /// The point at `speed` m/s, if it was run: the first point within a relative 1e-9 of it
    /// (sweep speeds are `from + k * step`, which rounding can put a few ulps off, e.g. 60 km/h
    /// with a 0.1 km/h step). `None` when the sweep steps past it (60 km/h with a 7 km/h step).
    pub fn at(&self, speed: f64) -> Option<&SweepPoint> {
        let tol = 1e-9 * speed.abs().max(1.0);
        self.points.iter().find(|p| (p.speed - speed).abs() <= tol)
    }
}

/// Relative difference below which two peaks count as equal however exact the runs: RK4 runs
/// that agree up to the moment of a peak give it to rounding (about 1e-15), so anything under
/// 1e-9 is a tie. Peaks of runs with an integration error are compared through
/// [`Resolution`], which widens the tie to that error.
pub const TIE: f64 = 1e-9;

/// Whether `a` is larger than `b` by more than a [`TIE`] (exact runs: see [`Resolution`]).
///
/// ```
/// use halfcar_paper::sweep::exceeds;
/// assert!(exceeds(1.0 + 1e-6, 1.0));
/// assert!(!exceeds(1.0 + 1e-15, 1.0) && !exceeds(1.0, 1.0 + 1e-15));
/// ```
pub fn exceeds(a: f64, b: f64) -> bool {
    exceeds_by(a, b, 0.0)
}

/// The speeds of the sweep: `from`, `from + step`, ... up to `to` (km/h), each computed, not
/// accumulated, and `to` itself when the last whole step falls short of it
/// ([`halfcar_core::grid::inclusive`]).
///
/// ```
/// assert_eq!(halfcar_paper::sweep::speeds(1.0, 120.0, 1.0).len(), 120);
/// assert_eq!(halfcar_paper::sweep::speeds(30.0, 100.0, 30.0), [30.0, 60.0, 90.0, 100.0]);
/// ```
pub fn speeds(from: f64, to: f64, step: f64) -> Vec<f64> {
    halfcar_core::grid::inclusive(from, to, step)
}

/// How many speeds [`speeds`] gives (as a float, so a huge count can be refused before it is
/// made).
///
/// ```
/// use halfcar_paper::sweep::count;
/// assert_eq!(count(1.0, 120.0, 1.0), 120.0);
/// assert_eq!(count(0.1, 0.3, 0.1), 3.0);
/// assert_eq!(count(30.0, 100.0, 30.0), 4.0);
/// ```
pub fn count(from: f64, to: f64, step: f64) -> f64 {
    halfcar_core::grid::count(from, to, step)
}

/// The RK4 steps of one sweep run (the `t_end` of [`peaks`] over `dt`): the unit of the sweep's
/// progress bar. A run at 1 km/h lasts 18 s of simulated time and one at 120 km/h 4.1 s, and the
/// slow runs come first, so a bar counting runs would first estimate several times the time the
/// sweep takes.
pub fn work(layout: PaperLayout, speed: f64, dt: f64) -> u64 {
    let l = layout.positions();
    let delay = (l[0] - l[l.len() - 1]) / speed;
    ((PAPER_STEP_TIME + delay + SETTLE_TIME) / dt).ceil() as u64
}

/// Runs every layout of the paper at every speed of `speeds` (m/s) by RK4 at `dt` s, from
/// t = 0 to [`SETTLE_TIME`] after the rear wheel meets the step. `progress` is told each run's
/// [`work`]; once it says stop, the remaining runs are skipped ([`PaperError::Stopped`]).
pub fn run_sweep(
    speeds: &[f64],
    dt: f64,
    progress: &dyn Progress,
) -> Result<[SweepSeries; 3], PaperError> {
    let jobs: Vec<(PaperLayout, f64)> = PaperLayout::ALL
        .iter()
        .flat_map(|&v| speeds.iter().map(move |&s| (v, s)))
        .collect();
    let points: Vec<SweepPoint> = jobs
        .par_iter()
        .map(|&(vehicle, speed)| {
            if progress.stopped() {
                return Err(PaperError::Stopped);
            }
            let point = peaks(vehicle, speed, dt)?;
            progress.advance(work(vehicle, speed, dt));
            Ok(point)
        })
        .collect::<Result<_, PaperError>>()?;
    // The jobs are layout by layout, so each layout's points are one run of `speeds.len()`.
    let n = speeds.len();
    Ok(PaperLayout::ALL.map(|vehicle| SweepSeries {
        vehicle,
        points: points[vehicle.index() * n..][..n].to_vec(),
    }))
}

/// The peaks of the Table 1 layout `layout` at `speed` m/s over the paper's step, by RK4 at
/// `dt` s, from t = 0 to [`SETTLE_TIME`] after the rear wheel meets the step.
pub fn peaks(layout: PaperLayout, speed: f64, dt: f64) -> Result<SweepPoint, SimError> {
    // Through the `Vehicle` enum: one copy of this code for the three layouts, the same bits.
    let model = layout.vehicle();
    peaks_of(&model, Case { layout, speed }, dt)
}

fn peaks_of<M: LinearModel>(model: &M, case: Case, dt: f64) -> Result<SweepPoint, SimError> {
    let l = model.positions();
    let delay = (l[0] - l[l.len() - 1]) / case.speed;
    let mut opts = case.options(Method::Rk4, dt);
    opts.t_end = PAPER_STEP_TIME + delay + SETTLE_TIME;
    let mut peaks = Peaks::default();
    simulate(model, &case.road(), &opts, &mut peaks)?;
    Ok(SweepPoint {
        speed: case.speed,
        max_bounce: peaks.max_bounce,
        max_abs_pitch: peaks.max_abs_pitch,
        t_max_abs_pitch: peaks.t_max_abs_pitch,
        wheelbase_delay: delay,
    })
}

/// Keeps only what the sweep needs: peak bounce and peak |pitch| (cheaper than
/// [`halfcar_core::Metrics`], which follows every channel).
/// Peaks between samples are refined as `Metrics` refines them
/// ([`halfcar_core::response::turning_point`]), so the sweep and the cases agree.
#[derive(Debug)]
struct Peaks {
    max_bounce: f64,
    max_abs_pitch: f64,
    t_max_abs_pitch: f64,
    /// The previous sample: t, bounce, pitch and their rates.
    prev: Option<[f64; 5]>,
}

impl Default for Peaks {
    fn default() -> Self {
        Peaks {
            max_bounce: f64::NEG_INFINITY,
            max_abs_pitch: 0.0,
            t_max_abs_pitch: 0.0,
            prev: None,
        }
    }
}

impl Observer for Peaks {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        let now = [s.t, s.bounce(), s.pitch(), s.rate[0], s.rate[1]];
        if let Some([t0, b0, p0, vb0, vp0]) = self.prev {
            let h = s.t - t0;
            if let Some((_, y)) = turning_point(b0, now[1], vb0, now[3], h) {
                self.max_bounce = self.max_bounce.max(y);
            }
            if let Some((dt, y)) = turning_point(p0, now[2], vp0, now[4], h)
                && y.abs() > self.max_abs_pitch
            {
                self.max_abs_pitch = y.abs();
                self.t_max_abs_pitch = t0 + dt;
            }
        }
        self.prev = Some(now);
        self.max_bounce = self.max_bounce.max(s.bounce());
        let p = s.pitch().abs();
        if p > self.max_abs_pitch {
            self.max_abs_pitch = p;
            self.t_max_abs_pitch = s.t;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::from_kmh;

    fn series(speeds: Vec<f64>) -> SweepSeries {
        SweepSeries {
            vehicle: PaperLayout::FourByFour,
            points: speeds
                .into_iter()
                .map(|speed_kmh| SweepPoint {
                    speed: from_kmh(speed_kmh),
                    max_bounce: 0.0,
                    max_abs_pitch: 0.0,
                    t_max_abs_pitch: 0.0,
                    wheelbase_delay: 0.0,
                })
                .collect(),
        }
    }

    /// A sweep point holds m/s and is written in the km/h it was asked at, without the
    /// rounding of `from + k * step` (0.1 + 2 · 0.1 = 0.30000000000000004).
    #[test]
    fn points_are_written_in_the_kmh_they_were_asked_at() {
        let s = series(speeds(0.1, 20.0, 0.1));
        assert_eq!(speeds(0.1, 20.0, 0.1)[2], 0.30000000000000004);
        assert_eq!(s.points[2].speed, from_kmh(0.30000000000000004));
        assert_eq!(s.points[2].speed_kmh(), 0.3);
        let json = serde_json::to_value(s.points[2]).unwrap();
        assert_eq!(json["speed_kmh"], 0.3);
    }

    #[test]
    fn speeds_off_by_rounding_are_found() {
        let s = series(speeds(0.1, 120.0, 0.1));
        assert!(s.at(from_kmh(60.0)).is_some() && s.at(from_kmh(120.0)).is_some());
        assert!(series(speeds(7.0, 120.0, 7.0)).at(from_kmh(60.0)).is_none());
    }
}
