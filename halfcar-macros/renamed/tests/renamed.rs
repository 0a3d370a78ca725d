//! `halfcar!` from a crate that renamed `halfcar-core` to `hc` and reaches it through a
//! re-export under yet another name, with items in scope named as the expansion's own locals:
//! it must compile, and the models must be the runtime model's.

/// A facade: the crate re-exported under another name (as a crate wrapping halfcar would).
mod facade {
    pub use hc as engine;
}

// Items a user may well have, named as generated locals and arguments once were (a static
// makes a binding of its name an error, E0530; a const a constant pattern).
#[allow(dead_code, non_upper_case_globals)]
const __c: u8 = 0;
#[allow(dead_code, non_upper_case_globals)]
static __params: u8 = 0;
#[allow(dead_code, non_upper_case_globals)]
const __models: u8 = 0;
#[allow(dead_code, non_upper_case_globals)]
static __x: u8 = 0;
#[allow(dead_code, non_upper_case_globals)]
const __f1: u8 = 0;

hc::halfcar! {
    /// Through the renamed dependency.
    pub struct Renamed { axles: [2.38, 0.79, -0.79, -2.38] }
}

facade::engine::halfcar! {
    /// Through the facade.
    pub struct ThroughFacade { axles: [1.5, 0, -1.5] }
}

use hc::{Model, RuntimeModel};

/// The generated derivative against the runtime model's at a state where every entry differs.
fn agrees_with_runtime<M: Model>(generated: &M) {
    let runtime = RuntimeModel::paper(generated.positions()).unwrap();
    let n = generated.axles();
    let mut x = generated.zero_state();
    for (i, v) in x.as_mut().iter_mut().enumerate() {
        *v = 0.01 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -0.7 };
    }
    let mut road = generated.zero_wheels::<f64>();
    for (i, z) in road.as_mut().iter_mut().enumerate() {
        *z = 0.02 * (i as f64 + 1.0);
    }
    let mut dx = generated.zero_state();
    generated.derivative(&x, &road, &mut dx);
    let mut want = runtime.zero_state();
    runtime.derivative(&x.as_ref().to_vec(), &road.as_ref().to_vec(), &mut want);
    assert_eq!(want.len(), 2 * (n + 2));
    for (a, b) in dx.as_ref().iter().zip(&want) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
    }
}

#[test]
fn the_item_form_works_through_a_renamed_dependency_and_a_facade() {
    agrees_with_runtime(&Renamed::paper());
    agrees_with_runtime(&ThroughFacade::paper());
    assert_eq!(Renamed::AXLES, 4);
    assert_eq!(ThroughFacade::POSITIONS, [1.5, 0.0, -1.5]);
}

#[test]
fn the_expression_form_works_through_both() {
    let a = hc::halfcar!(axles: [2.0, -2.0]);
    let b = facade::engine::halfcar!(axles: [2.0, -1.0, -2.5]);
    agrees_with_runtime(&a);
    agrees_with_runtime(&b);
    // A local named exactly as a generated one is neither seen nor changed (mixed-site hygiene).
    let __halfcar_c = 1.0_f64;
    let c = hc::halfcar!(axles: [1.0, -1.0]);
    agrees_with_runtime(&c);
    assert_eq!(__halfcar_c, 1.0);
}
