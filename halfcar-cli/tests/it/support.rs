//! Shared by the process-level tests: the `halfcar` binary cargo built for this test run, and the
//! checks every run or refusal must pass.
#![allow(dead_code)] // each test module uses part of it

use std::path::{Path, PathBuf};
use std::process::Command;

/// The `halfcar` binary of this build (cargo builds it before the tests and names it here).
pub fn halfcar_bin() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_halfcar"))
}

/// The output of `halfcar args...`.
pub fn halfcar(args: &[&str]) -> std::process::Output {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(workspace_root())
        .output()
        .expect("halfcar runs")
}

/// The standard output of `halfcar args...`, which must succeed (else the test fails, showing
/// the arguments and stderr).
#[track_caller]
pub fn halfcar_ok(args: &[&str]) -> String {
    let out = halfcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}

/// Asserts that `halfcar args...` is refused: exit status 2, nothing on stdout, and exactly one
/// line on stderr, containing `needle`. Returns that stderr.
#[track_caller]
pub fn assert_refused(args: &[&str], needle: &str) -> String {
    let out = halfcar(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err:?}");
    assert!(err.contains(needle), "{args:?}: no {needle:?} in {err}");
    assert!(
        out.stdout.is_empty(),
        "{args:?}: stdout {}",
        String::from_utf8_lossy(&out.stdout)
    );
    err
}

/// Asserts `|actual / expected - 1| < tol`, naming `what` and both values (and the error in %);
/// returns `actual / expected - 1`.
#[track_caller]
pub fn assert_rel(what: &str, actual: f64, expected: f64, tol: f64) -> f64 {
    let err = actual / expected - 1.0;
    assert!(
        err.abs() < tol,
        "{what}: {actual:.4e} vs {expected:.4e} ({:+.2} %, tolerance {:.1} %)",
        100.0 * err,
        100.0 * tol
    );
    err
}

/// The workspace root (where `vehicles/` is): the examples run from there, as the README says.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("halfcar-cli/ sits in the workspace")
        .to_path_buf()
}

/// The output of `halfcar args...` run in `dir` (for tests of files: relative paths land there).
pub fn halfcar_in(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .output()
        .expect("halfcar runs")
}

/// Entries of `dir` whose names start with `.halfcar-` other than the folder marker: the
/// temporaries and staging folders a run must not leave behind.
pub fn debris(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("readable folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".halfcar-") && n != ".halfcar-output")
        .collect();
    names.sort();
    names
}
