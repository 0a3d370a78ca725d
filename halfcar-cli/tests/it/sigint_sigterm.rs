//! SIGINT and SIGTERM stop a run, remove what it was writing (the temporary beside `-o FILE`,
//! the staging folder beside `--out DIR`), leave the old output as it was, and exit 130.

use std::fs;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{debris, halfcar_bin};

fn start(dir: &Path, args: &[&str]) -> Child {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("halfcar starts")
}

/// Waits until `dir` holds a `.halfcar-*` temporary or staging folder (the run is writing), or
/// the child ends; returns whether the temporary showed up.
fn wait_for_debris(child: &mut Child, dir: &Path, deadline: Duration) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < deadline {
        if !debris(dir).is_empty() {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    false
}

fn signal(child: &Child, sig: libc::c_int) {
    // SAFETY: the pid is our own child's, still unreaped.
    assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, sig) }, 0);
}

/// The exit code and stderr of `child`, which must end within 20 s.
fn finish(mut child: Child) -> (Option<i32>, String) {
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            use std::io::Read;
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut err)
                .unwrap();
            return (status.code(), err);
        }
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "no exit after the signal"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn interrupted_csv(sig: libc::c_int) {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("run.csv"), "old\n").unwrap();
    // Hours of output: the run is surely still writing when the signal comes.
    let mut child = start(d, &["simulate", "--t-end", "1e6", "-o", "run.csv"]);
    assert!(
        wait_for_debris(&mut child, d, Duration::from_secs(20)),
        "no temporary appeared"
    );
    std::thread::sleep(Duration::from_millis(50));
    signal(&child, sig);
    let (code, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    // Hours of output are said so before they start (the warning of a long run), and nothing
    // else is.
    assert_eq!(
        crate::support::not_warnings(err.as_bytes()),
        "halfcar: interrupted\n"
    );
    assert!(
        err.lines().count() == 1 || err.contains("will take about"),
        "{err}"
    );
    assert_eq!(fs::read_to_string(d.join("run.csv")).unwrap(), "old\n");
    assert!(debris(d).is_empty(), "left behind: {:?}", debris(d));
}

#[test]
fn sigint_during_a_file_output_removes_its_temporary() {
    interrupted_csv(libc::SIGINT);
}

#[test]
fn sigterm_during_a_file_output_removes_its_temporary() {
    interrupted_csv(libc::SIGTERM);
}

/// Stdout is a stream: what was written stays written, and the run still stops with 130.
#[test]
fn sigint_during_a_stream_to_stdout_stops_it() {
    let dir = tempfile::tempdir().unwrap();
    let child = Command::new(halfcar_bin())
        .args(["simulate", "--t-end", "1e6"])
        .stdout(Stdio::from(
            fs::File::create(dir.path().join("out.csv")).unwrap(),
        ))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while fs::metadata(dir.path().join("out.csv")).unwrap().len() < 100_000 {
        assert!(t0.elapsed() < Duration::from_secs(20), "no output");
        std::thread::sleep(Duration::from_millis(2));
    }
    signal(&child, libc::SIGINT);
    let (code, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
}

/// The optimiser notices at its next iteration; nothing is written.
#[test]
fn sigint_stops_the_optimiser() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut child = start(
        d,
        &["optimise", "--t-end", "60", "--starts", "8", "--out", "opt"],
    );
    std::thread::sleep(Duration::from_millis(700));
    assert!(child.try_wait().unwrap().is_none(), "the run is long");
    signal(&child, libc::SIGINT);
    let (code, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    assert!(!d.join("opt").exists());
    assert!(debris(d).is_empty(), "{:?}", debris(d));
}

/// A signal while a report folder is being filled removes the staging folder and leaves the
/// old report. The moment is caught by watching for the staging folder, which exists only while
/// the figures are written; a run that ends first is tried again.
#[test]
fn sigint_while_a_report_folder_fills_removes_the_staging_folder() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("rep")).unwrap();
    fs::write(d.join("rep/.halfcar-output"), "from before\n").unwrap();
    fs::write(d.join("rep/old.txt"), "old report\n").unwrap();
    let mut caught = 0;
    for _ in 0..6 {
        // PNG figures are the slow part of filling the folder.
        let mut child = start(d, &["paper", "--out", "rep", "--sweep-step", "40"]);
        if !wait_for_debris(&mut child, d, Duration::from_secs(60)) {
            let _ = finish(child);
            continue;
        }
        signal(&child, libc::SIGINT);
        let (code, err) = finish(child);
        if code == Some(0) {
            // It was already swapping the folders in: the new report is whole.
            assert!(d.join("rep/index.html").exists());
            break;
        }
        assert_eq!(code, Some(130), "{err}");
        caught += 1;
        assert_eq!(
            fs::read_to_string(d.join("rep/old.txt")).unwrap(),
            "old report\n"
        );
        assert!(debris(d).is_empty(), "left behind: {:?}", debris(d));
        if caught >= 2 {
            break;
        }
    }
    assert!(caught >= 1, "no signal landed while the folder was filled");
}

