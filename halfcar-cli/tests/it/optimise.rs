//! `halfcar optimise` end to end: the JSON report, exit codes and the report folder.

use crate::support::{assert_refused, halfcar, halfcar_ok};

/// `halfcar optimise` through the binary, on the short horizon of the library tests.
/// `optimise` on the 4x4 over a short run, then `extra`.
fn cli_args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "optimise",
        "--vehicle",
        "4x4",
        "--t-end",
        "4",
        "--dt",
        "2e-3",
    ];
    args.extend_from_slice(extra);
    args
}

fn cli(extra: &[&str]) -> std::process::Output {
    halfcar(&cli_args(extra))
}

/// [`cli`], which must succeed: its stdout.
fn cli_ok(extra: &[&str]) -> String {
    halfcar_ok(&cli_args(extra))
}

#[test]
fn cli_json_report_and_exit_codes() {
    let out = cli_ok(&[
        "--speed",
        "40",
        "--objective",
        "bounce",
        "--c-min",
        "5000",
        "--c-max",
        "80000",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["damping"].as_array().unwrap().len(), 2);
    assert!(v["peak"].as_f64().unwrap() <= v["initial_peak"].as_f64().unwrap());
    assert_eq!(v["per_speed"][0]["speed_kmh"], 40.0);
    assert!(v["stop_reason"].as_str().unwrap().starts_with("small"));
    // Infeasible: the report still comes out, the exit status is 1, stderr names the limit.
    let out = cli(&["--max-travel", "0.001", "--starts", "1", "--format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["feasible"], false);
    assert_eq!(v["constraints"][0]["name"], "max-travel");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("halfcar: infeasible: --max-travel 0.001"),
        "{err}"
    );
    // Bad flags: one line, exit 2.
    for (flags, start) in [
        (
            &["--c-min", "90000"][..],
            "halfcar: --c-min = 90000: allowed range is < c-max",
        ),
        (&["--groups", "1,1,2"][..], "halfcar: --groups = 1,1,2"),
        (
            &["--objective", "roll"][..],
            "halfcar: invalid value 'roll' for '--objective",
        ),
        (&["--speeds", "10,0"][..], "halfcar: --speeds"),
    ] {
        let err = assert_refused(&cli_args(flags), start);
        assert!(err.starts_with(start), "{flags:?}: {err}");
    }
}

#[test]
fn markdown_says_when_the_vehicle_lies_outside_the_box_or_a_limit_cannot_be_met() {
    // The 4x4's own 28000 N·s/m lies above a box ending at 20000.
    let md = cli_ok(&["--c-min", "5000", "--c-max", "20000", "--starts", "1"]);
    assert!(md.starts_with("# Damping optimisation: 4x4\n"), "{md}");
    assert!(
        md.contains("The vehicle's own damping lies outside [5000, 20000] N·s/m"),
        "{md}"
    );
    assert!(md.contains("| 1 | 2.38 | 28000 |"), "{md}");
    let out = cli(&["--max-travel", "0.001", "--starts", "1"]);
    assert_eq!(out.status.code(), Some(1));
    let md = String::from_utf8(out.stdout).unwrap();
    assert!(
        md.contains("**Infeasible: max-travel = 0.001 m cannot be met**"),
        "{md}"
    );
    assert!(
        md.contains("| max-travel | 0.001 |") && md.contains("| **no** |"),
        "{md}"
    );
}

#[test]
fn cli_out_dir_has_the_report_and_its_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("opt");
    let out = cli_ok(&[
        "--speeds",
        "10,60",
        "--starts",
        "2",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(out.is_empty(), "{out}");
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(md.starts_with("# Damping optimisation: 4x4"));
    for part in [
        "| axle | position (m) | before | after |",
        "## Trade-off",
        "![Response before and after](response.svg)",
    ] {
        assert!(md.contains(part), "{part}");
    }
    for (svg, words) in [
        ("history.svg", ["trust radius", "accepted step"]),
        ("response.svg", ["before", "after"]),
    ] {
        let text = std::fs::read_to_string(out_dir.join(svg)).unwrap();
        assert!(text.starts_with("<svg"), "{svg}");
        assert!(words.iter().all(|w| text.contains(w)), "{svg}");
    }
}

/// `optimise` of the 4x4 on a class C random road at 60 km/h (a short road: 600 m), then `extra`.
fn rms_args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "optimise",
        "--vehicle",
        "4x4",
        "--road",
        "iso8608:C,length=600",
        "--speed",
        "60",
    ];
    args.extend_from_slice(extra);
    args
}

#[test]
fn rms_objectives_give_their_json_contract_and_a_verified_optimum() {
    let out = halfcar_ok(&rms_args(&[
        "--objective",
        "accel_wk_rms=1,tyre_load_rms=1e-4",
        "--max-travel-rms",
        "0.02",
        "--max-tyre-load-ratio",
        "0.3",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "damping",
        "value",
        "initial_value",
        "objective",
        "per_speed",
        "constraints",
        "verified",
        "iterations",
        "stop_reason",
        "starts",
        "per_start",
    ] {
        assert!(v.get(key).is_some(), "no {key} in {out}");
    }
    assert_eq!(v["objective"], "accel_wk_rms=1,tyre_load_rms=0.0001");
    assert!(v["value"].as_f64().unwrap() <= v["initial_value"].as_f64().unwrap());
    assert_eq!(v["per_speed"][0]["speed_kmh"], 60.0);
    let c = &v["constraints"];
    assert_eq!(
        (c[0]["name"].as_str(), c[1]["name"].as_str()),
        (Some("max-travel-rms"), Some("max-tyre-load-ratio"))
    );
    assert!(
        c.as_array()
            .unwrap()
            .iter()
            .all(|c| c["holds"] == true && c["value"].as_f64() <= c["limit"].as_f64())
    );
    // The record of the same road agrees with the frequency domain within its spread.
    let (td, fd, spread) = (
        v["verified"]["time_domain"].as_f64().unwrap(),
        v["value"].as_f64().unwrap(),
        v["verified"]["spread"].as_f64().unwrap(),
    );
    assert!(
        spread > 0.0 && (td - fd).abs() <= 3.0 * spread,
        "{td} vs {fd} ± {spread}"
    );
    // The default objective on a random road is accel_wk_rms; the markdown names it.
    let md = halfcar_ok(&rms_args(&["--starts", "1"]));
    assert!(
        md.contains("accel_wk_rms") && md.contains("Verified on a simulated record"),
        "{md}"
    );
}

#[test]
fn mean_over_speeds_is_between_the_speeds() {
    let out = halfcar_ok(&[
        "optimise",
        "--vehicle",
        "4x4",
        "--road",
        "iso8608:C,length=1200",
        "--speeds",
        "40,80",
        "--over",
        "mean",
        "--starts",
        "2",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let per: Vec<f64> = v["per_speed"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    let mean = v["value"].as_f64().unwrap();
    assert!(
        (mean - (per[0] + per[1]) / 2.0).abs() < 1e-12 * mean,
        "{mean} {per:?}"
    );
}

#[test]
fn peak_objectives_run_on_any_deterministic_road() {
    let out = halfcar_ok(&cli_args(&[
        "--road",
        "bump:h=0.05,length=1,t=0.5",
        "--starts",
        "1",
        "--format",
        "json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // A 5 cm bump lifts the hull by a few centimetres at most, not the 10 cm step's ~13.
    let peak = v["peak"].as_f64().unwrap();
    assert!(peak > 0.005 && peak < 0.08, "{peak}");
    assert!(peak <= v["initial_peak"].as_f64().unwrap());
}

#[test]
fn road_and_rms_flags_are_refused_where_they_mean_nothing() {
    for (extra, needle) in [
        (&["--max-travel-rms", "0"][..], "--max-travel-rms = 0"),
        (&["--max-travel-rms", "-1"][..], "--max-travel-rms = -1"),
        (
            &["--max-tyre-load-rms", "nan"][..],
            "--max-tyre-load-rms = NaN",
        ),
        (
            &["--max-tyre-load-ratio", "inf"][..],
            "--max-tyre-load-ratio = inf",
        ),
        (
            &["--objective", "bounce"][..],
            "peaks need an obstacle or profile road",
        ),
        (
            &["--max-travel", "0.1"][..],
            "--max-travel = 0.1: allowed is not with an RMS objective",
        ),
        (
            &["--front", "accel_wk_rms,roll"][..],
            "--front accel_wk_rms,roll: allowed is two different RMS objectives",
        ),
        (
            &["--front", "accel_wk_rms,bounce"][..],
            "allowed is two different RMS objectives",
        ),
        (
            &["--front", "accel_wk_rms,accel_wk_rms"][..],
            "allowed is two different RMS objectives",
        ),
        (
            &["--front", "accel_wk_rms,tyre_load_rms", "--points", "1"][..],
            "--points 1: allowed is 2 to 200",
        ),
        (
            &["--front", "accel_wk_rms,tyre_load_rms", "--points", "0"][..],
            "--points 0: allowed is 2 to 200",
        ),
        (
            &[
                "--front",
                "accel_wk_rms,tyre_load_rms",
                "--points",
                "100000",
            ][..],
            "--points 100000: allowed is 2 to 200",
        ),
        (&["--over", "median"][..], "worst or mean"),
        (
            &["--seat", "inf"][..],
            "'--seat <M>': inf: allowed is a seat position in m",
        ),
    ] {
        assert_refused(&rms_args(extra), needle);
    }
    // RMS objectives and --front need a random road; --over mean needs an RMS objective.
    assert_refused(
        &cli_args(&["--objective", "accel_wk_rms"]),
        "the _rms objectives need a random road",
    );
    assert_refused(
        &cli_args(&[
            "--road",
            "bump:h=0.05,length=1",
            "--objective",
            "travel_rms",
        ]),
        "the _rms objectives need a random road",
    );
    assert_refused(
        &cli_args(&["--front", "accel_wk_rms,tyre_load_rms"]),
        "allowed only on a random road",
    );
    assert_refused(&cli_args(&["--over", "mean"]), "--over = mean");
    assert_refused(
        &cli_args(&["--max-travel-rms", "0.02"]),
        "only with an RMS objective",
    );
    assert_refused(&cli_args(&["--road", "nowhere"]), "--road");
}

#[test]
fn the_front_is_feasible_non_dominated_and_spans_the_two_optima() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("front");
    let out = halfcar_ok(&rms_args(&[
        "--front",
        "accel_wk_rms,tyre_load_rms",
        "--points",
        "9",
        "--format",
        "json",
        "--out",
        out_dir.to_str().unwrap(),
    ]));
    assert!(out.is_empty());
    let text = std::fs::read_to_string(out_dir.join("report.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let pts: Vec<(f64, f64)> = v["front"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            assert_eq!(p["damping"].as_array().unwrap().len(), 2);
            let o = &p["objectives"];
            let a = o["accel_wk_rms"].as_f64().unwrap();
            // Each point on the road's record: the first objective within 3 spreads of its
            // frequency-domain value (exit 0 says every point agreed).
            let checked = &p["verified"];
            let (td, spread) = (
                checked["time_domain"].as_f64().unwrap(),
                checked["spread"].as_f64().unwrap(),
            );
            assert!(spread > 0.0 && (td - a).abs() <= 3.0 * spread, "{checked}");
            assert_eq!(checked["agrees"], true);
            (a, o["tyre_load_rms"].as_f64().unwrap())
        })
        .collect();
    assert!(pts.len() >= 5, "{pts:?}");
    for (i, a) in pts.iter().enumerate() {
        for (j, b) in pts.iter().enumerate() {
            let dominates = b.0 <= a.0 && b.1 <= a.1 && (b.0 < a.0 || b.1 < a.1);
            assert!(i == j || !dominates, "{b:?} dominates {a:?}");
        }
    }
    // The comfort end is the accel_wk_rms optimum of a plain run.
    let single = halfcar_ok(&rms_args(&[
        "--objective",
        "accel_wk_rms",
        "--format",
        "json",
    ]));
    let s: serde_json::Value = serde_json::from_str(&single).unwrap();
    let best = s["value"].as_f64().unwrap();
    assert!(
        (pts[0].0 - best).abs() <= 1e-4 * best,
        "{} vs {best}",
        pts[0].0
    );
    let csv = std::fs::read_to_string(out_dir.join("front.csv")).unwrap();
    assert_eq!(csv.lines().count(), pts.len() + 1, "{csv}");
    assert!(
        csv.starts_with("c1_ns_per_m,c2_ns_per_m,accel_wk_rms_m_per_s2,tyre_load_rms_N,accel_wk_rms_m_per_s2_record,accel_wk_rms_m_per_s2_record_spread\n"),
        "{csv}"
    );
    // Each point's comfort from its simulated record lies within 3 spreads of the frequency
    // domain's (the check that exits 1 otherwise).
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (value, record, spread) = (v[2], v[4], v[5]);
        assert!(
            spread > 0.0 && (record - value).abs() <= 3.0 * spread,
            "{line}"
        );
    }
    // Read as XML: the SVG writer may escape the apostrophe.
    let svg = std::fs::read_to_string(out_dir.join("front.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert!(
        doc.descendants()
            .any(|n| n.text().map(str::trim) == Some("the vehicle's damping"))
    );
}

/// A road the run ends before is refused for every kind of obstacle, placed by time or by
/// distance, before the optimiser runs: its response is 0 (the report said "Peak 0 -> 0" with
/// exit 0). The same roads within the run are optimised, and the report names the road driven
/// (it said "after the paper's step" whatever the road), in markdown and as the JSON's `road`.
#[test]
fn a_road_the_run_does_not_reach_is_refused_and_the_one_driven_is_named() {
    let args = |extra: &[&'static str]| {
        let mut a = vec!["optimise", "--vehicle", "4x4", "--dt", "2e-3"];
        a.extend_from_slice(extra);
        a
    };
    for road in [
        "step:t=3",
        "ramp:h=0.05,length=2,t=3",
        "bump:h=0.05,length=1,x=40",
        "cosine:h=0.05,length=1,t=3",
        "halfround:h=0.05,t=3",
        "pothole:depth=0.05,length=0.5,x=40",
    ] {
        let refused = assert_refused(
            &args(&["--road", road, "--t-end", "2.5"]),
            "--t-end = 2.5: allowed is past ",
        );
        assert!(refused.contains("nothing to optimise"), "{road}: {refused}");
        let out = halfcar(&args(&[
            "--road",
            road,
            "--t-end",
            "4.5",
            "--starts",
            "1",
            "--max-iterations",
            "1",
            "--format",
            "json",
        ]));
        assert!(
            out.status.success(),
            "{road}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let kind = road.split(':').next().unwrap();
        let named = v["road"].as_str().unwrap();
        assert!(named.starts_with(kind), "{road}: {named}");
        assert!(v["initial_peak"].as_f64().unwrap() > 0.0, "{road}");
        let md = halfcar_ok(&args(&[
            "--road",
            road,
            "--t-end",
            "4.5",
            "--starts",
            "1",
            "--max-iterations",
            "1",
        ]));
        assert!(md.contains(&format!("after {named};")), "{road}: {md}");
        assert!(!md.contains("paper's step"), "{road}: {md}");
    }
    // The paper's step keeps its words.
    let md = halfcar_ok(&args(&[
        "--t-end",
        "4",
        "--starts",
        "1",
        "--max-iterations",
        "1",
    ]));
    assert!(md.contains("after the paper's step;"), "{md}");
}

/// Limits missed by orders of magnitude (the QP's elastic rows then overflow clarabel, which
/// said "PrimalInfeasible", exit 1, nothing written) give the infeasible report like a limit
/// missed by a little: the report on stdout, `feasible` false, the constraint named with the
/// value reached, exit 1. Tried for each peak limit at 1e-3 to 1e-11 of its reach.
#[test]
fn a_limit_out_of_reach_gives_the_infeasible_report() {
    for (flag, limit) in [
        ("--max-tyre-force", "1e-3"),
        ("--max-tyre-force", "10"),
        ("--max-travel", "1e-8"),
        ("--max-travel", "1e-5"),
        ("--max-accel", "1e-10"),
        ("--max-accel", "1e-3"),
    ] {
        let out = cli(&[flag, limit, "--starts", "1", "--format", "json"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{flag} {limit}: {err}");
        assert!(
            err.contains(&format!("halfcar: infeasible: {flag} ")) && err.contains("cannot be met"),
            "{flag} {limit}: {err}"
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["feasible"], false, "{flag} {limit}");
        let c = &v["constraints"][0];
        assert_eq!(c["holds"], false, "{flag} {limit}");
        let (value, bound) = (c["value"].as_f64().unwrap(), c["limit"].as_f64().unwrap());
        assert!(
            value.is_finite() && value > 100.0 * bound,
            "{flag} {limit}: {c}"
        );
    }
}
