//! `halfcar speed-table`: the two VEHDYN curves a mobility study hands to NRMM, for one vehicle
//! in one report: the ride-limited speed against RMS roughness (`ride-limit`'s computation) and
//! the shock-limited speed against obstacle height (`shock-limit`'s).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Parser;
use halfcar_core::error::Num;
use halfcar_core::ride::Bound;
use halfcar_core::units::report_kmh;
use halfcar_core::with_vehicle;
use serde::Serialize;

use super::ride_limit::{self, LimitReport};
use super::shock_limit::{self, ShockArgs, ShockReport};
use crate::error::{CliError, CliResult, OneOf};
use crate::output::{Console, emit, write_file};
use crate::plot::svg;
use crate::vehicle::VehicleArgs;

/// The speed table of a vehicle (NRMM's VEHDYN curves): the ride-limited speed against RMS
/// terrain roughness (absorbed power at the seat reaching --limit-w, as `halfcar ride-limit`
/// computes it) and the shock-limited speed against obstacle height (the seat's vertical
/// acceleration, low-passed at --cutoff-hz, peaking at --limit-g over a half-round, as
/// `halfcar shock-limit` computes it), with one seat and one speed range for both.
///
/// The ride curve sweeps --vmin..--vmax every 1 km/h (each crossing refined); the shock curve
/// runs the grid --vmin, --vmin + --step, .., --vmax and bisects its first crossing to 0.1 km/h.
/// --format csv writes one row per point: curve (ride or shock), the input and its unit, the
/// speed in km/h (empty when the limit is not reached in the range) and the bound. With --out
/// DIR everything goes into the folder: report.md, report.json, speed-table.csv and the figure
/// speed-table.svg (both curves, one panel each).
///
/// Examples:
///   halfcar speed-table --vehicle 8x8 --seat 1.2
///   halfcar speed-table --vehicle 8x8 --seat 1.2 --roughness 1,2,3,5,8 --format csv
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Ride- and shock-limited speed of one vehicle (NRMM's VEHDYN curves) in one report"
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Terrain RMS roughness values, cm, comma-separated (each > 0), detrended over 10 m as
    /// `ride-limit` measures them.
    #[arg(
        long,
        value_name = "CM,CM,..",
        default_value = "1,2,3,4,5,6,8",
        allow_hyphen_values = true
    )]
    pub roughness: String,
    /// Absorbed-power limit of the ride curve, W.
    #[arg(long, value_name = "W", default_value = "6", value_parser = super::flags::positive, allow_hyphen_values = true)]
    pub limit_w: f64,
    /// The obstacles, the shock measure, the speed range and the runs.
    #[command(flatten)]
    pub shock: ShockArgs,
    /// What to print: md (tables for people), json (for programs) or csv (one row per point).
    #[arg(long, value_parser = OneOf::<TableFormat>::new(), default_value = "md")]
    pub format: TableFormat,
    /// Write report.md, report.json, speed-table.csv and speed-table.svg into this folder
    /// instead of printing. The folder is replaced as a whole, and only if halfcar wrote it (its
    /// .halfcar-output file) or it is empty, unless --force.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// With --out: replace the folder even if halfcar did not write it (everything in it is lost).
    #[arg(long)]
    pub force: bool,
}

/// `--format` of `speed-table`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TableFormat {
    /// Markdown tables.
    Md,
    /// JSON.
    Json,
    /// One CSV row per point of either curve.
    Csv,
}

/// What `halfcar speed-table` reports.
#[derive(Clone, Debug, Serialize)]
pub struct SpeedTable {
    /// Vehicle label.
    pub vehicle: String,
    /// Seat position, m ahead of the centre of gravity.
    pub seat_m: f64,
    /// The ride-limited speed per roughness, as `ride-limit --format json` writes it.
    pub ride: LimitReport,
    /// The shock-limited speed per height, as `shock-limit --format json` writes it.
    pub shock: ShockReport,
}

/// Step of the ride curve's sweep, km/h (its crossings are refined between sweep speeds).
const RIDE_STEP_KMH: f64 = 1.0;

