//! `ride-limit` measures roughness as the field does (RMS elevation after detrending), says so,
//! and keeps the band RMS by a flag.

use crate::support::halfcar_ok;

fn report(extra: &[&str]) -> serde_json::Value {
    let args = [&["ride-limit", "--format", "json"][..], extra].concat();
    serde_json::from_str(&halfcar_ok(&args)).expect("JSON")
}

fn first(r: &serde_json::Value, key: &str) -> f64 {
    r["limits"][0][key].as_f64().unwrap_or(f64::NAN)
}

/// For w = 2 the detrended variance over 0..∞ is `Gd(n0) n0² π² L / 6` and the band variance
/// `Gd(n0) n0² (1/nmin - 1/nmax)`; above nmax (10 cycle/m, 100 baselines of oscillation) the
/// detrending gain is 1 to a fraction of a percent, so the band cuts `1/nmax` from the first.
#[test]
fn the_detrended_roughness_stands_for_the_band_rms_the_closed_form_gives() {
    let r = report(&["--roughness", "3"]);
    assert_eq!(r["measure"], "detrended");
    assert_eq!(r["baseline_m"], 10.0);
    let (nmin, nmax, l) = (0.011, 10.0, 10.0);
    let pi2 = std::f64::consts::PI.powi(2);
    let ratio = ((1.0 / nmin - 1.0 / nmax) / (pi2 * l / 6.0 - 1.0 / nmax)).sqrt();
    let band = first(&r, "band_rms_cm");
    assert!(
        (band / 3.0 / ratio - 1.0).abs() < 0.01,
        "band RMS {band} cm for 3 cm detrended; closed form {} cm",
        3.0 * ratio
    );
}

#[test]
fn the_same_terrain_gives_the_same_speed_by_either_measure() {
    let detrended = report(&["--roughness", "3"]);
    let band = first(&detrended, "band_rms_cm");
    let v = first(&detrended, "speed_kmh");
    assert!(v.is_finite() && v > 1.0 && v < 150.0, "{v}");
    let by_band = report(&["--measure", "band", "--roughness", &band.to_string()]);
    assert_eq!(by_band["measure"], "band");
    assert!(by_band["baseline_m"].is_null());
    assert!(
        (first(&by_band, "speed_kmh") - v).abs() < 0.05,
        "{} vs {v}",
        first(&by_band, "speed_kmh")
    );
    let gd = first(&detrended, "gd_n0");
    assert!((first(&by_band, "gd_n0") / gd - 1.0).abs() < 1e-9);
}

/// A longer baseline leaves more of the terrain in the RMS, so the same number means a
/// smoother terrain and a higher ride-limited speed.
#[test]
fn a_longer_baseline_means_smoother_terrain_for_the_same_roughness() {
    let short = first(
        &report(&["--roughness", "3", "--baseline", "5"]),
        "speed_kmh",
    );
    let long = first(
        &report(&["--roughness", "3", "--baseline", "20"]),
        "speed_kmh",
    );
    assert!(short < long, "{short} km/h at 5 m, {long} km/h at 20 m");
}

#[test]
fn the_report_and_help_say_which_roughness_was_used() {
    let md = halfcar_ok(&["ride-limit", "--roughness", "3"]);
    assert!(md.contains("moving average over 10 m"), "{md}");
    let md = halfcar_ok(&["ride-limit", "--roughness", "3", "--measure", "band"]);
    assert!(md.contains("no detrending"), "{md}");
    let help = halfcar_ok(&["ride-limit", "--help"]);
    for says in [
        "--measure",
        "--baseline",
        "NRMM",
        "[default: detrended]",
        "[default: 10]",
    ] {
        assert!(help.contains(says), "no {says:?} in {help}");
    }
}

