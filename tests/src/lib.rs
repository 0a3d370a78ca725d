//! Shared helpers of the end-to-end tests: the `halfcar` binary, built on first use.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

pub mod lcg;

/// Path to the `halfcar` binary of this build profile, building it first if needed (the tests
/// crate cannot name another package's binary, so it asks cargo for it, once per test process).
pub fn halfcar_bin() -> &'static Path {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let exe = std::env::current_exe().expect("test executable path");
        // target/<profile>/deps/<test> -> target/<profile>
        let profile_dir = exe
            .parent()
            .and_then(Path::parent)
            .expect("test executable lives in target/<profile>/deps")
            .to_path_buf();
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut build = Command::new(cargo);
        build.args(["build", "--quiet", "-p", "halfcar-cli", "--bin", "halfcar"]);
        if profile_dir.file_name().is_some_and(|n| n == "release") {
            build.arg("--release");
        }
        let status = build
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building the halfcar binary failed");
        let bin = profile_dir.join(format!("halfcar{}", std::env::consts::EXE_SUFFIX));
        assert!(bin.exists(), "{} was not built", bin.display());
        bin
    })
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

/// The workspace root (where `vehicles/` is).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace")
        .to_path_buf()
}
