//! An output that is an input (the same file once links are followed), two outputs into one
//! file, and a report folder holding an input are refused before the run: exit 2, one line
//! naming both flags, and the input untouched.

use std::fs;
use std::path::Path;

use crate::support::{halfcar_in, workspace_root};

#[track_caller]
fn refused_in(dir: &Path, args: &[&str], needles: &[&str]) {
    let out = halfcar_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: no {n:?} in {err}");
    }
    assert!(out.stdout.is_empty());
}

/// A folder with a vehicle file, a road profile and a link to the vehicle file.
fn fixture() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::copy(workspace_root().join("vehicles/8x8.toml"), d.join("v.toml")).unwrap();
    fs::write(
        d.join("road.csv"),
        "x_m,z_m\n0,0\n10,0\n11,0.05\n500,0.05\n",
    )
    .unwrap();
    std::os::unix::fs::symlink("v.toml", d.join("alias.toml")).unwrap();
    std::os::unix::fs::symlink("v.toml", d.join("v.svg")).unwrap();
    fs::create_dir(d.join("rep")).unwrap();
    fs::copy(d.join("v.toml"), d.join("rep/v.toml")).unwrap();
    dir
}

#[test]
fn an_output_over_an_input_is_refused() {
    let dir = fixture();
    let d = dir.path();
    let before = fs::read(d.join("v.toml")).unwrap();
    let road = fs::read(d.join("road.csv")).unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["simulate", "--vehicle", "v.toml", "-o", "v.toml"],
            &["--output v.toml", "--vehicle v.toml"],
        ),
        (
            &["simulate", "--vehicle", "v.toml", "-o", "alias.toml"],
            &["--output alias.toml", "--vehicle v.toml"],
        ),
        (
            &[
                "simulate",
                "--vehicle",
                "v.toml",
                "-o",
                "./v.toml",
                "--plot",
                "v.svg",
            ],
            &["--output ./v.toml", "--vehicle v.toml"],
        ),
        (
            &["simulate", "--vehicle", "v.toml", "--plot", "v.svg"],
            &["--plot v.svg", "--vehicle v.toml"],
        ),
        (
            &["simulate", "--road", "csv:road.csv", "-o", "road.csv"],
            &["--output road.csv", "--road csv:road.csv"],
        ),
        (
            &["frf", "--vehicle", "v.toml", "-o", "v.toml"],
            &["--output v.toml", "--vehicle v.toml"],
        ),
        (
            &["frf", "--vehicle", "alias.toml", "--plot", "v.svg"],
            &["--plot v.svg", "--vehicle alias.toml"],
        ),
    ];
    for (args, needles) in cases {
        refused_in(d, args, needles);
    }
    assert_eq!(fs::read(d.join("v.toml")).unwrap(), before);
    assert_eq!(fs::read(d.join("road.csv")).unwrap(), road);
}

#[test]
fn two_outputs_into_one_file_are_refused() {
    let dir = fixture();
    let d = dir.path();
    refused_in(
        d,
        &["simulate", "-o", "run.svg", "--plot", "run.svg"],
        &["--plot run.svg", "--output run.svg"],
    );
    refused_in(
        d,
        &["frf", "-o", "x/../bode.svg", "--plot", "bode.svg"],
        &["--plot bode.svg", "--output x/../bode.svg"],
    );
    // Stdout twice: the CSV (no -o) and the plot.
    refused_in(
        d,
        &["simulate", "--plot", "-"],
        &["--plot -", "--output (stdout)"],
    );
    assert!(!d.join("run.svg").exists() && !d.join("bode.svg").exists());
}

#[test]
fn a_report_folder_holding_an_input_is_refused() {
    let dir = fixture();
    let d = dir.path();
    fs::write(d.join("rep/.halfcar-output"), "halfcar modes\n").unwrap();
    for command in ["modes", "ride-limit", "optimise"] {
        refused_in(
            d,
            &[command, "--vehicle", "rep/v.toml", "--out", "rep"],
            &["--vehicle rep/v.toml", "--out rep"],
        );
    }
    fs::copy(d.join("road.csv"), d.join("rep/road.csv")).unwrap();
    refused_in(
        d,
        &[
            "ride",
            "--road",
            "csv:rep/road.csv",
            "--out",
            "rep",
            "--force",
        ],
        &["--road csv:rep/road.csv", "--out rep"],
    );
    assert!(d.join("rep/v.toml").exists() && d.join("rep/road.csv").exists());
}
