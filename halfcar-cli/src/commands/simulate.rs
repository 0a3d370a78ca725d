//! `halfcar simulate`: one vehicle over one road at one speed, as CSV, JSON, a summary or a plot.

use std::io::{self, Write};

use halfcar_core::error::Num;
use halfcar_core::response::Beside;
use halfcar_core::road::{Road, RoadSpec};
use halfcar_core::{
    AxleEvents, Channel, Contact, LinearModel, Method, Metrics, Observer, Response, Sample,
    SimOptions, channels, from_kmh, simulate, with_vehicle,
};

use super::check_kept;
use super::flags::{
    ContactArg, InitialArg, MethodArg, OutputArgs, ROAD_HELP, ROAD_SHORT_HELP, plot_format, road,
    seconds, speed_kmh, tolerance,
};
use crate::error::{CliError, CliResult, OneOf};
use crate::output::{
    Console, Deferred, check_apart, defer_closed_pipe, emit, interrupt, write_file,
};
use crate::plot::decimate;
use crate::plot::{Panel, svg, svg_to_png};
use crate::progress::{Counting, bar};
use crate::vehicle::VehicleArgs;

/// Simulate a vehicle crossing a road at constant speed, from static equilibrium.
///
/// CSV columns (one row per output time t = k·dt): t (s), bounce (m, hull at the CG, up +),
/// pitch (rad, nose up +), zw1..zwN (m, wheels), defl1..deflN (m, suspension deflection
/// Zb + l·θ - Zw, extension +), ftyre1..ftyreN (N, tyre force change Kw·(zr - Zw), more load +),
/// zr1..zrN (m, road under each wheel), bounce_accel (m/s^2), pitch_accel (rad/s^2), and
/// for a vehicle with a tyre_radius ze1..zeN (m, the road each tyre meets: the envelope of its
/// rigid roller). Axles are numbered front to rear from 1. Tyre forces are floored at minus
/// the static load under unilateral contact (--contact): a wheel in the air carries none.
///
/// Examples:
///   halfcar simulate --vehicle 8x8 --speed 40 > run.csv
///   halfcar simulate --vehicle 4x4 --speed 10 --format summary
///   halfcar simulate --axles=2.4,-2.4 --road bump:h=0.08,length=1.5 --plot run.svg > run.csv
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file, a road); 1 the run failed (the
/// state stopped being finite, dopri5 could not meet its tolerance, a file could not be written).
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Simulate a vehicle crossing a road at constant speed (CSV, JSON, summary or plot)",
    mut_arg("plot", |a| a.help(PLOT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Speed in km/h (> 0).
    #[arg(long, value_name = "KM/H", default_value = "40", value_parser = speed_kmh, allow_hyphen_values = true)]
    pub speed: f64,
    /// The road (its help text is `ROAD_SHORT_HELP` and `ROAD_HELP`).
    #[arg(long, value_name = "SPEC", default_value = "step", value_parser = road,
        help = ROAD_SHORT_HELP, long_help = ROAD_HELP)]
    pub road: RoadSpec,
    /// End time in s.
    #[arg(long, value_name = "S", default_value = "10", value_parser = seconds, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Output step in s (and the step of rk4; must be below the model's RK4 stability limit).
    #[arg(long, value_name = "S", default_value = "1e-3", value_parser = seconds, allow_hyphen_values = true)]
    pub dt: f64,
    /// Integrator: rk4 (classic Runge-Kutta, the paper's), dopri5 (adaptive 5(4)), exact
    /// (matrix exponential; roads linear between breakpoints).
    #[arg(long, value_parser = OneOf::<MethodArg>::new(), default_value = "rk4")]
    pub method: MethodArg,
    /// Relative tolerance of dopri5 (> 0 and <= 0.1).
    #[arg(long, default_value = "1e-9", value_parser = tolerance, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance of dopri5 (> 0 and <= 0.1; m, rad and their rates).
    #[arg(long, default_value = "1e-12", value_parser = tolerance, allow_hyphen_values = true)]
    pub atol: f64,
    /// Initial state: equilibrium (at rest on the road heights under the wheels at t = 0, so a
    /// road that does not start at 0 gives no start-up transient) or zero (every displacement
    /// 0, the behaviour before).
    #[arg(long, value_parser = OneOf::<InitialArg>::new(), default_value = "equilibrium")]
    pub initial: InitialArg,
    /// Tyre contact: unilateral (a tyre pushes but never pulls, so a wheel may leave the ground
    /// and land again) or linear (the textbook tyre spring, which pulls; a warning names the
    /// axle and time where it does).
    #[arg(long, value_parser = OneOf::<ContactArg>::new(), default_value = "unilateral")]
    pub contact: ContactArg,
    /// What to print: csv (every sample), json (metrics and every sample), summary (the
    /// metrics table only: peaks, their times, RMS, final values).
    #[arg(long, value_parser = OneOf::<Format>::new(), default_value = "csv")]
    pub format: Format,
    /// Where the output and the plot go.
    #[command(flatten)]
    pub file: OutputArgs,
}

