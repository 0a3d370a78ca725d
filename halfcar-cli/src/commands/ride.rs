//! `halfcar ride`: ride quality and road holding of a vehicle on a road (an ISO 8608 random road
//! by default), from a time-domain run, checked against the frequency-domain random response
//! when the road is random.

use std::fmt::Write as _;
use std::path::Path;

use halfcar_core::error::Num;
use halfcar_core::ride::{
    GRAVITY, RideMetrics, RideRecorder, WK, comfort_verdict, static_loads, welch,
};
use halfcar_core::road::{Road, RoadError, RoadSpec};
use halfcar_core::{Channel, LinearModel, SimOptions, from_kmh, simulate};
use halfcar_modal::{RandomOptions, RandomResponse, random_response};
use serde::Serialize;

use super::flags::ReportArgs;
use super::flags::{
    InitialArg, MethodArg, ROAD_HELP, ROAD_SHORT_HELP, length, road, seat, seconds, seed, speed_kmh,
};
use super::{check_kept, write_report};
use crate::error::{CliError, CliResult};
use crate::output::{Console, write_file};
use crate::plot::{Panel, Scale, Series, svg};
use crate::progress::{Counting, bar};
use crate::vehicle::VehicleArgs;

/// Ride quality and road holding on a road: ISO 2631-1 weighted acceleration (a_w, VDV, MTVV,
/// crest factor) at the centre of gravity and at a seat, weighted pitch, absorbed power, dynamic
/// tyre load per axle, wheel lift-off, suspension working space, and the comfort verdict.
///
/// On an ISO 8608 random road the same metrics come also from the frequency-domain random
/// response (|H(f)|² times the road PSD, each wheel's delay included), with the statistical spread
/// that the record's length allows. With --out DIR the report goes to DIR/report.md (or .json)
/// with psd.svg (seat acceleration PSD: simulation and prediction), accel.svg (weighted seat
/// acceleration over time) and ride.csv (t, seat acceleration, its Wk-weighted form).
///
/// Examples:
///   halfcar ride --vehicle 8x8 --road iso8608:C --speed 60
///   halfcar ride --vehicle 4x4 --road iso8608:D --speed 40 --seat 1.2 --out ride-4x4
///   halfcar ride --road pothole:depth=0.08,length=0.6,t=1 --speed 30 --format json
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Ride quality and road holding: ISO 2631-1 comfort, absorbed power, tyre loads",
    mut_arg("out", |a| a.help(OUT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// The road (its help text is `ROAD_SHORT_HELP` and `ROAD_HELP`).
    #[arg(long, value_name = "SPEC", default_value = "iso8608:C", value_parser = road,
        help = ROAD_SHORT_HELP, long_help = ROAD_HELP)]
    pub road: RoadSpec,
    /// Speed in km/h (> 0).
    #[arg(long, value_name = "KM/H", default_value = "60", value_parser = speed_kmh, allow_hyphen_values = true)]
    pub speed: f64,
    /// Distance driven, m (> 0). A random road is generated this long [default: the spec's
    /// length=, else 2000]; on an obstacle the run lasts until 5 s after the rear wheel has passed
    /// it unless this is given.
    #[arg(long, value_name = "M", value_parser = length, allow_hyphen_values = true)]
    pub length: Option<f64>,
    /// Seed of a random road (an integer; the same seed gives the same road) [default: the
    /// spec's seed=, else 1].
    #[arg(long, value_name = "N", value_parser = seed)]
    pub seed: Option<u64>,
    /// Seat position, m ahead of the centre of gravity (negative: behind).
    #[arg(long, value_name = "M", default_value = "0", value_parser = seat, allow_hyphen_values = true)]
    pub seat: f64,
    /// Output step in s (and the RK4 step), <= 0.002 s: the weightings reach 80 Hz.
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// Integrator: rk4, dopri5, or exact (roads linear between samples: random, step, ramp,
    /// pothole, csv).
    #[arg(long, value_parser = crate::error::OneOf::<MethodArg>::new(), default_value = "rk4")]
    pub method: MethodArg,
    /// Initial state: equilibrium (at rest on the road under the wheels at t = 0) or zero.
    #[arg(long, value_parser = crate::error::OneOf::<InitialArg>::new(), default_value = "equilibrium")]
    pub initial: InitialArg,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// What `--out` writes here (the flag itself is [`ReportArgs`]'s).
