//! RMS objectives on a random road, in the frequency domain, with their analytic gradients.
//!
//! At each speed the mean squares and their derivatives by the damping parameters come from one
//! sweep of complex factorisations ([`spectrum`](super::spectrum)); each RMS value is the root
//! of the mean square that [`random_response`](crate::random_response) integrates (its band,
//! PSD and grid: [`Band`]), and its gradient `∂(ms)/∂c / (2 rms)`. A term over wheels (the
//! largest tyre load, the largest travel) and the worst speed are maxima of smooth pieces: each
//! piece becomes a row of the epigraph QP, as a peak's lobes do.

use halfcar_core::check::OutOfRange;
use halfcar_core::ride::{GRAVITY, static_loads};
use halfcar_core::{Channel, LinearModel};

use super::OptimiseError;
use super::peak::{Evaluation, Piece, Smooth};
use super::problem::{AcrossSpeeds, Figure, Limit, Problem};
use super::spectrum::{Prepared, Request, mean_squares};
use crate::RandomOptions;
use crate::frf::Solver;
use crate::random::{Band, wk_gain};

/// Grid points of the band: those of `halfcar ride`'s random response.
pub const RMS_POINTS: usize = 4000;

/// A channel an RMS value reads, Wk-weighted or not.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChannelRead {
    channel: Channel,
    /// Through the ISO 2631-1 Wk weighting (`accel_wk_rms`).
    wk_weighted: bool,
}

impl ChannelRead {
    fn plain(channel: Channel) -> Self {
        ChannelRead {
            channel,
            wk_weighted: false,
        }
    }

    fn wk_weighted(channel: Channel) -> Self {
        ChannelRead {
            channel,
            wk_weighted: true,
        }
    }
}

/// The bands of every speed, and what every evaluation reuses.
#[derive(Clone, Debug)]
pub(crate) struct RmsSetup {
    pub bands: Vec<Band>,
    /// The road side of each band.
    prepared: Vec<Prepared>,
    /// `|Wk|²` on each band's grid (empty without `accel_wk_rms`).
    wk: Vec<Vec<f64>>,
    /// Every channel the objective and the limits read, each once.
    reads: Vec<ChannelRead>,
    /// Static tyre load per wheel, N.
    pub static_load: Vec<f64>,
}

/// One scalar or per-wheel RMS value and its gradient, per N·s/m of each parameter.
type Valued = (f64, Vec<f64>);

/// The channels of an RMS output (one, or one per wheel).
fn reads_of(o: Figure, axles: usize) -> Vec<ChannelRead> {
    match o {
        Figure::BounceRms => vec![ChannelRead::plain(Channel::Bounce)],
        Figure::PitchRms => vec![ChannelRead::plain(Channel::Pitch)],
        Figure::AccelRms => vec![ChannelRead::plain(Channel::BounceAccel)],
        Figure::AccelWkRms => vec![ChannelRead::wk_weighted(Channel::SeatAccel)],
        Figure::TyreLoadRms => (0..axles)
            .map(|i| ChannelRead::plain(Channel::TyreForce(i)))
            .collect(),
        Figure::TravelRms => (0..axles)
            .map(|i| ChannelRead::plain(Channel::Deflection(i)))
            .collect(),
        Figure::Bounce | Figure::Pitch | Figure::Accel => {
            unreachable!("resolve keeps peaks off random roads")
        }
    }
}

/// The channels of a limit (one per wheel, or those of a bounded output).
fn limit_reads(limit: Limit, axles: usize) -> Vec<ChannelRead> {
    match limit {
        Limit::TravelRms => reads_of(Figure::TravelRms, axles),
        Limit::TyreLoadRms | Limit::TyreLoadRatio => reads_of(Figure::TyreLoadRms, axles),
        Limit::Bound(o) => reads_of(o, axles),
        Limit::Travel | Limit::TyreForce | Limit::Accel => {
            unreachable!("resolve keeps peak limits off RMS objectives")
        }
    }
}

