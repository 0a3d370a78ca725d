//! The paper's reference problems: three layouts of Table 1 at three speeds, over its step.
//! Tests, benchmarks and `halfcar paper` all start from these.

use crate::integrate::{Method, SimOptions};
use crate::road::Step;

/// The paper's step height, m (eq. 5).
pub const PAPER_STEP_HEIGHT: f64 = 0.1;
/// Time at which the front wheel meets the paper's step, s (eq. 5).
pub const PAPER_STEP_TIME: f64 = 1.0;
/// The speeds of Figures 1-6, km/h.
pub const PAPER_SPEEDS_KMH: [f64; 3] = [10.0, 40.0, 60.0];

/// Axle positions of the Table 1 layouts, m from the centre of gravity, front first.
///
/// ```
/// assert_eq!(halfcar_core::cases::layout("6x6"), Some(&[2.38, 0.0, -2.38][..]));
/// ```
pub fn layout(name: &str) -> Option<&'static [f64]> {
    match name {
        "4x4" => Some(&crate::Paper4x4::POSITIONS),
        "6x6" => Some(&crate::Paper6x6::POSITIONS),
        "8x8" => Some(&crate::Paper8x8::POSITIONS),
        _ => None,
    }
}

/// The layouts the paper compares, in its order.
pub const PAPER_LAYOUTS: [&str; 3] = ["4x4", "6x6", "8x8"];

/// One of the paper's nine cases.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Layout name (`4x4`, `6x6`, `8x8`).
    pub vehicle: &'static str,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

impl Case {
    /// Speed, m/s.
    pub fn speed(&self) -> f64 {
        crate::kmh(self.speed_kmh)
    }

    /// Axle positions, m.
    pub fn positions(&self) -> &'static [f64] {
        layout(self.vehicle).expect("paper layouts are known")
    }

    /// The step of height `PAPER_STEP_HEIGHT` met by the front wheel at `PAPER_STEP_TIME`.
    pub fn road(&self) -> Step {
        self.road_of_height(PAPER_STEP_HEIGHT)
    }

    /// The paper's step with another height, m.
    pub fn road_of_height(&self, h: f64) -> Step {
        Step::new(h, self.speed() * PAPER_STEP_TIME).expect("finite step")
    }

    /// The paper's run, 0 to 10 s at `dt` s, by `method`.
    pub fn options(&self, method: Method, dt: f64) -> SimOptions {
        SimOptions {
            speed: self.speed(),
            t_end: 10.0,
            dt,
            method,
            ..SimOptions::default()
        }
    }
}

/// The nine cases of Figures 1-6: each layout at each speed.
///
/// ```
/// let cases = halfcar_core::cases::paper_cases();
/// assert_eq!(cases.len(), 9);
/// assert_eq!((cases[0].vehicle, cases[0].speed_kmh), ("4x4", 10.0));
/// ```
pub fn paper_cases() -> Vec<Case> {
    PAPER_LAYOUTS
        .iter()
        .flat_map(|&vehicle| {
            PAPER_SPEEDS_KMH
                .iter()
                .map(move |&speed_kmh| Case { vehicle, speed_kmh })
        })
        .collect()
}
