//! Random response in the frequency domain: a vehicle at a constant speed on a random road of
//! known PSD.
//!
//! At speed `v` the road PSD in space `Gd(n)` (m³) reaches the front wheel as the PSD in time
//! `G(f) = Gd(f/v)/v` (m²/Hz), and wheel `i` meets the same profile `(l_1 - l_i)/v` later (fully
//! correlated: a half-car's wheels run in one track). With `H(f)` the response to a unit road under
//! the front wheel, each wheel's delay included ([`frequency_response_at`]), a response's PSD is
//! `|H(f)|² G(f)` and its mean square the integral of that over the road's band. Weighted
//! accelerations multiply by `|W(f)|²` ([`halfcar_core::ride::WK`], [`halfcar_core::ride::WE`]),
//! absorbed power by its gain ([`absorbed_power_gain`](halfcar_core::ride::absorbed_power_gain)).

use core::f64::consts::PI;

use halfcar_core::check::{OutOfRange, count_in, positive};
use halfcar_core::ride::{
    GRAVITY, PITCH_FACTOR, WE, WK, absorbed_power_of_psd, static_loads, trapezoid,
};
use halfcar_core::road::RoadPsd;
use halfcar_core::{Channel, LinearModel};

use crate::error::ModalError;
use nalgebra::Complex;

use crate::frf::{
    Frf, FrfOptions, Solver, acceleration, deflection, frequency_response_at, tyre_force,
};

/// What to compute a random response for.
///
/// ```
/// let o = halfcar_modal::RandomOptions::default();
/// assert_eq!((o.seat, o.points), (0.0, 4000));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RandomOptions {
    /// Speed, m/s (finite, > 0).
    pub speed: f64,
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// Points of the log-spaced frequency grid over the road's band (16 to 100 000).
    pub points: usize,
}

impl Default for RandomOptions {
    /// 60 km/h, seat at the centre of gravity, 4000 points.
    fn default() -> Self {
        RandomOptions {
            speed: 60.0 / 3.6,
            seat: 0.0,
            points: 4000,
        }
    }
}

/// RMS values of a random response (SI units; accelerations m/s², pitch ones rad/s²).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RandomRms {
    /// Hull bounce, m.
    pub bounce: f64,
    /// Hull pitch, rad.
    pub pitch: f64,
    /// Vertical acceleration at the centre of gravity.
    pub accel_cg: f64,
    /// Vertical acceleration at the seat.
    pub accel_seat: f64,
    /// Pitch acceleration.
    pub pitch_accel: f64,
    /// Wk-weighted vertical acceleration at the centre of gravity (a_w).
    pub accel_cg_wk: f64,
    /// Wk-weighted vertical acceleration at the seat (a_w).
    pub accel_seat_wk: f64,
    /// We-weighted pitch acceleration.
    pub pitch_accel_we: f64,
    /// Vibration total value at the seat, `√(a_wz² + (0.4 a_w,ry)²)`.
    pub seat_total: f64,
    /// Absorbed power at the seat, W.
    pub absorbed_power_seat: f64,
    /// Absorbed power at the centre of gravity, W.
    pub absorbed_power_cg: f64,
    /// Suspension deflection per axle, m.
    pub deflection: Vec<f64>,
    /// Tyre force change per axle, N.
    pub tyre_force: Vec<f64>,
    /// Tyre force change over the static load per axle (the dynamic load coefficient).
    pub tyre_load_ratio: Vec<f64>,
}

/// The PSDs of a random response on a log-spaced grid, and their RMS values.
///
/// ```
/// use halfcar_core::{RuntimeModel, road::{RoadClass, RoadPsd}};
/// use halfcar_modal::{random_response, RandomOptions};
/// let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
/// let r = random_response(&car, &RoadPsd::class(RoadClass::C), &RandomOptions::default()).unwrap();
/// assert!(r.rms.accel_seat_wk > 0.1 && r.rms.accel_seat_wk < 2.0);
/// assert!(r.rms.tyre_load_ratio.iter().all(|&q| q < 1.0)); // class C at 60 km/h: wheels stay down
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RandomResponse {
    /// Speed, m/s.
    pub speed: f64,
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// The road.
    pub road_psd: RoadPsd,
    /// Frequencies, Hz.
    pub f_hz: Vec<f64>,
    /// Road PSD in time under the front wheel, m²/Hz.
    pub road: Vec<f64>,
    /// Bounce PSD, m²/Hz.
    pub bounce: Vec<f64>,
    /// Pitch PSD, rad²/Hz.
    pub pitch: Vec<f64>,
    /// Vertical acceleration PSD at the centre of gravity, (m/s²)²/Hz.
    pub accel_cg: Vec<f64>,
    /// Vertical acceleration PSD at the seat, (m/s²)²/Hz.
    pub accel_seat: Vec<f64>,
    /// Pitch acceleration PSD, (rad/s²)²/Hz.
    pub pitch_accel: Vec<f64>,
    /// Suspension deflection PSD per axle, m²/Hz.
    pub deflection: Vec<Vec<f64>>,
    /// Tyre force PSD per axle, N²/Hz.
    pub tyre_force: Vec<Vec<f64>>,
    /// Static tyre load per axle, N.
    pub static_load: Vec<f64>,
    /// The RMS values.
    pub rms: RandomRms,
    /// Modes whose resonance the grid cannot resolve (half-power width below
    /// [`MIN_POINTS_PER_PEAK`] grid steps): their share of the RMS values is not converged.
    pub warnings: Vec<String>,
}

