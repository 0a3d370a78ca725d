//! `halfcar.Vehicle`: a Table 1 preset, a TOML vehicle file, or axles and parameters given
//! one by one; immutable, picklable, and handed to the CLI's commands as a vehicle file.

use std::path::Path;

use halfcar_core::{
    Model, PaperLayout, Params, RuntimeModel, Vehicle as CoreVehicle, with_vehicle,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyType};

use crate::errors;

/// Which implementation a preset runs: the generated (unrolled) model or the runtime (loop)
/// model of the same layout (the CLI's `--model`).
fn model_kind(v: &CoreVehicle) -> &'static str {
    match v {
        CoreVehicle::Runtime(_) => "runtime",
        _ => "generated",
    }
}

/// A vehicle: the axles (m from the hull's centre of gravity, front positive, front to rear)
/// and the parameters of the N-axle half-car, in SI units.
///
/// `Vehicle()` is the 8x8 of Table 1 (the CLI's default vehicle); `Vehicle(axles=[...], ...)`
/// takes every parameter not given from Table 1, as the CLI's `--axles` does.
#[pyclass(module = "halfcar", name = "Vehicle", frozen, eq)]
#[derive(Clone, Debug, PartialEq)]
pub struct PyVehicle {
    /// For reports: the preset's name, the file's `name`, or the given one.
    pub label: String,
    /// The model.
    pub inner: CoreVehicle,
    /// The Table 1 layout this still is, unchanged (so the CLI gets `--vehicle 8x8`).
    pub preset: Option<PaperLayout>,
}

/// A per-axle value: one number for every axle or a list of one per axle.
fn per_axle(
    name: &str,
    value: Option<&Bound<'_, PyAny>>,
    n: usize,
    default: &[f64],
) -> PyResult<Vec<f64>> {
    let Some(value) = value else {
        return Ok(default.to_vec());
    };
    if let Ok(x) = value.extract::<f64>() {
        return Ok(vec![x; n]);
    }
    let list: Vec<f64> = value.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{name}: allowed is a number, or a list of one number per axle"
        ))
    })?;
    if list.len() != n {
        return Err(PyValueError::new_err(format!(
            "{name} has {} values: allowed is one number or one per axle ({n})",
            list.len()
        )));
    }
    Ok(list)
}

/// A number in a vehicle file: `{:?}` is the shortest text that reads back as the same `f64`,
/// and always a TOML float (`28000.0`, `1e-5`).
fn toml_number(v: f64) -> String {
    format!("{v:?}")
}

fn toml_list(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|&v| toml_number(v)).collect();
    format!("[{}]", items.join(", "))
}

/// `[a, b]` when the values differ, `a` when every axle has the same.
fn compact(values: &[f64]) -> String {
    match values {
        [first, rest @ ..] if rest.iter().all(|v| v == first) => format!("{first:?}"),
        _ => toml_list(values),
    }
}

/// The keywords of a vehicle's values besides `axles` and `name`, SI units: the hull's two
/// numbers, then the per-axle ones (a number for every axle or a list of one per axle), the
/// nonlinear elements of `halfcar_core::Nonlinear` last (absent: the linear element).
pub const VALUES: &[&str] = &[
    "mb",
    "iy",
    "kb",
    "cb",
    "kw",
    "mw",
    "cb_rebound",
    "bump_gap",
    "bump_k",
    "rebound_gap",
    "rebound_k",
    "tyre_radius",
];

/// The optional per-axle lists of `Nonlinear`, by keyword.
fn nonlinear_mut<'a>(
    n: &'a mut halfcar_core::Nonlinear,
    key: &str,
) -> Option<&'a mut Option<Vec<f64>>> {
    Some(match key {
        "cb_rebound" => &mut n.cb_rebound,
        "bump_gap" => &mut n.bump_gap,
        "bump_k" => &mut n.bump_k,
        "rebound_gap" => &mut n.rebound_gap,
        "rebound_k" => &mut n.rebound_k,
        "tyre_radius" => &mut n.tyre_radius,
        _ => return None,
    })
}

