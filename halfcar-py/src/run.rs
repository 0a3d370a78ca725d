//! `halfcar.simulate` and its `Run`: the CLI's `simulate --format json` computed in memory,
//! every column moved into a numpy array (no copy per sample).

use halfcar_cli::CliError;
use halfcar_cli::commands::flags;
use halfcar_core::response::Beside;
use halfcar_core::road::{Road, RoadSpec};
use halfcar_core::{
    AxleEvents, LinearModel, Method, Metrics, Response, SimOptions, channels, from_kmh,
    with_vehicle,
};
use numpy::PyArray1;
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};

use crate::errors::{self, invalid};
use crate::report::to_python;
use crate::vehicle::PyVehicle;

/// A number through one of the CLI's value parsers (the same range, the same refusal).
pub fn checked(keyword: &str, value: f64, parse: fn(&str) -> Result<f64, String>) -> PyResult<f64> {
    // `{:?}` reads back as the same f64, so the parser sees exactly `value`.
    let text = format!("{value:?}");
    parse(&text).map_err(|m| invalid(keyword, &text, &m))
}

/// A road spec through core's parser (the CLI's `--road`).
pub fn road_spec(text: &str) -> PyResult<RoadSpec> {
    flags::road(text).map_err(|m| invalid("road", text, &m))
}

/// A choice among `allowed` (the CLI's value names), refused in its words.
pub fn choice<'a>(keyword: &str, text: &str, allowed: &[&'a str]) -> PyResult<&'a str> {
    allowed.iter().copied().find(|a| *a == text).ok_or_else(|| {
        invalid(
            keyword,
            text,
            &format!("allowed is one of {}", allowed.join(", ")),
        )
    })
}

/// The run's options from the keywords, each checked as the CLI checks its flag.
#[allow(clippy::too_many_arguments)]
pub fn options(
    speed_kmh: f64,
    t_end: f64,
    dt: f64,
    method: &str,
    rtol: f64,
    atol: f64,
    initial: &str,
    contact: &str,
) -> PyResult<SimOptions> {
    let speed = checked("speed_kmh", speed_kmh, flags::speed_kmh)?;
    let method = match choice("method", method, &["rk4", "dopri5", "exact"])? {
        "rk4" => Method::Rk4,
        "dopri5" => Method::Dopri5,
        _ => Method::Exact,
    };
    let initial = match choice("initial", initial, &["equilibrium", "zero"])? {
        "zero" => halfcar_core::integrate::Initial::Zero,
        _ => halfcar_core::integrate::Initial::Equilibrium,
    };
    let contact = match choice("contact", contact, &["unilateral", "linear"])? {
        "linear" => halfcar_core::Contact::Linear,
        _ => halfcar_core::Contact::Unilateral,
    };
    Ok(SimOptions {
        speed: from_kmh(speed),
        t_end: checked("t_end", t_end, flags::seconds)?,
        dt: checked("dt", dt, flags::seconds)?,
        method,
        rtol: checked("rtol", rtol, flags::tolerance)?,
        atol: checked("atol", atol, flags::tolerance)?,
        initial,
        contact,
    })
}

/// What a run keeps: the CLI's JSON document without its samples, and the columns.
pub struct Recorded {
    /// `simulate --format json`'s document, `samples` empty, `warnings` in.
    pub doc: serde_json::Value,
    /// Name and values of every column, in column order.
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Runs `model` as `simulate --format json` does: the same checks, the same warnings, metrics
/// and every sample.
pub fn record<M: LinearModel>(
    model: &M,
    label: &str,
    speed_kmh: f64,
    road: &dyn Road,
    opts: &SimOptions,
) -> Result<Recorded, CliError> {
    opts.validate(model)?;
    if opts.method == Method::Exact && !road.is_piecewise_linear() {
        return Err(halfcar_core::SimError::NotPiecewiseLinear { road: road.name() }.into());
    }
    halfcar_cli::commands::check_kept(
        opts.steps() as u64 + 1,
        channels(model.axles()).len(),
        "simulate",
        "raise dt or lower t_end",
    )?;
    let warnings = halfcar_core::integrate::warnings(model, road, opts);
    let mut metrics = Metrics::default();
    let mut events = AxleEvents::new(model, opts.dt);
    events.contact = opts.contact;
    let mut response = Response::new(model.axles());
    halfcar_core::simulate(
        model,
        road,
        opts,
        &mut (Beside(&mut metrics, &mut events), &mut response),
    )?;
    metrics.check_finite()?;
    use halfcar_cli::commands::simulate as cli;
    let mut doc = cli::json(model, label, speed_kmh, opts, road, &metrics, None);
    let after = cli::tension_warnings(&events);
    cli::finish_json(&mut doc, model, opts, &events, warnings, after);
    Ok(Recorded {
        doc,
        columns: response.into_columns(),
    })
}

/// Simulates `vehicle` crossing `road` at a constant speed, from static equilibrium: the CLI's
/// `halfcar simulate`, kept in memory. `contact`: `"unilateral"` (a tyre pushes but never
/// pulls: a wheel may leave the ground) or `"linear"` (the textbook tyre spring).
#[pyfunction]
#[pyo3(signature = (vehicle=None, road="step", speed_kmh=40.0, t_end=10.0, dt=1e-3, method="rk4", *, contact="unilateral", rtol=1e-9, atol=1e-12, initial="equilibrium"))]
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    road: &str,
    speed_kmh: f64,
    t_end: f64,
    dt: f64,
    method: &str,
    contact: &str,
    rtol: f64,
    atol: f64,
    initial: &str,
) -> PyResult<Run> {
    let vehicle = PyVehicle::from_opt(vehicle)?;
    let spec = road_spec(road)?;
    let opts = options(speed_kmh, t_end, dt, method, rtol, atol, initial, contact)?;
    let recorded = py.detach(|| {
        errors::cli(|| {
            let road = spec.build(opts.speed)?;
            with_vehicle!(&vehicle.inner, m => record(m, &vehicle.label, speed_kmh, road.as_ref(), &opts))
        })
    })?;
    Ok(Run::from_recorded(py, recorded))
}

