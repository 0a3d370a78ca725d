//! The flags of `halfcar optimise` and the library settings they become.

use halfcar_core::from_kmh;
use halfcar_core::road::RoadSpec;
use halfcar_modal::optimise::{AcrossSpeeds, Figure, Objective, OptimiseRoad, Settings};

use crate::commands::flags::ReportArgs;
use crate::commands::flags::{boxed_road, objective, over, seat, seconds, speed_kmh};
use crate::error::{CliError, CliResult};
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
/// JSON keys: damping[] (N·s/m, one per axle), road, peak, initial_peak, iterations, stop_reason,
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
/// objectives{A, B}, verified.{time_domain, spread}} (every point checked on the record, A and
/// B) and, with --out, front.csv and front.svg.
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file); 1 the constraints cannot be met
/// (the report is still written), the simulated record disagrees with the frequency domain by
/// more than 3 spreads (for a front, at any point), a QP failed, or a file could not be written.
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
    /// step, ramp, bump, cosine, halfround, pothole, iso8608, csv:PATH.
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
    pub over: AcrossSpeeds,
    /// Seat position for accel_wk_rms, m ahead of the centre of gravity.
    #[arg(
        long,
        value_name = "M",
        default_value = "0",
        value_parser = seat,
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
    /// End time in s [default: 10]. Obstacle roads only: on a random road the record lasts the
    /// road's length over each speed (set length= in --road), so --t-end is refused there.
    #[arg(long, value_name = "S", value_parser = seconds, allow_hyphen_values = true)]
    pub t_end: Option<f64>,
    /// Output step (and RK4 step) in s.
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// `--t-end` when not given, s.
const DEFAULT_T_END: f64 = 10.0;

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
        if let (Some(t), Some(_)) = (self.t_end, road_input.psd()) {
            return Err(CliError::input(format!(
                "--t-end = {}: allowed is no --t-end on a random road (its record lasts the road's length over each speed: set length= in --road)",
                halfcar_core::error::Num(t)
            )));
        }
        let objective = match (&self.objective, road_input.psd()) {
            (Some(o), _) => o.clone(),
            (None, Some(_)) => Objective::single(Figure::AccelWkRms),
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
            speeds: speeds.into_iter().map(from_kmh).collect(),
            dt: self.dt,
            t_end: self.t_end.unwrap_or(DEFAULT_T_END),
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
        assert_eq!(s.speeds, [10.0, 40.0, 60.0].map(from_kmh));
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
        assert_eq!(
            (s.speeds.clone(), s.max_travel),
            (vec![from_kmh(60.0)], Some(0.08))
        );
        assert_eq!(s.objective.to_string(), "bounce=1,pitch=10");
        assert_eq!(parse(&[]).unwrap().speeds, vec![from_kmh(40.0)]);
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
