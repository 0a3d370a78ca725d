//! `halfcar frf`: road-to-response frequency response of a vehicle at a speed.

use std::io::{self, Write};

use halfcar_core::{Channel, LinearModel, from_kmh};
use halfcar_modal::{Complex, Frf, FrfOptions, UndampedMode, frequency_response, undamped_modes};

use super::flags::{OutputArgs, hertz, plot_format, points, speed_kmh};
use crate::error::{CliError, CliResult, OneOf};
use crate::output::{Console, defer_closed_pipe, emit, write_file};
use crate::plot::{Panel, Scale, Series, svg};
use crate::vehicle::VehicleArgs;

/// Frequency response from the road to the hull, suspensions and tyres at a constant speed.
///
/// A harmonic road of unit amplitude (1 m) under the front wheel reaches wheel i later by
/// τ_i = (l_1 - l_i)/v, so every wheel's input carries e^{-iωτ_i} and the responses show the
/// wheelbase filtering (frequencies at which the wheels cancel in bounce or in pitch). Each
/// frequency is one complex solve of (K - ω²M + iωC) X = B e^{-iωτ}, on a log-spaced grid.
///
/// CSV columns: f_hz (Hz), then CHANNEL_mag and CHANNEL_phase for each channel, phase in
/// degrees in (-180, 180], relative to the road under the front wheel:
///   bounce        hull bounce at the CG, m/m
///   pitch         hull pitch (nose up +), rad/m
///   bounce_accel  hull vertical acceleration at the CG, (m/s^2)/m
///   deflI         suspension deflection Zb + l_I θ - Zw_I of axle I (from 1), m/m
///   ftyreI        dynamic tyre force Kw_I (z_rI - Zw_I) of axle I (more load +), N/m
/// (the names of `halfcar simulate`'s columns)
///
/// Examples:
///   halfcar frf --vehicle 8x8 --speed 40 > frf.csv
///   halfcar frf --vehicle 6x6 --speed 60 --plot bode.svg > bode.csv
///   halfcar frf --vehicle 4x4 --f-min 0.5 --f-max 5 --points 200 --format json > frf-4x4.json
///
/// Exit status: 0 done; 2 bad input (a flag, a vehicle file); 1 a file could not be written.
#[derive(Clone, Debug, clap::Args)]
#[command(
    verbatim_doc_comment,
    about = "Frequency response from the road to the hull, suspensions and tyres at one speed",
    mut_arg("plot", |a| a.help(PLOT_HELP))
)]
pub struct Args {
    /// The vehicle and its model kind (`--vehicle`, `--model`).
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// Speed in km/h (> 0).
    #[arg(long, value_name = "KM/H", default_value = "40", value_parser = speed_kmh, allow_hyphen_values = true)]
    pub speed: f64,
    /// Lowest frequency of the grid, Hz (> 0).
    #[arg(long, value_name = "HZ", default_value = "0.1", value_parser = hertz, allow_hyphen_values = true)]
    pub f_min: f64,
    /// Highest frequency of the grid, Hz (> --f-min).
    #[arg(long, value_name = "HZ", default_value = "50", value_parser = hertz, allow_hyphen_values = true)]
    pub f_max: f64,
    /// Number of log-spaced frequencies, 2 to 100000.
    #[arg(long, value_name = "N", default_value = "400", value_parser = points, allow_hyphen_values = true)]
    pub points: usize,
    /// Output: csv (one row per frequency) or json (columns, units and the natural frequencies).
    #[arg(long, value_parser = OneOf::<Format>::new(), default_value = "csv")]
    pub format: Format,
    /// Where the table and the plot go.
    #[command(flatten)]
    pub file: OutputArgs,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One row per frequency.
    Csv,
    /// Column by column, with units.
    Json,
}

/// What `--plot` draws here (the flag itself is [`OutputArgs`]'s).
const PLOT_HELP: &str = "Also draw a Bode magnitude plot (bounce, pitch, hull acceleration; log-log, natural frequencies marked) into this SVG (or PNG) file";

