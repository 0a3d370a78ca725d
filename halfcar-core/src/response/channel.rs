//! The output channels as a type: what each one is, its name (the CSV column and JSON key), its
//! unit, and where it sits among the columns of an N-axle run. Every channel name in halfcar (the
//! CSV header, the JSON keys, the metrics' names) is spelt here and nowhere else.

use core::fmt;
use core::str::FromStr;

/// One output channel of a run: what [`Response::channel`](crate::Response::channel) and
/// [`Metrics::channel`](crate::Metrics::channel) take, so that a misspelt channel does not
/// compile.
///
/// Axles are **0-based** (the front axle is 0), as in [`Sample::wheel`](crate::Sample::wheel);
/// the names are 1-based, as the CSV columns are: `Channel::Wheel(0)` is `zw1`.
///
/// ```
/// use halfcar_core::Channel;
/// assert_eq!(Channel::Deflection(1).to_string(), "defl2");
/// assert_eq!("ftyre3".parse::<Channel>().unwrap(), Channel::TyreForce(2));
/// assert_eq!(Channel::BounceAccel.unit(), "m/s^2");
/// // Column order of a 2-axle run: t, bounce, pitch, zw1, zw2, defl1, ...
/// assert_eq!(Channel::Deflection(0).index(2), Some(5));
/// assert_eq!(Channel::Deflection(2).index(2), None); // a 2-axle run has no third axle
/// ```
///
/// A typo is a compile error, not a `None` at run time:
///
/// ```compile_fail,E0599
/// let _ = halfcar_core::Channel::Bonce;
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Time `t`, s.
    Time,
    /// Hull bounce `Zb` at the centre of gravity, m, up positive.
    Bounce,
    /// Hull pitch `θ`, rad, nose up positive.
    Pitch,
    /// Displacement `Zw` of the wheel of axle `i` (0-based), m.
    Wheel(usize),
    /// Suspension deflection `Zb + l θ - Zw` of axle `i`, m, positive in extension.
    Deflection(usize),
    /// Change of tyre force `Kw (zr - Zw)` of axle `i` from its static value, N, positive when
    /// the tyre is loaded more.
    TyreForce(usize),
    /// Road height `zr` under the wheel of axle `i`, m.
    Road(usize),
    /// Hull vertical acceleration at the centre of gravity, m/s².
    BounceAccel,
    /// Hull pitch acceleration, rad/s².
    PitchAccel,
    /// Hull vertical acceleration at the seat, m/s²: `Zb'' + x θ''` with the seat `x` m ahead
    /// of the centre of gravity, where an analysis takes a seat (`halfcar ride --seat`). Not a
    /// column of a run ([`Channel::index`] is `None`): the seat is the analysis's, not the
    /// model's.
    SeatAccel,
}

/// How a channel is written: its name (for a per-axle channel, the prefix of its names), unit
/// and meaning.
#[derive(Clone, Copy)]
struct Spelling {
    name: &'static str,
    unit: &'static str,
    what: &'static str,
}

const fn spelt(name: &'static str, unit: &'static str, what: &'static str) -> Spelling {
    Spelling { name, unit, what }
}

/// A per-axle channel's variant, as a constructor from the (0-based) axle.
type OfAxle = fn(usize) -> Channel;

/// The channels with one column per axle, in column order.
const PER_AXLE: [(OfAxle, Spelling); 4] = [
    (Channel::Wheel, spelt("zw", "m", "displacement of wheel")),
    (
        Channel::Deflection,
        spelt(
            "defl",
            "m",
            "suspension deflection Zb + l θ - Zw (extension +) of axle",
        ),
    ),
    (
        Channel::TyreForce,
        spelt(
            "ftyre",
            "N",
            "tyre force change Kw (zr - Zw) (more load +) of wheel",
        ),
    ),
    (Channel::Road, spelt("zr", "m", "road height under wheel")),
];

/// The channels no run has a column for (they depend on a point an analysis chooses).
const BEYOND: [(Channel, Spelling); 1] = [(
    Channel::SeatAccel,
    spelt(
        "seat_accel",
        "m/s^2",
        "hull vertical acceleration at the seat",
    ),
)];

/// The channels of the hull and time: the first three columns and the last two.
const HEAD: [(Channel, Spelling); 3] = [
    (Channel::Time, spelt("t", "s", "time")),
    (
        Channel::Bounce,
        spelt("bounce", "m", "hull bounce at the CG, up +"),
    ),
    (
        Channel::Pitch,
        spelt("pitch", "rad", "hull pitch, nose up +"),
    ),
];
const TAIL: [(Channel, Spelling); 2] = [
    (
        Channel::BounceAccel,
        spelt(
            "bounce_accel",
            "m/s^2",
            "hull vertical acceleration at the CG",
        ),
    ),
    (
        Channel::PitchAccel,
        spelt("pitch_accel", "rad/s^2", "hull pitch acceleration"),
    ),
];

