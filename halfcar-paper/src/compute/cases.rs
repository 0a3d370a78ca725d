//! The paper's nine cases (Figures 1-6): each Table 1 layout at 10, 40 and 60 km/h over the 0.1 m
//! step, by RK4 as in the paper and by the exact (matrix-exponential) solution beside it.
//!
//! The exact solution runs on the RK4 run's output grid and is compared with it at every sample,
//! as it comes (nothing of it is kept): its largest difference is the run's integration error,
//! which [`crate::Resolution`] turns into the tolerance of every verdict. Compared at every tenth
//! sample only, as it once was, the error was underestimated up to 38 times at dt = 9.9 ms (the
//! error peaks within a wheel-hop period of the step).

use halfcar_core::cases::{Case, PaperSpeed, paper_cases};
use halfcar_core::{
    Channel, LinearModel, Method, Metrics, Observer, PaperLayout, Response, Sample, SimError,
    simulate,
};
use rayon::prelude::*;
use serde::Serialize;

/// Peaks of one case, SI units, from the RK4 run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseMetrics {
    /// Largest hull bounce at the centre of gravity, m (up positive).
    pub max_bounce: f64,
    /// Time of `max_bounce`, s.
    pub t_max_bounce: f64,
    /// Largest pitch, rad (nose up positive).
    pub max_pitch: f64,
    /// Smallest pitch, rad (most nose-down).
    pub min_pitch: f64,
    /// Largest |pitch|, rad.
    pub max_abs_pitch: f64,
    /// Time of `max_abs_pitch`, s.
    pub t_max_abs_pitch: f64,
    /// Largest |hull vertical acceleration| at the centre of gravity, m/s².
    pub max_bounce_accel: f64,
}

impl CaseMetrics {
    fn from_metrics(m: &Metrics) -> Self {
        let get = |c: Channel| {
            m.channel(c)
                .expect("a finished run has figures for the hull's channels")
        };
        let (b, p, a) = (
            get(Channel::Bounce),
            get(Channel::Pitch),
            get(Channel::BounceAccel),
        );
        CaseMetrics {
            max_bounce: b.max,
            t_max_bounce: b.t_max,
            max_pitch: p.max,
            min_pitch: p.min,
            max_abs_pitch: p.max_abs(),
            t_max_abs_pitch: p.t_max_abs(),
            max_bounce_accel: a.max_abs(),
        }
    }
}

/// One of the nine cases, run.
#[derive(Clone, Debug)]
pub struct CaseRun {
    /// Which layout at which speed.
    pub case: Case,
    /// Axle positions, m from the centre of gravity, front first.
    pub positions: Vec<f64>,
    /// Output times, s (`k dt`, 0 to 10 s).
    pub t: Vec<f64>,
    /// RK4 hull bounce, m, at `t`.
    pub bounce: Vec<f64>,
    /// RK4 hull pitch, rad, at `t`.
    pub pitch: Vec<f64>,
    /// Peaks of the RK4 run.
    pub metrics: CaseMetrics,
    /// max of |RK4 - exact| bounce over every sample, m.
    pub rk4_exact_bounce: f64,
    /// max of |RK4 - exact| pitch over every sample, rad.
    pub rk4_exact_pitch: f64,
    /// Number of samples compared with the exact solution.
    pub exact_samples: usize,
}

impl CaseRun {
    /// Number of axles.
    pub fn axles(&self) -> usize {
        self.positions.len()
    }

    /// Times (s) at which each wheel meets the step, front first: `1 s + (l_1 - l_i)/v`.
    pub fn wheel_times(&self) -> Vec<f64> {
        let v = self.case.speed;
        let l1 = self.positions[0];
        self.positions
            .iter()
            .map(|l| halfcar_core::cases::PAPER_STEP_TIME + (l1 - l) / v)
            .collect()
    }
}

/// The nine cases, run: found by layout and speed, so a case asked for is always there.
#[derive(Clone, Debug)]
pub struct CaseRuns {
    /// In [`paper_cases`] order: layout by layout, each at every [`PaperSpeed`]. Only
    /// [`run_cases`] builds it, so `runs[layout.index() * 3 + speed.index()]` is that case.
    runs: Vec<CaseRun>,
}

