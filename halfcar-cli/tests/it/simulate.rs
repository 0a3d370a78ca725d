//! `halfcar simulate` end to end: the binary, its outputs and its refusals.

use crate::support::{assert_refused, halfcar, halfcar_ok};

#[test]
fn csv_starts_with_t_bounce_pitch_and_ends_on_the_step() {
    let csv = halfcar_ok(&["simulate", "--vehicle", "8x8", "--speed", "40"]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..3], &["t", "bounce", "pitch"]);
    assert_eq!(header.len(), 5 + 4 * 4);
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(last[0], 10.0);
    assert!((last[1] - 0.1).abs() < 1e-6 && last[2].abs() < 1e-6);
    assert_eq!(csv.lines().count(), 10_002);
}

/// The metrics of a `--format json` run, as (name, max, min, rms, last).
fn metrics(args: &[&str]) -> Vec<(String, [f64; 4])> {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&halfcar_ok(&all)).unwrap();
    v["metrics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let f = |k: &str| m[k].as_f64().unwrap();
            (
                m["name"].as_str().unwrap().to_string(),
                [f("max"), f("min"), f("rms"), f("last")],
            )
        })
        .collect()
}

fn assert_same_metrics(a: &[(String, [f64; 4])], b: &[(String, [f64; 4])], what: &str) {
    assert_eq!(a.len(), b.len());
    for ((na, va), (nb, vb)) in a.iter().zip(b) {
        assert_eq!(na, nb);
        let scale = va[0].abs().max(va[1].abs()).max(1e-30);
        for (x, y) in va.iter().zip(vb) {
            assert!((x - y).abs() <= 1e-10 * scale, "{what} {na}: {x} vs {y}");
        }
    }
}

#[test]
fn generated_and_runtime_presets_give_the_same_response() {
    for v in ["4x4", "6x6", "8x8"] {
        let a = metrics(&["simulate", "--vehicle", v, "--t-end", "4"]);
        let b = metrics(&[
            "simulate",
            "--vehicle",
            v,
            "--model",
            "runtime",
            "--t-end",
            "4",
        ]);
        assert_same_metrics(&a, &b, v);
    }
}

#[test]
fn vehicle_files_match_the_presets() {
    let a = metrics(&["simulate", "--vehicle", "vehicles/6x6.toml", "--t-end", "4"]);
    let b = metrics(&["simulate", "--vehicle", "6x6", "--t-end", "4"]);
    assert_same_metrics(&a, &b, "6x6.toml");
}

#[test]
fn json_carries_metrics_and_samples() {
    let json = halfcar_ok(&[
        "simulate",
        "--vehicle",
        "4x4",
        "--t-end",
        "2",
        "--format",
        "json",
        "--method",
        "exact",
    ]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["samples"]["t"].as_array().unwrap().len(), 2001);
    assert_eq!(v["method"], "exact");
    let bounce = v["metrics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "bounce")
        .unwrap();
    assert!(bounce["max"].as_f64().unwrap() > 0.1);
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["simulate", "--speed", "0"], "--speed"),
        (&["simulate", "--speed", "nan"], "--speed"),
        (&["simulate", "--speed", "-10"], "--speed"),
        (&["simulate", "--dt", "0"], "--dt"),
        (&["simulate", "--dt", "2", "--t-end", "1"], "--dt"),
        (&["simulate", "--dt", "0.05"], "stability limit"),
        (&["simulate", "--axles=2.38,2.38"], "repeats"),
        (&["simulate", "--axles=-1,1"], "strictly decreasing"),
        (&["simulate", "--axles=1"], "allowed is 2 to 64"),
        (&["simulate", "--vehicle", "9x9"], "--vehicle"),
        (&["simulate", "--vehicle", "missing.toml"], "cannot read"),
        (&["simulate", "--road", "volcano"], "--road"),
        (
            &["simulate", "--road", "bump", "--method", "exact"],
            "piecewise-linear",
        ),
        (&["simulate", "--plot", "x.pdf"], "--plot"),
    ];
    for (args, needle) in cases {
        assert_refused(args, needle);
    }
}

#[test]
fn output_files_are_written_whole() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let svg = dir.path().join("run.svg");
    let out = halfcar(&[
        "simulate",
        "--t-end",
        "3",
        "-o",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 3002);
    let doc = std::fs::read_to_string(&svg).unwrap();
    assert!(doc.starts_with("<svg") && doc.contains("Bounce") && doc.contains("Pitch"));
    // Only the two results: no temporary file is left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}