/// The optional per-axle lists of `Nonlinear`, with their keywords, in [`VALUES`] order.
fn nonlinear_lists(n: &halfcar_core::Nonlinear) -> [(&'static str, &Option<Vec<f64>>); 6] {
    [
        ("cb_rebound", &n.cb_rebound),
        ("bump_gap", &n.bump_gap),
        ("bump_k", &n.bump_k),
        ("rebound_gap", &n.rebound_gap),
        ("rebound_k", &n.rebound_k),
        ("tyre_radius", &n.tyre_radius),
    ]
}

/// `current` with the values given in `values` (keywords of [`VALUES`]; `None` keeps a value)
/// for an `n`-axle vehicle.
fn given(mut current: Params, n: usize, values: Option<&Bound<'_, PyDict>>) -> PyResult<Params> {
    let Some(values) = values else {
        return Ok(current);
    };
    for (k, v) in values.iter() {
        let key: String = k.extract()?;
        if v.is_none() {
            continue;
        }
        let list = |default: &[f64]| per_axle(&key, Some(&v), n, default);
        match key.as_str() {
            "mb" => current.mb = v.extract()?,
            "iy" => current.iy = v.extract()?,
            "kb" => current.kb = list(&current.kb)?,
            "cb" => current.cb = list(&current.cb)?,
            "kw" => current.kw = list(&current.kw)?,
            "mw" => current.mw = list(&current.mw)?,
            other => {
                let values = list(&[])?;
                let Some(slot) = nonlinear_mut(&mut current.nonlinear, other) else {
                    return Err(PyTypeError::new_err(format!(
                        "Vehicle: unexpected keyword argument '{other}' (allowed: axles, name, {})",
                        VALUES.join(", ")
                    )));
                };
                *slot = Some(values);
            }
        }
    }
    Ok(current)
}

/// The parameters of `current` for `n` axles: its own when the count is the same, Table 1's
/// otherwise (a new layout of another count).
fn for_axles(current: Params, n: usize) -> Params {
    if current.axles() == n {
        current
    } else {
        Params::paper(n)
    }
}

impl PyVehicle {
    /// The preset `name` (`4x4`, `6x6`, `8x8`), generated or runtime.
    pub fn from_preset(name: &str, model: &str) -> PyResult<Self> {
        let layout: PaperLayout = name.parse().map_err(|_| {
            PyValueError::new_err(format!(
                "vehicle `{name}`: allowed is 4x4, 6x6 or 8x8 (or Vehicle.from_toml(path))"
            ))
        })?;
        let inner = match model {
            "generated" => layout.vehicle(),
            "runtime" => CoreVehicle::Runtime(layout.runtime()),
            other => {
                return Err(PyValueError::new_err(format!(
                    "model `{other}`: allowed is generated or runtime"
                )));
            }
        };
        Ok(PyVehicle {
            label: layout.name().to_string(),
            inner,
            preset: Some(layout),
        })
    }

    /// A vehicle argument: a `Vehicle` or a preset name (or a `.toml` path).
    pub fn from_arg(arg: &Bound<'_, PyAny>) -> PyResult<Self> {
        if let Ok(v) = arg.cast::<PyVehicle>() {
            return Ok(v.get().clone());
        }
        if let Ok(name) = arg.extract::<String>() {
            if name.parse::<PaperLayout>().is_err()
                && (name.ends_with(".toml") || Path::new(&name).exists())
            {
                return Self::from_file(&name);
            }
            return Self::from_preset(&name, "generated");
        }
        Err(PyTypeError::new_err(
            "vehicle: allowed is a halfcar.Vehicle or a preset name (4x4, 6x6, 8x8)",
        ))
    }

    /// An optional vehicle argument: `None` is the 8x8 of Table 1 (the CLI's default).
    pub fn from_opt(arg: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        match arg {
            Some(a) if !a.is_none() => Self::from_arg(a),
            _ => Self::from_preset("8x8", "generated"),
        }
    }

    fn from_file(path: &str) -> PyResult<Self> {
        let loaded = errors::cli(|| halfcar_cli::vehicle::load_file(Path::new(path)))?;
        errors::cli(|| {
            halfcar_core::integrate::check_model(&loaded.vehicle)
                .map_err(|e| halfcar_cli::CliError::input(format!("--vehicle {path}: {e}")))
        })?;
        Ok(PyVehicle {
            label: loaded.label,
            inner: loaded.vehicle,
            preset: None,
        })
    }

    /// The same kind of model (generated or runtime) with the parameters `params`.
    fn with(&self, positions: Vec<f64>, params: Params, label: String) -> PyResult<Self> {
        let bad = |e: halfcar_core::LayoutError| PyValueError::new_err(e.to_string());
        let same_layout = positions == self.inner.positions();
        let inner = match &self.inner {
            CoreVehicle::Paper4x4(_) if same_layout => {
                CoreVehicle::Paper4x4(halfcar_core::Paper4x4::with_params(&params).map_err(bad)?)
            }
            CoreVehicle::Paper6x6(_) if same_layout => {
                CoreVehicle::Paper6x6(halfcar_core::Paper6x6::with_params(&params).map_err(bad)?)
            }
            CoreVehicle::Paper8x8(_) if same_layout => {
                CoreVehicle::Paper8x8(halfcar_core::Paper8x8::with_params(&params).map_err(bad)?)
            }
            _ => CoreVehicle::Runtime(RuntimeModel::new(positions, params).map_err(bad)?),
        };
        halfcar_core::integrate::check_model(&inner)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let preset = self
            .preset
            .filter(|l| inner == l.vehicle() || inner == CoreVehicle::Runtime(l.runtime()));
        let label = match (preset, self.preset) {
            (_, _) if !label.is_empty() => label,
            (Some(l), _) => l.name().to_string(),
            (None, Some(l)) => format!("{} (modified)", l.name()),
            (None, None) => format!("{}-axle", inner.axles()),
        };
        Ok(PyVehicle {
            label,
            inner,
            preset,
        })
    }

    /// The parameters.
    pub fn params(&self) -> Params {
        with_vehicle!(&self.inner, m => m.params())
    }

    /// The vehicle as a file the CLI reads (`--vehicle FILE.toml`), every number exact.
    pub fn toml(&self) -> String {
        let p = self.params();
        let name = serde_json::to_string(&self.label).unwrap_or_else(|_| "\"vehicle\"".into());
        let mut nonlinear = String::new();
        for (key, values) in nonlinear_lists(&p.nonlinear) {
            if let Some(v) = values {
                nonlinear.push_str(&format!("{key} = {}\n", toml_list(v)));
            }
        }
        format!(
            "name = {name}\naxles = {}\nmb = {}\niy = {}\nkb = {}\ncb = {}\nkw = {}\nmw = {}\n{nonlinear}",
            toml_list(self.inner.positions()),
            toml_number(p.mb),
            toml_number(p.iy),
            toml_list(&p.kb),
            toml_list(&p.cb),
            toml_list(&p.kw),
            toml_list(&p.mw),
        )
    }

    /// The plain data of the vehicle, for pickling.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = self.params();
        let d = PyDict::new(py);
        d.set_item("name", &self.label)?;
        d.set_item("model", model_kind(&self.inner))?;
        d.set_item("preset", self.preset.map(|l| l.name()))?;
        d.set_item("axles", self.inner.positions().to_vec())?;
        d.set_item("mb", p.mb)?;
        d.set_item("iy", p.iy)?;
        d.set_item("kb", p.kb)?;
        d.set_item("cb", p.cb)?;
        d.set_item("kw", p.kw)?;
        d.set_item("mw", p.mw)?;
        for (key, values) in nonlinear_lists(&p.nonlinear) {
            d.set_item(key, values.clone())?;
        }
        Ok(d)
    }
}

