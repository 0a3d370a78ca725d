//! A modal report of one of the paper's vehicles, as the `halfcar modes` command writes it.
//!
//! ```text
//! cargo run -p halfcar-modal --features serde --example modal_report          # the 8x8
//! cargo run -p halfcar-modal --features serde --example modal_report -- 6x6   # 4x4, 6x6 or 8x8
//! ```
//!
//! Prints the report as `halfcar modes --format json` does (equations, undamped and damped modes,
//! notes, residuals; the markdown tables are the CLI's), then the frequency response at 40 km/h
//! at the undamped bounce and pitch frequencies.

use halfcar_core::{LinearModel, Paper4x4, Paper6x6, Paper8x8, from_kmh};
use halfcar_modal::{FrfOptions, ModalAnalysis, ModalReport, ModeKind, frequency_response_at};

fn report<M: LinearModel>(
    name: &str,
    car: &M,
    equations: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    let analysis = ModalAnalysis::of(car)?;
    let report = ModalReport::new(name, &analysis);
    assert_eq!(report.equations, equations, "one renderer for every model");
    println!("{}", serde_json::to_string_pretty(&report)?);

    let speed = from_kmh(40.0);
    println!("\n## Frequency response at 40 km/h\n");
    for kind in [ModeKind::Bounce, ModeKind::Pitch] {
        let Some(mode) = analysis.undamped.iter().find(|m| m.kind == kind) else {
            continue;
        };
        let frf = frequency_response_at(
            &car.matrices(),
            car.positions(),
            speed,
            &[mode.frequency_hz],
        )?;
        println!(
            "- at the {kind} frequency {:.3} Hz: |bounce| = {:.3} m/m, |pitch| = {:.4} rad/m",
            mode.frequency_hz,
            frf.bounce[0].norm(),
            frf.pitch[0].norm()
        );
    }
    let grid = FrfOptions::default().grid()?;
    println!(
        "- default grid: {} log-spaced points, {} to {} Hz",
        grid.len(),
        grid[0],
        grid[grid.len() - 1]
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let name = std::env::args().nth(1).unwrap_or_else(|| "8x8".into());
    match name.as_str() {
        "4x4" => report(&name, &Paper4x4::paper(), Paper4x4::equations()),
        "6x6" => report(&name, &Paper6x6::paper(), Paper6x6::equations()),
        "8x8" => report(&name, &Paper8x8::paper(), Paper8x8::equations()),
        other => Err(format!("vehicle `{other}`: allowed is 4x4, 6x6 or 8x8").into()),
    }
}
