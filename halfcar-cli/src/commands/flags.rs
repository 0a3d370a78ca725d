//! The flags the commands share, declared once: value parsers (each refusal one line naming
//! what is allowed, which clap prefixes with the flag), the flag types (`--initial`, `--method`,
//! `--format` of the reports), the output flags as groups a command flattens into its own
//! ([`ReportArgs`], [`OutputArgs`]), the help of `--road`, and the checks of a `--plot` path. A
//! command's `Args` names these; no command parses a number of its own.
//!
//! Parsers return `Result<_, String>` (what clap's `value_parser` takes); their messages are the
//! ones `docs/errors.md` lists.

use std::path::PathBuf;

use halfcar_core::road::RoadSpec;
use halfcar_modal::optimise::{AcrossSpeeds, Objective};

use crate::error::{CliError, CliResult, OneOf};

/// What `--road` accepts, one text for every command that takes a road (`simulate`, `ride`),
/// so that each kind is described once, with its shape, where it starts and its parameters
/// (the parser is `halfcar_core::road::RoadSpec`; its defaults are the ones written here).
pub const ROAD_HELP: &str = "\
Road, as KIND or KIND:key=value,... (m, s). The front wheel is at x = 0 at t = 0 and x counts \
its travel; wheel i meets every feature (l_1 - l_i)/v later. An obstacle starts at x= (m) or at \
the point the front wheel reaches at t= (s: x = v·t, so a feature met at t = 1 s is met then at \
any speed); the default is t=1. Before its start the road is flat at 0.
  step[:h=M]
    a jump from 0 to h at the start, flat after (default h = 0.1 m: the paper's step)
  ramp[:h=M,length=M]
    a straight rise from 0 to h over length, flat at h after (defaults 0.1 m, 1 m)
  bump[:h=M,length=M]
    a half-sine h·sin(π s/length) over s = 0..length from the start, 0 after (defaults 0.1 m, \
0.5 m; h < 0 is a dip); also spelt half-sine
  cosine[:h=M,length=M]
    a haversine h/2·(1 - cos(2π s/length)) over s = 0..length, zero slope at both ends \
(defaults 0.1 m, 0.5 m)
  halfround[:h=M]
    a semicircle of radius h standing on the ground, sqrt(h² - (s - h)²) over s = 0..2h, 0 \
after (default 0.1 m; h > 0), vertical at its feet: the standard obstacle of the shock-limited \
speed
  pothole[:depth=M,length=M,edge=M]
    a pit depth deep and length long, walls sloping over edge each, linear between its corners \
(defaults 0.1 m, 0.5 m, 0 m: vertical walls)
  iso8608:CLASS|gd=M3|rms=M[,w=W,seed=N,length=M,dx=M,nmin=C/M,nmax=C/M,lead=M]
    an ISO 8608 random road from x = 0, of PSD Gd(n) = Gd(0.1)·(n/0.1)^-w on nmin..nmax \
cycle/m (defaults w = 2, 0.011..10), Gd(0.1) from a class A..H (16e-6·4^k m³ for the k-th), \
gd=, or rms= (the RMS height over the band); a sum of harmonics with random phases (seed, \
default 1) sampled every dx (0.02 m), linear between samples, faded in from 0 over lead (10 m), \
length long (2000 m) and held after
  csv:PATH
    a measured profile: x_m,z_m rows, x increasing (x as above), linear between points, flat at \
the first height before them and at the last after; t= and x= do not apply
Examples: step, step:h=0.05,t=2, ramp:h=0.1,length=5,x=20, bump:h=0.08,length=1.5,t=1, \
halfround:h=0.254,x=10, pothole:depth=0.08,length=0.6, iso8608:C, iso8608:rms=0.02,seed=3, csv:profile.csv";

/// The one-line help of `--road` (`-h`); `--help` shows [`ROAD_HELP`].
pub const ROAD_SHORT_HELP: &str = "Road: step, ramp, bump, cosine, halfround, pothole, iso8608:..., csv:PATH (--help: shapes, parameters, defaults)";

/// The state a run starts from, as a flag (`--initial`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum InitialArg {
    /// At rest in static equilibrium on the road under the wheels at t = 0.
    #[default]
    Equilibrium,
    /// Every displacement and velocity 0, whatever the road (a road that does not start at 0
    /// under a wheel then begins with a jump).
    Zero,
}

impl From<InitialArg> for halfcar_core::integrate::Initial {
    fn from(a: InitialArg) -> Self {
        match a {
            InitialArg::Equilibrium => halfcar_core::integrate::Initial::Equilibrium,
            InitialArg::Zero => halfcar_core::integrate::Initial::Zero,
        }
    }
}

/// Tyre contact, as a flag.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum ContactArg {
    /// The tyre pushes but never pulls: a wheel may leave the ground and land again.
    #[default]
    Unilateral,
    /// The textbook linear tyre spring, which pulls a wheel down that would leave the ground
    /// (a warning names the axle and time when it does).
    Linear,
}

