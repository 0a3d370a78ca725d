//! `halfcar modes`: natural frequencies, damping ratios and mode shapes of a vehicle.

use halfcar_modal::{ModalAnalysis, ModalReport};

use super::flags::ReportArgs;
use super::write_report;
use crate::error::{CliError, CliResult};
use crate::output::{Console, write_file};
use crate::plot::shape::{ShapePlotOptions, mode_shape_svg};
use crate::vehicle::VehicleArgs;

/// Modal analysis: the undamped modes (K φ = ω² M φ: natural frequency in Hz, mass-normalised
/// shape, kind from the kinetic-energy shares: bounce, pitch, wheel-hop, coupled), the damped
/// modes (eigenvalues of the state matrix: natural and damped frequency in Hz, damping ratio),
/// real eigenvalues (overdamped motion, 1/s), the residual of every mode, and notes (e.g. which
/// modes an axle at the centre of gravity cannot excite).
///
/// The report (markdown or JSON) goes to stdout. With --out DIR it goes to DIR/report.md (or
/// report.json) with one picture per undamped mode, DIR/mode-1.svg .. mode-K.svg: the hull as a
/// beam over its springs and wheels, at rest and deformed by the mode.
///
/// JSON keys: undamped[].{frequency_hz, kind, shape.{bounce, pitch, wheels[]}, energy, residual},
/// damped[].{natural_frequency_hz, damped_frequency_hz, damping_ratio, kind, eigenvalue, shape,
/// residual}, real_eigenvalues[] (1/s), notes[], warnings[]; lists ascending in frequency.
///
/// Examples:
///   halfcar modes --vehicle 8x8
///   halfcar modes --vehicle 6x6 --format json > modes-6x6.json
///   halfcar modes --vehicle 4x4 --out modes-4x4
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file); 1 an eigensolver failed or a file
/// could not be written.
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Modal analysis: natural frequencies, damping ratios and mode shapes",
    mut_arg("out", |a| a.help(OUT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// What `--out` writes here (the flag itself is [`ReportArgs`]'s).
const OUT_HELP: &str = "Write the report and the mode-shape SVGs into this folder instead of printing the report. The folder is replaced as a whole, and only if halfcar wrote it (its .halfcar-output file) or it is empty, unless --force";

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let out = super::out_dir(
        args.report.out.as_deref(),
        "modes",
        args.report.force,
        &args.vehicle.inputs(),
    )?;
    let analysis = ModalAnalysis::of(&loaded.vehicle)?;
    let mut report = ModalReport::new(&loaded.label, &analysis);
    if let Some(note) = crate::vehicle::linearised_note(&loaded.vehicle) {
        crate::output::warn(con, &note);
        report.notes.push(note);
    }
    let name = |k: usize| format!("mode-{}.svg", k + 1);
    let images: Vec<String> = match args.report.out {
        Some(_) => (0..analysis.undamped.len()).map(name).collect(),
        None => Vec::new(),
    };
    let text = args
        .report
        .format
        .render(&report, || crate::report::modes::markdown(&report, &images))?;
    write_report(con, out, args.report.format, &text, |con, d| {
        for (k, mode) in analysis.undamped.iter().enumerate() {
            let svg = mode_shape_svg(
                &analysis.positions,
                mode,
                k + 1,
                &ShapePlotOptions::default(),
            )
            .map_err(|e| CliError::Failed(format!("cannot draw {}: {e}", name(k))))?;
            write_file(con, &d.join(name(k)), svg.as_bytes())?;
        }
        Ok(())
    })
}
