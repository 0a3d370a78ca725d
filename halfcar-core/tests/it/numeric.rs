//! Numerical faults are errors, not garbage: a state that stops being finite ends the run with
//! the time and the state component named (and no non-finite sample reaches an observer);
//! parameters whose ratios overflow are refused before any step; an adaptive step that cannot
//! meet its tolerance says so. The binary's cases are in `docs/errors.md` (section
//! `errors_numeric`, rendered from the CLI tests' `errors_numeric.rs`).

use halfcar_core::check::OutOfRange;
use halfcar_core::road::Step;
use halfcar_core::{
    Method, Observer, Params, RuntimeModel, Sample, SimError, SimOptions, Vehicle,
    integrate::MAX_STEPS, simulate, state_names, with_vehicle,
};

/// Counts samples and checks each is finite: nothing past the fault may be handed on.
#[derive(Default)]
struct FiniteOnly {
    samples: usize,
    last_t: f64,
}

impl Observer for FiniteOnly {
    fn observe(&mut self, s: &Sample<'_>) {
        assert!(
            s.state.iter().chain(s.rate).all(|v| v.is_finite()),
            "non-finite sample handed on at t = {}",
            s.t
        );
        self.samples += 1;
        self.last_t = s.t;
    }
}

/// A step so high that `Kw·h` overflows once a wheel is on it: every method must stop at the
/// first output time after the front wheel meets it, naming the component, with only finite
/// samples before.
#[test]
fn an_overflowing_state_stops_every_method_at_its_time() {
    let v = 10.0;
    for vehicle in [Vehicle::preset("8x8"), Vehicle::runtime_preset("4x4")] {
        let vehicle = vehicle.unwrap();
        for method in [Method::Rk4, Method::Dopri5, Method::Exact] {
            let opts = SimOptions {
                speed: v,
                t_end: 3.0,
                dt: 1e-3,
                method,
                ..SimOptions::default()
            };
            let road = Step::builder().height(1e307).at_time(1.0, v).unwrap(); // met by the front wheel at t = 1 s
            let mut seen = FiniteOnly::default();
            let e = with_vehicle!(vehicle, m => simulate(m, &road, &opts, &mut seen)).unwrap_err();
            let SimError::NonFinite {
                t,
                component,
                value,
            } = &e
            else {
                panic!("{method:?}: {e}");
            };
            assert!(!value.is_finite(), "{method:?}: {e}");
            assert!(
                (1.0..1.1).contains(t),
                "{method:?}: fault at t = {t}, the step is at 1 s"
            );
            let names = state_names(vehicle.axles());
            assert!(
                names
                    .iter()
                    .any(|n| component == n || *component == format!("d({n})/dt")),
                "{method:?}: {component}"
            );
            assert!(seen.samples > 999 && seen.last_t < *t, "{method:?}");
            let msg = e.to_string();
            assert!(
                msg.starts_with(&format!("state {component} became ")) && msg.contains(" at t = "),
                "{msg}"
            );
        }
    }
}

/// Absurd hull and wheel values that are each finite but whose ratios are not: refused by
/// `SimOptions::validate` for every method, before any eigenvalue search (which would not
/// return on a non-finite matrix).
#[test]
fn parameters_whose_ratios_overflow_are_refused_up_front() {
    type Spoil = (&'static str, fn(&mut Params));
    let spoil: [Spoil; 4] = [
        ("kb", |p| p.kb = vec![1e308; 2]),
        ("kw/mw", |p| p.mw = vec![1e-305; 2]),
        ("cb/mb", |p| {
            p.cb = vec![1e300; 2];
            p.mb = 1e-10
        }),
        ("kb l^2", |p| p.kb = vec![1e306; 2]),
    ];
    for (what, f) in spoil {
        let mut p = Params::paper(2);
        f(&mut p);
        let car = RuntimeModel::new(vec![20.0, -20.0], p).unwrap();
        for method in [Method::Rk4, Method::Dopri5, Method::Exact] {
            let opts = SimOptions {
                method,
                ..SimOptions::default()
            };
            let e = opts.validate(&car).unwrap_err();
            assert!(
                matches!(e, SimError::NonFiniteModel { .. }),
                "{what} {method:?}: {e}"
            );
        }
    }
}

/// A step count past `MAX_STEPS` (which past `usize::MAX` overflowed) is refused, naming dt.
#[test]
fn too_many_steps_are_refused() {
    let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    for (t_end, dt) in [(1e300, 1e-300), (1e8, 1e-3), (f64::MAX, 1.0)] {
        let opts = SimOptions {
            t_end,
            dt,
            ..SimOptions::default()
        };
        let e = opts.validate(&car).unwrap_err();
        assert!(
            matches!(e, SimError::InvalidOption(OutOfRange { field: "dt", .. })),
            "{t_end}/{dt}: {e}"
        );
        assert!(e.to_string().contains("1e10 steps"), "{e}");
    }
    let ok = SimOptions {
        t_end: MAX_STEPS * 1e-3,
        dt: 1e-3,
        ..SimOptions::default()
    };
    ok.validate(&car).unwrap(); // at the cap: allowed (and not run here)
    // Just past the cap: refused.
    let over = SimOptions {
        t_end: MAX_STEPS * 1e-3 * (1.0 + 1e-9),
        ..ok
    };
    let e = over.validate(&car).unwrap_err();
    assert!(
        matches!(e, SimError::InvalidOption(OutOfRange { field: "dt", .. })),
        "{e}"
    );
}
