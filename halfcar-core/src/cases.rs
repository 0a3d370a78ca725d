//! The paper's reference problems: three layouts of Table 1 at three speeds, over its step.
//! Tests, benchmarks and `halfcar paper` all start from these.

use crate::integrate::{Method, SimOptions};
use crate::presets::PaperLayout;
use crate::road::Step;

/// The paper's step height, m (eq. 5).
pub const PAPER_STEP_HEIGHT: f64 = 0.1;
/// Time at which the front wheel meets the paper's step, s (eq. 5).
pub const PAPER_STEP_TIME: f64 = 1.0;
/// The speeds of Figures 1-6, km/h, in [`PaperSpeed::ALL`] order.
pub const PAPER_SPEEDS_KMH: [f64; 3] = [10.0, 40.0, 60.0];

/// One of the three speeds of Figures 1-6. With [`PaperLayout`] it indexes the nine cases, so a
/// case is found by two enums, never by comparing speeds.
///
/// ```
/// use halfcar_core::cases::PaperSpeed;
/// assert_eq!(PaperSpeed::ALL.map(PaperSpeed::kmh), [10.0, 40.0, 60.0]);
/// assert_eq!(PaperSpeed::Kmh40.index(), 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PaperSpeed {
    /// 10 km/h (Figures 1 and 2).
    Kmh10,
    /// 40 km/h (Figures 3 and 4).
    Kmh40,
    /// 60 km/h (Figures 5 and 6).
    Kmh60,
}

impl PaperSpeed {
    /// The three speeds, slowest first.
    pub const ALL: [PaperSpeed; 3] = [PaperSpeed::Kmh10, PaperSpeed::Kmh40, PaperSpeed::Kmh60];

    /// Position in [`PaperSpeed::ALL`] (and in [`PAPER_SPEEDS_KMH`]).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The speed, km/h, as the paper's figures and tables name it.
    pub const fn kmh(self) -> f64 {
        PAPER_SPEEDS_KMH[self.index()]
    }

    /// The speed, m/s, as the library takes it.
    ///
    /// ```
    /// use halfcar_core::{cases::PaperSpeed, from_kmh};
    /// assert_eq!(PaperSpeed::Kmh40.speed(), from_kmh(40.0));
    /// ```
    pub const fn speed(self) -> f64 {
        crate::from_kmh(self.kmh())
    }
}

/// A layout of Table 1 at some speed over the paper's step: one of the nine cases
/// ([`Case::paper`]), or any other speed (the sweep).
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Which layout.
    pub layout: PaperLayout,
    /// Speed, m/s.
    pub speed: f64,
}

impl Case {
    /// One of the paper's nine cases.
    ///
    /// ```
    /// use halfcar_core::{PaperLayout, cases::{Case, PaperSpeed}, from_kmh, units::report_kmh};
    /// let c = Case::paper(PaperLayout::SixBySix, PaperSpeed::Kmh60);
    /// assert_eq!((c.layout.name(), c.speed), ("6x6", from_kmh(60.0)));
    /// assert_eq!(report_kmh(c.speed), 60.0); // as the paper names it
    /// ```
    pub const fn paper(layout: PaperLayout, speed: PaperSpeed) -> Case {
        Case {
            layout,
            speed: speed.speed(),
        }
    }

    /// Axle positions, m.
    pub fn positions(&self) -> &'static [f64] {
        self.layout.positions()
    }

    /// The step of height `PAPER_STEP_HEIGHT` met by the front wheel at `PAPER_STEP_TIME`.
    pub fn road(&self) -> Step {
        self.road_of_height(PAPER_STEP_HEIGHT)
    }

    /// The paper's step with another height, m.
    pub fn road_of_height(&self, h: f64) -> Step {
        Step::builder()
            .height(h)
            .at_time(PAPER_STEP_TIME, self.speed)
            .expect("finite step")
    }

    /// The paper's run, 0 to 10 s at `dt` s, by `method`.
    pub fn options(&self, method: Method, dt: f64) -> SimOptions {
        SimOptions {
            speed: self.speed,
            t_end: 10.0,
            dt,
            method,
            ..SimOptions::default()
        }
    }
}

/// The nine cases of Figures 1-6: each layout at each speed, layout by layout.
///
/// ```
/// use halfcar_core::{PaperLayout, from_kmh};
/// let cases = halfcar_core::cases::paper_cases();
/// assert_eq!(cases.len(), 9);
/// assert_eq!((cases[0].layout, cases[0].speed), (PaperLayout::FourByFour, from_kmh(10.0)));
/// ```
pub fn paper_cases() -> Vec<Case> {
    PaperLayout::ALL
        .iter()
        .flat_map(|&layout| {
            PaperSpeed::ALL
                .iter()
                .map(move |&speed| Case::paper(layout, speed))
        })
        .collect()
}
