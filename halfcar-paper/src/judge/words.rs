//! Prose helpers the claims share: speed ranges, lists of layouts and of failures, and where a
//! sweep's pitch peak is. Plain text only.

use halfcar_core::PaperLayout;

use crate::compute::resolution::Resolution;
use crate::compute::sweep::SweepSeries;

/// `speeds` (ascending, km/h) as runs of consecutive sweep speeds: `2-9, 13 km/h`.
///
/// ```
/// use halfcar_paper::judge::words::ranges;
/// assert_eq!(ranges(&[2.0, 3.0, 4.0, 9.0], 1.0), "2-4, 9 km/h");
/// assert_eq!(ranges(&[], 1.0), "none");
/// ```
pub fn ranges(speeds: &[f64], step: f64) -> String {
    if speeds.is_empty() {
        return "none".into();
    }
    let mut parts = Vec::new();
    let mut start = speeds[0];
    for w in speeds.windows(2) {
        if w[1] - w[0] > step * 1.5 {
            parts.push((start, w[0]));
            start = w[1];
        }
    }
    parts.push((start, speeds[speeds.len() - 1]));
    let text: Vec<String> = parts
        .iter()
        .map(|&(a, b)| {
            if a == b {
                format!("{a}")
            } else {
                format!("{a}-{b}")
            }
        })
        .collect();
    format!("{} km/h", text.join(", "))
}

/// Layout names as a phrase: `the 4x4`, `the 4x4, 6x6 and 8x8`, or `none`.
pub(crate) fn layouts(names: &[PaperLayout]) -> String {
    match names {
        [] => "none".into(),
        [one] => format!("the {one}"),
        [init @ .., last] => {
            let init: Vec<&str> = init.iter().map(|l| l.name()).collect();
            format!("the {} and {last}", init.join(", "))
        }
    }
}

/// Failures joined into one sentence part.
pub(crate) fn list(items: &[String]) -> String {
    items.join("; ")
}

/// The speed step of a sweep series, km/h.
pub(crate) fn step_of(s: &SweepSeries) -> f64 {
    match s.points.as_slice() {
        [a, b, ..] => b.speed_kmh() - a.speed_kmh(),
        _ => 1.0,
    }
}

/// Where the largest peak |pitch| of `s` is, to within `resolution`: `at 27 km/h` or `at every
/// speed from 1 to 40 km/h`.
pub fn where_largest(s: &SweepSeries, resolution: &Resolution) -> String {
    let (lo, hi) = s.pitch_plateau_kmh(resolution);
    if lo == hi {
        format!("at {lo} km/h")
    } else {
        format!("at every speed from {lo} to {hi} km/h")
    }
}