impl From<ContactArg> for halfcar_core::Contact {
    fn from(c: ContactArg) -> Self {
        match c {
            ContactArg::Unilateral => halfcar_core::Contact::Unilateral,
            ContactArg::Linear => halfcar_core::Contact::Linear,
        }
    }
}

/// Integrator, as a flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// Classic fourth-order Runge-Kutta at the fixed step dt.
    Rk4,
    /// Adaptive Dormand-Prince 5(4), output at dt.
    Dopri5,
    /// Exact matrix-exponential solution.
    Exact,
}

impl From<MethodArg> for halfcar_core::Method {
    fn from(m: MethodArg) -> halfcar_core::Method {
        match m {
            MethodArg::Rk4 => halfcar_core::Method::Rk4,
            MethodArg::Dopri5 => halfcar_core::Method::Dopri5,
            MethodArg::Exact => halfcar_core::Method::Exact,
        }
    }
}

/// Report format of `ride`, `ride-limit`, `modes` and `optimise`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ReportFormat {
    /// Markdown tables.
    Md,
    /// JSON.
    Json,
}

impl ReportFormat {
    /// The report as text: `markdown()` for md, `report` pretty-printed (and a newline) for json.
    pub fn render<T: serde::Serialize + ?Sized>(
        self,
        report: &T,
        markdown: impl FnOnce() -> String,
    ) -> CliResult<String> {
        Ok(match self {
            ReportFormat::Md => markdown(),
            ReportFormat::Json => serde_json::to_string_pretty(report)? + "\n",
        })
    }

    /// The report's file name in an output folder: `report.md` or `report.json`.
    pub fn file_name(self) -> &'static str {
        match self {
            ReportFormat::Md => "report.md",
            ReportFormat::Json => "report.json",
        }
    }
}

/// Where a report goes, for every command that writes one (`modes`, `optimise`, `ride`,
/// `ride-limit`): `--format`, `--out DIR` and `--force`. A command whose folder holds more than
/// "its figures" says what in its own help of `--out` (`mut_arg`), so the flag is declared once
/// and its help still names the files.
#[derive(Clone, Debug, clap::Args)]
pub struct ReportArgs {
    /// Report format: md (tables for people) or json (for programs).
    #[arg(long, value_parser = OneOf::<ReportFormat>::new(), default_value = "md")]
    pub format: ReportFormat,
    /// Write the report and its figures into this folder instead of printing the report. The
    /// folder is replaced as a whole, and only if halfcar wrote it (its .halfcar-output file)
    /// or it is empty, unless --force.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// With --out: replace the folder even if halfcar did not write it (everything in it is lost).
    #[arg(long)]
    pub force: bool,
}

/// Where a command's data and figure go, for the commands that stream data (`simulate`,
/// `frf`): `-o/--output FILE` and `--plot FILE.svg`; each command says what its plot shows in its
/// own help of `--plot` (`mut_arg`).
#[derive(Clone, Debug, clap::Args)]
pub struct OutputArgs {
    /// Write to this file instead of stdout (`-`: stdout) [default: stdout]. A regular file is replaced
    /// atomically and keeps its permissions; a device or FIFO is written in place.
    #[arg(long, short, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Also draw the command's plot into this SVG (or PNG) file (`-`: SVG on stdout, with
    /// --output FILE).
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// Parses a number that is finite and > 0; refused as "`text` is not a number; allowed is
/// {what}" or "{value}: allowed is {what}".
///
/// ```
/// use halfcar_cli::commands::flags::finite_positive;
/// assert_eq!(finite_positive(" 2.5", "a mass"), Ok(2.5));
/// assert_eq!(finite_positive("0", "a mass").unwrap_err(), "0: allowed is a mass");
/// assert_eq!(finite_positive("x", "a mass").unwrap_err(), "`x` is not a number; allowed is a mass");
/// ```
pub fn finite_positive(text: &str, what: &str) -> Result<f64, String> {
    finite_positive_shown(text, what, |v| halfcar_core::error::Num(v).to_string())
}

/// [`finite_positive`], with the refused value written by `show`.
pub fn finite_positive_shown(
    text: &str,
    what: &str,
    show: impl Fn(f64) -> String,
) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number; allowed is {what}"))?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{}: allowed is {what}", show(v)))
    }
}

/// Parses a speed in km/h: finite and > 0.
///
/// A speed so small that it is 0 in m/s is refused as typed, not as the 0 it becomes:
///
/// ```
/// use halfcar_cli::commands::flags::speed_kmh;
/// assert_eq!(speed_kmh("40"), Ok(40.0));
/// assert!(speed_kmh("5e-324").unwrap_err().starts_with("5e-324: allowed is"));
/// ```
pub fn speed_kmh(text: &str) -> Result<f64, String> {
    let what = "a speed in km/h, finite and > 0";
    let v = finite_positive(text, what)?;
    if halfcar_core::from_kmh(v) == 0.0 {
        return Err(format!(
            "{}: allowed is {what} and at least {} (this one is 0 m/s in f64)",
            halfcar_core::error::Num(v),
            halfcar_core::error::Num(2.0 * f64::from_bits(1) * 3.6)
        ));
    }
    Ok(v)
}

