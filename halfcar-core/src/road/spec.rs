//! Roads named in text, as the CLI and vehicle files give them: `step`, `step:h=0.05,t=2`,
//! `ramp:h=0.1,length=5,x=20`, `bump:h=0.08,length=1.5,t=1`, `cosine:h=0.1,length=2,x=30`,
//! `halfround:h=0.254,x=10`, `pothole:depth=0.1,length=0.8,edge=0.05,t=1`, `iso8608:C`,
//! `iso8608:gd=256e-6,w=2,seed=3`, `iso8608:rms=0.02`, `csv:profile.csv`.

use std::path::PathBuf;

use super::{
    CosineBump, CosineBumpBuilder, HalfRound, HalfRoundBuilder, HalfSineBump, HalfSineBumpBuilder,
    Iso8608Road, Placement, Pothole, PotholeBuilder, ProfileOptions, Ramp, RampBuilder, Road,
    RoadClass, RoadError, RoadPsd, Sampled, Step, StepBuilder, read_csv,
};
use crate::check::{non_negative, positive};

/// A road described by a kind and `key=value` parameters (SI units: m, s).
///
/// Every obstacle takes its position as `x=` (m of front-wheel travel) or `t=` (s: where the front
/// wheel is at that time, so the paper's "met at t = 1 s" holds at any speed); the default is
/// `t=1`. `step` takes `h` (m, default 0.1: the paper's); `ramp`, `bump` (half-sine) and `cosine`
/// take `h` and `length` (m); `halfround` takes `h` (m, its height and radius, > 0, default 0.1);
/// `pothole` takes `depth`, `length` and `edge` (m, wall slope length).
///
/// `iso8608` is an ISO 8608 random road: a class letter `A`..`H` (the class's geometric mean
/// `Gd(n0)`), or `gd=` (m³) with `w=` (default 2), or `rms=` (m, RMS height over the band); with
/// `seed=` (integer, default 1), `length=` (m, default 2000), `dx=` (m, default 0.02), `nmin=`,
/// `nmax=` (cycle/m, default 0.011 and 10) and `lead=` (m of fade-in, default 10).
///
/// `csv:PATH` reads a measured profile (`x_m,z_m` rows) when the spec is parsed.
///
/// ```
/// use halfcar_core::road::{Road, RoadSpec};
/// let spec: RoadSpec = "step".parse().unwrap();
/// let road = spec.build(10.0).unwrap(); // at 10 m/s
/// assert_eq!(road.breakpoints(), &[10.0]);
/// let bump: RoadSpec = "bump:h=0.05,length=2,x=30".parse().unwrap();
/// assert_eq!(bump.build(10.0).unwrap().breakpoints(), &[30.0, 32.0]);
/// assert!("step:height=1".parse::<RoadSpec>().is_err());
/// let c: RoadSpec = "iso8608:C,length=100".parse().unwrap();
/// assert_eq!(c.psd().unwrap().gd_n0, 256e-6);
/// assert!("iso8608:Z".parse::<RoadSpec>().is_err());
/// assert!("iso8608:C,seed=x".parse::<RoadSpec>().is_err());
/// // A key is given once, and an obstacle has one position.
/// assert!("step:h=0.1,h=0.5".parse::<RoadSpec>().is_err());
/// assert!("step:x=5,t=2".parse::<RoadSpec>().is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RoadSpec {
    kind: Kind,
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Feature(Feature, Placement),
    Iso8608(RoadPsd, ProfileOptions),
    Csv(PathBuf, Sampled),
}

/// An obstacle's shape, held as the builder that makes it: the spec sets the builder's fields
/// by key and places it at build, so a spec and a builder make the same road one way.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Feature {
    Step(StepBuilder),
    Ramp(RampBuilder),
    Bump(HalfSineBumpBuilder),
    Cosine(CosineBumpBuilder),
    HalfRound(HalfRoundBuilder),
    Pothole(PotholeBuilder),
}

