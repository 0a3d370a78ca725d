//! `halfcar optimise`: damping coefficients that minimise the peak response to the paper's step.

use halfcar_core::error::Num;
use std::ops::ControlFlow;
use std::time::Duration;

use halfcar_core::road::RoadSpec;
use halfcar_core::{LinearModel, Response, kmh, record};
use halfcar_modal::optimise::{
    HistoryEntry, Objective, OptimiseError, OptimiseRoad, Output, Over, Progress, Report, Settings,
    optimise_until,
};
use indicatif::{ProgressBar, ProgressStyle};

use super::flags::ReportArgs;
use super::flags::{boxed_road, objective, over, seconds, speed_kmh};
use super::write_report;
use crate::error::{CliError, CliResult};
use crate::output::write_file;
use crate::plot::{Panel, Scale, Series, svg};
use crate::vehicle::{VehicleArgs, parse_list};

/// Optimise the damping: per-axle damping coefficients Cb_i in [c-min, c-max] that minimise the
/// peak over the samples t = k·dt in [0, T] of |y(t)| after the paper's step (0.1 m, met by the
/// front wheel at t = 1 s), y being the hull's bounce (m), pitch (rad), vertical acceleration
/// (accel, m/s^2) or a weighted set, worst case over the speeds.
///
/// Method: sequential convex QPs (clarabel) in epigraph form with a trust region, on exact
/// forward sensitivities of the sampled response; each start stops on a small step, a small
/// predicted decrease or the iteration cap, and says which. The peak is not convex in the
/// damping, so several starts run (the vehicle's own damping, mixes of the box corners, a seeded
/// spread) and the best is reported with how many starts reached it.
///
/// Constraints (--max-travel, --max-tyre-force, --max-accel) are checked on the true response
/// at the end. A set that cannot be met is reported as infeasible, naming the constraint, at the
/// best point found, with exit status 1.
///
/// The report (markdown or JSON) goes to stdout. With --out DIR it goes to DIR/report.md (or
/// report.json) with DIR/history.svg (peak, step and trust radius per iteration) and
/// DIR/response.svg (bounce, pitch and acceleration before and after, at the worst speed).
///
/// JSON keys: damping[] (N·s/m, one per axle), peak, initial_peak, iterations, stop_reason,
/// per_speed[].{speed_kmh, peak}, history[].{iteration, peak, step}, constraints[].{name,
/// limit, value, holds}; then feasible, infeasible[], initial_damping[], reduction_pct,
/// tradeoff[], starts, per_start[] and the settings.
///
/// Examples:
///   halfcar optimise --vehicle 4x4 --speed 40 --objective bounce --c-min 5000 --c-max 80000
///   halfcar optimise --vehicle 8x8 --speeds 10,40,60 --groups 1,1,2,2 --out opt-8x8
///   halfcar optimise --vehicle 6x6 --objective bounce=1,pitch=10 --max-travel 0.08 --format json
///   halfcar optimise --vehicle 4x4 --road bump:h=0.05,length=1,t=1 --objective accel
///   halfcar optimise --vehicle 8x8 --road iso8608:C --speed 60 --max-travel-rms 0.015
///   halfcar optimise --road iso8608:C --speed 60 --front accel_wk_rms,tyre_load_rms --points 21
///
/// On a random road (--road iso8608:...) the objectives are RMS values in the frequency domain
/// (|H(f)|^2 times the road PSD in time over the road's band, each wheel's delay included, on
/// the grid of `halfcar ride`), with analytic gradients with respect to each damping value from
/// the same complex solves; the same SQP minimises them (a max over wheels and speeds is an
/// epigraph, as a peak's lobes). The optimum is then simulated on the road's generated profile
/// and its RMS from the record (with the record's 1σ statistical spread) reported beside the
/// frequency-domain value. Peak objectives are refused on a random road, RMS ones elsewhere.
/// RMS JSON keys: damping[], value, initial_value, objective, per_speed[].{speed_kmh, value},
/// constraints[].{name, limit, value, holds}, verified.{time_domain, spread}, iterations,
/// stop_reason, starts, per_start[]; --out DIR adds history.svg and psd.svg (seat acceleration
/// and worst tyre force PSDs before and after). --front A,B writes front[].{damping[],
/// objectives{A, B}} and, with --out, front.csv and front.svg.
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file); 1 the constraints cannot be met
/// (the report is still written), the simulated record disagrees with the frequency domain by
/// more than 3 spreads, a QP failed, or a file could not be written.
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Optimise the per-axle damping for the least peak bounce, pitch or acceleration"
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Speed in km/h (> 0).
    #[arg(long, value_name = "KM/H", value_parser = speed_kmh, allow_hyphen_values = true, conflicts_with = "speeds")]
    pub speed: Option<f64>,
    /// Several speeds in km/h, comma-separated: the objective is the worst case over them
    /// [default: 40, or --speed].
    #[arg(long, value_name = "KM/H,..")]
    pub speeds: Option<String>,
    /// The road: the paper's step (default), any obstacle or profile `simulate` takes (peak
    /// objectives), or an ISO 8608 random road iso8608:CLASS (RMS objectives in the frequency
    /// domain; its generated profile is the record the optimum is verified on). Kinds:
    /// step, ramp, bump, cosine, pothole, iso8608, csv:PATH.
    #[arg(long, value_name = "SPEC", value_parser = boxed_road)]
    pub road: Option<Box<RoadSpec>>,
    /// What to minimise. Peaks (obstacle roads): bounce, pitch, accel, or weighted peaks like
    /// bounce=1,pitch=10 (the largest weighted peak counts). RMS values (random roads):
    /// bounce_rms (m), pitch_rms (rad), accel_rms (m/s^2 at the CG), accel_wk_rms (ISO 2631-1
    /// Wk-weighted, m/s^2 at --seat), tyre_load_rms (largest wheel's, N), travel_rms (largest
    /// axle's, m), or weighted sums like accel_wk_rms=1,tyre_load_rms=1e-4 [default: bounce, or
    /// accel_wk_rms on a random road].
    #[arg(long, value_name = "SPEC", value_parser = objective)]
    pub objective: Option<Objective>,
    /// Over several --speeds: the worst case, or the mean (RMS objectives only).
    #[arg(long, value_name = "HOW", default_value = "worst", value_parser = over)]
    pub over: Over,
    /// Seat position for accel_wk_rms, m ahead of the centre of gravity.
    #[arg(
        long,
        value_name = "M",
        default_value = "0",
        allow_hyphen_values = true
    )]
    pub seat: f64,
    /// Lower bound of every damping coefficient, N·s/m (>= 0).
    #[arg(
        long,
        value_name = "N·S/M",
        default_value = "5000",
        allow_hyphen_values = true
    )]
    pub c_min: f64,
    /// Upper bound of every damping coefficient, N·s/m (> c-min).
    #[arg(
        long,
        value_name = "N·S/M",
        default_value = "80000",
        allow_hyphen_values = true
    )]
    pub c_max: f64,
    /// Tie axles: one label per axle, front to rear; axles with the same label share one value,
    /// label 0 keeps the vehicle's damping (e.g. 1,1,2,2: front pair and rear pair) [default:
    /// every axle its own damper].
    #[arg(long, value_name = "L,L,..", conflicts_with = "symmetric")]
    pub groups: Option<String>,
    /// Tie each axle to its mirror image about the centre of gravity (l_j = -l_i), nothing else.
    #[arg(long)]
    pub symmetric: bool,
    /// Limit on the peak suspension deflection |Zb + l·θ - Zw| of every axle, m.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub max_travel: Option<f64>,
    /// Limit on the peak tyre force change |Kw·(zr - Zw)| of every wheel, N. It cannot go below
    /// Kw·h (125 kN with Table 1 and the 0.1 m step): the tyre takes the step before any damper
    /// can act.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub max_tyre_force: Option<f64>,
    /// Limit on the peak hull vertical acceleration at the centre of gravity, m/s^2.
    #[arg(long, value_name = "M/S^2", allow_hyphen_values = true)]
    pub max_accel: Option<f64>,
    /// Limit on the RMS suspension deflection of every axle on a random road, m.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub max_travel_rms: Option<f64>,
    /// Limit on the RMS dynamic tyre force of every wheel on a random road, N.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub max_tyre_load_rms: Option<f64>,
    /// Limit on every wheel's RMS dynamic tyre force over its static load on a random road.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub max_tyre_load_ratio: Option<f64>,
    /// The Pareto front between two RMS objectives on a random road, e.g.
    /// accel_wk_rms,tyre_load_rms: the first minimised with the second bounded, swept between the
    /// two single-objective optima (epsilon-constraint).
    #[arg(long, value_name = "A,B")]
    pub front: Option<String>,
    /// Points of the --front (2 to 200).
    #[arg(long, value_name = "N", default_value = "21", requires = "front")]
    pub points: usize,
    /// Number of starting points (1 to 1000).
    #[arg(long, default_value = "4")]
    pub starts: usize,
    /// Seed of the spread of starting points.
    #[arg(long, default_value = "1")]
    pub seed: u64,
    /// Iteration cap per start (1 to 10000).
    #[arg(long, default_value = "50")]
    pub max_iterations: usize,
    /// End time in s.
    #[arg(long, value_name = "S", default_value = "10", value_parser = seconds, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Output step (and RK4 step) in s.
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// How an optimisation failure reaches the user: settings are theirs to fix (exit 2), a solver
/// failure is not (exit 1).
pub(super) fn optimise_error(e: OptimiseError) -> CliError {
    match e {
        OptimiseError::OutOfRange(r) => CliError::Input(crate::error::flag_message(&r)),
        OptimiseError::InvalidSetting {
            field,
            value,
            allowed,
        } => CliError::Input(format!(
            "--{} = {value}: allowed is {}",
            crate::error::flag_of(field),
            crate::error::flags_in(&allowed)
        )),
        OptimiseError::Groups(_) | OptimiseError::Layout(_) => CliError::Input(e.to_string()),
        OptimiseError::Sim(s) => s.into(),
        OptimiseError::Road(r) => r.into(),
        OptimiseError::Modal(m) => m.into(),
        OptimiseError::Qp { .. } => CliError::Failed(e.to_string()),
        OptimiseError::Stopped => CliError::Interrupted,
        _ => CliError::Failed(e.to_string()),
    }
}

