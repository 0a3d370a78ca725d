//! Absorbed power, the US Army's ride-quality measure for off-road vehicles, and the
//! ride-limited speed: the speed at which the driver absorbs 6 W on a given terrain.
//!
//! Absorbed power is the mean rate at which the seated body dissipates vibration energy
//! (Pradko, Lee & Kaluza 1966; Pradko & Lee, *Vibration comfort criteria*, SAE 660139, 1966).
//! Lins (*Human vibration response measurement*, US Army TACOM Technical Report 11551, 1972) cast
//! the vertical coefficient as a linear filter: the vertical acceleration in ft/s² passes through
//!
//! ```text
//! H(s) = 14.5 s (s + 44) / ((s + 63) (s² + 24 s + 750))        (s in rad/s)
//! ```
//!
//! and the mean square of the output is the absorbed power in W. The transfer function here is
//! the analogue form of the digital filter `ChAbsorbed_Power_Vertical` of Project Chrono
//! (`src/chrono/utils/ChFilters.cpp`, BSD-3-Clause; its bilinear-transform coefficients reduce
//! exactly to the expression above), which Chrono uses for the same 6 W ride-limit estimate. The
//! filter peaks near 5 Hz at about 0.2 W per (ft/s²)² (2.1 W per (m/s²)²).

use core::f64::consts::PI;

use nalgebra::Complex;

use super::filter::{Cascade, Section};

/// Feet per metre: the filter takes acceleration in ft/s².
pub const FT_PER_M: f64 = 1.0 / 0.3048;

/// The absorbed power a driver tolerates for long: the NATO Reference Mobility Model's ride limit, W.
pub const RIDE_LIMIT_W: f64 = 6.0;

/// The absorbed-power filter as a cascade, input ft/s²: `14.5 s/(s² + 24 s + 750)` times
/// `(s + 44)/(s + 63)`.
pub fn absorbed_power_filter() -> Cascade {
    Cascade::new(
        14.5,
        vec![
            Section {
                b: [0.0, 1.0, 0.0],
                a: [750.0, 24.0, 1.0],
                warp_hz: 750f64.sqrt() / (2.0 * PI),
            },
            Section {
                b: [44.0, 1.0, 0.0],
                a: [63.0, 1.0, 0.0],
                warp_hz: 63.0 / (2.0 * PI),
            },
        ],
    )
}

/// Absorbed power per mean square of vertical acceleration at `f_hz` Hz, W per (m/s²)²:
/// `|H(2πi f)|² (ft/m)²`. Integrated against an acceleration PSD it gives the absorbed power.
///
/// ```
/// use halfcar_core::ride::absorbed_power_gain;
/// let peak = absorbed_power_gain(5.0);
/// assert!(peak > 2.0 && peak < 2.3);          // W per (m/s²)², near the body's resonance
/// assert!(absorbed_power_gain(0.5) < 0.1 * peak);
/// ```
pub fn absorbed_power_gain(f_hz: f64) -> f64 {
    absorbed_power_filter().response(f_hz).norm_sqr() * FT_PER_M * FT_PER_M
}

/// The complex absorbed-power filter at `f_hz`, per ft/s².
pub fn absorbed_power_response(f_hz: f64) -> Complex<f64> {
    absorbed_power_filter().response(f_hz)
}

/// Absorbed power (W) of a vertical acceleration history `accel` (m/s², sampled every `dt` s):
/// the mean square of the filtered signal, skipping the first `settle` s of the filter's output.
///
/// ```
/// use halfcar_core::ride::{absorbed_power, absorbed_power_gain};
/// let dt = 1e-3;
/// let a: Vec<f64> = (0..60_000).map(|k| (2.0 * std::f64::consts::PI * 4.0 * k as f64 * dt).sin()).collect();
/// let p = absorbed_power(&a, dt, 5.0);
/// assert!((p - 0.5 * absorbed_power_gain(4.0)).abs() < 1e-3 * p);
/// ```
pub fn absorbed_power(accel: &[f64], dt: f64, settle: f64) -> f64 {
    let ft: Vec<f64> = accel.iter().map(|a| a * FT_PER_M).collect();
    let y = absorbed_power_filter().apply(&ft, dt);
    let skip = ((settle / dt).ceil() as usize).min(y.len());
    let tail = &y[skip..];
    tail.iter().map(|v| v * v).sum::<f64>() / tail.len().max(1) as f64
}

/// The absorbed power (W) of a one-sided acceleration PSD `psd` ((m/s²)²/Hz) on the grid `f_hz`
/// (Hz, increasing), by the trapezoidal rule.
pub fn absorbed_power_of_psd(f_hz: &[f64], psd: &[f64]) -> f64 {
    let g: Vec<f64> = f_hz
        .iter()
        .zip(psd)
        .map(|(&f, &p)| absorbed_power_gain(f) * p)
        .collect();
    trapezoid(f_hz, &g)
}

/// `∫ y dx` by the trapezoidal rule on the increasing grid `x`.
///
/// ```
/// let x = [0.0, 1.0, 3.0];
/// assert_eq!(halfcar_core::ride::trapezoid(&x, &[0.0, 1.0, 3.0]), 4.5); // ∫₀³ x dx, exact
/// ```
pub fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
        .sum()
}

/// The lowest speed of the sweep `speeds` (increasing, any unit) at which `power(speed)` reaches
/// `limit`, refined by bisection between the sweep points that bracket it; `Ok(None)` if it never
/// does. The first error of `power` is returned as is.
///
/// ```
/// use halfcar_core::ride::ride_limited_speed;
/// // Absorbed power on a w = 2 road grows about linearly with speed.
/// let v = ride_limited_speed(|v| Ok::<_, ()>(0.2 * v), &[1.0, 10.0, 20.0, 40.0], 6.0).unwrap();
/// assert!((v.unwrap() - 30.0).abs() < 1e-6);
/// ```
pub fn ride_limited_speed<E>(
    mut power: impl FnMut(f64) -> Result<f64, E>,
    speeds: &[f64],
    limit: f64,
) -> Result<Option<f64>, E> {
    let mut previous: Option<(f64, f64)> = None;
    for &v in speeds {
        let p = power(v)?;
        if p >= limit {
            let Some((mut lo, mut p_lo)) = previous else {
                return Ok(Some(v));
            };
            let (mut hi, mut p_hi) = (v, p);
            for _ in 0..40 {
                if hi - lo <= 1e-9 * hi.abs().max(1.0) {
                    break;
                }
                // Regula falsi step, kept inside the bracket's middle 80 %.
                let t = ((limit - p_lo) / (p_hi - p_lo)).clamp(0.1, 0.9);
                let mid = lo + t * (hi - lo);
                let pm = power(mid)?;
                if pm >= limit {
                    (hi, p_hi) = (mid, pm);
                } else {
                    (lo, p_lo) = (mid, pm);
                }
            }
            return Ok(Some(lo + (limit - p_lo) / (p_hi - p_lo) * (hi - lo)));
        }
        previous = Some((v, p));
    }
    Ok(None)
}
