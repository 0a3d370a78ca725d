//! The grid of a sweep given by its ends and a step (`--vmin 12 --vmax 13 --step 100`): every
//! command that sweeps builds it here, so every sweep includes both ends. A grid that stopped at
//! the last whole step would drop the end the user asked for (a ride limit at 12.4 km/h reported
//! as "> 12, not limited" from a sweep of 12 km/h alone).

/// Relative slack (of a step) under which the last whole step counts as the end: `0.1` to `0.3`
/// by `0.1` is three points, not three and a copy of `0.3` a rounding error away.
const SLACK: f64 = 1e-9;

/// The points `from`, `from + step`, ... while they are at most `to`, each computed (not
/// accumulated), then `to` itself when the last whole step falls short of it.
///
/// `from <= to` and `step > 0`, finite (the callers check and name their flags); [`count`]
/// says how many points this gives before any is made.
///
/// ```
/// use halfcar_core::grid::inclusive;
/// assert_eq!(inclusive(1.0, 3.0, 1.0), [1.0, 2.0, 3.0]);
/// assert_eq!(inclusive(1.0, 3.5, 1.0), [1.0, 2.0, 3.0, 3.5]); // the end is always swept
/// assert_eq!(inclusive(12.0, 13.0, 100.0), [12.0, 13.0]);
/// assert_eq!(inclusive(0.1, 0.3, 0.1).len(), 3); // not a rounding error's extra point
/// assert_eq!(inclusive(5.0, 5.0, 1.0), [5.0]);
/// ```
pub fn inclusive(from: f64, to: f64, step: f64) -> Vec<f64> {
    let whole = whole_steps(from, to, step) as usize;
    let mut points: Vec<f64> = (0..=whole).map(|k| from + k as f64 * step).collect();
    if short_of_end(from, to, step, whole as f64) {
        points.push(to);
    }
    points
}

/// How many points [`inclusive`] gives, as a float, so that a huge count can be refused before
/// it is made.
///
/// ```
/// use halfcar_core::grid::count;
/// assert_eq!(count(1.0, 120.0, 1.0), 120.0);
/// assert_eq!(count(0.1, 0.3, 0.1), 3.0);
/// assert_eq!(count(12.0, 13.0, 100.0), 2.0);
/// ```
pub fn count(from: f64, to: f64, step: f64) -> f64 {
    let whole = whole_steps(from, to, step);
    whole + 1.0 + f64::from(u8::from(short_of_end(from, to, step, whole)))
}

fn whole_steps(from: f64, to: f64, step: f64) -> f64 {
    ((to - from) / step + SLACK).floor().max(0.0)
}

fn short_of_end(from: f64, to: f64, step: f64, whole: f64) -> bool {
    to - (from + whole * step) > SLACK * step
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Over ranges that a step divides, nearly divides and does not divide: both ends swept,
    /// increasing, no gap over a step, no two points closer than the slack, and `count` agrees.
    #[test]
    fn every_grid_starts_and_ends_where_asked_and_never_skips_a_step() {
        let mut k = 0u64;
        let mut next = || {
            k = k
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (k >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut cases = vec![
            (12.0, 13.0, 100.0),
            (0.1, 0.3, 0.1),
            (1.0, 120.0, 1.0),
            (5.0, 150.0, 5.0),
            (0.0, 1.0, 1.0 / 3.0),
            (7.0, 7.0, 2.0),
            (1.0, 1.0 + 1e-12, 1.0),
        ];
        for _ in 0..2000 {
            let from = 200.0 * next();
            let span = 100.0 * next() * next();
            let step = (span + 1e-3) * (0.001 + 2.0 * next());
            cases.push((from, from + span, step));
        }
        for (from, to, step) in cases {
            let g = inclusive(from, to, step);
            assert_eq!(g.len() as f64, count(from, to, step), "{from} {to} {step}");
            assert_eq!(g[0], from);
            // Rounding of `from + k step`: a few ulps of the largest point.
            let ulps = 8.0 * f64::EPSILON * to.abs().max(from.abs());
            let last = *g.last().unwrap();
            assert!((last - to).abs() <= SLACK * step + ulps, "{g:?} for {to}");
            for w in g.windows(2) {
                assert!(w[1] - w[0] > SLACK * step, "{from} {to} {step}: {w:?}");
                assert!(w[1] - w[0] <= step + ulps, "{from} {to} {step}: {w:?}");
            }
        }
    }
}
