//! `halfcar optimise`: damping coefficients that minimise the peak response to an obstacle
//! (`peak`), or RMS responses on a random road and the front between two of them (`rms`). The
//! flags are `args`; what both kinds share (error mapping, progress, the history figure) is
//! `shared`.

mod args;
mod peak;
mod rms;
mod shared;

pub use args::Args;

use crate::error::CliResult;
use crate::output::Console;

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    if let Some(note) = crate::vehicle::linearised_note(&loaded.vehicle) {
        // The time-domain check of the optimum runs the full model.
        crate::output::warn(con, format!("the optimiser's objectives: {note}"));
    }
    let mut inputs = args.vehicle.inputs();
    if let Some(r) = &args.road {
        inputs.extend(r.csv_path().map(|p| ("--road", p)));
    }
    let out = crate::commands::out_dir(
        args.report.out.as_deref(),
        "optimise",
        args.report.force,
        &inputs,
    )?;
    let settings = args.settings()?;
    // The same RK4 warnings as `simulate`'s, at each end of the damping box.
    let warnings = halfcar_modal::optimise::rk4_warnings(&loaded.vehicle, &settings)
        .map_err(shared::optimise_error)?;
    for w in warnings {
        crate::output::warn(con, w);
    }
    if let Some(pair) = &args.front {
        return rms::run_front(con, &args, &loaded, out, &settings, pair);
    }
    if settings.objective.is_rms() {
        return rms::run(con, &args, &loaded, out, &settings);
    }
    peak::run(con, &args, &loaded, out, &settings)
}