impl Channel {
    /// Number of channels (columns) of an `axles`-axle run: time, bounce, pitch, four per axle
    /// and the two accelerations.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Channel::count(4), 21);
    /// ```
    pub const fn count(axles: usize) -> usize {
        HEAD.len() + PER_AXLE.len() * axles + TAIL.len()
    }

    /// The channels of an `axles`-axle run in column order: `t`, `bounce`, `pitch`,
    /// `zw1..zwN`, `defl1..deflN`, `ftyre1..ftyreN`, `zr1..zrN`, `bounce_accel`,
    /// `pitch_accel`.
    ///
    /// ```
    /// use halfcar_core::Channel;
    /// let names: Vec<String> = Channel::all(2).map(|c| c.name()).collect();
    /// assert_eq!(names, ["t", "bounce", "pitch", "zw1", "zw2", "defl1", "defl2", "ftyre1", "ftyre2", "zr1", "zr2", "bounce_accel", "pitch_accel"]);
    /// ```
    pub fn all(axles: usize) -> impl ExactSizeIterator<Item = Channel> + Clone {
        (0..Channel::count(axles)).map(move |j| match Channel::at(j, axles) {
            Some(c) => c,
            None => unreachable!("every index below the count names a channel"),
        })
    }

    /// The channel in column `index` of an `axles`-axle run, or `None` past the last column.
    ///
    /// ```
    /// use halfcar_core::Channel;
    /// assert_eq!(Channel::at(3, 2), Some(Channel::Wheel(0)));
    /// assert_eq!(Channel::at(13, 2), None);
    /// ```
    pub fn at(index: usize, axles: usize) -> Option<Channel> {
        let per_axle = PER_AXLE.len() * axles;
        if let Some(&(c, _)) = HEAD.get(index) {
            Some(c)
        } else if index < HEAD.len() + per_axle {
            let k = index - HEAD.len();
            Some((PER_AXLE[k / axles].0)(k % axles))
        } else {
            TAIL.get(index - HEAD.len() - per_axle).map(|&(c, _)| c)
        }
    }

    /// The column of this channel in an `axles`-axle run, or `None` for an axle at or beyond
    /// `axles` and for [`Channel::SeatAccel`]. The inverse of [`Channel::at`].
    pub fn index(self, axles: usize) -> Option<usize> {
        if let Some(j) = HEAD.iter().position(|&(c, _)| c == self) {
            return Some(j);
        }
        if let Some(j) = TAIL.iter().position(|&(c, _)| c == self) {
            return Some(HEAD.len() + PER_AXLE.len() * axles + j);
        }
        let (kind, i) = self.per_axle()?;
        (i < axles).then_some(HEAD.len() + kind * axles + i)
    }

    /// The axle (0-based) of a per-axle channel; `None` for time and the hull's channels.
    ///
    /// ```
    /// use halfcar_core::Channel;
    /// assert_eq!(Channel::Road(3).axle(), Some(3));
    /// assert_eq!(Channel::Pitch.axle(), None);
    /// ```
    pub fn axle(self) -> Option<usize> {
        self.per_axle().map(|(_, i)| i)
    }

    /// The name of this channel: its CSV column and JSON key (`bounce`, `defl2`, ...); also
    /// what [`Display`](fmt::Display) writes and [`FromStr`] reads.
    pub fn name(self) -> String {
        self.to_string()
    }

    /// SI unit: `s`, `m`, `rad`, `N`, `m/s^2` or `rad/s^2`.
    pub fn unit(self) -> &'static str {
        self.spelling().unit
    }

    /// What the channel is, in words (as the JSON output's `channels` give it).
    pub fn description(self) -> String {
        match self.per_axle() {
            Some((_, i)) => format!("{} {}", self.spelling().what, i + 1),
            None => self.spelling().what.to_string(),
        }
    }

    /// Its name, unit and description together.
    pub fn info(self) -> ChannelInfo {
        ChannelInfo {
            name: self.name(),
            unit: self.unit(),
            description: self.description(),
        }
    }

    /// Which of [`PER_AXLE`] and the axle, for the per-axle channels.
    fn per_axle(self) -> Option<(usize, usize)> {
        match self {
            Channel::Wheel(i) => Some((0, i)),
            Channel::Deflection(i) => Some((1, i)),
            Channel::TyreForce(i) => Some((2, i)),
            Channel::Road(i) => Some((3, i)),
            _ => None,
        }
    }

    /// Its entry of [`PER_AXLE`], [`HEAD`], [`TAIL`] or [`BEYOND`].
    fn spelling(self) -> Spelling {
        if let Some((kind, _)) = self.per_axle() {
            return PER_AXLE[kind].1;
        }
        match HEAD
            .iter()
            .chain(&TAIL)
            .chain(&BEYOND)
            .find(|&&(c, _)| c == self)
        {
            Some(&(_, spelling)) => spelling,
            None => unreachable!("a channel is either per axle or in HEAD, TAIL or BEYOND"),
        }
    }
}