/// Damping ratios below this count as no damping: the random response diverges.
pub const UNDAMPED_ZETA: f64 = 1e-6;

/// A resonance narrower than this many grid steps (half-power width `2 ζ f`) is not resolved.
pub const MIN_POINTS_PER_PEAK: f64 = 4.0;

/// Checks the modes of `model` against a log-spaced grid of `points` over `lo..hi` Hz: an
/// undamped one in the band is an error, one too sharp for the grid a warning.
fn resonances(
    model: &impl LinearModel,
    lo: f64,
    hi: f64,
    points: usize,
) -> Result<Vec<String>, ModalError> {
    let Some(eigenvalues) = model.matrices().eigenvalues() else {
        return Err(ModalError::NoConvergence {
            problem: "damped (state matrix)",
        });
    };
    let step = (hi / lo).ln() / (points - 1) as f64; // relative grid step
    let mut warnings = Vec::new();
    for l in eigenvalues.iter().filter(|l| l.im > 0.0) {
        let f = l.norm() / (2.0 * PI);
        if !(f >= lo && f <= hi) {
            continue;
        }
        let zeta = (-l.re / l.norm()).max(0.0);
        if zeta < UNDAMPED_ZETA {
            return Err(ModalError::Undamped {
                f_hz: f,
                zeta,
                band: (lo, hi),
            });
        }
        if 2.0 * zeta < MIN_POINTS_PER_PEAK * step {
            warnings.push(format!(
                "the mode at {} Hz (damping ratio {}) has a resonance {} Hz wide, under {MIN_POINTS_PER_PEAK} steps of the frequency grid ({} Hz there): the random response's RMS values are not converged (raise the grid's points or the damping)",
                halfcar_core::error::Num::sig(f, 4),
                halfcar_core::error::Num::sig(zeta, 2),
                halfcar_core::error::Num::sig(2.0 * zeta * f, 2),
                halfcar_core::error::Num::sig(step * f, 2)
            ));
        }
    }
    Ok(warnings)
}

impl RandomResponse {
    /// The PSD of `channel` (its unit² per Hz); `None` for a channel a random response does not
    /// have (time, the wheels, the road) and for an axle beyond the vehicle's.
    ///
    /// ```
    /// # use halfcar_core::{Channel, RuntimeModel, road::{RoadClass, RoadPsd}};
    /// # use halfcar_modal::{random_response, RandomOptions};
    /// # let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    /// let r = random_response(&car, &RoadPsd::class(RoadClass::C), &RandomOptions::default()).unwrap();
    /// assert_eq!(r.psd(Channel::SeatAccel), Some(r.accel_seat.as_slice()));
    /// assert_eq!(r.psd(Channel::Deflection(1)), Some(r.deflection[1].as_slice()));
    /// assert_eq!(r.psd(Channel::Wheel(0)), None);
    /// ```
    pub fn psd(&self, channel: Channel) -> Option<&[f64]> {
        match channel {
            Channel::Bounce => Some(&self.bounce),
            Channel::Pitch => Some(&self.pitch),
            Channel::BounceAccel => Some(&self.accel_cg),
            Channel::SeatAccel => Some(&self.accel_seat),
            Channel::PitchAccel => Some(&self.pitch_accel),
            Channel::Deflection(i) => self.deflection.get(i).map(Vec::as_slice),
            Channel::TyreForce(i) => self.tyre_force.get(i).map(Vec::as_slice),
            Channel::Time | Channel::Wheel(_) | Channel::Road(_) => None,
        }
    }

    /// Mean square of a PSD on this response's grid.
    pub fn mean_square(&self, psd: &[f64]) -> f64 {
        trapezoid(&self.f_hz, psd)
    }

