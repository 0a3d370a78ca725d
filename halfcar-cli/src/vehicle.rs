//! Which vehicle a command runs: a Table 1 preset (`4x4`, `6x6`, `8x8`), a TOML vehicle file, or
//! a bare list of axle positions with Table 1 values.

use std::path::Path;

use halfcar_core::{Nonlinear, Params, RuntimeModel, Vehicle};
use serde::Deserialize;
use toml::Spanned;

use crate::error::{CliError, CliResult};

/// Which implementation of a preset runs: the macro-generated one or the runtime loop one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelKind {
    /// The `halfcar!`-generated, unrolled model (presets only).
    #[default]
    Generated,
    /// The runtime model, loops over the axles.
    Runtime,
}

/// A vehicle, with a name for reports.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// E.g. `8x8` or the file's `name`.
    pub label: String,
    /// The model.
    pub vehicle: Vehicle,
}

/// The vehicle from `--vehicle` (preset name or TOML file) or `--axles` (positions, m); one
/// whose parameters overflow in their ratios is refused here, for every command.
pub fn load(vehicle: Option<&str>, axles: Option<&str>, kind: ModelKind) -> CliResult<Loaded> {
    let loaded = load_unchecked(vehicle, axles, kind)?;
    halfcar_core::integrate::check_model(&loaded.vehicle).map_err(|e| match vehicle {
        Some(v) if axles.is_none() => CliError::from(e).within(format_args!("--vehicle {v}")),
        _ => CliError::from(e).within("--axles"),
    })?;
    Ok(loaded)
}

fn load_unchecked(
    vehicle: Option<&str>,
    axles: Option<&str>,
    kind: ModelKind,
) -> CliResult<Loaded> {
    match (vehicle, axles) {
        (Some(_), Some(_)) => Err(CliError::input(
            "--vehicle and --axles: allowed is one of them, not both",
        )),
        (None, Some(list)) => {
            let positions = parse_list("--axles", list)?;
            let label = format!("{}-axle [{list}]", positions.len());
            let model = RuntimeModel::paper(&positions)
                .map_err(|e| CliError::Layout(e).within("--axles"))?;
            Ok(Loaded {
                label,
                vehicle: Vehicle::Runtime(model),
            })
        }
        (v, None) => {
            let name = v.unwrap_or("8x8");
            let preset = match kind {
                ModelKind::Generated => Vehicle::preset(name),
                ModelKind::Runtime => Vehicle::runtime_preset(name),
            };
            if let Some(vehicle) = preset {
                return Ok(Loaded {
                    label: name.to_string(),
                    vehicle,
                });
            }
            // Files always give runtime models: their layout is not known at compile time.
            if name.ends_with(".toml") || Path::new(name).exists() {
                return load_file(Path::new(name));
            }
            Err(CliError::input(format!(
                "--vehicle `{name}`: allowed is 4x4, 6x6, 8x8 or a path to a .toml vehicle file"
            )))
        }
    }
}

/// A comma-separated list of numbers, e.g. `2.38,-2.38`.
pub fn parse_list(flag: &str, text: &str) -> CliResult<Vec<f64>> {
    text.split(',')
        .map(|s| {
            let s = s.trim();
            s.parse::<f64>()
                .map_err(|_| CliError::input(format!("{flag}: `{s}` is not a number; allowed is a comma-separated list of numbers")))
                .and_then(|v| {
                    if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(CliError::input(format!("{flag}: {v}: allowed is finite numbers")))
                    }
                })
        })
        .collect()
}

/// A vehicle file. Per-axle values (`kb`, `cb`, `kw`, `mw` and the optional nonlinear elements)
/// are one number for every axle or a list with one number per axle.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    name: Option<String>,
    axles: Spanned<Vec<f64>>,
    mb: Spanned<f64>,
    iy: Spanned<f64>,
    kb: Spanned<PerAxle>,
    cb: Spanned<PerAxle>,
    kw: Spanned<PerAxle>,
    mw: Spanned<PerAxle>,
    cb_rebound: Option<Spanned<PerAxle>>,
    bump_gap: Option<Spanned<PerAxle>>,
    bump_k: Option<Spanned<PerAxle>>,
    rebound_gap: Option<Spanned<PerAxle>>,
    rebound_k: Option<Spanned<PerAxle>>,
    tyre_radius: Option<Spanned<PerAxle>>,
}

