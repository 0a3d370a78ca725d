//! The NRMM shock measure of one run, as an [`Observer`]: the vertical acceleration at the
//! driver's seat, `bounce_accel + x_seat · pitch_accel` at each output sample, low-passed by the
//! 4th-order [`Butterworth`] (30 Hz in NRMM and in Project Chrono's
//! `ChISO2631_Shock_SeatCushionLogger::GetLegacyAz`), and its largest positive value in g.

use super::butterworth::{Butterworth, FilterError};
use super::holding::GRAVITY;
use crate::response::{Observer, Sample};

/// The largest filtered seat acceleration of a run and when it came.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ShockPeak {
    /// Largest positive filtered vertical acceleration at the seat, in g (9.80665 m/s²); 0
    /// when it never rose above 0.
    pub peak_g: f64,
    /// Time of that sample, s (`None` when the peak is the 0 of rest).
    pub t: Option<f64>,
}

/// Follows the filtered seat acceleration of a run, sample by sample, and keeps its largest
/// positive value. Only output samples count (the filter's sampling step is the run's `dt`);
/// states between them ([`Observer::observe_between`]) do not.
///
/// ```
/// use halfcar_core::ride::ShockMeter;
/// use halfcar_core::{simulate, from_kmh, Paper8x8, SimOptions, road::HalfSineBump};
/// let bump = HalfSineBump::builder().height(0.1).length(0.2).at_distance(1.0).unwrap();
/// let opts = SimOptions { speed: from_kmh(30.0), t_end: 3.0, ..SimOptions::default() };
/// let mut meter = ShockMeter::new(1.2, 30.0, opts.dt).unwrap();
/// simulate(&Paper8x8::paper(), &bump, &opts, &mut meter).unwrap();
/// let peak = meter.peak();
/// assert!(peak.peak_g > 0.1 && peak.t.unwrap() > 1.0 / from_kmh(30.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ShockMeter {
    seat: f64,
    filter: Butterworth,
    peak: ShockPeak,
}

impl ShockMeter {
    /// A meter for a seat `seat` m ahead of the centre of gravity, filtering at `cutoff_hz` Hz
    /// for samples every `dt` s (the run's output step); refused as [`Butterworth::low_pass`]
    /// refuses.
    pub fn new(seat: f64, cutoff_hz: f64, dt: f64) -> Result<Self, FilterError> {
        Ok(ShockMeter {
            seat,
            filter: Butterworth::low_pass(cutoff_hz, dt)?,
            peak: ShockPeak {
                peak_g: 0.0,
                t: None,
            },
        })
    }

    /// The peak so far.
    pub fn peak(&self) -> ShockPeak {
        self.peak
    }
}

impl Observer for ShockMeter {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        let g = self.filter.step(s.accel_at(self.seat)) / GRAVITY;
        if g > self.peak.peak_g {
            self.peak = ShockPeak {
                peak_g: g,
                t: Some(s.t),
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A recorded seat acceleration filtered apart gives the meter's peak and its time.
    #[test]
    fn the_peak_is_the_largest_filtered_seat_acceleration() {
        use crate::road::HalfSineBump;
        use crate::{Channel, Paper4x4, SimOptions, from_kmh, record, simulate};
        let bump = HalfSineBump::builder()
            .height(0.05)
            .length(0.3)
            .at_distance(2.0)
            .unwrap();
        let opts = SimOptions {
            speed: from_kmh(40.0),
            t_end: 2.0,
            ..SimOptions::default()
        };
        let car = Paper4x4::paper();
        let seat = -0.7;
        let mut meter = ShockMeter::new(seat, 30.0, opts.dt).unwrap();
        simulate(&car, &bump, &opts, &mut meter).unwrap();
        let r = record(&car, &bump, &opts).unwrap();
        let (zb, th) = (
            r.channel(Channel::BounceAccel).unwrap(),
            r.channel(Channel::PitchAccel).unwrap(),
        );
        let mut f = Butterworth::low_pass(30.0, opts.dt).unwrap();
        let (mut best, mut at) = (0.0, None);
        for (k, (a, p)) in zb.iter().zip(th).enumerate() {
            let y = f.step(a + seat * p) / 9.80665;
            if y > best {
                (best, at) = (y, Some(r.channel(Channel::Time).unwrap()[k]));
            }
        }
        assert!(best > 0.01);
        assert_eq!(
            meter.peak(),
            ShockPeak {
                peak_g: best,
                t: at
            }
        );
    }
}
