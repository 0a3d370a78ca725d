//! What is said or refused about an optimisation before it runs, beyond the settings' own
//! ranges: the RK4 accuracy warnings of its runs, and a road that the vehicle does not meet
//! before `t_end` (a response that is 0 everywhere: nothing to minimise).

use halfcar_core::integrate::rk4_warning;
use halfcar_core::road::Road;
use halfcar_core::units::report_kmh;
use halfcar_core::{LinearModel, Method, Observer, Sample, simulate};

use super::error::OptimiseError;
use super::problem::{OptimiseRoad, Problem, Settings};

/// `simulate`'s RK4 accuracy warning ([`rk4_warning`]) for the runs of an optimisation: at each
/// end of the damping box where `settings.dt` is above half the stability limit (the limit
/// falls as damping grows), naming the end. Empty for the defaults, and for a step above the
/// limit (which the optimiser refuses); an error where the settings themselves are refused.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{rk4_warnings, Settings};
/// let car = Paper4x4::paper();
/// assert!(rk4_warnings(&car, &Settings::default()).unwrap().is_empty());
/// // 5 ms is 15 % of the limit with the dampers at c_min, 75 % at c_max.
/// let coarse = Settings { dt: 0.005, ..Settings::default() };
/// let w = rk4_warnings(&car, &coarse).unwrap();
/// assert_eq!(w.len(), 1, "{w:?}");
/// assert!(w[0].starts_with("with the optimised dampers at c_max = 80000 N·s/m: dt = 0.005 s is 75 %"), "{}", w[0]);
/// ```
pub fn rk4_warnings<M: LinearModel>(
    model: &M,
    settings: &Settings,
) -> Result<Vec<String>, OptimiseError> {
    let problem = settings.resolve(model)?;
    if settings.method != Method::Rk4 {
        return Ok(Vec::new());
    }
    let mut out = Vec::new();
    for (u, bound, value) in [
        (0.0, "c_min", settings.c_min),
        (1.0, "c_max", settings.c_max),
    ] {
        let mut m = model.clone();
        m.set_damping(&problem.damping(&vec![u; problem.groups.len()]))?;
        if let Some(w) = rk4_warning(&m, settings.dt) {
            if w.dt > w.limit {
                // Not a warning but a refusal, the optimiser's own (its message names the end).
                return Ok(Vec::new());
            }
            out.push(format!(
                "with the optimised dampers at {bound} = {} N·s/m: {w} (lower --dt)",
                halfcar_core::error::Num(value)
            ));
        }
    }
    Ok(out)
}

/// Refuses a peak optimisation whose vehicle, as given, does not move before `t_end` at any
/// speed: its road is met after the run ends, so every peak is 0 and any damping is optimal.
/// Checked by running it (whatever the road), the message naming when the road's first feature
/// reaches the front wheel where the profile says so.
pub(crate) fn check_response<M: LinearModel>(
    problem: &Problem,
    model: &M,
) -> Result<(), OptimiseError> {
    let s = &problem.settings;
    if matches!(s.road_input, OptimiseRoad::Random(_)) {
        return Ok(());
    }
    let mut first: Option<(f64, f64)> = None; // (time, speed) the road reaches the front wheel
    for &v in &problem.speeds {
        let road = s.road(v)?;
        let mut still = Still(true);
        simulate(model, &*road, &s.sim_options(v), &mut still)?;
        if !still.0 {
            return Ok(());
        }
        if let Some(t) = reached_at(&*road, v)
            && first.is_none_or(|(t0, _)| t < t0)
        {
            first = Some((t, v));
        }
    }
    let road = s.road(problem.speeds[0])?.name();
    let allowed = match first {
        Some((t, v)) => format!(
            "past {} s by more than dt, when the road ({road}) reaches the front wheel at {} km/h: until then the vehicle does not move and there is nothing to optimise",
            halfcar_core::error::Num::sig(t, 6),
            report_kmh(v)
        ),
        None => format!(
            "long enough for the road ({road}) to move the vehicle: up to t_end its response is 0 at every speed and there is nothing to optimise"
        ),
    };
    Err(OptimiseError::InvalidSetting {
        field: "t_end",
        value: halfcar_core::error::Num(s.t_end).to_string(),
        allowed: allowed.into(),
    })
}

/// The road of a peak report, as [`Report::road`](super::Report::road) reads.
pub(crate) fn road_text(problem: &Problem) -> Result<String, OptimiseError> {
    let s = &problem.settings;
    if s.road_input == OptimiseRoad::PaperStep {
        return Ok("the paper's step".into());
    }
    let mut names: Vec<(String, f64)> = Vec::new();
    for &v in &problem.speeds {
        names.push((s.road(v)?.name(), v));
    }
    if names.iter().all(|(n, _)| *n == names[0].0) {
        return Ok(names.swap_remove(0).0);
    }
    Ok(names
        .iter()
        .map(|(n, v)| format!("{n} at {} km/h", report_kmh(*v)))
        .collect::<Vec<_>>()
        .join("; "))
}

/// When the front wheel (the first to meet anything) reaches the end of the road's level
/// start at `speed` m/s, s: `None` when the profile does not start level.
fn reached_at(road: &dyn Road, speed: f64) -> Option<f64> {
    let first = *road.breakpoints().first()?;
    road.piece_is_flat(0).then_some(first / speed)
}

/// Whether every state of a run stayed exactly 0 (at the samples and between them).
struct Still(bool);

impl Observer for Still {
    fn observe(&mut self, s: &Sample<'_>) {
        self.observe_between(s);
    }

    fn observe_between(&mut self, s: &Sample<'_>) {
        if self.0 && s.state.iter().any(|&x| x != 0.0) {
            self.0 = false;
        }
    }
}
