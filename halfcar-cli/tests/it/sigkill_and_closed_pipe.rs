//! Nothing is lost: a run killed at any moment (SIGKILL: no destructor, no handler runs) leaves
//! each output as it was before or as a complete new one, never a truncated one; a report folder
//! likewise; and a reader that closes the pipe early (`halfcar simulate | head`) ends the run
//! quietly with status 0.
//!
//! A kill does leave the temporary file it was writing (`.halfcar-*`, hidden, beside the
//! output): nothing can remove it once the process is gone. The tests allow exactly that.

use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{halfcar_bin, owned};

/// Visible entries of `dir` (hidden `.halfcar-*` temporaries aside), sorted.
fn visible(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with(".halfcar-"))
        .collect();
    names.sort();
    names
}

/// Whether a `.halfcar-*` temporary is in `dir` (a write was under way).
fn temporaries(dir: &Path) -> usize {
    std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with(".halfcar-")
        })
        .count()
}

/// Runs `halfcar args` in `dir` to the end; returns its wall time (the faster of two runs, the
/// binary built beforehand).
fn complete(dir: &Path, args: &[String]) -> Duration {
    halfcar_bin();
    once(dir, args).min(once(dir, args))
}

fn once(dir: &Path, args: &[String]) -> Duration {
    let start = Instant::now();
    let out = Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    start.elapsed()
}

/// Starts `halfcar args` in `dir` and SIGKILLs it after `delay` (if it is still running).
/// Returns whether it was still running when killed.
fn kill_after(dir: &Path, args: &[String], delay: Duration) -> bool {
    let mut child = Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(delay);
    let running = child.try_wait().unwrap().is_none();
    let _ = child.kill();
    child.wait().unwrap();
    running
}

