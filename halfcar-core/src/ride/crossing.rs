//! The first crossing of a limit along a speed grid, refined by bisection: the search of the
//! shock-limited speed, whose peak is not monotone in speed (wheelbase filtering lets it fall
//! again above a speed that reached the limit), so "the" limit speed is the lowest grid speed
//! that reaches it, refined between it and the grid speed before.
//!
//! [`ride_limited_speed`](super::ride_limited_speed) does the same for absorbed power, a smooth
//! function of speed that it refines by regula falsi to a relative 1e-9; a shock peak jumps where
//! the axle that sets it changes, so this search bisects to a resolution in speed instead.

/// Where a speed sweep left the limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Bound {
    /// Reached between two grid speeds (or at the first grid speed above the lowest).
    Reached,
    /// Already reached at the grid's lowest speed: the limit speed is at or below it.
    BelowVmin,
    /// Not reached at any grid speed: the limit speed is above the grid (or there is none).
    AboveVmax,
}

impl Bound {
    /// The name reports write (the serialised form too).
    ///
    /// ```
    /// assert_eq!(halfcar_core::ride::Bound::BelowVmin.name(), "below_vmin");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Bound::Reached => "reached",
            Bound::BelowVmin => "below_vmin",
            Bound::AboveVmax => "above_vmax",
        }
    }
}

/// What [`first_crossing`] finds.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossing<T> {
    /// The speed found (the grid's unit): the lowest speed the bisection saw reach the limit,
    /// within `resolution` above a speed that does not; for [`Bound::BelowVmin`] the grid's first
    /// speed; `None` for [`Bound::AboveVmax`].
    pub speed: Option<f64>,
    /// Where the limit was found.
    pub bound: Bound,
    /// The grid speeds evaluated, in order, up to and with the first that reached the limit
    /// (the whole grid when none did), with their evaluations.
    pub grid: Vec<(f64, T)>,
    /// The evaluation at `speed` (`None` for [`Bound::AboveVmax`]).
    pub at: Option<T>,
    /// Evaluations the bisection made.
    pub bisections: usize,
}

/// The speed grid `from`, `from + step`, ... (each computed, not accumulated), always ending at
/// `to`: a last step shorter than `step` when `to - from` is not a whole number of steps.
///
/// ```
/// use halfcar_core::ride::speed_grid;
/// assert_eq!(speed_grid(5.0, 100.0, 5.0).len(), 20);
/// assert_eq!(speed_grid(5.0, 22.0, 5.0), [5.0, 10.0, 15.0, 20.0, 22.0]);
/// assert_eq!(speed_grid(0.1, 0.3, 0.1), [0.1, 0.2, 0.30000000000000004]);
/// ```
pub fn speed_grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    // The 1e-9 takes a whole number of steps that rounding puts a hair short as whole.
    let n = ((to - from) / step + 1e-9).floor().max(0.0) as usize;
    let mut grid: Vec<f64> = (0..=n).map(|k| from + k as f64 * step).collect();
    if to - grid[n] > 1e-9 * step {
        grid.push(to);
    }
    grid
}

/// The first speed of `grid` (increasing) whose `value` reaches `limit`, refined by bisection
/// between it and the grid speed before until the bracket is at most `resolution` wide.
///
/// `eval` evaluates a batch of speeds (the grid goes to it `chunk` speeds at a time, so that it
/// can run them in parallel, and the search stops after the first batch with a crossing; the
/// bisection asks for one speed at a time); `value` reads the figure from an evaluation. Since the
/// figure need not be monotone, the bisection keeps a bracket `[lo, hi]` with `value(lo) < limit
/// <= value(hi)` and returns `hi`: a speed that reaches the limit, within `resolution` of one
/// that does not (a crossing, not necessarily the lowest inside the first grid interval).
///
/// ```
/// use halfcar_core::ride::{Bound, first_crossing};
/// // Rises, falls back, rises again: the limit 1 is first crossed at sqrt(0.5) ~ 0.7071.
/// let f = |v: f64| if v < 1.0 { 2.0 * v * v } else { 3.0 - v };
/// let grid = [0.25, 0.5, 0.75, 1.0, 1.25, 2.5, 3.0];
/// let c = first_crossing(&grid, 1.0, 1e-3, 2, |vs| Ok::<_, ()>(vs.iter().map(|&v| f(v)).collect()), |y| *y).unwrap();
/// assert_eq!(c.bound, Bound::Reached);
/// assert!((c.speed.unwrap() - 0.5f64.sqrt()).abs() <= 1e-3);
/// assert_eq!(c.grid.len(), 3); // up to 0.75, the first over the limit
/// ```
///
/// # Panics
/// If `grid` is empty or `chunk` is 0.
#[track_caller]
pub fn first_crossing<T: Clone, E>(
    grid: &[f64],
    limit: f64,
    resolution: f64,
    chunk: usize,
    mut eval: impl FnMut(&[f64]) -> Result<Vec<T>, E>,
    value: impl Fn(&T) -> f64,
) -> Result<Crossing<T>, E> {
    assert!(!grid.is_empty() && chunk > 0, "a grid and a batch size");
    let mut seen: Vec<(f64, T)> = Vec::new();
    let mut first = None;
    for speeds in grid.chunks(chunk) {
        let values = eval(speeds)?;
        for (&v, y) in speeds.iter().zip(values) {
            let over = value(&y) >= limit;
            seen.push((v, y));
            if over {
                first = Some(seen.len() - 1);
                break;
            }
        }
        if first.is_some() {
            break;
        }
    }
    let Some(k) = first else {
        return Ok(Crossing {
            speed: None,
            bound: Bound::AboveVmax,
            grid: seen,
            at: None,
            bisections: 0,
        });
    };
    seen.truncate(k + 1);
    if k == 0 {
        let (v, y) = seen[0].clone();
        return Ok(Crossing {
            speed: Some(v),
            bound: Bound::BelowVmin,
            grid: seen,
            at: Some(y),
            bisections: 0,
        });
    }
    let mut lo = seen[k - 1].0;
    let (mut hi, mut at) = seen[k].clone();
    let mut bisections = 0;
    while hi - lo > resolution {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break; // the bracket is down to adjacent floats
        }
        let y = eval(&[mid])?.pop().expect("an evaluation per speed asked");
        bisections += 1;
        if value(&y) >= limit {
            (hi, at) = (mid, y);
        } else {
            lo = mid;
        }
    }
    Ok(Crossing {
        speed: Some(hi),
        bound: Bound::Reached,
        grid: seen,
        at: Some(at),
        bisections,
    })
}

