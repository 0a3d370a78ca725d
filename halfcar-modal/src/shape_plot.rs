//! Mode-shape pictures: the hull drawn as a rigid beam over its axles, the springs and the wheels,
//! at rest (grey) and deformed by one undamped mode (colour), as SVG.

use plotters::prelude::*;

use crate::error::ModalError;
use crate::modes::UndampedMode;

/// Size and exaggeration of a mode-shape picture.
///
/// ```
/// let o = halfcar_modal::ShapePlotOptions::default();
/// assert_eq!((o.width, o.height), (720, 320));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ShapePlotOptions {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Largest drawn displacement, as a share of the drawn distance between hull and wheels.
    pub amplitude: f64,
}

impl Default for ShapePlotOptions {
    fn default() -> Self {
        ShapePlotOptions {
            width: 720,
            height: 320,
            amplitude: 0.35,
        }
    }
}

/// Drawn heights (data units): wheel centres at 0, hull at `HULL`, road at `ROAD`.
const HULL: f64 = 1.0;
const ROAD: f64 = -0.6;

/// An SVG picture of undamped mode `mode` (number `index`, 1-based in the title) of a vehicle with
/// axles at `positions` (m, front positive, drawn on the right).
///
/// Displacements are scaled so the largest (hull end or wheel) is drawn at `options.amplitude`
/// of the hull-to-wheel distance; pitch is drawn as the hull's vertical motion `Zb + x θ` along it.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::{mode_shape_svg, undamped_modes, ShapePlotOptions};
/// let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
/// let modes = undamped_modes(&car).unwrap();
/// let svg = mode_shape_svg(&[2.38, 0.0, -2.38], &modes[0], 1, &ShapePlotOptions::default()).unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains("pitch"));
/// ```
#[track_caller]
pub fn mode_shape_svg(
    positions: &[f64],
    mode: &UndampedMode,
    index: usize,
    options: &ShapePlotOptions,
) -> Result<String, ModalError> {
    assert_eq!(
        positions.len(),
        mode.shape.wheels.len(),
        "one wheel per axle"
    );
    let mut out = String::new();
    draw(positions, mode, index, options, &mut out).map_err(|e| ModalError::Plot {
        reason: e.to_string(),
    })?;
    Ok(out)
}

fn draw(
    positions: &[f64],
    mode: &UndampedMode,
    index: usize,
    options: &ShapePlotOptions,
    out: &mut String,
) -> Result<(), Box<dyn std::error::Error>> {
    let s = &mode.shape;
    let front = positions[0].max(0.0) + 0.6;
    let rear = positions[positions.len() - 1].min(0.0) - 0.6;
    let largest = positions
        .iter()
        .zip(&s.wheels)
        .map(|(_, w)| w.abs())
        .chain([s.hull_at(front).abs(), s.hull_at(rear).abs()])
        .fold(0.0, f64::max);
    let scale = if largest > 0.0 {
        options.amplitude * (HULL - 0.0) / largest
    } else {
        0.0
    };
    let root = SVGBackend::with_string(out, (options.width, options.height)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!("Mode {index}: {:.3} Hz, {}", mode.frequency_hz, mode.kind);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        // A margin beyond the hull's ends, so that the beam (thick, and tilted in pitch) ends
        // inside the frame.
        .build_cartesian_2d((rear - 0.4)..(front + 0.4), (ROAD - 0.25)..(HULL + 0.6))?;
    chart
        .configure_mesh()
        .disable_y_axis()
        .disable_mesh()
        .x_desc("l (m), front to the right")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 14))
        .draw()?;
    let grey = RGBColor(170, 170, 170);
    let ink = RGBColor(0, 114, 178);
    let road = RGBColor(90, 90, 90);
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(rear - 0.4, ROAD), (front + 0.4, ROAD)],
        road.stroke_width(2),
    )))?;
    for (shape_scale, colour, width) in [(0.0, grey, 2), (scale, ink, 3)] {
        let hull = |x: f64| HULL + shape_scale * s.hull_at(x);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(rear, hull(rear)), (front, hull(front))],
            colour.stroke_width(width + 3),
        )))?;
        for (i, &l) in positions.iter().enumerate() {
            let wheel = shape_scale * s.wheels[i];
            chart.draw_series(std::iter::once(PathElement::new(
                spring(l, wheel, hull(l), 0.12),
                colour.stroke_width(width - 1),
            )))?;
            chart.draw_series(std::iter::once(Circle::new(
                (l, wheel),
                14,
                colour.stroke_width(width),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(l, ROAD), (l, wheel - 0.18)],
                colour.stroke_width(1),
            )))?;
        }
    }
    for (i, &l) in positions.iter().enumerate() {
        chart.draw_series(std::iter::once(Text::new(
            format!("axle {}", i + 1),
            (l - 0.25, ROAD - 0.06),
            ("sans-serif", 14).into_font().color(&road),
        )))?;
    }
    chart.draw_series(std::iter::once(Text::new(
        format!(
            "energy: bounce {:.1}%, pitch {:.1}%, wheels {:.1}%",
            100.0 * mode.energy.bounce,
            100.0 * mode.energy.pitch,
            100.0 * mode.energy.wheels_total()
        ),
        (rear - 0.3, HULL + 0.55),
        ("sans-serif", 14).into_font().color(&road),
    )))?;
    root.present()?;
    Ok(())
}

/// A zigzag from the wheel centre `(x, bottom)` up to the hull `(x, top)`, `half_width` wide.
fn spring(x: f64, bottom: f64, top: f64, half_width: f64) -> Vec<(f64, f64)> {
    let start = bottom + 0.18;
    let coils = 6;
    let mut points = vec![(x, start)];
    for k in 0..coils {
        let y = start + (top - start) * (k as f64 + 0.5) / coils as f64;
        let side = if k % 2 == 0 { half_width } else { -half_width };
        points.push((x + side, y));
    }
    points.push((x, top));
    points
}
