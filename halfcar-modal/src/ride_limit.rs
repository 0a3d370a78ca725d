//! The ride-limited speed per terrain roughness: the speed at which the absorbed power at a seat
//! reaches a limit (6 W in the US Army's ride tests) on random terrain, from a speed sweep of
//! the frequency-domain random response.
//!
//! Absorbed power is linear in the road PSD, so the sweep runs once on a PSD of unit band RMS and
//! every roughness scales it by its variance; each crossing is then refined by
//! [`ride_limited_speed`] on the same (cached) responses.

use std::collections::HashMap;

use halfcar_core::LinearModel;
use halfcar_core::ride::ride_limited_speed;
use halfcar_core::road::{RoadClass, RoadPsd};

use crate::error::ModalError;
#[cfg(feature = "serde")]
use crate::kmh_key;
use crate::random::{RandomOptions, random_response};

/// How a terrain's roughness is measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Roughness {
    /// RMS elevation after removing a centred moving average over `baseline` m (the field's
    /// measure: swells the vehicle follows are not roughness).
    Detrended {
        /// Length of the moving average, m.
        baseline: f64,
    },
    /// RMS elevation over every wavelength of the PSD's band.
    Band,
}

/// The sweep: where to look for the limit, and what counts as reaching it.
#[derive(Clone, Debug, PartialEq)]
pub struct RideLimitOptions {
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// Absorbed-power limit, W.
    pub limit_w: f64,
    /// What the roughness values measure.
    pub measure: Roughness,
    /// Speeds of the sweep, m/s, increasing.
    pub speeds: Vec<f64>,
    /// Frequency points of each random response.
    pub points: usize,
}

impl RideLimitOptions {
    /// The sweep speeds `from`, `from + step`, ... up to `to`, and `to` itself when the last
    /// whole step falls short of it ([`halfcar_core::grid::inclusive`]), in the unit they are
    /// given in: the CLI builds its km/h grid with it and sets the `speeds` field to that grid
    /// in m/s.
    ///
    /// ```
    /// use halfcar_core::from_kmh;
    /// use halfcar_modal::RideLimitOptions;
    /// assert_eq!(RideLimitOptions::speeds(1.0, 2.0, 0.5), [1.0, 1.5, 2.0]);
    /// assert_eq!(RideLimitOptions::speeds(12.0, 13.0, 100.0), [12.0, 13.0]);
    /// let m_s: Vec<f64> = RideLimitOptions::speeds(5.0, 150.0, 5.0).into_iter().map(from_kmh).collect();
    /// assert_eq!(m_s[1], from_kmh(10.0));
    /// ```
    pub fn speeds(from: f64, to: f64, step: f64) -> Vec<f64> {
        halfcar_core::grid::inclusive(from, to, step)
    }
}

/// One roughness and its ride-limited speed.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RideLimit {
    /// RMS roughness, cm, as [`RideLimitOptions::measure`] defines it.
    pub roughness_cm: f64,
    /// The same terrain's RMS height over the whole band, cm.
    pub band_rms_cm: f64,
    /// Gd(n0) of the terrain PSD, m³.
    pub gd_n0: f64,
    /// The ISO 8608 class whose range holds Gd(n0), if any.
    pub iso_class: Option<RoadClass>,
    /// Ride-limited speed, m/s (`speed_kmh` in km/h when serialised); `None` when the limit
    /// is not reached in the sweep.
    #[cfg_attr(
        feature = "serde",
        serde(rename = "speed_kmh", serialize_with = "kmh_key::option")
    )]
    pub speed: Option<f64>,
    /// Whether the limit is already exceeded at the sweep's lowest speed.
    pub below_sweep: bool,
    /// Stretches of the sweep above the ride-limited speed where the absorbed power falls back
    /// below the limit (wheelbase filtering), m/s: `(from, to)` sweep speeds (km/h when
    /// serialised).
    #[cfg_attr(feature = "serde", serde(serialize_with = "kmh_key::pairs"))]
    pub below_limit_again: Vec<(f64, f64)>,
}

/// What [`ride_limits`] finds.
#[derive(Clone, Debug, PartialEq)]
pub struct RideLimits {
    /// One entry per roughness, in the order given.
    pub limits: Vec<RideLimit>,
    /// Absorbed power at the seat per m² of band variance at each sweep speed, W/m².
    pub power_per_m2: Vec<f64>,
}

