//! Line charts as SVG or PNG: one or more panels stacked, each with labelled axes (units), a legend
//! and optional vertical markers. Shared by every command that draws.
//!
//! The SVG is written here directly, so that the layout is ours to decide: the title (shrunk or
//! cut to fit) and an optional subtitle above the chart, marker labels in a strip between the
//! title and the plot (stacked in rows, so they neither overprint nor cross a marker line), the
//! legend in a column right of the plot (never on the data), the axis ranges from the data with
//! a margin (nothing clipped), ticks at 1-2-5 steps with one number of decimals per axis, log
//! axes labelled at every decade, and coordinates to 0.1 px with round joins (smooth curves).
//! Every part carries a `class` (`panel`, `plot-area`, `title`, `subtitle`, `legend`, `series`,
//! `marker`, `marker-label`, `tick-label`) so that tests can check the layout.
//!
//! PNGs are the SVG rasterised by `resvg` (anti-aliased) with a font compiled into the binary
//! (DejaVu Sans, from the `dejavu` crate), so a PNG looks like its SVG and needs no font
//! installed on the machine.

use std::fmt::Write as _;

use halfcar_core::error::Num;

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
const PALETTE: [&str; 8] = [
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#f0e442",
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

/// An upper estimate of the width of `text` set in DejaVu Sans at `px`: 0.64 em a character
/// (its digits are 0.636 em, most lower-case letters narrower), so that what is laid out by it
/// fits.
pub fn text_width(text: &str, px: f64) -> f64 {
    text.chars().count() as f64 * 0.64 * px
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
    for (k, panel) in panels.iter().enumerate() {
        draw(
            &mut out,
            panel,
            f64::from(width),
            f64::from(panel_height),
            k as f64 * f64::from(panel_height),
        );
    }
    out.push_str("</svg>\n");
    Ok(out)
}

/// Text made safe inside an SVG element or attribute.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The data range of one axis, widened by a margin so that no curve touches the frame: 5 % of
/// the span on a linear axis, 4 % of the decades on a log one (values <= 0 are left out there).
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
        if hi <= lo {
            return (lo / 2.0, hi * 2.0);
        }
        let pad = 10f64.powf(0.04 * (hi / lo).log10());
        return (lo / pad, hi * pad);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

/// One tick: its value, its label (empty for an unlabelled minor tick).
struct Tick {
    value: f64,
    label: String,
}

/// Ticks of a linear axis at a 1-2-5 step giving 4 to 8 of them, every label with the same
/// number of decimals (the step's), in exponent form when the axis lies outside 1e-3..1e6.
fn linear_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    let raw = (hi - lo) / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let big = lo.abs().max(hi.abs());
    let exponent_form = !(Num::PLAIN_MIN..Num::PLAIN_MAX).contains(&big);
    let e = big.log10().floor();
    let decimals = |s: f64| (-(s.log10() + 1e-9).floor()).max(0.0) as usize;
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            let label = if k == 0 {
                "0".to_string()
            } else if exponent_form {
                format!(
                    "{:.*}e{}",
                    decimals(step / 10f64.powf(e)),
                    v / 10f64.powf(e),
                    e
                )
            } else {
                format!("{:.*}", decimals(step), v)
            };
            Tick { value: v, label }
        })
        .collect()
}

/// Ticks of a log axis: every decade labelled (`0.01`, `1`, `100`, `1e-4`: the short form of
/// [`Num`]), minor ticks at 2..9 times each; with fewer than two decades inside, 2 and 5 times
/// each decade are labelled too.
fn log_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let power = |k: i32| format!("1e{k}").parse::<f64>().unwrap_or(f64::NAN);
    let decades = (d0..=d1).filter(|k| (lo..=hi).contains(&power(*k))).count();
    let mut ticks = Vec::new();
    for k in d0..=d1 {
        for m in 1..=9 {
            let v = m as f64 * power(k);
            if !(lo..=hi).contains(&v) {
                continue;
            }
            let labelled = m == 1 || (decades < 2 && (m == 2 || m == 5));
            let label = if labelled {
                Num(format!("{m}e{k}").parse().unwrap_or(v)).to_string()
            } else {
                String::new()
            };
            ticks.push(Tick { value: v, label });
        }
    }
    ticks
}