impl RmsSetup {
    pub fn new<M: LinearModel>(problem: &Problem, model: &M) -> Result<Self, OptimiseError> {
        let s = &problem.settings;
        let psd = s
            .road_input
            .psd()
            .expect("resolve keeps RMS objectives to random roads");
        let bands = problem
            .speeds
            .iter()
            .map(|&v| {
                Band::new(
                    &psd,
                    &RandomOptions {
                        speed: v,
                        seat: s.seat,
                        points: RMS_POINTS,
                    },
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let axles = model.axles();
        let mut reads: Vec<ChannelRead> = Vec::new();
        let wanted = s
            .objective
            .terms
            .iter()
            .flat_map(|t| reads_of(t.output, axles))
            .chain(
                problem
                    .limits
                    .iter()
                    .flat_map(|&(l, _)| limit_reads(l, axles)),
            );
        for r in wanted {
            if !reads.contains(&r) {
                reads.push(r);
            }
        }
        let wk = if reads.iter().any(|r| r.wk_weighted) {
            bands.iter().map(|b| wk_gain(&b.f_hz)).collect()
        } else {
            Vec::new()
        };
        // The road side depends on the layout and the tyres only, not on the damping.
        let matrices = model.matrices();
        let prepared = bands
            .iter()
            .map(|b| {
                Ok(Prepared::new(
                    &Solver::new(&matrices, model.positions(), b.speed)?,
                    b,
                ))
            })
            .collect::<Result<Vec<_>, OptimiseError>>()?;
        Ok(RmsSetup {
            bands,
            prepared,
            wk,
            reads,
            static_load: static_loads(model.positions(), &model.params(), GRAVITY),
        })
    }
}

/// RMS and its gradient from a mean square and its gradient.
fn root((ms, dms): (f64, Vec<f64>)) -> Valued {
    let rms = ms.max(0.0).sqrt();
    let d = if rms > 0.0 {
        dms.iter().map(|g| g / (2.0 * rms)).collect()
    } else {
        vec![0.0; dms.len()]
    };
    (rms, d)
}

/// Per speed: each term's values (one, or one per wheel) and each limit's (one per wheel).
struct AtSpeed {
    terms: Vec<Vec<Valued>>,
    limits: Vec<Vec<Valued>>,
}

/// The values of `setup.reads` at one speed (mean squares and their gradients) grouped as the
/// objective's terms and the limits read them.
fn at_speed(problem: &Problem, setup: &RmsSetup, values: &[(f64, Vec<f64>)]) -> AtSpeed {
    let axles = setup.static_load.len();
    let read = |r: ChannelRead| {
        let q = setup
            .reads
            .iter()
            .position(|&x| x == r)
            .expect("setup reads every channel");
        root(values[q].clone())
    };
    let output = |o: Figure| reads_of(o, axles).into_iter().map(read).collect::<Vec<_>>();
    let terms = problem
        .settings
        .objective
        .terms
        .iter()
        .map(|t| output(t.output))
        .collect();
    let limits = problem
        .limits
        .iter()
        .map(|&(limit, _)| match limit {
            Limit::TyreLoadRatio => output(Figure::TyreLoadRms)
                .into_iter()
                .zip(&setup.static_load)
                .map(|((v, g), &p)| (v / p, g.iter().map(|d| d / p).collect()))
                .collect(),
            limit => limit_reads(limit, axles).into_iter().map(read).collect(),
        })
        .collect();
    AtSpeed { terms, limits }
}

/// Every choice of one wheel per term (a term with one value has one choice), as the pieces of
/// the weighted sum `Σ w_t q_t` whose largest is the objective at a speed.
fn pieces(weights: &[f64], terms: &[Vec<Valued>], m: usize) -> Vec<Piece> {
    let mut out = vec![Piece {
        value: 0.0,
        grad: vec![0.0; m],
    }];
    for (w, values) in weights.iter().zip(terms) {
        out = out
            .iter()
            .flat_map(|p| {
                values.iter().map(move |(v, g)| Piece {
                    value: p.value + w * v,
                    grad: p.grad.iter().zip(g).map(|(a, b)| a + w * b).collect(),
                })
            })
            .collect();
    }
    out
}

/// The RMS objective and constraints of `model` with damping `cb` (N·s/m per axle), `u` the
/// scaled point it stands for.
pub(crate) fn evaluate_rms<M: LinearModel>(
    problem: &Problem,
    setup: &RmsSetup,
    model: &M,
    u: &[f64],
    cb: &[f64],
) -> Result<Evaluation, OptimiseError> {
    let mut m = model.clone();
    m.set_damping(cb)?;
    let matrices = m.matrices();
    let params = problem.groups.len();
    let weights: Vec<f64> = problem
        .settings
        .objective
        .terms
        .iter()
        .map(|t| t.weight)
        .collect();
    let mut objective_pieces: Vec<Vec<Piece>> = Vec::new();
    let mut limit_pieces: Vec<(usize, Piece)> = Vec::new();
    let mut limits = vec![0.0f64; problem.limits.len()];
    for (k, band) in setup.bands.iter().enumerate() {
        let undefined = |e: crate::ModalError| {
            let allowed = format!("damping that keeps the random response defined ({e})");
            OutOfRange::new("c_min", problem.settings.c_min, allowed)
        };
        let mut solver = Solver::new(&matrices, m.positions(), band.speed).map_err(undefined)?;
        let requests: Vec<Request<'_>> = setup
            .reads
            .iter()
            .map(|r| (r.channel, r.wk_weighted.then(|| setup.wk[k].as_slice())))
            .collect();
        let values = mean_squares(
            band,
            &setup.prepared[k],
            &mut solver,
            &problem.groups,
            &requests,
        )
        .map_err(undefined)?;
        let at = at_speed(problem, setup, &values);
        objective_pieces.push(pieces(&weights, &at.terms, params));
        for (c, values) in at.limits.into_iter().enumerate() {
            for (v, g) in values {
                limits[c] = limits[c].max(v);
                limit_pieces.push((c, Piece { value: v, grad: g }));
            }
        }
    }
    let per_speed: Vec<f64> = objective_pieces
        .iter()
        .map(|ps| ps.iter().map(|p| p.value).fold(0.0, f64::max))
        .collect();
    let (objective, pieces) = match problem.settings.over {
        AcrossSpeeds::Worst => (
            per_speed.iter().copied().fold(0.0, f64::max),
            objective_pieces
                .into_iter()
                .flatten()
                .map(|p| (0, p))
                .collect(),
        ),
        // Each speed's pieces bound its own epigraph variable; the QP minimises their mean.
        AcrossSpeeds::Mean => (
            per_speed.iter().sum::<f64>() / per_speed.len() as f64,
            objective_pieces
                .into_iter()
                .enumerate()
                .flat_map(|(k, ps)| ps.into_iter().map(move |p| (k, p)))
                .collect(),
        ),
    };
    Ok(Evaluation {
        u: u.to_vec(),
        series: Vec::new(),
        objective,
        per_speed,
        limits,
        params,
        smooth: Some(Smooth {
            objective: pieces,
            limits: limit_pieces,
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimise::{OptimiseRoad, Settings};
    use crate::random_response;
    use halfcar_core::RuntimeModel;

    fn setup(positions: &[f64], objective: &str) -> (RuntimeModel, Problem, RmsSetup) {
        let car = RuntimeModel::paper(positions).unwrap();
        let s = Settings {
            road_input: OptimiseRoad::from_spec("iso8608:C".parse().unwrap()),
            objective: objective.parse().unwrap(),
            speeds: vec![halfcar_core::from_kmh(60.0), halfcar_core::from_kmh(90.0)],
            seat: 1.1,
            max_travel_rms: Some(0.02),
            max_tyre_load_ratio: Some(0.3),
            ..Default::default()
        };
        let p = s.resolve(&car).unwrap();
        let setup = RmsSetup::new(&p, &car).unwrap();
        (car, p, setup)
    }

    #[test]
    fn values_are_those_of_the_random_response() {
        let (car, p, setup) = setup(&[2.38, 0.79, -0.79, -2.38], "accel_wk_rms");
        let e = evaluate_rms(&p, &setup, &car, &p.nominal_point(), &p.nominal).unwrap();
        let psd = p.settings.road_input.psd().unwrap();
        for (k, &v) in p.speeds.iter().enumerate() {
            let opts = RandomOptions {
                speed: v,
                seat: 1.1,
                points: RMS_POINTS,
            };
            let r = random_response(&car, &psd, &opts).unwrap();
            assert!((e.per_speed[k] - r.rms.accel_seat_wk).abs() <= 1e-12 * r.rms.accel_seat_wk);
        }
        let r = random_response(
            &car,
            &psd,
            &RandomOptions {
                speed: p.speeds[1],
                seat: 1.1,
                points: RMS_POINTS,
            },
        )
        .unwrap();
        let worst_travel = r.rms.deflection.iter().copied().fold(0.0, f64::max);
        assert!(e.limits[0] >= worst_travel * (1.0 - 1e-12));
    }

    #[test]
    fn gradients_match_central_differences() {
        for (positions, objective) in [
            (&[2.38, -2.38][..], "accel_wk_rms=1,tyre_load_rms=1e-4"),
            (
                &[2.38, 0.79, -0.79, -2.38][..],
                "bounce_rms=10,pitch_rms=10,accel_rms=1,travel_rms=30",
            ),
        ] {
            let (car, p, setup) = setup(positions, objective);
            let cb0 = p.nominal.clone();
            let at = |cb: &[f64]| evaluate_rms(&p, &setup, &car, &vec![0.5; cb.len()], cb).unwrap();
            let e = at(&cb0);
            let sm = e.smooth.as_ref().unwrap();
            for j in 0..cb0.len() {
                let h = 1.0; // N·s/m, on values near 2e4
                let shifted = |d: f64| {
                    let mut cb = cb0.clone();
                    cb[j] += d;
                    at(&cb)
                };
                let (up, down) = (shifted(h), shifted(-h));
                let (su, sd) = (up.smooth.unwrap(), down.smooth.unwrap());
                let all = |s: &Smooth| -> Vec<(f64, Vec<f64>)> {
                    s.objective
                        .iter()
                        .chain(&s.limits)
                        .map(|(_, p)| p)
                        .map(|p| (p.value, p.grad.clone()))
                        .collect()
                };
                for ((p0, pu), pd) in all(sm).iter().zip(all(&su)).zip(all(&sd)) {
                    let fd = (pu.0 - pd.0) / (2.0 * h);
                    let scale = p0.1.iter().fold(0.0f64, |a, g| a.max(g.abs()));
                    assert!(
                        (p0.1[j] - fd).abs() <= 1e-6 * scale,
                        "{objective}: d/dc{j} analytic {} vs {fd}",
                        p0.1[j]
                    );
                }
            }
        }
    }
}