#[pymethods]
impl PyVehicle {
    /// A vehicle from its axles and parameters (SI units); every parameter not given is Table
    /// 1's. Per-axle values (`kb`, `cb`, `kw`, `mw`) are one number for every axle or a list of
    /// one per axle, front to rear. Without `axles`: the 8x8 of Table 1 with the given values.
    ///
    /// Args:
    ///     axles: positions in m from the centre of gravity, front positive, front to rear.
    ///     mb: hull mass, kg.  iy: hull pitch inertia, kg·m².
    ///     kb: suspension stiffness, N/m.  cb: suspension damping, N·s/m.
    ///     kw: tyre stiffness, N/m.  mw: wheel (unsprung) mass, kg.
    ///     cb_rebound: rebound damping, N·s/m (`cb` then acts in compression only).
    ///     bump_gap, rebound_gap: travel from static before a stop touches, m.
    ///     bump_k, rebound_k: stop stiffness, N/m.  tyre_radius: rolling-disc tyre, m.
    ///     name: the label reports give the vehicle.
    ///
    /// Raises:
    ///     ValueError: a value out of its range (the message names the field and the range).
    #[new]
    #[pyo3(signature = (axles=None, *, name=None, **values))]
    fn py_new(
        axles: Option<Vec<f64>>,
        name: Option<String>,
        values: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let base = match &axles {
            // Any layout given is a runtime model, as `--axles` gives.
            Some(_) => PyVehicle {
                label: String::new(),
                inner: CoreVehicle::Runtime(PaperLayout::EightByEight.runtime()),
                preset: None,
            },
            None => PyVehicle::from_preset("8x8", "generated")?,
        };
        let positions = axles.unwrap_or_else(|| base.inner.positions().to_vec());
        let n = positions.len();
        let params = given(for_axles(base.params(), n), n, values)?;
        base.with(positions, params, name.unwrap_or_default())
    }

