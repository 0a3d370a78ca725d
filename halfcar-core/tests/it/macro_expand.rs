//! The models `halfcar!` generates against the runtime model, the matrices and the physics.
//!
//! The runtime model (`RuntimeModel`, loops over the axles) is the oracle for the unrolled code:
//! on random states, road heights and per-axle parameters both must give the same `ẋ`.

use crate::lcg::Lcg;
use halfcar_core::Contact;
use halfcar_core::road::Step;
use halfcar_core::{
    Channel, LinearModel, MAX_AXLES, Model, Paper4x4, Paper6x6, Paper8x8, Params, RuntimeModel,
    SimOptions, SystemMatrices, halfcar, record,
};

halfcar! {
    /// A 7-axle layout with an axle on the centre of gravity and uneven spacing.
    #[derive(Copy)]
    pub struct Seven { axles: [3.1, 2.2, 1.0, 0.0, -0.7, -1.9, -3.3] }
}

halfcar! {
    /// Integer literals, and a layout entirely behind the centre of gravity.
    struct Rearward { axles: [-1, -2, -4,] }
}

halfcar! {
    /// Positions that look like mathematical constants to clippy.
    struct Constants { axles: [3.14159, 2.71828, 0.5, -1.41421] }
}

/// Physical but non-uniform parameters: every axle different.
fn uneven_params(axles: usize, rng: &mut Lcg) -> Params {
    let mut p = Params::paper(axles);
    p.mb = rng.range(5_000.0, 20_000.0);
    p.iy = rng.range(20_000.0, 90_000.0);
    for i in 0..axles {
        p.kb[i] = rng.range(1e5, 4e5);
        p.cb[i] = rng.range(0.0, 5e4);
        p.kw[i] = rng.range(5e5, 2e6);
        p.mw[i] = rng.range(100.0, 400.0);
    }
    p
}

