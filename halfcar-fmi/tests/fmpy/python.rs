//! FMPy for the FMU tests (included by `#[path]` into the CLI's tests and the 8x8 crate's):
//! the Python that has it, and `check.py` run on an FMU.
//!
//! FMPy runs in the Python that `HALFCAR_FMPY_PYTHON` names, else in `target/fmpy-venv`, which
//! the first test that needs it creates (`python3 -m venv`, then `pip install fmpy==0.3.32`;
//! `.ci/run` makes it beforehand). Where that cannot be done (no python3, no network) the tests
//! fail, saying what to run: a test that passed without its importer would claim what it did
//! not check.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// What to run to get FMPy, for the messages.
const SETUP: &str =
    "python3 -m venv target/fmpy-venv && target/fmpy-venv/bin/pip install fmpy==0.3.32";

/// Whether `python` runs and imports fmpy.
fn has_fmpy(python: &Path) -> bool {
    Command::new(python)
        .args(["-c", "import fmpy"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Makes the virtual environment `venv` with FMPy in it, in place (a venv's scripts name its
/// own path, so it cannot be built elsewhere and moved). One that an interrupted install left
/// without FMPy is found by [`has_fmpy`] next time and made again; test binaries run one after
/// another, and the tests of one binary share one [`fmpy_python`] call.
fn make_venv(venv: &Path) -> Result<(), String> {
    let run = |cmd: &mut Command| -> Result<(), String> {
        let out = cmd.output().map_err(|e| format!("{cmd:?}: {e}"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(format!("{cmd:?}: {}", String::from_utf8_lossy(&out.stderr)))
        }
    };
    run(Command::new("python3").arg("-m").arg("venv").arg(venv))?;
    run(Command::new(venv.join("bin/python")).args([
        "-m",
        "pip",
        "install",
        "--quiet",
        "fmpy==0.3.32",
    ]))
}

/// The Python with FMPy in it, for the workspace at `root`.
pub fn fmpy_python(root: &Path) -> PathBuf {
    if let Some(p) = std::env::var_os("HALFCAR_FMPY_PYTHON") {
        let p = PathBuf::from(p);
        assert!(
            p.exists(),
            "HALFCAR_FMPY_PYTHON={}: no such file; allowed is a python that has fmpy (e.g. after `{SETUP}` in the workspace root, target/fmpy-venv/bin/python)",
            p.display()
        );
        return p;
    }
    let venv = root.join("target/fmpy-venv");
    let python = venv.join("bin/python");
    static READY: OnceLock<Result<(), String>> = OnceLock::new();
    let ready = READY.get_or_init(|| {
        if has_fmpy(&python) {
            return Ok(());
        }
        let _ = std::fs::remove_dir_all(&venv); // a venv without fmpy: made again
        make_venv(&venv).and_then(|()| {
            has_fmpy(&python)
                .then_some(())
                .ok_or_else(|| "fmpy does not import after installing it".to_string())
        })
    });
    if let Err(e) = ready {
        panic!(
            "FMPy is needed for this test and could not be installed ({e}): run `{SETUP}` in the \
             workspace root (what .ci/run does), or set HALFCAR_FMPY_PYTHON to a python that has fmpy"
        );
    }
    python
}

/// Runs `check.py` on `fmu` for wheels `taus` s behind the front one (the 0.1 m step met by
/// the front wheel at 1 s, 10 s of run); its JSON report.
pub fn fmpy_check(root: &Path, fmu: &Path, taus: &[f64]) -> Vec<u8> {
    fmpy_check_step(root, fmu, taus, 0.1, None)
}

/// [`fmpy_check`] over a step of `height` m, with the FMU's `contact` parameter started at
/// `contact` (0 unilateral, 1 linear) if given.
#[allow(dead_code)] // not every test binary that includes this file runs a nonlinear case
pub fn fmpy_check_step(
    root: &Path,
    fmu: &Path,
    taus: &[f64],
    height: f64,
    contact: Option<i32>,
) -> Vec<u8> {
    let script = root.join("halfcar-fmi/tests/fmpy/check.py");
    let python = fmpy_python(root);
    let taus: Vec<String> = taus.iter().map(|t| format!("{t:e}")).collect();
    let mut cmd = Command::new(&python);
    cmd.arg(&script)
        .arg(fmu)
        .arg(taus.join(","))
        .args(["10", "1"])
        .arg(height.to_string());
    if let Some(c) = contact {
        cmd.arg(c.to_string());
    }
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", python.display()));
    assert!(
        out.status.success(),
        "{} {}: {}\n(FMPy missing from that python? `{SETUP}`)",
        python.display(),
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}