const OUT_HELP: &str = "Write the report, PSD plot, acceleration plot and time history into this folder instead of printing the report. The folder is replaced as a whole, and only if halfcar wrote it (its .halfcar-output file) or it is empty, unless --force";

/// The seconds of a run that the metrics skip: the rear wheel's travel over the random road's
/// fade-in, and 2 s more for the hull to forget its start.
const SETTLE_EXTRA: f64 = 2.0;

/// What `halfcar ride` reports (its JSON form).
#[derive(Clone, Debug, Serialize)]
pub struct RideReport {
    /// Vehicle label.
    pub vehicle: String,
    /// Axle positions, m.
    pub axles: Vec<f64>,
    /// The road's name.
    pub road: String,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Integrator and step, s.
    pub method: String,
    /// Output step, s.
    pub dt: f64,
    /// Simulated time, s.
    pub t_end: f64,
    /// The time-domain metrics (from `settle` s on).
    pub time_domain: RideMetrics,
    /// The frequency-domain prediction on a random road.
    pub frequency_domain: Option<Prediction>,
    /// The comfort verdict at the seat.
    pub verdict: String,
    /// A warning when the linear model does not hold (a wheel left the ground), or the record is
    /// too short for its statistics.
    pub warnings: Vec<String>,
}

/// The frequency-domain random response beside the simulation, with the statistical spread of
/// the simulation's record (1 σ, relative).
#[derive(Clone, Debug, Serialize)]
pub struct Prediction {
    /// The RMS values.
    pub rms: halfcar_modal::RandomRms,
    /// Relative 1 σ spread of a record as long as the simulation's, per metric of `rms` that has one.
    pub spread: Vec<(Channel, f64)>,
}

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let mut inputs = args.vehicle.inputs();
    inputs.extend(args.road.csv_path().map(|p| ("--road", p)));
    let out = super::out_dir(
        args.report.out.as_deref(),
        "ride",
        args.report.force,
        &inputs,
    )?;
    let v = from_kmh(args.speed);
    let mut spec = args.road.clone();
    if let Some(seed) = args.seed {
        spec = spec.with_seed(seed);
    }
    if let (Some(len), Some(_)) = (args.length, spec.psd()) {
        spec = spec.with_length(len)?;
    }
    // A random road too short for its band was asked for by --length when that was given.
    let road = spec.build(v).map_err(|e| match (&e, args.length) {
        (RoadError::OutOfRange(r), Some(len))
            if spec.psd().is_some() && (r.field == "nmin" || r.field == "length") =>
        {
            CliError::Road(e.clone()).within(format_args!("--length {} m", Num(len)))
        }
        _ => e.into(),
    })?;
    let positions = loaded.vehicle.positions().to_vec();
    let wheelbase = positions[0] - positions[positions.len() - 1];
    let (t_end, settle) = match spec.profile_options() {
        Some(o) => {
            let t_end = o.length / v;
            let settle = (o.lead_in + wheelbase) / v + SETTLE_EXTRA;
            if t_end < settle + 10.0 {
                // The length is --length's when it was typed, else the road spec's.
                let named = if args.length.is_some() {
                    "--length"
                } else {
                    "--road length"
                };
                // One decimal reads best; a settling time of a hundred digits does not.
                let settle_text = Num::fixed(settle, 1);
                return Err(CliError::input(format!(
                    "{named} {} m: allowed is a road long enough for 10 s of record after {settle_text} s of settling at {} km/h, i.e. >= {} m",
                    Num(o.length),
                    Num(args.speed),
                    Num::sig((settle + 10.0) * v, 6)
                )));
            }
            (t_end, settle)
        }
        None => {
            let last = road.breakpoints().last().copied().unwrap_or(0.0);
            let t = match args.length {
                Some(len) => len / v,
                None => ((last + wheelbase) / v + 5.0).max(10.0),
            };
            (t, 0.0)
        }
    };
    // `ride` has no --t-end: the run's length comes from the road and the speed, and a run
    // that cannot be is refused in those terms (SimOptions would name its t-end).
    let steps = t_end / args.dt;
    if !(t_end.is_finite() && (1.0..=halfcar_core::integrate::MAX_STEPS).contains(&steps)) {
        let distance = t_end * v;
        return Err(CliError::input(format!(
            "--speed {} km/h over {} m of road lasts {} s, {} steps of --dt {} s: allowed is 1 to {:e} steps (change --speed, --length or the road, or --dt)",
            Num(args.speed),
            Num::sig(distance, 6),
            Num::sig(t_end, 6),
            Num::sig(steps, 4),
            Num(args.dt),
            halfcar_core::integrate::MAX_STEPS
        )));
    }
    let opts = SimOptions {
        speed: v,
        t_end,
        dt: args.dt,
        method: args.method.into(),
        initial: args.initial.into(),
        ..SimOptions::default()
    };
    if args.dt > 2e-3 {
        return Err(CliError::input(format!(
            "--dt {}: allowed is <= 0.002 s (the ISO 2631 weightings reach 80 Hz)",
            args.dt
        )));
    }
    let report = run_model(
        con,
        &loaded.vehicle,
        &loaded.label,
        road.as_ref(),
        &spec,
        &opts,
        settle,
        &args,
    )?;
    let (report, rec, prediction) = report;
    for w in &report.warnings {
        crate::output::warn(con, w);
    }
    let text = args.report.format.render(&report, || markdown(&report))?;
    crate::output::interrupt::check()?;
    write_report(con, out, args.report.format, &text, |con, d| {
        write_plots(con, d, &report, &rec, prediction.as_ref())
    })
}