/// `|a - b| <= 1e-12 max(|a|, |b|)`, componentwise, with a floor at the scale of the vector so
/// that entries that cancel to ~0 are compared absolutely.
fn assert_close(a: &[f64], b: &[f64], what: &str) {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().chain(b).fold(0.0f64, |m, v| m.max(v.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        let tol = 1e-12 * x.abs().max(y.abs()).max(1e-6 * scale);
        assert!((x - y).abs() <= tol, "{what}: entry {k}: {x} vs {y}");
    }
}

/// The generated model and a runtime model of the same layout and parameters agree on `ẋ` for
/// random states and road heights.
fn agrees_with_runtime<M: LinearModel>(mut generated: M, seed: u64) {
    let mut rng = Lcg(seed);
    let positions = generated.positions().to_vec();
    let n = positions.len();
    let params = uneven_params(n, &mut rng);
    generated.set_params(&params).unwrap();
    let runtime = RuntimeModel::new(positions, params).unwrap();
    for trial in 0..200 {
        let mut x = generated.zero_state();
        for v in x.as_mut() {
            *v = 0.1 * rng.signed();
        }
        let mut road = generated.zero_wheels::<f64>();
        for r in road.as_mut() {
            *r = 0.1 * rng.signed();
        }
        let mut dx = generated.zero_state();
        generated.derivative(&x, &road, &mut dx);

        let (xr, roadr) = (x.as_ref().to_vec(), road.as_ref().to_vec());
        let mut dxr = runtime.zero_state();
        runtime.derivative(&xr, &roadr, &mut dxr);
        assert_close(dx.as_ref(), &dxr, &format!("{n} axles, trial {trial}"));
    }
}

#[test]
fn presets_and_a_seven_axle_layout_match_the_runtime_model() {
    agrees_with_runtime(Paper4x4::paper(), 1);
    agrees_with_runtime(Paper6x6::paper(), 2);
    agrees_with_runtime(Paper8x8::paper(), 3);
    agrees_with_runtime(Seven::paper(), 4);
    agrees_with_runtime(Rearward::paper(), 5);
    agrees_with_runtime(Constants::paper(), 9);
}

#[test]
fn expression_form_gives_a_table_1_model_that_matches_the_runtime_model() {
    let car = halfcar!(axles: [2.38, 0.79, -0.79, -2.38]);
    assert_eq!(car.positions(), &[2.38, 0.79, -0.79, -2.38]);
    assert_eq!(car.params(), Params::paper(4));
    agrees_with_runtime(car.clone(), 6);
    // Integer literals, a trailing comma and a centre axle in the expression form too.
    let three = halfcar!(axles: [2, 0, -2,]);
    assert_eq!(three.positions(), &[2.0, 0.0, -2.0]);
    agrees_with_runtime(three, 7);
}

#[test]
fn constants_describe_the_layout() {
    assert_eq!(
        (Paper4x4::AXLES, Paper4x4::DOFS, Paper4x4::STATES),
        (2, 4, 8)
    );
    assert_eq!(
        (Paper6x6::AXLES, Paper6x6::DOFS, Paper6x6::STATES),
        (3, 5, 10)
    );
    assert_eq!(
        (Paper8x8::AXLES, Paper8x8::DOFS, Paper8x8::STATES),
        (4, 6, 12)
    );
    assert_eq!((Seven::AXLES, Seven::STATES), (7, 18));
    assert_eq!(Paper4x4::POSITIONS, [2.38, -2.38]);
    assert_eq!(Paper6x6::POSITIONS, [2.38, 0.0, -2.38]);
    assert_eq!(Paper8x8::POSITIONS, [2.38, 0.79, -0.79, -2.38]);
    assert_eq!(Seven::POSITIONS, [3.1, 2.2, 1.0, 0.0, -0.7, -1.9, -3.3]);
    assert_eq!(Rearward::POSITIONS, [-1.0, -2.0, -4.0]);
    let car = Seven::new();
    assert_eq!(car.axles(), Seven::AXLES);
    assert_eq!(car.zero_state().len(), halfcar_core::states(7));
    assert_eq!(car.zero_wheels::<u8>(), [0u8; 7]);
    assert_eq!(Seven::default(), Seven::paper());
    assert_eq!(halfcar_core::state_names(7).len(), Seven::STATES);
}

#[test]
fn matrices_are_those_of_system_matrices_assemble() {
    let mut rng = Lcg(11);
    let params = uneven_params(7, &mut rng);
    let car = Seven::with_params(&params).unwrap();
    let m = SystemMatrices::assemble(&Seven::POSITIONS, &params);
    assert_eq!(car.mass_matrix().as_slice(), m.mass.as_slice());
    assert_eq!(car.damping_matrix().as_slice(), m.damping.as_slice());
    assert_eq!(car.stiffness_matrix().as_slice(), m.stiffness.as_slice());
    assert_eq!(car.road_matrix().as_slice(), m.road.as_slice());
    assert_eq!(car.road_matrix().shape(), (9, 7));
    // The matrices of the paper's 8x8 in closed form: K_θθ = Σ Kb l², C_zθ = Σ Cb l = 0 by symmetry.
    let apc = Paper8x8::paper();
    let k = apc.stiffness_matrix();
    let l2: f64 = Paper8x8::POSITIONS.iter().map(|l| l * l).sum();
    assert!((k[(1, 1)] - 200_000.0 * l2).abs() < 1e-6);
    assert!(apc.damping_matrix()[(0, 1)].abs() < 1e-9);
}

#[test]
fn derivative_is_the_linear_system_m_q_dd_plus_c_q_d_plus_k_q_eq_b_zr() {
    // An independent check of the unrolled code: ẋ = A x + B z_r from the assembled matrices.
    let mut rng = Lcg(21);
    let params = uneven_params(7, &mut rng);
    let mut car = Seven::with_params(&params).unwrap();
    car.set_contact(Contact::Linear); // the linear system: a tyre that may pull
    let (a, b) = SystemMatrices::assemble(&Seven::POSITIONS, &params).state_space();
    for _ in 0..50 {
        let x: [f64; 18] = core::array::from_fn(|_| 0.05 * rng.signed());
        let zr: [f64; 7] = core::array::from_fn(|_| 0.05 * rng.signed());
        let mut dx = [0.0; 18];
        car.derivative(&x, &zr, &mut dx);
        let expected = &a * nalgebra::DVector::from_row_slice(&x)
            + &b * nalgebra::DVector::from_row_slice(&zr);
        for (k, (got, want)) in dx.iter().zip(expected.iter()).enumerate() {
            let scale = expected.amax();
            assert!(
                (got - want).abs() <= 1e-10 * scale,
                "entry {k}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn equilibrium_and_a_uniform_lift_are_at_rest() {
    let car = Paper8x8::paper();
    let mut dx = [1.0; 12];
    car.derivative(&[0.0; 12], &[0.0; 4], &mut dx);
    assert_eq!(dx, [0.0; 12]);
    // Road, wheels and hull all 5 cm up: no spring is deflected, nothing accelerates.
    let h = 0.05;
    let mut x = [0.0; 12];
    x[0] = h;
    x[2..6].fill(h);
    car.derivative(&x, &[h; 4], &mut dx);
    assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
}

#[test]
fn the_centre_axle_of_the_6x6_exerts_no_pitch_moment() {
    // Paper, section 3: "the central axle does not influence the angular motion of the hull".
    let car = Paper6x6::paper();
    let mut x = [0.0; 10];
    x[3] = 0.1; // centre wheel up 10 cm
    x[8] = 0.3; // and moving up
    let mut dx = [0.0; 10];
    car.derivative(&x, &[0.0; 3], &mut dx);
    assert_eq!(dx[6], 0.0, "pitch acceleration");
    assert!(dx[5] > 0.0, "the hull is pushed up");
    // A front wheel lifted pitches the nose up (θ positive nose up), a rear one nose down.
    let mut front = [0.0; 10];
    front[2] = 0.1;
    car.derivative(&front, &[0.0; 3], &mut dx);
    assert!(dx[6] > 0.0);
    let mut rear = [0.0; 10];
    rear[4] = 0.1;
    car.derivative(&rear, &[0.0; 3], &mut dx);
    assert!(dx[6] < 0.0);
}

#[test]
fn equations_text_names_every_axle_and_drops_zero_levers() {
    let text = Seven::equations();
    for i in 1..=7 {
        for needle in [
            format!("F{i} = Kb{i}·("),
            format!("mw{i}·Zw{i}'' = F{i} − Kw{i}·(Zw{i} − Zr{i})"),
        ] {
            assert!(text.contains(&needle), "missing {needle:?} in\n{text}");
        }
    }
    assert!(
        text.contains("F4 = Kb4·(Zb − Zw4) + Cb4·(Zb' − Zw4')"),
        "{text}"
    );
    assert!(text.contains("F5 = Kb5·(Zb − 0.7·θ − Zw5)"), "{text}");
    assert!(text.contains("F3 = Kb3·(Zb + θ − Zw3)"), "{text}"); // l = 1: no `1·`
    assert!(text.contains("mb·Zb'' = −(F1 + F2 + F3 + F4 + F5 + F6 + F7)"));
    assert!(text.contains("Iy·θ'' = −(3.1·F1 + 2.2·F2 + F3 − 0.7·F5 − 1.9·F6 − 3.3·F7)"));
    let six = Paper6x6::equations();
    assert!(!six.contains("0·θ"), "{six}");
    assert!(six.contains("Iy·θ'' = −(2.38·F1 − 2.38·F3)"), "{six}");
    assert!(Rearward::equations().contains("Iy·θ'' = −(−F1 − 2·F2 − 4·F3)"));
}

#[test]
fn parameters_round_trip_and_are_checked() {
    let mut car = Paper4x4::paper();
    let mut p = Params::paper(2);
    p.kb = vec![150_000.0, 250_000.0];
    car.set_params(&p).unwrap();
    assert_eq!(car.params(), p);
    assert_eq!(car.fixed_params().kb(), &[150_000.0, 250_000.0]);
    car.set_damping([1_000.0, 2_000.0]).unwrap();
    assert_eq!(car.params().cb, [1_000.0, 2_000.0]);
    assert_eq!(car.tyre_stiffness(), &[1_250_000.0; 2]);
    assert!(matches!(
        car.set_params(&Params::paper(3)),
        Err(halfcar_core::LayoutError::ParamsMismatch {
            axles: 2,
            params: 3
        })
    ));
    assert!(car.set_damping([-1.0, 0.0]).is_err());
    assert!(Paper4x4::with_params(&Params::paper(4)).is_err());
    assert_eq!(
        car.params().cb,
        [1_000.0, 2_000.0],
        "a rejected change leaves the model as it was"
    );
}

#[test]
fn a_simulation_of_the_generated_8x8_reproduces_the_runtime_one() {
    let v = 40.0 / 3.6;
    let road = Step::builder().height(0.1).at_time(1.0, v).unwrap();
    let opts = SimOptions {
        speed: v,
        t_end: 3.0,
        ..Default::default()
    };
    let generated = record(&Paper8x8::paper(), &road, &opts).unwrap();
    let runtime = record(
        &RuntimeModel::paper(&Paper8x8::POSITIONS).unwrap(),
        &road,
        &opts,
    )
    .unwrap();
    for channel in [Channel::Bounce, Channel::Pitch] {
        let (g, r) = (
            generated.channel(channel).unwrap(),
            runtime.channel(channel).unwrap(),
        );
        assert_eq!(g.len(), r.len());
        let peak = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(peak > 1e-3, "{channel} moves");
        for (a, b) in g.iter().zip(r) {
            assert!((a - b).abs() <= 1e-9 * peak, "{channel}: {a} vs {b}");
        }
    }
}

#[test]
fn the_largest_layout_the_macro_accepts_is_max_axles() {
    halfcar! {
        struct SixtyFour { axles: [
            32, 31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17,
            16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1,
            -1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12, -13, -14, -15, -16,
            -17, -18, -19, -20, -21, -22, -23, -24, -25, -26, -27, -28, -29, -30, -31, -32,
        ] }
    }
    assert_eq!(SixtyFour::AXLES, MAX_AXLES);
    agrees_with_runtime(SixtyFour::paper(), 8);
}

/// User items named like the generated code's locals and like std items must not capture it.
mod hygiene {
    #![allow(non_upper_case_globals, non_camel_case_types, dead_code)]

    use halfcar_core::{Model, halfcar};

    const x: ::core::primitive::f64 = 1.0;
    const dx: ::core::primitive::f64 = 2.0;
    const zr: ::core::primitive::f64 = 3.0;
    const f1: ::core::primitive::f64 = 4.0;
    const kb: ::core::primitive::f64 = 5.0;
    const params: ::core::primitive::f64 = 6.0;
    const cb: ::core::primitive::f64 = 7.0;
    struct f64;
    struct usize;
    struct Result;
    struct Option;
    trait Default {}
    trait Clone {}

    halfcar! {
        pub struct Shadowed { axles: [1.5, -1.5] }
    }

    #[test]
    fn generated_code_names_everything_by_absolute_path() {
        let car = Shadowed::paper();
        let mut out = [0.0; 8];
        car.derivative(&[0.01; 8], &[0.0; 2], &mut out);
        let local = halfcar!(axles: [1.5, -1.5]);
        let mut again = [0.0; 8];
        local.derivative(&[0.01; 8], &[0.0; 2], &mut again);
        assert_eq!(out, again);
        assert!(out.iter().any(|&v| v != 0.0));
        // And both are the right derivative: the runtime model's (independent code, no macro).
        let oracle = halfcar_core::RuntimeModel::paper(&[1.5, -1.5]).unwrap();
        let mut want = vec![0.0; 8];
        oracle.derivative(&vec![0.01; 8], &vec![0.0; 2], &mut want);
        let scale = want
            .iter()
            .fold(0.0, |m: ::core::primitive::f64, v| m.max(v.abs()));
        assert!(scale > 0.0);
        for (i, (got, w)) in out.iter().zip(&want).enumerate() {
            assert!((got - w).abs() <= 1e-12 * scale, "ẋ[{i}]: {got} vs {w}");
        }
        let mut p = halfcar_core::Params::paper(2);
        p.kb[1] *= 2.0;
        let mut tuned = Shadowed::with_params(&p).unwrap();
        assert_eq!(tuned.params(), p);
        p.mw[0] *= 1.5;
        tuned.set_params(&p).unwrap();
        assert_eq!(tuned.params(), p);
        tuned.set_damping([1.0, 2.0]).unwrap();
        assert_eq!(tuned.params().cb, vec![1.0, 2.0]);
        assert_eq!(tuned.params().kb, p.kb, "set_damping leaves the springs");
    }
}

/// Positions passed through `macro_rules!` fragments arrive in invisible groups.
macro_rules! wrapped {
    ($($l:expr),*) => {
        halfcar!(axles: [$($l),*])
    };
}

#[test]
fn positions_from_macro_rules_fragments_are_read() {
    let car = wrapped!(1.5, 0, -1.5);
    assert_eq!(car.positions(), &[1.5, 0.0, -1.5]);
}
