//! The reproduction's physics: the claims the computation supports, asserted with their
//! numbers; the ones it does not, asserted as failing for the reason found.
//!
//! The computation runs once per test process with the paper's settings.

use std::sync::OnceLock;

use halfcar_core::PaperLayout::{self, EightByEight, FourByFour, SixBySix};
use halfcar_core::cases::PaperSpeed::{self, Kmh10, Kmh40, Kmh60};
use halfcar_paper::{Claim, Reproduction, Settings};

fn paper() -> &'static Reproduction {
    static R: OnceLock<Reproduction> = OnceLock::new();
    R.get_or_init(|| halfcar_paper::compute(&Settings::default()).expect("the reproduction runs"))
}

fn claim(id: &str) -> &'static Claim {
    paper()
        .claims
        .iter()
        .find(|c| c.id == id)
        .unwrap_or_else(|| panic!("claim {id}"))
}

#[track_caller]
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "series of different lengths");
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn every_claim_of_the_contract_is_judged() {
    for id in [
        "bounce-rises-with-speed",
        "pitch-peak-at-40",
        "more-axles-less-bounce",
        "pitch-4x4-equals-6x6",
        "pitch-vanishes-at-high-speed",
        "wheel-climbs-visible",
    ] {
        let c = claim(id);
        assert!(!c.claim.is_empty() && !c.finding.is_empty(), "{id}");
        assert!(c.numbers.is_object(), "{id}");
    }
}

#[test]
fn the_pitch_of_the_4x4_and_the_6x6_is_the_same_to_1e_12() {
    let r = paper();
    for s in PaperSpeed::ALL {
        let (c4, c6) = (r.cases.get(FourByFour, s), r.cases.get(SixBySix, s));
        assert!(max_diff(&c4.pitch, &c6.pitch) <= 1e-12, "{s:?}");
        // ... and the bounce is not: the centre axle carries load.
        assert!(max_diff(&c4.bounce, &c6.bounce) > 1e-3, "{s:?}");
    }
    let c = claim("pitch-4x4-equals-6x6");
    assert!(c.holds);
    assert!(c.numbers["max_abs_diff_pitch"].as_f64().unwrap() <= 1e-12);
}

#[test]
fn more_axles_less_bounce_at_each_speed() {
    let r = paper();
    for s in PaperSpeed::ALL {
        let b = PaperLayout::ALL.map(|v| r.cases.get(v, s).metrics.max_bounce);
        assert!(b[0] > b[1] && b[1] > b[2], "{s:?}: {b:?}");
        // Every peak overshoots the 0.1 m step and stays within 40% of it.
        assert!(b.iter().all(|&x| x > 0.1 && x < 0.14), "{s:?}: {b:?}");
    }
    assert!(claim("more-axles-less-bounce").holds);
}

#[test]
fn the_pitch_vanishes_like_one_over_speed() {
    let r = paper();
    for (s, far) in r.sweep.iter().zip(&r.limit) {
        let (_, flat_to) = s.pitch_plateau_kmh(&r.resolution);
        let tail: Vec<f64> = s
            .points
            .iter()
            .filter(|p| p.speed_kmh() >= flat_to)
            .chain(&far.points)
            .map(|p| p.max_abs_pitch)
            .collect();
        assert!(tail.windows(2).all(|w| w[1] <= w[0]), "{}", s.vehicle);
        // v · θ tends to a constant: the two fastest runs agree to a few per cent.
        let [.., a, b] = far.points.as_slice() else {
            panic!("limit speeds")
        };
        let (va, vb) = (
            a.speed_kmh() * a.max_abs_pitch,
            b.speed_kmh() * b.max_abs_pitch,
        );
        assert!((va - vb).abs() < 0.05 * vb, "{}: {va} vs {vb}", s.vehicle);
        assert!(b.max_abs_pitch < 0.02 * s.pitch_peak().max_abs_pitch);
    }
    assert!(claim("pitch-vanishes-at-high-speed").holds);
}

