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
/// parameters that are all different), for a layout with an axle at the centre of gravity,
/// linear and with every stop touching at rest (gap 0) and rebound damping: the elements act
/// through the same deflections and rates, so they add no dependency and remove none.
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
    let mut stops = params.clone();
    stops.nonlinear = halfcar_core::Nonlinear {
        cb_rebound: Some(vec![4.1e4, 4.3e4, 3.9e4]),
        bump_gap: Some(vec![0.0; 3]),
        bump_k: Some(vec![1.1e6, 1.2e6, 1.3e6]),
        rebound_gap: Some(vec![0.0; 3]),
        rebound_k: Some(vec![2.1e6, 2.2e6, 2.3e6]),
        tyre_radius: None,
    };
    for p in [params, stops] {
        dependencies_are_the_equations(RuntimeModel::new(positions.clone(), p).unwrap());
    }
}

fn dependencies_are_the_equations(car: RuntimeModel) {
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

/// The 8x8 of `vehicles/8x8-stops.toml` (stops both ways, a damper stiffer in rebound) without
/// its tyre radius, which an FMU cannot carry: its road is the importer's input.
fn stops_8x8() -> RuntimeModel {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../vehicles/8x8-stops.toml");
    let file: toml::Table = std::fs::read_to_string(path)
        .expect("the vehicle file")
        .parse()
        .expect("TOML");
    let num = |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
    let axles: Vec<f64> = file["axles"].as_array().unwrap().iter().map(num).collect();
    // A per-axle value is one number for every axle or a list.
    let per_axle = |key: &str| -> Vec<f64> {
        match &file[key] {
            toml::Value::Array(a) => a.iter().map(num).collect(),
            v => vec![num(v); axles.len()],
        }
    };
    let mut p = Params {
        mb: num(&file["mb"]),
        iy: num(&file["iy"]),
        kb: per_axle("kb"),
        cb: per_axle("cb"),
        kw: per_axle("kw"),
        mw: per_axle("mw"),
        nonlinear: Default::default(),
    };
    let n = &mut p.nonlinear;
    n.cb_rebound = Some(per_axle("cb_rebound"));
    n.bump_gap = Some(per_axle("bump_gap"));
    n.bump_k = Some(per_axle("bump_k"));
    n.rebound_gap = Some(per_axle("rebound_gap"));
    n.rebound_k = Some(per_axle("rebound_k"));
    assert!(
        file.contains_key("tyre_radius"),
        "the file still has its envelope"
    );
    RuntimeModel::new(axles, p).unwrap()
}

/// `model` as the runtime FMU runs it: through `resources/vehicle.toml` and its loader.
fn through_resources(model: &RuntimeModel, interface: Interface) -> Instance<RuntimeModel> {
    let dir = std::env::temp_dir().join(format!(
        "halfcar-fmi-it-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let v = Vehicle::new("8x8 with stops", model, 1e-3);
    std::fs::write(dir.join("vehicle.toml"), v.to_toml()).unwrap();
    let setup = halfcar_fmi::resources::load_runtime(Some(&dir)).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(
        setup.model.params(),
        model.params(),
        "the resources round-trip"
    );
    Instance::new(setup, interface)
}

/// What a nonlinear Co-Simulation run gives against core's, per channel: the largest
/// difference and the channel's peak.
struct Compared {
    worst: Vec<(String, f64, f64)>,
    lifted: bool,
    bump: bool,
    rebound: bool,
    bounce: Vec<f64>,
}

/// The stops 8x8 at 40 km/h over a 0.3 m deep, 3 m long pothole with vertical walls (two
/// steps: a wheel drops in, flies into its rebound stop, lands, and meets the far wall, which
/// drives it into its bump stop), fed to the FMU as inputs on
/// communication points at the 1 ms grid and at the wheel times, against core's
/// breakpoint-aware RK4 run of the same model under `contact`.
fn pothole_run(contact: halfcar_core::Contact) -> Compared {
    use halfcar_core::road::{Pothole, Road};
    let mut car = stops_8x8();
    car.set_contact(contact);
    let v = 40.0 / 3.6;
    let road = Pothole::builder()
        .depth(0.3)
        .length(3.0)
        .at_time(0.5, v)
        .unwrap();
    let opts = SimOptions {
        speed: v,
        t_end: 3.0,
        contact,
        ..Default::default()
    };
    let run = record(&car, &road, &opts).expect("runs");
    let l = car.positions().to_vec();
    let mut points: Vec<f64> = (0..=3000).map(|k| k as f64 * 1e-3).collect();
    for li in &l {
        for &x in road.breakpoints() {
            points.push((x + l[0] - li) / v);
        }
    }
    points.sort_by(f64::total_cmp);
    points.dedup();
    let height = |i: usize, t: f64| road.height(v * t - (l[0] - l[i]));
    let mut fmu = through_resources(&car, Interface::CoSimulation);
    let layout = fmu.layout().clone();
    let vr_contact = layout.vr(Var::Contact);
    let code = match contact {
        halfcar_core::Contact::Unilateral => 0,
        halfcar_core::Contact::Linear => 1,
    };
    fmu.set_integer(vr_contact, code).unwrap();
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    assert_eq!(fmu.get_integer(vr_contact).unwrap(), code);
    let channels: Vec<(String, Var, Channel)> = [
        ("bounce".to_string(), Var::State(0), Channel::Bounce),
        ("pitch".into(), Var::State(1), Channel::Pitch),
    ]
    .into_iter()
    .chain((0..4).flat_map(|i| {
        [
            (format!("zw{}", i + 1), Var::State(2 + i), Channel::Wheel(i)),
            (
                format!("defl{}", i + 1),
                Var::Deflection(i),
                Channel::Deflection(i),
            ),
            (
                format!("ftyre{}", i + 1),
                Var::TyreForce(i),
                Channel::TyreForce(i),
            ),
        ]
    }))
    .chain([
        (
            "bounce_accel".into(),
            Var::BounceAccel,
            Channel::BounceAccel,
        ),
        ("pitch_accel".into(), Var::PitchAccel, Channel::PitchAccel),
    ])
    .collect();
    let reference: Vec<&[f64]> = channels
        .iter()
        .map(|(_, _, c)| run.channel(*c).unwrap())
        .collect();
    let mut worst = vec![0.0_f64; channels.len()];
    for w in points.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        for i in 0..4 {
            fmu.set_real(layout.vr(Var::Road(i)), height(i, mid))
                .unwrap();
        }
        fmu.do_step(w[0], w[1] - w[0]).unwrap();
        let k = (w[1] / 1e-3).round();
        if (w[1] - k * 1e-3).abs() < 1e-12 {
            // The road now, its right limit, as the run reports it.
            for i in 0..4 {
                let z = height(i, w[1] + 1e-9);
                fmu.set_real(layout.vr(Var::Road(i)), z).unwrap();
            }
            for (c, (_, var, _)) in channels.iter().enumerate() {
                let got = fmu.get_real(layout.vr(*var)).unwrap();
                worst[c] = worst[c].max((got - reference[c][k as usize]).abs());
            }
        }
    }
    let defl = |i| run.channel(Channel::Deflection(i)).unwrap();
    let p = car.params();
    let nl = &p.nonlinear;
    Compared {
        worst: channels
            .iter()
            .zip(worst)
            .zip(&reference)
            .map(|(((name, _, _), w), r)| {
                (
                    name.clone(),
                    w,
                    r.iter().fold(0.0_f64, |m, v| m.max(v.abs())),
                )
            })
            .collect(),
        // At or below minus the static load: in the air (unilateral) or pulled (linear).
        lifted: (0..4).any(|i| {
            let floor = stops_8x8().tyre_floor()[i];
            run.channel(Channel::TyreForce(i))
                .unwrap()
                .iter()
                .any(|&f| f <= floor + 1e-6)
        }),
        bounce: run.channel(Channel::Bounce).unwrap().to_vec(),
        bump: (0..4).any(|i| {
            let gap = nl.bump_gap.as_ref().unwrap()[i];
            defl(i).iter().any(|&d| -d > gap)
        }),
        rebound: (0..4).any(|i| {
            let gap = nl.rebound_gap.as_ref().unwrap()[i];
            defl(i).iter().any(|&d| d > gap)
        }),
    }
}

/// An FMU of `vehicles/8x8-stops.toml` (through its resources) over a pothole that lifts the
/// wheels and drives them into both stops is core's RK4 run of the same vehicle to rounding
/// (1e-12 of each channel's peak; 1e-16 m and 1e-9 N found), every output, under unilateral
/// contact (the default) and with `contact` set to linear.
#[test]
fn nonlinear_co_simulation_is_cores_rk4() {
    let runs = [
        halfcar_core::Contact::Unilateral,
        halfcar_core::Contact::Linear,
    ]
    .map(|contact| {
        let c = pothole_run(contact);
        for (name, worst, peak) in &c.worst {
            assert!(
                *worst <= 1e-12 * peak.max(1.0),
                "{contact:?} {name}: {worst:e} (peak {peak:e})"
            );
        }
        assert!(c.bump && c.rebound, "{contact:?}: both stops engaged");
        assert!(c.lifted, "{contact:?}: a wheel would leave the ground");
        c
    });
    // The two laws part on this road: `contact` chose the law, the match is not one run twice.
    let apart = runs[0]
        .bounce
        .iter()
        .zip(&runs[1].bounce)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(apart > 1e-3, "{apart:e}");
}

/// The modelDescription declares the parameters of the elements a vehicle has, with their
/// units and start values, and none for a linear vehicle; they and `contact` are settable
/// until the end of initialisation, `contact` only as the Enumeration it is.
#[test]
fn nonlinear_parameters_are_declared_and_settable() {
    let variable = |xml: &str, name: &str| -> Option<(String, Option<String>)> {
        let doc = roxmltree::Document::parse(xml).expect("well-formed XML");
        let v = doc
            .descendants()
            .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))?;
        let t = v.first_element_child().unwrap();
        Some((
            format!(
                "{} {}",
                t.tag_name().name(),
                t.attribute("unit").unwrap_or("")
            ),
            t.attribute("start").map(str::to_string),
        ))
    };
    let linear = model_description(
        &Vehicle::new(
            "8x8",
            &RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap(),
            1e-3,
        ),
        "halfcar",
    );
    for absent in [
        "cb_rebound1",
        "bump_gap1",
        "bump_k1",
        "rebound_gap1",
        "rebound_k1",
    ] {
        assert_eq!(variable(&linear, absent), None, "{absent}");
    }
    let contact = Some(("Enumeration ".to_string(), Some("0".to_string())));
    assert_eq!(variable(&linear, "contact"), contact);
    let car = stops_8x8();
    let stops = model_description(&Vehicle::new("stops", &car, 1e-3), "halfcar");
    let real = |unit: &str, start: &str| Some((format!("Real {unit}"), Some(start.to_string())));
    assert_eq!(variable(&stops, "cb_rebound2"), real("N.s/m", "42000"));
    assert_eq!(variable(&stops, "bump_gap1"), real("m", "0.08"));
    assert_eq!(variable(&stops, "bump_k4"), real("N/m", "2000000"));
    assert_eq!(variable(&stops, "rebound_gap3"), real("m", "0.1"));
    assert_eq!(variable(&stops, "rebound_k1"), real("N/m", "2000000"));
    assert_eq!(variable(&stops, "contact"), contact);
    // The linear vehicle's Real variables are where they were: the stops come after them.
    let line = |xml: &str| {
        xml.lines()
            .find(|l| l.contains(r#"name="mw4""#))
            .map(str::to_string)
    };
    assert_eq!(line(&linear), line(&stops));

    let mut fmu = through_resources(&car, Interface::CoSimulation);
    let l = fmu.layout().clone();
    let bump_k = l.vr(Var::Param(Param::BumpK(0)));
    fmu.set_real(bump_k, 0.0).unwrap();
    assert_eq!(fmu.model().params().nonlinear.bump_k.unwrap()[0], 0.0);
    assert_eq!(fmu.get_real(bump_k).unwrap(), 0.0);
    let gap = l.vr(Var::Param(Param::ReboundGap(2)));
    let e = fmu.set_real(gap, -0.01).unwrap_err();
    assert!(e.to_string().contains("rebound_gap[3] = -0.01"), "{e}");
    let vr = l.vr(Var::Contact);
    let e = fmu.get_real(vr).unwrap_err();
    assert!(
        matches!(e, FmiError::UnknownReference { kind: "Real", .. }),
        "{e}"
    );
    let e = fmu.set_integer(vr, 2).unwrap_err();
    assert_eq!(
        e.to_string(),
        "fmi2SetInteger: contact = 2: allowed is 0 (unilateral) or 1 (linear)"
    );
    assert!(fmu.get_integer(0).is_err(), "zr1 is no Integer");
    fmu.set_integer(vr, 1).unwrap();
    assert_eq!(fmu.model().contact(), halfcar_core::Contact::Linear);
    fmu.enter_initialization().unwrap();
    fmu.exit_initialization().unwrap();
    let e = fmu.set_integer(vr, 0).unwrap_err();
    assert!(
        e.to_string().contains("`contact` is a fixed parameter"),
        "{e}"
    );
    fmu.reset();
    assert_eq!(fmu.model().contact(), halfcar_core::Contact::Unilateral);
    assert_eq!(fmu.model().params(), car.params());
}

/// Whatever the vehicle's name (XML's five special characters, tab, newline, the controls XML
/// 1.0 cannot hold, U+FFFF, text outside the BMP), the modelDescription is well-formed and gives
/// the name back: exactly, or with each character XML cannot hold as U+FFFD.
#[test]
fn any_vehicle_name_gives_a_well_formed_model_description() {
    let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    for (name, back) in [
        ("a&b<c>\"d'e", "a&b<c>\"d'e"),
        ("tab\there, line\nthere\r", "tab\there, line\nthere\r"),
        (
            "bell\u{7}nul\u{0}esc\u{1b}",
            "bell\u{fffd}nul\u{fffd}esc\u{fffd}",
        ),
        ("\u{ffff}\u{fffe}ok", "\u{fffd}\u{fffd}ok"),
        ("8x8 🚚 Straße", "8x8 🚚 Straße"),
    ] {
        let xml = model_description(&Vehicle::new(name, &car, 1e-3), "halfcar");
        let doc = roxmltree::Document::parse(&xml)
            .unwrap_or_else(|e| panic!("{name:?}: not well-formed: {e}"));
        assert_eq!(
            doc.root_element().attribute("modelName"),
            Some(back),
            "{name:?}"
        );
    }
}
