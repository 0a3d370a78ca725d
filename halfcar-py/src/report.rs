//! The CLI's report commands (`modes`, `frf`, `ride`, `ride-limit`, `shock-limit`,
//! `speed-table`, `optimise`, `fmu`) from Python: the keywords become the command's flags, the
//! command runs inside this process (`halfcar_cli::run_captured`, with the GIL released) and its
//! `--format json` report becomes a `Report`, whose `to_dict()` is that JSON and whose lists of
//! numbers are numpy arrays.

use halfcar_cli::CliError;
use pyo3::exceptions::{PyAttributeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};

use crate::errors;
use crate::vehicle::PyVehicle;

/// The text of a keyword's value as the flag takes it: numbers exactly (`repr` of a float reads
/// back as the same f64), lists comma-separated, `True` the bare flag.
enum FlagValue {
    Bare,
    Text(String),
}

fn flag_value(keyword: &str, value: &Bound<'_, PyAny>) -> PyResult<Option<FlagValue>> {
    if value.is_none() {
        return Ok(None);
    }
    if let Ok(b) = value.cast::<pyo3::types::PyBool>() {
        return Ok(b.is_true().then_some(FlagValue::Bare));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(Some(FlagValue::Text(s)));
    }
    let one = |v: &Bound<'_, PyAny>| -> PyResult<String> {
        if let Ok(i) = v.extract::<i64>()
            && !v.is_instance_of::<pyo3::types::PyFloat>()
        {
            return Ok(i.to_string());
        }
        if let Ok(x) = v.extract::<f64>() {
            return Ok(format!("{x:?}"));
        }
        if let Ok(s) = v.extract::<String>() {
            return Ok(s);
        }
        Err(PyTypeError::new_err(format!(
            "{keyword}: allowed is a number, a string, a list of them, True/False or None"
        )))
    };
    if let Ok(list) = value.cast::<PyList>() {
        let items: Vec<String> = list.iter().map(|v| one(&v)).collect::<PyResult<_>>()?;
        return Ok(Some(FlagValue::Text(items.join(","))));
    }
    if let Ok(tuple) = value.cast::<pyo3::types::PyTuple>() {
        let items: Vec<String> = tuple.iter().map(|v| one(&v)).collect::<PyResult<_>>()?;
        return Ok(Some(FlagValue::Text(items.join(","))));
    }
    one(value).map(|t| Some(FlagValue::Text(t)))
}

/// The arguments of the vehicle: `--vehicle 8x8 --model M` for an unchanged preset, else a
/// vehicle file written into `dir` (every number exact, see `Vehicle.to_toml`).
fn vehicle_args(v: &PyVehicle, dir: &std::path::Path) -> Result<Vec<String>, CliError> {
    let model = match v.inner {
        halfcar_core::Vehicle::Runtime(_) => "runtime",
        _ => "generated",
    };
    if let Some(layout) = v.preset {
        return Ok(vec![
            "--vehicle".into(),
            layout.name().into(),
            "--model".into(),
            model.into(),
        ]);
    }
    let path = dir.join("vehicle.toml");
    std::fs::write(&path, v.toml())
        .map_err(|e| CliError::io(format!("cannot write {}", path.display()), e))?;
    Ok(vec![
        "--vehicle".into(),
        path.to_string_lossy().into_owned(),
    ])
}

