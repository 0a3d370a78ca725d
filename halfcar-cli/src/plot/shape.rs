//! Mode-shape pictures: the hull drawn as a rigid beam over its axles, the springs and the wheels,
//! at rest (grey) and deformed by one undamped mode (colour), as SVG. Presentation, so it lives
//! here rather than in the numeric crate, and follows the charts' conventions: the fitted title
//! and a subtitle (the mode's energy shares) above, the legend in a column right of the drawing,
//! the same fonts, every part a classed `<g>` (`title`, `subtitle`, `drawing`, `legend`).

use halfcar_modal::UndampedMode;
use plotters::prelude::*;
use plotters::style::text_anchor::HPos;

use super::chart::part;
use super::text::{draw_line, fit_title, font, line_height};
use super::{LEGEND_PX, SUBTITLE_PX, legend};

/// Size and exaggeration of a mode-shape picture.
///
/// ```
/// let o = halfcar_cli::plot::shape::ShapePlotOptions::default();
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
/// use halfcar_modal::undamped_modes;
/// use halfcar_cli::plot::shape::{mode_shape_svg, ShapePlotOptions};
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
) -> Result<String, String> {
    assert_eq!(
        positions.len(),
        mode.shape.wheels.len(),
        "one wheel per axle"
    );
    let (w, h) = (options.width, options.height);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, sans-serif\">\n\
         <rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n"
    );
    let width = i32::try_from(w).map_err(|_| format!("{w} px: too wide"))?;
    let mid = width / 2;
    let title = format!("Mode {index}: {:.3} Hz, {}", mode.frequency_hz, mode.kind);
    let (title, title_px) = fit_title(&title, f64::from(width - 2 * PAD));
    out.push_str(&part("class=\"title\"", (w, h), |root| {
        draw_line(root, &title, title_px, &BLACK, (mid, PAD), HPos::Center)
    })?);
    let energy = format!(
        "energy: bounce {:.1}%, pitch {:.1}%, wheels {:.1}%",
        100.0 * mode.energy.bounce,
        100.0 * mode.energy.pitch,
        100.0 * mode.energy.wheels_total()
    );
    let sub_top = PAD + line_height(title_px);
    out.push_str(&part("class=\"subtitle\"", (w, h), |root| {
        draw_line(
            root,
            &energy,
            SUBTITLE_PX,
            &GREY_TEXT,
            (mid, sub_top),
            HPos::Center,
        )
    })?);
    let top = sub_top + line_height(SUBTITLE_PX) + 6;
    let names = ["at rest".to_string(), format!("mode {index}")];
    let legend_w = legend::width(names.iter().map(String::as_str));
    let right = width - PAD - legend_w - 12;
    out.push_str(&part("class=\"drawing\"", (w, h), |root| {
        let area = root.margin(top, PAD, PAD, width - right);
        draw(positions, mode, options, &area)
    })?);
    out.push_str(&part("class=\"legend\"", (w, h), |root| {
        legend::draw(
            root,
            (right + 12, top),
            legend_w,
            &[
                (&names[0], REST, legend::Mark::Line(2)),
                (&names[1], INK, legend::Mark::Line(3)),
            ],
        )
    })?);
    out.push_str("</svg>\n");
    Ok(out)
}

/// Space around the picture's content, px.
const PAD: i32 = 10;
/// The shape at rest, the deformed one, the road and the notes.
const REST: RGBColor = RGBColor(170, 170, 170);
const INK: RGBColor = RGBColor(0, 114, 178);
const ROAD_INK: RGBColor = RGBColor(90, 90, 90);
const GREY_TEXT: RGBColor = RGBColor(0x44, 0x44, 0x44);

/// The vehicle at rest and deformed, on `root` (the drawing's part of the picture).
fn draw(
    positions: &[f64],
    mode: &UndampedMode,
    options: &ShapePlotOptions,
    root: &super::Area<'_>,
) -> super::Drawn {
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
    let mut chart = ChartBuilder::on(root)
        .x_label_area_size(44)
        // A margin beyond the hull's ends, so that the beam (thick, and tilted in pitch) ends
        // inside the frame.
        .build_cartesian_2d((rear - 0.4)..(front + 0.4), (ROAD - 0.25)..(HULL + 0.5))?;
    chart
        .configure_mesh()
        .disable_y_axis()
        .disable_mesh()
        .x_desc("l (m), front to the right")
        .label_style(font(super::TICK_PX))
        .axis_desc_style(font(super::LABEL_PX))
        .draw()?;
    let (grey, ink, road) = (REST, INK, ROAD_INK);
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
            font(LEGEND_PX).color(&road),
        )))?;
    }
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