/// A signal given twice (`timeout -s INT`, a supervisor signalling the process group, a user
/// pressing Ctrl-C again) takes the exit-at-once path; the temporary beside the output is
/// removed there too, whichever of SIGINT and SIGTERM come, and the old file stays as it was.
#[test]
fn a_second_signal_ends_the_run_at_once_and_leaves_no_temporary() {
    for (first, second) in [
        (libc::SIGINT, libc::SIGINT),
        (libc::SIGTERM, libc::SIGTERM),
        (libc::SIGINT, libc::SIGTERM),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        fs::write(d.join("run.csv"), "old\n").unwrap();
        let mut child = start(d, &["simulate", "--t-end", "1e6", "-o", "run.csv"]);
        assert!(
            wait_for_debris(&mut child, d, Duration::from_secs(20)),
            "no temporary appeared"
        );
        std::thread::sleep(Duration::from_millis(50));
        signal(&child, first);
        signal(&child, second);
        let (code, err) = finish(child);
        assert_eq!(code, Some(130), "{err}");
        assert_eq!(fs::read_to_string(d.join("run.csv")).unwrap(), "old\n");
        assert!(debris(d).is_empty(), "left behind: {:?}", debris(d));
    }
}

/// The folders made for an output that did not exist are removed again when the run does not
/// put the output in place (it fails, or is interrupted), and kept when it does; a folder that
/// existed before stays in every case.
#[test]
fn folders_made_for_an_output_are_removed_when_the_run_fails() {
    use crate::support::halfcar_ok;
    for args in [
        &[
            "simulate",
            "--road",
            "step:h=1e303",
            "-o",
            "new/a/b/out.csv",
        ][..],
        &[
            "simulate",
            "--road",
            "step:h=1e303",
            "--plot",
            "new/a/p.svg",
        ][..],
        &["ride", "--road", "step:h=1e303", "--out", "new/a/rep"][..],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        fs::create_dir(d.join("old")).unwrap();
        let out = Command::new(halfcar_bin())
            .args(args)
            .current_dir(d)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(1),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!d.join("new").exists(), "{args:?} left its folders");
        assert!(d.join("old").is_dir());
    }
    // Interrupted while writing: the same.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut child = start(d, &["simulate", "--t-end", "1e6", "-o", "new/a/b/run.csv"]);
    let t0 = Instant::now();
    while !d.join("new/a/b").is_dir() || debris(&d.join("new/a/b")).is_empty() {
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "no temporary appeared"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended");
        std::thread::sleep(Duration::from_millis(1));
    }
    signal(&child, libc::SIGINT);
    let (code, err) = finish(child);
    assert_eq!(code, Some(130), "{err}");
    assert!(
        !d.join("new").exists(),
        "the interrupted run left its folders"
    );
    // A run that succeeds keeps them.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    halfcar_ok(&[
        "simulate",
        "--t-end",
        "0.1",
        "-o",
        &format!("{d}/new/a/b/out.csv"),
    ]);
    assert!(dir.path().join("new/a/b/out.csv").is_file());
}
