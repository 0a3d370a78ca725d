//! Long series thinned for drawing: at most about [`MAX_POINTS`] points, each a bucket's
//! extreme, so a peak is drawn where and as high as it is.

use super::Series;

/// Points kept per series (as bucket minima and maxima, so every peak is drawn where it is).
pub const MAX_POINTS: usize = 1600;

/// A series of at most about [`MAX_POINTS`] points: the samples split into equal buckets, each
/// kept as its minimum and maximum in time order, so extremes and their times survive.
pub fn decimate(name: &str, x: &[f64], y: &[f64]) -> Series {
    let n = x.len().min(y.len());
    let bucket = n.div_ceil(MAX_POINTS / 2).max(1);
    if bucket <= 2 || n == 0 {
        return Series::new(name, &x[..n], &y[..n]);
    }
    let mut points = Vec::with_capacity(MAX_POINTS + 2);
    for start in (0..n).step_by(bucket) {
        let end = (start + bucket).min(n);
        let (mut lo, mut hi) = (start, start);
        for k in start..end {
            if y[k] < y[lo] {
                lo = k;
            }
            if y[k] > y[hi] {
                hi = k;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        points.push((x[a], y[a]));
        if b != a {
            points.push((x[b], y[b]));
        }
    }
    if points.last().map(|p| p.0) != Some(x[n - 1]) {
        points.push((x[n - 1], y[n - 1]));
    }
    Series {
        name: name.to_string(),
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_extremes_and_the_ends() {
        let x: Vec<f64> = (0..10_001).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|t| (7.0 * t).sin() * (-t / 3.0).exp())
            .collect();
        let s = decimate("s", &x, &y);
        assert!(s.points.len() <= MAX_POINTS + 2);
        let max = y.iter().copied().fold(f64::MIN, f64::max);
        let min = y.iter().copied().fold(f64::MAX, f64::min);
        assert!(s.points.iter().any(|p| p.1 == max) && s.points.iter().any(|p| p.1 == min));
        assert_eq!(s.points.first().unwrap().0, 0.0);
        assert_eq!(s.points.last().unwrap().0, 10.0);
        assert!(s.points.windows(2).all(|w| w[0].0 < w[1].0));
    }
}
