//! One panel drawn by plotters, part by part, where [`Layout`] put each part.
//!
//! plotters' SVG backend writes no `class`es, so each part (title, grid, axes, series, legend…)
//! is drawn on its own backend of the document's size and wrapped in a `<g class="…">` here:
//! readers of the SVG, and the tests, find the parts by those. The chart is built the same way
//! for every part, so they line up to the pixel.

use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian2d;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::HPos;

use super::axis::AxisCoord;
use super::layout::{Layout, TICK_MARK, X_AREA};
use super::text::{draw_line, font};
use super::{Area, Drawn, LABEL_PX, LEGEND_PX, PALETTE, Panel, SUBTITLE_PX, TICK_PX, legend};

/// Device pixels a document pixel of the series' part: plotters draws in whole pixels, and a
/// tenth of one keeps dense curves smooth (the part is scaled back by its `transform`).
const FINE: i32 = 10;

/// A chart's coordinates.
type Chart<'b> = ChartContext<'b, SVGBackend<'b>, Cartesian2d<AxisCoord, AxisCoord>>;

/// Draws `draw` with plotters on a backend of `size` px and returns its elements inside
/// `<g attrs>`.
pub(crate) fn part(
    attrs: &str,
    size: (u32, u32),
    draw: impl FnOnce(&Area<'_>) -> Drawn,
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root: DrawingArea<SVGBackend<'_>, Shift> =
            SVGBackend::with_string(&mut buf, size).into_drawing_area();
        draw(&root).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    // The backend opens a document of its own: keep what is inside its <svg>.
    let body = buf.split_once(">\n").map_or("", |(_, b)| b);
    let body = body.strip_suffix("</svg>\n").unwrap_or(body);
    Ok(format!("<g {attrs}>\n{body}</g>\n"))
}

/// The chart of `l` on `root`, every length times `k` (1, or [`FINE`] for the series).
fn chart<'b>(root: &Area<'b>, l: &Layout, k: i32) -> Result<Chart<'b>, Box<dyn std::error::Error>> {
    let [left, top, right, bottom] = l.plot;
    let area = root.margin(
        k * top,
        k * (l.canvas.1 - bottom - X_AREA),
        k * (left - l.y_area),
        k * (l.canvas.0 - right),
    );
    Ok(ChartBuilder::on(&area)
        .x_label_area_size(k * X_AREA)
        .y_label_area_size(k * l.y_area)
        .build_cartesian_2d(l.x.coord(), l.y.coord())?)
}

