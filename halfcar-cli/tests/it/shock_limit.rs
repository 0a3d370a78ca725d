//! `shock-limit`: the JSON contract, the first crossing it reports, and the same number computed
//! apart: `simulate`'s CSV at the speed found, filtered by SciPy's transfer function in direct
//! form I (not the sections the command runs), peaks compared.

use crate::support::{halfcar, halfcar_ok};

/// `scipy.signal.butter(4, 30, fs=1000)` as (b, a), SciPy 1.17.1 (a venv under target/,
/// `pip install scipy`, printed with `repr`).
const B: [f64; 5] = [
    6.23869835484794e-05,
    0.0002495479341939176,
    0.0003743219012908764,
    0.0002495479341939176,
    6.23869835484794e-05,
];
const A: [f64; 5] = [
    1.0,
    -3.5077862073907826,
    4.640902412686707,
    -2.7426528211203727,
    0.6105348075612237,
];

/// The largest value of `x` through `B/A` from rest, in direct form I, over g.
fn filtered_peak_g(x: &[f64]) -> f64 {
    let mut y = vec![0.0; x.len()];
    for k in 0..x.len() {
        let mut v = 0.0;
        for j in 0..5 {
            if k >= j {
                v += B[j] * x[k - j];
                if j > 0 {
                    v -= A[j] * y[k - j];
                }
            }
        }
        y[k] = v;
    }
    y.iter().fold(0.0f64, |m, v| m.max(*v)) / 9.80665
}

/// The seat acceleration at `seat` m of the 8x8 at `speed_kmh` over the obstacle of height `h`,
/// from `simulate`'s CSV (its bounce_accel and pitch_accel columns).
fn seat_accel(h: f64, speed_kmh: f64, seat: f64) -> Vec<f64> {
    let road = format!("halfround:h={h},x=3");
    let csv = halfcar_ok(&[
        "simulate",
        "--vehicle",
        "8x8",
        "--road",
        &road,
        "--speed",
        &speed_kmh.to_string(),
        "--t-end",
        "8",
    ]);
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|c| *c == name).unwrap();
    let (b, p) = (col("bounce_accel"), col("pitch_accel"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            v[b] + seat * v[p]
        })
        .collect()
}

fn report(extra: &[&str]) -> serde_json::Value {
    let args = [
        &["shock-limit", "--vehicle", "8x8", "--format", "json"][..],
        extra,
    ]
    .concat();
    serde_json::from_str(&halfcar_ok(&args)).expect("JSON")
}

#[test]
fn the_json_holds_each_heights_grid_up_to_its_first_crossing() {
    let r = report(&["--heights", "0.1,0.25,0.3", "--seat", "1.2", "--vmax", "80"]);
    assert_eq!(r["limit_g"], 2.5);
    assert_eq!(r["cutoff_hz"], 30.0);
    assert_eq!(r["seat_m"], 1.2);
    assert_eq!(r["contact"], "unilateral");
    let limits = r["limits"].as_array().unwrap();
    assert_eq!(limits.len(), 3);
    let grid: Vec<f64> = (1..=16).map(|k| 5.0 * k as f64).collect();
    let mut reached = 0;
    for l in limits {
        let speeds: Vec<f64> = serde_json::from_value(l["speeds_kmh"].clone()).unwrap();
        let peaks: Vec<f64> = serde_json::from_value(l["peak_g"].clone()).unwrap();
        assert_eq!(speeds, grid[..speeds.len()], "the grid, in order");
        assert_eq!(peaks.len(), speeds.len());
        let (last, before) = peaks.split_last().unwrap();
        assert!(before.iter().all(|&p| p < 2.5), "{l}");
        match l["bound"].as_str().unwrap() {
            "reached" => {
                reached += 1;
                assert!(*last >= 2.5 && speeds.len() > 1, "{l}");
                let v = l["speed_kmh"].as_f64().unwrap();
                let hi = speeds[speeds.len() - 1];
                assert!(v > hi - 5.0 && v <= hi, "{v} in ({}, {hi}]", hi - 5.0);
                assert!(l["peak"]["peak_g"].as_f64().unwrap() >= 2.5);
                assert_eq!(l["peak"]["speed_kmh"].as_f64().unwrap(), v);
            }
            "above_vmax" => {
                assert!(l["speed_kmh"].is_null());
                assert_eq!(speeds.len(), 16);
                assert!(*last < 2.5);
            }
            other => panic!("bound {other} for {l}"),
        }
        assert!(
            l["peak"]["axle"]
                .as_u64()
                .is_some_and(|a| (1..=4).contains(&a))
        );
    }
    assert!(
        reached >= 2,
        "0.25 and 0.3 m limit the 8x8 under 80 km/h: {r}"
    );
    // Already over the limit at the lowest speed: bound below_vmin, speed null, one grid point.
    let low = report(&[
        "--heights",
        "0.3",
        "--seat",
        "1.2",
        "--vmin",
        "25",
        "--vmax",
        "80",
    ]);
    let l = &low["limits"][0];
    assert_eq!(l["bound"], "below_vmin");
    assert!(l["speed_kmh"].is_null());
    assert_eq!(l["speeds_kmh"].as_array().unwrap().len(), 1);
}

