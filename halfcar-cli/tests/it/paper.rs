//! `halfcar paper`'s files (well-formed SVG with the three series, PNG, JSON with the
//! contract's keys, an HTML page that shows every figure) and re-running over an existing folder.
//! The physics and the claims are halfcar-paper's tests.

use std::path::Path;

use crate::support::{halfcar, halfcar_ok};
use halfcar_core::PaperLayout;
use halfcar_paper::Settings;

fn well_formed_svg(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    assert_eq!(doc.root_element().tag_name().name(), "svg", "{path:?}");
    text
}

#[test]
fn the_report_folder_has_every_file_well_formed() {
    let r = halfcar_paper::compute(&Settings::default()).expect("the reproduction runs");
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    std::fs::create_dir(&out).unwrap();
    halfcar_cli::paper::write_into(&r, &out, true).unwrap();
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    for stem in (1..=6)
        .map(|k| format!("figure{k}"))
        .chain(["sweep".into()])
    {
        let svg = well_formed_svg(&out.join(format!("{stem}.svg")));
        for v in PaperLayout::ALL {
            assert!(svg.contains(&format!("{v} (")), "{stem}: legend {v}");
        }
        let lines = svg.matches("stroke-width=\"2\"").count();
        assert!(
            lines >= 3 * (1 + usize::from(stem == "sweep")),
            "{stem}: {lines} series lines"
        );
        let png = std::fs::read(out.join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{stem}.png");
        assert!(html.contains(&format!("href=\"{stem}.svg\"")), "{stem}");
        assert!(html.contains(&format!("id=\"{stem}\"")), "{stem}");
    }
    for (k, what) in (1..=6).zip([
        "Bounce (10",
        "Pitch (10",
        "Bounce (40",
        "Pitch (40",
        "Bounce (60",
        "Pitch (60",
    ]) {
        let svg = std::fs::read_to_string(out.join(format!("figure{k}.svg"))).unwrap();
        assert!(
            svg.contains(&format!("Figure {k}: {what} km/h)")),
            "caption of figure {k}"
        );
        assert!(svg.contains("t (s)") && (svg.contains("(m)") || svg.contains("(rad)")));
    }
    // Self-contained: every figure inline, nothing fetched.
    assert_eq!(html.matches("<svg").count(), 7);
    assert!(!html.contains("<script") && !html.contains("src=\"http"));
    assert!(html.contains("z_r1(t − τ_i)") && html.contains("second"));

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let cases = summary["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 9);
    for c in cases {
        for key in [
            "axles",
            "speed_kmh",
            "max_bounce",
            "t_max_bounce",
            "max_pitch",
            "min_pitch",
            "max_abs_pitch",
            "t_max_abs_pitch",
            "max_bounce_accel",
        ] {
            assert!(c[key].is_number(), "{key} in {c}");
        }
    }
    let claims: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("claims.json")).unwrap()).unwrap();
    for c in claims["claims"].as_array().unwrap() {
        assert!(c["id"].is_string() && c["claim"].is_string() && c["holds"].is_boolean());
        assert!(html.contains(&format!("id=\"{}\"", c["id"].as_str().unwrap())));
    }
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("| 8x8 | 4 | 60 |"));
}

#[test]
fn rerunning_over_an_existing_folder_replaces_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper-output");
    let out_s = out.to_str().unwrap();
    let args = ["paper", "--out", out_s, "--sweep-step", "20", "--no-png"];
    let first = halfcar_ok(&args);
    assert!(first.contains("pitch-4x4-equals-6x6"), "{first}");
    std::fs::write(out.join("stale.txt"), "from before").unwrap();
    halfcar_ok(&args);
    assert!(!out.join("stale.txt").exists(), "the old folder is gone");
    assert!(out.join("index.html").exists() && out.join("figure6.svg").exists());
    assert!(!out.join("figure1.png").exists(), "--no-png");
    // No staging or set-aside folders are left beside it.
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n != "paper-output")
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn bad_settings_are_refused_with_exit_2() {
    let out = halfcar(&["paper", "--out", "/nonexistent-dir/x", "--sweep-max", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--sweep-max"));
}

/// The sweep includes `--sweep-max` when the step does not divide it, and no point twice when
/// it does (0.1 steps add up to a rounding error past the end).
#[test]
fn the_speed_sweep_includes_its_end() {
    for (step, max, want) in [
        ("50", "120", &[50.0, 100.0, 120.0][..]),
        ("60", "120", &[60.0, 120.0][..]),
        ("70", "100", &[70.0, 100.0][..]),
        ("0.1", "0.3", &[0.1, 0.2, 0.3][..]),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("p");
        let args = [
            "paper",
            "--out",
            out.to_str().unwrap(),
            "--sweep-step",
            step,
            "--sweep-max",
            max,
            "--no-png",
        ];
        halfcar_ok(&args);
        let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
        let speeds: Vec<f64> = csv
            .lines()
            .skip(1)
            .filter(|l| l.starts_with("8x8,"))
            .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
            .collect();
        assert_eq!(speeds, want, "--sweep-step {step} --sweep-max {max}");
    }
}
