//! `halfcar paper`: the paper reproduced in one run (see [`crate::paper`]).

use std::path::PathBuf;

use halfcar_core::error::Num;
use halfcar_paper::{Settings, sweep};

use super::flags::{seconds, speed_kmh};
use crate::error::{CliError, CliResult};
use crate::output::{Console, OutDir, print};
use crate::paper;

/// Reproduce de Carvalho et al. (CNMAC 2017): its nine cases, Figures 1-6, its claims judged
/// against the computation, and a speed sweep that explains the pitch result.
///
/// The nine cases are the 4x4, 6x6 and 8x8 of Table 1 at 10, 40 and 60 km/h over the 0.1 m step
/// met by the front wheel at t = 1 s, t = 0..10 s, by RK4 as in the paper (steps split at every
/// wheel's step), with the exact matrix-exponential solution beside it.
///
/// Writes into DIR (replaced as a whole once complete; an interrupted run leaves the old DIR; a
/// folder that halfcar did not write, i.e. without its .halfcar-output file, is replaced only
/// with --force):
///   index.html                  the report: tables, claims, figures, model and assumptions
///   figure1.svg .. figure6.svg  the paper's figures (1, 3, 5 bounce; 2, 4, 6 pitch), and .png
///   sweep.svg, sweep.png        peak bounce and peak |pitch| against speed
///   summary.json, summary.md    peaks of the nine cases
///   claims.json                 each claim: id, words, holds, the numbers deciding it
///   sweep.json, sweep.csv       the sweep's numbers
///
/// Example:
///   halfcar paper --out paper-output
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Reproduce the paper (CNMAC 2017): nine cases, Figures 1-6, its claims, a speed sweep"
)]
pub struct Args {
    /// Output folder.
    #[arg(long, short, value_name = "DIR", default_value = "paper-output")]
    pub out: PathBuf,
    /// RK4 step in s (the paper's runs: 1e-3).
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// Highest speed of the sweep, km/h.
    #[arg(long, value_name = "KM/H", default_value = "120", value_parser = speed_kmh, allow_hyphen_values = true)]
    pub sweep_max: f64,
    /// Speed step of the sweep, km/h (the sweep starts at this speed and ends at --sweep-max,
    /// swept too when the step does not reach it).
    #[arg(long, value_name = "KM/H", default_value = "1", value_parser = speed_kmh, allow_hyphen_values = true)]
    pub sweep_step: f64,
    /// Write the figures as SVG only (no PNG).
    #[arg(long)]
    pub no_png: bool,
    /// Replace DIR even if halfcar did not write it (everything in it is lost).
    #[arg(long)]
    pub force: bool,
}

/// The most speeds a sweep takes.
const MAX_SWEEP_POINTS: usize = 10_000;

/// Runs the command; prints where the report is and the verdicts, one line each.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    if args.sweep_max < args.sweep_step {
        return Err(CliError::input(format!(
            "--sweep-max {}: allowed is >= --sweep-step {}",
            Num(args.sweep_max),
            Num(args.sweep_step)
        )));
    }
    // Each point is nine runs; past this the sweep is hours of work (or no memory at all).
    let points = sweep::count(args.sweep_step, args.sweep_max, args.sweep_step);
    if points > MAX_SWEEP_POINTS as f64 {
        return Err(CliError::input(format!(
            "--sweep-max {} with --sweep-step {}: {} sweep speeds, allowed is at most {MAX_SWEEP_POINTS}",
            Num(args.sweep_max),
            Num(args.sweep_step),
            Num(points)
        )));
    }
    let out = OutDir::new(&args.out, "paper", args.force);
    out.check()?;
    let settings = Settings {
        dt: args.dt,
        sweep_speeds: sweep::speeds(args.sweep_step, args.sweep_max, args.sweep_step)
            .into_iter()
            .map(halfcar_core::from_kmh)
            .collect(),
        ..Settings::default()
    };
    let r = paper::run(con, out, &settings, !args.no_png)?;
    let mut text = format!("wrote {}\n", args.out.join("index.html").display());
    for c in &r.claims {
        text.push_str(&format!(
            "{:<5} {}\n",
            if c.holds { "holds" } else { "fails" },
            c.id
        ));
    }
    print(con, &text)
}
