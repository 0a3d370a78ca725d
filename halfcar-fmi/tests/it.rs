//! The glue in Rust, without an importer: Co-Simulation against core's RK4 run, the state at
//! initialisation, parameters and phases, rollbacks, and the modelDescription's dependencies
//! against the equations (perturb each known, see which unknowns move). FMPy runs the FMUs in
//! `halfcar-cli/tests/it/fmu.rs` and `halfcar-fmi/example-8x8/tests/`.

use halfcar_core::integrate::equilibrium;
use halfcar_core::road::Step;
use halfcar_core::{
    Channel, Model, Paper6x6, Paper8x8, Params, RuntimeModel, SimOptions, record, states,
};
use halfcar_fmi::instance::{Instance, Interface, Phase};
use halfcar_fmi::resources::{Setup, Vehicle, load_fixed};
use halfcar_fmi::variables::{Param, Var};
use halfcar_fmi::{FmiError, model_description};

fn started<M: Model>(model: M, interface: Interface) -> Instance<M> {
    let mut fmu = Instance::new(load_fixed(model, None).expect("no resources"), interface);
    fmu.enter_initialization().expect("init");
    fmu.exit_initialization().expect("exit init");
    fmu
}

/// Co-Simulation with communication points on the 1 ms grid and at the wheel times, the road
/// fed as inputs, is core's breakpoint-aware RK4 run of the same case to rounding.
#[test]
fn co_simulation_is_cores_rk4() {
    let car = Paper8x8::paper();
    let v = 40.0 / 3.6;
    let run = record(
        &car,
        &Step::builder().height(0.1).at_time(1.0, v).unwrap(),
        &SimOptions {
            speed: v,
            ..Default::default()
        },
    )
    .expect("runs");
    let bounce = run.channel(Channel::Bounce).unwrap();
    let pitch = run.channel(Channel::Pitch).unwrap();
    let l = car.positions();
    let events: Vec<f64> = l.iter().map(|li| 1.0 + (l[0] - li) / v).collect();
    let mut points: Vec<f64> = (0..=10_000).map(|k| k as f64 * 1e-3).collect();
    points.extend(&events);
    points.sort_by(f64::total_cmp);
    let mut fmu = started(car, Interface::CoSimulation);
    let layout = fmu.layout().clone();
    let road = |t: f64| events.iter().map(move |&e| if t >= e { 0.1 } else { 0.0 });
    let mut worst = 0.0_f64;
    for w in points.windows(2) {
        for (i, z) in road(w[0]).enumerate() {
            fmu.set_real(layout.vr(Var::Road(i)), z).unwrap();
        }
        fmu.do_step(w[0], w[1] - w[0]).unwrap();
        let k = (w[1] / 1e-3).round();
        if (w[1] - k * 1e-3).abs() < 1e-12 {
            let k = k as usize;
            worst = worst
                .max((fmu.get_real(layout.vr(Var::State(0))).unwrap() - bounce[k]).abs())
                .max((fmu.get_real(layout.vr(Var::State(1))).unwrap() - pitch[k]).abs());
        }
    }
    assert!(worst < 1e-12, "{worst:e}");
    assert!((bounce[10_000] - 0.1).abs() < 1e-3);
}

