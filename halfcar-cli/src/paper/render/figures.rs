//! The report's figures: the paper's Figures 1-6 (bounce or pitch against time at one speed, the
//! three layouts overlaid, with the paper's captions) and the speed sweep.

use halfcar_core::PaperLayout;
use halfcar_core::cases::PaperSpeed;
use halfcar_core::units::report_kmh;

use halfcar_paper::Reproduction;

use crate::plot::{Panel, Series, decimate, svg_sized};

/// Device pixels per SVG pixel of the PNGs.
pub const PNG_SCALE: f32 = 1.0;
/// Width of every figure, SVG px.
pub const WIDTH: u32 = 900;
/// Height of one panel, SVG px.
pub const PANEL_HEIGHT: u32 = 440;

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
        let v: Vec<f64> = s.points.iter().map(|p| p.speed_kmh()).collect();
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
        let (lo, hi) = s.pitch_plateau_kmh(&r.resolution);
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
            r.settings
                .sweep_speeds
                .first()
                .map_or(0.0, |&v| report_kmh(v)),
            r.settings
                .sweep_speeds
                .last()
                .map_or(0.0, |&v| report_kmh(v)),
            r.settings
                .sweep_speeds
                .get(1)
                .zip(r.settings.sweep_speeds.first())
                .map_or(0.0, |(&b, &a)| report_kmh(b) - report_kmh(a)),
            r.settings.dt,
            halfcar_paper::sweep::SETTLE_TIME
        ),
        panels: vec![bounce, pitch],
    }
}
