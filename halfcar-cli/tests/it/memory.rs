//! Work too large for memory is refused before it starts (exit 2, naming the flags to change),
//! never an allocation abort: every command estimates what it will keep against one cap.

use crate::support::assert_refused;

#[test]
fn an_optimisation_too_long_for_memory_is_refused() {
    // Was: "memory allocation of 80000000008 bytes failed", SIGABRT.
    let err = assert_refused(
        &["optimise", "--t-end", "1e7"],
        "optimise keeps every sample's response and sensitivities in memory",
    );
    assert!(err.contains("allowed is at most 400 MB"), "{err}");
    assert!(err.contains("--t-end") && err.contains("--dt"), "{err}");
    // Many speeds and constraints count too.
    assert_refused(
        &[
            "optimise",
            "--t-end",
            "60",
            "--speeds",
            "10,20,30,40,50,60,70,80,90,100",
            "--max-travel",
            "0.1",
            "--max-tyre-force",
            "2e5",
        ],
        "--speeds",
    );
}

#[test]
fn a_paper_run_too_fine_for_memory_is_refused() {
    assert_refused(
        &["paper", "--out", "/nonexistent/never", "--dt", "1e-7"],
        "paper keeps every sample of its nine cases in memory",
    );
}

#[test]
fn simulate_and_ride_keep_their_caps() {
    assert_refused(
        &["simulate", "--t-end", "1e6", "--format", "json"],
        "allowed is at most 400 MB",
    );
    assert_refused(
        &["simulate", "--t-end", "1e6", "--plot", "x.svg"],
        "drop --plot",
    );
    assert_refused(
        &["ride", "--length", "3e5", "--speed", "1"],
        "allowed is at most 400 MB",
    );
}

/// 64 axles 0.4 m apart, as `halfcar-bench/memory.sh` lays them out.
fn axles64() -> String {
    let x: Vec<String> = (0..64)
        .map(|i| format!("{:.1}", 12.6 - 0.4 * i as f64))
        .collect();
    format!("--axles={}", x.join(","))
}