pub use super::MAX_KEPT_BYTES;

/// Checks that `path` can name an output file: not empty, not a folder (`-` is stdout).
pub(crate) fn writable_file(flag: &str, path: &std::path::Path) -> CliResult {
    if path.as_os_str().is_empty() {
        return Err(CliError::input(format!(
            "{flag}: empty: allowed is a file name"
        )));
    }
    if path.is_dir() {
        return Err(CliError::input(format!(
            "{flag} {}: is a folder: allowed is a file name",
            path.display()
        )));
    }
    Ok(())
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One row per sample.
    Csv,
    /// Metrics and every sample, column by column.
    Json,
    /// The metrics table.
    Summary,
}

/// What `--plot` draws here (the flag itself is [`OutputArgs`]'s).
const PLOT_HELP: &str = "Also draw bounce and pitch against time into this SVG (or PNG) file (`-`: SVG on stdout, with --output FILE)";

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    if let Some(p) = &args.file.plot {
        plot_format(p)?;
    }
    // Refused now rather than after the run: a result that cannot be put where it was asked,
    // or that would overwrite an input or another output.
    for (flag, path) in [("--output", &args.file.output), ("--plot", &args.file.plot)] {
        if let Some(p) = path {
            writable_file(flag, p)?;
        }
    }
    let mut inputs = args.vehicle.inputs();
    inputs.extend(args.road.csv_path().map(|p| ("--road", p)));
    let stdout = std::path::Path::new("-");
    let mut outputs = vec![("--output", args.file.output.as_deref().unwrap_or(stdout))];
    outputs.extend(args.file.plot.as_deref().map(|p| ("--plot", p)));
    check_apart(&inputs, &outputs, None)?;
    let opts = SimOptions {
        speed: from_kmh(args.speed),
        t_end: args.t_end,
        dt: args.dt,
        method: args.method.into(),
        rtol: args.rtol,
        atol: args.atol,
        initial: args.initial.into(),
        contact: args.contact.into(),
    };
    let road = args.road.build(opts.speed)?;
    with_vehicle!(&loaded.vehicle, m => run_model(con, m, &loaded.label, road.as_ref(), &opts, &args))
}

