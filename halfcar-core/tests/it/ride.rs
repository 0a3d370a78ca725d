//! Ride metrics: the ISO 2631-1 weightings against the standard's tables, the single-number
//! values, absorbed power, static loads and lift-off. The frequency-domain random response is
//! checked in halfcar-modal's tests, the `ride` commands in the CLI's.

use halfcar_core::ride::{
    GRAVITY, RideRecorder, WD, WE, WK, absorbed_power, absorbed_power_gain, comfort_verdict,
    exposure, static_loads,
};
use halfcar_core::road::{Iso8608Road, ProfileOptions, RoadClass, RoadPsd};
use halfcar_core::{Model, Params, RuntimeModel, SimOptions, from_kmh, simulate};

/// Nominal 1/3-octave centre frequencies of ISO 2631-1:1997 Table 3, 0.1 to 400 Hz (Hz).
const NOMINAL: [f64; 37] = [
    0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0,
    5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0, 100.0, 125.0, 160.0,
    200.0, 250.0, 315.0, 400.0,
];

/// ISO 2631-1:1997 Table 3, principal frequency weightings, factors × 1000 at the nominal
/// frequencies: Wk (vertical) and Wd (horizontal). The table is reproduced verbatim in public
/// code (e.g. ride-comfort scripts on GitHub that list these 37 + 37 values, including the
/// table's well-known misprint 212 for Wd at 10 Hz, where the defining filter gives 202); the
/// filter parameters are ISO 8041's, as tabulated in the Larson Davis HVM200 Reference Manual,
/// Table 3.1 "Parameters and transfer functions of the frequency weightings (source: ISO 8041)".
const TABLE_WK: [f64; 37] = [
    31.2, 48.6, 79.0, 121.0, 182.0, 263.0, 352.0, 418.0, 459.0, 477.0, 482.0, 484.0, 494.0, 531.0,
    631.0, 804.0, 967.0, 1039.0, 1054.0, 1036.0, 988.0, 902.0, 768.0, 636.0, 513.0, 405.0, 314.0,
    246.0, 186.0, 132.0, 88.7, 54.0, 28.5, 15.2, 7.90, 3.98, 1.95,
];
const TABLE_WD: [f64; 37] = [
    62.4, 97.3, 158.0, 243.0, 365.0, 530.0, 713.0, 853.0, 944.0, 992.0, 1011.0, 1008.0, 968.0,
    890.0, 776.0, 642.0, 512.0, 409.0, 323.0, 253.0, 212.0, 161.0, 125.0, 100.0, 80.0, 63.2, 49.4,
    38.8, 29.5, 21.1, 14.1, 8.63, 4.55, 2.43, 1.26, 0.64, 0.31,
];

#[test]
fn wk_and_wd_magnitudes_match_iso_2631_table_3() {
    // The table rounds to 3 significant figures (<= 0.5 %); 0.7 % allows for that.
    for (k, &f) in NOMINAL.iter().enumerate() {
        let wk = 1000.0 * WK.magnitude(f);
        assert!(
            (wk / TABLE_WK[k] - 1.0).abs() < 7e-3,
            "Wk at {f} Hz: {wk:.3} vs {}",
            TABLE_WK[k]
        );
        let wd = 1000.0 * WD.magnitude(f);
        if f == 10.0 {
            // The table's misprint: the filter, and the neighbouring entries, give 202.
            assert!((wd - 201.7).abs() < 0.5, "Wd at 10 Hz: {wd}");
            continue;
        }
        assert!(
            (wd / TABLE_WD[k] - 1.0).abs() < 7e-3,
            "Wd at {f} Hz: {wd:.3} vs {}",
            TABLE_WD[k]
        );
    }
}

#[test]
fn we_is_the_iso_8041_rotational_weighting() {
    // We: band limits 0.4 and 100 Hz, a-v transition f3 = f4 = 1 Hz with Q4 = 0.63, no step.
    assert_eq!((WE.f1, WE.f2), (0.4, 100.0));
    assert_eq!(WE.transition, Some((Some(1.0), 1.0, 0.63)));
    assert_eq!(WE.step, None);
    // Above its transition it is proportional to 1/f (angular velocity), like Wd an octave lower:
    // the two differ only in f3 = f4, so We(f) = Wd(2f) away from the band limits.
    for f in [2.0, 3.15, 5.0, 8.0] {
        assert!(
            (WE.magnitude(f) / WD.magnitude(2.0 * f) - 1.0).abs() < 0.02,
            "{f} Hz"
        );
        assert!((WE.magnitude(f) * f / (WE.magnitude(2.0 * f) * 2.0 * f) - 1.0).abs() < 0.05);
    }
}

/// At 1 kHz (the default output rate) the bilinear sections stay within 0.5 % of the analogue
/// weighting to 31.5 Hz and 1.5 % to 80 Hz (the warping of the 12.5 Hz transition).
#[test]
fn the_digital_weighting_follows_the_analogue_one_up_to_80_hz() {
    let dt = 1e-3;
    for w in [WK, WE] {
        for f in [0.5, 1.0, 4.0, 8.0, 16.0, 31.5, 63.0, 80.0] {
            let n = (60.0 / dt) as usize;
            let x: Vec<f64> = (0..n)
                .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin())
                .collect();
            let y = w.apply(&x, dt);
            let tail = &y[n / 2..];
            let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
            let gain = rms * 2f64.sqrt();
            assert!(
                (gain / w.magnitude(f) - 1.0).abs() < if f <= 31.5 { 0.005 } else { 0.015 },
                "{} at {f} Hz: {gain} vs {}",
                w.name,
                w.magnitude(f)
            );
        }
    }
}

