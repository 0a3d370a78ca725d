//! `halfcar paper`: reproduces de Carvalho et al. (CNMAC 2017) in one run — the nine cases of
//! Figures 1-6, the figures themselves, the paper's claims judged against the computation, and a
//! speed sweep that explains the pitch result — into one folder.
//!
//! The work is split as: [`cases`] (the nine runs, RK4 beside the exact solution), [`sweep`]
//! (peaks against speed), [`timescales`] (modal periods against the wheelbase delay), [`claims`]
//! (each claim, its verdict and the numbers that decide it), then the writers [`summary`],
//! [`figures`] and [`html`]. [`compute`] does the numbers, [`write_into`] the files, and [`run`]
//! both, replacing the output folder as a whole.

pub mod cases;
pub mod claims;
pub mod damping;
pub mod explain;
pub mod figures;
pub mod html;
pub mod summary;
pub mod sweep;
pub mod timescales;

use std::path::Path;

use halfcar_core::PaperLayout;
use indicatif::ProgressBar;
use rayon::prelude::*;

use crate::error::{CliError, CliResult};
use crate::output::{OutDir, interrupt};
use cases::CaseRuns;
use claims::Claim;
use sweep::SweepSeries;
use timescales::Timescales;

/// How to run the reproduction. [`Settings::default`] is the paper's: RK4 at 1 ms, and a sweep
/// from 1 to 120 km/h every 1 km/h.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// RK4 step, and output step, s.
    pub dt: f64,
    /// Speeds of the sweep, km/h, ascending.
    pub sweep_speeds: Vec<f64>,
    /// Speeds far above the sweep, km/h, ascending, at which the limit v → ∞ of the pitch is
    /// checked (eq. 4: the delays vanish).
    pub limit_speeds: Vec<f64>,
    /// Also write a PNG beside each SVG figure.
    pub png: bool,
    /// Show a progress bar for the sweep on stderr (only ever when stderr is a terminal).
    pub progress: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            dt: 1e-3,
            sweep_speeds: sweep::speeds(1.0, 120.0, 1.0),
            limit_speeds: vec![240.0, 480.0, 1200.0, 12_000.0],
            png: true,
            progress: false,
        }
    }
}

/// Everything the report shows.
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// The settings it was computed with.
    pub settings: Settings,
    /// The nine cases, in [`halfcar_core::cases::paper_cases`] order.
    pub cases: CaseRuns,
    /// Peaks against speed, one series per layout (4x4, 6x6, 8x8).
    pub sweep: [SweepSeries; 3],
    /// Peaks at [`Settings::limit_speeds`], one series per layout.
    pub limit: [SweepSeries; 3],
    /// Modal periods of each layout.
    pub timescales: Vec<Timescales>,
    /// The equal-total-damping check of the paper's explanation of the bounce result.
    pub damping: Vec<damping::DampingPoint>,
    /// The paper's claims, judged.
    pub claims: Vec<Claim>,
}

/// Computes the nine cases, the sweep, the time scales and the claims.
pub fn compute(settings: &Settings) -> CliResult<Reproduction> {
    if !(settings.dt.is_finite() && settings.dt > 0.0) {
        return Err(CliError::input(format!(
            "--dt {}: allowed is finite and > 0 s",
            settings.dt
        )));
    }
    for (name, speeds) in [
        ("sweep speeds", &settings.sweep_speeds),
        ("limit speeds", &settings.limit_speeds),
    ] {
        let ascending = speeds.windows(2).all(|w| w[0] < w[1]);
        if speeds.is_empty() || !ascending || !speeds.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(CliError::input(format!(
                "{name} {speeds:?}: allowed is at least one speed, finite, > 0 km/h, ascending"
            )));
        }
    }
    check_memory(settings)?;
    let bar = if settings.progress {
        let work = PaperLayout::ALL
            .iter()
            .flat_map(|&v| {
                settings
                    .sweep_speeds
                    .iter()
                    .map(move |s| sweep::work(v, *s, settings.dt))
            })
            .sum();
        crate::progress::bar(work, "paper: speed sweep (RK4 steps)")
    } else {
        ProgressBar::hidden()
    };
    let bar = &bar;
    let ((cases, sweep), (limit, timescales)) = rayon::join(
        || {
            rayon::join(
                || cases::run_cases(settings.dt),
                || sweep::run_sweep(&settings.sweep_speeds, settings.dt, bar),
            )
        },
        || {
            rayon::join(
                || sweep::run_sweep(&settings.limit_speeds, settings.dt, &ProgressBar::hidden()),
                || {
                    PaperLayout::ALL
                        .par_iter()
                        .map(|&v| timescales::timescales(v, settings.dt))
                        .collect::<CliResult<Vec<_>>>()
                },
            )
        },
    );
    interrupt::check()?;
    let (cases, sweep, limit, timescales) = (cases?, sweep?, limit?, timescales?);
    let damping = damping::equal_total_damping(settings.dt)?;
    let claims = claims::judge(&cases, &sweep, &limit, &timescales, &damping);
    Ok(Reproduction {
        settings: settings.clone(),
        cases,
        sweep,
        limit,
        timescales,
        damping,
        claims,
    })
}

