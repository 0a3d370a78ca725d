//! `halfcar fmu` through a real importer: FMPy validates the FMU and simulates it in both
//! interfaces over the paper's step fed as inputs; the responses must be `halfcar simulate`'s.
//! Also: the library missing, the help, reproducible files. The refusals of bad input are
//! in `errors_commands` (and so in `docs/errors.md`).
//!
//! FMPy runs in the Python that `HALFCAR_FMPY_PYTHON` names, else in `target/fmpy-venv`
//! (which `.ci/run` makes); without either these tests fail and say what to run.

use std::path::Path;
use std::process::Command;

#[path = "../../../halfcar-fmi/tests/fmpy/python.rs"]
mod fmpy;

use crate::support::{halfcar_bin, halfcar_ok, runtime_library, workspace_root};

/// `halfcar fmu args...` with this build's library; must succeed.
#[track_caller]
fn fmu_ok(args: &[&str]) {
    let out = Command::new(halfcar_bin())
        .arg("fmu")
        .args(args)
        .env("HALFCAR_FMI_LIB", runtime_library())
        .current_dir(workspace_root())
        .output()
        .expect("halfcar runs");
    assert!(
        out.status.success(),
        "fmu {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// What `halfcar-fmi/tests/fmpy/check.py` reports about an FMU.
#[derive(serde::Deserialize)]
struct Check {
    fmpy: String,
    validation: Vec<String>,
    names: Vec<String>,
    variables: Vec<Variable>,
    cs: Vec<Vec<f64>>,
    me: Vec<Vec<f64>>,
    rollback: f64,
    missing_symbols: Vec<String>,
    refused: Refused,
}

/// A model variable as FMPy read it: name, causality, variability, unit, start.
type Variable = (String, String, String, Option<String>, Option<String>);

/// What the FMU said to calls it must refuse.
#[derive(serde::Deserialize)]
struct Refused {
    status: Option<String>,
    messages: Vec<String>,
}

/// Runs the FMPy script on `fmu` for wheels `taus` s behind the front one.
fn fmpy_check(fmu: &Path, taus: &[f64]) -> Check {
    let json = fmpy::fmpy_check(&workspace_root(), fmu, taus);
    serde_json::from_slice(&json).expect("the script prints one JSON object")
}

/// The largest difference of column `name` between `rows` (from FMPy, time first) and the CSV
/// of `simulate` on the same 1 ms grid, and the number of rows compared.
fn largest_difference(rows: &[Vec<f64>], names: &[String], csv: &str, name: &str) -> (f64, usize) {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == name)
        .expect("column in the CSV");
    let reference: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    let k = 1 + names
        .iter()
        .position(|n| n == name)
        .expect("column from FMPy");
    let mut worst = 0.0_f64;
    let mut count = 0;
    for row in rows {
        let i = (row[0] / 1e-3).round() as usize;
        let want = &reference[i];
        assert!(
            (want[0] - row[0]).abs() < 1e-12,
            "t {} vs {}",
            want[0],
            row[0]
        );
        worst = worst.max((row[k] - want[col]).abs());
        count += 1;
    }
    (worst, count)
}

/// The 8x8 at 40 km/h over the paper's step: FMPy validates the FMU, and its Co-Simulation
/// (communication points on the 1 ms grid and the wheel times) and Model Exchange (CVode,
/// rtol 1e-10) responses are `halfcar simulate`'s within 1e-9 m and 1e-6 m.
#[test]
fn fmu_through_fmpy_is_simulate() {
    let dir = tempfile::tempdir().expect("temp dir");
    let fmu = dir.path().join("8x8.fmu");
    fmu_ok(&["--vehicle", "8x8", "-o", fmu.to_str().expect("UTF-8")]);
    let csv = halfcar_ok(&["simulate", "--vehicle", "8x8", "--speed", "40"]);
    let v = 40.0 / 3.6;
    let taus: Vec<f64> = [2.38, 0.79, -0.79, -2.38]
        .iter()
        .map(|l| (2.38 - l) / v)
        .collect();
    let check = fmpy_check(&fmu, &taus);
    assert_eq!(check.fmpy, "0.3.32");
    assert!(
        check.validation.is_empty(),
        "validate_fmu: {:?}",
        check.validation
    );
    // The whole run on the grid, both ways.
    assert_eq!(check.cs.len(), 10_001);
    assert_eq!(check.me.len(), 10_001);
    let mut lengths = vec!["bounce".to_string(), "pitch".to_string()];
    for p in ["zw", "defl"] {
        lengths.extend((1..=4).map(|i| format!("{p}{i}")));
    }
    for name in &lengths {
        let (cs, n) = largest_difference(&check.cs, &check.names, &csv, name);
        assert_eq!(n, 10_001);
        assert!(cs <= 1e-9, "Co-Simulation {name}: {cs:e} from simulate");
        let (me, _) = largest_difference(&check.me, &check.names, &csv, name);
        assert!(me <= 1e-6, "Model Exchange {name}: {me:e} from simulate");
    }
    // Tyre forces and accelerations: the same errors through the tyre stiffness and the
    // equations of motion (the road under each wheel is the importer's input, right limit at
    // the step as simulate's).
    for (name, cs_tol, me_tol) in [
        ("ftyre1", 1e-9 * 1.25e6, 1e-6 * 1.25e6),
        ("ftyre4", 1e-9 * 1.25e6, 1e-6 * 1.25e6),
        ("bounce_accel", 1e-9 * 1e3, 1e-6 * 1e3),
        ("pitch_accel", 1e-9 * 1e3, 1e-6 * 1e3),
    ] {
        let (cs, _) = largest_difference(&check.cs, &check.names, &csv, name);
        assert!(cs <= cs_tol, "Co-Simulation {name}: {cs:e}");
        let (me, _) = largest_difference(&check.me, &check.names, &csv, name);
        assert!(me <= me_tol, "Model Exchange {name}: {me:e}");
    }
    // The response is not trivially zero: the hull rose onto the step.
    let bounce_end = check.cs.last().expect("rows")[1];
    assert!(
        (bounce_end - 0.1).abs() < 1e-3,
        "bounce at 10 s {bounce_end}"
    );
    assert_eq!(
        check.rollback, 0.0,
        "fmi2SetFMUstate and the same step again"
    );
    assert!(
        check.missing_symbols.is_empty(),
        "not exported: {:?}",
        check.missing_symbols
    );
}

/// The variables the issue names, with their causality, variability and SI unit.
#[test]
fn fmu_variables_are_the_contract() {
    let dir = tempfile::tempdir().expect("temp dir");
    let fmu = dir.path().join("4x4.fmu");
    fmu_ok(&["--vehicle", "4x4", "-o", fmu.to_str().expect("UTF-8")]);
    let check = fmpy_check(&fmu, &[0.0, 4.76 / (40.0 / 3.6)]);
    assert!(
        check.validation.is_empty(),
        "validate_fmu: {:?}",
        check.validation
    );
    let find = |name: &str| {
        check
            .variables
            .iter()
            .find(|v| v.0 == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .clone()
    };
    let v = |c: &str, var: &str, u: &str| (c.to_string(), var.to_string(), Some(u.to_string()));
    for (name, want) in [
        ("zr1", v("input", "continuous", "m")),
        ("zr2", v("input", "continuous", "m")),
        ("bounce", v("output", "continuous", "m")),
        ("pitch", v("output", "continuous", "rad")),
        ("zw2", v("output", "continuous", "m")),
        ("defl1", v("output", "continuous", "m")),
        ("ftyre2", v("output", "continuous", "N")),
        ("bounce_accel", v("output", "continuous", "m/s2")),
        ("pitch_accel", v("output", "continuous", "rad/s2")),
        ("mb", v("parameter", "fixed", "kg")),
        ("iy", v("parameter", "fixed", "kg.m2")),
        ("kb1", v("parameter", "fixed", "N/m")),
        ("cb2", v("parameter", "fixed", "N.s/m")),
        ("kw1", v("parameter", "fixed", "N/m")),
        ("mw2", v("parameter", "fixed", "kg")),
    ] {
        let got = find(name);
        let exact = matches!(got.1.as_str(), "parameter" | "input");
        assert_eq!((got.1, got.2, got.3), want, "{name}");
        assert_eq!(
            got.4.is_some(),
            exact,
            "{name}: a start value only where initial is exact"
        );
    }
    assert!(check.variables.iter().all(|v| v.0 != "zr3"));
    // A refused call says why through the logger.
    let said = check.refused.messages.join("\n");
    assert!(
        check.refused.status.is_some(),
        "the refused calls returned OK"
    );
    assert!(
        said.contains("fmi2SetReal: `bounce` is calculated by the FMU"),
        "{said}"
    );
    assert!(
        said.contains("fmi2SerializedFMUstateSize is not supported"),
        "{said}"
    );
}

/// A vehicle file's values are the FMU's parameter start values (and its resources, which the
/// instance runs: the response is `simulate`'s for the same file).
#[test]
fn fmu_of_a_vehicle_file_carries_its_values() {
    let dir = tempfile::tempdir().expect("temp dir");
    let toml = dir.path().join("heavy.toml");
    std::fs::write(
        &toml,
        "name = \"heavy 4x4\"\naxles = [2.0, -2.5]\nmb = 14000\niy = 60000\nkb = [210000, 230000]\ncb = 31000\nkw = 1300000\nmw = [200, 210]\n",
    )
    .expect("write the vehicle");
    let toml = toml.to_str().expect("UTF-8");
    let fmu = dir.path().join("heavy.fmu");
    fmu_ok(&["--vehicle", toml, "-o", fmu.to_str().expect("UTF-8")]);
    let v = 40.0 / 3.6;
    let check = fmpy_check(&fmu, &[0.0, 4.5 / v]);
    assert!(check.validation.is_empty(), "{:?}", check.validation);
    let start = |name: &str| -> f64 {
        let var = check
            .variables
            .iter()
            .find(|x| x.0 == name)
            .expect("variable");
        var.4
            .as_deref()
            .expect("a start value")
            .parse()
            .expect("a number")
    };
    assert_eq!(
        ["mb", "iy", "kb1", "kb2", "cb2", "kw1", "mw1", "mw2"].map(start),
        [14e3, 6e4, 2.1e5, 2.3e5, 3.1e4, 1.3e6, 200.0, 210.0]
    );
    let csv = halfcar_ok(&["simulate", "--vehicle", toml, "--speed", "40"]);
    for name in ["bounce", "pitch", "zw2"] {
        let (cs, _) = largest_difference(&check.cs, &check.names, &csv, name);
        assert!(cs <= 1e-9, "Co-Simulation {name}: {cs:e}");
    }
}

/// Without the library the command says in one line what to build; with HALFCAR_FMI_LIB
/// pointing nowhere, that it points nowhere.
#[test]
fn fmu_without_its_library_says_what_to_build() {
    let dir = tempfile::tempdir().expect("temp dir");
    // A copy of the binary in a folder without the library.
    let bin = dir.path().join("halfcar");
    std::fs::copy(halfcar_bin(), &bin).expect("copy the binary");
    let out = Command::new(&bin)
        .args(["fmu", "--vehicle", "8x8", "-o"])
        .arg(dir.path().join("a.fmu"))
        .env_remove("HALFCAR_FMI_LIB")
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("libhalfcar_fmi_runtime.so is missing: run `cargo build --release -p halfcar-fmi-runtime`"),
        "{err}"
    );
    assert!(!dir.path().join("a.fmu").exists());
    let out = Command::new(halfcar_bin())
        .args(["fmu", "-o"])
        .arg(dir.path().join("a.fmu"))
        .env("HALFCAR_FMI_LIB", dir.path().join("nothing.so"))
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("nothing.so: no such file"), "{err}");
}