type Outcome = (RideReport, RideRecorder, Option<RandomResponse>);

#[expect(
    clippy::too_many_arguments,
    reason = "the run's own inputs, and the console its progress bar is drawn on"
)]
fn run_model<M: LinearModel>(
    con: &mut Console<'_>,
    model: &M,
    label: &str,
    road: &dyn Road,
    spec: &RoadSpec,
    opts: &SimOptions,
    settle: f64,
    args: &Args,
) -> CliResult<Outcome> {
    opts.validate(model)?;
    // The record keeps six channels of every sample from `settle` on, and its metrics make a
    // frequency-weighted copy of one at a time (a seventh).
    let kept = ((opts.t_end - settle).max(0.0) / opts.dt).ceil() as u64 + 1;
    check_kept(
        kept,
        7,
        "ride",
        "raise --dt, shorten --length or the road, or raise --speed",
    )?;
    // The frequency domain first: a vehicle it refuses (an undamped mode inside the band) is
    // refused before a simulation of minutes whose numbers would then be thrown away.
    let modal = |e: halfcar_modal::ModalError| CliError::Modal(e).within("random response");
    let prediction = match spec.psd() {
        Some(psd) => Some(
            random_response(
                model,
                &psd,
                &RandomOptions {
                    speed: opts.speed,
                    seat: args.seat,
                    points: 4000,
                },
            )
            .map_err(modal)?,
        ),
        None => None,
    };
    let loads = static_loads(model.positions(), &model.params(), GRAVITY);
    let mut rec = RideRecorder::new(args.seat, settle, loads);
    // Allowed but long: said before it starts.
    if let Some(w) = super::warn_long_run(model, road, opts, false, "shorten --length") {
        crate::output::warn(con, w);
    }
    let progress = bar(con, opts.steps() as u64 + 1, "ride");
    let mut events = halfcar_core::AxleEvents::new(model, opts.dt);
    simulate(
        model,
        road,
        opts,
        &mut Counting::new((&mut rec, &mut events), &progress),
    )?;
    let metrics = rec.metrics();
    let mut warnings = halfcar_core::integrate::warnings(model, road, opts);
    warnings.extend(stop_warnings(&events));
    if let Some(p) = &prediction {
        warnings.extend(p.warnings.iter().cloned());
    }
    warnings.extend(metrics.warnings().iter().map(ToString::to_string));
    let frequency_domain = prediction.as_ref().map(|p| {
        let t = metrics.duration;
        let hull = [
            (Channel::Bounce, &p.bounce),
            (Channel::Pitch, &p.pitch),
            (Channel::BounceAccel, &p.accel_cg),
            (Channel::SeatAccel, &p.accel_seat),
            (Channel::PitchAccel, &p.pitch_accel),
        ];
        let mut spread: Vec<(Channel, f64)> = hull
            .into_iter()
            .map(|(c, psd)| (c, p.rms_spread(psd, t)))
            .collect();
        for i in 0..p.deflection.len() {
            spread.push((Channel::Deflection(i), p.rms_spread(&p.deflection[i], t)));
            spread.push((Channel::TyreForce(i), p.rms_spread(&p.tyre_force[i], t)));
        }
        Prediction {
            rms: p.rms.clone(),
            spread,
        }
    });
    let report = RideReport {
        vehicle: label.to_string(),
        axles: model.positions().to_vec(),
        road: road.name(),
        speed_kmh: args.speed,
        method: opts.method.name().to_string(),
        dt: opts.dt,
        t_end: opts.t_end,
        verdict: comfort_verdict(metrics.seat_total),
        time_domain: metrics,
        frequency_domain,
        warnings,
    };
    Ok((report, rec, prediction))
}