/// Runs `halfcar args...` with its stdout into a file (read back) and returns its exit status,
/// stdout, stderr and peak resident set size in bytes (the kernel's, from `wait4`).
#[allow(
    clippy::zombie_processes,
    reason = "the child is reaped by wait4, which also gives its peak memory"
)]
fn peak(args: &[&str]) -> (i32, Vec<u8>, String, u64) {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let (out, err) = (dir.path().join("out"), dir.path().join("err"));
    let child = std::process::Command::new(crate::support::halfcar_bin())
        .args(args)
        .current_dir(crate::support::workspace_root())
        .stdin(std::process::Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("halfcar runs");
    let mut status = 0;
    // SAFETY: plain structs filled in by the kernel for our own child, waited for once.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t, "wait4");
    let code = std::process::ExitStatus::from_raw(status)
        .code()
        .unwrap_or(-1);
    let stderr = std::fs::read_to_string(&err).unwrap();
    // ru_maxrss is in KiB on Linux.
    (
        code,
        std::fs::read(&out).unwrap(),
        stderr,
        usage.ru_maxrss as u64 * 1024,
    )
}

/// Peak memory above a tiny run of the same command, per kept number: what each number costs
/// at its peak (8 bytes in the record, and what else is held in proportion).
#[track_caller]
fn bytes_per_value(small: &[&str], large: &[&str], values: f64) -> f64 {
    let (c0, _, e0, base) = peak(small);
    let (c1, _, e1, top) = peak(large);
    assert_eq!((c0, c1), (0, 0), "{e0}\n{e1}");
    top.saturating_sub(base) as f64 / values
}

/// `simulate --format json` holds the record (8 bytes a number) and writes the document from it;
/// it once rendered every sample into a `serde_json::Value` first (about 70 bytes a number:
/// `--t-end 2300` peaked at 3.4 GB). The text is checked number for number against the CSV.
#[test]
fn simulate_json_holds_the_record_and_no_copy_of_it() {
    // 100 001 samples x 21 channels.
    let values = 100_001.0 * 21.0;
    let per = bytes_per_value(
        &["simulate", "--t-end", "0.01", "--format", "json"],
        &["simulate", "--t-end", "100", "--format", "json"],
        values,
    );
    assert!(per < 12.0, "{per} bytes per kept value");
    // The same record with --plot, whatever the format.
    let per = bytes_per_value(
        &[
            "simulate",
            "--t-end",
            "0.01",
            "--plot",
            "-",
            "-o",
            "/dev/null",
        ],
        &[
            "simulate",
            "--t-end",
            "100",
            "--plot",
            "-",
            "-o",
            "/dev/null",
        ],
        values,
    );
    assert!(per < 12.0, "{per} bytes per kept value with --plot");
    // What is written is every sample, as the CSV has it.
    let (code, json, err, _) = peak(&["simulate", "--t-end", "3", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let (code, csv, err, _) = peak(&["simulate", "--t-end", "3"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_slice(&json).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for (k, line) in csv.lines().skip(1).enumerate() {
        for (name, text) in header.iter().zip(line.split(',')) {
            let v = doc["samples"][name][k].as_f64().unwrap();
            assert_eq!(
                v + 0.0,
                text.parse::<f64>().unwrap(),
                "{name} at sample {k}"
            );
        }
    }
    assert_eq!(doc["samples"]["t"].as_array().unwrap().len(), 3001);
}

/// CSV streams: its memory does not grow with the run.
#[test]
fn simulate_csv_memory_does_not_grow_with_the_run() {
    let (c0, _, e0, short) = peak(&["simulate", "--t-end", "1", "-o", "/dev/null"]);
    let (c1, _, e1, long) = peak(&["simulate", "--t-end", "200", "-o", "/dev/null"]);
    assert_eq!((c0, c1), (0, 0), "{e0}\n{e1}");
    // 200 001 rows of 21 numbers would be 34 MB held.
    assert!(long < short + 4_000_000, "{short} -> {long} bytes");
}

/// `frf` keeps its response (16 bytes a complex number, one per channel and frequency) and
/// writes the CSV rows and JSON lists from it; the JSON once went through a `Value` (64 axles,
/// `--points 100000`: 1.8 GB) and the CSV through a table of every row.
#[test]
fn frf_json_and_csv_hold_the_response_and_no_copy_of_it() {
    let axles = axles64();
    // 20 000 frequencies x (3 + 2 x 64) channels, each a magnitude and a phase.
    let values = 20_000.0 * 131.0 * 2.0;
    for format in ["json", "csv"] {
        let per = bytes_per_value(
            &["frf", &axles, "--points", "2", "--format", format],
            &["frf", &axles, "--points", "20000", "--format", format],
            values,
        );
        assert!(per < 12.0, "{format}: {per} bytes per kept value");
    }
}

/// `ride` keeps six channels of every sample and makes one weighted copy at a time: its check
/// counts seven, and its peak stays within them.
#[test]
fn ride_stays_within_the_seven_channels_it_counts() {
    let per = bytes_per_value(
        &["ride", "--road", "step", "--length", "20", "--speed", "40"],
        &[
            "ride", "--road", "step", "--length", "4000", "--speed", "40",
        ],
        // 4000 m at 40 km/h: 360 s of samples at 1 ms, seven channels.
        360_000.0 * 7.0,
    );
    assert!(per < 10.0, "{per} bytes per counted value");
}

/// Every check is in bytes of what is kept at the peak, and names what it counted and the flags
/// to change.
#[test]
fn the_caps_are_in_bytes() {
    // 190 001 samples x 261 channels = 4.96e7 numbers = 397 MB: allowed (and measured by
    // `halfcar-bench/memory.sh`); at 192 s it is 401 MB.
    let axles = axles64();
    let err = assert_refused(
        &["simulate", &axles, "--t-end", "192", "--format", "json"],
        "192001 samples x 261 channels x 8 bytes = 401 MB: allowed is at most 400 MB",
    );
    assert!(err.contains("--format csv"), "{err}");
    // ride counts seven channels a sample: 7.2e6 samples of 7 are 403 MB (of the six it keeps,
    // 4.3e7 numbers, which the cap in values let through).
    assert_refused(
        &[
            "ride", "--road", "step", "--length", "80000", "--speed", "40",
        ],
        "x 7 channels x 8 bytes = 403 MB: allowed is at most 400 MB",
    );
}

/// A run that will take minutes is said so before it starts, with the estimate and what to
/// change: the exact method's matrix exponentials (64 axles on a random road: each of order
/// 260, several for every step a breakpoint cuts) and long fixed-step runs alike. The runs are
/// stopped once the warning is out.
#[test]
fn a_run_of_minutes_is_said_before_it_starts() {
    use std::io::{BufRead, BufReader};
    let axles = axles64();
    let warned = |args: &[&str]| -> String {
        let mut child = std::process::Command::new(crate::support::halfcar_bin())
            .args(args)
            .current_dir(crate::support::workspace_root())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("halfcar runs");
        let mut line = String::new();
        let mut err = BufReader::new(child.stderr.take().unwrap());
        let mut found = None;
        while err.read_line(&mut line).unwrap() > 0 {
            if line.contains("will take") {
                found = Some(line.clone());
                break;
            }
            line.clear();
        }
        let _ = child.kill();
        let _ = child.wait();
        found.unwrap_or_else(|| panic!("{args:?}: no warning"))
    };
    let w = warned(&[
        "simulate",
        &axles,
        "--method",
        "exact",
        "--road",
        "iso8608:C",
        "--t-end",
        "10",
        "--format",
        "summary",
    ]);
    assert!(w.contains("matrix exponentials of order 260"), "{w}");
    assert!(w.contains("use --method rk4 or dopri5"), "{w}");
    let w = warned(&[
        "simulate", &axles, "--t-end", "1e5", "--dt", "1e-3", "--format", "summary",
    ]);
    assert!(
        w.contains("100000001 steps of 64 axles") && w.contains("raise --dt"),
        "{w}"
    );
    let w = warned(&[
        "ride",
        &axles,
        "--method",
        "exact",
        "--road",
        "iso8608:C",
        "--length",
        "300",
    ]);
    assert!(
        w.contains("matrix exponentials") && w.contains("or shorten --length)"),
        "{w}"
    );
    // A short run, exact or not, says nothing of the kind.
    for args in [
        &[
            "simulate",
            "--method",
            "exact",
            "--road",
            "iso8608:C",
            "--t-end",
            "2",
            "--format",
            "summary",
        ][..],
        &["simulate", &axles, "--t-end", "1", "--format", "summary"][..],
    ] {
        let (code, _, err, _) = peak(args);
        assert_eq!(code, 0, "{err}");
        assert!(!err.contains("will take"), "{args:?}: {err}");
    }
}
