//! The `export_fmu!` 8x8 through FMPy: packed with `halfcar_fmi::Fmu` around this crate's own
//! `libhalfcar_fmi_8x8.so`, it validates, and both interfaces give core's run of the same
//! generated model over the paper's step at 40 km/h (Co-Simulation within 1e-9 m, Model
//! Exchange within 1e-6 m).
//!
//! FMPy runs in the Python that `HALFCAR_FMPY_PYTHON` names, else in `target/fmpy-venv`
//! (which `.ci/run` makes); without either this test fails and says what to run.

use std::path::{Path, PathBuf};

#[path = "../../tests/fmpy/python.rs"]
mod fmpy;

use halfcar_core::road::Step;
use halfcar_core::{Channel, Model, SimOptions, record};
use halfcar_fmi::Fmu;
use halfcar_fmi_8x8::Apc8x8;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// This crate's cdylib as cargo built it for this test: beside the test binary, in
/// `target/<profile>/deps/` (`cargo test` does not copy it up to `target/<profile>/`, where an
/// older `cargo build` may have left another).
fn library() -> PathBuf {
    let exe = std::env::current_exe().expect("test path");
    let lib = exe.with_file_name("libhalfcar_fmi_8x8.so");
    assert!(
        lib.exists(),
        "{} missing: cargo builds it with this test",
        lib.display()
    );
    lib
}

#[derive(serde::Deserialize)]
struct Check {
    validation: Vec<String>,
    names: Vec<String>,
    cs: Vec<Vec<f64>>,
    me: Vec<Vec<f64>>,
    rollback: f64,
    missing_symbols: Vec<String>,
}

#[test]
fn exported_8x8_through_fmpy_is_cores_run() {
    let car = Apc8x8::paper();
    let dir = tempfile::tempdir().expect("temp dir");
    let fmu_path = dir.path().join("apc8x8.fmu");
    let lib = std::fs::read(library()).expect("read the library");
    let fmu = Fmu::new("Apc8x8", &car, 1e-3, "halfcar_fmi_8x8", lib);
    let mut bytes = Vec::new();
    fmu.write(&mut bytes).expect("zip");
    std::fs::write(&fmu_path, bytes).expect("write the FMU");

    let v = 40.0 / 3.6;
    let l = car.positions();
    let taus: Vec<f64> = l.iter().map(|li| (l[0] - li) / v).collect();
    let json = fmpy::fmpy_check(&workspace(), &fmu_path, &taus);
    let check: Check = serde_json::from_slice(&json).expect("JSON");
    assert!(check.validation.is_empty(), "{:?}", check.validation);
    assert_eq!(check.rollback, 0.0);
    assert!(
        check.missing_symbols.is_empty(),
        "not exported: {:?}",
        check.missing_symbols
    );

    let run = record(
        &car,
        &Step::builder().height(0.1).at_time(1.0, v).unwrap(),
        &SimOptions {
            speed: v,
            ..Default::default()
        },
    )
    .expect("core runs");
    for (rows, tol, what) in [
        (&check.cs, 1e-9, "Co-Simulation"),
        (&check.me, 1e-6, "Model Exchange"),
    ] {
        assert_eq!(rows.len(), 10_001, "{what}");
        for name in ["bounce", "pitch", "zw1", "zw4", "defl2", "defl3"] {
            let channel: Channel = name.parse().expect("a channel");
            let want = run.channel(channel).expect("a channel of the 8x8");
            let k = 1 + check.names.iter().position(|n| n == name).expect("name");
            let worst = rows
                .iter()
                .map(|r| (r[k] - want[(r[0] / 1e-3).round() as usize]).abs())
                .fold(0.0, f64::max);
            assert!(worst <= tol, "{what} {name}: {worst:e}");
        }
    }
}
