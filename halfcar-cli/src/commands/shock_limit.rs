//! `halfcar shock-limit`: the shock-limited speed per obstacle height (the driver's vertical
//! acceleration, low-passed at 30 Hz, peaking at 2.5 g), found by a speed sweep of time-domain
//! runs over a half-round and bisection of its first crossing.

use std::fmt::Write as _;
use std::ops::ControlFlow;

use halfcar_core::error::Num;
use halfcar_core::ride::{
    Bound, CRG_HEIGHTS, SHOCK_CUTOFF_HZ, SHOCK_LIMIT_G, SHOCK_SETTLE, ShockLimit, ShockOptions,
    max_obstacle_height, shock_limits, speed_grid,
};
use halfcar_core::road::{HalfRound, Road, RoadError};
use halfcar_core::units::report_kmh;
use halfcar_core::{LinearModel, Method, SimOptions, from_kmh, with_vehicle};
use serde::Serialize;

use super::flags::{ContactArg, MethodArg, ReportArgs, positive, seat, seconds, tolerance};
use super::write_report;
use crate::error::{CliError, CliResult, OneOf};
use crate::output::{Console, write_file};
use crate::plot::{Panel, Series, svg};
use crate::progress::{advance, bar};
use crate::vehicle::{VehicleArgs, parse_list};

