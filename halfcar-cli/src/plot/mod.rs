//! Line charts as SVG or PNG: one or more panels stacked, each with labelled axes (units), a legend
//! and optional vertical markers. Shared by every command that draws; [`shape`] draws mode shapes
//! with the same fonts and legend.
//!
//! plotters draws; the layout is ours to decide (module `layout`): the title (shrunk or cut to
//! fit) and an optional subtitle above the chart, marker labels in a strip between the title and
//! the plot (stacked in rows, so they neither overprint nor cross a marker line), the legend in a
//! column right of the plot (never on the data), the axis ranges from the data with a margin
//! (nothing clipped), ticks at 1-2-5 steps with one number of decimals per axis, log axes
//! labelled at every decade (module `axis`: plotters' linear and log mappings, our ticks as their
//! key points), and curves drawn at a tenth of a pixel with round joins (smooth curves). Every part
//! is a `<g>` with a `class` (`panel`, `plot-area`, `grid`, `title`, `subtitle`, `legend`,
//! `series`, `marker`, `marker-label`, `axis x`, `axis y`, `axis-label`) so that tests can check
//! the layout.
//!
//! PNGs are the SVG rasterised by `resvg` (anti-aliased) with a font compiled into the binary
//! (DejaVu Sans, from the `dejavu` crate), so a PNG looks like its SVG and needs no font
//! installed on the machine.

mod axis;
mod chart;
mod decimate;
mod layout;
mod legend;
pub mod shape;
mod text;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, RGBColor, SVGBackend};

pub use decimate::{MAX_POINTS, decimate};
pub use text::text_width;

/// A plotters drawing area on the SVG backend, in document pixels.
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// What drawing a part returns.
type Drawn = Result<(), Box<dyn std::error::Error>>;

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
    /// Caption above the chart (shrunk, then cut with `…`, if wider than the panel).
    pub title: String,
    /// A smaller line under the title, wrapped to the panel's width: the run's description.
    pub subtitle: Option<String>,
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
            subtitle: None,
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

    /// Sets the subtitle.
    pub fn with_subtitle(mut self, subtitle: impl Into<String>) -> Self {
        self.subtitle = Some(subtitle.into());
        self
    }
}

/// Colours that stay distinct in print and for the common colour-vision deficiencies (Okabe-Ito).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0x00, 0x72, 0xb2),
    RGBColor(0xd5, 0x5e, 0x00),
    RGBColor(0x00, 0x9e, 0x73),
    RGBColor(0xcc, 0x79, 0xa7),
    RGBColor(0xe6, 0x9f, 0x00),
    RGBColor(0x56, 0xb4, 0xe9),
    RGBColor(0x00, 0x00, 0x00),
    RGBColor(0xf0, 0xe4, 0x42),
];

/// Font sizes, px: title, subtitle, axis labels, tick labels, legend and marker labels.
pub const TITLE_PX: f64 = 20.0;
/// Subtitle font size, px.
pub const SUBTITLE_PX: f64 = 14.0;
/// Axis label font size, px.
pub const LABEL_PX: f64 = 16.0;
/// Tick label font size, px (readable at 100 %).
pub const TICK_PX: f64 = 14.0;
/// Legend and marker label font size, px.
pub const LEGEND_PX: f64 = 14.0;

/// Height of one panel in [`svg`] and [`png`], px.
pub const PANEL_HEIGHT: u32 = 360;

/// Renders `panels` stacked vertically into an SVG document `width` pixels wide, each panel
/// [`PANEL_HEIGHT`] pixels high.
pub fn svg(panels: &[Panel], width: u32) -> Result<String, String> {
    svg_sized(panels, width, PANEL_HEIGHT)
}

/// Renders `panels` stacked vertically into an SVG document `width` pixels wide, each panel
/// `panel_height` pixels high.
///
/// ```
/// use halfcar_cli::plot::{Panel, Series, svg_sized};
/// let p = Panel::new("Bounce", "t (s)", "bounce (m)").with(Series::new("a", &[0.0, 1.0], &[0.0, 0.1]));
/// let doc = svg_sized(&[p], 600, 300).unwrap();
/// assert!(doc.starts_with("<svg") && doc.contains("class=\"series\""));
/// ```
pub fn svg_sized(panels: &[Panel], width: u32, panel_height: u32) -> Result<String, String> {
    if width < 200 || panel_height < 150 {
        return Err(format!(
            "{width}x{panel_height} px: allowed is at least 200 px wide and 150 px a panel"
        ));
    }
    let height = panel_height * panels.len().max(1) as u32;
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\" font-family=\"DejaVu Sans, sans-serif\">\n\
         <rect width=\"{width}\" height=\"{height}\" fill=\"#ffffff\"/>\n"
    );
    let to_px = |v: u32| i32::try_from(v).map_err(|_| format!("{v} px: too large"));
    for (k, panel) in panels.iter().enumerate() {
        let top = to_px(k as u32 * panel_height)?;
        let l = layout::Layout::new(
            panel,
            to_px(width)?,
            to_px(panel_height)?,
            top,
            to_px(height)?,
        );
        out.push_str("<g class=\"panel\">\n");
        chart::draw(&mut out, panel, &l)?;
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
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