/// A sentence per stop the run touched: the time-domain figures include it, the linear
/// frequency-domain ones cannot.
fn stop_warnings(events: &halfcar_core::AxleEvents) -> Vec<String> {
    let mut out = Vec::new();
    for a in &events.axles {
        for (what, c) in [("bump", &a.bump_stop), ("rebound", &a.rebound_stop)] {
            if let Some(c) = c {
                out.push(format!(
                    "the {what} stop of axle {} was touched from t = {:.3} s (up to {} m past its gap, {} N): the run includes it, the linear model and its frequency-domain figures do not",
                    a.axle,
                    c.first_at,
                    Num::sig(c.peak_penetration_m, 3),
                    Num::sig(c.peak_force_n, 3)
                ));
            }
        }
    }
    out
}

fn markdown(r: &RideReport) -> String {
    let m = &r.time_domain;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Ride: {} at {} km/h on {}\n",
        r.vehicle, r.speed_kmh, r.road
    );
    let _ = writeln!(
        s,
        "{} dt = {} s, t = 0..{:.1} s; metrics from t = {:.1} s ({:.1} s of record); seat {} m ahead of the CG.\n",
        r.method, r.dt, r.t_end, m.settle, m.duration, m.seat
    );
    let _ = writeln!(
        s,
        "**Comfort (ISO 2631-1 Annex C): {}** (vibration total value {:.3} m/s² at the seat).\n",
        r.verdict, m.seat_total
    );
    for w in &r.warnings {
        let _ = writeln!(s, "**Warning:** {w}\n");
    }
    let fd = r.frequency_domain.as_ref();
    let spread = |channel: Channel| {
        fd.and_then(|p| p.spread.iter().find(|&&(c, _)| c == channel))
            .map(|(_, v)| format!("±{:.1} %", 100.0 * v))
            .unwrap_or_default()
    };
    let pred = |f: &dyn Fn(&halfcar_modal::RandomRms) -> f64| {
        fd.map(|p| Num::sig(f(&p.rms), 5).to_string())
            .unwrap_or_else(|| "-".into())
    };
    let _ = writeln!(s, "## Ride\n");
    let _ = writeln!(
        s,
        "| metric | unit | simulation | random response | spread of the record (1σ) |\n|---|---|---:|---:|---:|"
    );
    let mut row = |name: &str, unit: &str, td: f64, fd: String, sp: String| {
        let _ = writeln!(s, "| {name} | {unit} | {} | {fd} | {sp} |", Num::sig(td, 5));
    };
    row(
        "bounce RMS",
        "m",
        m.bounce_rms,
        pred(&|p| p.bounce),
        spread(Channel::Bounce),
    );
    row(
        "pitch RMS",
        "rad",
        m.pitch_rms,
        pred(&|p| p.pitch),
        spread(Channel::Pitch),
    );
    row(
        "acceleration RMS at CG",
        "m/s²",
        m.accel_cg_rms,
        pred(&|p| p.accel_cg),
        spread(Channel::BounceAccel),
    );
    row(
        "acceleration RMS at seat",
        "m/s²",
        m.accel_seat_rms,
        pred(&|p| p.accel_seat),
        spread(Channel::SeatAccel),
    );
    row(
        "pitch acceleration RMS",
        "rad/s²",
        m.pitch_accel_rms,
        pred(&|p| p.pitch_accel),
        spread(Channel::PitchAccel),
    );
    row(
        "a_w (Wk) at CG",
        "m/s²",
        m.cg_wk.a_w,
        pred(&|p| p.accel_cg_wk),
        String::new(),
    );
    row(
        "a_w (Wk) at seat",
        "m/s²",
        m.seat_wk.a_w,
        pred(&|p| p.accel_seat_wk),
        String::new(),
    );
    row(
        "a_w (We) pitch",
        "rad/s²",
        m.pitch_we.a_w,
        pred(&|p| p.pitch_accel_we),
        String::new(),
    );
    row(
        "vibration total value at seat",
        "m/s²",
        m.seat_total,
        pred(&|p| p.seat_total),
        String::new(),
    );
    row(
        "VDV (Wk) at seat",
        "m/s^1.75",
        m.seat_wk.vdv,
        "-".into(),
        String::new(),
    );
    row(
        "MTVV (Wk, 1 s) at seat",
        "m/s²",
        m.seat_wk.mtvv,
        "-".into(),
        String::new(),
    );
    row(
        "crest factor (Wk) at seat",
        "-",
        m.seat_wk.crest,
        "-".into(),
        String::new(),
    );
    row(
        "absorbed power at seat",
        "W",
        m.absorbed_power_seat,
        pred(&|p| p.absorbed_power_seat),
        String::new(),
    );
    row(
        "absorbed power at CG",
        "W",
        m.absorbed_power_cg,
        pred(&|p| p.absorbed_power_cg),
        String::new(),
    );
    let _ = writeln!(s, "\n## Road holding and working space\n");
    let _ = writeln!(
        s,
        "| axle | static load (N) | dyn. load RMS/static | predicted | peak/static | min load/static | lift-off | deflection RMS (m) | predicted | working space peak (m) |\n|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|"
    );
    for a in &m.axles {
        let i = a.axle - 1;
        let (pl, pd) = fd
            .map(|p| {
                (
                    format!("{:.4}", p.rms.tyre_load_ratio[i]),
                    Num::sig(p.rms.deflection[i], 5).to_string(),
                )
            })
            .unwrap_or(("-".into(), "-".into()));
        let lift = match a.lift_off_at {
            Some(t) => format!("yes, from {t:.3} s"),
            None => "no".into(),
        };
        let _ = writeln!(
            s,
            "| {} | {:.0} | {:.4} | {pl} | {:.4} | {:.4} | {lift} | {} | {pd} | {} |",
            a.axle,
            a.static_load,
            a.load_ratio_rms,
            a.load_ratio_peak,
            a.min_load_ratio,
            Num::sig(a.deflection_rms, 5),
            Num::sig(a.deflection_peak, 5)
        );
    }
    s
}

