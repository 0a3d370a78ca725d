//! The integrators against the exact solution and against the physics of the step.
use halfcar_core::Contact;

use halfcar_core::cases::{Case, paper_cases};
use halfcar_core::road::{HalfSineBump, Ramp, Road, Sampled};
use halfcar_core::{
    Channel, LinearModel, Method, Model, PaperLayout, Response, RuntimeModel, SimOptions, Vehicle,
    from_kmh, record, with_vehicle,
};

fn runtime(case: &Case) -> RuntimeModel {
    RuntimeModel::paper(case.positions()).unwrap()
}

fn max_diff(a: &Response, b: &Response, channel: Channel) -> f64 {
    let (x, y) = (a.channel(channel).unwrap(), b.channel(channel).unwrap());
    assert_eq!(x.len(), y.len());
    x.iter()
        .zip(y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

#[test]
fn rk4_at_1ms_matches_the_exact_solution_on_the_paper_cases() {
    for case in paper_cases() {
        // Both implementations of each layout: the macro-generated preset and the runtime model.
        for vehicle in [
            case.layout.vehicle(),
            Vehicle::Runtime(case.layout.runtime()),
        ] {
            let (rk4, exact) = with_vehicle!(&vehicle, car => (
                record(car, &case.road(), &case.options(Method::Rk4, 1e-3)).unwrap(),
                record(car, &case.road(), &case.options(Method::Exact, 1e-3)).unwrap(),
            ));
            let db = max_diff(&rk4, &exact, Channel::Bounce);
            let dp = max_diff(&rk4, &exact, Channel::Pitch);
            assert!(
                db < 1e-8 && dp < 1e-8,
                "{case:?}: bounce {db:e} m, pitch {dp:e} rad"
            );
            for i in 0..vehicle.axles() {
                let dw = max_diff(&rk4, &exact, Channel::Wheel(i));
                assert!(dw < 1e-7, "{case:?}: wheel {} {dw:e} m", i + 1);
            }
        }
    }
}

#[test]
fn rk4_error_falls_sixteenfold_when_the_step_halves() {
    let case = Case {
        layout: PaperLayout::EightByEight,
        speed: from_kmh(40.0),
    };
    let car = runtime(&case);
    // Errors at the common output times of both steps (every 8 ms).
    let err = |dt: f64| {
        let mut opts = case.options(Method::Rk4, dt);
        opts.t_end = 4.0;
        let rk4 = record(&car, &case.road(), &opts).unwrap();
        opts.method = Method::Exact;
        let exact = record(&car, &case.road(), &opts).unwrap();
        let stride = (8e-3 / dt).round() as usize;
        let (a, b) = (
            rk4.channel(Channel::Bounce).unwrap(),
            exact.channel(Channel::Bounce).unwrap(),
        );
        a.iter()
            .zip(b)
            .step_by(stride)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2, e3, e4) = (err(8e-3), err(4e-3), err(2e-3), err(1e-3));
    eprintln!(
        "{e1:e} {e2:e} {e3:e} {e4:e}: ratios {} {} {}",
        e1 / e2,
        e2 / e3,
        e3 / e4
    );
    // The observed order tends to 4 from above as the step shrinks (21.8x, 18.8x, 17.4x here).
    let order = |coarse: f64, fine: f64| (coarse / fine).log2();
    assert!(
        order(e2, e3) > order(e3, e4),
        "the ratio should approach 16"
    );
    assert!(
        (3.8..4.2).contains(&order(e3, e4)),
        "order {}",
        order(e3, e4)
    );
}

#[test]
fn dopri5_matches_the_exact_solution() {
    for case in paper_cases().into_iter().step_by(2) {
        let car = runtime(&case);
        let d = record(&car, &case.road(), &case.options(Method::Dopri5, 1e-3)).unwrap();
        let exact = record(&car, &case.road(), &case.options(Method::Exact, 1e-3)).unwrap();
        let db = max_diff(&d, &exact, Channel::Bounce);
        let dp = max_diff(&d, &exact, Channel::Pitch);
        assert!(
            db < 1e-8 && dp < 1e-8,
            "{case:?}: bounce {db:e}, pitch {dp:e}"
        );
    }
}

#[test]
fn after_the_step_the_vehicle_rests_on_it() {
    for case in paper_cases() {
        let car = runtime(&case);
        let h = 0.1;
        let r = record(&car, &case.road(), &case.options(Method::Exact, 1e-3)).unwrap();
        let last = r.row(r.len() - 1);
        let col = |c: Channel| c.index(car.axles()).unwrap();
        assert!((last[col(Channel::Bounce)] - h).abs() < 1e-6, "{case:?}");
        assert!(last[col(Channel::Pitch)].abs() < 1e-6, "{case:?}");
        for i in 0..car.axles() {
            assert!((last[col(Channel::Wheel(i))] - h).abs() < 1e-6);
            assert!(last[col(Channel::TyreForce(i))].abs() < 1.0);
        }
    }
}

#[test]
fn the_response_is_linear_in_the_step_height() {
    let case = Case {
        layout: PaperLayout::SixBySix,
        speed: from_kmh(40.0),
    };
    let car = runtime(&case);
    // A 0.25 m drop lifts the wheels, and unilateral contact is not linear once one lifts: the
    // linear model's tyre pulls, and is linear.
    let opts = SimOptions {
        contact: Contact::Linear,
        ..case.options(Method::Rk4, 1e-3)
    };
    let a = record(&car, &case.road_of_height(0.1), &opts).unwrap();
    let b = record(&car, &case.road_of_height(-0.25), &opts).unwrap();
    // Rounding is relative to each channel's scale (tyre forces cancel Kw·zr against Kw·Zw).
    for c in a.channels().skip(1) {
        let (ca, cb) = (a.channel(c).unwrap(), b.channel(c).unwrap());
        let scale = ca.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (va, vb) in ca.iter().zip(cb) {
            assert!((vb + 2.5 * va).abs() <= 1e-12 * scale, "{c}: {va} {vb}");
        }
    }
}

#[test]
fn the_pitch_of_the_4x4_and_the_6x6_is_the_same() {
    for speed_kmh in [10.0, 40.0, 60.0] {
        let c4 = Case {
            layout: PaperLayout::FourByFour,
            speed: from_kmh(speed_kmh),
        };
        let c6 = Case {
            layout: PaperLayout::SixBySix,
            speed: from_kmh(speed_kmh),
        };
        let p4 = record(&runtime(&c4), &c4.road(), &c4.options(Method::Rk4, 1e-3)).unwrap();
        let p6 = record(&runtime(&c6), &c6.road(), &c6.options(Method::Rk4, 1e-3)).unwrap();
        let d = max_diff(&p4, &p6, Channel::Pitch);
        assert!(d < 1e-12, "{speed_kmh} km/h: {d:e} rad");
        // ... while the bounce is not: the centre axle carries load.
        assert!(max_diff(&p4, &p6, Channel::Bounce) > 1e-3);
    }
}

#[test]
fn output_times_are_computed_on_the_grid() {
    let case = Case {
        layout: PaperLayout::FourByFour,
        speed: from_kmh(60.0),
    };
    let mut opts = case.options(Method::Rk4, 1e-3);
    opts.t_end = 3.0;
    let r = record(&runtime(&case), &case.road(), &opts).unwrap();
    let t = r.channel(Channel::Time).unwrap();
    assert_eq!(t.len(), 3001);
    for (k, &tk) in t.iter().enumerate() {
        assert_eq!(tk, k as f64 * 1e-3);
    }
}

#[test]
fn each_wheel_meets_the_step_its_delay_after_the_front_wheel() {
    // Road under wheel i at t is z_r1(t - (l1 - li)/v): read it back from the zr columns.
    let case = Case {
        layout: PaperLayout::EightByEight,
        speed: from_kmh(10.0),
    };
    let r = record(
        &runtime(&case),
        &case.road(),
        &case.options(Method::Rk4, 1e-3),
    )
    .unwrap();
    let t = r.channel(Channel::Time).unwrap();
    for (i, l) in case.positions().iter().enumerate() {
        let zr = r.channel(Channel::Road(i)).unwrap();
        let first = t[zr.iter().position(|&z| z > 0.05).unwrap()];
        let tau = (2.38 - l) / case.speed;
        assert!(
            first >= 1.0 + tau - 1e-12 && first < 1.0 + tau + 1e-3,
            "wheel {}",
            i + 1
        );
    }
}

#[test]
fn exact_and_rk4_agree_on_ramps_and_sampled_roads_and_rk4_on_bumps() {
    let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
    let opts = SimOptions {
        speed: 15.0,
        t_end: 4.0,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let ramp = Ramp::builder()
        .height(0.08)
        .length(3.0)
        .at_distance(5.0)
        .unwrap();
    let sampled = Sampled::new(
        vec![3.0, 4.0, 4.5, 6.0, 9.0],
        vec![0.0, 0.03, -0.02, 0.01, 0.0],
    )
    .unwrap();
    let roads: [&dyn Road; 2] = [&ramp, &sampled];
    for road in roads {
        let a = record(&car, road, &opts).unwrap();
        let b = record(
            &car,
            road,
            &SimOptions {
                method: Method::Exact,
                ..opts.clone()
            },
        )
        .unwrap();
        assert!(max_diff(&a, &b, Channel::Bounce) < 1e-9, "{}", road.name());
        assert!(max_diff(&a, &b, Channel::Pitch) < 1e-9, "{}", road.name());
    }
    // A smooth bump: RK4 and DOPRI5 (independent methods) agree.
    let bump = HalfSineBump::builder()
        .height(0.05)
        .length(1.2)
        .at_distance(6.0)
        .unwrap();
    let a = record(&car, &bump, &opts).unwrap();
    let b = record(
        &car,
        &bump,
        &SimOptions {
            method: Method::Dopri5,
            ..opts.clone()
        },
    )
    .unwrap();
    assert!(max_diff(&a, &b, Channel::Bounce) < 1e-8);
    assert!(
        record(
            &car,
            &bump,
            &SimOptions {
                method: Method::Exact,
                ..opts
            }
        )
        .is_err()
    );
}

#[test]
fn a_step_above_the_stability_limit_is_refused_with_the_limit() {
    let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    let limit = car.matrices().rk4_stability_limit();
    let opts = SimOptions {
        dt: limit * 1.01,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let e = record(
        &car,
        &Case {
            layout: PaperLayout::FourByFour,
            speed: from_kmh(40.0),
        }
        .road(),
        &opts,
    )
    .unwrap_err();
    assert!(
        matches!(e, halfcar_core::SimError::StepAboveStabilityLimit { .. }),
        "{e}"
    );
    // Just below the limit RK4 is stable: the response stays bounded by the step's scale.
    let opts = SimOptions {
        dt: limit * 0.98,
        t_end: 20.0,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let r = record(
        &car,
        &Case {
            layout: PaperLayout::FourByFour,
            speed: from_kmh(40.0),
        }
        .road(),
        &opts,
    )
    .unwrap();
    assert!(
        r.channel(Channel::Bounce)
            .unwrap()
            .iter()
            .all(|b| b.abs() < 1.0)
    );
}
