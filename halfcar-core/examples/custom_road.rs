//! A road of your own: a washboard (corrugated gravel), a sine of 5 mm amplitude and 0.6 m
//! wavelength after 20 m of flat road, implemented as a [`Road`].
//!
//! `cargo run -p halfcar-core --example custom_road`

use halfcar_core::road::Road;
use halfcar_core::{Channel, Metrics, Paper4x4, SimOptions, simulate};

/// `z = a sin(2π (x - start) / wavelength)` for `x >= start`, 0 before: smooth but for the slope
/// jump at `start`, its one breakpoint.
#[derive(Debug)]
struct Washboard {
    amplitude: f64,
    wavelength: f64,
    start: [f64; 1],
}

impl Road for Washboard {
    fn name(&self) -> String {
        format!(
            "washboard(a={} m, wavelength={} m, x={} m)",
            self.amplitude, self.wavelength, self.start[0]
        )
    }
    fn breakpoints(&self) -> &[f64] {
        &self.start
    }
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        match piece {
            0 => 0.0,
            _ => {
                let phase = 2.0 * std::f64::consts::PI * (x - self.start[0]) / self.wavelength;
                self.amplitude * phase.sin()
            }
        }
    }
    fn is_piecewise_linear(&self) -> bool {
        false
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        piece == 0
    }
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        Some(("wavelength", self.wavelength))
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let road = Washboard {
        amplitude: 0.005,
        wavelength: 0.6,
        start: [20.0],
    };
    // 10 m/s over a 0.6 m wavelength: 16.7 Hz at the wheels, near the wheel hop mode.
    let opts = SimOptions {
        speed: 10.0,
        t_end: 8.0,
        ..SimOptions::default()
    };
    let mut m = Metrics::default();
    simulate(&Paper4x4::paper(), &road, &opts, &mut m)?;
    let (zw, body) = (
        m.channel(Channel::Wheel(0)).ok_or("zw1")?,
        m.channel(Channel::Bounce).ok_or("bounce")?,
    );
    println!("{}", road.name());
    println!(
        "front wheel rms {:.3e} m, hull bounce rms {:.3e} m: the suspension isolates {:.0}x",
        zw.rms,
        body.rms,
        zw.rms / body.rms
    );
    assert!(zw.rms > body.rms);
    Ok(())
}
