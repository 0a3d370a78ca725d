//! `--initial equilibrium|zero`: a run starts at rest on the road under its wheels (the default),
//! so a measured profile that does not start at 0 gives no start-up transient.

use crate::support::{assert_refused, halfcar_ok};

/// A CSV profile flat at 100 m, saved with a UTF-8 byte-order mark as spreadsheets do.
fn flat_profile(dir: &std::path::Path) -> String {
    let path = dir.join("flat100.csv");
    std::fs::write(&path, "\u{feff}x_m,z_m\n-50,100\n0,100\n5000,100\n").unwrap();
    path.display().to_string()
}

fn metrics(json: &str) -> Vec<serde_json::Value> {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["metrics"].as_array().unwrap().clone()
}

fn figure<'a>(m: &'a [serde_json::Value], channel: &str) -> &'a serde_json::Value {
    m.iter().find(|c| c["name"] == channel).unwrap()
}

#[test]
fn a_csv_road_flat_at_100_m_gives_no_transient() {
    let dir = tempfile::tempdir().unwrap();
    let road = format!("csv:{}", flat_profile(dir.path()));
    for method in ["rk4", "dopri5", "exact"] {
        let out = halfcar_ok(&[
            "simulate", "--road", &road, "--method", method, "--t-end", "2", "--dt", "1e-2",
            "--format", "json",
        ]);
        let m = metrics(&out);
        for c in &m {
            let name = c["name"].as_str().unwrap();
            let (hi, lo) = (c["max"].as_f64().unwrap(), c["min"].as_f64().unwrap());
            let height = name == "bounce" || name.starts_with("zw") || name.starts_with("zr");
            let expected = if height { 100.0 } else { 0.0 };
            let tol = if name.starts_with("ftyre") {
                1e-3
            } else {
                1e-9
            };
            assert!(
                (hi - expected).abs() <= tol && (lo - expected).abs() <= tol,
                "{method} {name}: {lo}..{hi}"
            );
        }
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["initial"], "equilibrium");
    }
}

#[test]
fn initial_zero_gives_the_old_start_from_zero() {
    let dir = tempfile::tempdir().unwrap();
    let road = format!("csv:{}", flat_profile(dir.path()));
    let out = halfcar_ok(&[
        "simulate",
        "--road",
        &road,
        "--initial",
        "zero",
        "--t-end",
        "2",
        "--format",
        "json",
    ]);
    let m = metrics(&out);
    // The old behaviour: a 100 m jump under every wheel at t = 0.
    assert!(figure(&m, "bounce")["max"].as_f64().unwrap() > 100.0);
    assert!(figure(&m, "ftyre1")["max"].as_f64().unwrap() > 1e7);
    assert_refused(
        &["simulate", "--initial", "rest"],
        "allowed is one of equilibrium, zero",
    );
}

#[test]
fn the_paper_step_is_the_same_from_either_start() {
    let args = [
        "simulate",
        "--vehicle",
        "8x8",
        "--speed",
        "40",
        "--t-end",
        "3",
    ];
    let eq = halfcar_ok(&args);
    let zero = halfcar_ok(&[&args[..], &["--initial", "zero"]].concat());
    assert_eq!(eq, zero);
}