/// Runs `halfcar <command> <vehicle> <flags>` in this process and returns its stdout.
pub fn run_cli(
    py: Python<'_>,
    command: &str,
    vehicle: &PyVehicle,
    allowed: &[&str],
    kwargs: Option<&Bound<'_, PyDict>>,
    json: bool,
) -> PyResult<String> {
    let mut flags: Vec<String> = Vec::new();
    if let Some(kwargs) = kwargs {
        for (k, v) in kwargs.iter() {
            let keyword: String = k.extract()?;
            if !allowed.contains(&keyword.as_str()) {
                return Err(PyTypeError::new_err(format!(
                    "{}() got an unexpected keyword argument '{keyword}' (allowed: {})",
                    command.replace('-', "_"),
                    allowed.join(", ")
                )));
            }
            let flag = format!("--{}", errors::flag_of(&keyword));
            match flag_value(&keyword, &v)? {
                None => {}
                Some(FlagValue::Bare) => flags.push(flag),
                // `--flag=value`: a value that starts with `-` stays a value.
                Some(FlagValue::Text(t)) => flags.push(format!("{flag}={t}")),
            }
        }
    }
    let vehicle = vehicle.clone();
    let command = command.to_string();
    py.detach(move || {
        errors::cli(|| {
            let dir = tempfile::tempdir()
                .map_err(|e| CliError::io("cannot make a temporary folder", e))?;
            let mut args = vec!["halfcar".to_string(), command];
            args.extend(vehicle_args(&vehicle, dir.path())?);
            args.extend(flags);
            if json {
                args.extend(["--format".to_string(), "json".to_string()]);
            }
            let run = halfcar_cli::run_captured(args);
            let stderr = String::from_utf8_lossy(&run.stderr).into_owned();
            match run.code {
                0 => String::from_utf8(run.stdout)
                    .map_err(|e| CliError::Failed(format!("the report is not UTF-8: {e}"))),
                code => {
                    let line = stderr
                        .lines()
                        .rev()
                        .find(|l| l.starts_with("halfcar: "))
                        .unwrap_or(stderr.trim())
                        .to_string();
                    Err(match code {
                        2 => CliError::Input(line),
                        130 => CliError::Interrupted,
                        _ => CliError::Failed(line),
                    })
                }
            }
        })
    })
}

/// A derived array: the values at `field` of every item of the list `list`.
struct Derived {
    name: &'static str,
    list: &'static str,
    field: &'static str,
}

/// The arrays a report of each kind offers beside its JSON keys (NaN where an item's field is
/// `null`: a shock-limited speed not reached).
fn derived(kind: &str) -> &'static [Derived] {
    match kind {
        "modes" => &[
            Derived {
                name: "natural_frequencies_hz",
                list: "undamped",
                field: "frequency_hz",
            },
            Derived {
                name: "damped_natural_frequencies_hz",
                list: "damped",
                field: "natural_frequency_hz",
            },
            Derived {
                name: "damped_frequencies_hz",
                list: "damped",
                field: "damped_frequency_hz",
            },
            Derived {
                name: "damping_ratios",
                list: "damped",
                field: "damping_ratio",
            },
        ],
        "shock-limit" => &[
            Derived {
                name: "heights_m",
                list: "limits",
                field: "height_m",
            },
            Derived {
                name: "limit_speeds_kmh",
                list: "limits",
                field: "speed_kmh",
            },
        ],
        _ => &[],
    }
}

/// The report of one of the CLI's commands: `to_dict()` is its `--format json` output; every
/// key is an attribute (lists of numbers as float64 numpy arrays, nested the same way).
#[pyclass(module = "halfcar", name = "Report", frozen)]
pub struct Report {
    kind: String,
    text: String,
    value: serde_json::Value,
}

impl Report {
    /// A report of `kind` from the command's JSON `text`.
    pub fn new(kind: &str, text: String) -> PyResult<Report> {
        let value = serde_json::from_str(&text)
            .map_err(|e| PyValueError::new_err(format!("{kind} report: not JSON: {e}")))?;
        Ok(Report {
            kind: kind.to_string(),
            text,
            value,
        })
    }
}

