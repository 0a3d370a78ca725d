//! A speed sweep of the paper's 6x6 over its step, ten speeds: `batch::sweep` runs them four at
//! a time in SIMD lanes (the last two alone) and keeps only the peaks of each run.
//!
//! `cargo run -p halfcar-core --example sweep`

use halfcar_core::batch::{Scenario, sweep};
use halfcar_core::road::Step;
use halfcar_core::{Paper6x6, SimOptions, from_kmh};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let car = Paper6x6::paper();
    let speeds_kmh: Vec<f64> = (1..=10).map(|k| 10.0 * k as f64).collect();
    // Every lane meets the 0.1 m step with its front wheel at t = 1 s.
    let roads: Vec<Step> = speeds_kmh
        .iter()
        .map(|&v| Step::builder().height(0.1).at_time(1.0, from_kmh(v)))
        .collect::<Result<_, _>>()?;
    let runs: Vec<Scenario<'_, Paper6x6, Step>> = speeds_kmh
        .iter()
        .zip(&roads)
        .map(|(&v, road)| Scenario {
            model: &car,
            road,
            speed: from_kmh(v),
        })
        .collect();
    let opts = SimOptions {
        t_end: 6.0,
        ..SimOptions::default()
    };
    println!("speed (km/h)  peak bounce (m)  peak |pitch| (rad)");
    for (speed, peaks) in speeds_kmh.iter().zip(sweep(&runs, &opts)?) {
        let (bounce, pitch) = (peaks.max_bounce, peaks.max_abs_pitch);
        println!("{speed:>12}  {bounce:>15.5}  {pitch:>18.5}");
        assert!(bounce > 0.1);
    }
    Ok(())
}