impl Args {
    /// The optimiser's settings from the flags.
    pub fn settings(&self) -> CliResult<Settings> {
        let speeds = match (&self.speeds, self.speed) {
            (Some(list), _) => parse_list("--speeds", list)?,
            (None, Some(v)) => vec![v],
            (None, None) => vec![40.0],
        };
        for &v in &speeds {
            speed_kmh(&v.to_string()).map_err(|e| CliError::input(format!("--speeds: {e}")))?;
        }
        let groups = match &self.groups {
            None => None,
            Some(text) => Some(
                text.split(',')
                    .map(|s| {
                        s.trim().parse::<usize>().map_err(|_| {
                            CliError::input(format!(
                                "--groups: `{}` is not a label; allowed is a comma-separated list of whole numbers, one per axle (0 keeps an axle fixed)",
                                s.trim()
                            ))
                        })
                    })
                    .collect::<CliResult<Vec<usize>>>()?,
            ),
        };
        let road_input = match &self.road {
            None => OptimiseRoad::PaperStep,
            Some(spec) => OptimiseRoad::from_spec((**spec).clone()),
        };
        let objective = match (&self.objective, road_input.psd()) {
            (Some(o), _) => o.clone(),
            (None, Some(_)) => Objective::single(Output::AccelWkRms),
            (None, None) => Objective::default(),
        };
        Ok(Settings {
            c_min: self.c_min,
            c_max: self.c_max,
            groups,
            symmetric: self.symmetric,
            objective,
            road_input,
            over: self.over,
            seat: self.seat,
            max_travel_rms: self.max_travel_rms,
            max_tyre_load_rms: self.max_tyre_load_rms,
            max_tyre_load_ratio: self.max_tyre_load_ratio,
            speeds,
            dt: self.dt,
            t_end: self.t_end,
            max_travel: self.max_travel,
            max_tyre_force: self.max_tyre_force,
            max_accel: self.max_accel,
            starts: self.starts,
            seed: self.seed,
            max_iterations: self.max_iterations,
            ..Settings::default()
        })
    }
}

