//! `halfcar ride` and `halfcar ride-limit` end to end: metrics, verdicts, files and refusals.

use crate::support::{assert_refused, halfcar_ok};

#[test]
fn ride_command_reports_metrics_verdict_and_files() {
    let md = halfcar_ok(&[
        "ride",
        "--vehicle",
        "8x8",
        "--road",
        "iso8608:C",
        "--speed",
        "60",
        "--length",
        "600",
        "--seat",
        "1.2",
    ]);
    for needle in [
        "Comfort (ISO 2631-1 Annex C)",
        "a_w (Wk) at seat",
        "VDV",
        "MTVV",
        "crest factor",
        "absorbed power",
        "working space",
        "| 4 |",
    ] {
        assert!(md.contains(needle), "missing {needle}:\n{md}");
    }
    let json: serde_json::Value = serde_json::from_str(&halfcar_ok(&[
        "ride",
        "--vehicle",
        "4x4",
        "--road",
        "iso8608:B",
        "--length",
        "500",
        "--seed",
        "4",
        "--format",
        "json",
    ]))
    .unwrap();
    let td = &json["time_domain"];
    let fd = &json["frequency_domain"]["rms"];
    let (a, b) = (
        td["seat_wk"]["a_w"].as_f64().unwrap(),
        fd["accel_seat_wk"].as_f64().unwrap(),
    );
    assert!((a / b - 1.0).abs() < 0.25, "{a} vs {b}");
    assert_eq!(td["axles"].as_array().unwrap().len(), 2);
    assert!(json["road"].as_str().unwrap().contains("seed 4"));
    assert!(!json["verdict"].as_str().unwrap().is_empty());
    // An obstacle: no random response, and the run ends after the rear wheel has passed.
    let bump: serde_json::Value = serde_json::from_str(&halfcar_ok(&[
        "ride",
        "--road",
        "cosine:h=0.05,length=1,t=1",
        "--speed",
        "30",
        "--format",
        "json",
    ]))
    .unwrap();
    assert!(
        bump.get("frequency_domain").is_some_and(|v| v.is_null()),
        "{bump}"
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ride");
    halfcar_ok(&[
        "ride",
        "--vehicle",
        "6x6",
        "--length",
        "400",
        "--out",
        out.to_str().unwrap(),
    ]);
    for f in ["report.md", "psd.svg", "accel.svg", "ride.csv"] {
        assert!(out.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("ride.csv")).unwrap();
    assert!(csv.starts_with("t,accel_seat,accel_seat_wk\n") && csv.lines().count() > 10_000);
}

#[test]
fn ride_limit_command_tabulates_and_plots() {
    let md = halfcar_ok(&[
        "ride-limit",
        "--vehicle",
        "8x8",
        "--roughness",
        "2,3,5",
        "--nmin",
        "0.1",
        "--vmax",
        "60",
        "--step",
        "2",
    ]);
    assert!(
        md.contains("ride-limited speed (km/h)") && md.contains("| 5 |"),
        "{md}"
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("limit");
    halfcar_ok(&[
        "ride-limit",
        "--vehicle",
        "4x4",
        "--roughness",
        "8,12", // both limited below 80 km/h (4 cm is not limited at any speed up to 160 km/h)
        "--vmax",
        "80",
        "--step",
        "4",
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let limits = json["limits"].as_array().unwrap();
    assert_eq!(limits.len(), 2, "{json}");
    let (v8, v12) = (
        limits[0]["speed_kmh"].as_f64(),
        limits[1]["speed_kmh"].as_f64().unwrap(),
    );
    let v8 = v8.unwrap_or_else(|| panic!("roughness 8 has a limit under --vmax: {json}"));
    assert!(v8 > v12, "{v8} vs {v12}");
    assert!(out.join("ride-limit.svg").exists());
}

#[test]
fn bad_ride_input_is_one_line_exit_2() {
    for (args, needle) in [
        (&["ride", "--road", "iso8608:K"][..], "class `K`"),
        (&["ride", "--length", "-100"][..], "--length"),
        (&["ride", "--length", "50"][..], "--length"),
        (&["ride", "--seed", "one"][..], "--seed"),
        (&["ride", "--seat", "nan"][..], "--seat"),
        (&["ride", "--dt", "0.01"][..], "--dt"),
        (
            &["ride-limit", "--vmin", "50", "--vmax", "10"][..],
            "--vmax",
        ),
    ] {
        assert_refused(args, needle);
    }
}

/// A seat at either end of the range `--seat` takes (1000 m ahead of or behind the CG) still
/// gives a finite report with a verdict: nothing null but the times of events that did not
/// happen (`*_at`).
#[test]
fn a_seat_at_the_end_of_its_range_gives_a_finite_report_and_a_verdict() {
    fn nulls(v: &serde_json::Value, path: &str, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Null if !path.ends_with("_at") => out.push(path.to_string()),
            serde_json::Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    nulls(x, &format!("{path}[{i}]"), out);
                }
            }
            serde_json::Value::Object(o) => {
                for (k, x) in o {
                    nulls(x, &format!("{path}.{k}"), out);
                }
            }
            _ => {}
        }
    }
    for seat in ["1000", "-1000", "0"] {
        let text = halfcar_ok(&[
            "ride", "--seat", seat, "--length", "300", "--format", "json",
        ]);
        let r: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut found = Vec::new();
        nulls(&r, "", &mut found);
        assert!(found.is_empty(), "--seat {seat}: null at {found:?}");
        assert!(!r["verdict"].as_str().unwrap().is_empty(), "--seat {seat}");
    }
}
