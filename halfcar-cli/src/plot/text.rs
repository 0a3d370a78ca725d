//! Text: the fonts every picture uses, the widths the layout plans with, titles shrunk to fit,
//! subtitles wrapped, and one line of text drawn with its box where the layout put it.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Area, Drawn, TITLE_PX};

/// The family every text names; [`super::svg_to_png`] maps it to the bundled DejaVu Sans.
const FAMILY: &str = "sans-serif";

/// The plotters font that comes out `px` pixels high in the SVG.
///
/// plotters' SVG backend writes `font-size` as the requested size / 1.24 (its model of a font's
/// line height); asking for `px * 1.24`, nudged up to the next float where the division falls
/// short, gives exactly `px`, so the sizes the layout (and the tests) count on are the ones
/// written.
pub(crate) fn font(px: f64) -> FontDesc<'static> {
    let mut size = px * 1.24;
    while size / 1.24 < px {
        size = f64::from_bits(size.to_bits() + 1);
    }
    (FAMILY, size).into_font()
}

/// An upper estimate of the width of `text` set in DejaVu Sans at `px`: 0.64 em a character
/// (its digits are 0.636 em, most lower-case letters narrower), so that what is laid out by it
/// fits.
pub fn text_width(text: &str, px: f64) -> f64 {
    text.chars().count() as f64 * 0.64 * px
}

/// The height, px, that the layout keeps for one line of text at `px`: the glyphs' box (1 em
/// above the baseline, a quarter below) and a little air.
pub(crate) fn line_height(px: f64) -> i32 {
    (1.3 * px).ceil() as i32
}

/// Draws one line of `text` at `px` in `colour`, anchored horizontally at `x` by `h`, with the
/// top of its line box at `top`.
///
/// plotters sets a top-anchored text 0.76 em below its point (`dy`), so at
/// `top + ceil(0.24 px)` the baseline falls at least one em below `top`: the ascenders stay in
/// the box.
pub(crate) fn draw_line(
    area: &Area<'_>,
    text: &str,
    px: f64,
    colour: &RGBColor,
    (x, top): (i32, i32),
    h: HPos,
) -> Drawn {
    let style = font(px).color(colour).pos(Pos::new(h, VPos::Top));
    let y = top + (0.24 * px).ceil() as i32;
    area.draw(&Text::new(text.to_string(), (x, y), style))?;
    Ok(())
}

/// `title` at a size from [`TITLE_PX`] down to 14 px that fits `room` px, cut with `…` if even
/// that is too wide.
pub(crate) fn fit_title(title: &str, room: f64) -> (String, f64) {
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
pub(crate) fn wrap(text: &str, room: f64, px: f64) -> Vec<String> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fonts_come_out_at_the_size_asked_for() {
        for px in [14.0, 16.0, 20.0, 17.0] {
            let size = font(px).get_size();
            assert!(
                size / 1.24 >= px && (size / 1.24 - px) < 1e-12,
                "{px}: {size}"
            );
        }
    }

    #[test]
    fn long_titles_shrink_then_are_cut_and_subtitles_wrap() {
        assert_eq!(fit_title("Bounce", 500.0), ("Bounce".to_string(), TITLE_PX));
        let (cut, px) = fit_title(&"Bounce ".repeat(20), 300.0);
        assert_eq!(px, 14.0);
        assert!(cut.ends_with('…') && text_width(&cut, px) <= 300.0, "{cut}");
        let lines = wrap("a bb ccc dddd", text_width("a bb", 10.0), 10.0);
        assert_eq!(lines, ["a bb", "ccc", "dddd"]);
    }
}
