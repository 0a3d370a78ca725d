//! `halfcar ride-limit`: the ride-limited speed (absorbed power at the seat reaching 6 W) on
//! random terrain of given RMS roughness, found by a speed sweep of the frequency-domain random
//! response.

use std::fmt::Write as _;

use halfcar_core::error::Num;
use halfcar_core::road::{DEFAULT_BAND, RoadPsd};
use halfcar_core::units::report_kmh;
use halfcar_core::{LinearModel, from_kmh};
use halfcar_modal::{RideLimit, RideLimitOptions, Roughness, ride_limits};
use serde::Serialize;

use super::flags::ReportArgs;
use super::flags::{positive, seat};
use super::write_report;
use crate::error::{CliError, CliResult};
use crate::output::{Console, write_file};
use crate::plot::{Panel, Series, svg};
use crate::vehicle::{Loaded, VehicleArgs, parse_list};

/// The ride-limited speed per terrain roughness: the speed at which the absorbed power at the
/// seat (Pradko-Lee/Lins vertical weighting) reaches the limit, 6 W by default, on a random road
/// whose profile has the given RMS roughness.
///
/// Roughness is measured as the field measures it (US Army ride tests, NRMM): the RMS elevation
/// of the profile after its trend, a centred moving average over --baseline m (default 10), is
/// removed, so that swells the vehicle follows do not count as roughness; --measure band takes
/// the RMS over every wavelength of the band instead. The terrain PSD is
/// Gd(n) = Gd(n0)·(n/n0)^-w (ISO 8608 form, n0 = 0.1 cycle/m) on the band nmin..nmax, scaled so
/// that its roughness is the one given. Absorbed power comes from the frequency-domain random
/// response at each speed of the sweep (vmin to vmax every step km/h, vmax included), the crossing refined by
/// bisection. With --out DIR the report goes to DIR/report.md (or .json) and the plot to
/// DIR/ride-limit.svg.
///
/// Examples:
///   halfcar ride-limit --vehicle 8x8 --roughness 1,2,3,5
///   halfcar ride-limit --vehicle 4x4 --roughness 2,3 --seat 1.5 --format json > limits-4x4.json
///   halfcar ride-limit --vehicle 8x8 --measure band --roughness 5,8,12
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Ride-limited speed per terrain roughness (absorbed power at the seat reaching 6 W)",
    mut_arg("out", |a| a.help(OUT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Terrain RMS roughness values, cm, comma-separated (each 1e-6 to 1e4), as --measure
    /// defines them.
    #[arg(
        long,
        value_name = "CM,CM,..",
        default_value = "1,2,3,5",
        allow_hyphen_values = true
    )]
    pub roughness: String,
    /// What the roughness measures: detrended (RMS elevation after removing the moving average
    /// over --baseline, the field's definition) or band (RMS over every wavelength of
    /// nmin..nmax, the ISO 8608 profile's own RMS).
    #[arg(long, value_parser = crate::error::OneOf::<Measure>::new(), default_value = "detrended")]
    pub measure: Measure,
    /// Detrending baseline of --measure detrended, m: the length of the moving average removed
    /// (at least the band's shortest wavelength, 1/--nmax).
    #[arg(long, value_name = "M", default_value_t = halfcar_core::road::DETREND_BASELINE, value_parser = positive, allow_hyphen_values = true)]
    pub baseline: f64,
    /// Seat position, m ahead of the centre of gravity.
    #[arg(long, value_name = "M", default_value = "0", value_parser = seat, allow_hyphen_values = true)]
    pub seat: f64,
    /// Absorbed-power limit, W.
    #[arg(long, value_name = "W", default_value = "6", value_parser = positive, allow_hyphen_values = true)]
    pub limit: f64,
    /// Waviness w of the terrain PSD.
    #[arg(long, value_name = "W", default_value = "2", value_parser = positive, allow_hyphen_values = true)]
    pub w: f64,
    /// Lowest spatial frequency of the terrain, cycle/m.
    #[arg(long, value_name = "C/M", default_value_t = DEFAULT_BAND.0, value_parser = positive, allow_hyphen_values = true)]
    pub nmin: f64,
    /// Highest spatial frequency of the terrain, cycle/m.
    #[arg(long, value_name = "C/M", default_value_t = DEFAULT_BAND.1, value_parser = positive, allow_hyphen_values = true)]
    pub nmax: f64,
    /// Lowest speed of the sweep, km/h.
    #[arg(long, value_name = "KM/H", default_value = "1", value_parser = positive, allow_hyphen_values = true)]
    pub vmin: f64,
    /// Highest speed of the sweep, km/h.
    #[arg(long, value_name = "KM/H", default_value = "150", value_parser = positive, allow_hyphen_values = true)]
    pub vmax: f64,
    /// Step of the sweep, km/h (--vmax is swept too when the step does not reach it).
    #[arg(long, value_name = "KM/H", default_value = "1", value_parser = positive, allow_hyphen_values = true)]
    pub step: f64,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// What `--out` writes here (the flag itself is [`ReportArgs`]'s).