/// A sweep always includes `--vmax`: a step longer than the range, or one that does not divide
/// it, must not drop the end (the limit of 5 cm lies at 12.45 km/h, between 12 and 13).
#[test]
fn the_sweep_includes_its_end_whatever_the_step() {
    let fine = first(
        &report(&[
            "--roughness",
            "5",
            "--vmin",
            "12",
            "--vmax",
            "13",
            "--step",
            "0.01",
        ]),
        "speed_kmh",
    );
    assert!(fine > 12.0 && fine < 13.0, "{fine}");
    for (vmin, vmax, step) in [
        ("12", "13", "100"),
        ("12", "13", "0.3"),
        ("1", "13", "5"),
        ("10", "12.5", "1"),
    ] {
        let r = report(&[
            "--roughness",
            "5",
            "--vmin",
            vmin,
            "--vmax",
            vmax,
            "--step",
            step,
        ]);
        let sweep: Vec<f64> = r["sweep_kmh"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let (lo, hi, h): (f64, f64, f64) = (
            vmin.parse().unwrap(),
            vmax.parse().unwrap(),
            step.parse().unwrap(),
        );
        assert_eq!(sweep[0], lo);
        assert_eq!(*sweep.last().unwrap(), hi, "{sweep:?}");
        assert!(
            sweep
                .windows(2)
                .all(|w| w[1] > w[0] && w[1] - w[0] <= h * (1.0 + 1e-9)),
            "{sweep:?}"
        );
        // The crossing is found, and where the fine sweep puts it (refined between points).
        let v = first(&r, "speed_kmh");
        assert!(
            (v - fine).abs() < 0.02,
            "{vmin}..{vmax} by {step}: {v} vs {fine}"
        );
    }
    // An end just below the limit: not limited, and said so with the end that was swept.
    let below = format!("{:.2}", fine - 0.01);
    let md = halfcar_ok(&[
        "ride-limit",
        "--roughness",
        "5",
        "--vmin",
        "10",
        "--vmax",
        &below,
        "--step",
        "1",
    ]);
    assert!(
        md.contains(&format!("> {below} (not ride-limited)")),
        "{md}"
    );
}

/// At the ends of the ranges the flags take (roughness 1e-6 and 1e4 cm, the band 1e-6..1e6
/// cycle/m, w up to 10, the shortest baseline) every figure is a finite number, and scales as it
/// must: the band RMS in proportion to the roughness, Gd(n0) with its square.
#[test]
fn every_figure_stays_finite_and_scales_at_the_ends_of_the_ranges() {
    for extra in [
        &["--baseline", "0.1"][..],
        &[
            "--measure",
            "band",
            "--nmin",
            "1e-6",
            "--nmax",
            "1e6",
            "--w",
            "10",
        ],
        &[
            "--measure",
            "band",
            "--nmin",
            "1e-6",
            "--nmax",
            "1e6",
            "--w",
            "0.01",
        ],
        &["--nmin", "1e-6", "--nmax", "1e6", "--baseline", "1e-6"],
    ] {
        let at = |r: &str| {
            report(&[&["--roughness", r, "--vmax", "30", "--step", "10"], extra].concat())
        };
        let (small, one, large) = (at("1e-6"), at("1"), at("1e4"));
        for (r, rep) in [(1e-6, &small), (1.0, &one), (1e4, &large)] {
            let band = first(rep, "band_rms_cm");
            let gd = first(rep, "gd_n0");
            assert!(band.is_finite() && band > 0.0, "{extra:?} {r}: {band}");
            assert!(gd.is_finite() && gd > 0.0, "{extra:?} {r}: {gd}");
            assert!(
                (band / r / first(&one, "band_rms_cm") - 1.0).abs() < 1e-12,
                "{extra:?}: band RMS not proportional at {r}"
            );
            assert!(
                (gd / (r * r) / first(&one, "gd_n0") - 1.0).abs() < 1e-12,
                "{extra:?}: Gd(n0) not quadratic at {r}"
            );
            for p in rep["power_per_m2"].as_array().unwrap() {
                let p = p.as_f64().unwrap_or(f64::NAN);
                assert!(p.is_finite() && p > 0.0, "{extra:?} {r}: power {p}");
            }
        }
    }
}
