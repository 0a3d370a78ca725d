//! A user's crate with one `halfcar!` layout (or ten, `--features ten`), each simulated with a
//! method chosen at run time: what `measure.sh` times.

use halfcar_core::{Channel, LinearModel, Method, Response, SimOptions, road::Step, simulate};

halfcar_core::halfcar! { pub struct L0 { axles: [-0.30, -1.28] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L1 { axles: [1.80, 0.89, -1.84] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L2 { axles: [1.80, -0.09, -0.37, -2.33] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L3 { axles: [1.80, 1.10, -0.37, -0.72, -1.07] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L4 { axles: [2.22, -1.07] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L5 { axles: [1.03, -1.84, -2.33] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L6 { axles: [0.26, -1.00, -2.05, -2.19] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L7 { axles: [1.80, 1.38, 1.10, 1.03, -0.02] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L8 { axles: [1.52, -1.21] } }
#[cfg(feature = "ten")]
halfcar_core::halfcar! { pub struct L9 { axles: [0.82, -1.56, -2.12] } }

fn run<M: LinearModel>(m: &M, method: Method) -> f64 {
    let opts = SimOptions {
        speed: 10.0,
        t_end: 2.0,
        method,
        ..SimOptions::default()
    };
    let mut r = Response::default();
    simulate(
        m,
        &Step::builder().height(0.1).at_distance(5.0).unwrap(),
        &opts,
        &mut r,
    )
    .unwrap();
    r.channel(Channel::Bounce).unwrap().iter().sum()
}

fn main() {
    let method = match std::env::args().nth(1).as_deref() {
        Some("exact") => Method::Exact,
        Some("dopri5") => Method::Dopri5,
        _ => Method::Rk4,
    };
    let mut s = 0.0;
    {
        s += run(&L0::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L1::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L2::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L3::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L4::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L5::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L6::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L7::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L8::paper(), method);
    }
    #[cfg(feature = "ten")]
    {
        s += run(&L9::paper(), method);
    }
    println!("{s}");
}