/// Appends panel `p`, laid out as `l`, to `out`.
pub(super) fn draw(out: &mut String, p: &Panel, l: &Layout) -> Result<(), String> {
    let size = (l.canvas.0 as u32, l.canvas.1 as u32);
    let [left, top, right, bottom] = l.plot;
    let grey = |v: u8| RGBColor(v, v, v);
    out.push_str(&part("class=\"grid\"", size, |root| {
        chart(root, l, 1)?
            .configure_mesh()
            .disable_axes()
            .bold_line_style(grey(0xdd))
            .light_line_style(grey(0xf0))
            .draw()?;
        Ok(())
    })?);
    let range = |a: &super::axis::Axis| format!("{} {}", a.lo, a.hi);
    let scale = |a: &super::axis::Axis| if a.log { "log" } else { "linear" };
    let attrs = format!(
        "class=\"plot-area\" data-x-range=\"{}\" data-y-range=\"{}\" data-x-scale=\"{}\" data-y-scale=\"{}\"",
        range(&l.x),
        range(&l.y),
        scale(&l.x),
        scale(&l.y)
    );
    // The frame on the pixels just outside the plotting ones, where plotters draws its axes.
    out.push_str(&part(&attrs, size, |root| {
        root.draw(&Rectangle::new(
            [(left - 1, top - 1), (right, bottom)],
            BLACK,
        ))?;
        Ok(())
    })?);
    for &v in &l.markers {
        out.push_str(&part("class=\"marker\"", size, |root| {
            chart(root, l, 1)?.draw_series(std::iter::once(DashedPathElement::new(
                vec![(v, l.y.lo), (v, l.y.hi)],
                5,
                4,
                grey(0x77),
            )))?;
            Ok(())
        })?);
    }
    // The data, one polyline per unbroken run of drawable points, drawn FINE times larger.
    let fine = (size.0 * FINE as u32, size.1 * FINE as u32);
    let attrs = format!(
        "class=\"series\" transform=\"scale({})\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
        1.0 / f64::from(FINE)
    );
    for (j, s) in p.series.iter().enumerate() {
        let colour = PALETTE[j % PALETTE.len()];
        out.push_str(&part(&attrs, fine, |root| {
            let mut c = chart(root, l, FINE)?;
            let drawable = |&(x, y): &(f64, f64)| l.x.drawable(x) && l.y.drawable(y);
            // A series of one point (a design marked on a front) has no line: it is a dot.
            if let [p] = s.points.as_slice() {
                if drawable(p) {
                    c.draw_series(std::iter::once(Circle::new(
                        *p,
                        legend::DOT * FINE,
                        colour.filled(),
                    )))?;
                }
                return Ok(());
            }
            let runs = s
                .points
                .split(|p| !drawable(p))
                .filter(|run| run.len() >= 2);
            for run in runs {
                c.draw_series(LineSeries::new(
                    run.iter().copied(),
                    colour.stroke_width(2 * FINE as u32),
                ))?;
            }
            Ok(())
        })?);
    }
    // Axes: line, tick marks and tick labels, one part each; then the axis labels.
    let x_label = |v: &f64| l.x.label(*v);
    let y_label = |v: &f64| l.y.label(*v);
    out.push_str(&part("class=\"axis x\"", size, |root| {
        chart(root, l, 1)?
            .configure_mesh()
            .disable_mesh()
            .disable_y_axis()
            .x_label_formatter(&x_label)
            .x_label_style(font(TICK_PX))
            .set_tick_mark_size(LabelAreaPosition::Bottom, TICK_MARK)
            .draw()?;
        Ok(())
    })?);
    out.push_str(&part("class=\"axis y\"", size, |root| {
        chart(root, l, 1)?
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&y_label)
            .y_label_style(font(TICK_PX))
            .set_tick_mark_size(LabelAreaPosition::Left, TICK_MARK)
            .draw()?;
        Ok(())
    })?);
    out.push_str(&part("class=\"axis-label\"", size, |root| {
        chart(root, l, 1)?
            .configure_mesh()
            .disable_mesh()
            .disable_axes()
            .x_desc(p.x_label.as_str())
            .y_desc(p.y_label.as_str())
            .axis_desc_style(font(LABEL_PX))
            .draw()?;
        Ok(())
    })?);
    if !l.labels.is_empty() {
        out.push_str(&part("class=\"marker-label\"", size, |root| {
            for (text, x, y) in &l.labels {
                draw_line(root, text, LEGEND_PX, &grey(0x55), (*x, *y), HPos::Left)?;
            }
            Ok(())
        })?);
    }
    if let Some((x, y, w)) = l.legend {
        let entries: Vec<(&str, RGBColor, legend::Mark)> = p
            .series
            .iter()
            .enumerate()
            .map(|(j, s)| {
                let mark = if s.points.len() == 1 {
                    legend::Mark::Dot
                } else {
                    legend::Mark::Line(2)
                };
                (s.name.as_str(), PALETTE[j % PALETTE.len()], mark)
            })
            .collect();
        out.push_str(&part("class=\"legend\"", size, |root| {
            legend::draw(root, (x, y), w, &entries)
        })?);
    }
    let mid = l.canvas.0 / 2;
    let (title, px, title_top) = &l.title;
    out.push_str(&part("class=\"title\"", size, |root| {
        draw_line(root, title, *px, &BLACK, (mid, *title_top), HPos::Center)
    })?);
    if !l.subtitle.is_empty() {
        out.push_str(&part("class=\"subtitle\"", size, |root| {
            for (line, y) in &l.subtitle {
                draw_line(
                    root,
                    line,
                    SUBTITLE_PX,
                    &grey(0x44),
                    (mid, *y),
                    HPos::Center,
                )?;
            }
            Ok(())
        })?);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_part_is_the_backends_drawing_inside_one_group() {
        let g = part("class=\"x\"", (50, 40), |root| {
            root.draw(&Rectangle::new([(1, 2), (3, 4)], BLACK))?;
            Ok(())
        })
        .unwrap();
        assert!(
            g.starts_with("<g class=\"x\">\n<rect x=\"1\" y=\"2\""),
            "{g}"
        );
        assert!(g.ends_with("/>\n</g>\n") && !g.contains("<svg"), "{g}");
    }
}