/// `value` as Python objects, every list of numbers a float64 numpy array.
pub fn to_python<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value as V;
    Ok(match value {
        V::Null => py.None().into_bound(py),
        V::Bool(b) => pyo3::types::PyBool::new(py, *b).to_owned().into_any(),
        V::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            (_, Some(x)) => x.into_pyobject(py)?.into_any(),
            _ => py.None().into_bound(py),
        },
        V::String(s) => s.into_pyobject(py)?.into_any(),
        V::Array(items) if !items.is_empty() && items.iter().all(V::is_number) => {
            let xs: Vec<f64> = items.iter().filter_map(V::as_f64).collect();
            numpy::PyArray1::from_vec(py, xs).into_any()
        }
        V::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_python(py, item)?)?;
            }
            list.into_any()
        }
        V::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, to_python(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

#[pymethods]
impl Report {
    /// The command that made the report: `modes`, `frf`, `ride`, `ride-limit`, `shock-limit`,
    /// `speed-table` or `optimise`.
    #[getter]
    fn kind(&self) -> &str {
        &self.kind
    }

    /// The CLI's JSON report (`halfcar <kind> --format json`), as plain Python data.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.call_method1("loads", (&self.text,))
    }

    /// The report's JSON text, exactly as the CLI prints it.
    fn to_json(&self) -> &str {
        &self.text
    }

    /// The report's keys (and the derived arrays), for `dir()` and tab completion.
    fn keys(&self) -> Vec<String> {
        let mut keys: Vec<String> = self
            .value
            .as_object()
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default();
        keys.extend(derived(&self.kind).iter().map(|d| d.name.to_string()));
        keys
    }

    fn __dir__(&self) -> Vec<String> {
        let mut keys = self.keys();
        keys.extend(["kind", "to_dict", "to_json", "keys"].map(String::from));
        keys
    }

    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        self.__getattr__(py, key)
            .map_err(|_| pyo3::exceptions::PyKeyError::new_err(key.to_string()))
    }

    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        if let Some(d) = derived(&self.kind).iter().find(|d| d.name == name) {
            let xs: Vec<f64> = self.value[d.list]
                .as_array()
                .map(|items| {
                    items
                        .iter()
                        .map(|i| i[d.field].as_f64().unwrap_or(f64::NAN))
                        .collect()
                })
                .unwrap_or_default();
            return Ok(numpy::PyArray1::from_vec(py, xs).into_any());
        }
        if self.kind == "modes" && name == "shapes" {
            // One row per undamped mode: [bounce (m), pitch (rad), wheels (m)...].
            let rows: Vec<Vec<f64>> = self.value["undamped"]
                .as_array()
                .map(|modes| {
                    modes
                        .iter()
                        .map(|m| {
                            let s = &m["shape"];
                            let mut row = vec![
                                s["bounce"].as_f64().unwrap_or(f64::NAN),
                                s["pitch"].as_f64().unwrap_or(f64::NAN),
                            ];
                            if let Some(w) = s["wheels"].as_array() {
                                row.extend(w.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)));
                            }
                            row
                        })
                        .collect()
                })
                .unwrap_or_default();
            return numpy::PyArray2::from_vec2(py, &rows)
                .map(|a| a.into_any())
                .map_err(|e| PyValueError::new_err(e.to_string()));
        }
        match self.value.get(name) {
            Some(v) => to_python(py, v),
            None => Err(PyAttributeError::new_err(format!(
                "{} report has no `{name}`: allowed is one of {}",
                self.kind,
                self.keys().join(", ")
            ))),
        }
    }

    fn __repr__(&self) -> String {
        let vehicle = self.value["vehicle"]
            .as_str()
            .map(|v| format!("vehicle={v:?}, "))
            .unwrap_or_default();
        format!(
            "Report(kind={:?}, {vehicle}keys={:?})",
            self.kind,
            self.keys()
        )
    }

    /// Rebuilds a report from `__reduce__`'s data.
    #[classmethod]
    fn _restore(_cls: &Bound<'_, PyType>, kind: &str, text: String) -> PyResult<Report> {
        Report::new(kind, text)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let r = slf.get();
        Ok((
            slf.get_type().getattr("_restore")?,
            (r.kind.clone(), r.text.clone()),
        ))
    }
}

/// A report command: `halfcar <command> ... --format json` as a `Report`.
fn report(
    py: Python<'_>,
    command: &str,
    vehicle: Option<&Bound<'_, PyAny>>,
    allowed: &[&str],
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let vehicle = PyVehicle::from_opt(vehicle)?;
    let text = run_cli(py, command, &vehicle, allowed, kwargs, true)?;
    Report::new(command, text)
}

/// Modal analysis (the CLI's `halfcar modes`): undamped modes (`natural_frequencies_hz`,
/// ascending; `shapes`, one row [bounce m, pitch rad, wheels m...] per mode), damped modes
/// (`damped_natural_frequencies_hz`, `damped_frequencies_hz`, `damping_ratios`), real
/// eigenvalues (1/s), notes.
#[pyfunction]
#[pyo3(signature = (vehicle=None))]
pub fn modes(py: Python<'_>, vehicle: Option<&Bound<'_, PyAny>>) -> PyResult<Report> {
    report(py, "modes", vehicle, &[], None)
}

