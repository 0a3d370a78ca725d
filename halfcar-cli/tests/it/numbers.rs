//! One number format in every text output: plain decimals for 1e-3 <= |v| < 1e6, exponent form
//! outside, the same in CSV, Markdown and summaries; CSV data complete (it reads back as the
//! numbers JSON gives); positions in headers rounded.

use crate::support::halfcar_ok;

/// Whether `cell`, a number, is written as the policy says, and its value.
#[track_caller]
fn follows_policy(cell: &str) -> f64 {
    let v: f64 = cell
        .parse()
        .unwrap_or_else(|_| panic!("`{cell}` is not a number"));
    let a = v.abs();
    let exponent = cell.contains('e');
    if a == 0.0 {
        assert_eq!(cell, "0", "zero is written `0`, not `{cell}`");
    } else if (1e-3..1e6).contains(&a) {
        assert!(!exponent, "`{cell}` is an ordinary value in exponent form");
    } else {
        assert!(exponent, "`{cell}` spells out a value outside 1e-3..1e6");
    }
    v
}

#[test]
fn frf_csv_follows_the_policy_and_reads_back_as_the_json() {
    let args = ["frf", "--vehicle", "6x6", "--points", "60", "--f-max", "80"];
    let csv = halfcar_ok(&args);
    let json: serde_json::Value =
        serde_json::from_str(&halfcar_ok(&[&args[..], &["--format", "json"]].concat()))
            .expect("JSON");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(follows_policy).collect())
        .collect();
    assert_eq!(rows.len(), 60);
    let (mut plain, mut exponent) = (0, 0);
    for l in csv.lines().skip(1) {
        for c in l.split(',') {
            if c.contains('e') {
                exponent += 1
            } else {
                plain += 1
            }
        }
    }
    // Both forms occur (tyre forces of 1e6 N/m and more at 80 Hz, small pitch magnitudes).
    assert!(
        plain > 0 && exponent > 0,
        "{plain} plain, {exponent} exponent"
    );
    for channel in json["channels"].as_array().expect("channels") {
        let name = channel["name"].as_str().expect("name");
        let col = header
            .iter()
            .position(|h| *h == format!("{name}_mag"))
            .unwrap_or_else(|| panic!("{name}_mag in {header:?}"));
        let mags = channel["magnitude"].as_array().expect("magnitude");
        for (row, m) in rows.iter().zip(mags) {
            assert_eq!(
                row[col],
                m.as_f64().expect("number"),
                "{name}: CSV loses precision"
            );
        }
    }
}

#[test]
fn simulate_summary_rounds_positions_and_follows_the_policy() {
    let out = halfcar_ok(&[
        "simulate",
        "--vehicle",
        "4x4",
        "--speed",
        "10",
        "--format",
        "summary",
    ]);
    let header = out.lines().next().expect("header");
    assert!(header.contains("x=2.78 m"), "{header}");
    for line in out.lines().skip(2) {
        let cells: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(cells.len(), 8, "{line}");
        for (i, cell) in cells[2..].iter().enumerate() {
            // Times (columns t_max, t_min) are fixed to 0.1 ms; the values follow the policy.
            if i % 2 == 1 && i < 4 {
                continue;
            }
            follows_policy(cell);
        }
    }
}

#[test]
fn simulate_csv_follows_the_policy_and_reads_back_as_the_json() {
    let args = [
        "simulate",
        "--vehicle",
        "4x4",
        "--t-end",
        "2",
        "--dt",
        "0.01",
    ];
    let csv = halfcar_ok(&args);
    let json: serde_json::Value =
        serde_json::from_str(&halfcar_ok(&[&args[..], &["--format", "json"]].concat()))
            .expect("JSON");
    let bounce: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let cells: Vec<f64> = l.split(',').map(follows_policy).collect();
            cells[1]
        })
        .collect();
    let from_json: Vec<f64> = json["samples"]["bounce"]
        .as_array()
        .unwrap_or_else(|| panic!("samples.bounce in {}", &json.to_string()[..300]))
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    assert_eq!(bounce, from_json);
}