/// A spinner on stderr showing start, iteration, peak and trust radius; hidden when stderr is
/// not a terminal.
pub(super) fn spinner(what: &str, unit: &str) -> ProgressBar {
    if !crate::output::stderr_is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new_spinner();
    bar.set_style(
        ProgressStyle::with_template("{spinner} optimise: {msg} ({elapsed})")
            .expect("valid template"),
    );
    bar.enable_steady_tick(Duration::from_millis(120));
    bar.set_message(format!("starting ({what} in {unit})"));
    bar
}

/// The progress callback of a run: shows start, iteration, the objective (`what`, in `unit`) and
/// the trust radius on `bar`, and stops every start at its next iteration after SIGINT.
pub(super) fn show_progress<'a>(
    bar: &'a ProgressBar,
    what: &'a str,
    unit: &'a str,
) -> impl FnMut(&Progress) -> ControlFlow<()> + Send + 'a {
    move |p: &Progress| {
        bar.set_message(format!(
            "start {}/{} · iteration {} · {what} {:.6} {unit} · trust radius {:.0} N·s/m",
            p.start, p.starts, p.iteration, p.peak, p.radius
        ));
        if crate::output::interrupt::interrupted() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// Runs the command.
pub fn run(args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let mut inputs = args.vehicle.inputs();
    if let Some(r) = &args.road {
        inputs.extend(r.csv_path().map(|p| ("--road", p)));
    }
    let out = super::out_dir(
        args.report.out.as_deref(),
        "optimise",
        args.report.force,
        &inputs,
    )?;
    let settings = args.settings()?;
    if let Some(pair) = &args.front {
        return super::optimise_rms::run_front(&args, &loaded, out, &settings, pair);
    }
    if settings.objective.is_rms() {
        return super::optimise_rms::run(&args, &loaded, out, &settings);
    }
    check_memory(&settings, loaded.vehicle.positions().len())?;
    let bar = spinner("peak", settings.objective.unit());
    let mut show = show_progress(&bar, "peak", settings.objective.unit());
    let result = optimise_until(&loaded.vehicle, &settings, &mut show);
    bar.finish_and_clear();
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
            response_svg(&loaded.vehicle, &settings, &report)?,
        )),
        None => None,
    };
    write_report(out, args.report.format, &text, |d| {
        let (history, response) = figures.as_ref().expect("drawn when there is a folder");
        write_file(&d.join("history.svg"), history.as_bytes())?;
        write_file(&d.join("response.svg"), response.as_bytes())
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
/// [`super::MAX_KEPT_VALUES`]: every evaluation keeps, per speed, each recorded quantity (the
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
    super::check_values(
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

/// The history figure of a run: its objective (`what`: `Peak`, `RMS`) per iteration, then the
/// accepted steps and the trust radius.
pub(super) fn history_chart(
    history: &[HistoryEntry],
    what: &str,
    objective: &str,
    unit: &str,
    best: usize,
) -> CliResult<String> {
    let it: Vec<f64> = history.iter().map(|h| h.iteration as f64).collect();
    let peak: Vec<f64> = history.iter().map(|h| h.peak).collect();
    let radius: Vec<f64> = history.iter().map(|h| h.radius).collect();
    let steps: Vec<(f64, f64)> = history
        .iter()
        .filter(|h| h.accepted && h.step > 0.0)
        .map(|h| (h.iteration as f64, h.step))
        .collect();
    let top = Panel::new(
        format!("{what} {objective} per iteration (start {best})"),
        "iteration",
        format!("{} ({unit})", what.to_lowercase()),
    )
    .with(Series::new(what.to_lowercase(), &it, &peak));
    let mut bottom = Panel::new("Step and trust radius", "iteration", "N·s/m")
        .with(Series {
            name: "accepted step".into(),
            points: steps,
        })
        .with(Series::new("trust radius", &it, &radius));
    bottom.y_scale = Scale::Log;
    svg(&[top, bottom], 900).map_err(|e| CliError::Io(format!("cannot draw history.svg: {e}")))
}

/// Bounce, pitch and acceleration before and after at the speed where the optimum is worst.
fn response_svg<M: LinearModel>(model: &M, s: &Settings, r: &Report) -> CliResult<String> {
    let worst = r
        .per_speed
        .iter()
        .max_by(|a, b| a.peak.total_cmp(&b.peak))
        .map_or(40.0, |p| p.speed_kmh);
    let run = |cb: &[f64]| -> CliResult<Response> {
        let mut m = model.clone();
        m.set_damping(cb)
            .map_err(|e| CliError::Failed(e.to_string()))?;
        // The optimiser's own run (its method too), so the figure shows what it optimised.
        let v = kmh(worst);
        let road = s.road(v).map_err(|e| CliError::Failed(e.to_string()))?;
        Ok(record(&m, &*road, &s.sim_options(v))?)
    };
    let (before, after) = (run(&r.initial_damping)?, run(&r.damping)?);
    let col = |resp: &Response, name: &str| resp.column(name).unwrap_or_default();
    let t = col(&before, "t");
    let panel = |name: &str, title: &str, unit: &str| {
        Panel::new(
            format!("{title} at {worst} km/h"),
            "t (s)",
            format!("{name} ({unit})"),
        )
        .with(Series::new("before", &t, &col(&before, name)))
        .with(Series::new("after", &t, &col(&after, name)))
    };
    let panels = [
        panel("bounce", "Hull bounce", "m"),
        panel("pitch", "Hull pitch", "rad"),
        panel("bounce_accel", "Hull vertical acceleration", "m/s^2"),
    ];
    svg(&panels, 900).map_err(|e| CliError::Io(format!("cannot draw response.svg: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: Args,
    }

    fn parse(line: &[&str]) -> Result<Settings, String> {
        let cli = Cli::try_parse_from(std::iter::once("optimise").chain(line.iter().copied()))
            .map_err(|e| e.to_string())?;
        cli.args.settings().map_err(|e| e.to_string())
    }

    #[test]
    fn flags_become_settings() {
        let s = parse(&[
            "--vehicle",
            "8x8",
            "--speeds",
            "10,40,60",
            "--groups",
            "1,1,2,2",
        ])
        .unwrap();
        assert_eq!(s.speeds, vec![10.0, 40.0, 60.0]);
        assert_eq!(s.groups, Some(vec![1, 1, 2, 2]));
        let s = parse(&[
            "--speed",
            "60",
            "--objective",
            "bounce=1,pitch=10",
            "--max-travel",
            "0.08",
        ])
        .unwrap();
        assert_eq!((s.speeds.clone(), s.max_travel), (vec![60.0], Some(0.08)));
        assert_eq!(s.objective.to_string(), "bounce=1,pitch=10");
        assert_eq!(parse(&[]).unwrap().speeds, vec![40.0]);
    }

    #[test]
    fn bad_flags_are_one_line_errors() {
        assert!(
            parse(&["--objective", "roll"])
                .unwrap_err()
                .contains("bounce, pitch, accel")
        );
        assert!(
            parse(&["--groups", "1,a"])
                .unwrap_err()
                .contains("`a` is not a label")
        );
        assert!(
            parse(&["--speeds", "10,-5"])
                .unwrap_err()
                .contains("--speeds")
        );
        assert!(parse(&["--speed", "40", "--speeds", "10"]).is_err());
        assert!(parse(&["--groups", "1,2", "--symmetric"]).is_err());
    }
}