fn run_model<M: LinearModel>(
    con: &mut Console<'_>,
    model: &M,
    label: &str,
    road: &dyn Road,
    opts: &SimOptions,
    args: &Args,
) -> CliResult {
    opts.validate(model)?;
    // Checked before any output starts (simulate checks it too, once the CSV header is out).
    if opts.method == Method::Exact && !road.is_piecewise_linear() {
        return Err(halfcar_core::SimError::NotPiecewiseLinear { road: road.name() }.into());
    }
    let steps = opts.steps() as u64 + 1;
    let keep = args.format == Format::Json || args.file.plot.is_some();
    if keep {
        let (flag, instead) = if args.format == Format::Json {
            (
                "--format json",
                "raise --dt, lower --t-end, or use --format csv or summary",
            )
        } else {
            ("--plot", "raise --dt, lower --t-end, or drop --plot")
        };
        check_kept(steps, channels(model.axles()).len(), flag, instead)?;
    }
    // Allowed but inaccurate: said on stderr (and in the JSON), never silently.
    let warnings = halfcar_core::integrate::warnings(model, road, opts);
    for w in &warnings {
        crate::output::warn(con, w);
    }
    // Allowed but long: said before it starts, on stderr only (the numbers do not depend on it).
    if let Some(w) = super::warn_long_run(
        model,
        road,
        opts,
        args.format != Format::Summary,
        "lower --t-end",
    ) {
        crate::output::warn(con, w);
    }
    let progress = bar(con, steps, "simulate");
    let mut metrics = Metrics::default();
    let mut events = AxleEvents::new(model, opts.dt);
    events.contact = opts.contact;
    // Room for every sample up front (the cap above bounds it): grown by doubling, the columns
    // would hold up to twice what they keep.
    let mut response = keep.then(|| Response::with_capacity(model.axles(), steps as usize));
    let header = || {
        format!(
            "{label}, {} km/h, {}, {} dt = {} s, t = 0..{} s, from {}",
            Num(args.speed),
            road.name(),
            opts.method.name(),
            Num(opts.dt),
            Num(opts.t_end),
            opts.initial.name()
        )
    };
    let mut closed = Deferred::default();
    match args.format {
        Format::Csv => {
            // A failed run must not leave a file: the writer gets an error, so nothing is renamed
            // into place, and the run's own error is what the user sees.
            let mut failed = None;
            let written = emit(con, args.file.output.as_deref(), |w| {
                let enveloped = model.params().nonlinear.tyre_radius.is_some();
                let mut csv = CsvRows::new(w, model.axles(), enveloped)?;
                let rows = Beside(&mut csv, &mut events);
                let result = match &mut response {
                    Some(r) => {
                        simulate(model, road, opts, &mut Counting::new((rows, r), &progress))
                    }
                    None => simulate(model, road, opts, &mut Counting::new(rows, &progress)),
                };
                let result = result.and_then(|()| csv.non_finite.take().map_or(Ok(()), Err));
                if let Err(e) = result {
                    failed = Some(e);
                    return Err(io::Error::other("simulation failed"));
                }
                csv.done()
            });
            if let Some(e) = failed {
                return Err(e.into());
            }
            for w in tension_warnings(&events) {
                crate::output::warn(con, &w);
            }
            // The run went on for the plot (a pair of observers is done only when both are), so
            // the plot is complete: drawn, then the closed pipe reported.
            if response.is_some() {
                closed = defer_closed_pipe(written)?;
            } else {
                written?;
            }
        }
        Format::Summary | Format::Json => {
            let figures = Beside(&mut metrics, &mut events);
            match &mut response {
                Some(r) => simulate(
                    model,
                    road,
                    opts,
                    &mut Counting::new((figures, r), &progress),
                )?,
                None => simulate(model, road, opts, &mut Counting::new(figures, &progress))?,
            }
            interrupt::check()?;
            metrics.check_finite()?;
            let after = tension_warnings(&events);
            for w in &after {
                crate::output::warn(con, w);
            }
            let elements = !model.params().nonlinear.is_none();
            let written = if args.format == Format::Summary {
                let mut text = summary(&header(), &metrics);
                if elements || events.any() {
                    text.push_str(&events_table(&events));
                }
                emit(con, args.file.output.as_deref(), |w| {
                    w.write_all(text.as_bytes())
                })
            } else {
                // The samples are written from the record itself, into the place `json` keeps
                // for them (its empty map).
                let mut json = json(model, label, args.speed, opts, road, &metrics, None);
                finish_json(&mut json, model, opts, &events, warnings.clone(), after);
                let samples = response.as_ref().map(ByName::new);
                emit(con, args.file.output.as_deref(), |w| match &samples {
                    Some(samples) => crate::output::write_json_with(w, &json, "samples", samples),
                    None => {
                        serde_json::to_writer_pretty(&mut *w, &json)?;
                        writeln!(w)
                    }
                })
            };
            // The run is over: the plot, if any, is drawn before the closed pipe is reported.
            closed = defer_closed_pipe(written)?;
        }
    }
    if let (Some(path), Some(r)) = (&args.file.plot, &response) {
        let t = r.channel(Channel::Time).unwrap_or_default();
        // The run's description is the subtitle (it is wider than any title can be); the
        // curves keep every extreme at a few points per pixel (bucket minima and maxima).
        let curve = |c: Channel| decimate(&c.name(), t, r.channel(c).unwrap_or_default());
        let panels = [
            Panel::new("Bounce against time", "t (s)", "bounce Zb (m)")
                .with_subtitle(header())
                .with(curve(Channel::Bounce)),
            Panel::new("Pitch against time", "t (s)", "pitch θ (rad)").with(curve(Channel::Pitch)),
        ];
        let doc =
            svg(&panels, 900).map_err(|e| CliError::Failed(format!("cannot draw --plot: {e}")))?;
        if plot_format(path)? == "png" {
            let png = svg_to_png(&doc, 1.0)
                .map_err(|e| CliError::Failed(format!("cannot draw --plot: {e}")))?;
            write_file(con, path, &png)?;
        } else {
            write_file(con, path, doc.as_bytes())?;
        }
    }
    closed.finish()
}

/// Streams samples as CSV rows.
struct CsvRows<'w> {
    out: csv::Writer<&'w mut dyn Write>,
    row: Vec<f64>,
    /// Scratch space for one number's text.
    buf: String,
    names: Vec<String>,
    /// The road each tyre meets (`ze1..`) follows the channels: the vehicle's tyres envelop it.
    enveloped: bool,
    error: Option<io::Error>,
    /// A value that is not finite (an output beyond f64 where the state is not): the run
    /// fails rather than write `inf`.
    non_finite: Option<halfcar_core::SimError>,
}

