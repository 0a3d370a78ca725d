//! Verdicts that do not flip with a legal `dt`: every tolerance is the runs' integration error,
//! measured against the exact solution, and that measure is checked against an independent one
//! (step doubling).

use halfcar_core::PaperLayout::{EightByEight, FourByFour, SixBySix};
use halfcar_core::cases::{Case, PaperSpeed};
use halfcar_core::{Channel, Method, record};
use halfcar_paper::{Reproduction, Settings};

fn at(dt: f64) -> Reproduction {
    halfcar_paper::compute(&Settings {
        dt,
        ..Settings::default()
    })
    .expect("the reproduction runs")
}

fn verdicts(r: &Reproduction) -> Vec<(&'static str, bool)> {
    r.claims.iter().map(|c| (c.id, c.holds)).collect()
}

/// 1 ms (the paper's), a finer step, and coarse ones up to 99 % of the smallest stability limit:
/// one set of verdicts. Before the tolerances followed the integration error, the pitch identity
/// failed from 4 ms (1.8e-12 rad against 1e-12) and the pitch's rise with speed flipped at 8 ms.
#[test]
fn every_verdict_is_the_same_at_every_legal_step() {
    let reference = at(1e-3);
    let limit = halfcar_paper::rk4_limit();
    for dt in [5e-4, 4e-3, 8e-3, 0.99 * limit] {
        let r = at(dt);
        assert_eq!(verdicts(&r), verdicts(&reference), "dt = {dt}");
        // The tolerance grows with the error, which grows as dt⁴ (RK4's global order): from
        // 1 ms to 4 ms, about 256 times.
        if dt == 4e-3 {
            let ratio = r.resolution.pitch / reference.resolution.pitch;
            assert!((150.0..400.0).contains(&ratio), "{ratio}");
        }
    }
}

/// The error measured against the exact solution is what step doubling (RK4 at dt and dt/2,
/// Richardson's 16/15) finds, within 5 %, for every layout at 4 ms and 9.9 ms: the tolerance is
/// the run's own error, not a guess.
#[test]
fn the_measured_error_is_the_step_doubling_estimate() {
    for dt in [4e-3, 9.9e-3] {
        let cases = halfcar_paper::cases::run_cases(dt).unwrap();
        for layout in [FourByFour, SixBySix, EightByEight] {
            let case = Case {
                layout,
                speed: PaperSpeed::Kmh40.speed(),
            };
            let vehicle = layout.vehicle();
            let run = |h: f64| record(&vehicle, &case.road(), &case.options(Method::Rk4, h));
            let (full, half) = (run(dt).unwrap(), run(dt / 2.0).unwrap());
            let doubling = |c: Channel| {
                let (a, b) = (full.channel(c).unwrap(), half.channel(c).unwrap());
                a.iter()
                    .zip(b.iter().step_by(2))
                    .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                    * 16.0
                    / 15.0
            };
            let measured = cases.get(layout, PaperSpeed::Kmh40);
            for (what, m, d) in [
                (
                    "bounce",
                    measured.rk4_exact_bounce,
                    doubling(Channel::Bounce),
                ),
                ("pitch", measured.rk4_exact_pitch, doubling(Channel::Pitch)),
            ] {
                assert!(
                    (m / d - 1.0).abs() < 0.05,
                    "{layout} {what} dt = {dt}: {m} vs {d}"
                );
            }
        }
    }
}

/// Widened to the integration error, the pitch identity still tells the 6x6 from the 8x8: at
/// 99 % of the stability limit its tolerance (1.3e-5 rad) is under 1e-2 of the 4x4-8x8 difference, so a
/// centre axle off the centre of gravity would still fail it.
#[test]
fn the_widened_tolerance_still_separates_the_layouts() {
    let r = at(0.99 * halfcar_paper::rk4_limit());
    let c = r
        .claims
        .iter()
        .find(|c| c.id == "pitch-4x4-equals-6x6")
        .unwrap();
    let tolerance = c.numbers["tolerance"].as_f64().unwrap();
    assert!(c.holds, "{}", c.finding);
    assert!(
        c.finding.contains("equal to within the integration error"),
        "{}",
        c.finding
    );
    for s in ["10", "40", "60"] {
        let apart = c.numbers["by_speed"][s]["max_abs_diff_pitch_4x4_8x8"]
            .as_f64()
            .unwrap();
        assert!(tolerance < 1e-2 * apart, "{s}: {tolerance} vs {apart}");
    }
}

/// The paper's RK4 warning is `simulate`'s, for each of its models above half its limit: at
/// 9.9 ms only the re-damped 4x4 (the smallest limit), at 1 ms none.
#[test]
fn a_step_near_a_models_limit_is_warned_of_as_simulate_warns() {
    assert!(halfcar_paper::rk4_warnings(1e-3).is_empty());
    let w = halfcar_paper::rk4_warnings(9.9e-3);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with("the 4x4 with the 8x8's total damping: dt = 0.0099 s is 99 % of the RK4 stability limit 0.009975 s"),
        "{}",
        w[0]
    );
}
