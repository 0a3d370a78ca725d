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
            "halfcar: --c-min = 90000: allowed is < c-max",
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
