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
    assert_eq!(err, "halfcar: interrupted\n");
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