impl<'w> CsvRows<'w> {
    fn new(w: &'w mut dyn Write, axles: usize, enveloped: bool) -> io::Result<Self> {
        let mut out = csv::Writer::from_writer(w);
        let mut names: Vec<String> = channels(axles).into_iter().map(|c| c.name).collect();
        if enveloped {
            names.extend((1..=axles).map(|i| format!("ze{i}")));
        }
        out.write_record(&names).map_err(io::Error::other)?;
        Ok(CsvRows {
            out,
            row: vec![0.0; names.len()],
            buf: String::new(),
            names,
            enveloped,
            error: None,
            non_finite: None,
        })
    }

    fn done(mut self) -> io::Result<()> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.flush()
    }
}

impl Observer for CsvRows<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.error.is_some() {
            return;
        }
        let width = self.row.len() - if self.enveloped { s.axles() } else { 0 };
        s.write_row(&mut self.row[..width]);
        if self.enveloped {
            self.row[width..].copy_from_slice(s.envelope);
        }
        let mut finite = true;
        for v in &mut self.row {
            *v += 0.0; // -0.0 reads as a sign where there is none
            finite &= v.is_finite();
        }
        if !finite {
            let j = self.row.iter().position(|v| !v.is_finite()).unwrap_or(0);
            self.non_finite = Some(halfcar_core::SimError::NonFinite {
                t: s.t,
                component: format!("output {}", self.names[j]),
                value: self.row[j],
            });
            return;
        }
        if let Err(e) = crate::output::csv_numbers(&mut self.out, &self.row, &mut self.buf) {
            self.error = Some(match e.into_kind() {
                csv::ErrorKind::Io(io) => io,
                other => io::Error::other(format!("{other:?}")),
            });
        }
    }
    /// A write failed (the reader closed the pipe, the disk is full): the rest of the run
    /// would go nowhere.
    fn done(&self) -> bool {
        self.error.is_some() || self.non_finite.is_some()
    }
}

/// The columns of a record as [`json`] writes its `samples`: a map from each channel's name to
/// its values, in name order (that of a `serde_json` map, as it always was), borrowed.
struct ByName<'a>(Vec<(&'a str, &'a [f64])>);

impl<'a> ByName<'a> {
    fn new(r: &'a Response) -> Self {
        let mut columns: Vec<(&str, &[f64])> = r
            .names()
            .iter()
            .zip(r.channels())
            .map(|(name, c)| (name.as_str(), r.channel(c).unwrap_or_default()))
            .collect();
        columns.sort_by(|a, b| a.0.cmp(b.0));
        ByName(columns)
    }
}

impl serde::Serialize for ByName<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (name, values) in &self.0 {
            map.serialize_entry(name, values)?;
        }
        map.end()
    }
}

/// Completes [`json`]'s document once the run is over: `warnings` (those known `before` the
/// run, then those it raised, `after`), and `contact` and `events` where there is something to
/// say (the vehicle has nonlinear elements, a wheel lifted, or the contact is not the default).
///
/// ```
/// use halfcar_core::{AxleEvents, Paper4x4, SimOptions};
/// let car = Paper4x4::paper();
/// let opts = SimOptions::default();
/// let mut doc = serde_json::json!({});
/// let events = AxleEvents::new(&car, opts.dt);
/// halfcar_cli::commands::simulate::finish_json(&mut doc, &car, &opts, &events, vec!["w".into()], vec![]);
/// assert_eq!(doc["warnings"], serde_json::json!(["w"]));
/// assert!(doc.get("events").is_none());
/// ```
pub fn finish_json<M: LinearModel>(
    json: &mut serde_json::Value,
    model: &M,
    opts: &SimOptions,
    events: &AxleEvents,
    mut before: Vec<String>,
    after: Vec<String>,
) {
    before.extend(after);
    json["warnings"] = before.into();
    let elements = !model.params().nonlinear.is_none();
    if elements || events.any() || opts.contact != Contact::Unilateral {
        json["contact"] = opts.contact.name().into();
        json["events"] = serde_json::to_value(&events.axles).unwrap_or_default();
    }
}

/// Under linear contact, a sentence per axle whose tyre pulled: that answer is not the
/// vehicle's.
pub fn tension_warnings(events: &AxleEvents) -> Vec<String> {
    if events.contact != Contact::Linear {
        return Vec::new();
    }
    events
        .axles
        .iter()
        .filter_map(|a| {
            let t = a.lift_off_at?;
            Some(format!(
                "--contact linear put the tyre of axle {} in tension from t = {} s (for {} s in all): its wheel would have left the ground, so these numbers are not the vehicle's (drop --contact linear for unilateral contact)",
                a.axle,
                Num::sig(t, 6),
                Num::sig(a.airborne_s, 4)
            ))
        })
        .collect()
}