const OUT_HELP: &str = "Write the report and the plot into this folder. The folder is replaced as a whole, and only if halfcar wrote it (its .halfcar-output file) or it is empty, unless --force";

/// How `--roughness` is measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Measure {
    /// RMS elevation after removing a centred moving average over the baseline.
    Detrended,
    /// RMS elevation over the whole band.
    Band,
}

/// What `halfcar ride-limit` reports.
#[derive(Clone, Debug, Serialize)]
pub struct LimitReport {
    /// Vehicle label.
    pub vehicle: String,
    /// Seat position, m ahead of the centre of gravity.
    pub seat: f64,
    /// Limit, W.
    pub limit_w: f64,
    /// What the roughness measures: `detrended` or `band`.
    pub measure: Measure,
    /// The detrending baseline, m (`None` for `band`).
    pub baseline_m: Option<f64>,
    /// Terrain waviness.
    pub w: f64,
    /// Band, cycle/m.
    pub band: (f64, f64),
    /// One entry per roughness.
    pub limits: Vec<RideLimit>,
    /// Sweep speeds, km/h.
    pub sweep_kmh: Vec<f64>,
    /// Absorbed power at the seat per m² of the terrain's band variance (`band_rms_cm` squared,
    /// in m²) at each sweep speed, W/m² (absorbed power scales with the roughness squared).
    pub power_per_m2: Vec<f64>,
}

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let out = super::out_dir(
        args.report.out.as_deref(),
        "ride-limit",
        args.report.force,
        &args.vehicle.inputs(),
    )?;
    let report = compute(&loaded, &args)?;
    let text = args.report.format.render(&report, || markdown(&report))?;
    write_report(con, out, args.report.format, &text, |con, d| {
        let doc = svg(&plot(&report), 900)
            .map_err(|e| CliError::Failed(format!("cannot draw ride-limit.svg: {e}")))?;
        write_file(con, &d.join("ride-limit.svg"), doc.as_bytes())
    })
}

