//! Where a road feature (step, ramp, bump, pothole) starts: at a distance of front-wheel travel
//! or at the time the front wheel meets it, the `x=` and `t=` of a road spec; and the two
//! finishing calls every feature builder shares.

use super::RoadError;
use crate::check::{OutOfRange, finite, positive};
use crate::error::Num;

/// Where the front wheel meets a road feature, as a road spec's `x=` or `t=` gives it.
///
/// ```
/// use halfcar_core::road::Placement;
/// assert_eq!(Placement::Time(1.0).distance(10.0), Ok(10.0)); // met at t = 1 s at 10 m/s
/// assert_eq!(Placement::Distance(30.0).distance(10.0), Ok(30.0)); // any speed
/// assert!(Placement::Time(1e308).distance(10.0).is_err()); // speed·t overflows
/// assert!(Placement::Time(1.0).distance(0.0).is_err()); // no speed, no place in time
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Placement {
    /// At `x` m of front-wheel travel from the start.
    Distance(f64),
    /// Met by the front wheel at `t` s: `x = speed · t` (the paper's "met at t = 1 s", at any
    /// speed).
    Time(f64),
}

impl Placement {
    /// The start, m of front-wheel travel, for a vehicle at `speed` m/s (read only by
    /// [`Placement::Time`]).
    ///
    /// Refuses a non-finite `x` or `t`, a `t` at a speed that is not finite and > 0, and a `t`
    /// whose `speed · t` is not finite, as the road spec's `x` or `t`.
    pub fn distance(self, speed: f64) -> Result<f64, RoadError> {
        match self {
            Placement::Distance(x) => Ok(finite("x", x, "m")?),
            Placement::Time(t) => {
                let t = finite("t", t, "s")?;
                // A time places nothing at a speed of 0 (every time would be the start) or at a
                // negative or non-finite one: refused rather than put at a wrong distance.
                let speed = positive("speed", speed, "m/s")?;
                let x = speed * t;
                if !x.is_finite() {
                    let allowed = format!(
                        "finite, with speed·t finite (here speed = {} m/s)",
                        Num(speed)
                    );
                    return Err(OutOfRange::new("t", t, allowed).into());
                }
                Ok(x)
            }
        }
    }
}

/// `at_distance`, `at_time` and `at` for a feature builder with `check(&self)` (validates the
/// shape) and `build(self, x0)` (the road starting at `x0` m): one placement code path for every
/// feature and for the road spec.
macro_rules! placed {
    ($builder:ty => $road:ty) => {
        impl $builder {
            /// The feature starting at `x` m of front-wheel travel (finite).
            pub fn at_distance(self, x: f64) -> Result<$road, $crate::road::RoadError> {
                self.at($crate::road::Placement::Distance(x), 0.0)
            }

            /// The feature met by the front wheel at `t` s by a vehicle at `speed` m/s: the
            /// same road as `at_distance(speed * t)`, placed as a spec's `t=` places it.
            pub fn at_time(self, t: f64, speed: f64) -> Result<$road, $crate::road::RoadError> {
                self.at($crate::road::Placement::Time(t), speed)
            }

            /// The feature placed by `at` for a vehicle at `speed` m/s (which only
            /// [`Placement::Time`](crate::road::Placement::Time) reads).
            pub fn at(
                self,
                at: $crate::road::Placement,
                speed: f64,
            ) -> Result<$road, $crate::road::RoadError> {
                // The shape first, so that a bad height or length is reported before a bad
                // placement, as the spec's defaults-then-keys order has it.
                self.check()?;
                let x0 = at.distance(speed)?;
                Ok(self.build(x0))
            }
        }
    };
}
pub(super) use placed;

/// The builder of a feature that is one height over one length from where it starts (a ramp, a
/// half-sine or a cosine bump: `struct { height, length, at: [x0, x0 + length] }`), with the
/// road spec's defaults, its two setters and its placement ([`placed!`]): one builder for the
/// three shapes.
macro_rules! height_over_length {
    (
        $road:ident, $builder:ident, spec $spec:literal, length $length:literal,
        height: $height_doc:literal
    ) => {
        #[doc = concat!("The shape of a [`", stringify!($road), "`] before it is placed; ",
            "defaults are the road spec's (`", $spec, "`: `h = 0.1` m, `length = ",
            stringify!($length), "` m).")]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[must_use = "a builder makes no road until `at_distance`, `at_time` or `at`"]
        pub struct $builder {
            height: f64,
            length: f64,
        }

        impl Default for $builder {
            fn default() -> Self {
                $builder {
                    height: 0.1,
                    length: $length,
                }
            }
        }

        impl $road {
            /// One of the spec's defaults, to set and then place.
            pub fn builder() -> $builder {
                $builder::default()
            }
        }

        impl $builder {
            #[doc = $height_doc]
            pub fn height(mut self, height: f64) -> Self {
                self.height = height;
                self
            }

            /// Length along the road, m (finite, > 0).
            pub fn length(mut self, length: f64) -> Self {
                self.length = length;
                self
            }

            pub(in crate::road) fn check(&self) -> Result<(), $crate::road::RoadError> {
                $crate::check::finite("h", self.height, "m")?;
                $crate::check::positive("length", self.length, "m")?;
                Ok(())
            }

            fn build(self, x0: f64) -> $road {
                $road {
                    height: self.height,
                    length: self.length,
                    at: [x0, x0 + self.length],
                }
            }
        }
        $crate::road::place::placed!($builder => $road);
    };
}
pub(super) use height_over_length;