    /// The relative standard deviation of the RMS of a record `duration` s long of a Gaussian
    /// process with one-sided PSD `psd` (on this grid): the mean square estimated from a record of
    /// length T has variance `(1/T) ∫ G(f)² df`, and the RMS half its relative spread. A sum of
    /// harmonics with fixed amplitudes (the generated roads) scatters less.
    ///
    /// ```
    /// # use halfcar_core::{RuntimeModel, road::{RoadClass, RoadPsd}};
    /// # use halfcar_modal::{random_response, RandomOptions};
    /// # let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    /// let r = random_response(&car, &RoadPsd::class(RoadClass::C), &RandomOptions::default()).unwrap();
    /// let short = r.rms_spread(&r.accel_seat, 10.0);
    /// assert!((r.rms_spread(&r.accel_seat, 40.0) - short / 2.0).abs() < 1e-12);
    /// ```
    pub fn rms_spread(&self, psd: &[f64], duration: f64) -> f64 {
        rms_spread(&self.f_hz, psd, duration)
    }
}

/// The relative 1 σ spread of the RMS of a record `duration` s long of a Gaussian process of
/// one-sided PSD `psd` on the grid `f_hz` (see [`RandomResponse::rms_spread`]).
pub(crate) fn rms_spread(f_hz: &[f64], psd: &[f64], duration: f64) -> f64 {
    let ms = trapezoid(f_hz, psd);
    let sq: Vec<f64> = psd.iter().map(|g| g * g).collect();
    0.5 * (trapezoid(f_hz, &sq) / duration).sqrt() / ms
}

/// The band of a random response: its log-spaced grid over the road's band at the speed (Hz),
/// and the road PSD in time under the front wheel on it (m²/Hz). What [`random_response`] and the
/// damping optimiser's RMS objectives both integrate over.
#[derive(Clone, Debug)]
pub(crate) struct Band {
    /// The validated road.
    pub road: RoadPsd,
    /// Speed, m/s.
    pub speed: f64,
    /// Seat, m ahead of the centre of gravity.
    pub seat: f64,
    /// Frequencies, Hz.
    pub f_hz: Vec<f64>,
    /// Road PSD in time, m²/Hz.
    pub g: Vec<f64>,
}

impl Band {
    /// Checks `options` and `road` and lays out the grid.
    pub fn new(road: &RoadPsd, options: &RandomOptions) -> Result<Band, ModalError> {
        let v = positive("speed", options.speed, "m/s")?;
        if !options.seat.is_finite() {
            let allowed = "finite, m ahead of the centre of gravity";
            return Err(OutOfRange::new("seat", options.seat, allowed).into());
        }
        count_in("points", options.points, 16, 100_000)?;
        let road = road.validated()?;
        let f_hz = FrfOptions {
            speed: v,
            f_min_hz: road.n_min * v,
            f_max_hz: road.n_max * v,
            points: options.points,
        }
        .grid()?;
        let g = f_hz.iter().map(|&f| road.temporal(f, v)).collect();
        Ok(Band {
            road,
            speed: v,
            seat: options.seat,
            f_hz,
            g,
        })
    }

    /// `(lo, hi)`, Hz.
    pub fn limits(&self) -> (f64, f64) {
        (self.f_hz[0], self.f_hz[self.f_hz.len() - 1])
    }

    /// The PSD of `channel` (its unit² per Hz) on this band; `None` for a channel `frf` has
    /// no value of ([`response_at`]).
    pub fn psd(&self, frf: &Frf, channel: Channel) -> Option<Vec<f64>> {
        (0..self.f_hz.len())
            .map(|k| Some(response_at(channel, frf, k, self.seat)?.norm_sqr() * self.g[k]))
            .collect()
    }
}

/// `|Wk(f)|²` on a grid, Hz.
pub(crate) fn wk_gain(f_hz: &[f64]) -> Vec<f64> {
    f_hz.iter().map(|&f| WK.magnitude(f).powi(2)).collect()
}

/// The complex value of `channel` at grid point `k` of `frf`, the seat `seat` m ahead of the
/// CG; `None` for the channels a frequency response has no value of (time, the wheels, the
/// road).
#[inline]
pub(crate) fn response_at(
    channel: Channel,
    frf: &Frf,
    k: usize,
    seat: f64,
) -> Option<Complex<f64>> {
    let w2 = || (2.0 * PI * frf.f_hz[k]).powi(2);
    match channel {
        Channel::SeatAccel => Some((frf.bounce[k] + frf.pitch[k] * seat) * w2()),
        Channel::PitchAccel => Some(frf.pitch[k] * w2()),
        c => frf.values(c).map(|v| v[k]),
    }
}

