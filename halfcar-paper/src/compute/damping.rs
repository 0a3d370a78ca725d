//! A check of the paper's explanation of `more-axles-less-bounce` ("more dampers dissipate more
//! energy"): the 8x8 with the 4x4's total damping, and the 4x4 with the 8x8's, at the paper's
//! speeds. If the dampers explain the result, the 8x8 loses its advantage when it has no more
//! damping than the 4x4.

use halfcar_core::cases::{Case, PaperSpeed};
use halfcar_core::{
    Channel, LinearModel, Method, Metrics, Model, Paper4x4, Paper8x8, PaperLayout, SimError,
    simulate,
};
use rayon::prelude::*;
use serde::Serialize;

/// Peak bounce of the two re-damped layouts at one speed, m.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DampingPoint {
    /// Which of the paper's speeds (`speed_kmh` in JSON, in km/h as the paper names it).
    #[serde(rename = "speed_kmh", serialize_with = "as_kmh")]
    pub speed: PaperSpeed,
    /// Damping per axle of the 8x8 given the 4x4's total, N·s/m (Table 1's C_b · 2/4).
    pub cb_8x8: f64,
    /// Peak bounce of that 8x8, m.
    pub max_bounce_8x8_with_4x4_total: f64,
    /// Damping per axle of the 4x4 given the 8x8's total, N·s/m (Table 1's C_b · 4/2).
    pub cb_4x4: f64,
    /// Peak bounce of that 4x4, m.
    pub max_bounce_4x4_with_8x8_total: f64,
}

fn as_kmh<S: serde::Serializer>(speed: &PaperSpeed, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(speed.kmh())
}

/// Runs the two re-damped layouts at 10, 40 and 60 km/h by RK4 at `dt` s, 0 to 10 s.
pub fn equal_total_damping(dt: f64) -> Result<Vec<DampingPoint>, SimError> {
    PaperSpeed::ALL
        .par_iter()
        .map(|&speed| {
            let (car8, car4) = redamped();
            let (cb8, cb4) = (car8.params().cb[0], car4.params().cb[0]);
            Ok(DampingPoint {
                speed,
                cb_8x8: cb8,
                max_bounce_8x8_with_4x4_total: peak_bounce(
                    &car8,
                    PaperLayout::EightByEight,
                    speed,
                    dt,
                )?,
                cb_4x4: cb4,
                max_bounce_4x4_with_8x8_total: peak_bounce(
                    &car4,
                    PaperLayout::FourByFour,
                    speed,
                    dt,
                )?,
            })
        })
        .collect()
}

/// The 8x8 with the 4x4's total damping and the 4x4 with the 8x8's (Table 1's C_b · 2/4 and
/// · 4/2 per axle): the models of [`equal_total_damping`], which `Settings::validate` checks
/// the step against too.
pub(crate) fn redamped() -> (Paper8x8, Paper4x4) {
    let cb = Paper8x8::paper().params().cb[0];
    let mut car8 = Paper8x8::paper();
    car8.set_damping([cb * 2.0 / 4.0; 4])
        .expect("positive damping, one per axle");
    let mut car4 = Paper4x4::paper();
    car4.set_damping([cb * 4.0 / 2.0; 2])
        .expect("positive damping, one per axle");
    (car8, car4)
}

fn peak_bounce<M: LinearModel>(
    model: &M,
    layout: PaperLayout,
    speed: PaperSpeed,
    dt: f64,
) -> Result<f64, SimError> {
    let case = Case::paper(layout, speed);
    let mut m = Metrics::default();
    simulate(model, &case.road(), &case.options(Method::Rk4, dt), &mut m)?;
    Ok(m.channel(Channel::Bounce).expect("bounce is a channel").max)
}