fn write_plots(
    con: &mut Console<'_>,
    dir: &Path,
    r: &RideReport,
    rec: &RideRecorder,
    prediction: Option<&RandomResponse>,
) -> CliResult {
    let mut draw = |panels: &[Panel], name: &str| -> CliResult {
        let doc =
            svg(panels, 900).map_err(|e| CliError::Failed(format!("cannot draw {name}: {e}")))?;
        write_file(con, &dir.join(name), doc.as_bytes())
    };
    let dt = rec.dt();
    let title = format!(
        "{} at {} km/h, seat {} m",
        r.vehicle,
        r.speed_kmh,
        rec.seat()
    );
    let weighted = rec.weighted_seat();
    // PSD of the seat acceleration: the simulation's (Welch) and the prediction.
    let mut psd_panel = Panel::new("Seat acceleration PSD", "f (Hz)", "PSD ((m/s²)²/Hz)")
        .with_subtitle(title.clone());
    psd_panel.x_scale = Scale::Log;
    psd_panel.y_scale = Scale::Log;
    let n = rec.accel_seat.len();
    let mut segment = 1usize << 14;
    while segment > 256 && segment * 4 > n {
        segment /= 2;
    }
    if let Some(p) = welch(&rec.accel_seat, 1.0 / dt, segment) {
        let keep: Vec<usize> = (1..p.f.len()).filter(|&k| p.f[k] <= 80.0).collect();
        let f: Vec<f64> = keep.iter().map(|&k| p.f[k]).collect();
        let y: Vec<f64> = keep.iter().map(|&k| p.psd[k]).collect();
        psd_panel = psd_panel.with(Series::new("simulation (Welch)", &f, &y));
        let wy: Vec<f64> = f
            .iter()
            .zip(&y)
            .map(|(&f, &y)| y * WK.magnitude(f).powi(2))
            .collect();
        psd_panel = psd_panel.with(Series::new("simulation, Wk-weighted", &f, &wy));
    }
    if let Some(p) = prediction {
        let keep: Vec<usize> = (0..p.f_hz.len()).filter(|&k| p.f_hz[k] <= 80.0).collect();
        let f: Vec<f64> = keep.iter().map(|&k| p.f_hz[k]).collect();
        let y: Vec<f64> = keep.iter().map(|&k| p.accel_seat[k]).collect();
        psd_panel = psd_panel.with(Series::new("random response |H|²·G", &f, &y));
    }
    draw(&[psd_panel], "psd.svg")?;
    let m = &r.time_domain;
    // Bucket minima and maxima: every peak of the record stays at a few points per pixel.
    let mut accel = Panel::new("Wk-weighted seat acceleration", "t (s)", "a_w(t) (m/s²)")
        .with_subtitle(format!(
            "{title}; a_w = {} m/s², {}",
            Num::sig(m.seat_wk.a_w, 3),
            r.verdict
        ))
        .with(crate::plot::decimate("Wk-weighted", &rec.t, &weighted));
    accel.markers.push((m.settle, "metrics from here".into()));
    draw(&[accel], "accel.svg")?;
    crate::output::write_atomic(con, &dir.join("ride.csv"), |w| {
        writeln!(w, "t,accel_seat,accel_seat_wk")?;
        for ((t, a), aw) in rec.t.iter().zip(&rec.accel_seat).zip(&weighted) {
            writeln!(w, "{},{},{}", Num(*t), Num(*a + 0.0), Num(*aw + 0.0))?;
        }
        Ok(())
    })
}