/// The peaks and the speed found, by `simulate` and SciPy's coefficients: the grid peaks agree,
/// the speed found reaches the limit, and 0.1 km/h below it does not.
#[test]
fn an_independent_filter_of_simulate_agrees() {
    let r = report(&["--heights", "0.25", "--seat", "1.2", "--vmax", "60"]);
    let l = &r["limits"][0];
    assert_eq!(l["bound"], "reached");
    let speeds: Vec<f64> = serde_json::from_value(l["speeds_kmh"].clone()).unwrap();
    let peaks: Vec<f64> = serde_json::from_value(l["peak_g"].clone()).unwrap();
    for k in [0, speeds.len() - 2, speeds.len() - 1] {
        let apart = filtered_peak_g(&seat_accel(0.25, speeds[k], 1.2));
        assert!(
            (apart / peaks[k] - 1.0).abs() < 1e-6,
            "{} km/h: {apart} g apart, {} g reported",
            speeds[k],
            peaks[k]
        );
    }
    let v = l["speed_kmh"].as_f64().unwrap();
    let at = filtered_peak_g(&seat_accel(0.25, v, 1.2));
    assert!(at >= 2.5, "{at} g at {v} km/h");
    assert!((at / l["peak"]["peak_g"].as_f64().unwrap() - 1.0).abs() < 1e-6);
    let below = filtered_peak_g(&seat_accel(0.25, v - 0.1, 1.2));
    assert!(below < 2.5, "{below} g at {v} - 0.1 km/h");
}

#[test]
fn the_report_says_first_crossing_and_explains_the_axle() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shock");
    let out_s = out.to_str().unwrap();
    halfcar_ok(&[
        "shock-limit",
        "--heights",
        "0.25,0.3",
        "--seat",
        "1.2",
        "--out",
        out_s,
    ]);
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for says in [
        "**first crossing**",
        "| height (m) | height (in) |",
        "Which axle's crossing produced the peak",
        "after axle 1 met the obstacle",
        "![Shock-limited speed against obstacle height](shock-limit.svg)",
    ] {
        assert!(md.contains(says), "no {says:?} in\n{md}");
    }
    let svg = std::fs::read_to_string(out.join("shock-limit.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "{svg:.80}"
    );
}

#[test]
fn a_coarse_step_is_warned_of_and_the_default_heights_fit_the_vehicle() {
    let out = halfcar(&[
        "shock-limit",
        "--heights",
        "0.3",
        "--dt",
        "0.002",
        "--format",
        "json",
    ]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("samples the 30 Hz cut-off 16.7 times a period"),
        "{err}"
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(r["warnings"][0].as_str().unwrap().contains("16.7 times"));
    // Axles 0.2 m apart straddle at most 0.1 m: of the CRG set only 2 in is left.
    let json = halfcar_ok(&[
        "shock-limit",
        "--axles=1.5,1.3,-1.3,-1.5",
        "--vmax",
        "20",
        "--format",
        "json",
    ]);
    let r: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!((r["max_height_m"].as_f64().unwrap() - 0.1).abs() < 1e-12);
    assert_eq!(r["limits"].as_array().unwrap().len(), 1);
    assert!(
        r["warnings"][0].as_str().unwrap().contains("4, 6, 8"),
        "{r}"
    );
}