    /// The Table 1 preset `name`: `"4x4"`, `"6x6"` or `"8x8"`; `model="runtime"` gives the loop
    /// model of the same layout instead of the generated one (the CLI's `--model`).
    #[classmethod]
    #[pyo3(signature = (name, model="generated"))]
    fn preset(_cls: &Bound<'_, PyType>, name: &str, model: &str) -> PyResult<Self> {
        PyVehicle::from_preset(name, model)
    }

    /// A TOML vehicle file (see `vehicles/8x8.toml`); errors name the file, line and field.
    #[classmethod]
    fn from_toml(_cls: &Bound<'_, PyType>, path: std::path::PathBuf) -> PyResult<Self> {
        PyVehicle::from_file(&path.to_string_lossy())
    }

    /// A copy with some values changed (same keywords as the constructor); a preset stays a
    /// generated model when its axles are kept.
    #[pyo3(signature = (*, axles=None, name=None, **values))]
    fn replace(
        &self,
        axles: Option<Vec<f64>>,
        name: Option<String>,
        values: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let positions = axles.unwrap_or_else(|| self.inner.positions().to_vec());
        let n = positions.len();
        let params = given(for_axles(self.params(), n), n, values)?;
        let label = match (&name, self.preset) {
            (Some(n), _) => n.clone(),
            (None, Some(_)) => String::new(),
            (None, None) => self.label.clone(),
        };
        self.with(positions, params, label)
    }

    /// The label reports give the vehicle.
    #[getter]
    fn name(&self) -> &str {
        &self.label
    }