/// Runs the command.
pub fn run(con: &mut Console<'_>, args: Args) -> CliResult {
    let loaded = args.vehicle.load()?;
    if let Some(note) = crate::vehicle::linearised_note(&loaded.vehicle) {
        crate::output::warn(con, &note);
    }
    if let Some(p) = &args.file.plot {
        plot_format(p)?;
    }
    for (flag, path) in [("--output", &args.file.output), ("--plot", &args.file.plot)] {
        if let Some(p) = path {
            super::simulate::writable_file(flag, p)?;
        }
    }
    let stdout = std::path::Path::new("-");
    let mut outputs = vec![("--output", args.file.output.as_deref().unwrap_or(stdout))];
    outputs.extend(args.file.plot.as_deref().map(|p| ("--plot", p)));
    crate::output::check_apart(&args.vehicle.inputs(), &outputs, None)?;
    let options = FrfOptions {
        speed: from_kmh(args.speed),
        f_min_hz: args.f_min,
        f_max_hz: args.f_max,
        points: args.points,
    };
    options.validate()?;
    // Magnitude and phase of every channel at every frequency, kept for the CSV, JSON and plot.
    super::check_kept(
        args.points as u64,
        2 * (3 + 2 * loaded.vehicle.positions().len()),
        "frf",
        "lower --points",
    )?;
    let (frf, modes, positions) = compute(&loaded.vehicle, &options)?;
    let written = match args.format {
        Format::Csv => emit(con, args.file.output.as_deref(), |w| write_csv(w, &frf)),
        Format::Json => {
            // The channels are written from the response itself, into the place `json` keeps
            // for them.
            let json = json(&loaded.label, &positions, args.speed, &frf, &modes);
            let channels = Channels(frf.channels().collect());
            emit(con, args.file.output.as_deref(), |w| {
                crate::output::write_json_with(w, &json, "channels", &channels)
            })
        }
    };
    // `frf --plot bode.svg | head -1` still gets its plot.
    let written = defer_closed_pipe(written)?;
    if let Some(path) = &args.file.plot {
        let title = format!("{}, {} km/h", loaded.label, args.speed);
        let doc = svg(&bode(&title, &frf, &modes), 900)
            .map_err(|e| CliError::Failed(format!("cannot draw --plot: {e}")))?;
        if plot_format(path)? == "png" {
            let png = crate::plot::svg_to_png(&doc, 2.0)
                .map_err(|e| CliError::Failed(format!("cannot draw --plot: {e}")))?;
            write_file(con, path, &png)?;
        } else {
            write_file(con, path, doc.as_bytes())?;
        }
    }
    written.finish()
}

type Computed = (Frf, Vec<UndampedMode>, Vec<f64>);

fn compute<M: LinearModel>(model: &M, options: &FrfOptions) -> CliResult<Computed> {
    let frf = frequency_response(model, options)?;
    let modes = undamped_modes(model)?;
    Ok((frf, modes, model.positions().to_vec()))
}

fn write_csv(w: &mut dyn Write, frf: &Frf) -> io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(frf.header()).map_err(csv_io)?;
    let mut buf = String::new();
    for row in frf.rows() {
        crate::output::csv_numbers(&mut out, &row, &mut buf).map_err(csv_io)?;
    }
    out.flush()
}

/// The I/O error inside a CSV error, so that a closed pipe stays a closed pipe.
fn csv_io(e: csv::Error) -> io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => io,
        other => io::Error::other(format!("{other:?}")),
    }
}

fn json(
    label: &str,
    positions: &[f64],
    speed_kmh: f64,
    frf: &Frf,
    modes: &[UndampedMode],
) -> serde_json::Value {
    let natural: Vec<serde_json::Value> = modes
        .iter()
        .map(|m| serde_json::json!({"frequency_hz": m.frequency_hz, "kind": m.kind.to_string()}))
        .collect();
    serde_json::json!({
        "vehicle": label,
        "axles": positions,
        "speed_kmh": speed_kmh,
        "speed_m_s": frf.speed,
        "input": "unit road height under the front wheel (1 m); wheel i delayed by (l_1 - l_i)/v",
        "phase_unit": "deg",
        "natural_frequencies": natural,
        "f_hz": frf.f_hz,
        // A place for [`Channels`], which `run` writes there.
        "channels": [],
    })
}