/// The most evaluations [`first_crossing`] bisects for a grid step `step` and a `resolution`:
/// `ceil(log2(step / resolution))` (0 when the step is already within it).
///
/// ```
/// assert_eq!(halfcar_core::ride::bisections(5.0, 0.1), 6); // 5 / 2^6 = 0.078
/// assert_eq!(halfcar_core::ride::bisections(0.1, 0.1), 0);
/// ```
pub fn bisections(step: f64, resolution: f64) -> usize {
    if step <= resolution {
        0
    } else {
        (step / resolution).log2().ceil() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(
        f: impl Fn(f64) -> f64,
        grid: &[f64],
        limit: f64,
        chunk: usize,
    ) -> (Crossing<f64>, Vec<f64>) {
        let mut asked = Vec::new();
        let c = first_crossing(
            grid,
            limit,
            0.1,
            chunk,
            |vs| {
                asked.extend_from_slice(vs);
                Ok::<_, ()>(vs.iter().map(|&v| f(v)).collect())
            },
            |y| *y,
        )
        .unwrap();
        (c, asked)
    }

    /// A peak that rises over the limit, falls below it and rises again: the first crossing is
    /// the one found, whatever the batch size, and the grid record stops at the first grid speed
    /// over the limit.
    #[test]
    fn the_first_crossing_of_a_non_monotone_curve_is_found() {
        // Over 2 only on 23..31 and above 62 (a bump, then the rise).
        let f = |v: f64| {
            if (23.0..31.0).contains(&v) {
                2.5
            } else if v > 62.0 {
                3.0
            } else {
                1.0
            }
        };
        let grid = speed_grid(5.0, 100.0, 5.0);
        for chunk in [1, 3, 4, 20] {
            let (c, asked) = run(f, &grid, 2.0, chunk);
            assert_eq!(c.bound, Bound::Reached);
            let v = c.speed.unwrap();
            assert!((23.0..=23.1).contains(&v), "chunk {chunk}: {v}");
            assert_eq!(c.at, Some(2.5));
            let kept: Vec<f64> = c.grid.iter().map(|p| p.0).collect();
            assert_eq!(kept, [5.0, 10.0, 15.0, 20.0, 25.0]);
            // The batch holding 25 km/h is the last evaluated; nothing beyond it.
            let last_batch_end = (5usize).div_ceil(chunk) * chunk;
            let grid_asked = asked.len() - c.bisections;
            assert_eq!(grid_asked, last_batch_end.min(grid.len()), "chunk {chunk}");
        }
        // Starting above the bump, the later crossing.
        let (c, _) = run(f, &speed_grid(35.0, 100.0, 5.0), 2.0, 4);
        assert!((62.0..=62.1).contains(&c.speed.unwrap()));
    }

    /// Bisection halves the bracket down to the resolution and keeps a speed over the limit:
    /// on a linear rise the crossing of the limit is within the resolution below the answer.
    #[test]
    fn bisection_brackets_the_crossing_to_the_resolution() {
        let f = |v: f64| 0.1 * v; // reaches 2.5 at 25
        for (lo, step) in [(5.0, 5.0), (3.3, 7.0), (24.99, 0.05)] {
            let grid = speed_grid(lo, 100.0, step);
            let (c, _) = run(f, &grid, 2.5, 4);
            let v = c.speed.unwrap();
            assert!((25.0..=25.1).contains(&v), "{lo} {step}: {v}");
            assert!(f(v) >= 2.5 && c.at == Some(f(v)));
            assert!(c.bisections <= bisections(step, 0.1));
        }
    }

    #[test]
    fn the_bounds_of_the_grid_are_reported() {
        let grid = speed_grid(5.0, 100.0, 5.0);
        let (c, asked) = run(|_| 3.0, &grid, 2.5, 4);
        assert_eq!(
            (c.bound, c.speed, c.grid.len()),
            (Bound::BelowVmin, Some(5.0), 1)
        );
        assert_eq!(asked.len(), 4);
        let (c, _) = run(|v| v / 100.0, &grid, 2.5, 4);
        assert_eq!((c.bound, c.speed, c.at), (Bound::AboveVmax, None, None));
        assert_eq!(c.grid.len(), 20);
        // Reached exactly at the grid's top (vmax is always on the grid).
        let (c, _) = run(|v| v / 40.0, &speed_grid(5.0, 100.0, 7.0), 2.5, 4);
        assert_eq!(c.bound, Bound::Reached);
        assert!((99.9..=100.0).contains(&c.speed.unwrap()));
    }
}
