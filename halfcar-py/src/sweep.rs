//! `halfcar.sweep`: many runs of one layout, four at a time in SIMD lanes and the batches on
//! rayon (core's `batch::par_sweep`), keeping each run's peaks.

use halfcar_core::batch::{LaneModel, Peaks, Scenario, par_sweep};
use halfcar_core::road::Road;
use halfcar_core::{Method, SimOptions, Vehicle as CoreVehicle};
use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};

use crate::errors;
use crate::run::{checked, options, road_spec};
use crate::vehicle::PyVehicle;

/// The vehicles of a sweep as one model type: every one generated of the same preset, or every
/// one a runtime model.
fn same_kind<'a, M>(
    vehicles: &'a [PyVehicle],
    pick: impl Fn(&'a CoreVehicle) -> Option<&'a M>,
) -> Option<Vec<&'a M>> {
    vehicles.iter().map(|v| pick(&v.inner)).collect()
}

fn run_all<M: LaneModel + Sync>(
    models: &[&M],
    speeds: &[f64],
    roads: &[Box<dyn Road>],
    opts: &SimOptions,
) -> Result<Vec<Peaks>, halfcar_core::SimError> {
    // Each lane is validated by `simulate_lanes` (the same checks and messages as simulate's).
    let scenarios: Vec<Scenario<'_, M, dyn Road>> = models
        .iter()
        .flat_map(|m| {
            speeds
                .iter()
                .zip(roads)
                .map(move |(&speed, road)| Scenario {
                    model: *m,
                    road: road.as_ref(),
                    speed,
                })
        })
        .collect();
    par_sweep(&scenarios, opts)
}

/// Peak bounce and |pitch| of every run of a sweep: each vehicle at each speed over `road`,
/// by RK4 (runs four at a time in SIMD lanes, batches spread over the cores).
///
/// Returns a `Sweep` whose arrays have one entry per run, vehicle-major (every speed of the
/// first vehicle, then of the second, ...).
#[pyfunction]
#[pyo3(signature = (vehicle=None, speeds_kmh=None, road="step", t_end=10.0, dt=1e-3, *, contact="unilateral", initial="equilibrium"))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    vehicle: Option<&Bound<'_, PyAny>>,
    speeds_kmh: Option<Vec<f64>>,
    road: &str,
    t_end: f64,
    dt: f64,
    contact: &str,
    initial: &str,
) -> PyResult<Sweep> {
    let vehicles: Vec<PyVehicle> = match vehicle.map(|v| v.cast::<PyList>()) {
        Some(Ok(list)) => list
            .iter()
            .map(|v| PyVehicle::from_arg(&v))
            .collect::<PyResult<_>>()?,
        _ => vec![PyVehicle::from_opt(vehicle)?],
    };
    if vehicles.is_empty() {
        return Err(PyValueError::new_err(
            "vehicle: an empty list: allowed is one vehicle or more",
        ));
    }
    let speeds_kmh = speeds_kmh.unwrap_or_else(|| vec![40.0]);
    if speeds_kmh.is_empty() {
        return Err(PyValueError::new_err(
            "speeds_kmh: an empty list: allowed is one speed or more",
        ));
    }
    for &s in &speeds_kmh {
        checked("speeds_kmh", s, halfcar_cli::commands::flags::speed_kmh)?;
    }
    let spec = road_spec(road)?;
    let opts = options(
        speeds_kmh[0],
        t_end,
        dt,
        "rk4",
        1e-9,
        1e-12,
        initial,
        contact,
    )?;
    let speeds: Vec<f64> = speeds_kmh
        .iter()
        .map(|&s| halfcar_core::from_kmh(s))
        .collect();
    let peaks = py.detach(|| {
        errors::cli(|| {
            let roads = speeds
                .iter()
                .map(|&v| spec.build(v))
                .collect::<Result<Vec<_>, _>>()?;
            debug_assert_eq!(opts.method, Method::Rk4);
            let peaks = if let Some(m) = same_kind(&vehicles, |v| match v {
                CoreVehicle::Paper4x4(m) => Some(m),
                _ => None,
            }) {
                run_all(&m, &speeds, &roads, &opts)
            } else if let Some(m) = same_kind(&vehicles, |v| match v {
                CoreVehicle::Paper6x6(m) => Some(m),
                _ => None,
            }) {
                run_all(&m, &speeds, &roads, &opts)
            } else if let Some(m) = same_kind(&vehicles, |v| match v {
                CoreVehicle::Paper8x8(m) => Some(m),
                _ => None,
            }) {
                run_all(&m, &speeds, &roads, &opts)
            } else {
                // Mixed kinds: every one as a runtime model of its layout and values.
                let runtime: Vec<halfcar_core::RuntimeModel> = vehicles
                    .iter()
                    .map(|v| match &v.inner {
                        CoreVehicle::Runtime(m) => Ok(m.clone()),
                        other => halfcar_core::RuntimeModel::new(
                            other.positions().to_vec(),
                            halfcar_core::with_vehicle!(other, m => halfcar_core::Model::params(m)),
                        ),
                    })
                    .collect::<Result<_, _>>()
                    .map_err(|e| halfcar_cli::CliError::input(e.to_string()))?;
                let refs: Vec<&halfcar_core::RuntimeModel> = runtime.iter().collect();
                run_all(&refs, &speeds, &roads, &opts)
            };
            Ok(peaks?)
        })
    })?;
    let labels = vehicles.iter().map(|v| v.label.clone()).collect();
    Ok(Sweep {
        labels,
        vehicle: (0..vehicles.len())
            .flat_map(|i| std::iter::repeat_n(i as i64, speeds_kmh.len()))
            .collect(),
        speed_kmh: (0..vehicles.len())
            .flat_map(|_| speeds_kmh.iter().copied())
            .collect(),
        max_bounce: peaks.iter().map(|p| p.max_bounce).collect(),
        max_abs_pitch: peaks.iter().map(|p| p.max_abs_pitch).collect(),
        t_max_abs_pitch: peaks.iter().map(|p| p.t_max_abs_pitch).collect(),
    })
}

