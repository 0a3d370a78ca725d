//! The Pareto front between two RMS objectives on a random road, by the epsilon-constraint
//! method: minimise the first with the second bounded, the bound swept from the second's value at
//! the first's optimum down to its own optimum.

use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::sync::{Mutex, mpsc};

use halfcar_core::LinearModel;
use halfcar_core::check::OutOfRange;

use super::problem::{Figure, Objective, Problem};
use super::verify::{self, Verified};
use super::{OptimiseError, Settings, rms, rms_runs};

/// One point of a front.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FrontPoint {
    /// Damping per axle, N·s/m.
    pub damping: Vec<f64>,
    /// Each objective's value by name, in its unit.
    pub objectives: BTreeMap<String, f64>,
    /// The two values, in the order of [`Front::names`].
    #[cfg_attr(feature = "serde", serde(skip))]
    pub values: [f64; 2],
    /// The point on a simulated record of the road, as a single optimum is: the first
    /// objective's time-domain value and spread (its terms, then the second's at each speed);
    /// `agrees` when both are within [`AGREE_SIGMAS`](super::AGREE_SIGMAS) spreads. None for
    /// [`Front::vehicle`].
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Option::is_none"))]
    pub verified: Option<Verified>,
}

/// A Pareto front between two RMS objectives.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{pareto_front, OptimiseRoad, Figure, Settings};
/// let s = Settings { road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()), speeds: vec![halfcar_core::from_kmh(60.0)], ..Default::default() };
/// let f = pareto_front(&Paper4x4::paper(), &s, [Figure::AccelWkRms, Figure::TyreLoadRms], 5).unwrap();
/// assert!(f.front.windows(2).all(|w| w[0].values[0] < w[1].values[0] && w[0].values[1] > w[1].values[1]));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Front {
    /// The two objectives: the first minimised, the second bounded.
    pub names: [String; 2],
    /// Their units.
    pub units: [String; 2],
    /// Speeds, m/s (worst case or mean over them, as the settings say; written as km/h, under
    /// `speeds_kmh`).
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speeds_kmh", serialize_with = "crate::kmh_key::list")
    )]
    pub speeds: Vec<f64>,
    /// The points, first objective rising, second falling: each feasible and non-dominated.
    pub front: Vec<FrontPoint>,
    /// The vehicle's own damping, for comparison.
    pub vehicle: FrontPoint,
    /// Points of the sweep left out: dominated by another (a local optimum of a bounded run),
    /// or not meeting their bound.
    pub dropped: usize,
}

/// A point of the sweep (scaled) and its check on the record.
type Checked = (Vec<f64>, Result<Verified, OptimiseError>);

/// Relative headroom of the last bound over the second objective's minimum, so that the
/// constraint's margin can be met there.
const END_HEADROOM: f64 = 1e-3;

