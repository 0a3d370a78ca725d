//! What the model can answer: layouts the hull cannot stand on, tolerances and bands that
//! cannot be met, and warnings about accuracy; robust statistics and refined peaks.
use halfcar_core::Contact;

use halfcar_core::check::OutOfRange;
use halfcar_core::integrate::{Initial, MIN_PITCH_RATIO, check_model, check_statics, warnings};
use halfcar_core::road::{
    CosineBump, Iso8608Road, ProfileOptions, RoadClass, RoadError, RoadPsd, Step,
};
use halfcar_core::{
    Channel, LinearModel, Method, Metrics, Model, Paper4x4, Paper8x8, Params, RuntimeModel,
    SimError, SimOptions, record, simulate,
};

#[test]
fn a_layout_behind_the_centre_of_gravity_is_refused_naming_the_axle_and_its_load() {
    let e = check_statics(&[-1.0, -2.0], &Params::paper(2)).unwrap_err();
    let SimError::AxleLoad { axle, load, .. } = e else {
        panic!("{e}")
    };
    // Lever rule: the rear axle would pull the hull's whole weight down, less its wheel.
    let w = 11_000.0 * 9.806_65;
    assert_eq!(axle, 2);
    assert!((load - (-w + 190.0 * 9.806_65)).abs() < 1e-6 * w, "{load}");
    assert!(
        e.to_string()
            .starts_with("static load on axle 2 is -106000 N"),
        "{e}"
    );
    // check_model asks it (as every CLI command does); the equations themselves stay well posed.
    let car = RuntimeModel::paper(&[-1.0, -2.0]).unwrap();
    assert!(matches!(
        check_model(&car),
        Err(SimError::AxleLoad { axle: 2, .. })
    ));
    // Under unilateral contact (the default) the unloaded axle is refused by the run too: its
    // wheel would never touch the road.
    let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let e = simulate(&car, &step, &SimOptions::default(), &mut Metrics::default()).unwrap_err();
    assert!(
        matches!(e, SimError::UnloadedContact { axle: 2, .. }),
        "{e}"
    );
    let opts = SimOptions {
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    simulate(&car, &step, &opts, &mut Metrics::default()).unwrap();
    // A layout with its centre of gravity between the axles stands.
    check_statics(&[0.5, -4.0], &Params::paper(2)).unwrap();
}

#[test]
fn axles_too_close_for_a_pitch_stiffness_are_refused() {
    for l in [[1e-9, 0.0], [1e-12, 0.0], [10.000001, 10.0]] {
        let e = check_model(&RuntimeModel::paper(&l).unwrap()).unwrap_err();
        assert!(
            matches!(e, SimError::IllConditionedPitch { .. }),
            "{l:?}: {e}"
        );
    }
    // A 10 cm wheelbase is odd but well posed: its pitch frequency is no noise.
    check_model(&RuntimeModel::paper(&[0.05, -0.05]).unwrap()).unwrap();
    let e = check_model(&RuntimeModel::paper(&[1e-9, 0.0]).unwrap()).unwrap_err();
    let SimError::IllConditionedPitch { needed, .. } = e else {
        unreachable!()
    };
    // The suggested wheelbase passes (to within its two digits).
    let ok = RuntimeModel::paper(&[1.2 * needed, 0.0]).unwrap();
    assert!(
        halfcar_core::integrate::pitch_conditioning(ok.positions(), &ok.params()) > MIN_PITCH_RATIO
    );
}

#[test]
fn dopri5_tolerances_are_in_0_to_0_1() {
    let car = Paper4x4::paper();
    for (rtol, atol, ok) in [
        (1.0, 1e-12, false),
        (1e-9, 1e10, false),
        (0.1, 0.1, true),
        (0.0, 1e-9, false),
    ] {
        let o = SimOptions {
            method: Method::Dopri5,
            rtol,
            atol,
            contact: Contact::Linear,
            ..SimOptions::default()
        };
        let r = o.validate(&car);
        assert_eq!(r.is_ok(), ok, "{rtol} {atol}: {r:?}");
    }
}

#[test]
fn a_random_road_band_the_profile_cannot_hold_is_refused() {
    let psd = RoadPsd::class(RoadClass::C);
    let coarse = ProfileOptions {
        dx: 1000.0,
        ..ProfileOptions::default()
    };
    let e = Iso8608Road::generate(psd, coarse).unwrap_err();
    assert!(
        matches!(e, RoadError::OutOfRange(OutOfRange { field: "nmax", .. })),
        "{e}"
    );
    let short = ProfileOptions {
        length: 50.0,
        ..ProfileOptions::default()
    };
    let e = Iso8608Road::generate(psd, short).unwrap_err();
    assert!(
        matches!(e, RoadError::OutOfRange(OutOfRange { field: "nmin", .. })),
        "{e}"
    );
    Iso8608Road::generate(
        psd,
        ProfileOptions {
            length: 100.0,
            ..ProfileOptions::default()
        },
    )
    .unwrap();
}

#[test]
fn a_step_near_the_rk4_limit_warns_with_the_error_per_step() {
    let mut p = Params::paper(2);
    p.kw = vec![1.25e8; 2]; // stiff tyres: the wheel hop mode limits the step
    let car = RuntimeModel::new(vec![2.38, -2.38], p).unwrap();
    let limit = car.matrices().rk4_stability_limit();
    let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let near = SimOptions {
        speed: 10.0,
        dt: 0.9 * limit,
        t_end: 2.0,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let w = warnings(&car, &step, &near);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("90 % of the RK4 stability limit"), "{}", w[0]);
    // The accuracy it names is real: the run is far from the exact solution.
    let rk4 = record(&car, &step, &near).unwrap();
    let exact = record(
        &car,
        &step,
        &SimOptions {
            method: Method::Exact,
            ..near.clone()
        },
    )
    .unwrap();
    let diff = rk4
        .channel(Channel::Wheel(0))
        .unwrap()
        .iter()
        .zip(exact.channel(Channel::Wheel(0)).unwrap())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(diff > 1e-3, "{diff}");
    // Well below it, and on the paper's cases, no warning.
    let far = SimOptions {
        dt: 0.05 * limit,
        ..near.clone()
    };
    assert!(warnings(&car, &step, &far).is_empty());
    assert!(warnings(&Paper8x8::paper(), &step, &SimOptions::default()).is_empty());
}

#[test]
fn an_obstacle_shorter_than_a_few_output_steps_warns() {
    let car = Paper4x4::paper();
    let opts = SimOptions {
        speed: 60.0 / 3.6,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let short = CosineBump::builder()
        .height(0.1)
        .length(0.005)
        .at_distance(10.0)
        .unwrap();
    let w = warnings(&car, &short, &opts);
    assert_eq!(w.len(), 1);
    assert!(
        w[0].contains("bump length (0.005 m) is crossed in 0.3 output steps"),
        "{}",
        w[0]
    );
    assert!(
        warnings(
            &car,
            &CosineBump::builder()
                .height(0.1)
                .length(0.5)
                .at_distance(10.0)
                .unwrap(),
            &opts
        )
        .is_empty()
    );
}

#[test]
fn rms_scales_with_the_road_from_1e_minus_194_to_1e300() {
    // The model is linear: every figure scales with the road. RMS of 1e-194 values is 1e-194.
    let car = Paper4x4::paper();
    let opts = SimOptions {
        speed: 10.0,
        t_end: 3.0,
        initial: Initial::Zero,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let run = |h: f64| {
        let mut m = Metrics::default();
        simulate(
            &car,
            &Step::builder().height(h).at_distance(10.0).unwrap(),
            &opts,
            &mut m,
        )
        .unwrap();
        m
    };
    let unit = run(1.0);
    for h in [1e-194, 1e-300, 1e250] {
        let m = run(h);
        m.check_finite().unwrap();
        for (a, b) in unit.channels.iter().zip(&m.channels) {
            if a.rms == 0.0 {
                continue;
            }
            let ratio = b.rms / (h * a.rms);
            assert!(
                (ratio - 1.0).abs() < 1e-9,
                "{} at {h}: {} vs {}",
                a.channel,
                b.rms,
                h * a.rms
            );
            assert!(
                (b.max / (h * a.max) - 1.0).abs() < 1e-9 || a.max == 0.0,
                "{} at {h}: {:e} vs {:e}",
                a.channel,
                b.max,
                h * a.max
            );
        }
    }
}

#[test]
fn an_output_beyond_f64_is_an_error_not_inf() {
    // Tyre forces Kw (zr - Zw) of a 1e303 m step overflow where the state does not yet.
    let car = Paper4x4::paper();
    let opts = SimOptions {
        speed: 10.0,
        t_end: 1.0,
        initial: Initial::Zero,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let mut m = Metrics::default();
    let r = simulate(
        &car,
        &Step::builder().height(1e303).at_distance(0.0).unwrap(),
        &opts,
        &mut m,
    );
    let failed = r.is_err() || m.check_finite().is_err();
    assert!(failed, "{:?}", m.channel(Channel::TyreForce(0)));
}

#[test]
fn peaks_are_refined_between_samples() {
    // A coarse output step against a fine one: the refined peaks of the coarse run are within
    // the Hermite bound of the fine run's, where the sampled ones are max|y''| dt²/8 off.
    let car = Paper8x8::paper();
    let bump = halfcar_core::road::HalfSineBump::builder()
        .height(0.08)
        .length(1.0)
        .at_distance(20.0)
        .unwrap();
    let fine_opts = SimOptions {
        speed: 15.0,
        t_end: 3.0,
        dt: 1e-4,
        method: Method::Dopri5,
        rtol: 1e-11,
        atol: 1e-13,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let mut fine = Metrics::default();
    simulate(&car, &bump, &fine_opts, &mut fine).unwrap();
    let coarse_opts = SimOptions {
        dt: 2e-2,
        ..fine_opts.clone()
    };
    let mut coarse = Metrics::default();
    simulate(&car, &bump, &coarse_opts, &mut coarse).unwrap();
    let sampled = record(&car, &bump, &coarse_opts).unwrap();
    let mut gained = 0;
    for name in [
        Channel::Bounce,
        Channel::Pitch,
        Channel::Wheel(0),
        Channel::Wheel(3),
        Channel::Deflection(0),
        Channel::Deflection(3),
    ] {
        let (f, c) = (fine.channel(name).unwrap(), coarse.channel(name).unwrap());
        let s = sampled
            .channel(name)
            .unwrap()
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let scale = f.max_abs();
        // The refined peak is much closer to the true one than the sampled one.
        assert!(
            (c.max - f.max).abs() <= 2e-3 * scale,
            "{name}: refined {} fine {} sampled {s}",
            c.max,
            f.max
        );
        assert!(c.max >= s, "{name}");
        if (s - f.max).abs() > 4.0 * (c.max - f.max).abs() {
            gained += 1;
        }
    }
    assert!(
        gained >= 3,
        "refinement should beat the samples on most channels ({gained})"
    );
}

#[test]
fn a_bump_shorter_than_one_output_step_is_not_missed() {
    // 5 mm long and 5 cm high at 60 km/h: the wheel crosses it in 0.3 ms, a third of the 1 ms
    // output step, so no output row sees it. The peaks must still be the response's: against a
    // run with 500 output samples on the bump, for every channel, by both RK4 and dopri5.
    let car = Paper8x8::paper();
    let bump = CosineBump::builder()
        .height(0.05)
        .length(0.005)
        .at_distance(16.67)
        .unwrap();
    let coarse = |method| SimOptions {
        speed: 60.0 / 3.6,
        t_end: 1.6,
        method,
        contact: Contact::Linear,
        ..SimOptions::default()
    };
    let fine_opts = SimOptions {
        dt: 6e-7,
        ..coarse(Method::Dopri5)
    };
    let mut fine = Metrics::default();
    simulate(&car, &bump, &fine_opts, &mut fine).unwrap();
    // The reference sees the crest: the tyre force there is Kw h, as the wheel has barely moved.
    let crest = fine.channel(Channel::TyreForce(0)).unwrap().max;
    assert!((crest - 1.25e6 * 0.05).abs() < 0.01 * crest, "{crest}");
    let rows = record(&car, &bump, &coarse(Method::Rk4)).unwrap();
    let zr1 = rows.channel(Channel::Road(0)).unwrap();
    assert!(zr1.iter().all(|&z| z == 0.0), "the rows never see the bump");
    for method in [Method::Rk4, Method::Dopri5] {
        let mut m = Metrics::default();
        simulate(&car, &bump, &coarse(method), &mut m).unwrap();
        for (c, f) in m.channels.iter().zip(&fine.channels) {
            // The crest is a step's end and the integration through the bump as good as the
            // fine run's: peaks within 2e-5 of the channel's range. The hull's accelerations
            // peak later, away from the bump, where they are sampled at the output step and
            // are within max|y''| dt²/8 (about 2e-4 of their range here).
            let range = f.max - f.min;
            let share = if matches!(c.channel, Channel::BounceAccel | Channel::PitchAccel) {
                1e-3
            } else {
                2e-5
            };
            let tol = share * range + 1e-15;
            assert!(
                (c.max - f.max).abs() <= tol && (c.min - f.min).abs() <= tol,
                "{method:?} {}: max {} vs {}, min {} vs {}",
                c.channel,
                c.max,
                f.max,
                c.min,
                f.min
            );
        }
    }
}