impl fmt::Display for Channel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.per_axle() {
            Some((_, i)) => write!(f, "{}{}", self.spelling().name, i + 1),
            None => f.write_str(self.spelling().name),
        }
    }
}

/// A name that is no channel's (see [`Channel`]'s names).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown channel `{name}`: expected t, bounce, pitch, zwI, deflI, ftyreI, zrI (axle I from 1), bounce_accel or pitch_accel"
)]
pub struct UnknownChannel {
    /// The name as given.
    pub name: String,
}

impl FromStr for Channel {
    type Err = UnknownChannel;

    /// Reads a name as [`Channel::name`] writes it; the axle number is 1-based and has no leading
    /// zero (so every channel has exactly one name).
    ///
    /// ```
    /// use halfcar_core::Channel;
    /// assert_eq!("zw1".parse(), Ok(Channel::Wheel(0)));
    /// assert!("zw0".parse::<Channel>().is_err());
    /// assert!("Bounce".parse::<Channel>().is_err());
    /// ```
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        let unknown = || UnknownChannel { name: name.into() };
        let mut whole = HEAD.iter().chain(&TAIL).chain(&BEYOND);
        if let Some(&(c, _)) = whole.find(|(_, s)| s.name == name) {
            return Ok(c);
        }
        for (make, spelling) in PER_AXLE {
            let Some(digits) = name.strip_prefix(spelling.name) else {
                continue;
            };
            let canonical = !digits.starts_with('0') && digits.bytes().all(|b| b.is_ascii_digit());
            return match digits.parse::<usize>() {
                Ok(number) if canonical => Ok(make(number - 1)),
                _ => Err(unknown()),
            };
        }
        Err(unknown())
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Channel {
    /// As its name, the key it has in the CLI's JSON.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// A channel's name, unit and meaning, as the JSON output lists them.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChannelInfo {
    /// Column name, e.g. `bounce`, `defl2`.
    pub name: String,
    /// SI unit, e.g. `m`, `rad/s^2`.
    pub unit: &'static str,
    /// What it is.
    pub description: String,
}

/// The [`ChannelInfo`] of every channel of an N-axle model, in column order (see
/// [`Channel::all`]).
///
/// ```
/// let defl2 = &halfcar_core::channels(2)[6];
/// assert_eq!((defl2.name.as_str(), defl2.unit), ("defl2", "m"));
/// ```
pub fn channels(axles: usize) -> Vec<ChannelInfo> {
    Channel::all(axles).map(Channel::info).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MAX_AXLES;

    #[test]
    fn every_name_reads_back_as_its_channel() {
        for n in 1..=MAX_AXLES {
            let all: Vec<Channel> = Channel::all(n).collect();
            assert_eq!(all.len(), Channel::count(n));
            for (j, &c) in all.iter().enumerate() {
                assert_eq!(c.name().parse::<Channel>(), Ok(c), "{c:?}");
                assert_eq!(c.index(n), Some(j), "{c:?} of {n}");
                assert_eq!(Channel::at(j, n), Some(c));
            }
            let mut names: Vec<String> = all.iter().map(|c| c.name()).collect();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), all.len(), "names are distinct for {n} axles");
            assert!(!names.contains(&Channel::SeatAccel.name()));
            for make in [
                Channel::Wheel,
                Channel::Deflection,
                Channel::TyreForce,
                Channel::Road,
            ] {
                assert_eq!(make(n).index(n), None, "axle {n} of {n}");
            }
        }
    }

    #[test]
    fn the_seat_is_a_channel_but_no_column() {
        let seat = Channel::SeatAccel;
        assert_eq!((seat.name().as_str(), seat.unit()), ("seat_accel", "m/s^2"));
        assert_eq!("seat_accel".parse(), Ok(seat));
        assert_eq!((seat.index(4), seat.axle()), (None, None));
    }

    #[test]
    fn names_that_are_no_channel_are_refused_with_the_name() {
        for bad in [
            "", "Bounce", "bonce", "zw", "zw0", "zw01", "zw+1", "zw1 ", "defl-1", "zr1.0",
        ] {
            let e = bad.parse::<Channel>().unwrap_err();
            assert_eq!(e.name, bad);
            assert!(
                e.to_string()
                    .starts_with(&format!("unknown channel `{bad}`"))
            );
        }
    }
}