/// Where an obstacle of a spec without `x=` or `t=` is: met by the front wheel at 1 s.
const DEFAULT_PLACEMENT: Placement = Placement::Time(1.0);

impl Feature {
    /// Sets `key` to `v`; `false` when this kind has no such key.
    fn set(&mut self, key: &str, v: f64) -> bool {
        match (self, key) {
            (Feature::Step(b), "h") => *b = b.height(v),
            (Feature::Ramp(b), "h") => *b = b.height(v),
            (Feature::Ramp(b), "length") => *b = b.length(v),
            (Feature::Bump(b), "h") => *b = b.height(v),
            (Feature::Bump(b), "length") => *b = b.length(v),
            (Feature::Cosine(b), "h") => *b = b.height(v),
            (Feature::Cosine(b), "length") => *b = b.length(v),
            (Feature::HalfRound(b), "h") => *b = b.height(v),
            (Feature::Pothole(b), "depth") => *b = b.depth(v),
            (Feature::Pothole(b), "length") => *b = b.length(v),
            (Feature::Pothole(b), "edge") => *b = b.edge(v),
            _ => return false,
        }
        true
    }

    /// The keys this kind takes, for the message that refuses another.
    fn keys(&self) -> &'static str {
        match self {
            Feature::Step(_) | Feature::HalfRound(_) => "h, t or x",
            Feature::Pothole(_) => "depth, length, edge, t or x",
            _ => "h, length, t or x",
        }
    }

    fn check(&self) -> Result<(), RoadError> {
        match self {
            Feature::Step(b) => b.check(),
            Feature::Ramp(b) => b.check(),
            Feature::Bump(b) => b.check(),
            Feature::Cosine(b) => b.check(),
            Feature::HalfRound(b) => b.check(),
            Feature::Pothole(b) => b.check(),
        }
    }

    fn place(self, at: Placement, speed: f64) -> Result<Box<dyn Road>, RoadError> {
        Ok(match self {
            Feature::Step(b) => Box::new(b.at(at, speed)?),
            Feature::Ramp(b) => Box::new(b.at(at, speed)?),
            Feature::Bump(b) => Box::new(b.at(at, speed)?),
            Feature::Cosine(b) => Box::new(b.at(at, speed)?),
            Feature::HalfRound(b) => Box::new(b.at(at, speed)?),
            Feature::Pothole(b) => Box::new(b.at(at, speed)?),
        })
    }
}

/// The kinds [`RoadSpec`] knows, for help texts and messages.
pub const ROAD_KINDS: &str = "step[:h=M,t=S|x=M], ramp[:h=M,length=M,t=S|x=M], bump[:h=M,length=M,t=S|x=M], cosine[:h=M,length=M,t=S|x=M], halfround[:h=M,t=S|x=M], pothole[:depth=M,length=M,edge=M,t=S|x=M], iso8608:CLASS|gd=M3,w=W|rms=M[,seed=N,length=M,dx=M,nmin=C/M,nmax=C/M,lead=M], csv:PATH";

fn number(key: &str, text: &str) -> Result<f64, RoadError> {
    text.trim().parse().map_err(|_| RoadError::NotANumber {
        key: key.into(),
        text: text.trim().into(),
    })
}

fn seed(text: &str) -> Result<u64, RoadError> {
    text.trim().parse().map_err(|_| RoadError::NotASeed {
        text: text.trim().into(),
    })
}

/// The keys a spec has given so far: a key given twice is refused, as a flag or a vehicle
/// file's field given twice is, rather than the last one silently winning.
struct Keys<'a> {
    kind: &'a str,
    seen: Vec<String>,
}

impl<'a> Keys<'a> {
    fn new(kind: &'a str) -> Self {
        Keys {
            kind,
            seen: Vec::new(),
        }
    }