#[test]
fn each_wheel_climbing_the_step_shows_as_a_local_maximum_at_10_kmh() {
    let r = paper();
    for v in PaperLayout::ALL {
        let run = r.cases.get(v, Kmh10);
        let hits = run.wheel_times();
        assert_eq!(hits.len(), run.axles());
        // Successive maxima, one between each wheel's step and the next one's, each higher.
        let mut last = 0.0;
        for (i, w) in hits.windows(2).enumerate() {
            let maxima = halfcar_paper::judge::local_maxima(&run.t, &run.bounce, w[0], w[1]);
            let top = maxima.iter().map(|m| m.1).fold(f64::MIN, f64::max);
            assert!(!maxima.is_empty(), "{v}: axle {}", i + 1);
            assert!(top > last, "{v}: axle {}", i + 1);
            last = top;
        }
    }
    assert!(claim("wheel-climbs-visible").holds);
}

#[test]
fn claims_the_model_does_not_bear_out_fail_for_the_reason_found() {
    let r = paper();
    let pitch = |v, s| r.cases.get(v, s).metrics.max_abs_pitch;
    let bounce = |v, s| r.cases.get(v, s).metrics.max_bounce;
    // The 4x4's bounce at 10 km/h is above its bounce at 40 km/h.
    assert!(bounce(FourByFour, Kmh10) > bounce(FourByFour, Kmh40) + 1e-3);
    assert!(!claim("bounce-rises-with-speed").holds);
    // 4x4 and 6x6: the largest pitch at 10 and at 40 km/h is the same front-wheel swing, reached
    // before the rear wheel meets the step (0.4284 s after the front at 40 km/h).
    for v in [FourByFour, SixBySix] {
        assert!((pitch(v, Kmh10) - pitch(v, Kmh40)).abs() < 1e-12, "{v}");
        assert!(r.cases.get(v, Kmh40).metrics.t_max_abs_pitch < 1.0 + 4.76 / (40.0 / 3.6));
    }
    let p8 = |s| pitch(EightByEight, s);
    assert!(p8(Kmh40) > p8(Kmh10) && p8(Kmh40) > p8(Kmh60));
    assert!(!claim("pitch-peak-at-40").holds);
    // The 8x8 pitches more than the 4x4 at 40 and 60 km/h.
    assert!(p8(Kmh40) > pitch(FourByFour, Kmh40) && p8(Kmh60) > pitch(FourByFour, Kmh60));
    assert!(!claim("more-axles-less-pitch-4x4-vs-8x8").holds);
}

#[test]
fn the_pitch_peak_sits_where_the_first_rear_wheel_meets_the_step_as_the_front_swing_peaks() {
    let r = paper();
    for (s, t) in r.sweep.iter().zip(&r.timescales) {
        let (lo, hi) = s.pitch_plateau_kmh(&r.resolution);
        // The flat top ends within 2 km/h below the speed at which the first wheel behind the
        // centre of gravity arrives just as the front wheel's swing peaks.
        assert!(
            hi <= t.cut_speed_kmh && t.cut_speed_kmh < hi + 2.0,
            "{}: {hi} vs {}",
            s.vehicle,
            t.cut_speed_kmh
        );
        assert!(
            t.front_swing_time > 0.3 * t.pitch_period && t.front_swing_time < 0.5 * t.pitch_period
        );
        if s.vehicle == EightByEight {
            assert_eq!(lo, hi, "a single peak");
        } else {
            assert_eq!(
                lo,
                s.points[0].speed_kmh(),
                "{}: flat from the lowest speed",
                s.vehicle
            );
        }
    }
}

#[test]
fn rk4_matches_the_exact_solution_and_the_sweep_matches_the_cases() {
    let r = paper();
    for c in &r.cases {
        assert!(
            c.rk4_exact_bounce < 1e-8 && c.rk4_exact_pitch < 1e-8,
            "{:?}",
            c.case
        );
        assert_eq!(c.exact_samples, 10_001);
        assert_eq!((c.t.len(), c.t[c.t.len() - 1]), (10_001, 10.0));
        let s = &r.sweep[c.case.layout.index()];
        assert_eq!(s.vehicle, c.case.layout);
        let p = s.at(c.case.speed).unwrap();
        // The sweep stops 3 s after the rear wheel's step, the cases at 10 s: same peaks.
        assert_eq!(p.max_bounce, c.metrics.max_bounce, "{:?}", c.case);
        assert_eq!(p.max_abs_pitch, c.metrics.max_abs_pitch, "{:?}", c.case);
    }
}
