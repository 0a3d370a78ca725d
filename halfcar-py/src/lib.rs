//! The Python module `halfcar` (PyO3, abi3 for CPython >= 3.9), built by maturin:
//! `pip install ./halfcar-py`. It mirrors the CLI: `Vehicle`, `simulate` (a `Run` of numpy
//! arrays, moved out of Rust without a copy), `sweep` (core's `batch::par_sweep`), and the
//! report commands (`modes`, `frf`, `ride`, `ride_limit`, `shock_limit`, `speed_table`,
//! `optimise`, `fmu`), which run the CLI's own code in this process and return its JSON. Bad
//! input raises `ValueError` with the CLI's message, a failed run `RuntimeError`; the GIL is
//! released while Rust works.
//!
//! The Python API is documented in `halfcar.pyi` and README.md beside this crate; its tests are
//! `tests/run.sh` (pytest in a virtual environment of its own).

mod errors;
mod report;
mod run;
mod sweep;
mod vehicle;

use std::time::Instant;

use halfcar_core::batch::{Scenario, par_sweep};
use halfcar_core::road::Step;
use halfcar_core::{Paper8x8, SimOptions, with_vehicle};
use pyo3::prelude::*;

/// Seconds per call of the Rust work behind `simulate` (no numpy, no Python), `repeat` times:
/// the reference of the benchmark in `bench/bench.py`.
#[pyfunction]
#[pyo3(signature = (vehicle, road, speed_kmh, t_end, dt, method, repeat))]
#[allow(clippy::too_many_arguments)]
fn _rust_simulate_seconds(
    py: Python<'_>,
    vehicle: &Bound<'_, PyAny>,
    road: &str,
    speed_kmh: f64,
    t_end: f64,
    dt: f64,
    method: &str,
    repeat: usize,
) -> PyResult<Vec<f64>> {
    let vehicle = vehicle::PyVehicle::from_arg(vehicle)?;
    let spec = run::road_spec(road)?;
    let opts = run::options(
        speed_kmh,
        t_end,
        dt,
        method,
        1e-9,
        1e-12,
        "equilibrium",
        "unilateral",
    )?;
    py.detach(|| {
        errors::cli(|| {
            let mut times = Vec::with_capacity(repeat);
            for _ in 0..repeat {
                let start = Instant::now();
                let road = spec.build(opts.speed)?;
                let r = with_vehicle!(&vehicle.inner, m => run::record(m, &vehicle.label, speed_kmh, road.as_ref(), &opts))?;
                times.push(start.elapsed().as_secs_f64());
                drop(r);
            }
            Ok(times)
        })
    })
}

/// Seconds per call of `batch::par_sweep` over the benchmark's 64 runs (the 8x8 at 10..80 km/h
/// x damping 14..42 kN·s/m, step 0.1 m at 1 s, 2 s at dt = 1e-4: `halfcar-bench`'s `batch`,
/// there speed-major), `repeat` times; the scenarios are built before the clock starts.
#[pyfunction]
fn _rust_sweep_seconds(py: Python<'_>, repeat: usize) -> PyResult<Vec<f64>> {
    py.detach(|| {
        errors::cli(|| {
            let mut runs = Vec::new();
            // Damper-major, as `halfcar.sweep(cars, speeds_kmh=...)` orders them: the same 64
            // scenarios in the same batches of four, so the time compared is the same work.
            for d in 0..8 {
                for s in 0..8 {
                    let speed = (10.0 + 10.0 * s as f64) / 3.6;
                    let mut car = Paper8x8::paper();
                    car.set_damping([14_000.0 + 4_000.0 * d as f64; 4])
                        .map_err(|e| halfcar_cli::CliError::input(e.to_string()))?;
                    let step = Step::builder().height(0.1).at_time(1.0, speed)?;
                    runs.push((car, step, speed));
                }
            }
            let scenarios: Vec<_> = runs
                .iter()
                .map(|(model, road, speed)| Scenario {
                    model,
                    road,
                    speed: *speed,
                })
                .collect();
            let opts = SimOptions {
                t_end: 2.0,
                dt: 1e-4,
                ..SimOptions::default()
            };
            let mut times = Vec::with_capacity(repeat);
            for _ in 0..repeat {
                let start = Instant::now();
                let peaks = par_sweep(&scenarios, &opts)?;
                times.push(start.elapsed().as_secs_f64());
                drop(peaks);
            }
            Ok(times)
        })
    })
}

/// The module, `halfcar` to Python (the crate's own name would clash with the CLI's binary
/// in `cargo doc`'s output).
#[pymodule(name = "halfcar")]
fn halfcar_py(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<vehicle::PyVehicle>()?;
    m.add_class::<run::Run>()?;
    m.add_class::<sweep::Sweep>()?;
    m.add_class::<report::Report>()?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(report::modes, m)?)?;
    m.add_function(wrap_pyfunction!(report::frf, m)?)?;
    m.add_function(wrap_pyfunction!(report::ride, m)?)?;
    m.add_function(wrap_pyfunction!(report::ride_limit, m)?)?;
    m.add_function(wrap_pyfunction!(report::shock_limit, m)?)?;
    m.add_function(wrap_pyfunction!(report::speed_table, m)?)?;
    m.add_function(wrap_pyfunction!(report::optimise, m)?)?;
    m.add_function(wrap_pyfunction!(report::fmu, m)?)?;
    m.add_function(wrap_pyfunction!(report::cli, m)?)?;
    m.add_function(wrap_pyfunction!(_rust_simulate_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(_rust_sweep_seconds, m)?)?;
    Ok(())
}