#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "allowed is a number, or a list of one number per axle"
)]
enum PerAxle {
    One(f64),
    Each(Vec<f64>),
}

/// Reads and checks a vehicle file; errors name the file, line and field.
pub fn load_file(path: &Path) -> CliResult<Loaded> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("--vehicle {}: cannot read: {e}", path.display())))?;
    let at = |span: std::ops::Range<usize>| {
        let line = text[..span.start.min(text.len())].matches('\n').count() + 1;
        format!("{}:{line}", path.display())
    };
    let file: VehicleFile = toml::from_str(&text).map_err(|e| {
        let place = e
            .span()
            .map(&at)
            .unwrap_or_else(|| path.display().to_string());
        CliError::input(format!("--vehicle {place}: {}", toml_message(&e, &text)))
    })?;
    let positions = file.axles.get_ref().clone();
    let n = positions.len();
    let per_axle = |field: &str, v: &Spanned<PerAxle>| -> CliResult<Vec<f64>> {
        match v.get_ref() {
            PerAxle::One(x) => Ok(vec![*x; n]),
            PerAxle::Each(list) if list.len() == n => Ok(list.clone()),
            PerAxle::Each(list) => Err(CliError::input(format!(
                "--vehicle {}: {field} has {} values: allowed is one number or one per axle ({n})",
                at(v.span()),
                list.len()
            ))),
        }
    };
    let optional = |field: &str, v: &Option<Spanned<PerAxle>>| -> CliResult<Option<Vec<f64>>> {
        v.as_ref().map(|v| per_axle(field, v)).transpose()
    };
    let params = Params {
        mb: *file.mb.get_ref(),
        iy: *file.iy.get_ref(),
        kb: per_axle("kb", &file.kb)?,
        cb: per_axle("cb", &file.cb)?,
        kw: per_axle("kw", &file.kw)?,
        mw: per_axle("mw", &file.mw)?,
        nonlinear: Nonlinear {
            cb_rebound: optional("cb_rebound", &file.cb_rebound)?,
            bump_gap: optional("bump_gap", &file.bump_gap)?,
            bump_k: optional("bump_k", &file.bump_k)?,
            rebound_gap: optional("rebound_gap", &file.rebound_gap)?,
            rebound_k: optional("rebound_k", &file.rebound_k)?,
            tyre_radius: optional("tyre_radius", &file.tyre_radius)?,
        },
    };
    let span_of = |field: &str| {
        let optional = match field {
            "cb_rebound" => &file.cb_rebound,
            "bump_gap" => &file.bump_gap,
            "bump_k" => &file.bump_k,
            "rebound_gap" => &file.rebound_gap,
            "rebound_k" => &file.rebound_k,
            "tyre_radius" => &file.tyre_radius,
            _ => &None,
        };
        match field {
            "mb" => file.mb.span(),
            "iy" => file.iy.span(),
            "kb" => file.kb.span(),
            "cb" => file.cb.span(),
            "kw" => file.kw.span(),
            "mw" => file.mw.span(),
            _ => optional
                .as_ref()
                .map_or_else(|| file.axles.span(), |v| v.span()),
        }
    };
    let model = RuntimeModel::new(positions, params).map_err(|e| {
        let field = match &e {
            halfcar_core::LayoutError::Param(halfcar_core::ParamError::OutOfRange {
                range: halfcar_core::check::OutOfRange { field, .. },
                ..
            })
            | halfcar_core::LayoutError::Param(halfcar_core::ParamError::Length {
                field, ..
            }) => field,
            _ => "axles",
        };
        CliError::Layout(e).within(format_args!("--vehicle {}", at(span_of(field))))
    })?;
    Ok(Loaded {
        label: file.name.unwrap_or_else(|| {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        }),
        vehicle: Vehicle::Runtime(model),
    })
}

/// The fields of a vehicle file, for messages.
const FIELDS: &str = "axles, mb, iy, kb, cb, kw, mw (and an optional name)";

