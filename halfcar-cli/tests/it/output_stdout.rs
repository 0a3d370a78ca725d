//! Every command, `paper` included, meets a closed stdout (`| head -1`) with exit 0 and silence,
//! and a full disk (`> /dev/full`, `-o /dev/full`) with exit 1 and one line; never a panic.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

use crate::support::{halfcar_bin, not_warnings};

/// One quick run of each command (and of help and version), printing on stdout; `paper`
/// prints where its report went and the verdicts, so it runs in its own temporary folder.
fn commands() -> Vec<Vec<&'static str>> {
    vec![
        vec!["simulate", "--t-end", "2"],
        vec!["simulate", "--t-end", "2", "--format", "summary"],
        vec!["simulate", "--t-end", "2", "--format", "json"],
        vec!["frf", "--points", "50"],
        vec!["frf", "--points", "50", "--format", "json"],
        vec!["modes"],
        vec!["modes", "--format", "json"],
        vec!["ride", "--road", "step", "--speed", "40"],
        vec!["ride-limit", "--vmax", "20", "--roughness", "1"],
        vec![
            "optimise",
            "--t-end",
            "2",
            "--starts",
            "1",
            "--max-iterations",
            "1",
        ],
        vec!["paper", "--out", "rep", "--no-png", "--sweep-step", "40"],
        vec!["--help"],
        vec!["simulate", "--help"],
        vec!["--version"],
    ]
}

/// `halfcar args` started in `dir` with stdout and stderr piped (and backtraces on, so a panic
/// cannot pass for a quiet exit).
fn spawn_piped<S: AsRef<std::ffi::OsStr>>(args: &[S], dir: &Path) -> std::process::Child {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .env("RUST_BACKTRACE", "1")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Runs `args` in a fresh folder with stdout closed before the command writes a byte: the
/// strongest `| head -1` (the reader is gone however little there is to write).
#[test]
fn a_closed_stdout_ends_every_command_quietly() {
    for args in commands() {
        let dir = tempfile::tempdir().unwrap();
        let mut child = spawn_piped(&args, dir.path());
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        // Warnings about the run (`halfcar: warning: ...`) may come first; nothing else may.
        let err = not_warnings(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?} said {err:?}");
    }
}

/// `| head -1` as it happens: one line read, then the pipe closed while the command may still
/// be writing.
#[test]
fn a_reader_taking_one_line_ends_every_command_quietly() {
    for args in commands() {
        let dir = tempfile::tempdir().unwrap();
        let mut child = spawn_piped(&args, dir.path());
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        assert!(!line.is_empty(), "{args:?}: no output");
        let out = child.wait_with_output().unwrap();
        // Warnings about the run (`halfcar: warning: ...`) may come first; nothing else may.
        let err = not_warnings(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?} said {err:?}");
    }
}

/// With `--plot`, a closed stdout does not lose the plot (`simulate --plot run.svg | head -1`):
/// the closed pipe is reported (exit 0, silent) after the plot is written, for every command
/// with a plot beside its stdout, in either format.
#[test]
fn a_closed_stdout_still_gets_the_plot_written() {
    for args in [
        &["simulate", "--t-end", "5", "--plot", "run.svg"][..],
        &[
            "simulate", "--t-end", "5", "--format", "json", "--plot", "run.svg",
        ],
        &["frf", "--points", "2000", "--plot", "run.svg"],
        &["frf", "--format", "json", "--plot", "run.svg"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let mut child = spawn_piped(args, dir.path());
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
        let svg = fs::read_to_string(dir.path().join("run.svg"))
            .unwrap_or_else(|e| panic!("{args:?}: no run.svg ({e})"));
        assert!(svg.contains("</svg>"), "{args:?}");
    }
}

fn dev_full() -> Option<fs::File> {
    if !Path::new("/dev/full").exists() {
        eprintln!("skipped: no /dev/full here");
        return None;
    }
    Some(
        fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap(),
    )
}

#[test]
fn a_full_disk_on_stdout_is_one_line_and_exit_1_for_every_command() {
    for args in commands() {
        let Some(full) = dev_full() else { return };
        let dir = tempfile::tempdir().unwrap();
        let out = Command::new(halfcar_bin())
            .args(&args)
            .current_dir(dir.path())
            .env("RUST_BACKTRACE", "1")
            .stdout(Stdio::from(full))
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        // Warnings about the run (`halfcar: warning: ...`) may come first; nothing else may.
        let err = not_warnings(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("halfcar: cannot write to stdout: No space left on device"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_full_disk_as_output_file_is_one_line_and_exit_1() {
    if dev_full().is_none() {
        return;
    }
    for args in [
        &["simulate", "--t-end", "2", "-o", "/dev/full"][..],
        &[
            "simulate",
            "--t-end",
            "2",
            "-o",
            "x.csv",
            "--plot",
            "/dev/full",
        ],
        &["frf", "--points", "20", "-o", "/dev/full"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = Command::new(halfcar_bin())
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap();
        // Warnings about the run (`halfcar: warning: ...`) may come first; nothing else may.
        let err = not_warnings(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("halfcar: cannot write /dev/full: No space left on device"),
            "{args:?}: {err}"
        );
        assert!(out.stdout.is_empty());
    }
}