/// Writes every file of the report into `dir`, which must exist (the files are rendered in
/// parallel).
pub fn write_into(r: &Reproduction, dir: &Path) -> CliResult {
    let write = |name: &str, bytes: &[u8]| {
        interrupt::check()?;
        std::fs::write(dir.join(name), bytes)
            .map_err(|e| CliError::Io(format!("cannot write {name}: {e}")))
    };
    let figures = figures::all(r);
    let rendered: Vec<(String, String, Option<Vec<u8>>)> = figures
        .par_iter()
        .map(|f| -> CliResult<_> {
            let svg = f
                .svg()
                .map_err(|e| CliError::Failed(format!("{}: {e}", f.stem)))?;
            let png = if r.settings.png {
                Some(
                    crate::plot::svg_to_png(&svg, figures::PNG_SCALE)
                        .map_err(|e| CliError::Failed(format!("{}: {e}", f.stem)))?,
                )
            } else {
                None
            };
            Ok((f.stem.clone(), svg, png))
        })
        .collect::<CliResult<_>>()?;
    for (stem, svg, png) in &rendered {
        write(&format!("{stem}.svg"), svg.as_bytes())?;
        if let Some(png) = png {
            write(&format!("{stem}.png"), png)?;
        }
    }
    let json = |v: &serde_json::Value| {
        let mut s = serde_json::to_string_pretty(v).expect("JSON values serialise");
        s.push('\n');
        s
    };
    write("summary.json", json(&summary::json(r)).as_bytes())?;
    write("summary.md", summary::markdown(r).as_bytes())?;
    write("claims.json", json(&claims::json(&r.claims)).as_bytes())?;
    write("sweep.json", json(&summary::sweep_json(r)).as_bytes())?;
    write("sweep.csv", summary::sweep_csv(r).as_bytes())?;
    let svgs: Vec<(&figures::Figure, &str)> = figures
        .iter()
        .zip(&rendered)
        .map(|(f, (_, svg, _))| (f, svg.as_str()))
        .collect();
    write("index.html", html::page(r, &svgs).as_bytes())?;
    Ok(())
}

/// Computes the reproduction and writes it to `out`, replacing any folder there only once the
/// new one is complete (see [`OutDir::replace`]).
pub fn run(out: OutDir<'_>, settings: &Settings) -> CliResult<Reproduction> {
    let r = compute(settings)?;
    out.replace(|dir| write_into(&r, dir))?;
    Ok(r)
}

/// Refuses settings whose nine cases would not fit in [`crate::commands::MAX_KEPT_VALUES`]:
/// each keeps every RK4 sample of every channel, and the exact run every
/// [`cases::EXACT_STRIDE`]-th (the sweep keeps only peaks).
fn check_memory(settings: &Settings) -> CliResult {
    let values: f64 = halfcar_core::cases::paper_cases()
        .iter()
        .map(|c| {
            let samples = c.options(halfcar_core::Method::Rk4, settings.dt).steps() as f64 + 1.0;
            let channels = halfcar_core::channels(c.layout.axles()).len() as f64;
            samples * channels * (1.0 + 1.0 / cases::EXACT_STRIDE as f64)
        })
        .sum();
    crate::commands::check_values(
        values,
        &format!(
            "paper keeps every sample of its nine cases in memory (every channel, at --dt {} s)",
            halfcar_core::error::Num(settings.dt)
        ),
        "raise --dt",
    )
}