/// The complex value of `channel` in the response `x` that `solver` gave at `w` rad/s, the road
/// under the wheels `road` (none for a derivative by the damping: the road does not move with
/// it), the seat `seat` m ahead of the CG: the same numbers as [`response_at`] reads from a
/// [`Frf`], and the wheels' and the road's too. Time has none: the RMS objectives
/// (`reads_of`) never ask for it.
#[inline]
pub(crate) fn state_response(
    channel: Channel,
    x: &[Complex<f64>],
    road: Option<&[Complex<f64>]>,
    w: f64,
    solver: &Solver,
    seat: f64,
) -> Complex<f64> {
    let road_at = |i: usize| road.map_or(Complex::from(0.0), |d| d[i]);
    match channel {
        Channel::Bounce => x[0],
        Channel::Pitch => x[1],
        Channel::Wheel(i) => x[2 + i],
        Channel::BounceAccel => acceleration(x, w),
        Channel::SeatAccel => (x[0] + x[1] * seat) * w.powi(2),
        Channel::PitchAccel => x[1] * w.powi(2),
        Channel::Deflection(i) => deflection(x, solver.positions[i], i),
        Channel::TyreForce(i) => tyre_force(x, road_at(i), solver.kw[i], i),
        Channel::Road(i) => road_at(i),
        Channel::Time => unreachable!("time is no response of a frequency sweep"),
    }
}

/// The random response of `model` on a road of PSD `road` at `options.speed`.
pub fn random_response(
    model: &impl LinearModel,
    road: &RoadPsd,
    options: &RandomOptions,
) -> Result<RandomResponse, ModalError> {
    let band = Band::new(road, options)?;
    let (lo, hi) = band.limits();
    let warnings = resonances(model, lo, hi, options.points)?;
    let frf = frequency_response_at(&model.matrices(), model.positions(), band.speed, &band.f_hz)?;
    let psd_of = |c: Channel| {
        band.psd(&frf, c)
            .expect("a frequency response has the hull's channels and every axle's")
    };
    let f_hz = &band.f_hz;
    let bounce = psd_of(Channel::Bounce);
    let pitch = psd_of(Channel::Pitch);
    let accel_cg = psd_of(Channel::BounceAccel);
    let accel_seat = psd_of(Channel::SeatAccel);
    let pitch_accel = psd_of(Channel::PitchAccel);
    let axles = model.axles();
    let deflection: Vec<Vec<f64>> = (0..axles).map(|i| psd_of(Channel::Deflection(i))).collect();
    let tyre_force: Vec<Vec<f64>> = (0..axles).map(|i| psd_of(Channel::TyreForce(i))).collect();
    let weighted = |psd: &[f64], gain: &[f64]| -> f64 {
        let y: Vec<f64> = psd.iter().zip(gain).map(|(p, w)| p * w).collect();
        trapezoid(f_hz, &y)
    };
    let rms = |psd: &[f64]| trapezoid(f_hz, psd).sqrt();
    let wk2 = wk_gain(f_hz);
    let we2: Vec<f64> = f_hz.iter().map(|&f| WE.magnitude(f).powi(2)).collect();
    let static_load = static_loads(model.positions(), &model.params(), GRAVITY);
    let accel_seat_wk = weighted(&accel_seat, &wk2).sqrt();
    let pitch_accel_we = weighted(&pitch_accel, &we2).sqrt();
    let tyre_rms: Vec<f64> = tyre_force.iter().map(|p| rms(p)).collect();
    let rms = RandomRms {
        bounce: rms(&bounce),
        pitch: rms(&pitch),
        accel_cg: rms(&accel_cg),
        accel_seat: rms(&accel_seat),
        pitch_accel: rms(&pitch_accel),
        accel_cg_wk: weighted(&accel_cg, &wk2).sqrt(),
        accel_seat_wk,
        pitch_accel_we,
        seat_total: (accel_seat_wk.powi(2) + (PITCH_FACTOR * pitch_accel_we).powi(2)).sqrt(),
        absorbed_power_seat: absorbed_power_of_psd(f_hz, &accel_seat),
        absorbed_power_cg: absorbed_power_of_psd(f_hz, &accel_cg),
        deflection: deflection.iter().map(|p| rms(p)).collect(),
        tyre_load_ratio: tyre_rms
            .iter()
            .zip(&static_load)
            .map(|(f, p)| f / p)
            .collect(),
        tyre_force: tyre_rms,
    };
    Ok(RandomResponse {
        speed: band.speed,
        seat: band.seat,
        road_psd: band.road,
        f_hz: band.f_hz.clone(),
        road: band.g.clone(),
        bounce,
        pitch,
        accel_cg,
        accel_seat,
        pitch_accel,
        deflection,
        tyre_force,
        static_load,
        rms,
        warnings,
    })
}