    fn once(&mut self, key: &str) -> Result<(), RoadError> {
        if self.seen.iter().any(|k| k == key) {
            return Err(RoadError::RepeatedKey {
                kind: self.kind.into(),
                key: key.into(),
            });
        }
        self.seen.push(key.into());
        Ok(())
    }
}

fn key_value(text: &str) -> RoadError {
    RoadError::NotKeyValue { text: text.into() }
}

impl core::str::FromStr for RoadSpec {
    type Err = RoadError;

    fn from_str(text: &str) -> Result<Self, RoadError> {
        let (kind_text, rest) = text.split_once(':').unwrap_or((text, ""));
        let kind = kind_text.trim();
        let mut feature = match kind {
            "step" => Feature::Step(Step::builder()),
            "ramp" => Feature::Ramp(Ramp::builder()),
            "bump" | "half-sine" => Feature::Bump(HalfSineBump::builder()),
            "cosine" => Feature::Cosine(CosineBump::builder()),
            "halfround" => Feature::HalfRound(HalfRound::builder()),
            "pothole" => Feature::Pothole(Pothole::builder()),
            "iso8608" => return parse_iso8608(rest),
            "csv" => {
                let path = PathBuf::from(rest.trim());
                if rest.trim().is_empty() {
                    return Err(RoadError::MissingPath);
                }
                let profile = read_csv(&path)?;
                return Ok(RoadSpec {
                    kind: Kind::Csv(path, profile),
                });
            }
            other => return Err(RoadError::UnknownKind { kind: other.into() }),
        };
        let mut at = DEFAULT_PLACEMENT;
        let mut seen = Keys::new(kind);
        let mut position: Option<&str> = None;
        for pair in rest.split(',').filter(|p| !p.trim().is_empty()) {
            let (key, value) = pair.split_once('=').ok_or_else(|| key_value(pair))?;
            let key = key.trim();
            let v = number(key, value)?;
            seen.once(key)?;
            if let ("x" | "t", Some(first)) = (key, position) {
                return Err(RoadError::TwoPositions {
                    kind: kind.into(),
                    first: first.into(),
                    second: key.into(),
                });
            }
            match key {
                "x" => (at, position) = (Placement::Distance(v), Some("x")),
                "t" => (at, position) = (Placement::Time(v), Some("t")),
                _ if feature.set(key, v) => {}
                other => {
                    return Err(RoadError::UnknownParameter {
                        kind: kind.into(),
                        key: other.into(),
                        allowed: format!("{} for {kind}", feature.keys()),
                    });
                }
            }
        }
        // Checked now, so that a bad value is refused where it is typed; only the overflow of
        // `speed · t` waits for the speed, at `build` (a unit speed cannot overflow a finite t).
        feature.check()?;
        at.distance(1.0)?;
        Ok(RoadSpec {
            kind: Kind::Feature(feature, at),
        })
    }
}