/// The front of `pair` (two distinct RMS outputs) with `points` (>= 2) bounds; `settings`
/// supplies the road, speeds, box, groups and any other constraint (its objective is replaced).
pub fn pareto_front<M: LinearModel>(
    model: &M,
    settings: &Settings,
    pair: [Figure; 2],
    points: usize,
) -> Result<Front, OptimiseError> {
    if !(pair[0].is_rms() && pair[1].is_rms() && pair[0] != pair[1]) {
        return Err(OptimiseError::InvalidSetting {
            field: "front",
            value: format!("{},{}", pair[0].name(), pair[1].name()),
            allowed: "two different RMS objectives (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms)".into(),
        });
    }
    if points < 2 {
        return Err(OutOfRange::new("points", points as f64, "at least 2").into());
    }
    let single = |o: Figure| Settings {
        objective: Objective::single(o),
        ..settings.clone()
    };
    let mut quiet = |_: &super::Progress| ControlFlow::Continue(());
    // The two single-objective optima.
    let (_, _, ra, ba, _) = rms_runs(model, &single(pair[0]), None, None, &mut quiet)?;
    let (_, _, rb, bb, _) = rms_runs(model, &single(pair[1]), None, None, &mut quiet)?;
    let (ua, ub) = (ra[ba].last.u.clone(), rb[bb].last.u.clone());
    // Both values at a scaled point: the first as objective, the second as an unbounded limit.
    let (p, setup) = two_valued(model, settings, pair)?;
    let both = |u: &[f64]| -> Result<[f64; 2], OptimiseError> {
        let e = rms::evaluate_rms(&p, &setup, model, u, &p.damping(u))?;
        Ok([e.objective, *e.limits.last().expect("the bound")])
    };
    let (at_a, at_b) = (both(&ua)?, both(&ub)?);
    let (hi, lo) = (at_a[1], at_b[1] * (1.0 + END_HEADROOM));
    // Every point is checked on the road's record as the sweep finds it: on the core the sweep
    // (one start at a time) leaves idle, then on both once it is done.
    let roads = verify::roads(settings);
    let check = |u: &[f64]| verify::verify(&p, &setup, model, &p.damping(u), &roads, Some(pair[1]));
    let (found, queue) = mpsc::channel::<Vec<f64>>();
    let queue = Mutex::new(queue);
    let checked: Mutex<Vec<Checked>> = Mutex::new(Vec::new());
    let verifier = || {
        loop {
            // The lock is held only until a point arrives (or the sweep has ended).
            let next = queue.lock().expect("no verifier panics").recv();
            let Ok(u) = next else { break };
            let r = check(&u);
            checked.lock().expect("no verifier panics").push((u, r));
        }
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let sweep = std::thread::scope(|scope| {
        if cores > 1 {
            scope.spawn(verifier);
        }
        let sweep = (|| {
            let mut sweep: Vec<(Vec<f64>, [f64; 2])> = vec![(ua.clone(), at_a)];
            let _ = found.send(ua.clone());
            let mut previous = ua.clone();
            for k in 1..points {
                let eps = hi - (hi - lo) * k as f64 / (points - 1) as f64;
                // Continuation: from the previous point of the sweep; from the second's optimum
                // only when that does not meet the bound.
                let mut hit = None;
                for from in [&previous, &ub] {
                    let (_, _, runs, b, _) = rms_runs(
                        model,
                        &single(pair[0]),
                        Some((pair[1], eps)),
                        Some(vec![from.clone()]),
                        &mut quiet,
                    )?;
                    let last = &runs[b].last;
                    let values = [last.objective, *last.limits.last().expect("the bound")];
                    if values[1] <= eps * (1.0 + 1e-9) {
                        hit = Some((last.u.clone(), values));
                        break;
                    }
                }
                if let Some((u, values)) = hit {
                    let _ = found.send(u.clone());
                    previous = u.clone();
                    sweep.push((u, values));
                }
            }
            Ok::<_, OptimiseError>(sweep)
        })();
        drop(found);
        if sweep.is_ok() {
            verifier();
        }
        sweep
    })?;
    let total = points;
    let kept = non_dominated(sweep);
    let checked = checked.into_inner().expect("verifiers finished");
    let verified = kept
        .iter()
        .map(|(u, _)| {
            checked
                .iter()
                .find(|(v, _)| v == u)
                .map(|(_, r)| r.clone())
                .expect("every point of the sweep is checked")
        })
        .collect::<Result<Vec<_>, _>>()?;
    let point = |u: &[f64], values: [f64; 2], p: &Problem| FrontPoint {
        damping: p.damping(u),
        objectives: pair
            .iter()
            .zip(values)
            .map(|(o, v)| (o.name().to_string(), v))
            .collect(),
        values,
        verified: None,
    };
    let own = rms::evaluate_rms(&p, &setup, model, &p.nominal_point(), &p.nominal)?;
    let own_values = [own.objective, *own.limits.last().expect("the bound")];
    Ok(Front {
        names: pair.map(|o| o.name().to_string()),
        units: pair.map(|o| o.unit().to_string()),
        speeds: settings.speeds.clone(),
        dropped: total - kept.len(),
        front: kept
            .iter()
            .zip(verified)
            .map(|((u, v), checked)| FrontPoint {
                verified: Some(checked),
                ..point(u, *v, &p)
            })
            .collect(),
        vehicle: FrontPoint {
            damping: p.nominal.clone(),
            ..point(&p.nominal_point(), own_values, &p)
        },
    })
}

/// A problem whose objective is the first output and whose last limit is the second, unbounded.
fn two_valued<M: LinearModel>(
    model: &M,
    settings: &Settings,
    pair: [Figure; 2],
) -> Result<(Problem, rms::RmsSetup), OptimiseError> {
    let s = Settings {
        objective: Objective::single(pair[0]),
        ..settings.clone()
    };
    let mut p = s.resolve(model)?;
    p.limits
        .push((super::problem::Limit::Bound(pair[1]), f64::INFINITY));
    let setup = rms::RmsSetup::new(&p, model)?;
    Ok((p, setup))
}

/// The points no other point dominates (no worse in both, better in one), first value rising.
fn non_dominated(mut points: Vec<(Vec<f64>, [f64; 2])>) -> Vec<(Vec<f64>, [f64; 2])> {
    points.sort_by(|a, b| a.1[0].total_cmp(&b.1[0]).then(a.1[1].total_cmp(&b.1[1])));
    let mut kept: Vec<(Vec<f64>, [f64; 2])> = Vec::new();
    for p in points {
        if kept
            .last()
            .is_none_or(|q| p.1[1] < q.1[1] && p.1[0] > q.1[0])
        {
            kept.push(p);
        }
    }
    kept
}
