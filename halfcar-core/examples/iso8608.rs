//! The paper's 8x8 on a random road of ISO 8608 class C at 60 km/h: RMS and peak responses.
//!
//! `cargo run -p halfcar-core --example iso8608`

use halfcar_core::road::{Iso8608Road, ProfileOptions, RoadClass, RoadPsd};
use halfcar_core::{Channel, Metrics, Paper8x8, SimOptions, simulate};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let speed = 60.0 / 3.6; // m/s
    let road = Iso8608Road::generate(
        RoadPsd::class(RoadClass::C),
        ProfileOptions {
            length: 500.0, // m of road, 30 s at this speed
            seed: 7,       // the same seed gives the same road
            ..ProfileOptions::default()
        },
    )?;
    let opts = SimOptions {
        speed,
        t_end: 500.0 / speed,
        ..SimOptions::default()
    };
    let mut m = Metrics::default();
    simulate(&Paper8x8::paper(), &road, &opts, &mut m)?;
    for channel in [
        Channel::Bounce,
        Channel::Pitch,
        Channel::BounceAccel,
        Channel::Deflection(0),
        Channel::TyreForce(0),
    ] {
        let c = m.channel(channel).ok_or("no such channel")?;
        println!(
            "{:<13} rms {:>10.4e} {:<8} peak {:>10.4e}",
            channel.name(),
            c.rms,
            c.unit,
            c.max_abs()
        );
    }
    assert!(m.channel(Channel::BounceAccel).is_some_and(|c| c.rms > 0.0));
    Ok(())
}
