//! A speed sweep of the paper's 6x6 over its step, four speeds at a time in SIMD lanes
//! (`simulate_lanes`), keeping only the peaks of each run.
//!
//! `cargo run -p halfcar-core --example sweep`

use halfcar_core::batch::{LanePeaks, Scenario, simulate_lanes};
use halfcar_core::road::Step;
use halfcar_core::{Paper6x6, SimOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let car = Paper6x6::paper();
    let speeds_kmh = [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0];
    // Every lane meets the 0.1 m step with its front wheel at t = 1 s.
    let roads: Vec<Step> = speeds_kmh
        .iter()
        .map(|&v| Step::new(0.1, v / 3.6))
        .collect::<Result<_, _>>()?;
    let opts = SimOptions {
        t_end: 6.0,
        ..SimOptions::default()
    };
    println!("speed (km/h)  peak bounce (m)  peak |pitch| (rad)");
    for (speeds, roads) in speeds_kmh.chunks_exact(4).zip(roads.chunks_exact(4)) {
        let lanes: [Scenario<'_, Paper6x6, Step>; 4] = core::array::from_fn(|j| Scenario {
            model: &car,
            road: &roads[j],
            speed: speeds[j] / 3.6,
        });
        let mut peaks = LanePeaks::default();
        simulate_lanes(lanes, &opts, &mut peaks)?;
        for (j, speed) in speeds.iter().enumerate() {
            let (bounce, pitch) = (peaks.max_bounce.0[j], peaks.max_abs_pitch.0[j]);
            println!("{speed:>12}  {bounce:>15.5}  {pitch:>18.5}");
            assert!(bounce > 0.1);
        }
    }
    Ok(())
}