/// The peaks of every run of a sweep, one entry per run (vehicle-major).
#[pyclass(module = "halfcar", name = "Sweep", frozen)]
pub struct Sweep {
    labels: Vec<String>,
    vehicle: Vec<i64>,
    speed_kmh: Vec<f64>,
    max_bounce: Vec<f64>,
    max_abs_pitch: Vec<f64>,
    t_max_abs_pitch: Vec<f64>,
}

#[pymethods]
impl Sweep {
    /// The vehicles' names, in the order given.
    #[getter]
    fn vehicles(&self) -> Vec<String> {
        self.labels.clone()
    }

    /// Index into `vehicles` of each run.
    #[getter]
    fn vehicle<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_slice(py, &self.vehicle)
    }

    /// Speed of each run, km/h.
    #[getter]
    fn speed_kmh<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.speed_kmh)
    }

    /// Largest bounce of each run, m (signed, refined between samples).
    #[getter]
    fn max_bounce<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.max_bounce)
    }

    /// Largest |pitch| of each run, rad.
    #[getter]
    fn max_abs_pitch<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.max_abs_pitch)
    }

    /// Time of the first largest |pitch| of each run, s.
    #[getter]
    fn t_max_abs_pitch<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.t_max_abs_pitch)
    }

    fn __len__(&self) -> usize {
        self.speed_kmh.len()
    }

    /// Plain data: `{"vehicles": [...], "vehicle": [...], "speed_kmh": [...], "max_bounce":
    /// [...], "max_abs_pitch": [...], "t_max_abs_pitch": [...]}`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("vehicles", self.labels.clone())?;
        d.set_item("vehicle", self.vehicle.clone())?;
        d.set_item("speed_kmh", self.speed_kmh.clone())?;
        d.set_item("max_bounce", self.max_bounce.clone())?;
        d.set_item("max_abs_pitch", self.max_abs_pitch.clone())?;
        d.set_item("t_max_abs_pitch", self.t_max_abs_pitch.clone())?;
        Ok(d)
    }

    /// One row per run: vehicle (its name), speed_kmh, max_bounce (m), max_abs_pitch (rad),
    /// t_max_abs_pitch (s). Needs pandas.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "Sweep.to_pandas needs pandas (pip install pandas): {e}"
            ))
        })?;
        let d = self.to_dict(py)?;
        let names: Vec<&str> = self
            .vehicle
            .iter()
            .map(|&i| self.labels[i as usize].as_str())
            .collect();
        d.set_item("vehicle", names)?;
        d.del_item("vehicles")?;
        pandas.call_method1("DataFrame", (d,))
    }

    fn __repr__(&self) -> String {
        format!(
            "Sweep(runs={}, vehicles={:?}, speeds_kmh={:?})",
            self.speed_kmh.len(),
            self.labels,
            self.speed_kmh
        )
    }

    /// Rebuilds a sweep from `to_dict()`'s data (what pickling ships).
    #[classmethod]
    fn _restore(_cls: &Bound<'_, PyType>, d: &Bound<'_, PyDict>) -> PyResult<Sweep> {
        let get = |k: &str| {
            d.get_item(k)?
                .ok_or_else(|| PyTypeError::new_err(format!("sweep state: no `{k}`")))
        };
        Ok(Sweep {
            labels: get("vehicles")?.extract()?,
            vehicle: get("vehicle")?.extract()?,
            speed_kmh: get("speed_kmh")?.extract()?,
            max_bounce: get("max_bounce")?.extract()?,
            max_abs_pitch: get("max_abs_pitch")?.extract()?,
            t_max_abs_pitch: get("t_max_abs_pitch")?.extract()?,
        })
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        Ok((
            slf.get_type().getattr("_restore")?,
            (slf.get().to_dict(slf.py())?,),
        ))
    }
}