/// Frequency response from the road to the hull, suspensions and tyres (the CLI's `halfcar
/// frf`): `f_hz` (Hz), `channels` (each `magnitude` per m of road and `phase_deg`).
/// Keywords (the CLI's defaults when None): speed_kmh (40), f_min (Hz, 0.1), f_max (Hz, 50),
/// points (400).
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn frf(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    report(
        py,
        "frf",
        vehicle,
        &["speed_kmh", "f_min", "f_max", "points"],
        kwargs,
    )
}

/// Ride quality over a road (the CLI's `halfcar ride`): ISO 2631-1 weighted accelerations,
/// absorbed power, road holding, and on a random road the frequency-domain prediction.
/// Keywords (the CLI's defaults when None): road ("iso8608:C"), speed_kmh (60), length (m),
/// seed, seat (m ahead of the CG, 0), dt (s, 1e-3), method ("rk4"), initial ("equilibrium").
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn ride(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    report(
        py,
        "ride",
        vehicle,
        &[
            "road",
            "speed_kmh",
            "length",
            "seed",
            "seat",
            "dt",
            "method",
            "initial",
        ],
        kwargs,
    )
}

/// The speed at which the absorbed power reaches a limit, per terrain roughness (the CLI's
/// `halfcar ride-limit`, NRMM's 6 W ride limit). Keywords (the CLI's defaults when None):
/// roughness (m RMS, a list; the CLI's --roughness is in cm), measure ("detrended" or "band"),
/// baseline (m), seat (m), limit (W, 6), w (2), nmin, nmax (cycle/m), vmin_kmh (1), vmax_kmh
/// (150), step_kmh (1).
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn ride_limit(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let kwargs = roughness_in_cm(kwargs)?;
    report(
        py,
        "ride-limit",
        vehicle,
        &[
            "roughness",
            "measure",
            "baseline",
            "seat",
            "limit",
            "w",
            "nmin",
            "nmax",
            "vmin_kmh",
            "vmax_kmh",
            "step_kmh",
        ],
        kwargs.as_ref(),
    )
}

/// The shock-limited speed per obstacle height (the CLI's `halfcar shock-limit`, NRMM's 2.5 g
/// at the seat, low-passed at 30 Hz, over half-rounds). Keywords (the CLI's defaults when None):
/// heights (m, a list; the 2..30 in set), seat (m ahead of the CG, 0), limit_g (2.5),
/// cutoff_hz (30), vmin_kmh (5), vmax_kmh (100), step_kmh (5), method ("rk4"), dt (s, 1e-3),
/// rtol (1e-9), atol (1e-12), contact ("unilateral"). Beside the JSON: `heights_m` and
/// `limit_speeds_kmh` (NaN where the limit is not reached).
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn shock_limit(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    report(py, "shock-limit", vehicle, SHOCK_KEYWORDS, kwargs)
}

/// The keywords of `shock-limit`'s search (the CLI's `ShockArgs`), `speed-table`'s too.
const SHOCK_KEYWORDS: &[&str] = &[
    "heights",
    "seat",
    "limit_g",
    "cutoff_hz",
    "vmin_kmh",
    "vmax_kmh",
    "step_kmh",
    "method",
    "dt",
    "rtol",
    "atol",
    "contact",
];

/// The speed table of a vehicle (the CLI's `halfcar speed-table`, NRMM's VEHDYN curves): the
/// ride-limited speed per roughness (`ride`, as `ride_limit` reports it) and the shock-limited
/// speed per obstacle height (`shock`, as `shock_limit` reports it), with one seat and speed
/// range. Keywords: roughness (m RMS, a list; the CLI's --roughness is in cm), limit_w (W, 6),
/// and those of `shock_limit`.
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn speed_table(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let kwargs = roughness_in_cm(kwargs)?;
    let allowed = [&["roughness", "limit_w"][..], SHOCK_KEYWORDS].concat();
    report(py, "speed-table", vehicle, &allowed, kwargs.as_ref())
}

