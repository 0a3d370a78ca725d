//! Line charts as SVG or PNG: one or more panels stacked, each with labelled axes (units), a legend
//! and optional vertical markers. Shared by every command that draws.
//!
//! PNGs are the SVG rasterised by `resvg` with a font compiled into the binary (DejaVu Sans, from
//! the `dejavu` crate), so a PNG looks like its SVG and needs no font installed on the machine.

use plotters::prelude::*;

/// One line on a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series from parallel x and y slices.
    pub fn new(name: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Series {
            name: name.into(),
            points: x.iter().copied().zip(y.iter().copied()).collect(),
        }
    }
}

/// Scale of the x axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic (x > 0).
    Log,
}

/// One chart: title, axis labels with units, lines and vertical markers.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Caption above the chart.
    pub title: String,
    /// x-axis label, with unit.
    pub x_label: String,
    /// y-axis label, with unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Vertical marker lines at these x, with labels.
    pub markers: Vec<(f64, String)>,
    /// x scale.
    pub x_scale: Scale,
    /// y scale.
    pub y_scale: Scale,
}

impl Panel {
    /// A linear panel with no markers.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            markers: Vec::new(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
        }
    }

    /// Adds a line.
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
}

/// Colours that stay distinct in print and for the common colour-vision deficiencies (Okabe-Ito).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(240, 228, 66),
];

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (0.1, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        return (lo, if hi > lo { hi } else { lo * 10.0 });
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

/// Height of one panel in [`svg`] and [`png`], px.
pub const PANEL_HEIGHT: u32 = 360;

/// Renders `panels` stacked vertically into an SVG document `width` pixels wide, each panel
/// [`PANEL_HEIGHT`] pixels high.
pub fn svg(panels: &[Panel], width: u32) -> Result<String, String> {
    svg_sized(panels, width, PANEL_HEIGHT)
}

/// Renders `panels` stacked vertically into an SVG document `width` pixels wide, each panel
/// `panel_height` pixels high.
pub fn svg_sized(panels: &[Panel], width: u32, panel_height: u32) -> Result<String, String> {
    let height = panel_height * panels.len().max(1) as u32;
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        for (panel, area) in panels.iter().zip(areas) {
            draw(panel, &area).map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Renders `panels` as [`svg`] does and rasterises the drawing to PNG bytes, `scale` device pixels
/// per SVG pixel (2.0 for a sharp image on high-density screens).
pub fn png(panels: &[Panel], width: u32, scale: f32) -> Result<Vec<u8>, String> {
    svg_to_png(&svg(panels, width)?, scale)
}

/// Rasterises an SVG document (as [`svg`] writes them) to PNG bytes, `scale` device pixels per SVG
/// pixel, on a white background. Text is set in the bundled DejaVu Sans whatever family the
/// document names; no system font is read.
pub fn svg_to_png(doc: &str, scale: f32) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    if !(scale.is_finite() && scale > 0.0) {
        return Err(format!("scale {scale}: allowed is finite and > 0"));
    }
    let options = usvg::Options {
        fontdb: fonts(),
        font_family: BUNDLED_FAMILY.to_string(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(doc, &options).map_err(|e| format!("cannot read SVG: {e}"))?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).ceil() as u32,
        (size.height() * scale).ceil() as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w.max(1), h.max(1))
        .ok_or_else(|| format!("cannot allocate a {w}x{h} image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| format!("cannot encode PNG: {e}"))
}

/// The family name of the bundled font.
const BUNDLED_FAMILY: &str = "DejaVu Sans";

/// The font database of [`svg_to_png`]: DejaVu Sans for every generic family, loaded once.
fn fonts() -> std::sync::Arc<resvg::usvg::fontdb::Database> {
    use std::sync::{Arc, OnceLock};
    static DB: OnceLock<Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_font_source(resvg::usvg::fontdb::Source::Binary(Arc::new(
            dejavu::sans::regular(),
        )));
        db.set_sans_serif_family(BUNDLED_FAMILY);
        db.set_serif_family(BUNDLED_FAMILY);
        db.set_monospace_family(BUNDLED_FAMILY);
        db.set_cursive_family(BUNDLED_FAMILY);
        db.set_fantasy_family(BUNDLED_FAMILY);
        Arc::new(db)
    })
    .clone()
}

fn draw<DB: DrawingBackend>(
    p: &Panel,
    area: &DrawingArea<DB, plotters::coord::Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let xlog = p.x_scale == Scale::Log;
    let ylog = p.y_scale == Scale::Log;
    let (x0, x1) = range(
        p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0)),
        xlog,
    );
    let (y0, y1) = range(
        p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1)),
        ylog,
    );
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(&p.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80);
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc(p.x_label.as_str())
                .y_desc(p.y_label.as_str())
                .label_style(("sans-serif", 13))
                .draw()?;
            for (j, s) in p.series.iter().enumerate() {
                let colour = PALETTE[j % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        colour.stroke_width(2),
                    ))?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
            }
            for (x, label) in &p.markers {
                let grey = RGBColor(120, 120, 120);
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(*x, y0), (*x, y1)],
                    grey.stroke_width(1),
                )))?;
                chart.draw_series(std::iter::once(Text::new(
                    label.clone(),
                    (*x, y1),
                    ("sans-serif", 11).into_font().color(&grey),
                )))?;
            }
            if !p.series.is_empty() {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .label_font(("sans-serif", 13))
                    .draw()?;
            }
        }};
    }
    match (xlog, ylog) {
        (false, false) => body!(builder.build_cartesian_2d(x0..x1, y0..y1)?),
        (true, false) => body!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)?),
        (false, true) => body!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())?),
        (true, true) => {
            body!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())?)
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_is_a_png_of_the_svg_size_times_scale() {
        let panel = Panel::new("Bounce θ", "t (s)", "bounce (m)").with(Series::new(
            "a",
            &[0.0, 1.0],
            &[0.0, 1.0],
        ));
        let bytes = png(&[panel], 300, 2.0).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        // IHDR: width and height, big-endian, at bytes 16..24.
        let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!((w, h), (600, 2 * PANEL_HEIGHT));
        assert!(svg_to_png("<svg", 1.0).is_err());
        assert!(
            svg_to_png(
                "<svg xmlns='http://www.w3.org/2000/svg' width='2' height='2'/>",
                0.0
            )
            .is_err()
        );
    }
}