/// A TOML error as one line that names the field at fault (toml's own message for a value of the
/// wrong type does not) and what is allowed.
fn toml_message(e: &toml::de::Error, text: &str) -> String {
    let message = e
        .message()
        .trim()
        .replace("expected f64", "expected a number")
        // serde's name for an integer past 64 bits is its own business, not the user's.
        .replace(
            " as i128, expected a number",
            " beyond 64-bit integers, expected a number (write it as a float: 1e20)",
        )
        .replace("expected a sequence", "expected a list of numbers");
    // Without the input, toml renders the key path of the value at fault on a line of its own.
    let mut bare = e.clone();
    bare.set_input(None);
    let rendered = bare.to_string();
    let key = rendered
        .lines()
        .find_map(|l| l.strip_prefix("in `").and_then(|k| k.strip_suffix('`')));
    let quoted = e
        .span()
        .and_then(|s| text.get(s))
        .map(str::trim)
        .filter(|k| !k.is_empty() && !k.contains('\n'));
    if message == "duplicate key"
        && let Some(k) = quoted
    {
        format!("duplicate key `{k}`: allowed is each field once")
    } else if message.starts_with("missing field") {
        format!("{message}: a vehicle file needs {FIELDS}")
    } else if let Some(key) = key.filter(|k| !message.contains(&format!("`{k}`"))) {
        format!("{key}: {message}")
    } else {
        message
    }
}

/// For the analyses of the linear model (modes, frequency responses, random-road spectra, the
/// optimiser's objectives): what of `vehicle` they leave out, in a sentence, if it has
/// nonlinear elements.
pub fn linearised_note(vehicle: &Vehicle) -> Option<String> {
    use halfcar_core::Model;
    let n = vehicle.params().nonlinear;
    let mut left = Vec::new();
    if n.bump_gap.is_some() || n.rebound_gap.is_some() {
        left.push("its stops");
    }
    if n.cb_rebound.is_some() {
        left.push("its rebound damping (cb acts both ways)");
    }
    if n.tyre_radius.is_some() {
        left.push("its tyre envelope");
    }
    if left.is_empty() {
        return None;
    }
    Some(format!(
        "these figures are of the model linearised about static equilibrium: {} and unilateral tyre contact are left out (time-domain runs include them)",
        left.join(", ")
    ))
}

/// The flags that choose a vehicle, shared by every command.
#[derive(Clone, Debug, clap::Args)]
pub struct VehicleArgs {
    /// Vehicle: a Table 1 preset (4x4: axles at 2.38, -2.38 m; 6x6: 2.38, 0, -2.38 m;
    /// 8x8: 2.38, 0.79, -0.79, -2.38 m) or a TOML vehicle file (see vehicles/8x8.toml)
    /// [default: 8x8, when --axles is not given either].
    #[arg(long, value_name = "PRESET|FILE.toml")]
    pub vehicle: Option<String>,
    /// Axle positions in m from the centre of gravity, front positive, front to rear, with
    /// Table 1 parameters on every axle (a runtime model of any N), e.g. `--axles=2.38,-2.38`.
    #[arg(
        long,
        value_name = "M,M,..",
        allow_hyphen_values = true,
        conflicts_with = "vehicle"
    )]
    pub axles: Option<String>,
    /// For presets: run the macro-generated model or the runtime (loop) model of the same
    /// layout, to compare the two.
    #[arg(long, value_parser = crate::error::OneOf::<ModelKind>::new(), default_value = "generated")]
    pub model: ModelKind,
}

impl VehicleArgs {
    /// Loads the vehicle these flags name (the 8x8 if none).
    pub fn load(&self) -> CliResult<Loaded> {
        load(self.vehicle.as_deref(), self.axles.as_deref(), self.model)
    }

    /// The vehicle file these flags read, if they name one (not a preset, not `--axles`): an
    /// input that no output may overwrite.
    pub fn file(&self) -> Option<&Path> {
        let name = self.vehicle.as_deref()?;
        if self.axles.is_some() || Vehicle::preset(name).is_some() {
            return None;
        }
        Some(Path::new(name))
    }

    /// [`VehicleArgs::file`] as the list of a command's inputs, with its flag.
    pub fn inputs(&self) -> Vec<(&'static str, &Path)> {
        self.file().map(|p| ("--vehicle", p)).into_iter().collect()
    }
}