/// The keywords with `roughness` (m, a number or a list) as the CLI's `--roughness` takes it, in
/// cm. The value goes as text, rounded to 15 significant digits, so that 0.03 m is `3` cm and
/// not `3.0000000000000004`.
fn roughness_in_cm<'py>(
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    let Some(kwargs) = kwargs else {
        return Ok(None);
    };
    let kwargs = kwargs.copy()?;
    let Some(value) = kwargs.get_item("roughness")? else {
        return Ok(Some(kwargs));
    };
    if value.is_none() {
        return Ok(Some(kwargs));
    }
    let cm = |v: &Bound<'_, PyAny>| -> PyResult<String> {
        let m: f64 = v.extract().map_err(|_| {
            PyTypeError::new_err("roughness: allowed is a number or a list of numbers (m RMS)")
        })?;
        Ok(format!(
            "{:?}",
            halfcar_core::error::Num::sig(100.0 * m, 15).0
        ))
    };
    let items: Vec<String> = if let Ok(list) = value.cast::<PyList>() {
        list.iter().map(|v| cm(&v)).collect::<PyResult<_>>()?
    } else if let Ok(tuple) = value.cast::<pyo3::types::PyTuple>() {
        tuple.iter().map(|v| cm(&v)).collect::<PyResult<_>>()?
    } else {
        vec![cm(&value)?]
    };
    kwargs.set_item("roughness", items.join(","))?;
    Ok(Some(kwargs))
}

/// Damping optimisation (the CLI's `halfcar optimise`): on a step or a random road, with
/// limits, groups and Pareto fronts. Keywords as the CLI's flags (its defaults when None):
/// speed_kmh, speeds_kmh (a list), road, objective, over, seat, c_min, c_max (N·s/m), groups (a
/// list), symmetric, max_travel (m), max_tyre_force (N), max_accel (m/s²), max_travel_rms (m),
/// max_tyre_load_rms (N), max_tyre_load_ratio, front, points, starts, seed, max_iterations,
/// t_end (s), dt (s).
#[pyfunction]
#[pyo3(signature = (vehicle=None, **kwargs))]
pub fn optimise(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    report(
        py,
        "optimise",
        vehicle,
        &[
            "speed_kmh",
            "speeds_kmh",
            "road",
            "objective",
            "over",
            "seat",
            "c_min",
            "c_max",
            "groups",
            "symmetric",
            "max_travel",
            "max_tyre_force",
            "max_accel",
            "max_travel_rms",
            "max_tyre_load_rms",
            "max_tyre_load_ratio",
            "front",
            "points",
            "starts",
            "seed",
            "max_iterations",
            "t_end",
            "dt",
        ],
        kwargs,
    )
}

/// Writes the vehicle as an FMI 2.0 FMU to `path` (the CLI's `halfcar fmu -o PATH`) and
/// returns the path. The FMI library is read from `$HALFCAR_FMI_LIB` (`cargo build --release
/// -p halfcar-fmi-runtime` makes target/release/libhalfcar_fmi_runtime.so). Keyword: dt (s,
/// the largest Co-Simulation substep, 1e-3).
#[pyfunction]
#[pyo3(signature = (vehicle, path, *, dt=None))]
pub fn fmu(
    py: Python<'_>,
    vehicle: &Bound<'_, PyAny>,
    path: std::path::PathBuf,
    dt: Option<f64>,
) -> PyResult<std::path::PathBuf> {
    let vehicle = PyVehicle::from_arg(vehicle)?;
    let kwargs = PyDict::new(py);
    kwargs.set_item("path", path.to_string_lossy())?;
    kwargs.set_item("dt", dt)?;
    run_cli(py, "fmu", &vehicle, &["path", "dt"], Some(&kwargs), false)?;
    Ok(path)
}

/// Runs the command line `args` (without the program name) inside this process, as the
/// `halfcar` binary would: `(exit code, stdout, stderr)`. For tests and for what the module
/// does not wrap (e.g. `paper`).
#[pyfunction]
pub fn cli(py: Python<'_>, args: Vec<String>) -> PyResult<(i32, String, String)> {
    py.detach(move || {
        errors::guarded(|| {
            let run = halfcar_cli::run_captured(std::iter::once("halfcar".to_string()).chain(args));
            Ok((
                run.code,
                String::from_utf8_lossy(&run.stdout).into_owned(),
                String::from_utf8_lossy(&run.stderr).into_owned(),
            ))
        })
    })
}