/// The flags checked and the sweep run: the report of `ride-limit`, and `speed-table`'s ride
/// half.
pub fn compute(loaded: &Loaded, args: &Args) -> CliResult<LimitReport> {
    let roughness = parse_list("--roughness", &args.roughness)?;
    if let Some(r) = roughness.iter().find(|r| !ROUGHNESS_CM.contains(*r)) {
        return Err(CliError::input(format!(
            "--roughness: {}: allowed is RMS heights in cm, each from {} to {}",
            Num(*r),
            Num(*ROUGHNESS_CM.start()),
            Num(*ROUGHNESS_CM.end())
        )));
    }
    // A moving average shorter than the band's shortest wavelength follows the terrain: what it
    // leaves is almost nothing, and a roughness scaled up to it is noise (inf below ~1e-100 m).
    let shortest = 1.0 / args.nmax;
    if args.measure == Measure::Detrended && args.baseline < shortest {
        return Err(CliError::input(format!(
            "--baseline {}: allowed is at least the band's shortest wavelength, 1/--nmax = {} m (a shorter moving average removes the roughness it measures)",
            Num(args.baseline),
            Num(shortest)
        )));
    }
    if args.vmax <= args.vmin {
        return Err(CliError::input(format!(
            "--vmax {}: allowed is > --vmin ({} km/h)",
            args.vmax, args.vmin
        )));
    }
    if (args.vmax - args.vmin) / args.step > 10_000.0 {
        return Err(CliError::input(format!(
            "--step {}: allowed is at most 10000 sweep points between --vmin and --vmax",
            args.step
        )));
    }
    // The sweep's power per speed and, per roughness, its crossings.
    super::check_kept(
        halfcar_core::grid::count(args.vmin, args.vmax, args.step) as u64,
        roughness.len() + 2,
        "ride-limit",
        "raise --step or give fewer --roughness values",
    )?;
    // The band and waviness are flags here, not parts of a --road spec.
    let unit = RoadPsd::with_rms(1.0, args.w, args.nmin, args.nmax).map_err(|e| match e {
        halfcar_core::road::RoadError::OutOfRange(r) => CliError::Setting(r),
        e => e.into(),
    })?;
    sweep(&loaded.vehicle, &loaded.label, &unit, &roughness, args)
}

/// The roughness values `--roughness` takes, cm: 10 nm to 100 m of RMS height, beyond any
/// terrain either way, and narrow enough that their squares (the PSD level, the absorbed power)
/// neither overflow nor underflow.
const ROUGHNESS_CM: std::ops::RangeInclusive<f64> = 1e-6..=1e4;

fn sweep<M: LinearModel>(
    model: &M,
    label: &str,
    unit: &RoadPsd,
    roughness: &[f64],
    args: &Args,
) -> CliResult<LimitReport> {
    let sweep_kmh = RideLimitOptions::speeds(args.vmin, args.vmax, args.step);
    let options = RideLimitOptions {
        seat: args.seat,
        limit_w: args.limit,
        measure: match args.measure {
            Measure::Band => Roughness::Band,
            Measure::Detrended => Roughness::Detrended {
                baseline: args.baseline,
            },
        },
        speeds: sweep_kmh.iter().copied().map(from_kmh).collect(),
        points: 1500,
    };
    let found = ride_limits(model, unit, roughness, &options)
        .map_err(|e| CliError::Modal(e).within("random response"))?;
    Ok(LimitReport {
        vehicle: label.to_string(),
        seat: args.seat,
        limit_w: args.limit,
        measure: args.measure,
        baseline_m: (args.measure == Measure::Detrended).then_some(args.baseline),
        w: unit.w,
        band: (unit.n_min, unit.n_max),
        limits: found.limits,
        sweep_kmh,
        power_per_m2: found.power_per_m2,
    })
}

/// The speed column of a roughness: the speed, or which end of the sweep it is beyond.
pub fn speed_words(r: &LimitReport, l: &RideLimit) -> String {
    let top = r.sweep_kmh[r.sweep_kmh.len() - 1];
    match (l.speed, l.below_sweep) {
        (Some(_), true) => format!("<= {}", Num(r.sweep_kmh[0])),
        (Some(v), false) => format!("{:.1}", report_kmh(v)),
        (None, _) => format!("> {} (not ride-limited)", Num(top)),
    }
}

/// What the roughness column means, in words, for the report.
fn measure_words(r: &LimitReport) -> String {
    match r.baseline_m {
        Some(l) => format!(
            "RMS elevation after removing a centred moving average over {} m (the field's detrended roughness, as in US Army / NRMM ride-limited speed curves)",
            Num(l)
        ),
        None => format!(
            "RMS elevation over every wavelength of {}..{} cycle/m (no detrending)",
            Num(r.band.0),
            Num(r.band.1)
        ),
    }
}

