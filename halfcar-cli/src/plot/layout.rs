//! Where every part of one panel goes, in whole pixels of the document: title and subtitle on
//! top, the marker-label strip under them, the plot with its tick and axis-label areas, and the
//! legend column to the right. Decided here, before plotters draws anything, so that nothing
//! overlaps by construction.

use super::axis::Axis;
use super::text::{fit_title, line_height, text_width, wrap};
use super::{LEGEND_PX, Panel, SUBTITLE_PX, Scale, TICK_PX, legend};

/// Space around the panel's content, px.
const PAD: i32 = 10;
/// Height of the area under the plot: tick marks, tick labels, the x-axis label.
pub(super) const X_AREA: i32 = 46;
/// Tick mark length, px; plotters sets labels twice this far from the axis.
pub(super) const TICK_MARK: i32 = 5;

/// One panel laid out.
pub(super) struct Layout {
    /// The document's size, px.
    pub canvas: (i32, i32),
    /// The title (fitted) and its size, px, with the top of its line.
    pub title: (String, f64, i32),
    /// Subtitle lines with the top of each.
    pub subtitle: Vec<(String, i32)>,
    /// Marker lines' x (data units), the ones inside the x range.
    pub markers: Vec<f64>,
    /// Marker labels: text, left x, top y of the line box, px.
    pub labels: Vec<(String, i32, i32)>,
    /// The plotting pixels: left, top, right, bottom (right and bottom exclusive).
    pub plot: [i32; 4],
    /// Width of the area left of the plot (tick labels, y-axis label).
    pub y_area: i32,
    /// The legend box's top-left corner and width, with two series or more.
    pub legend: Option<(i32, i32, i32)>,
    /// The axes: ranges and ticks.
    pub x: Axis,
    pub y: Axis,
}

impl Layout {
    /// The layout of `p` in a `width` x `canvas_height` document, the panel `height` px high
    /// from `top`.
    pub fn new(p: &Panel, width: i32, height: i32, top: i32, canvas_height: i32) -> Self {
        let points = || p.series.iter().flat_map(|s| s.points.iter());
        let x = Axis::of(points().map(|q| q.0), p.x_scale == Scale::Log);
        let y = Axis::of(points().map(|q| q.1), p.y_scale == Scale::Log);
        let room = f64::from(width - 2 * PAD);
        let mut cursor = top + PAD;
        let (title, title_px) = fit_title(&p.title, room);
        let title = (title, title_px, cursor);
        cursor += line_height(title_px);
        let mut subtitle = Vec::new();
        if let Some(sub) = &p.subtitle {
            for line in wrap(sub, room, SUBTITLE_PX) {
                subtitle.push((line, cursor));
                cursor += line_height(SUBTITLE_PX);
            }
        }
        // Across: tick labels and the y-axis label on the left, the legend on the right.
        let tick_w = y
            .ticks
            .iter()
            .map(|t| text_width(&t.label, TICK_PX))
            .fold(0.0, f64::max);
        // The rotated axis label (one line, ~20 px), then the tick labels, right-aligned
        // 2 x TICK_MARK from the axis.
        let y_area = tick_w.ceil() as i32 + 24 + 2 * TICK_MARK;
        let left = PAD + y_area;
        let legend_w =
            (p.series.len() >= 2).then(|| legend::width(p.series.iter().map(|s| s.name.as_str())));
        let right = width - PAD - legend_w.map_or(0, |w| w + 12);
        // Marker labels in rows above the plot: each starts just right of its line (or ends at
        // the plot's right edge), in the first row where it clears the label before it. The
        // lines stop at the plot's top, so a label in the strip never crosses one.
        let px = |v: f64| f64::from(left) + f64::from(right - 1 - left) * x.fraction(v);
        let mut markers: Vec<&(f64, String)> = p
            .markers
            .iter()
            .filter(|(v, _)| v.is_finite() && (x.lo..=x.hi).contains(v))
            .collect();
        markers.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut rows: Vec<i32> = Vec::new();
        let mut placed: Vec<(String, i32, usize)> = Vec::new();
        for (v, text) in markers.iter().filter(|(_, t)| !t.is_empty()) {
            let w = text_width(text, LEGEND_PX).ceil() as i32;
            let start = ((px(*v) + 4.0).ceil() as i32).min(right - w).max(left);
            let row = rows
                .iter()
                .position(|end| *end + 8 <= start)
                .unwrap_or(rows.len());
            if row == rows.len() {
                rows.push(0);
            }
            rows[row] = start + w;
            placed.push((text.clone(), start, row));
        }
        let strip_top = cursor + 2;
        let row_h = line_height(LEGEND_PX);
        let labels = placed
            .into_iter()
            .map(|(t, x, row)| (t, x, strip_top + row as i32 * row_h))
            .collect();
        let plot_top = strip_top + rows.len() as i32 * row_h + 4;
        let plot_bottom = top + height - 8 - X_AREA;
        Layout {
            canvas: (width, canvas_height),
            title,
            subtitle,
            markers: markers.iter().map(|(v, _)| *v).collect(),
            labels,
            plot: [left, plot_top, right, plot_bottom],
            y_area,
            legend: legend_w.map(|w| (right + 12, plot_top, w)),
            x,
            y,
        }
    }
}
