//! The legend: a boxed column of (line sample, name) entries, drawn where the layout puts it —
//! beside the plot or the drawing, never on it.

use plotters::prelude::*;
use plotters::style::text_anchor::HPos;

use super::text::{draw_line, line_height, text_width};
use super::{Area, Drawn, LEGEND_PX};

/// Height of one entry, px.
const ENTRY: i32 = 22;

/// How an entry shows its series: a line of this width (px), or the dot a one-point series is
/// drawn as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mark {
    Line(u32),
    Dot,
}

/// Radius, px, of a one-point series' dot (in the plot and in the legend).
pub(crate) const DOT: i32 = 5;

/// Width, px, of a legend naming `names`: sample line, gap, the longest name.
pub(crate) fn width<'a>(names: impl Iterator<Item = &'a str>) -> i32 {
    names
        .map(|n| text_width(n, LEGEND_PX))
        .fold(0.0, f64::max)
        .ceil() as i32
        + 44
}

/// Height, px, of a legend of `n` entries.
pub(crate) fn height(n: usize) -> i32 {
    n as i32 * ENTRY + 8
}

/// Draws the legend of `entries` (name, colour, mark) with its box's top-left corner at
/// `(x, y)`, `w` px wide.
pub(crate) fn draw(
    area: &Area<'_>,
    (x, y): (i32, i32),
    w: i32,
    entries: &[(&str, RGBColor, Mark)],
) -> Drawn {
    let h = height(entries.len());
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], WHITE.filled()))?;
    area.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        RGBColor(0x99, 0x99, 0x99),
    ))?;
    for (j, (name, colour, mark)) in entries.iter().enumerate() {
        let top = y + 8 + j as i32 * ENTRY;
        let cy = top + ENTRY / 2 - 1;
        match *mark {
            Mark::Line(stroke) => area.draw(&PathElement::new(
                vec![(x + 8, cy), (x + 30, cy)],
                colour.stroke_width(stroke),
            ))?,
            Mark::Dot => area.draw(&Circle::new((x + 19, cy), DOT, colour.filled()))?,
        }
        // The line box centred on the sample line.
        let text_top = cy - line_height(LEGEND_PX) / 2;
        draw_line(
            area,
            name,
            LEGEND_PX,
            &BLACK,
            (x + 36, text_top),
            HPos::Left,
        )?;
    }
    Ok(())
}