/// Starts `halfcar args` in `dir`, waits until a `.halfcar-*` temporary there holds at least
/// `bytes`, and SIGKILLs it: a kill in the middle of a write. Returns whether that moment came
/// (the run may finish first).
fn kill_mid_write(dir: &Path, args: &[String], bytes: u64) -> bool {
    let mut child = Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(120);
    let mut hit = false;
    while Instant::now() < deadline && child.try_wait().unwrap().is_none() {
        let growing = std::fs::read_dir(dir).unwrap().any(|e| {
            let e = e.unwrap();
            e.file_name().to_string_lossy().starts_with(".halfcar-")
                && e.metadata().map(|m| m.len() >= bytes).unwrap_or(false)
        });
        if growing {
            hit = true;
            break;
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    let _ = child.kill();
    child.wait().unwrap();
    hit
}

/// Kill delays spread over 0 .. 1.3 × `full`, some at the very start.
fn delays(full: Duration, n: u32) -> Vec<Duration> {
    (0..n)
        .map(|k| full.mul_f64(1.3 * f64::from(k) / f64::from(n)))
        .collect()
}

/// For each file in `outputs`: present with its old bytes before the run, then killed at many
/// moments: afterwards every output holds its old bytes or the complete new ones.
fn old_or_new(args: &[&str], outputs: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = owned(args);
    let full = complete(d, &args);
    let new: Vec<Vec<u8>> = outputs
        .iter()
        .map(|o| std::fs::read(d.join(o)).unwrap())
        .collect();
    let old = |k: usize| format!("old contents of {}\n", outputs[k]).into_bytes();
    let (mut killed_running, mut mid_write) = (0, 0);
    for delay in delays(full, 16) {
        for (k, o) in outputs.iter().enumerate() {
            std::fs::write(d.join(o), old(k)).unwrap();
        }
        let before = temporaries(d);
        if kill_after(d, &args, delay) {
            killed_running += 1;
        }
        if temporaries(d) > before {
            mid_write += 1;
        }
        for (k, o) in outputs.iter().enumerate() {
            let now = std::fs::read(d.join(o)).unwrap();
            assert!(
                now == old(k) || now == new[k],
                "{o} after a kill at {delay:?} (full run {full:?}): {} bytes, neither the old {} nor the new {}",
                now.len(),
                old(k).len(),
                new[k].len()
            );
        }
        let mut want: Vec<String> = outputs.iter().map(|o| o.to_string()).collect();
        want.sort();
        assert_eq!(visible(d), want, "only the outputs are visible");
    }
    assert!(
        killed_running >= 4,
        "{args:?}: only {killed_running} kills landed while running (full run {full:?})"
    );
    // Kills in the middle of writing the first output, at several fill levels.
    let size = new[0].len() as u64;
    for share in [0.0, 0.1, 0.3, 0.5, 0.7, 0.9] {
        for (k, o) in outputs.iter().enumerate() {
            std::fs::write(d.join(o), old(k)).unwrap();
        }
        if kill_mid_write(d, &args, (share * size as f64) as u64) {
            mid_write += 1;
        }
        for (k, o) in outputs.iter().enumerate() {
            let now = std::fs::read(d.join(o)).unwrap();
            assert!(
                now == old(k) || now == new[k],
                "{o} after a kill with {share} of it written: {} bytes",
                now.len()
            );
        }
    }
    assert!(
        mid_write >= 1,
        "{args:?}: no kill landed in the middle of a write"
    );
}

#[test]
fn a_killed_csv_run_leaves_the_old_file_or_the_new_one() {
    old_or_new(
        &[
            "simulate",
            "--vehicle",
            "8x8",
            "--t-end",
            "60",
            "-o",
            "run.csv",
        ],
        &["run.csv"],
    );
}

#[test]
fn a_killed_run_leaves_each_of_its_files_old_or_new() {
    old_or_new(
        &[
            "simulate",
            "--vehicle",
            "6x6",
            "--t-end",
            "20",
            "--format",
            "json",
            "-o",
            "run.json",
            "--plot",
            "run.svg",
        ],
        &["run.json", "run.svg"],
    );
}

/// `halfcar paper --out DIR` replaces DIR as a whole: killed at any moment, DIR is the old
/// folder or the complete new one.
#[test]
fn a_killed_report_leaves_the_old_folder_or_the_new_one() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = owned(&["paper", "--out", "report", "--no-png", "--sweep-step", "30"]);
    let full = complete(d, &args);
    let report = d.join("report");
    let read_all = |p: &Path| -> Vec<(String, Vec<u8>)> {
        let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(p)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect();
        v.sort();
        v
    };
    let new = read_all(&report);
    assert!(new.len() >= 8, "the report has its files");
    // The old report is one halfcar wrote (its marker file), so it may be replaced.
    let old = vec![
        (".halfcar-output".to_string(), b"halfcar paper\n".to_vec()),
        ("old.txt".to_string(), b"the old report\n".to_vec()),
    ];
    let mut killed_running = 0;
    for delay in delays(full, 12) {
        let _ = std::fs::remove_dir_all(&report);
        std::fs::create_dir(&report).unwrap();
        for (name, bytes) in &old {
            std::fs::write(report.join(name), bytes).unwrap();
        }
        if kill_after(d, &args, delay) {
            killed_running += 1;
        }
        let now = read_all(&report);
        assert!(
            now == old || now == new,
            "report after a kill at {delay:?} (full run {full:?}): {:?}",
            now.iter().map(|(n, b)| (n, b.len())).collect::<Vec<_>>()
        );
    }
    assert!(
        killed_running >= 3,
        "only {killed_running} kills landed while running"
    );
}

/// Reads one line of `halfcar args` and closes the pipe: the run ends at once, status 0, and
/// says nothing (no "Broken pipe", no panic).
fn closes_quietly(args: &[&str], deadline: Duration) {
    let mut child = Command::new(halfcar_bin())
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .env("RUST_BACKTRACE", "1")
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(!first.is_empty(), "{args:?}: no output");
    // The reader is gone (dropped above); the writer meets a broken pipe on its next write. The
    // whole run would take far longer than the deadline, so one that went on writing (ignoring
    // EPIPE) is still running then: killed, and reported.
    let mut stderr = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        let mut err = String::new();
        let _ = stderr.read_to_string(&mut err);
        err
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if start.elapsed() > deadline {
            let _ = child.kill();
            child.wait().unwrap();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let err = err_reader.join().unwrap();
    let Some(status) = status else {
        panic!(
            "{args:?}: went on after the pipe closed (killed after {deadline:?}), stderr: {err}"
        );
    };
    assert_eq!(
        status.code(),
        Some(0),
        "{args:?}: {status:?}, stderr: {err}"
    );
    assert!(err.is_empty(), "{args:?}: said {err:?}");
    assert!(
        start.elapsed() < deadline,
        "{args:?}: went on after the pipe closed"
    );
}

#[test]
fn a_reader_that_stops_early_ends_the_run_quietly() {
    // Far more output than a pipe holds (GB), so the writer does meet the closed pipe. Run to the
    // end, even without writing, these take 13 to 17 s here; stopping at the broken pipe, about
    // 2 s (the binary goes on for a fraction of the run after the pipe closes): an 8 s deadline
    // tells the two apart.
    let short = Duration::from_secs(8);
    closes_quietly(&["simulate", "--t-end", "10000"], short);
    closes_quietly(
        &["simulate", "--t-end", "10000", "--method", "dopri5"],
        short,
    );
    // JSON holds every sample before writing (at most 400 MB of them), so the run cannot be made
    // much longer than its writing: this one only checks the status and the silence.
    closes_quietly(
        &["simulate", "--t-end", "50", "--format", "json"],
        Duration::from_secs(20),
    );
}

/// The same through a shell, as users write it: `halfcar simulate | head -n 3`.
#[test]
fn piping_into_head_exits_zero() {
    let Ok(bash) = which("bash") else {
        return; // no bash on this machine: the direct test above covers the behaviour
    };
    let script =
        r#""$0" simulate --t-end 100 | head -n 3 >/dev/null; echo "status ${PIPESTATUS[0]}""#;
    let out = Command::new(bash)
        .args(["-c", script])
        .arg(halfcar_bin())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        stdout.trim(),
        "status 0",
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn which(name: &str) -> Result<std::path::PathBuf, ()> {
    std::env::var_os("PATH")
        .and_then(|paths| {
            std::env::split_paths(&paths)
                .map(|p| p.join(name))
                .find(|p| p.is_file())
        })
        .ok_or(())
}
