//! Deterministic multistart: the model's damping, mixes of the box corners, a seeded spread; and
//! the choice of the best run.

use super::problem::Problem;
use super::solve::{StartRun, violation};

/// Two runs whose objectives differ by less than this (relative) reached the same optimum.
pub(crate) const SAME_OPTIMUM: f64 = 1e-3;

/// A corner mix: each coordinate at this distance from the centre of the scaled box, towards the
/// corner's side (0.2 or 0.8), so that a start is inside the box but far from its centre.
const CORNER_MIX: f64 = 0.3;

/// `count` scaled starting points in `[0, 1]^m`: `nominal` first, then the all-low and all-high
/// corner mixes, then seeded spread points alternating with the other corner mixes (in Gray-code
/// order, so neighbours differ in one parameter).
///
/// ```text
/// m = 2, count = 6:  nominal, (.2, .2), (.8, .8), spread₁, (.8, .2), spread₂
/// ```
pub(crate) fn start_points(nominal: &[f64], count: usize, seed: u64) -> Vec<Vec<f64>> {
    let m = nominal.len();
    let corner = |bits: u64| -> Vec<f64> {
        (0..m)
            .map(|j| {
                let high = (bits >> j) & 1 == 1;
                0.5 + if high { CORNER_MIX } else { -CORNER_MIX }
            })
            .collect()
    };
    let corners = if m < 63 { 1u64 << m } else { u64::MAX };
    // Gray codes other than all-low and all-high.
    let all_high = corners - 1;
    let mut mixes = (1..corners)
        .map(|i| i ^ (i >> 1))
        .filter(move |&g| g != all_high);
    let mut rng = halfcar_core::rng::SplitMix64::new(seed);
    let mut points = vec![nominal.to_vec(), corner(0), corner(all_high)];
    let mut spread_next = true;
    while points.len() < count {
        let mix = if spread_next { None } else { mixes.next() };
        match mix {
            Some(bits) => points.push(corner(bits)),
            None => points.push((0..m).map(|_| 0.05 + 0.9 * rng.uniform()).collect()),
        }
        spread_next = !spread_next;
    }
    points.truncate(count);
    points
}

/// How good a run's end point is: feasible points by objective, then infeasible ones by
/// violation.
fn rank(problem: &Problem, run: &StartRun) -> (bool, f64) {
    let v = violation(problem, &run.last, 1.0);
    if v <= 0.0 {
        (false, run.last.objective)
    } else {
        (true, v)
    }
}

/// The index of the best run and how many runs reached it (within [`SAME_OPTIMUM`]).
pub(crate) fn best(problem: &Problem, runs: &[StartRun]) -> (usize, usize) {
    let ranks: Vec<(bool, f64)> = runs.iter().map(|r| rank(problem, r)).collect();
    let b = (0..runs.len())
        .min_by(|&i, &j| {
            ranks[i]
                .0
                .cmp(&ranks[j].0)
                .then(ranks[i].1.total_cmp(&ranks[j].1))
        })
        .expect("at least one start");
    let (infeasible, value) = ranks[b];
    let reached = ranks
        .iter()
        .filter(|&&(inf, v)| {
            inf == infeasible && (v - value).abs() <= SAME_OPTIMUM * value.abs().max(1e-300)
        })
        .count();
    (b, reached)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_are_deterministic_inside_the_box_and_distinct() {
        let a = start_points(&[0.3, 0.3], 6, 7);
        assert_eq!(a, start_points(&[0.3, 0.3], 6, 7));
        assert_eq!(a[1], vec![0.2, 0.2]);
        assert_eq!(a[2], vec![0.8, 0.8]);
        assert_eq!(a[4], vec![0.8, 0.2]);
        assert_ne!(a[3], start_points(&[0.3, 0.3], 6, 8)[3]);
        for p in &a {
            assert!(p.iter().all(|&u| (0.0..=1.0).contains(&u)));
        }
        for i in 0..a.len() {
            for j in 0..i {
                assert_ne!(a[i], a[j]);
            }
        }
        assert_eq!(start_points(&[0.5], 1, 0), vec![vec![0.5]]);
        // One parameter: the corner mixes run out, the spread fills in.
        assert_eq!(start_points(&[0.5], 5, 0).len(), 5);
    }
}
