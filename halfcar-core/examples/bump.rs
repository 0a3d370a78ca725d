//! A custom layout over a half-sine bump: the macro's item form, its own damping, a custom
//! observer beside the built-in metrics.
//!
//! `cargo run -p halfcar-core --example bump`

use halfcar_core::road::HalfSineBump;
use halfcar_core::{Channel, Metrics, Model, Observer, Sample, SimOptions, halfcar, simulate};

halfcar! {
    /// A 6x6 with its middle axle 0.4 m behind the centre of gravity.
    pub struct Carrier6x6 { axles: [2.6, -0.4, -2.2] }
}

/// The largest suspension travel of the front axle, m, and when it happens, s.
#[derive(Default)]
struct FrontTravel {
    peak: f64,
    at: f64,
}

impl Observer for FrontTravel {
    fn observe(&mut self, s: &Sample<'_>) {
        let travel = s.deflection(0).abs();
        if travel > self.peak {
            (self.peak, self.at) = (travel, s.t);
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut car = Carrier6x6::paper();
    car.set_damping([32e3, 28e3, 30e3])?; // N·s/m, front to rear
    let speed = 30.0 / 3.6; // m/s
    // 8 cm high, 1.5 m long, starting 10 m ahead of the front wheel.
    let bump = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(10.0)?;
    let opts = SimOptions {
        speed,
        t_end: 6.0,
        ..SimOptions::default()
    };
    let mut seen = (Metrics::default(), FrontTravel::default());
    simulate(&car, &bump, &opts, &mut seen)?;
    let (metrics, front) = seen;
    let bounce = metrics
        .channel(Channel::Bounce)
        .ok_or("no bounce channel")?;
    println!("{} axles at {:?} m", car.axles(), Carrier6x6::POSITIONS);
    println!(
        "peak bounce {:.4} m at {:.3} s; front suspension travel {:.4} m at {:.3} s",
        bounce.max, bounce.t_max, front.peak, front.at
    );
    assert!(bounce.max > 0.0 && front.peak > 0.0);
    Ok(())
}
