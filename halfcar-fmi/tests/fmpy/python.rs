//! FMPy for the FMU tests (included by `#[path]` into the CLI's tests and the 8x8 crate's):
//! the Python that has it, and `check.py` run on an FMU.
//!
//! FMPy runs in the Python that `HALFCAR_FMPY_PYTHON` names, else in `target/fmpy-venv`
//! (which `.ci/run` makes). Without either the tests fail, saying what to run: a test that
//! passed without its importer would claim what it did not check.

use std::path::{Path, PathBuf};
use std::process::Command;

/// What to run to get FMPy, for the messages.
const SETUP: &str =
    "python3 -m venv target/fmpy-venv && target/fmpy-venv/bin/pip install fmpy==0.3.32";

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
    let venv = root.join("target/fmpy-venv/bin/python");
    assert!(
        venv.exists(),
        "FMPy is needed for this test and was not found: run `{SETUP}` in the workspace root \
         (what .ci/run does), or set HALFCAR_FMPY_PYTHON to a python that has fmpy"
    );
    venv
}

/// Runs `check.py` on `fmu` for wheels `taus` s behind the front one (the 0.1 m step met by
/// the front wheel at 1 s, 10 s of run); its JSON report.
pub fn fmpy_check(root: &Path, fmu: &Path, taus: &[f64]) -> Vec<u8> {
    let script = root.join("halfcar-fmi/tests/fmpy/check.py");
    let python = fmpy_python(root);
    let taus: Vec<String> = taus.iter().map(|t| format!("{t:e}")).collect();
    let out = Command::new(&python)
        .arg(&script)
        .arg(fmu)
        .arg(taus.join(","))
        .args(["10", "1"])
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
