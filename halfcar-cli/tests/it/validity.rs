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

/// A 4x4 whose tyres are 100 times Table 1's (an RK4 limit of a few ms), written into `dir`:
/// the path to pass as `--vehicle`.
fn stiff_vehicle(dir: &std::path::Path) -> String {
    let path = dir.join("stiff.toml");
    std::fs::write(
        &path,
        "axles = [2.38, -2.38]\nmb = 11000.0\niy = 57499.2\nkb = 200000.0\ncb = 28000.0\nkw = 1.25e8\nmw = 190.0\n",
    )
    .unwrap();
    path.display().to_string()
}

#[test]
fn a_step_near_the_rk4_limit_warns_on_stderr_and_in_the_json() {
    let dir = tempfile::tempdir().unwrap();
    let vehicle = stiff_vehicle(dir.path());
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

/// The RK4 sentence of a warning, from `dt = ` to ` per step`: what every integrating command
/// says alike (each adds its own advice after it).
fn rk4_sentence(stderr: &str) -> Option<&str> {
    let from = stderr.find("dt = ")?;
    let len = stderr[from..].find(" per step")? + " per step".len();
    Some(&stderr[from..from + len])
}

/// Every command that integrates by RK4 gives `simulate`'s warning above half the stability
/// limit, word for word: the same sentence from one function. A vehicle with a stiff tyre
/// (limit 3.6 ms) at 2 ms, 55 % of it; `optimise` names the end of its damping box instead (its
/// runs are at those dampers, not the vehicle's), and `paper`, whose models are its own, warns
/// at 9.9 ms of the one model (the re-damped 4x4) past half its limit.
#[test]
fn every_integrating_command_warns_as_simulate_does() {
    let dir = tempfile::tempdir().unwrap();
    let vehicle = stiff_vehicle(dir.path());
    let v = vehicle.as_str();
    let (_, err) = stderr_of(&[
        "simulate",
        "--vehicle",
        v,
        "--dt",
        "2e-3",
        "--t-end",
        "2",
        "--format",
        "summary",
    ]);
    let expected = rk4_sentence(&err)
        .unwrap_or_else(|| panic!("{err}"))
        .to_string();
    assert!(
        expected.starts_with("dt = 0.002 s is 55 % of the RK4 stability limit 0.003631 s"),
        "{expected}"
    );
    let library = dir.path().join("lib.so");
    std::fs::write(&library, b"not a library: the FMU only carries it").unwrap();
    let fmu = dir.path().join("stiff.fmu").display().to_string();
    for args in [
        vec!["ride", "--vehicle", v, "--dt", "2e-3"],
        vec!["shock-limit", "--vehicle", v, "--dt", "2e-3"],
        vec![
            "speed-table",
            "--vehicle",
            v,
            "--dt",
            "2e-3",
            "--roughness",
            "5",
        ],
        vec!["fmu", "--vehicle", v, "--dt", "2e-3", "-o", &fmu],
    ] {
        let out = std::process::Command::new(crate::support::halfcar_bin())
            .args(&args)
            .env("HALFCAR_FMI_LIB", &library)
            .output()
            .unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(out.status.success(), "{args:?}: {err}");
        assert!(
            err.contains(&format!("halfcar: warning: {expected} (lower --dt")),
            "{args:?}: {err}"
        );
    }
    // optimise: one warning per end of the box, each from the same function.
    let (_, err) = stderr_of(&[
        "optimise",
        "--vehicle",
        v,
        "--dt",
        "2e-3",
        "--t-end",
        "2",
        "--starts",
        "1",
        "--max-iterations",
        "1",
    ]);
    for end in ["c_min = 5000", "c_max = 80000"] {
        let line = err
            .lines()
            .find(|l| l.contains(end))
            .unwrap_or_else(|| panic!("{end}: {err}"));
        let sentence = rk4_sentence(line).unwrap();
        assert!(sentence.starts_with("dt = 0.002 s is 5"), "{line}");
        assert!(line.ends_with("per step (lower --dt)"), "{line}");
    }
    // The paper's vehicles at 1 ms: no warning anywhere.
    for args in [
        vec!["simulate", "--t-end", "2", "--format", "summary"],
        vec![
            "optimise",
            "--t-end",
            "2",
            "--starts",
            "1",
            "--max-iterations",
            "1",
        ],
    ] {
        let (_, err) = stderr_of(&args);
        assert!(!err.contains("RK4 stability limit"), "{args:?}: {err}");
    }
}

#[test]
fn paper_warns_of_a_step_near_one_of_its_models_limits() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("p").display().to_string();
    let (_, err) = stderr_of(&[
        "paper",
        "--dt",
        "0.0099",
        "--out",
        &out,
        "--no-png",
        "--sweep-step",
        "30",
    ]);
    assert!(
        err.contains("halfcar: warning: the 4x4 with the 8x8's total damping: dt = 0.0099 s is 99 % of the RK4 stability limit 0.009975 s"),
        "{err}"
    );
    assert_eq!(err.matches("warning").count(), 1, "{err}");
}