/// Parses a positive, finite number of seconds.
pub fn seconds(text: &str) -> Result<f64, String> {
    finite_positive(text, "a time in s, finite and > 0")
}

/// Parses a frequency in Hz: finite and > 0.
pub fn hertz(text: &str) -> Result<f64, String> {
    finite_positive(text, "a frequency in Hz, finite and > 0")
}

/// Parses a number of grid points: an integer from 2 to 100000.
pub fn points(text: &str) -> Result<usize, String> {
    match text.trim().parse::<i64>() {
        Ok(n) if (2..=100_000).contains(&n) => Ok(n as usize),
        Ok(n) => Err(format!("{n}: allowed is an integer from 2 to 100000")),
        Err(_) => Err(format!(
            "`{text}` is not an integer; allowed is an integer from 2 to 100000"
        )),
    }
}

/// Parses a length in m: finite and > 0.
pub fn length(text: &str) -> Result<f64, String> {
    finite_positive(text, "a length in m, finite and > 0")
}

/// Parses a seed: an integer 0 to 2^64 - 1.
pub fn seed(text: &str) -> Result<u64, String> {
    text.trim().parse().map_err(|_| {
        format!("`{text}` is not a seed; allowed is an integer 0 to 18446744073709551615")
    })
}

/// The farthest a seat may be from the centre of gravity, m: far beyond any hull, and near
/// enough that the seat's acceleration (`seat · θ''`) and its square stay finite for any
/// finite response.
pub const MAX_SEAT: f64 = 1e3;

/// Parses a seat position in m ahead of the centre of gravity (either sign): finite and within
/// [`MAX_SEAT`] of it.
///
/// ```
/// use halfcar_cli::commands::flags::seat;
/// assert_eq!(seat("-1.5"), Ok(-1.5));
/// assert_eq!(
///     seat("1e160").unwrap_err(),
///     "1e160: allowed is a seat position in m, from -1000 to 1000 (ahead of the CG)"
/// );
/// ```
pub fn seat(text: &str) -> Result<f64, String> {
    let what = format!(
        "a seat position in m, from -{0} to {0} (ahead of the CG)",
        halfcar_core::error::Num(MAX_SEAT)
    );
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number; allowed is {what}"))?;
    if v.abs() <= MAX_SEAT {
        Ok(v)
    } else {
        Err(format!(
            "{}: allowed is {what}",
            halfcar_core::error::Num(v)
        ))
    }
}

/// Parses a number that is finite and > 0, with no unit in its message (`ride-limit`'s
/// roughness, band, speeds and limits).
pub fn positive(text: &str) -> Result<f64, String> {
    finite_positive(text, "a finite number > 0")
}

/// Parses a tolerance: finite and > 0.
pub fn tolerance(text: &str) -> Result<f64, String> {
    let range = halfcar_core::integrate::TOLERANCE_RANGE;
    let show = |v: f64| halfcar_core::error::Num(v).to_string();
    let v = finite_positive_shown(text, range, show)?;
    if v > halfcar_core::integrate::MAX_TOLERANCE {
        return Err(format!("{}: allowed is {range}", show(v)));
    }
    Ok(v)
}

/// Parses a road spec (see `halfcar_core::road::RoadSpec`).
pub fn road(text: &str) -> Result<RoadSpec, String> {
    text.parse()
        .map_err(|e: halfcar_core::road::RoadError| e.to_string())
}

/// A road spec, boxed: it is large beside the other flags.
pub fn boxed_road(text: &str) -> Result<Box<RoadSpec>, String> {
    road(text).map(Box::new)
}

/// Parses how the speeds combine (`--over`).
pub fn over(text: &str) -> Result<AcrossSpeeds, String> {
    text.parse::<AcrossSpeeds>().map_err(|e| {
        let msg = e.to_string();
        msg.strip_prefix("over = ").unwrap_or(&msg).to_string()
    })
}

/// Parses an objective (`--objective`).
pub fn objective(text: &str) -> Result<Objective, String> {
    text.parse::<Objective>().map_err(|e| {
        let msg = e.to_string();
        msg.strip_prefix("objective = ").unwrap_or(&msg).to_string()
    })
}

/// The extension of a plot path: `svg` or `png`. Stdout (`-`) and what is not a file at all (a
/// device such as `/dev/null`, a FIFO), whose names carry no extension, get SVG.
pub fn plot_format(path: &std::path::Path) -> CliResult<&'static str> {
    let special = std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir());
    if crate::output::file::is_dash(path) || special {
        return Ok("svg");
    }
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => Ok("svg"),
        Some("png") => Ok("png"),
        _ => Err(CliError::input(format!(
            "--plot {}: allowed is a file name ending in .svg or .png",
            path.display()
        ))),
    }
}
