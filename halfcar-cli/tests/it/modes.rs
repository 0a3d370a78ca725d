//! `halfcar modes` and `halfcar frf` end to end: JSON and markdown contracts, report folders, plots.

use crate::support::{assert_refused, halfcar_ok};

#[test]
fn cli_modes_json_keeps_the_contract_and_the_notes() {
    let json: serde_json::Value = serde_json::from_str(&halfcar_ok(&[
        "modes",
        "--vehicle",
        "6x6",
        "--format",
        "json",
    ]))
    .unwrap();
    let undamped = json["undamped"].as_array().unwrap();
    assert_eq!(undamped.len(), 5);
    assert_eq!(undamped[0]["kind"], "pitch");
    assert_eq!(undamped[0]["shape"]["wheels"][1], 0.0); // the centre wheel stays still in pitch
    assert_eq!(json["damped"].as_array().unwrap().len(), 5);
    assert!(json["real_eigenvalues"].as_array().unwrap().is_empty());
    let notes = json["notes"].as_array().unwrap();
    assert!(notes.iter().any(|n| {
        n.as_str()
            .unwrap()
            .starts_with("Axle 2 sits at the centre of gravity")
    }));
    // The generated preset's own equations are quoted.
    assert!(
        json["equations"]
            .as_str()
            .unwrap()
            .contains("F2 = Kb2·(Zb − Zw2)")
    );
}

#[test]
fn cli_modes_out_writes_the_report_and_one_picture_per_mode() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("modes-8x8");
    halfcar_ok(&["modes", "--vehicle", "8x8", "--out", out.to_str().unwrap()]);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Undamped modes") && report.contains("## Damped modes"));
    for k in 1..=6 {
        let svg = std::fs::read_to_string(out.join(format!("mode-{k}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(report.contains(&format!("(mode-{k}.svg)")));
    }
}

#[test]
fn cli_frf_csv_header_rows_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("bode.svg");
    let csv = halfcar_ok(&[
        "frf",
        "--vehicle",
        "8x8",
        "--speed",
        "40",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("f_hz,bounce_mag,bounce_phase,pitch_mag,pitch_phase"),
        "{header}"
    );
    assert_eq!(header.split(',').count(), 1 + 2 * (3 + 2 * 4));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 400);
    assert_eq!((rows[0][0], rows[399][0]), (0.1, 50.0));
    assert!((rows[0][1] - 1.0).abs() < 0.01); // quasi-static bounce transmissibility
    assert!(std::fs::read_to_string(&plot).unwrap().contains("Hz pitch"));
    let json: serde_json::Value = serde_json::from_str(&halfcar_ok(&[
        "frf",
        "--vehicle",
        "4x4",
        "--points",
        "10",
        "--format",
        "json",
    ]))
    .unwrap();
    assert_eq!(json["f_hz"].as_array().unwrap().len(), 10);
    assert_eq!(json["channels"][1]["name"], "pitch");
    assert_eq!(json["channels"][1]["unit"], "rad/m");
}

#[test]
fn cli_flags_out_of_range_fail_in_one_line_naming_the_flag() {
    for (args, flag) in [
        (&["frf", "--speed", "0"][..], "--speed"),
        (&["frf", "--f-min", "-1"], "--f-min"),
        (&["frf", "--f-min", "5", "--f-max", "1"], "--f-max"),
        (&["frf", "--points", "1"], "--points"),
        (&["frf", "--format", "xml"], "--format"),
        (&["modes", "--format", "csv"], "--format"),
    ] {
        let err = assert_refused(args, flag);
        assert!(err.contains("allowed"), "{err}");
    }
}