/// The per-axle table of lift-off and stop contacts.
fn events_table(events: &AxleEvents) -> String {
    let air = if events.contact == Contact::Linear {
        "in tension"
    } else {
        "lift-off"
    };
    let mut s = format!(
        "\n{:<5} {:>15} {:>13} {:>13} {:>15} {:>13} {:>15} {:>13}\n",
        "axle",
        "static load (N)",
        format!("{air} (s)"),
        "airborne (s)",
        "bump stop (m)",
        "bump (N)",
        "rebound (m)",
        "rebound (N)"
    );
    let stop = |c: &Option<halfcar_core::StopContact>| {
        c.map_or(("-".to_string(), "-".to_string()), |c| {
            (sig(c.peak_penetration_m), sig(c.peak_force_n))
        })
    };
    for a in &events.axles {
        let (bump, bump_f) = stop(&a.bump_stop);
        let (rebound, rebound_f) = stop(&a.rebound_stop);
        s.push_str(&format!(
            "{:<5} {:>15} {:>13} {:>13} {:>15} {:>13} {:>15} {:>13}\n",
            a.axle,
            sig(a.static_load),
            a.lift_off_at.map_or("-".to_string(), |t| Num::fixed(t, 4)),
            Num::fixed(a.airborne_s, 4),
            bump,
            bump_f,
            rebound,
            rebound_f
        ));
    }
    s.push_str("(stops: largest penetration past the gap and the stop's force there)\n");
    s
}

/// A summary value: six significant digits, written as every number is (see [`Num`]).
fn sig(v: f64) -> String {
    // + 0.0: -0.0 reads as a sign where there is none.
    Num::sig(v + 0.0, 6).to_string()
}

fn summary(header: &str, m: &Metrics) -> String {
    let mut s = format!("{header} ({} samples)\n", m.samples);
    s.push_str(&format!(
        "{:<14} {:<8} {:>13} {:>9} {:>13} {:>9} {:>13} {:>13}\n",
        "channel", "unit", "max", "t_max (s)", "min", "t_min (s)", "rms", "final"
    ));
    for c in &m.channels {
        s.push_str(&format!(
            "{:<14} {:<8} {:>13} {:>9.4} {:>13} {:>9.4} {:>13} {:>13}\n",
            c.channel.name(),
            c.unit,
            sig(c.max),
            c.t_max,
            sig(c.min),
            c.t_min,
            sig(c.rms),
            sig(c.last)
        ));
    }
    s
}

/// The document `--format json` prints, with the samples of `response` (an empty map without
/// one) and no `warnings` (the caller adds them): `speed_kmh` is the speed as given, in km/h.
/// `halfcar-py`'s `Run.to_dict()` is this document.
///
/// ```
/// use halfcar_core::{Metrics, Paper4x4, SimOptions, road::Step, simulate};
/// let car = Paper4x4::paper();
/// let opts = SimOptions { speed: 10.0, t_end: 1.0, ..SimOptions::default() };
/// let road = Step::builder().height(0.1).at_distance(1.0).unwrap();
/// let mut metrics = Metrics::default();
/// simulate(&car, &road, &opts, &mut metrics).unwrap();
/// let doc = halfcar_cli::commands::simulate::json(&car, "4x4", 36.0, &opts, &road, &metrics, None);
/// assert_eq!(doc["speed_kmh"], 36.0);
/// assert_eq!(doc["metrics"][0]["name"], "bounce");
/// ```
pub fn json<M: LinearModel>(
    model: &M,
    label: &str,
    speed_kmh: f64,
    opts: &SimOptions,
    road: &dyn Road,
    metrics: &Metrics,
    response: Option<&Response>,
) -> serde_json::Value {
    // A map of column name to values (serde_json's, so in name order as it always was).
    let samples = response.map_or_else(
        || serde_json::Value::Object(serde_json::Map::new()),
        |r| serde_json::to_value(r).unwrap_or_default(),
    );
    serde_json::json!({
        "vehicle": label,
        "axles": model.positions(),
        "params": model.params(),
        "speed_kmh": speed_kmh,
        "road": road.name(),
        "method": opts.method.name(),
        "dt": opts.dt,
        "t_end": opts.t_end,
        "initial": opts.initial.name(),
        "channels": channels(model.axles()),
        "metrics": metrics.channels,
        "samples": samples,
    })
}