/// `--help` says what the FMU holds, its variables and how to get the library.
#[test]
fn fmu_help_teaches() {
    let help = halfcar_ok(&["fmu", "--help"]);
    for needle in [
        "Model Exchange and Co-Simulation",
        "zr1..zrN",
        "bounce_accel",
        "cargo build --release -p halfcar-fmi-runtime",
        "halfcar fmu --vehicle 8x8 -o apc.fmu",
        "--dt <S>",
        "--axles",
    ] {
        assert!(help.contains(needle), "no {needle:?} in\n{help}");
    }
    // The FMU runs the runtime model whatever --model says: the flag is not offered.
    assert!(!help.contains("--model"), "{help}");
    assert!(halfcar_ok(&["--help"]).contains("fmu"));
}

/// The same vehicle gives the same bytes (no time stamps), a different one other bytes.
#[test]
fn fmu_is_reproducible() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = |n: &str| dir.path().join(n).to_str().expect("UTF-8").to_string();
    for name in ["a.fmu", "b.fmu"] {
        fmu_ok(&["--vehicle", "6x6", "-o", &path(name)]);
    }
    fmu_ok(&["--axles=2.38,0,-2.3", "-o", &path("c.fmu")]);
    let read = |n: &str| std::fs::read(path(n)).expect("written");
    assert_eq!(read("a.fmu"), read("b.fmu"));
    assert_ne!(read("a.fmu"), read("c.fmu"));
    assert_eq!(&read("a.fmu")[..4], b"PK\x03\x04");
}

