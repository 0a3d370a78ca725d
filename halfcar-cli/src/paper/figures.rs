//! The report's figures: the paper's Figures 1-6 (bounce or pitch against time at one speed, the
//! three layouts overlaid, with the paper's captions) and the speed sweep.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;

use super::Reproduction;
use crate::plot::{Panel, Series, svg_sized};

/// Device pixels per SVG pixel of the PNGs.
pub const PNG_SCALE: f32 = 1.0;
/// Width of every figure, SVG px.
pub const WIDTH: u32 = 900;
/// Height of one panel, SVG px.
pub const PANEL_HEIGHT: u32 = 440;
/// Points kept per series (as bucket minima and maxima, so every peak is drawn where it is).
pub const MAX_POINTS: usize = 1600;

/// One figure: its file stem, caption and panels.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File name without extension, e.g. `figure1`.
    pub stem: String,
    /// Caption, e.g. `Figure 1: Bounce (10 km/h).`
    pub caption: String,
    /// What it shows, one sentence, for the report.
    pub description: String,
    /// The charts, stacked.
    pub panels: Vec<Panel>,
}

impl Figure {
    /// The figure as an SVG document.
    pub fn svg(&self) -> Result<String, String> {
        svg_sized(&self.panels, WIDTH, PANEL_HEIGHT)
    }
}

/// Legend text of a layout: `8x8 (4 axles)`.
pub fn legend(vehicle: PaperLayout, axles: usize) -> String {
    format!("{vehicle} ({axles} axles)")
}

/// Figures 1-6 in the paper's order, then the sweep.
pub fn all(r: &Reproduction) -> Vec<Figure> {
    let mut figures = Vec::new();
    for (k, speed) in PaperSpeed::ALL.into_iter().enumerate() {
        let speed_kmh = speed.kmh();
        for (j, (what, column, unit)) in [("Bounce", "bounce Zb", "m"), ("Pitch", "pitch θ", "rad")]
            .into_iter()
            .enumerate()
        {
            let number = 2 * k + j + 1;
            let caption = format!("Figure {number}: {what} ({speed_kmh} km/h).");
            let mut panel = Panel::new(
                caption.trim_end_matches('.'),
                "t (s)",
                format!("{column} ({unit})"),
            );
            for vehicle in PaperLayout::ALL {
                let run = r.cases.get(vehicle, speed);
                let y = if j == 0 { &run.bounce } else { &run.pitch };
                let mut name = legend(vehicle, run.axles());
                if j == 1 && vehicle == PaperLayout::SixBySix {
                    name.push_str(" = 4x4");
                }
                panel = panel.with(decimate(&name, &run.t, y));
            }
            figures.push(Figure {
                stem: format!("figure{number}"),
                description: format!(
                    "Hull {} at the centre of gravity{}, 4x4, 6x6 and 8x8 at {speed_kmh} km/h; the \
                     front wheels meet the 0.1 m step at t = 1 s. RK4, dt = {} s.",
                    what.to_lowercase(),
                    if j == 0 {
                        " (m, up positive)"
                    } else {
                        " (rad, nose up positive)"
                    },
                    r.settings.dt
                ),
                caption,
                panels: vec![panel],
            });
        }
    }
    figures.push(sweep_figure(r));
    figures
}

