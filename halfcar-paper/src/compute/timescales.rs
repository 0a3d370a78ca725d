//! The time scales that explain the speed sweep: each layout's hull pitch and bounce periods (from
//! halfcar-modal), the time the nose-up swing from the front wheel alone takes to peak, and the
//! delays `(l_1 - l_i)/v` of the road input.

use halfcar_core::cases::Case;
use halfcar_core::{Channel, LinearModel, Method, Metrics, PaperLayout, simulate};
use halfcar_modal::{damped_modes, undamped_modes};
use serde::Serialize;

use crate::error::PaperError;

/// Speed of the front-wheel-only run, km/h: slow enough that no other wheel meets the step within
/// [`FRONT_ONLY_WINDOW`].
pub const FRONT_ONLY_SPEED_KMH: f64 = 0.01;
/// How long the front-wheel-only run follows the swing after the front wheel meets the step, s.
pub const FRONT_ONLY_WINDOW: f64 = 5.0;

/// Periods of one Table 1 layout.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Timescales {
    /// Which layout (serialised as its name).
    pub vehicle: PaperLayout,
    /// Position of the front axle `l_1`, m.
    pub front_axle: f64,
    /// Wheelbase `l_1 - l_N`, m.
    pub wheelbase: f64,
    /// Undamped natural frequency of the hull-pitch mode, Hz.
    pub pitch_frequency_hz: f64,
    /// Its period `1/f`, s.
    pub pitch_period: f64,
    /// Damped frequency of the pitch mode, Hz.
    pub pitch_damped_frequency_hz: f64,
    /// Damping ratio of the pitch mode.
    pub pitch_damping_ratio: f64,
    /// Undamped natural frequency of the hull-bounce mode, Hz.
    pub bounce_frequency_hz: f64,
    /// Damping ratio of the bounce mode.
    pub bounce_damping_ratio: f64,
    /// The speed at which the wheelbase delay is half the undamped pitch period,
    /// `2 (l_1 - l_N) f_pitch`, km/h (the usual rule of thumb for the worst pitch).
    pub half_period_speed_kmh: f64,
    /// Largest pitch when only the front wheel has met the step, rad (nose up).
    pub front_swing_peak: f64,
    /// How long after the front wheel meets the step that swing peaks, s.
    pub front_swing_time: f64,
    /// Position of the first axle behind the centre of gravity (`l < 0`), m: the first wheel
    /// whose step pulls the nose down.
    pub first_rear_axle: f64,
    /// The speed at which that wheel meets the step just as the front wheel's swing peaks,
    /// `(l_1 - l_r) / front_swing_time`, km/h. Above it the nose-down input cuts the swing.
    pub cut_speed_kmh: f64,
}

impl Timescales {
    /// The wheelbase delay at `speed` m/s, s.
    pub fn delay(&self, speed: f64) -> f64 {
        self.wheelbase / speed
    }
}

/// The time scales of the Table 1 layout `vehicle`; the front-wheel swing by RK4 at `dt` s.
pub fn timescales(vehicle: PaperLayout, dt: f64) -> Result<Timescales, PaperError> {
    let v = vehicle.vehicle();
    of_model(vehicle, &v, dt)
}

fn of_model<M: LinearModel>(
    vehicle: PaperLayout,
    model: &M,
    dt: f64,
) -> Result<Timescales, PaperError> {
    let l = model.positions();
    let wheelbase = l[0] - l[l.len() - 1];
    // The hull modes are the two whose kinetic energy sits most in pitch and in bounce.
    let undamped = undamped_modes(model)?;
    let hull = |share: fn(&halfcar_modal::EnergyFractions) -> f64| {
        undamped
            .iter()
            .max_by(|a, b| share(&a.energy).total_cmp(&share(&b.energy)))
            .expect("a model has modes")
    };
    let pitch = hull(|e| e.pitch);
    let bounce = hull(|e| e.bounce);
    let damped = damped_modes(model)?;
    let damped_hull = |share: fn(&halfcar_modal::EnergyFractions) -> f64| {
        damped
            .pairs
            .iter()
            .max_by(|a, b| share(&a.energy).total_cmp(&share(&b.energy)))
    };
    let dp = damped_hull(|e| e.pitch);
    let db = damped_hull(|e| e.bounce);
    let case = Case {
        layout: vehicle,
        speed: halfcar_core::from_kmh(FRONT_ONLY_SPEED_KMH),
    };
    let mut opts = case.options(Method::Rk4, dt);
    opts.t_end = halfcar_core::cases::PAPER_STEP_TIME + FRONT_ONLY_WINDOW;
    let mut front = Metrics::default();
    simulate(model, &case.road(), &opts, &mut front)?;
    let swing = front.channel(Channel::Pitch).expect("pitch is a channel");
    let first_rear_axle = l
        .iter()
        .copied()
        .find(|&x| x < 0.0)
        .unwrap_or(l[l.len() - 1]);
    let front_swing_time = swing.t_max - halfcar_core::cases::PAPER_STEP_TIME;
    Ok(Timescales {
        vehicle,
        front_axle: l[0],
        wheelbase,
        pitch_frequency_hz: pitch.frequency_hz,
        pitch_period: 1.0 / pitch.frequency_hz,
        pitch_damped_frequency_hz: dp.map_or(f64::NAN, |m| m.damped_frequency_hz),
        pitch_damping_ratio: dp.map_or(f64::NAN, |m| m.damping_ratio),
        bounce_frequency_hz: bounce.frequency_hz,
        bounce_damping_ratio: db.map_or(f64::NAN, |m| m.damping_ratio),
        half_period_speed_kmh: 2.0 * wheelbase * pitch.frequency_hz * 3.6,
        front_swing_peak: swing.max,
        front_swing_time,
        first_rear_axle,
        cut_speed_kmh: (l[0] - first_rear_axle) / front_swing_time * 3.6,
    })
}
