//! The RMS optimum checked in the time domain: a simulated record of the same random road (its
//! generated profile), its RMS values as `halfcar ride` takes them, beside the frequency-domain
//! values, with the statistical spread of a record that long.

use halfcar_core::check::OutOfRange;
use halfcar_core::ride::RideRecorder;
use halfcar_core::road::Road;
use halfcar_core::{Channel, LinearModel, simulate};

use super::problem::{AcrossSpeeds, Figure, OptimiseRoad, Problem};
use super::rms::RmsSetup;
use super::{OptimiseError, Settings};
use crate::frf::frequency_response_at;
use crate::random::{Band, rms_spread, wk_gain};

/// Seconds after the rear wheel leaves the road's fade-in before the record starts (as `ride`).
pub const SETTLE_EXTRA: f64 = 2.0;
/// The shortest record, s.
pub const MIN_RECORD: f64 = 10.0;
/// Time- and frequency-domain values agree when they differ by at most this many spreads.
pub const AGREE_SIGMAS: f64 = 3.0;

/// One term of the objective at one speed, both ways.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct VerifiedTerm {
    /// Objective name, e.g. `accel_wk_rms`.
    pub name: String,
    /// Speed, m/s (written as km/h, under `speed_kmh`).
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speed_kmh", serialize_with = "crate::kmh_key::value")
    )]
    pub speed: f64,
    /// From the frequency domain, in the output's unit.
    pub frequency_domain: f64,
    /// From the simulated record.
    pub time_domain: f64,
    /// 1 σ of the record's estimate, in the output's unit.
    pub spread: f64,
}

/// The objective at the optimum from a simulated record beside its frequency-domain value.
///
/// ```
/// use halfcar_modal::optimise::{optimise_rms, OptimiseRoad, Settings, AGREE_SIGMAS};
/// let s = Settings {
///     road_input: OptimiseRoad::from_spec("iso8608:D,length=600".parse().unwrap()),
///     objective: "bounce_rms".parse().unwrap(),
///     speeds: vec![halfcar_core::from_kmh(40.0)],
///     starts: 1,
///     ..Default::default()
/// };
/// let v = optimise_rms(&halfcar_core::Paper4x4::paper(), &s).unwrap().verified;
/// assert!((v.time_domain - v.frequency_domain).abs() <= AGREE_SIGMAS * v.spread);
/// assert_eq!(v.terms[0].name, "bounce_rms");
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Verified {
    /// The objective from the records (worst or mean over the speeds, as the objective).
    pub time_domain: f64,
    /// 1 σ of that estimate (absolute, the objective's unit).
    pub spread: f64,
    /// The objective from the frequency domain.
    pub frequency_domain: f64,
    /// Whether they differ by at most [`AGREE_SIGMAS`] spreads.
    pub agrees: bool,
    /// Record length used per speed, s (after settling).
    pub record_s: f64,
    /// Each term at each speed.
    pub terms: Vec<VerifiedTerm>,
}

/// The record's road at each speed of `settings` (m/s), as [`Settings::road`] builds it (an
/// error is kept for its speed: [`verify`] meets it in turn).
pub(crate) type Roads = Vec<Result<Box<dyn Road>, OptimiseError>>;

/// [`Roads`] of `settings`.
pub(crate) fn roads(settings: &Settings) -> Roads {
    settings.speeds.iter().map(|&v| settings.road(v)).collect()
}

