//! Peaks between samples: the turning point of the cubic Hermite through two samples' values
//! and rates.

/// The turning point inside (0, 1) of the cubic Hermite `p` with `p(0) = y0`, `p(1) = y1`,
/// `p'(0) = m0`, `p'(1) = m1` (slopes per unit of `s`), when `m0` and `m1` differ in sign: the
/// root of `p'` there, as `(s, p(s))`.
///
/// ```text
/// p'(s) = a s² + b s + m0,  a = 6 (y0 - y1) + 3 (m0 + m1),  b = -6 (y0 - y1) - 4 m0 - 2 m1
/// ```
pub(crate) fn hermite_turning_point(y0: f64, y1: f64, m0: f64, m1: f64) -> Option<(f64, f64)> {
    // The root does not depend on the scale of the values: solved on values scaled to about 1,
    // so that responses of 1e-194 (or 1e300) m neither underflow nor overflow in it.
    let scale = (y0 - y1).abs().max(m0.abs()).max(m1.abs());
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let (dy, n0, n1) = ((y0 - y1) / scale, m0 / scale, m1 / scale);
    let a = 6.0 * dy + 3.0 * (n0 + n1);
    let b = -6.0 * dy - 4.0 * n0 - 2.0 * n1;
    let c = n0;
    // p' goes from m0 to m1 across (0, 1), so it has one root there (or three): bracketed, found
    // by the stable quadratic formula and checked, else by bisection on the sign change.
    let dp = |s: f64| (a * s + b) * s + c;
    let mut s = f64::NAN;
    let disc = b * b - 4.0 * a * c;
    if a != 0.0 && disc >= 0.0 {
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        for r in [q / a, if q != 0.0 { c / q } else { f64::NAN }] {
            if r > 0.0 && r < 1.0 {
                s = r;
                break;
            }
        }
    } else if a == 0.0 && b != 0.0 {
        s = -c / b;
    }
    if !(s > 0.0 && s < 1.0) {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (dp(mid) > 0.0) == (n0 > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        s = 0.5 * (lo + hi);
    }
    let (s2, s3) = (s * s, s * s * s);
    let p = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * m0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * m1;
    p.is_finite().then_some((s, p))
}

/// Whether `a` and `b` are of opposite signs, neither 0 (no product: that underflows for rates
/// of 1e-194).
#[inline(always)]
pub(crate) fn opposite(a: f64, b: f64) -> bool {
    ((a > 0.0) & (b < 0.0)) | ((a < 0.0) & (b > 0.0))
}

/// The turning point between two samples `h` s apart with values `y0`, `y1` and rates `r0`,
/// `r1` (per s) of opposite signs: the extreme of the cubic Hermite through them, as (time after
/// the first sample, s; value). `None` when the rates do not change sign. What
/// [`Metrics`](crate::Metrics) refines its peaks with, for observers of their own.
///
/// ```
/// use halfcar_core::response::turning_point;
/// // y = sin t around its maximum at π/2, sampled at 1.5 and 1.7 s.
/// let (t, y) = turning_point(1.5f64.sin(), 1.7f64.sin(), 1.5f64.cos(), 1.7f64.cos(), 0.2).unwrap();
/// // Within h⁴ max|y⁗| / 384 = 4.2e-6 of the true peak, 1.
/// assert!((1.5 + t - core::f64::consts::FRAC_PI_2).abs() < 1e-4 && (y - 1.0).abs() < 4.2e-6);
/// assert!(turning_point(0.0, 1.0, 1.0, 1.0, 0.1).is_none());
/// ```
pub fn turning_point(y0: f64, y1: f64, r0: f64, r1: f64, h: f64) -> Option<(f64, f64)> {
    if !opposite(r0, r1) {
        return None;
    }
    hermite_turning_point(y0, y1, h * r0, h * r1).map(|(s, y)| (s * h, y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_turning_point_is_exact_on_cubics() {
        // y = s - s³/3 ... on a parabola 1 - (s - 0.3)²: y0 = 0.91, y1 = 0.51, m0 = 0.6, m1 = -1.4.
        let (s, y) = hermite_turning_point(0.91, 0.51, 0.6, -1.4).unwrap();
        assert!(
            (s - 0.3).abs() < 1e-14 && (y - 1.0).abs() < 1e-14,
            "{s} {y}"
        );
        // A cubic: y = s³ - 1.5 s², minimum at s = 1... shifted: y = (s-0.6)^3 - 0.75 (s-0.6)
        let f = |s: f64| (s - 0.6f64).powi(3) - 0.75 * (s - 0.6);
        let d = |s: f64| 3.0 * (s - 0.6f64).powi(2) - 0.75;
        let (s, y) = hermite_turning_point(f(0.0), f(1.0), d(0.0), d(1.0)).unwrap();
        assert!(
            (s - 0.1).abs() < 1e-12 && (y - f(0.1)).abs() < 1e-14,
            "{s} {y}"
        );
    }
}