/// The channels of a response as the JSON lists them: each an object of its `magnitude` and
/// `phase_deg` at every frequency, its `name` and `unit` (in that order: a `serde_json` map's,
/// as it always was), computed as they are written.
struct Channels<'a>(Vec<(Channel, &'a [Complex<f64>])>);

impl serde::Serialize for Channels<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{SerializeMap, SerializeSeq};
        struct Each<F>(F);
        impl<F: Fn() -> I, I: ExactSizeIterator<Item = f64>> serde::Serialize for Each<F> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.collect_seq((self.0)())
            }
        }
        struct One<'a>(Channel, &'a [Complex<f64>]);
        impl serde::Serialize for One<'_> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                let values = self.1;
                let mut map = s.serialize_map(Some(4))?;
                map.serialize_entry("magnitude", &Each(|| values.iter().map(|z| z.norm())))?;
                map.serialize_entry("name", &self.0)?;
                let phase = || values.iter().map(|&z| halfcar_modal::phase_deg(z));
                map.serialize_entry("phase_deg", &Each(phase))?;
                map.serialize_entry("unit", &Frf::unit(self.0))?;
                map.end()
            }
        }
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for &(c, values) in &self.0 {
            seq.serialize_element(&One(c, values))?;
        }
        seq.end()
    }
}

/// Markers at the natural frequencies inside the grid. Modes within 2 % of each other share one
/// line (`13.90 Hz wheel-hop x4`); lines closer than a factor 1.6 share one label, carried by the
/// first of them, so the labels do not overprint.
fn markers(frf: &Frf, modes: &[UndampedMode]) -> Vec<(f64, String)> {
    let (lo, hi) = (frf.f_hz[0], frf.f_hz[frf.f_hz.len() - 1]);
    let mut lines: Vec<(f64, String, usize)> = Vec::new();
    for m in modes.iter().filter(|m| (lo..=hi).contains(&m.frequency_hz)) {
        let kind = m.kind.to_string();
        let kind = kind.split(' ').next().unwrap_or("").to_string();
        match lines.last_mut() {
            Some((f, _, count)) if m.frequency_hz <= *f * 1.02 => *count += 1,
            _ => lines.push((m.frequency_hz, kind, 1)),
        }
    }
    let mut out: Vec<(f64, String)> = Vec::new();
    let mut label_at = 0;
    for (f, kind, count) in lines {
        let text = if count > 1 {
            format!("{f:.2} Hz {kind} x{count}")
        } else {
            format!("{f:.2} Hz {kind}")
        };
        if !out.is_empty() && f < out[label_at].0 * 1.6 {
            out[label_at].1.push_str(&format!(", {text}"));
            out.push((f, String::new()));
        } else {
            label_at = out.len();
            out.push((f, text));
        }
    }
    out
}

fn magnitudes(values: &[halfcar_modal::Complex<f64>]) -> Vec<f64> {
    values.iter().map(|z| z.norm()).collect()
}

fn bode(title: &str, frf: &Frf, modes: &[UndampedMode]) -> Vec<Panel> {
    let marks = markers(frf, modes);
    let panel = |channel: Channel, what: &str, values: &[halfcar_modal::Complex<f64>]| {
        let name = channel.name();
        let unit = Frf::unit(channel);
        let mut p = Panel::new(
            format!("{what}: {title}"),
            "f (Hz)",
            format!("|{name}| ({unit})"),
        )
        .with(Series::new(&name, &frf.f_hz, &magnitudes(values)));
        p.x_scale = Scale::Log;
        p.y_scale = Scale::Log;
        p.markers = marks.clone();
        p
    };
    vec![
        panel(Channel::Bounce, "Bounce transmissibility", &frf.bounce),
        panel(Channel::Pitch, "Pitch per road height", &frf.pitch),
        panel(
            Channel::BounceAccel,
            "Hull acceleration per road height",
            &frf.acceleration,
        ),
    ]
}