/// The ride-limited speed of `model` for each roughness of `roughness_cm` (cm, as
/// `options.measure` defines it), on terrain with the shape of `unit` (its `gd_n0` is rescaled
/// per roughness; the band and waviness stay).
///
/// ```
/// use halfcar_core::{Paper8x8, from_kmh, road::RoadPsd};
/// use halfcar_modal::{RideLimitOptions, Roughness, ride_limits};
/// let unit = RoadPsd::with_rms(1.0, 2.0, 0.011, 10.0).unwrap();
/// let options = RideLimitOptions {
///     seat: 0.0,
///     limit_w: 6.0,
///     measure: Roughness::Band,
///     speeds: RideLimitOptions::speeds(5.0, 150.0, 5.0).into_iter().map(from_kmh).collect(),
///     points: 600,
/// };
/// let r = ride_limits(&Paper8x8::paper(), &unit, &[5.0, 10.0], &options).unwrap();
/// // Rougher terrain limits the speed sooner.
/// let (v5, v10) = (r.limits[0].speed.unwrap(), r.limits[1].speed.unwrap());
/// assert!(v10 < v5, "{v10} {v5}");
/// ```
pub fn ride_limits<M: LinearModel>(
    model: &M,
    unit: &RoadPsd,
    roughness_cm: &[f64],
    options: &RideLimitOptions,
) -> Result<RideLimits, ModalError> {
    let speeds = &options.speeds;
    let limit = options.limit_w;
    // Keyed by the speed's bits: the bisection asks again for the sweep's own speeds.
    let mut cache: HashMap<u64, f64> = HashMap::new();
    let mut power = |speed: f64| -> Result<f64, ModalError> {
        if let Some(p) = cache.get(&speed.to_bits()) {
            return Ok(*p);
        }
        let r = random_response(
            model,
            unit,
            &RandomOptions {
                speed,
                seat: options.seat,
                points: options.points,
            },
        )?;
        cache.insert(speed.to_bits(), r.rms.absorbed_power_seat);
        Ok(r.rms.absorbed_power_seat)
    };
    let power_per_m2 = speeds
        .iter()
        .map(|&v| power(v))
        .collect::<Result<Vec<_>, _>>()?;
    // `unit` has a band RMS of `per_m` as measured.
    let per_m = match options.measure {
        Roughness::Band => 1.0,
        Roughness::Detrended { baseline } => unit.detrended_rms(baseline),
    };
    let mut limits = Vec::with_capacity(roughness_cm.len());
    for &cm in roughness_cm {
        let s2 = (cm / 100.0 / per_m).powi(2);
        let found = ride_limited_speed(|v| power(v).map(|p| p * s2), speeds, limit)?;
        let gd = unit.gd_n0 * s2;
        let psd = RoadPsd { gd_n0: gd, ..*unit };
        limits.push(RideLimit {
            roughness_cm: cm,
            band_rms_cm: 100.0 * s2.sqrt(),
            gd_n0: gd,
            iso_class: psd.nearest_class(),
            below_sweep: found.is_some() && found == speeds.first().copied(),
            below_limit_again: found.map_or_else(Vec::new, |v| {
                below_again(speeds, &power_per_m2, s2, limit, v)
            }),
            speed: found,
        });
    }
    Ok(RideLimits {
        limits,
        power_per_m2,
    })
}

/// The runs of sweep speeds above `from` whose power (`power_per_m2 · s2`) is below `limit`.
fn below_again(
    speeds: &[f64],
    power_per_m2: &[f64],
    s2: f64,
    limit: f64,
    from: f64,
) -> Vec<(f64, f64)> {
    let mut runs = Vec::new();
    let mut open: Option<(f64, f64)> = None;
    for (&v, &p) in speeds.iter().zip(power_per_m2) {
        if v <= from {
            continue;
        }
        if p * s2 < limit {
            open = Some(open.map_or((v, v), |(a, _)| (a, v)));
        } else if let Some(run) = open.take() {
            runs.push(run);
        }
    }
    runs.extend(open);
    runs
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::from_kmh;

    #[test]
    fn runs_below_the_limit_after_the_crossing_are_closed_at_the_sweep_end() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let p = [1.0, 7.0, 5.0, 5.0, 8.0, 4.0];
        assert_eq!(below_again(&v, &p, 1.0, 6.0, 1.8), [(3.0, 4.0), (6.0, 6.0)]);
        assert!(below_again(&v, &p, 1.0, 6.0, 6.0).is_empty());
    }

    /// At the speed found the absorbed power is the limit, and the same terrain named by either
    /// measure gives the same speed.
    #[test]
    fn the_limit_is_met_at_the_speed_found_by_either_measure() {
        let car = halfcar_core::Paper4x4::paper();
        let unit = RoadPsd::with_rms(1.0, 2.0, 0.011, 10.0).unwrap();
        let mut options = RideLimitOptions {
            seat: 1.0,
            limit_w: 6.0,
            measure: Roughness::Detrended { baseline: 10.0 },
            speeds: RideLimitOptions::speeds(2.0, 120.0, 2.0)
                .into_iter()
                .map(from_kmh)
                .collect(),
            points: 400,
        };
        let detrended = ride_limits(&car, &unit, &[3.0], &options).unwrap();
        let l = &detrended.limits[0];
        let v = l.speed.expect("3 cm limits the 4x4 below 120 km/h");
        assert!(!l.below_sweep && v > from_kmh(2.0));
        let at = random_response(
            &car,
            &RoadPsd {
                gd_n0: l.gd_n0,
                ..unit
            },
            &RandomOptions {
                speed: v,
                seat: 1.0,
                points: 400,
            },
        )
        .unwrap();
        assert!(
            (at.rms.absorbed_power_seat / 6.0 - 1.0).abs() < 1e-6,
            "{} W at {v} m/s",
            at.rms.absorbed_power_seat
        );
        options.measure = Roughness::Band;
        let band = ride_limits(&car, &unit, &[l.band_rms_cm], &options).unwrap();
        assert!((band.limits[0].speed.unwrap() - v).abs() < 1e-6 * v);
        assert_eq!(band.power_per_m2, detrended.power_per_m2);
    }

    #[test]
    fn the_speeds_end_at_the_end_asked_for() {
        assert_eq!(
            RideLimitOptions::speeds(1.0, 3.5, 1.0),
            [1.0, 2.0, 3.0, 3.5]
        );
        assert_eq!(RideLimitOptions::speeds(4.0, 80.0, 4.0).len(), 20);
    }
}