/// The shock-limited speed per obstacle height: the lowest speed at which the driver's vertical
/// acceleration, low-passed at 30 Hz, peaks at 2.5 g (NRMM's VEHDYN criterion, as Project
/// Chrono's ChISO2631_Shock_SeatCushionLogger::GetLegacyAz computes it), over a half-round of
/// each height (Chrono's halfround_{2..30}in.crg obstacles by default).
///
/// The measure: the seat's vertical acceleration bounce_accel + x_seat·pitch_accel at each
/// output sample (every --dt), through the 4th-order Butterworth low-pass that
/// scipy.signal.butter(4, fc, fs=1/dt) designs (bilinear, pre-warped at fc), causal, from rest;
/// its largest positive value, in g (9.80665 m/s^2). Per height the vehicle crosses the
/// obstacle (its start 3 m ahead of the front wheel) at each speed of the grid vmin, vmin +
/// step, .., vmax; the first grid speed whose peak reaches the limit is refined by bisection to
/// 0.1 km/h between it and the grid speed before. The peak is not monotone in speed, so this is
/// the first crossing: above it the peak may fall below the limit again. A height already over
/// the limit at --vmin is below_vmin; one that never reaches it, above_vmax. Every run is the
/// vehicle's full model: --contact (unilateral by default: a wheel thrown up flies), and the
/// stops, rebound damping and tyre radius of its vehicle file.
///
/// With --out DIR the report goes to DIR/report.md (or .json) and the plot to
/// DIR/shock-limit.svg.
///
/// Examples:
///   halfcar shock-limit --vehicle 8x8 --seat 1.2
///   halfcar shock-limit --vehicle 8x8 --heights 0.1,0.2,0.25,0.3 --vmax 80 --format json
///   halfcar shock-limit --axles=2.4,-2.4 --method dopri5 --rtol 1e-10 --out shock-4x4
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Shock-limited speed per obstacle height (30 Hz seat acceleration reaching 2.5 g)",
    mut_arg("out", |a| a.help(OUT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// The obstacle and the measure.
    #[command(flatten)]
    pub shock: ShockArgs,
    /// The report's format and folder.
    #[command(flatten)]
    pub report: ReportArgs,
}

/// What `--out` writes here (the flag itself is [`ReportArgs`]'s).
const OUT_HELP: &str = "Write the report and the plot into this folder. The folder is replaced as a whole, and only if halfcar wrote it (its .halfcar-output file) or it is empty, unless --force";

/// The flags of the shock-limit search, shared with `speed-table`.
#[derive(Clone, Debug, clap::Args)]
pub struct ShockArgs {
    /// Obstacle heights, m, comma-separated: half-rounds of radius = height [default: 2, 4, ..
    /// 30 in, as m; those above the vehicle's bound, half its smallest axle spacing, left out].
    #[arg(long, value_name = "M,M,..", allow_hyphen_values = true)]
    pub heights: Option<String>,
    /// Seat position, m ahead of the centre of gravity (negative: behind).
    #[arg(long, value_name = "M", default_value = "0", value_parser = seat, allow_hyphen_values = true)]
    pub seat: f64,
    /// Limit of the peak filtered seat acceleration, g.
    #[arg(long, value_name = "G", default_value_t = SHOCK_LIMIT_G, value_parser = positive, allow_hyphen_values = true)]
    pub limit_g: f64,
    /// Cut-off of the low-pass, Hz (below the Nyquist frequency 1/(2·dt)).
    #[arg(long, value_name = "HZ", default_value_t = SHOCK_CUTOFF_HZ, value_parser = positive, allow_hyphen_values = true)]
    pub cutoff_hz: f64,
    /// Lowest speed of the grid, km/h.
    #[arg(long, value_name = "KM/H", default_value = "5", value_parser = positive, allow_hyphen_values = true)]
    pub vmin: f64,
    /// Highest speed of the grid, km/h (always on the grid).
    #[arg(long, value_name = "KM/H", default_value = "100", value_parser = positive, allow_hyphen_values = true)]
    pub vmax: f64,
    /// Step of the grid, km/h.
    #[arg(long, value_name = "KM/H", default_value = "5", value_parser = positive, allow_hyphen_values = true)]
    pub step: f64,
    /// Integrator: rk4 (classic Runge-Kutta at --dt), dopri5 (adaptive 5(4), output at --dt),
    /// exact (matrix exponential; roads linear between breakpoints only).
    #[arg(long, value_parser = OneOf::<MethodArg>::new(), default_value = "rk4")]
    pub method: MethodArg,
    /// Output step in s: the sampling of the filter (and the RK4 step).
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// Relative tolerance of dopri5 (> 0 and <= 0.1).
    #[arg(long, default_value = "1e-9", value_parser = tolerance, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance of dopri5 (> 0 and <= 0.1; m, rad and their rates).
    #[arg(long, default_value = "1e-12", value_parser = tolerance, allow_hyphen_values = true)]
    pub atol: f64,
    /// Tyre contact: unilateral (a tyre pushes but never pulls, so a wheel thrown up by the
    /// obstacle flies and lands again) or linear (the textbook tyre spring, which pulls).
    #[arg(long, value_parser = OneOf::<ContactArg>::new(), default_value = "unilateral")]
    pub contact: ContactArg,
}

/// Where the front wheel meets each obstacle, m of travel from the start: far enough for a
/// tyre's envelope of the tallest obstacle to begin after the start.
pub const OBSTACLE_AT: f64 = 3.0;

/// Resolution of the bisection, km/h.
pub const RESOLUTION_KMH: f64 = 0.1;

/// Fewest output samples per period of the cut-off before the report warns: at n the sampled
/// peak of a sine at the cut-off is up to `1 - cos(π/n)` low (1.2 % at 20).
const SAMPLES_PER_CUTOFF: f64 = 20.0;

/// What `halfcar shock-limit` reports.
#[derive(Clone, Debug, Serialize)]
pub struct ShockReport {
    /// Vehicle label.
    pub vehicle: String,
    /// The obstacle's shape, in words.
    pub obstacle: String,
    /// Seat position, m ahead of the centre of gravity.
    pub seat_m: f64,
    /// Limit, g.
    pub limit_g: f64,
    /// Low-pass cut-off, Hz.
    pub cutoff_hz: f64,
    /// Integrator.
    pub method: &'static str,
    /// Tyre contact: `unilateral` or `linear`.
    pub contact: &'static str,
    /// Output step, s.
    pub dt: f64,
    /// dopri5's tolerances (`None` for the others).
    pub rtol: Option<f64>,
    /// See `rtol`.
    pub atol: Option<f64>,
    /// Grid, km/h.
    pub vmin_kmh: f64,
    /// See `vmin_kmh`.
    pub vmax_kmh: f64,
    /// See `vmin_kmh`.
    pub step_kmh: f64,
    /// Bisection resolution, km/h.
    pub resolution_kmh: f64,
    /// Time each run goes on after the rear wheel leaves the obstacle, s.
    pub settle_s: f64,
    /// The tallest height allowed for this vehicle, m.
    pub max_height_m: f64,
    /// One entry per height.
    pub limits: Vec<LimitRow>,
    /// What the numbers do not say or may say wrongly.
    pub warnings: Vec<String>,
    /// Seat acceleration per kN at each axle, m/s² (`1/mb + x_seat·l_i/Iy`, times 1000).
    pub seat_accel_per_kn: Vec<f64>,
}

/// One height in the JSON report.
#[derive(Clone, Debug, Serialize)]
pub struct LimitRow {
    /// Obstacle height, m.
    pub height_m: f64,
    /// Shock-limited speed, km/h: `null` unless `bound` is `reached`.
    pub speed_kmh: Option<f64>,
    /// `reached`, `below_vmin` or `above_vmax`.
    pub bound: Bound,
    /// Grid speeds run, km/h, up to the first crossing (the whole grid when none).
    pub speeds_kmh: Vec<f64>,
    /// Their peaks, g.
    pub peak_g: Vec<f64>,
    /// The run the report explains: at the speed found (at vmin for below_vmin, the largest
    /// grid peak for above_vmax).
    pub peak: PeakRow,
}

/// The explained run of a height.
#[derive(Clone, Debug, Serialize)]
pub struct PeakRow {
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Peak, g.
    pub peak_g: f64,
    /// Time of the peak, s.
    pub t_s: Option<f64>,
    /// The axle (1-based, front first) that met the obstacle most recently before the peak.
    pub axle: Option<usize>,
    /// Time from that axle meeting the obstacle to the peak, s.
    pub after_s: Option<f64>,
    /// Time each axle meets the obstacle, s.
    pub met_at_s: Vec<f64>,
}

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    let out = super::out_dir(
        args.report.out.as_deref(),
        "shock-limit",
        args.report.force,
        &args.vehicle.inputs(),
    )?;
    let to_folder = out.is_some();
    let report = with_vehicle!(&loaded.vehicle, m => compute(con, m, &loaded.label, &args.shock))?;
    for w in &report.warnings {
        crate::output::warn(con, w);
    }
    let text = args
        .report
        .format
        .render(&report, || markdown(&report, to_folder))?;
    write_report(con, out, args.report.format, &text, |con, d| {
        let doc = svg(&[plot(&report)], 900)
            .map_err(|e| CliError::Failed(format!("cannot draw shock-limit.svg: {e}")))?;
        write_file(con, &d.join("shock-limit.svg"), doc.as_bytes())
    })
}

