//! Roads named in text, as the CLI and vehicle files give them: `step`, `step:h=0.05,t=2`,
//! `ramp:h=0.1,length=5,x=20`, `bump:h=0.08,length=1.5,t=1`.

use super::{HalfSineBump, Ramp, Road, RoadError, Step};

/// A road described by a kind and `key=value` parameters (SI units: m, s).
///
/// Every kind takes its position as `x=` (m of front-wheel travel) or `t=` (s: where the front
/// wheel is at that time, so the paper's "met at t = 1 s" holds at any speed); the default is
/// `t=1`. `step` takes `h` (m, default 0.1: the paper's); `ramp` and `bump` take `h` and
/// `length` (m).
///
/// ```
/// use halfcar_core::road::{Road, RoadSpec};
/// let spec: RoadSpec = "step".parse().unwrap();
/// let road = spec.build(10.0).unwrap(); // at 10 m/s
/// assert_eq!(road.breakpoints(), &[10.0]);
/// let bump: RoadSpec = "bump:h=0.05,length=2,x=30".parse().unwrap();
/// assert_eq!(bump.build(10.0).unwrap().breakpoints(), &[30.0, 32.0]);
/// assert!("step:height=1".parse::<RoadSpec>().is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RoadSpec {
    kind: Kind,
    h: f64,
    length: f64,
    at: At,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Step,
    Ramp,
    Bump,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum At {
    Distance(f64),
    Time(f64),
}

/// The kinds [`RoadSpec`] knows, for help texts and messages.
pub const ROAD_KINDS: &str = "step[:h=M,t=S|x=M], ramp[:h=M,length=M,t=S|x=M], bump[:h=M,length=M,t=S|x=M]";

impl core::str::FromStr for RoadSpec {
    type Err = RoadError;

    fn from_str(text: &str) -> Result<Self, RoadError> {
        let (kind_text, rest) = text.split_once(':').unwrap_or((text, ""));
        let kind = match kind_text.trim() {
            "step" => Kind::Step,
            "ramp" => Kind::Ramp,
            "bump" | "half-sine" => Kind::Bump,
            other => {
                return Err(RoadError {
                    field: format!("kind `{other}`"),
                    value: f64::NAN,
                    allowed: format!("one of {ROAD_KINDS}"),
                });
            }
        };
        let mut spec = RoadSpec {
            kind,
            h: 0.1,
            length: if kind == Kind::Ramp { 1.0 } else { 0.5 },
            at: At::Time(1.0),
        };
        for pair in rest.split(',').filter(|p| !p.trim().is_empty()) {
            let (key, value) = pair.split_once('=').ok_or_else(|| RoadError {
                field: format!("parameter `{pair}`"),
                value: f64::NAN,
                allowed: "key=value".into(),
            })?;
            let key = key.trim();
            let v: f64 = value.trim().parse().map_err(|_| RoadError {
                field: key.into(),
                value: f64::NAN,
                allowed: format!("a number (got `{}`)", value.trim()),
            })?;
            match key {
                "h" => spec.h = super::finite("h", v, "m")?,
                "length" if kind != Kind::Step => spec.length = super::positive("length", v, "m")?,
                "x" => spec.at = At::Distance(super::finite("x", v, "m")?),
                "t" => spec.at = At::Time(super::finite("t", v, "s")?),
                other => {
                    return Err(RoadError {
                        field: format!("parameter `{other}` of {kind_text}"),
                        value: v,
                        allowed: format!("one of {ROAD_KINDS}"),
                    });
                }
            }
        }
        Ok(spec)
    }
}

impl RoadSpec {
    /// The paper's input: a 0.1 m step met by the front wheel at t = 1 s.
    pub fn paper() -> Self {
        RoadSpec {
            kind: Kind::Step,
            h: 0.1,
            length: 0.5,
            at: At::Time(1.0),
        }
    }

    /// The road for a vehicle at `speed` m/s (which places features given by `t=`).
    pub fn build(&self, speed: f64) -> Result<Box<dyn Road>, RoadError> {
        let x0 = match self.at {
            At::Distance(x) => x,
            At::Time(t) => speed * t,
        };
        Ok(match self.kind {
            Kind::Step => Box::new(Step::new(self.h, x0)?),
            Kind::Ramp => Box::new(Ramp::new(self.h, self.length, x0)?),
            Kind::Bump => Box::new(HalfSineBump::new(self.h, self.length, x0)?),
        })
    }
}