/// `ride-limit`'s flags, parsed from text so that every default is the command's own.
#[derive(Parser)]
struct RideOnly {
    #[command(flatten)]
    args: ride_limit::Args,
}

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let out = super::out_dir(
        args.out.as_deref(),
        "speed-table",
        args.force,
        &args.vehicle.inputs(),
    )?;
    let s = &args.shock;
    let text = |v: f64| v.to_string();
    let ride_args = [
        "ride-limit".to_string(),
        "--roughness".into(),
        args.roughness.clone(),
        "--seat".into(),
        text(s.seat),
        "--limit".into(),
        text(args.limit_w),
        "--vmin".into(),
        text(s.vmin),
        "--vmax".into(),
        text(s.vmax),
        "--step".into(),
        text(RIDE_STEP_KMH),
    ];
    let mut ride_flags = RideOnly::try_parse_from(ride_args)
        .map_err(|e| CliError::input(e.render().to_string().lines().next().unwrap_or("")))?
        .args;
    ride_flags.vehicle = args.vehicle.clone();
    // The shock half checks the speed range first: its message names the flags of this command.
    let shock =
        with_vehicle!(&loaded.vehicle, m => shock_limit::compute(con, m, &loaded.label, s))?;
    let ride = ride_limit::compute(&loaded, &ride_flags)?;
    for w in &shock.warnings {
        crate::output::warn(con, w);
    }
    let table = SpeedTable {
        vehicle: loaded.label.clone(),
        seat_m: s.seat,
        ride,
        shock,
    };
    let json = || -> CliResult<String> { Ok(serde_json::to_string_pretty(&table)? + "\n") };
    match out {
        None => {
            let text = match args.format {
                TableFormat::Md => markdown(&table, false),
                TableFormat::Json => json()?,
                TableFormat::Csv => csv(&table),
            };
            emit(con, None, |w| w.write_all(text.as_bytes()))
        }
        Some(dir) => dir.replace(|d| {
            write_file(con, &d.join("report.md"), markdown(&table, true).as_bytes())?;
            write_file(con, &d.join("report.json"), json()?.as_bytes())?;
            write_file(con, &d.join("speed-table.csv"), csv(&table).as_bytes())?;
            let doc = svg(&plot(&table), 900)
                .map_err(|e| CliError::Failed(format!("cannot draw speed-table.svg: {e}")))?;
            write_file(con, &d.join("speed-table.svg"), doc.as_bytes())
        }),
    }
}

/// One row per point: `curve,input,unit,speed_kmh,bound`.
fn csv(t: &SpeedTable) -> String {
    let mut s = String::from("curve,input,unit,speed_kmh,bound\n");
    for l in &t.ride.limits {
        let bound = match (l.speed, l.below_sweep) {
            (Some(_), true) => Bound::BelowVmin,
            (Some(_), false) => Bound::Reached,
            (None, _) => Bound::AboveVmax,
        };
        let speed = match bound {
            Bound::Reached => Num(report_kmh(l.speed.expect("reached"))).to_string(),
            _ => String::new(),
        };
        let _ = writeln!(
            s,
            "ride,{},cm_rms,{speed},{}",
            Num(l.roughness_cm),
            bound.name()
        );
    }
    for l in &t.shock.limits {
        let speed = l.speed_kmh.map_or_else(String::new, |v| Num(v).to_string());
        let _ = writeln!(s, "shock,{},m,{speed},{}", Num(l.height_m), l.bound.name());
    }
    s
}

fn markdown(t: &SpeedTable, with_plot: bool) -> String {
    let (r, k) = (&t.ride, &t.shock);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Speed table: {} (seat {} m ahead of the CG)\n",
        t.vehicle,
        Num(t.seat_m)
    );
    let _ = writeln!(
        s,
        "The two VEHDYN curves of NRMM: the ride-limited speed on random terrain (absorbed power {} W at the seat) and the shock-limited speed over a half-round ({} g at the seat, {} Hz low-pass), both for speeds {}..{} km/h.\n",
        Num(r.limit_w),
        Num(k.limit_g),
        Num(k.cutoff_hz),
        Num(k.vmin_kmh),
        Num(k.vmax_kmh)
    );
    let _ = writeln!(s, "## Ride-limited speed against roughness\n");
    let _ = writeln!(
        s,
        "Roughness: RMS elevation after removing a centred moving average over {} m (as `halfcar ride-limit` measures it).\n",
        Num(r.baseline_m.unwrap_or(halfcar_core::road::DETREND_BASELINE))
    );
    let _ = writeln!(
        s,
        "| roughness RMS (cm) | ride-limited speed (km/h) |\n|---:|---:|"
    );
    for l in &r.limits {
        let _ = writeln!(
            s,
            "| {} | {} |",
            Num(l.roughness_cm),
            ride_limit::speed_words(r, l)
        );
    }
    let _ = writeln!(s, "\n## Shock-limited speed against obstacle height\n");
    let _ = writeln!(
        s,
        "Obstacle: {}. The speed is the first crossing: the lowest grid speed (every {} km/h) whose peak reaches the limit, bisected to {} km/h (as `halfcar shock-limit` finds it).\n",
        k.obstacle,
        Num(k.step_kmh),
        Num(k.resolution_kmh)
    );
    let _ = writeln!(
        s,
        "| height (m) | height (in) | shock-limited speed (km/h) | peak there (g) |\n|---:|---:|---:|---:|"
    );
    for l in &k.limits {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} |",
            Num::sig(l.height_m, 4),
            Num::sig(l.height_m / 0.0254, 3),
            shock_limit::speed_words(k, l),
            l.peak.peak_g
        );
    }
    if !k.warnings.is_empty() {
        let _ = writeln!(s, "\n## Warnings\n");
        for w in &k.warnings {
            let _ = writeln!(s, "- {w}");
        }
    }
    if with_plot {
        let _ = writeln!(s, "\n![Ride- and shock-limited speed](speed-table.svg)");
    }
    s
}

fn plot(t: &SpeedTable) -> Vec<crate::plot::Panel> {
    vec![
        ride_limit::limits_panel(&t.ride),
        shock_limit::plot(&t.shock),
    ]
}