/// A long communication step is split into equal RK4 substeps of at most dt: one step of
/// 10 ms is ten steps of 1 ms.
#[test]
fn substeps_are_at_most_dt() {
    let mut a = started(Paper8x8::paper(), Interface::CoSimulation);
    let mut b = started(Paper8x8::paper(), Interface::CoSimulation);
    for fmu in [&mut a, &mut b] {
        fmu.set_real(0, 0.1).unwrap();
    }
    a.do_step(0.0, 0.01).unwrap();
    for k in 0..10 {
        b.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let (x, y) = (a.states(), b.states());
    let diff = x
        .iter()
        .zip(y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(diff < 1e-15, "{diff:e}");
    // A single 10 ms RK4 step differs by far more: the split is real.
    let mut one = Instance::new(
        Setup {
            model: Paper8x8::paper(),
            dt: 0.01,
            guid: None,
        },
        Interface::CoSimulation,
    );
    one.enter_initialization().unwrap();
    one.exit_initialization().unwrap();
    one.set_real(0, 0.1).unwrap();
    one.do_step(0.0, 0.01).unwrap();
    let far = one
        .states()
        .iter()
        .zip(x)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max);
    assert!(far > 1e-9, "{far:e}");
}

/// At initialisation the state is core's equilibrium on the inputs' heights, at rest: the
/// derivatives vanish.
#[test]
fn initial_state_is_at_rest_on_the_inputs() {
    let car = RuntimeModel::paper(&[2.4, 0.8, -0.8, -2.4]).unwrap();
    let zr = [0.03, -0.01, 0.02, 0.05];
    let mut fmu = Instance::new(
        load_fixed(car.clone(), None).unwrap(),
        Interface::ModelExchange,
    );
    for (i, z) in zr.iter().enumerate() {
        fmu.set_real(i as u32, *z).unwrap();
    }
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    let q = equilibrium(car.positions(), &car.params(), &zr);
    assert_eq!(&fmu.states()[..6], &q[..]);
    assert!(fmu.states()[6..].iter().all(|&v| v == 0.0));
    let mut dx = vec![1.0; states(4)];
    fmu.derivatives(&mut dx).unwrap();
    assert!(dx.iter().all(|d| d.abs() < 1e-9), "{dx:?}");
    // Not the zero state: the road is not level.
    assert!(q[0].abs() > 1e-3);
}

/// Parameters are settable before the end of initialisation (the state then follows them),
/// refused after; a value the model refuses is an error with the model's reason.
#[test]
fn parameters_are_fixed_after_initialisation() {
    let mut fmu = Instance::new(
        load_fixed(Paper6x6::paper(), None).unwrap(),
        Interface::CoSimulation,
    );
    let l = fmu.layout().clone();
    fmu.set_real(l.vr(Var::Param(Param::Mb)), 12_000.0).unwrap();
    fmu.set_real(l.vr(Var::Param(Param::Kw(1))), 2e6).unwrap();
    assert_eq!(fmu.model().params().mb, 12_000.0);
    assert_eq!(fmu.get_real(l.vr(Var::Param(Param::Kw(1)))).unwrap(), 2e6);
    let e = fmu
        .set_real(l.vr(Var::Param(Param::Cb(0))), -1.0)
        .unwrap_err();
    assert!(matches!(e, FmiError::Param { .. }), "{e}");
    assert_eq!(
        fmu.model().params().cb[0],
        28_000.0,
        "a refused value leaves the old one"
    );
    fmu.enter_initialization().unwrap();
    fmu.set_real(l.vr(Var::Road(0)), 0.02).unwrap();
    fmu.exit_initialization().unwrap();
    let e = fmu.set_real(l.vr(Var::Param(Param::Mb)), 1.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "fmi2SetReal: `mb` is a fixed parameter: settable only before fmi2ExitInitializationMode"
    );
    let e = fmu.set_real(l.vr(Var::State(0)), 1.0).unwrap_err();
    assert!(
        e.to_string().contains("`bounce` is calculated by the FMU"),
        "{e}"
    );
    assert!(matches!(
        fmu.get_real(l.len() as u32),
        Err(FmiError::UnknownReference { .. })
    ));
    fmu.reset();
    assert_eq!(
        (fmu.phase(), fmu.model().params().mb),
        (Phase::Instantiated, 11_000.0)
    );
}

/// The state machine: Model Exchange calls on a Co-Simulation instance, a step from another
/// time, a step before initialisation are refused.
#[test]
fn calls_out_of_place_are_refused() {
    let mut cs = Instance::new(
        load_fixed(Paper8x8::paper(), None).unwrap(),
        Interface::CoSimulation,
    );
    assert!(matches!(cs.do_step(0.0, 1e-3), Err(FmiError::Phase { .. })));
    cs.enter_initialization().unwrap();
    cs.exit_initialization().unwrap();
    assert!(cs.set_states(&[0.0; 12]).is_err());
    let e = cs.do_step(0.5, 1e-3).unwrap_err();
    assert!(
        e.to_string()
            .contains("allowed is the instance's time, 0 s"),
        "{e}"
    );
    let mut me = started(Paper8x8::paper(), Interface::ModelExchange);
    assert!(me.do_step(0.0, 1e-3).is_err());
    me.enter_continuous_mode().unwrap();
    assert!(me.set_states(&[0.0; 3]).is_err());
    me.set_states(&[0.01; 12]).unwrap();
    me.terminate().unwrap();
    assert!(me.set_real(0, 0.1).is_err());
}

/// A saved state brings back time, state, inputs and parameters exactly.
#[test]
fn fmu_state_rolls_back() {
    let mut fmu = started(Paper8x8::paper(), Interface::CoSimulation);
    fmu.set_real(0, 0.1).unwrap();
    for k in 0..100 {
        fmu.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let saved = fmu.get_fmu_state();
    let x = fmu.states().to_vec();
    fmu.set_real(1, 0.1).unwrap();
    fmu.do_step(0.1, 0.05).unwrap();
    assert_ne!(fmu.states(), &x[..]);
    fmu.set_fmu_state(&saved);
    assert_eq!(
        (fmu.states(), fmu.time(), fmu.get_real(1).unwrap()),
        (&x[..], 0.1, 0.0)
    );
}

/// `<ModelStructure>` against the equations: perturbing a state or an input moves exactly the
/// derivatives and outputs that list it (structural and numerical dependence agree for
/// parameters that are all different), for a layout with an axle at the centre of gravity.
#[test]
fn declared_dependencies_are_the_equations() {
    let positions = vec![2.38, 0.0, -2.38];
    let params = Params {
        mb: 11_000.0,
        iy: 57_000.0,
        kb: vec![2.1e5, 1.9e5, 2.0e5],
        cb: vec![2.8e4, 3.1e4, 2.6e4],
        kw: vec![1.2e6, 1.3e6, 1.25e6],
        mw: vec![190.0, 200.0, 180.0],
        nonlinear: Default::default(),
    };
    let car = RuntimeModel::new(positions, params).unwrap();
    let xml = model_description(&Vehicle::new("test", &car, 1e-3), "halfcar");
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let structure = doc
        .descendants()
        .find(|n| n.has_tag_name("ModelStructure"))
        .unwrap();
    let declared = |section: &str| -> Vec<(u32, Vec<u32>)> {
        structure
            .children()
            .find(|n| n.has_tag_name(section))
            .unwrap()
            .children()
            .filter(|n| n.has_tag_name("Unknown"))
            .map(|u| {
                let index: u32 = u.attribute("index").unwrap().parse().unwrap();
                let deps = u
                    .attribute("dependencies")
                    .unwrap()
                    .split_whitespace()
                    .map(|d| d.parse().unwrap())
                    .collect();
                (index, deps)
            })
            .collect()
    };
    let mut fmu = started(car, Interface::ModelExchange);
    fmu.enter_continuous_mode().unwrap();
    let layout = fmu.layout().clone();
    // Small enough that every tyre stays loaded (unilateral contact floors a tyre in the air,
    // whose force then moves with nothing).
    let base: Vec<f64> = (0..states(3)).map(|k| 0.001 * (k as f64 + 1.0)).collect();
    fmu.set_states(&base).unwrap();
    let knowns: Vec<u32> = layout
        .iter()
        .filter(|(_, v)| matches!(v, Var::State(_) | Var::Road(_)))
        .map(|(vr, _)| vr)
        .collect();
    for section in ["Outputs", "Derivatives"] {
        let list = declared(section);
        assert!(!list.is_empty());
        for (index, deps) in list {
            let unknown = index - 1;
            let before = fmu.get_real(unknown).unwrap();
            let mut moved = Vec::new();
            for &k in &knowns {
                let mut fmu2 = Instance::new(
                    load_fixed(fmu.model().clone(), None).unwrap(),
                    Interface::ModelExchange,
                );
                fmu2.enter_initialization().unwrap();
                fmu2.exit_initialization().unwrap();
                fmu2.enter_continuous_mode().unwrap();
                let mut x = base.clone();
                match layout.var(k).unwrap() {
                    Var::State(s) => x[s] += 1e-3,
                    Var::Road(i) => fmu2.set_real(layout.vr(Var::Road(i)), 1e-3).unwrap(),
                    _ => unreachable!(),
                }
                fmu2.set_states(&x).unwrap();
                if fmu2.get_real(unknown).unwrap() != before {
                    moved.push(k + 1);
                }
            }
            assert_eq!(moved, deps, "{section} {}", layout.name(unknown));
        }
    }
}