fn sweep_figure(r: &Reproduction) -> Figure {
    let mut bounce = Panel::new(
        "Peak bounce against speed",
        "speed v (km/h)",
        "max bounce Zb (m)",
    );
    let mut pitch = Panel::new(
        "Peak |pitch| against speed",
        "speed v (km/h)",
        "max |pitch θ| (rad)",
    );
    for s in &r.sweep {
        let axles = s.vehicle.axles();
        let v: Vec<f64> = s.points.iter().map(|p| p.speed_kmh).collect();
        let b: Vec<f64> = s.points.iter().map(|p| p.max_bounce).collect();
        let p: Vec<f64> = s.points.iter().map(|p| p.max_abs_pitch).collect();
        let mut name = legend(s.vehicle, axles);
        bounce = bounce.with(Series::new(name.clone(), &v, &b));
        if s.vehicle == PaperLayout::SixBySix {
            name.push_str(" = 4x4");
        }
        pitch = pitch.with(Series::new(name, &v, &p));
    }
    bounce.markers = PaperSpeed::ALL
        .iter()
        .map(|s| (s.kmh(), format!("{} km/h", s.kmh())))
        .collect();
    // Where the pitch peak is largest: one marker per distinct speed, naming the layouts.
    let mut marks: Vec<(f64, bool, Vec<&str>)> = Vec::new();
    for s in &r.sweep {
        let (lo, hi) = s.pitch_plateau();
        match marks.iter_mut().find(|m| m.0 == hi) {
            Some(m) => m.2.push(s.vehicle.name()),
            None => marks.push((hi, lo < hi, vec![s.vehicle.name()])),
        }
    }
    pitch.markers = marks
        .into_iter()
        .map(|(v, flat, names)| {
            let what = if flat { "flat up to here" } else { "peak" };
            (v, format!("{} {what}", names.join(", ")))
        })
        .collect();
    Figure {
        stem: "sweep".into(),
        caption: "Speed sweep: peak bounce and peak |pitch| against speed.".into(),
        description: format!(
            "Largest hull bounce and largest |pitch| over the crossing of the 0.1 m step, each \
             layout from {} to {} km/h every {} km/h (RK4, dt = {} s, run until {} s after the \
             rear wheel meets the step).",
            r.settings.sweep_speeds.first().copied().unwrap_or(0.0),
            r.settings.sweep_speeds.last().copied().unwrap_or(0.0),
            r.settings
                .sweep_speeds
                .get(1)
                .zip(r.settings.sweep_speeds.first())
                .map_or(0.0, |(b, a)| b - a),
            r.settings.dt,
            super::sweep::SETTLE_TIME
        ),
        panels: vec![bounce, pitch],
    }
}

/// A series of at most about [`MAX_POINTS`] points: the samples split into equal buckets, each
/// kept as its minimum and maximum in time order, so extremes and their times survive.
pub fn decimate(name: &str, x: &[f64], y: &[f64]) -> Series {
    let n = x.len().min(y.len());
    let bucket = n.div_ceil(MAX_POINTS / 2).max(1);
    if bucket <= 2 || n == 0 {
        return Series::new(name, &x[..n], &y[..n]);
    }
    let mut points = Vec::with_capacity(MAX_POINTS + 2);
    for start in (0..n).step_by(bucket) {
        let end = (start + bucket).min(n);
        let (mut lo, mut hi) = (start, start);
        for k in start..end {
            if y[k] < y[lo] {
                lo = k;
            }
            if y[k] > y[hi] {
                hi = k;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        points.push((x[a], y[a]));
        if b != a {
            points.push((x[b], y[b]));
        }
    }
    if points.last().map(|p| p.0) != Some(x[n - 1]) {
        points.push((x[n - 1], y[n - 1]));
    }
    Series {
        name: name.to_string(),
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_extremes_and_the_ends() {
        let x: Vec<f64> = (0..10_001).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|t| (7.0 * t).sin() * (-t / 3.0).exp())
            .collect();
        let s = decimate("s", &x, &y);
        assert!(s.points.len() <= MAX_POINTS + 2);
        let max = y.iter().copied().fold(f64::MIN, f64::max);
        let min = y.iter().copied().fold(f64::MAX, f64::min);
        assert!(s.points.iter().any(|p| p.1 == max) && s.points.iter().any(|p| p.1 == min));
        assert_eq!(s.points.first().unwrap().0, 0.0);
        assert_eq!(s.points.last().unwrap().0, 10.0);
        assert!(s.points.windows(2).all(|w| w[0].0 < w[1].0));
    }
}
