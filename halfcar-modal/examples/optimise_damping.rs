//! Damping optimisation of one of the paper's vehicles: minimise the worst peak bounce after the
//! step over a set of speeds, one damper per axle, with the default multistart.
//!
//! ```text
//! cargo run --release -p halfcar-modal --features serde --example optimise_damping [4x4|6x6|8x8] [speed km/h ...]
//! ```
//!
//! Prints the report on stdout as `halfcar optimise --format json` does (the markdown is the
//! CLI's), and the progress (start, iteration, peak, trust radius) on stderr.

use std::time::Instant;

use halfcar_core::{Vehicle, from_kmh, with_vehicle};
use halfcar_modal::optimise::{Settings, optimise_with_progress};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("4x4");
    let Some(vehicle) = Vehicle::preset(name) else {
        eprintln!("vehicle {name}: allowed is 4x4, 6x6 or 8x8");
        std::process::exit(2);
    };
    // Given in km/h, as the paper and the CLI speak; the library takes m/s.
    let speeds: Vec<f64> = args
        .iter()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .map(from_kmh)
        .collect();
    let settings = Settings {
        speeds: if speeds.is_empty() {
            vec![from_kmh(40.0)]
        } else {
            speeds
        },
        ..Default::default()
    };
    let t0 = Instant::now();
    let report = with_vehicle!(vehicle, car => optimise_with_progress(car, &settings, &mut |p| {
        eprintln!(
            "start {}/{} iteration {:2}: peak {:.6}, trust radius {:.0} N·s/m",
            p.start, p.starts, p.iteration, p.peak, p.radius
        )
    }))
    .expect("the example's settings are valid");
    eprintln!("optimised in {:.3} s", t0.elapsed().as_secs_f64());
    println!(
        "{}",
        serde_json::to_string_pretty(&report).expect("a report serialises")
    );
}
