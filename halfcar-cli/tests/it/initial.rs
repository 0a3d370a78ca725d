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

/// A feature that starts under a wheel at t = 0 is met at t = 0: the run starts at rest on the
/// road just before it, and gives the peaks of the same feature met 1e-8 m later (a step at
/// `t=0` started on top of it: 0.0210 rad of peak pitch against 0.0301).
#[test]
fn a_feature_under_a_wheel_at_t_0_is_met_then() {
    let peaks = |road: &str, method: &str| -> Vec<f64> {
        // Linear contact: a 5 cm drop lifts the front wheel, which exact cannot follow; what is
        // checked is when the feature is met, the same under either law.
        let out = halfcar_ok(&[
            "simulate",
            "--road",
            road,
            "--method",
            method,
            "--t-end",
            "3",
            "--format",
            "json",
            "--contact",
            "linear",
        ]);
        let m = metrics(&out);
        ["bounce", "pitch", "zw1", "zw4"]
            .iter()
            .map(|c| {
                figure(&m, c)["max"].as_f64().unwrap() - figure(&m, c)["min"].as_f64().unwrap()
            })
            .collect()
    };
    // The 8x8's front wheel is at x = 0 and its rear one at x = -4.76 at t = 0.
    for (at_start, just_after) in [
        ("step:t=0", "step:x=1e-8"),
        ("step:x=0,h=-0.05", "step:x=1e-8,h=-0.05"),
        ("step:x=-4.76", "step:x=-4.75999999"),
        (
            "pothole:x=0,depth=0.1,length=0.5",
            "pothole:x=1e-8,depth=0.1,length=0.5",
        ),
        ("bump:x=0,h=0.1,length=0.5", "bump:x=1e-8,h=0.1,length=0.5"),
    ] {
        let methods: &[&str] = if at_start.starts_with("bump") {
            &["rk4", "dopri5"]
        } else {
            &["rk4", "dopri5", "exact"]
        };
        for method in methods {
            let (a, b) = (peaks(at_start, method), peaks(just_after, method));
            for (x, y) in a.iter().zip(&b) {
                assert!(
                    (x - y).abs() <= 1e-5 * y.abs().max(1e-6),
                    "{at_start} vs {just_after} ({method}): {a:?} vs {b:?}"
                );
            }
            assert!(a[1] > 1e-3, "{at_start} ({method}): no pitch swing {a:?}");
        }
    }
}