/// Simulates `model` with damping `cb` on the random road of `problem` at every speed (`roads`,
/// from [`roads`]) and compares each objective term with its frequency-domain value; `also` (a
/// front's bounded objective) is compared at each speed too, its terms after the objective's,
/// and must agree as well.
pub(crate) fn verify<M: LinearModel>(
    problem: &Problem,
    setup: &RmsSetup,
    model: &M,
    cb: &[f64],
    roads: &Roads,
    also: Option<Figure>,
) -> Result<Verified, OptimiseError> {
    let s = &problem.settings;
    let OptimiseRoad::Random(spec) = &s.road_input else {
        unreachable!("verify runs for RMS objectives, on random roads")
    };
    let o = spec.profile_options().expect("a random spec has a layout");
    let mut m = model.clone();
    m.set_damping(cb)?;
    let positions = m.positions().to_vec();
    let wheelbase = positions[0] - positions[positions.len() - 1];
    let mut terms = Vec::new();
    let mut per_speed = Vec::new();
    let mut record_s: f64 = f64::INFINITY;
    let (mut also_terms, mut also_agree) = (Vec::new(), true);
    for ((band, road), &v) in setup.bands.iter().zip(roads).zip(&problem.speeds) {
        let t_end = o.length / v;
        let settle = (o.lead_in + wheelbase) / v + SETTLE_EXTRA;
        if t_end < settle + MIN_RECORD {
            // Said in km/h, as the user gives speeds.
            let v_kmh = halfcar_core::units::report_kmh(v);
            return Err(OptimiseError::InvalidSetting {
                field: "road_input",
                value: format!("length={}", o.length),
                allowed: format!(
                    "a random road long enough for {MIN_RECORD} s of record after {settle:.1} s of settling at {v_kmh} km/h (>= {:.0} m), to verify the optimum on",
                    (settle + MIN_RECORD) * v
                )
                .into(),
            });
        }
        let mut opts = s.sim_options(v);
        opts.t_end = t_end;
        let mut rec = RideRecorder::new(s.seat, settle, setup.static_load.clone());
        let road = road.as_ref().map_err(Clone::clone)?;
        simulate(&m, &**road, &opts, &mut rec)?;
        let metrics = rec.metrics();
        record_s = record_s.min(metrics.duration);
        let frf = frequency_response_at(&m.matrices(), &positions, v, &band.f_hz).map_err(|e| {
            let allowed = format!("damping that keeps the random response defined ({e})");
            OutOfRange::new("c_min", s.c_min, allowed)
        })?;
        let wk = wk_gain(&band.f_hz);
        // (rms, relative 1σ) of a channel, as `ride` takes the spread of a record that long.
        let fd = |c: Channel, gain: Option<&[f64]>| {
            let psd = band.psd(&frf, c);
            let psd = psd.expect("a frequency response has the hull's channels and every axle's");
            spread_of(band, &psd, gain, metrics.duration)
        };
        // (frequency domain, relative 1σ, record) of an output.
        let measure = |output: Figure| {
            let axles = 0..positions.len();
            match output {
                Figure::BounceRms => with(fd(Channel::Bounce, None), metrics.bounce_rms),
                Figure::PitchRms => with(fd(Channel::Pitch, None), metrics.pitch_rms),
                Figure::AccelRms => with(fd(Channel::BounceAccel, None), metrics.accel_cg_rms),
                Figure::AccelWkRms => with(fd(Channel::SeatAccel, Some(&wk)), metrics.seat_wk.a_w),
                Figure::TyreLoadRms => worst(axles.map(|i| {
                    let a = &metrics.axles[i];
                    with(
                        fd(Channel::TyreForce(i), None),
                        a.load_ratio_rms * a.static_load,
                    )
                })),
                Figure::TravelRms => worst(axles.map(|i| {
                    with(
                        fd(Channel::Deflection(i), None),
                        metrics.axles[i].deflection_rms,
                    )
                })),
                Figure::Bounce | Figure::Pitch | Figure::Accel => {
                    unreachable!("peaks are not verified on random roads")
                }
            }
        };
        let term = |output: Figure| {
            let (f, rel, td) = measure(output);
            let t = VerifiedTerm {
                name: output.name().into(),
                speed: v,
                frequency_domain: f,
                time_domain: td,
                spread: rel * f,
            };
            (t, rel)
        };
        let mut value = (0.0, 0.0, 0.0); // (fd, td, spread) of the weighted sum
        for t in &s.objective.terms {
            let (v, rel) = term(t.output);
            value.0 += t.weight * v.frequency_domain;
            value.1 += t.weight * v.time_domain;
            value.2 += t.weight * rel * v.frequency_domain;
            terms.push(v);
        }
        if let Some(o) = also {
            let (v, _) = term(o);
            also_agree &= agree(v.time_domain, v.frequency_domain, v.spread);
            also_terms.push(v);
        }
        per_speed.push(value);
    }
    terms.append(&mut also_terms);
    let (frequency_domain, time_domain, spread) = match s.over {
        AcrossSpeeds::Worst => per_speed
            .iter()
            .copied()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .expect("at least one speed"),
        AcrossSpeeds::Mean => {
            let n = per_speed.len() as f64;
            let sum = |f: &dyn Fn(&(f64, f64, f64)) -> f64| per_speed.iter().map(f).sum::<f64>();
            (
                sum(&|p| p.0) / n,
                sum(&|p| p.1) / n,
                sum(&|p| p.2 * p.2).sqrt() / n,
            )
        }
    };
    Ok(Verified {
        time_domain,
        spread,
        frequency_domain,
        agrees: agree(time_domain, frequency_domain, spread) && also_agree,
        record_s,
        terms,
    })
}

/// `(rms, relative 1σ)` of a PSD (weighted by `gain`) for a record `duration` s long: the mean
/// square of a Gaussian record of length T has variance `(1/T) ∫ G² df`.
fn spread_of(band: &Band, psd: &[f64], gain: Option<&[f64]>, duration: f64) -> (f64, f64) {
    let g: Vec<f64> = match gain {
        Some(w) => psd.iter().zip(w).map(|(p, w)| p * w).collect(),
        None => psd.to_vec(),
    };
    let ms = halfcar_core::ride::trapezoid(&band.f_hz, &g);
    (ms.sqrt(), rms_spread(&band.f_hz, &g, duration))
}

/// Whether a record's value is within [`AGREE_SIGMAS`] spreads of the frequency domain's.
fn agree(time_domain: f64, frequency_domain: f64, spread: f64) -> bool {
    (time_domain - frequency_domain).abs() <= AGREE_SIGMAS * spread
}

fn with((f, rel): (f64, f64), td: f64) -> (f64, f64, f64) {
    (f, rel, td)
}

/// The wheel with the largest frequency-domain value; the records' largest beside it.
fn worst(values: impl Iterator<Item = (f64, f64, f64)>) -> (f64, f64, f64) {
    values.fold((0.0, 0.0, 0.0), |a, b| {
        let top = if b.0 > a.0 { (b.0, b.1) } else { (a.0, a.1) };
        (top.0, top.1, a.2.max(b.2))
    })
}