/// Maps data to pixels along one axis.
#[derive(Clone, Copy)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    /// Pixel of `lo` and of `hi`.
    from: f64,
    to: f64,
}

impl Axis {
    fn px(&self, v: f64) -> f64 {
        let f = if self.log {
            (v / self.lo).log10() / (self.hi / self.lo).log10()
        } else {
            (v - self.lo) / (self.hi - self.lo)
        };
        self.from + f * (self.to - self.from)
    }

    fn ticks(&self) -> Vec<Tick> {
        if self.log {
            log_ticks(self.lo, self.hi)
        } else {
            linear_ticks(self.lo, self.hi)
        }
    }
}

/// `title` at a size from [`TITLE_PX`] down to 14 px that fits `room` px, cut with `…` if even
/// that is too wide.
fn fit_title(title: &str, room: f64) -> (String, f64) {
    let mut px = TITLE_PX;
    while text_width(title, px) > room && px > 14.0 {
        px -= 1.0;
    }
    if text_width(title, px) <= room {
        return (title.to_string(), px);
    }
    let keep = (room / (0.64 * px)) as usize;
    let cut: String = title.chars().take(keep.saturating_sub(1)).collect();
    (format!("{}…", cut.trim_end()), px)
}

/// `text` broken into lines of at most `room` px at `px`, at spaces.
fn wrap(text: &str, room: f64, px: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if text_width(&candidate, px) > room && !line.is_empty() {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Draws one panel into `out`: `width` x `height` px from `top`.
fn draw(out: &mut String, p: &Panel, width: f64, height: f64, top: f64) {
    const PAD: f64 = 10.0;
    let xlog = p.x_scale == Scale::Log;
    let ylog = p.y_scale == Scale::Log;
    let points = || p.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = range(points().map(|q| q.0), xlog);
    let (y0, y1) = range(points().map(|q| q.1), ylog);
    let _ = writeln!(out, "<g class=\"panel\">");
    // Title and subtitle.
    let mut y = top + PAD;
    let (title, title_px) = fit_title(&p.title, width - 2.0 * PAD);
    y += title_px;
    let _ = writeln!(
        out,
        "<text class=\"title\" x=\"{:.1}\" y=\"{y:.1}\" font-size=\"{title_px}\" text-anchor=\"middle\">{}</text>",
        width / 2.0,
        escape(&title)
    );
    y += 6.0;
    if let Some(sub) = &p.subtitle {
        for line in wrap(sub, width - 2.0 * PAD, SUBTITLE_PX) {
            y += SUBTITLE_PX;
            let _ = writeln!(
                out,
                "<text class=\"subtitle\" x=\"{:.1}\" y=\"{y:.1}\" font-size=\"{SUBTITLE_PX}\" fill=\"#444444\" text-anchor=\"middle\">{}</text>",
                width / 2.0,
                escape(&line)
            );
            y += 3.0;
        }
    }
    // Across: the y label and tick labels on the left, the legend (two series or more) on the
    // right.
    let y_probe = Axis {
        lo: y0,
        hi: y1,
        log: ylog,
        from: 0.0,
        to: 1.0,
    };
    let y_ticks = y_probe.ticks();
    let tick_w = y_ticks
        .iter()
        .map(|t| text_width(&t.label, TICK_PX))
        .fold(0.0, f64::max);
    let left = PAD + LABEL_PX + 10.0 + tick_w + 10.0;
    let legend = p.series.len() >= 2;
    let legend_w = p
        .series
        .iter()
        .map(|s| text_width(&s.name, LEGEND_PX))
        .fold(0.0, f64::max)
        + 44.0;
    let right = width - PAD - if legend { legend_w + 12.0 } else { 0.0 };
    let x_axis = Axis {
        lo: x0,
        hi: x1,
        log: xlog,
        from: left,
        to: right,
    };
    // Marker labels in rows above the plot: each starts at its line (or ends at the plot's
    // right edge), and goes to the first row where it clears the label before it.
    let mut rows: Vec<f64> = Vec::new();
    let mut labels: Vec<(f64, usize, &str)> = Vec::new();
    let mut marks: Vec<&(f64, String)> = p
        .markers
        .iter()
        .filter(|(x, _)| x.is_finite() && (x0..=x1).contains(x))
        .collect();
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (x, text) in marks.iter().filter(|(_, t)| !t.is_empty()) {
        let w = text_width(text, LEGEND_PX);
        let start = (x_axis.px(*x) + 3.0).min(right - w).max(left);
        let row = rows
            .iter()
            .position(|end| *end + 8.0 <= start)
            .unwrap_or(rows.len());
        if row == rows.len() {
            rows.push(0.0);
        }
        rows[row] = start + w;
        labels.push((start, row, text.as_str()));
    }
    let strip_top = y + 4.0;
    let plot_top = strip_top + rows.len() as f64 * (LEGEND_PX + 4.0) + 6.0;
    let plot_bottom = top + height - PAD - LABEL_PX - 8.0 - TICK_PX - 8.0;
    let y_axis = Axis {
        from: plot_bottom,
        to: plot_top,
        ..y_probe
    };
    let _ = writeln!(
        out,
        "<rect class=\"plot-area\" x=\"{left:.1}\" y=\"{plot_top:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#000000\" data-x-range=\"{x0} {x1}\" data-y-range=\"{y0} {y1}\" data-x-scale=\"{}\" data-y-scale=\"{}\"/>",
        right - left,
        plot_bottom - plot_top,
        if xlog { "log" } else { "linear" },
        if ylog { "log" } else { "linear" },
    );
    // Grid, ticks and their labels.
    for t in x_axis.ticks() {
        let px = x_axis.px(t.value);
        let (shade, len) = if t.label.is_empty() {
            ("#f0f0f0", 3.0)
        } else {
            ("#dddddd", 6.0)
        };
        let _ = writeln!(
            out,
            "<line x1=\"{px:.1}\" y1=\"{plot_top:.1}\" x2=\"{px:.1}\" y2=\"{plot_bottom:.1}\" stroke=\"{shade}\"/>\n<line x1=\"{px:.1}\" y1=\"{plot_bottom:.1}\" x2=\"{px:.1}\" y2=\"{:.1}\" stroke=\"#000000\"/>",
            plot_bottom + len
        );
        if !t.label.is_empty() {
            let _ = writeln!(
                out,
                "<text class=\"tick-label x\" x=\"{px:.1}\" y=\"{:.1}\" font-size=\"{TICK_PX}\" text-anchor=\"middle\" data-value=\"{}\">{}</text>",
                plot_bottom + 6.0 + TICK_PX,
                t.value,
                escape(&t.label)
            );
        }
    }
    for t in &y_ticks {
        let py = y_axis.px(t.value);
        let (shade, len) = if t.label.is_empty() {
            ("#f0f0f0", 3.0)
        } else {
            ("#dddddd", 6.0)
        };
        let _ = writeln!(
            out,
            "<line x1=\"{left:.1}\" y1=\"{py:.1}\" x2=\"{right:.1}\" y2=\"{py:.1}\" stroke=\"{shade}\"/>\n<line x1=\"{:.1}\" y1=\"{py:.1}\" x2=\"{left:.1}\" y2=\"{py:.1}\" stroke=\"#000000\"/>",
            left - len
        );
        if !t.label.is_empty() {
            let _ = writeln!(
                out,
                "<text class=\"tick-label y\" x=\"{:.1}\" y=\"{:.1}\" font-size=\"{TICK_PX}\" text-anchor=\"end\" data-value=\"{}\">{}</text>",
                left - 8.0,
                py + 0.35 * TICK_PX,
                t.value,
                escape(&t.label)
            );
        }
    }
    // Axis labels.
    let _ = writeln!(
        out,
        "<text class=\"axis-label\" x=\"{:.1}\" y=\"{:.1}\" font-size=\"{LABEL_PX}\" text-anchor=\"middle\">{}</text>",
        (left + right) / 2.0,
        plot_bottom + 6.0 + TICK_PX + 8.0 + LABEL_PX,
        escape(&p.x_label)
    );
    let (lx, ly) = (PAD + LABEL_PX, (plot_top + plot_bottom) / 2.0);
    let _ = writeln!(
        out,
        "<text class=\"axis-label\" x=\"{lx:.1}\" y=\"{ly:.1}\" font-size=\"{LABEL_PX}\" text-anchor=\"middle\" transform=\"rotate(-90 {lx:.1} {ly:.1})\">{}</text>",
        escape(&p.y_label)
    );
    // Markers: dashed lines inside the plot, labels in the strip above it.
    for (x, _) in &marks {
        let px = x_axis.px(*x);
        let _ = writeln!(
            out,
            "<line class=\"marker\" x1=\"{px:.1}\" y1=\"{plot_top:.1}\" x2=\"{px:.1}\" y2=\"{plot_bottom:.1}\" stroke=\"#777777\" stroke-dasharray=\"5 4\"/>"
        );
    }
    for (start, row, text) in &labels {
        let _ = writeln!(
            out,
            "<text class=\"marker-label\" x=\"{start:.1}\" y=\"{:.1}\" font-size=\"{LEGEND_PX}\" fill=\"#555555\">{}</text>",
            strip_top + (*row as f64 + 1.0) * (LEGEND_PX + 4.0) - 4.0,
            escape(text)
        );
    }
    // The data: one polyline per unbroken run of drawable points.
    for (j, s) in p.series.iter().enumerate() {
        let colour = PALETTE[j % PALETTE.len()];
        let mut run: Vec<String> = Vec::new();
        let flush = |run: &mut Vec<String>, out: &mut String| {
            if run.len() >= 2 {
                let _ = writeln!(
                    out,
                    "<polyline class=\"series\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"{}\"/>",
                    run.join(" ")
                );
            }
            run.clear();
        };
        for &(x, yv) in &s.points {
            let drawable =
                x.is_finite() && yv.is_finite() && (!xlog || x > 0.0) && (!ylog || yv > 0.0);
            if drawable {
                run.push(format!("{:.1},{:.1}", x_axis.px(x), y_axis.px(yv)));
            } else {
                flush(&mut run, out);
            }
        }
        flush(&mut run, out);
    }
    // The legend, right of the plot.
    if legend {
        let (lx, ly) = (right + 12.0, plot_top);
        let h = p.series.len() as f64 * (LEGEND_PX + 8.0) + 8.0;
        let _ = writeln!(
            out,
            "<g class=\"legend\"><rect x=\"{lx:.1}\" y=\"{ly:.1}\" width=\"{legend_w:.1}\" height=\"{h:.1}\" fill=\"#ffffff\" stroke=\"#999999\"/>"
        );
        for (j, s) in p.series.iter().enumerate() {
            let cy = ly + 8.0 + (j as f64 + 0.5) * (LEGEND_PX + 8.0);
            let _ = writeln!(
                out,
                "<line x1=\"{:.1}\" y1=\"{cy:.1}\" x2=\"{:.1}\" y2=\"{cy:.1}\" stroke=\"{}\" stroke-width=\"2\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{LEGEND_PX}\">{}</text>",
                lx + 8.0,
                lx + 30.0,
                PALETTE[j % PALETTE.len()],
                lx + 36.0,
                cy + 0.35 * LEGEND_PX,
                escape(&s.name)
            );
        }
        let _ = writeln!(out, "</g>");
    }
    let _ = writeln!(out, "</g>");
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