/// The nonlinear model through FMPy: an FMU of `vehicles/8x8-stops.toml` without its tyre
/// radius (which `halfcar fmu` refuses), at 40 km/h off a 0.4 m step down, where the wheels
/// fly and hit their rebound stops. FMPy validates it; its Co-Simulation is `simulate`'s (RK4)
/// to 1e-9 m and its Model Exchange (CVode through the kinks of the contact and the stops)
/// `simulate --method dopri5`'s to 1e-6 m, under unilateral contact and with `contact` set to
/// linear.
#[test]
fn nonlinear_fmu_through_fmpy_is_simulate() {
    let dir = tempfile::tempdir().expect("temp dir");
    let source = std::fs::read_to_string(workspace_root().join("vehicles/8x8-stops.toml"))
        .expect("the vehicle file");
    let text: String = source
        .lines()
        .filter(|l| !l.starts_with("tyre_radius"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_ne!(text.len(), source.len() + 1, "the file had a tyre radius");
    let toml = dir.path().join("stops.toml");
    std::fs::write(&toml, text).expect("write the vehicle");
    let toml = toml.to_str().expect("UTF-8");
    let fmu = dir.path().join("stops.fmu");
    fmu_ok(&["--vehicle", toml, "-o", fmu.to_str().expect("UTF-8")]);
    let v = 40.0 / 3.6;
    let taus: Vec<f64> = [2.38, 0.79, -0.79, -2.38]
        .iter()
        .map(|l| (2.38 - l) / v)
        .collect();
    for (contact, name) in [(0, "unilateral"), (1, "linear")] {
        let json = fmpy::fmpy_check_step(&workspace_root(), &fmu, &taus, -0.4, Some(contact));
        let check: Check = serde_json::from_slice(&json).expect("one JSON object");
        assert!(check.validation.is_empty(), "{:?}", check.validation);
        let simulate = |extra: &[&str]| {
            let mut args = vec!["simulate", "--vehicle", toml, "--speed", "40"];
            args.extend(["--road", "step:h=-0.4", "--contact", name]);
            args.extend(extra);
            halfcar_ok(&args)
        };
        let csv = simulate(&[]);
        // CVode against a solution as accurate as itself: RK4 at 1 ms loses its order at the
        // kinks of the contact and the stops (1.7e-6 m from CVode on zw1).
        let accurate = simulate(&["--method", "dopri5", "--rtol", "1e-10", "--atol", "1e-12"]);
        // The elements are on in this run: a wheel flew into its rebound stop (gap 0.10 m).
        let (_, n) = largest_difference(&check.cs, &check.names, &csv, "defl1");
        assert_eq!(n, 10_001);
        let peak = (1..=4)
            .map(|i| {
                let k = 1 + check
                    .names
                    .iter()
                    .position(|n| *n == format!("defl{i}"))
                    .unwrap();
                check.cs.iter().map(|r| r[k]).fold(f64::MIN, f64::max)
            })
            .fold(f64::MIN, f64::max);
        assert!(
            peak > 0.10,
            "{name}: defl peaks at {peak} m, short of the rebound stop"
        );
        for p in ["bounce", "pitch", "zw1", "zw4", "defl1", "defl4"] {
            let (cs, _) = largest_difference(&check.cs, &check.names, &csv, p);
            assert!(cs <= 1e-9, "{name} Co-Simulation {p}: {cs:e}");
            let (me, _) = largest_difference(&check.me, &check.names, &accurate, p);
            assert!(me <= 1e-6, "{name} Model Exchange {p}: {me:e}");
        }
        let (cs, _) = largest_difference(&check.cs, &check.names, &csv, "ftyre1");
        assert!(cs <= 1e-9 * 1.25e6, "{name} Co-Simulation ftyre1: {cs:e}");
    }
}