fn markdown(r: &LimitReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Ride-limited speed: {} (absorbed power {} W at the seat, {} m ahead of the CG)\n",
        r.vehicle,
        Num(r.limit_w),
        Num(r.seat)
    );
    let _ = writeln!(s, "Roughness: {}.\n", measure_words(r));
    let _ = writeln!(
        s,
        "Terrain: Gd(n) = Gd(n0)·(n/0.1)^-{} on {}..{} cycle/m, scaled to each roughness. Sweep {}..{} km/h.\n",
        Num(r.w),
        Num(r.band.0),
        Num(r.band.1),
        Num(r.sweep_kmh[0]),
        Num(r.sweep_kmh[r.sweep_kmh.len() - 1])
    );
    let _ = writeln!(
        s,
        "| roughness RMS (cm) | band RMS (cm) | Gd(n0) (1e-6 m³) | ISO 8608 class | ride-limited speed (km/h) |\n|---:|---:|---:|---|---:|"
    );
    for l in &r.limits {
        let speed = speed_words(r, l);
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {} | {speed} |",
            Num(l.roughness_cm),
            Num::sig(l.band_rms_cm, 3),
            l.gd_n0 * 1e6,
            l.iso_class
                .map_or_else(|| "outside A..H".to_string(), |c| format!("{c:?}"))
        );
    }
    for l in r.limits.iter().filter(|l| !l.below_limit_again.is_empty()) {
        let runs: Vec<String> = l
            .below_limit_again
            .iter()
            .map(|&(a, b)| format!("{}..{} km/h", Num(report_kmh(a)), Num(report_kmh(b))))
            .collect();
        let _ = writeln!(
            s,
            "\nAt {} cm the absorbed power falls below {} W again at {} (wheelbase filtering): the limit is first reached at the speed in the table.",
            Num(l.roughness_cm),
            Num(r.limit_w),
            runs.join(", ")
        );
    }
    let other = match r.measure {
        Measure::Detrended => "--measure band takes the RMS over the whole band instead",
        Measure::Band => {
            "--measure detrended (the default) removes the trend first, as the field does"
        }
    };
    let _ = writeln!(
        s,
        "\nThe band RMS is the same terrain's RMS over {}..{} cycle/m; {other}.",
        Num(r.band.0),
        Num(r.band.1)
    );
    s
}

fn plot(r: &LimitReport) -> Vec<Panel> {
    vec![limits_panel(r), power_panel(r)]
}

/// The ride-limited speed against roughness (the roughness values that reached the limit).
pub fn limits_panel(r: &LimitReport) -> Panel {
    let (x, y): (Vec<f64>, Vec<f64>) = r
        .limits
        .iter()
        .filter_map(|l| l.speed.map(|v| (l.roughness_cm, report_kmh(v))))
        .unzip();
    Panel::new(
        format!("Ride-limited speed ({} W): {}", Num(r.limit_w), r.vehicle),
        "RMS roughness (cm)",
        "speed (km/h)",
    )
    .with_subtitle(measure_subtitle(r))
    .with(Series::new("ride-limited speed", &x, &y))
}

fn measure_subtitle(r: &LimitReport) -> String {
    match r.baseline_m {
        Some(l) => format!("roughness: RMS elevation detrended over {} m", Num(l)),
        None => "roughness: RMS elevation over the whole band".to_string(),
    }
}

fn power_panel(r: &LimitReport) -> Panel {
    let measure = measure_subtitle(r);
    // Log power: every roughness's curve whole, the limit a level line across them.
    let mut power = Panel::new(
        "Absorbed power at the seat against speed",
        "speed (km/h)",
        "absorbed power (W)",
    )
    .with_subtitle(measure);
    power.y_scale = crate::plot::Scale::Log;
    for l in &r.limits {
        let s2 = (l.band_rms_cm / 100.0).powi(2);
        let p: Vec<f64> = r.power_per_m2.iter().map(|p| p * s2).collect();
        power = power.with(Series::new(
            format!("{} cm", Num(l.roughness_cm)),
            &r.sweep_kmh,
            &p,
        ));
    }
    let ends = [r.sweep_kmh[0], r.sweep_kmh[r.sweep_kmh.len() - 1]];
    power = power.with(Series::new(
        format!("{} W", Num(r.limit_w)),
        &ends,
        &[r.limit_w; 2],
    ));
    power
}