/// One run: every output sample as a float64 numpy array per column (`run["bounce"]`,
/// `run["t"]`), the metrics, the warnings, and the CLI's JSON (`to_dict()`).
///
/// Columns (SI units): t (s), bounce (m, up +), pitch (rad, nose up +), zw1..zwN (m), defl1..N
/// (m, extension +), ftyre1..N (N, tyre force change, more load +), zr1..N (m, road under each
/// wheel), bounce_accel (m/s²), pitch_accel (rad/s²).
#[pyclass(module = "halfcar", name = "Run", frozen)]
pub struct Run {
    /// The document without samples (its text is what pickles).
    doc: serde_json::Value,
    names: Vec<String>,
    arrays: Vec<Py<PyArray1<f64>>>,
}

impl Run {
    fn from_recorded(py: Python<'_>, recorded: Recorded) -> Run {
        let mut names = Vec::with_capacity(recorded.columns.len());
        let mut arrays = Vec::with_capacity(recorded.columns.len());
        for (name, column) in recorded.columns {
            names.push(name);
            // Moves the Vec's buffer into numpy: no copy.
            arrays.push(PyArray1::from_vec(py, column).unbind());
        }
        Run {
            doc: recorded.doc,
            names,
            arrays,
        }
    }
}

#[pymethods]
impl Run {
    /// The column `name` (one of `columns`) as a float64 numpy array (the run's own, not a copy).
    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        match self.names.iter().position(|n| n == name) {
            Some(j) => Ok(self.arrays[j].bind(py).clone()),
            None => Err(PyKeyError::new_err(format!(
                "column `{name}`: allowed is one of {}",
                self.names.join(", ")
            ))),
        }
    }

    fn __contains__(&self, name: &str) -> bool {
        self.names.iter().any(|n| n == name)
    }

    /// Number of samples.
    fn __len__(&self, py: Python<'_>) -> usize {
        self.arrays
            .first()
            .map_or(0, |a| a.bind(py).len().unwrap_or(0))
    }

    /// Column names, in order (the CLI's CSV header).
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.names.clone()
    }

    /// The summary per channel: `{"bounce": {"max", "t_max", "min", "t_min", "rms", "last",
    /// "unit", "name"}, ...}` (peaks refined between samples; times in s).
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        // Built when asked: a run that is only read for its arrays pays nothing for it.
        let metrics = PyDict::new(py);
        for m in self.doc["metrics"].as_array().into_iter().flatten() {
            metrics.set_item(m["name"].as_str().unwrap_or_default(), to_python(py, m)?)?;
        }
        Ok(metrics)
    }

    /// What the run allows but warns about (e.g. an RK4 step near its stability limit).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.doc["warnings"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|w| w.as_str().map(String::from))
            .collect()
    }

    /// The CLI's `halfcar simulate --format json` document of this run (samples as lists).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = py
            .import("json")?
            .call_method1("loads", (self.doc.to_string(),))?;
        let samples = PyDict::new(py);
        for (name, array) in self.names.iter().zip(&self.arrays) {
            samples.set_item(name, array.bind(py).call_method0("tolist")?)?;
        }
        doc.set_item("samples", samples)?;
        Ok(doc)
    }

    /// The samples as a pandas DataFrame indexed by `t` (pandas is an optional dependency).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "Run.to_pandas needs pandas (pip install pandas): {e}"
            ))
        })?;
        let data = PyDict::new(py);
        for (name, array) in self.names.iter().zip(&self.arrays) {
            data.set_item(name, array.bind(py))?;
        }
        let frame = pandas.call_method1("DataFrame", (data,))?;
        frame.call_method1("set_index", ("t",))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let doc = &self.doc;
        format!(
            "Run(vehicle={}, speed_kmh={}, road={}, method={}, dt={}, t_end={}, samples={}, warnings={})",
            doc["vehicle"],
            doc["speed_kmh"],
            doc["road"],
            doc["method"],
            doc["dt"],
            doc["t_end"],
            self.__len__(py),
            doc["warnings"].as_array().map_or(0, Vec::len)
        )
    }

    /// Rebuilds a run from `__reduce__`'s data.
    #[classmethod]
    fn _restore(
        _cls: &Bound<'_, PyType>,
        doc: String,
        names: Vec<String>,
        arrays: Vec<Py<PyArray1<f64>>>,
    ) -> PyResult<Run> {
        let doc = serde_json::from_str(&doc)
            .map_err(|e| PyValueError::new_err(format!("run document: {e}")))?;
        Ok(Run { doc, names, arrays })
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (String, Vec<String>, Bound<'py, PyList>))> {
        let py = slf.py();
        let run = slf.get();
        let restore = slf.get_type().getattr("_restore")?;
        let arrays = PyList::new(py, run.arrays.iter().map(|a| a.bind(py)))?;
        Ok((restore, (run.doc.to_string(), run.names.clone(), arrays)))
    }
}