    /// `"generated"` (unrolled equations, presets only) or `"runtime"` (loops, any layout).
    #[getter]
    fn model(&self) -> &'static str {
        model_kind(&self.inner)
    }

    /// Axle positions, m from the centre of gravity, front positive, front to rear.
    #[getter]
    fn axles(&self) -> Vec<f64> {
        self.inner.positions().to_vec()
    }

    /// Number of axles.
    #[getter]
    fn n_axles(&self) -> usize {
        self.inner.axles()
    }

    /// Hull (sprung) mass, kg.
    #[getter]
    fn mb(&self) -> f64 {
        self.params().mb
    }

    /// Hull pitch inertia about the centre of gravity, kg·m².
    #[getter]
    fn iy(&self) -> f64 {
        self.params().iy
    }

    /// Suspension stiffness per axle, N/m.
    #[getter]
    fn kb(&self) -> Vec<f64> {
        self.params().kb
    }

    /// Suspension damping per axle, N·s/m.
    #[getter]
    fn cb(&self) -> Vec<f64> {
        self.params().cb
    }

    /// Tyre stiffness per axle, N/m.
    #[getter]
    fn kw(&self) -> Vec<f64> {
        self.params().kw
    }

    /// Wheel (unsprung) mass per axle, kg.
    #[getter]
    fn mw(&self) -> Vec<f64> {
        self.params().mw
    }

    /// Rebound damping per axle, N·s/m (None: `cb` in both directions).
    #[getter]
    fn cb_rebound(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.cb_rebound
    }

    /// Compression from static before the bump stop touches, m per axle (None: no stop).
    #[getter]
    fn bump_gap(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.bump_gap
    }

    /// Bump-stop stiffness, N/m per axle (None: no stop).
    #[getter]
    fn bump_k(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.bump_k
    }

    /// Extension from static before the rebound stop touches, m per axle (None: no stop).
    #[getter]
    fn rebound_gap(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.rebound_gap
    }

    /// Rebound-stop stiffness, N/m per axle (None: no stop).
    #[getter]
    fn rebound_k(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.rebound_k
    }

    /// Tyre radius, m per axle (None: point contact).
    #[getter]
    fn tyre_radius(&self) -> Option<Vec<f64>> {
        self.params().nonlinear.tyre_radius
    }

    /// Every parameter as a dict (`axles`, `mb`, `iy`, `kb`, `cb`, `kw`, `mw`; SI units).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.state(py)
    }

    /// The vehicle as the text of a TOML vehicle file (what `Vehicle.from_toml` and the CLI's
    /// `--vehicle FILE.toml` read back to the same numbers).
    fn to_toml(&self) -> String {
        self.toml()
    }

    /// The equations of motion, as text.
    fn equations(&self) -> String {
        self.inner.equations()
    }

    fn __repr__(&self) -> String {
        let p = self.params();
        let mut nonlinear = String::new();
        for (key, values) in nonlinear_lists(&p.nonlinear) {
            if let Some(v) = values {
                nonlinear.push_str(&format!(", {key}={}", compact(v)));
            }
        }
        format!(
            "Vehicle(name={}, model={}, axles={}, mb={:?}, iy={:?}, kb={}, cb={}, kw={}, mw={}{nonlinear})",
            PyStringRepr(&self.label),
            PyStringRepr(model_kind(&self.inner)),
            toml_list(self.inner.positions()),
            p.mb,
            p.iy,
            compact(&p.kb),
            compact(&p.cb),
            compact(&p.kw),
            compact(&p.mw)
        )
    }

    /// Rebuilds a vehicle from the data `__reduce__` gives.
    #[classmethod]
    fn _restore(_cls: &Bound<'_, PyType>, state: &Bound<'_, PyDict>) -> PyResult<Self> {
        let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
            state
                .get_item(k)?
                .ok_or_else(|| PyValueError::new_err(format!("vehicle state: no `{k}`")))
        };
        let model: String = get("model")?.extract()?;
        let preset: Option<String> = get("preset")?.extract()?;
        let positions: Vec<f64> = get("axles")?.extract()?;
        let values = PyDict::new(state.py());
        for key in VALUES {
            if let Some(v) = state.get_item(key)? {
                values.set_item(key, v)?;
            }
        }
        let params = given(
            Params::paper(positions.len()),
            positions.len(),
            Some(&values),
        )?;
        let label: String = get("name")?.extract()?;
        let layout = PaperLayout::ALL
            .into_iter()
            .find(|l| l.positions() == positions.as_slice());
        let base = match (model.as_str(), layout) {
            ("generated", Some(l)) => PyVehicle::from_preset(l.name(), "generated")?,
            _ => PyVehicle {
                label: String::new(),
                inner: CoreVehicle::Runtime(PaperLayout::EightByEight.runtime()),
                preset: None,
            },
        };
        let mut v = base.with(positions, params, label)?;
        if preset.is_none() {
            v.preset = None;
        }
        Ok(v)
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let restore = slf.get_type().getattr("_restore")?;
        Ok((restore, (slf.get().state(slf.py())?,)))
    }
}

/// A Python string literal of `s` (for `repr`).
struct PyStringRepr<'a>(&'a str);

impl std::fmt::Display for PyStringRepr<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        Python::attach(|py| match PyString::new(py, self.0).repr() {
            Ok(r) => write!(f, "{r}"),
            Err(_) => write!(f, "{:?}", self.0),
        })
    }
}