#[test]
fn single_number_values_of_known_signals() {
    let dt = 1e-3;
    let (a, t) = (0.8, 20.0);
    let n = (t / dt) as usize;
    let sine: Vec<f64> = (0..n)
        .map(|k| a * (2.0 * std::f64::consts::PI * 4.0 * k as f64 * dt).sin())
        .collect();
    let e = exposure(&sine, dt);
    assert!((e.a_w - a / 2f64.sqrt()).abs() < 1e-6);
    // VDV of a sine: (∫ a⁴ sin⁴)^¼ = a (3T/8)^¼.
    assert!((e.vdv / (a * (3.0 * t / 8.0).powf(0.25)) - 1.0).abs() < 1e-6);
    assert!((e.mtvv - e.a_w).abs() < 1e-3);
    assert!((e.crest - 2f64.sqrt()).abs() < 1e-3);
    // One shock in quiet: the crest factor and MTVV see it, the RMS hardly does.
    let mut shock = vec![0.0; n];
    shock[n / 2] = 50.0;
    let s = exposure(&shock, dt);
    assert!(s.crest > 9.0 && s.mtvv > 1.5 && s.a_w < 0.4);
    assert_eq!(comfort_verdict(0.3), "not uncomfortable");
    assert_eq!(
        comfort_verdict(0.9),
        "fairly uncomfortable to uncomfortable"
    );
    assert_eq!(
        comfort_verdict(2.2),
        "very uncomfortable to extremely uncomfortable"
    );
}

#[test]
fn absorbed_power_in_time_and_frequency_agree_and_peak_near_5_hz() {
    let dt = 1e-3;
    for f in [1.0, 2.0, 5.0, 10.0, 20.0] {
        let n = (40.0 / dt) as usize;
        let a: Vec<f64> = (0..n)
            .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin())
            .collect();
        let p = absorbed_power(&a, dt, 10.0);
        assert!(
            (p / (0.5 * absorbed_power_gain(f)) - 1.0).abs() < 0.01,
            "{f} Hz: {p}"
        );
    }
    let best = (1..200)
        .map(|k| k as f64 * 0.1)
        .max_by(|a, b| absorbed_power_gain(*a).total_cmp(&absorbed_power_gain(*b)))
        .unwrap();
    assert!(best > 4.0 && best < 6.0, "peak at {best} Hz");
}

#[test]
fn static_loads_balance_the_weight_and_follow_the_lever_rule() {
    let p = Params::paper(2);
    let loads = static_loads(&[2.38, -2.38], &p, GRAVITY);
    let half = p.mb * GRAVITY / 2.0 + p.mw[0] * GRAVITY;
    assert!((loads[0] - half).abs() < 1e-6 && (loads[1] - half).abs() < 1e-6);
    for positions in [vec![2.38, 0.79, -0.79, -2.38], vec![3.0, 0.5, -2.0]] {
        let n = positions.len();
        let p = Params::paper(n);
        let loads = static_loads(&positions, &p, GRAVITY);
        let total = (p.mb + p.mw.iter().sum::<f64>()) * GRAVITY;
        assert!((loads.iter().sum::<f64>() - total).abs() < 1e-6 * total);
        // Moments about the centre of gravity balance too.
        let moment: f64 = loads
            .iter()
            .zip(&positions)
            .zip(&p.mw)
            .map(|((f, l), m)| (f - m * GRAVITY) * l)
            .sum();
        assert!(moment.abs() < 1e-6 * total);
    }
}

#[test]
fn lift_off_is_detected_on_a_very_rough_road() {
    let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    let loads = static_loads(car.positions(), &car.params(), GRAVITY);
    let run = |class| {
        let road = Iso8608Road::generate(
            RoadPsd::class(class),
            ProfileOptions {
                length: 600.0,
                ..Default::default()
            },
        )
        .unwrap();
        let mut rec = RideRecorder::new(0.0, 3.0, loads.clone());
        let v = from_kmh(60.0);
        simulate(
            &car,
            &road,
            &SimOptions {
                speed: v,
                t_end: 600.0 / v,
                ..Default::default()
            },
            &mut rec,
        )
        .unwrap();
        rec.metrics()
    };
    let smooth = run(RoadClass::A);
    assert!(!smooth.lift_off && smooth.axles.iter().all(|a| a.min_load_ratio > 0.5));
    let rough = run(RoadClass::G);
    assert!(rough.lift_off);
    let a = rough.axles.iter().find(|a| a.lift_off_samples > 0).unwrap();
    // Unilateral contact: the load falls to 0 and no further (the tyre never pulls).
    assert!(
        a.min_load_ratio == 0.0 && a.lift_off_at.unwrap() >= 3.0,
        "{a:?}"
    );
}