/// The heights of `--heights` checked against the vehicle's bound `max` (m), or the CRG set up
/// to it (the ones left out said in `warnings`).
fn heights(text: Option<&str>, max: f64, warnings: &mut Vec<String>) -> CliResult<Vec<f64>> {
    let allowed = format!(
        "obstacle heights in m, each > 0 and at most {} m (half the smallest axle spacing: a taller half-round is under two wheels at once)",
        Num::sig(max, 4)
    );
    let Some(text) = text else {
        let (kept, out): (Vec<f64>, Vec<f64>) = CRG_HEIGHTS.iter().partition(|&&h| h <= max);
        if !out.is_empty() {
            warnings.push(format!(
                "the default heights above {} m (half the smallest axle spacing) are left out: {} in",
                Num::sig(max, 4),
                out.iter()
                    .map(|h| Num::sig(h / 0.0254, 3).to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        if kept.is_empty() {
            return Err(CliError::input(format!(
                "--heights: the default set (2..30 in) is all above this vehicle's bound: allowed is {allowed}"
            )));
        }
        return Ok(kept);
    };
    if text.trim().is_empty() {
        return Err(CliError::input(format!(
            "--heights: empty: allowed is a comma-separated list of {allowed}"
        )));
    }
    let list = parse_list("--heights", text)?;
    if let Some(h) = list.iter().find(|&&h| h <= 0.0 || h > max) {
        return Err(CliError::input(format!(
            "--heights: {}: allowed is {allowed}",
            Num(*h)
        )));
    }
    Ok(list)
}

/// A half-round of height `h` m met by the front wheel at [`OBSTACLE_AT`].
pub fn obstacle(h: f64) -> Result<HalfRound, RoadError> {
    HalfRound::builder().height(h).at_distance(OBSTACLE_AT)
}

/// The obstacle's shape, in words, for the reports.
pub const OBSTACLE_WORDS: &str = "half-round (a semicircle of radius h on flat ground, Chrono's halfround_*in.crg), met by the front wheel 3 m from the start";

/// The search and its report, for `shock-limit` and `speed-table`.
pub fn compute<M: LinearModel>(
    con: &mut Console<'_>,
    model: &M,
    label: &str,
    a: &ShockArgs,
) -> CliResult<ShockReport> {
    let mut warnings = Vec::new();
    let max = max_obstacle_height(model.positions());
    let heights = heights(a.heights.as_deref(), max, &mut warnings)?;
    if a.vmax <= a.vmin {
        return Err(CliError::input(format!(
            "--vmax {}: allowed is > --vmin ({} km/h)",
            Num(a.vmax),
            Num(a.vmin)
        )));
    }
    if (a.vmax - a.vmin) / a.step > 10_000.0 {
        return Err(CliError::input(format!(
            "--step {}: allowed is at most 10000 grid speeds between --vmin and --vmax",
            Num(a.step)
        )));
    }
    let nyquist = 0.5 / a.dt;
    if a.cutoff_hz >= nyquist {
        return Err(CliError::input(format!(
            "--cutoff-hz {}: allowed is below the Nyquist frequency 1/(2·--dt) = {} Hz",
            Num(a.cutoff_hz),
            Num::sig(nyquist, 6)
        )));
    }
    if a.cutoff_hz * a.dt * SAMPLES_PER_CUTOFF > 1.0 {
        warnings.push(format!(
            "--dt {} s samples the {} Hz cut-off {} times a period: the sampled peak can be up to {} % low (lower --dt to {} s or less for {} samples)",
            Num(a.dt),
            Num(a.cutoff_hz),
            Num::sig(1.0 / (a.cutoff_hz * a.dt), 3),
            Num::sig(100.0 * (1.0 - (std::f64::consts::PI * a.cutoff_hz * a.dt).cos()), 2),
            Num::sig(1.0 / (SAMPLES_PER_CUTOFF * a.cutoff_hz), 3),
            SAMPLES_PER_CUTOFF
        ));
    }
    let method: Method = a.method.into();
    let grid = speed_grid(a.vmin, a.vmax, a.step);
    let options = ShockOptions {
        seat: a.seat,
        limit_g: a.limit_g,
        cutoff_hz: a.cutoff_hz,
        speeds: grid.iter().copied().map(from_kmh).collect(),
        resolution: from_kmh(RESOLUTION_KMH),
        settle: SHOCK_SETTLE,
        sim: SimOptions {
            method,
            dt: a.dt,
            rtol: a.rtol,
            atol: a.atol,
            contact: a.contact.into(),
            ..SimOptions::default()
        },
    };
    // Checked once, before any run: the fastest run over the lowest obstacle is the one that
    // resolves it worst.
    let lowest = heights.iter().copied().fold(f64::INFINITY, f64::min);
    let probe = obstacle(lowest)?;
    let fastest = SimOptions {
        speed: from_kmh(a.vmax),
        t_end: 1.0_f64.max(a.dt),
        ..options.sim
    };
    fastest.validate(model)?;
    if method == Method::Exact && !probe.is_piecewise_linear() {
        return Err(halfcar_core::SimError::NotPiecewiseLinear { road: probe.name() }.into());
    }
    warnings.extend(halfcar_core::integrate::warnings(model, &probe, &fastest));
    let bar = bar(con, options.work(heights.len()), "shock-limit");
    let progress = |n: u64| {
        advance(&bar, n);
        if crate::output::interrupt::interrupted() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    };
    let found = shock_limits(model, &heights, obstacle, &options, &progress)?;
    bar.finish_and_clear();
    let p = model.params();
    let seat_accel_per_kn = model
        .positions()
        .iter()
        .map(|l| 1000.0 * (1.0 / p.mb + a.seat * l / p.iy))
        .collect();
    Ok(ShockReport {
        vehicle: label.to_string(),
        obstacle: OBSTACLE_WORDS.to_string(),
        seat_m: a.seat,
        limit_g: a.limit_g,
        cutoff_hz: a.cutoff_hz,
        method: method.name(),
        contact: options.sim.contact.name(),
        dt: a.dt,
        rtol: (method == Method::Dopri5).then_some(a.rtol),
        atol: (method == Method::Dopri5).then_some(a.atol),
        vmin_kmh: a.vmin,
        vmax_kmh: a.vmax,
        step_kmh: a.step,
        resolution_kmh: RESOLUTION_KMH,
        settle_s: SHOCK_SETTLE,
        max_height_m: max,
        limits: found.iter().map(row).collect(),
        warnings,
        seat_accel_per_kn,
    })
}

fn row(l: &ShockLimit) -> LimitRow {
    let r = &l.run;
    LimitRow {
        height_m: l.height,
        speed_kmh: (l.bound == Bound::Reached).then(|| report_kmh(l.speed.expect("reached"))),
        bound: l.bound,
        speeds_kmh: l.speeds.iter().map(|&v| report_kmh(v)).collect(),
        peak_g: l.peak_g.clone(),
        peak: PeakRow {
            speed_kmh: report_kmh(r.speed),
            peak_g: r.peak.peak_g,
            t_s: r.peak.t,
            axle: r.axle.map(|i| i + 1),
            after_s: r.axle.zip(r.peak.t).map(|(i, t)| t - r.met_at[i]),
            met_at_s: r.met_at.clone(),
        },
    }
}

/// The speed column of a height: the speed, or which end of the grid it is beyond.
pub fn speed_words(r: &ShockReport, l: &LimitRow) -> String {
    match l.bound {
        Bound::Reached => format!("{:.1}", l.speed_kmh.expect("reached")),
        Bound::BelowVmin => format!("<= {} (below --vmin)", Num(r.vmin_kmh)),
        Bound::AboveVmax => format!("> {} (not shock-limited)", Num(r.vmax_kmh)),
    }
}

/// Which axle's crossing produced each height's peak, in words built from the numbers.
pub fn explanation(r: &ShockReport) -> Vec<String> {
    let gains: Vec<String> = r
        .seat_accel_per_kn
        .iter()
        .enumerate()
        .map(|(i, g)| format!("axle {}: {:.3}", i + 1, g))
        .collect();
    let mut out = vec![format!(
        "Each wheel that meets the obstacle is thrown up and pushes the hull through its suspension. \
         A force F at axle i (l_i m ahead of the centre of gravity) accelerates a seat x m ahead \
         of it by F·(1/mb + x·l_i/Iy): here, per kN, {} m/s² (seat at {} m). The peak of each \
         run is credited to the axle that met the obstacle last before it.",
        gains.join(", "),
        Num(r.seat_m)
    )];
    for l in &r.limits {
        let p = &l.peak;
        let (Some(axle), Some(t), Some(after)) = (p.axle, p.t_s, p.after_s) else {
            continue;
        };
        // `axle` is 1-based: the next one is at index `axle`.
        let next = match p.met_at_s.get(axle) {
            Some(m) => format!("axle {} meets it {:.3} s after the peak", axle + 1, m - t),
            None => "the last axle".to_string(),
        };
        out.push(format!(
            "{} m ({} in), {:.1} km/h: the peak {:.2} g comes at t = {:.3} s, {:.3} s after axle {axle} met the obstacle ({next}).",
            Num::sig(l.height_m, 4),
            Num::sig(l.height_m / 0.0254, 3),
            p.speed_kmh,
            p.peak_g,
            t,
            after,
        ));
    }
    out
}

fn markdown(r: &ShockReport, with_plot: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Shock-limited speed: {} ({} g at the seat, {} m ahead of the CG, {} Hz low-pass)\n",
        r.vehicle,
        Num(r.limit_g),
        Num(r.seat_m),
        Num(r.cutoff_hz)
    );
    let _ = writeln!(
        s,
        "Obstacle: {}. Grid {}..{} km/h every {}, {} dt = {} s, {} tyre contact; each run until {} s after the rear wheel leaves the obstacle.\n",
        r.obstacle,
        Num(r.vmin_kmh),
        Num(r.vmax_kmh),
        Num(r.step_kmh),
        r.method,
        Num(r.dt),
        r.contact,
        Num(r.settle_s)
    );
    let _ = writeln!(
        s,
        "The speed is the **first crossing**: the lowest grid speed whose peak filtered seat acceleration reaches {} g, refined by bisection to {} km/h between it and the grid speed before. The peak is not monotone in speed, so it may fall below the limit again above that speed.\n",
        Num(r.limit_g),
        Num(r.resolution_kmh)
    );
    let _ = writeln!(
        s,
        "| height (m) | height (in) | shock-limited speed (km/h) | peak there (g) | from axle |\n|---:|---:|---:|---:|---:|"
    );
    for l in &r.limits {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {} |",
            Num::sig(l.height_m, 4),
            Num::sig(l.height_m / 0.0254, 3),
            speed_words(r, l),
            l.peak.peak_g,
            l.peak.axle.map_or("-".to_string(), |a| a.to_string())
        );
    }
    let _ = writeln!(
        s,
        "\nThe peak is the run's at the speed in the table; where that is below --vmin, the run at --vmin; where the height is not shock-limited, the largest on the grid (at the speed named below)."
    );
    let _ = writeln!(s, "\n## Which axle's crossing produced the peak\n");
    for p in explanation(r) {
        let _ = writeln!(s, "{p}\n");
    }
    if !r.warnings.is_empty() {
        let _ = writeln!(s, "## Warnings\n");
        for w in &r.warnings {
            let _ = writeln!(s, "- {w}");
        }
        s.push('\n');
    }
    if with_plot {
        let _ = writeln!(
            s,
            "![Shock-limited speed against obstacle height](shock-limit.svg)"
        );
    }
    s
}

/// The shock-limited speed against obstacle height (the heights that reached the limit).
pub fn plot(r: &ShockReport) -> Panel {
    let (x, y): (Vec<f64>, Vec<f64>) = r
        .limits
        .iter()
        .filter_map(|l| l.speed_kmh.map(|v| (l.height_m, v)))
        .unzip();
    Panel::new(
        format!("Shock-limited speed ({} g): {}", Num(r.limit_g), r.vehicle),
        "obstacle height (m)",
        "speed (km/h)",
    )
    .with_subtitle(format!(
        "seat {} m ahead of the CG, {} Hz low-pass, first crossing",
        Num(r.seat_m),
        Num(r.cutoff_hz)
    ))
    .with(Series::new("shock-limited speed", &x, &y))
}