impl CaseRuns {
    /// The run of `layout` at `speed`.
    pub fn get(&self, layout: PaperLayout, speed: PaperSpeed) -> &CaseRun {
        &self.runs[layout.index() * PaperSpeed::ALL.len() + speed.index()]
    }

    /// Every run, in [`paper_cases`] order.
    pub fn iter(&self) -> std::slice::Iter<'_, CaseRun> {
        self.runs.iter()
    }
}

impl<'a> IntoIterator for &'a CaseRuns {
    type Item = &'a CaseRun;
    type IntoIter = std::slice::Iter<'a, CaseRun>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// Runs the nine cases of [`paper_cases`] in parallel at step `dt` s, on the generated presets.
pub fn run_cases(dt: f64) -> Result<CaseRuns, SimError> {
    // Every result first, then the first error in case order: rayon's own collect into a
    // Result returns whichever error a thread meets first, so the message changed between runs.
    let runs: Vec<Result<CaseRun, SimError>> = paper_cases()
        .into_par_iter()
        .map(|case| run_case(case, dt))
        .collect();
    let runs = runs.into_iter().collect::<Result<Vec<_>, _>>()?;
    debug_assert!(runs.iter().zip(paper_cases()).all(|(r, c)| r.case == c));
    Ok(CaseRuns { runs })
}

/// Runs one case by RK4 and by the exact solution.
pub fn run_case(case: Case, dt: f64) -> Result<CaseRun, SimError> {
    let vehicle = case.layout.vehicle();
    run_model(&vehicle, case.clone(), dt)
}

fn run_model<M: LinearModel>(model: &M, case: Case, dt: f64) -> Result<CaseRun, SimError> {
    let road = case.road();
    let mut metrics = Metrics::default();
    let mut rk4 = Response::new(model.axles());
    simulate(
        model,
        &road,
        &case.options(Method::Rk4, dt),
        &mut (&mut metrics, &mut rk4),
    )?;
    fn column(r: &Response, c: Channel) -> &[f64] {
        r.channel(c)
            .expect("time, bounce and pitch are channels of every run")
    }
    let mut exact = AgainstRk4 {
        t: column(&rk4, Channel::Time),
        bounce: column(&rk4, Channel::Bounce),
        pitch: column(&rk4, Channel::Pitch),
        dt,
        k: 0,
        max_bounce: 0.0,
        max_pitch: 0.0,
    };
    simulate(model, &road, &case.options(Method::Exact, dt), &mut exact)?;
    let (rk4_exact_bounce, rk4_exact_pitch, exact_samples) =
        (exact.max_bounce, exact.max_pitch, exact.k);
    Ok(CaseRun {
        positions: model.positions().to_vec(),
        t: column(&rk4, Channel::Time).to_vec(),
        bounce: column(&rk4, Channel::Bounce).to_vec(),
        pitch: column(&rk4, Channel::Pitch).to_vec(),
        metrics: CaseMetrics::from_metrics(&metrics),
        rk4_exact_bounce,
        rk4_exact_pitch,
        exact_samples,
        case,
    })
}

/// The exact run's samples against the RK4 run's, as they come: the largest differences.
struct AgainstRk4<'a> {
    t: &'a [f64],
    bounce: &'a [f64],
    pitch: &'a [f64],
    dt: f64,
    /// Samples seen.
    k: usize,
    max_bounce: f64,
    max_pitch: f64,
}

impl Observer for AgainstRk4<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        let k = self.k;
        self.k += 1;
        let (Some(&t), Some(&b), Some(&p)) = (self.t.get(k), self.bounce.get(k), self.pitch.get(k))
        else {
            debug_assert!(false, "the exact run has no more samples than the RK4 run");
            return;
        };
        debug_assert!(
            (t - s.t).abs() <= 1e-9 * self.dt,
            "the exact run samples the RK4 run's grid"
        );
        self.max_bounce = self.max_bounce.max((b - s.bounce()).abs());
        self.max_pitch = self.max_pitch.max((p - s.pitch()).abs());
    }
}
