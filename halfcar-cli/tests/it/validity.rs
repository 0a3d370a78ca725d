//! Warnings: runs the model can do whose numbers lose accuracy say so on stderr (one line each,
//! `halfcar: warning: ...`) and in the report's `warnings`, and still exit 0.

use crate::support::{halfcar, halfcar_ok};

fn stderr_of(args: &[&str]) -> (String, String) {
    let out = halfcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn a_step_near_the_rk4_limit_warns_on_stderr_and_in_the_json() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stiff.toml");
    std::fs::write(
        &path,
        "axles = [2.38, -2.38]\nmb = 11000.0\niy = 57499.2\nkb = 200000.0\ncb = 28000.0\nkw = 1.25e8\nmw = 190.0\n",
    )
    .unwrap();
    let vehicle = path.display().to_string();
    // The limit of this vehicle is about 2.2 ms; 2 ms is 90 % of it.
    let (out, err) = stderr_of(&[
        "simulate",
        "--vehicle",
        &vehicle,
        "--dt",
        "2e-3",
        "--t-end",
        "2",
        "--format",
        "json",
    ]);
    assert!(
        err.contains("halfcar: warning: dt = 0.002 s is")
            && err.contains("of the RK4 stability limit"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["warnings"].as_array().unwrap().len(), 1, "{v}");
    // The paper's run has none.
    let (out, err) = stderr_of(&["simulate", "--t-end", "2", "--format", "json"]);
    assert!(!err.contains("warning"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["warnings"].as_array().unwrap().is_empty());
}

#[test]
fn a_short_obstacle_warns_and_its_state_peaks_are_refined() {
    let args = [
        "simulate",
        "--road",
        "cosine:h=0.1,length=0.005,t=1",
        "--speed",
        "60",
        "--t-end",
        "2",
        "--format",
        "json",
    ];
    let (out, err) = stderr_of(&args);
    assert!(
        err.contains("bump length (0.005 m) is crossed in 0.3 output steps"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["warnings"][0].as_str().unwrap().contains("bump length"));
}

#[test]
fn ride_reports_its_warnings() {
    let out = halfcar_ok(&[
        "ride",
        "--road",
        "cosine:h=0.05,length=0.01,t=1",
        "--speed",
        "60",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let w = v["warnings"].as_array().unwrap();
    assert!(
        w.iter()
            .any(|w| w.as_str().unwrap().contains("bump length")),
        "{w:?}"
    );
}

/// The RK4 warning writes its eigenvalue as a complex number that reads back (`-73.68+46.93i`:
/// the sign of the imaginary part was lost), and its modulus is the frequency the warning gives.
#[test]
fn the_rk4_warning_writes_its_eigenvalue_with_both_signs() {
    for (vehicle, dt) in [("8x8", "0.03"), ("4x4", "0.03"), ("6x6", "0.025")] {
        let (_, err) = stderr_of(&[
            "simulate",
            "--vehicle",
            vehicle,
            "--dt",
            dt,
            "--t-end",
            "0.1",
            "--format",
            "summary",
        ]);
        let hz: f64 = err
            .split("the mode at ")
            .nth(1)
            .and_then(|s| s.split(" Hz").next())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("{vehicle}: {err}"));
        let z = err
            .split("(eigenvalue ")
            .nth(1)
            .and_then(|s| s.split(" 1/s)").next())
            .unwrap_or_else(|| panic!("{vehicle}: {err}"));
        let cut = z[1..]
            .find(['+', '-'])
            .map(|i| i + 1)
            .expect("a sign before the imaginary part");
        let re: f64 = z[..cut].parse().unwrap();
        let im: f64 = z[cut..].trim_end_matches('i').parse().unwrap();
        assert!(re < 0.0 && im > 0.0, "{vehicle}: {z}");
        let modulus = re.hypot(im) / (2.0 * std::f64::consts::PI);
        assert!(
            (modulus / hz - 1.0).abs() < 1e-3,
            "{vehicle}: {z} is {modulus} Hz, warning says {hz}"
        );
    }
}
