//! `halfcar optimise` for the peak response to an obstacle: the report and its figures.

use halfcar_core::error::Num;
use halfcar_core::units::report_kmh;

use halfcar_core::{Channel, LinearModel, Response, from_kmh, record};
use halfcar_modal::optimise::{Report, Settings, optimise_until};

use super::args::Args;
use super::shared::{history_chart, optimise_error, with_progress};
use crate::commands::write_report;
use crate::error::{CliError, CliResult};
use crate::output::write_file;
use crate::output::{Console, OutDir};
use crate::plot::{Panel, Series, svg};
use crate::vehicle::Loaded;

/// Runs a peak optimisation: the report, and exit 1 if a constraint cannot be met.
pub(crate) fn run(
    con: &mut Console<'_>,
    args: &Args,
    loaded: &Loaded,
    out: Option<OutDir<'_>>,
    settings: &Settings,
) -> CliResult {
    check_memory(settings, loaded.vehicle.positions().len())?;
    let result = with_progress(con, "peak", settings.objective.unit(), |show| {
        optimise_until(&loaded.vehicle, settings, show)
    });
    let report = result.map_err(optimise_error)?;
    let text = args.report.format.render(&report, || {
        let mut md = crate::report::optimise::markdown(&report, &loaded.label);
        if args.report.out.is_some() {
            md.push_str("\n## Figures\n\n![Peak, step and trust radius per iteration](history.svg)\n\n![Response before and after](response.svg)\n");
        }
        md
    })?;
    // The figures are drawn before the folder is touched.
    let figures = match &args.report.out {
        Some(_) => Some((
            history_svg(&report)?,
            response_svg(&loaded.vehicle, settings, &report)?,
        )),
        None => None,
    };
    write_report(con, out, args.report.format, &text, |con, d| {
        let (history, response) = figures.as_ref().expect("drawn when there is a folder");
        write_file(con, &d.join("history.svg"), history.as_bytes())?;
        write_file(con, &d.join("response.svg"), response.as_bytes())
    })?;
    if report.feasible {
        Ok(())
    } else {
        let what: Vec<String> = report
            .constraints
            .iter()
            .filter(|c| !c.holds)
            .map(|c| {
                format!(
                    "--{} {} {unit} (the best point found reaches {} {unit})",
                    c.name,
                    Num(c.limit),
                    Num::sig(c.value, 4),
                    unit = c.unit
                )
            })
            .collect();
        Err(CliError::Failed(format!(
            "infeasible: {} cannot be met; the report gives the best point found",
            what.join(", ")
        )))
    }
}

/// Refuses an optimisation whose sampled responses and sensitivities would not fit in
/// [`crate::commands::MAX_KEPT_BYTES`]: every evaluation keeps, per speed, each recorded quantity (the
/// objective's terms, one per axle for a travel or tyre-force limit, one for an acceleration
/// limit) and its derivative by each free damping value (at most one per axle) at every sample;
/// each worker thread (one per core, at most one per start) holds two evaluations, the current
/// point and the trial.
fn check_memory(s: &Settings, axles: usize) -> CliResult {
    let samples = (s.t_end / s.dt).floor() + 1.0;
    let quantities = s.objective.terms.len()
        + if s.max_travel.is_some() { axles } else { 0 }
        + if s.max_tyre_force.is_some() { axles } else { 0 }
        + usize::from(s.max_accel.is_some());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let evaluations = 2 * cores.min(s.starts.max(1));
    let per_sample = quantities * (1 + axles) * s.speeds.len() * evaluations;
    crate::commands::check_values(
        samples * per_sample as f64,
        &format!(
            "optimise keeps every sample's response and sensitivities in memory: {} samples x {per_sample} values (quantities {quantities}, x{} with their derivatives, x{} speeds, x{evaluations} evaluations held at once)",
            // A count, written whole (it is an integer however large).
            format_args!("{samples:.0}"),
            1 + axles,
            s.speeds.len()
        ),
        "raise --dt, lower --t-end, or give fewer --speeds or constraints",
    )
}

/// Peak per iteration; accepted steps and the trust radius (N·s/m, log scale) per iteration.
fn history_svg(r: &Report) -> CliResult<String> {
    history_chart(&r.history, "Peak", &r.objective, &r.unit, r.starts.best)
}

/// Bounce, pitch and acceleration before and after at the speed where the optimum is worst.
fn response_svg<M: LinearModel>(model: &M, s: &Settings, r: &Report) -> CliResult<String> {
    let worst = r
        .per_speed
        .iter()
        .max_by(|a, b| a.peak.total_cmp(&b.peak))
        .map_or(from_kmh(40.0), |p| p.speed);
    let run = |cb: &[f64]| -> CliResult<Response> {
        let mut m = model.clone();
        m.set_damping(cb)
            .map_err(|e| CliError::Failed(e.to_string()))?;
        // The optimiser's own run (its method too), so the figure shows what it optimised.
        let v = worst;
        let road = s.road(v).map_err(|e| CliError::Failed(e.to_string()))?;
        Ok(record(&m, &*road, &s.sim_options(v))?)
    };
    let (before, after) = (run(&r.initial_damping)?, run(&r.damping)?);
    let t = before.channel(Channel::Time).unwrap_or_default();
    let panel = |c: Channel, title: &str| {
        Panel::new(
            format!("{title} at {} km/h", report_kmh(worst)),
            "t (s)",
            format!("{} ({})", c.name(), c.unit()),
        )
        .with(Series::new(
            "before",
            t,
            before.channel(c).unwrap_or_default(),
        ))
        .with(Series::new(
            "after",
            t,
            after.channel(c).unwrap_or_default(),
        ))
    };
    let panels = [
        panel(Channel::Bounce, "Hull bounce"),
        panel(Channel::Pitch, "Hull pitch"),
        panel(Channel::BounceAccel, "Hull vertical acceleration"),
    ];
    svg(&panels, 900).map_err(|e| CliError::Failed(format!("cannot draw response.svg: {e}")))
}