fn parse_iso8608(rest: &str) -> Result<RoadSpec, RoadError> {
    let (n_min, n_max) = super::iso8608::DEFAULT_BAND;
    let mut class: Option<RoadClass> = None;
    let (mut gd, mut rms, mut w) = (None, None, 2.0);
    let (mut nmin, mut nmax) = (n_min, n_max);
    let mut opts = ProfileOptions::default();
    let mut seen = Keys::new("iso8608");
    for (index, pair) in rest.split(',').map(str::trim).enumerate() {
        if pair.is_empty() {
            continue;
        }
        let Some((key, value)) = pair.split_once('=') else {
            if index == 0 {
                class = Some(
                    RoadClass::from_letter(pair)
                        .ok_or_else(|| RoadError::UnknownClass { text: pair.into() })?,
                );
                continue;
            }
            return Err(key_value(pair));
        };
        let key = key.trim();
        seen.once(key)?;
        match key {
            "seed" => opts.seed = seed(value)?,
            "gd" => gd = Some(positive("gd", number(key, value)?, "m^3")?),
            "rms" => rms = Some(positive("rms", number(key, value)?, "m")?),
            "w" => w = positive("w", number(key, value)?, "")?,
            "length" => opts.length = positive("length", number(key, value)?, "m")?,
            "dx" => opts.dx = positive("dx", number(key, value)?, "m")?,
            "nmin" => nmin = positive("nmin", number(key, value)?, "cycle/m")?,
            "nmax" => nmax = positive("nmax", number(key, value)?, "cycle/m")?,
            "lead" => opts.lead_in = non_negative("lead", number(key, value)?, "m")?,
            other => {
                return Err(RoadError::UnknownParameter {
                    kind: "iso8608".into(),
                    key: other.into(),
                    allowed: "one of seed, gd, w, rms, length, dx, nmin, nmax, lead".into(),
                });
            }
        }
    }
    let given = [class.is_some(), gd.is_some(), rms.is_some()]
        .iter()
        .filter(|g| **g)
        .count();
    if given != 1 {
        return Err(RoadError::Roughness { given });
    }
    let psd = match (class, gd, rms) {
        (Some(c), _, _) => RoadPsd {
            w,
            n_min: nmin,
            n_max: nmax,
            ..RoadPsd::class(c)
        },
        (_, Some(g), _) => RoadPsd {
            gd_n0: g,
            w,
            n_min: nmin,
            n_max: nmax,
        },
        (_, _, Some(r)) => RoadPsd::with_rms(r, w, nmin, nmax)?,
        _ => unreachable!("exactly one roughness is given"),
    }
    .validated()?;
    Ok(RoadSpec {
        kind: Kind::Iso8608(psd, opts),
    })
}

impl RoadSpec {
    /// The paper's input: a 0.1 m step met by the front wheel at t = 1 s.
    pub fn paper() -> Self {
        RoadSpec {
            kind: Kind::Feature(Feature::Step(Step::builder()), DEFAULT_PLACEMENT),
        }
    }

    /// An ISO 8608 random road of `psd` laid out by `options`.
    pub fn iso8608(psd: RoadPsd, options: ProfileOptions) -> Self {
        RoadSpec {
            kind: Kind::Iso8608(psd, options),
        }
    }

    /// The file a `csv:PATH` road was read from, `None` for the other kinds (the CLI keeps its
    /// outputs off it).
    pub fn csv_path(&self) -> Option<&std::path::Path> {
        match &self.kind {
            Kind::Csv(path, _) => Some(path),
            _ => None,
        }
    }

    /// The displacement PSD of a random road, `None` for the other kinds.
    pub fn psd(&self) -> Option<RoadPsd> {
        match &self.kind {
            Kind::Iso8608(psd, _) => Some(*psd),
            _ => None,
        }
    }

    /// The layout of a random road, `None` for the other kinds.
    pub fn profile_options(&self) -> Option<ProfileOptions> {
        match &self.kind {
            Kind::Iso8608(_, o) => Some(*o),
            _ => None,
        }
    }

    /// The same random road with another seed (other kinds are returned unchanged).
    pub fn with_seed(mut self, seed: u64) -> Self {
        if let Kind::Iso8608(_, o) = &mut self.kind {
            o.seed = seed;
        }
        self
    }

    /// The same random road generated over `length` m (> 0; other kinds are returned unchanged).
    pub fn with_length(mut self, length: f64) -> Result<Self, RoadError> {
        let length = positive("length", length, "m")?;
        if let Kind::Iso8608(_, o) = &mut self.kind {
            o.length = length;
        }
        Ok(self)
    }

    /// The road for a vehicle at `speed` m/s (which places features given by `t=`).
    pub fn build(&self, speed: f64) -> Result<Box<dyn Road>, RoadError> {
        Ok(match &self.kind {
            Kind::Feature(feature, at) => feature.place(*at, speed)?,
            Kind::Iso8608(psd, o) => Box::new(Iso8608Road::generate(*psd, *o)?),
            Kind::Csv(_, profile) => Box::new(profile.clone()),
        })
    }
}
