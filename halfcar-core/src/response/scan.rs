//! The passes [`Metrics`](super::Metrics) makes over the channels of every sample: is any
//! value a new extreme, the sums of squares, has any rate changed sign. A long summary run
//! makes them 10^7 times, so they are written for the vectoriser: straight loops over slices
//! handed in as arguments (which the compiler then knows do not overlap), in blocks of four
//! (which it packs into registers, where it left the plain loops scalar), and the tests as
//! sign bits or-ed together rather than a `bool` per channel (which it packs and unpacks
//! again). The two tests are filters that may pass a few samples more than they need to: the
//! caller then checks channel by channel, exactly.

/// Whether the sign bit is set in some of the bits that `f` gives for `items`.
#[inline(always)]
fn any_sign<T: Copy>(items: impl Iterator<Item = T>, f: impl Fn(T) -> u64) -> bool {
    let mut bits = 0;
    for item in items {
        bits |= f(item);
    }
    bits >> 63 != 0
}

/// Whether some value may lie above its `max` or below its `min`: true for every value that
/// does (`max - v` is negative, not 0, exactly when `v > max`), and for a few that do not
/// (`max - v` is `-0` for `v = 0` against `max = -0`, NaN for infinities and NaN).
#[inline(always)]
pub(super) fn any_outside(values: &[f64], max: &[f64], min: &[f64]) -> bool {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    // SAFETY: the intrinsics need SSE2 only, which this build targets (the `cfg`); none reads
    // memory.
    unsafe {
        // By hand: the vectoriser left every form of this loop scalar.
        use core::arch::x86_64::{
            _mm_movemask_pd, _mm_or_pd, _mm_set_pd, _mm_setzero_pd, _mm_sub_pd,
        };
        let pair = |s: &[f64]| _mm_set_pd(s[1], s[0]);
        let mut signs = _mm_setzero_pd();
        let (mut v, mut hi, mut lo) = (
            values.chunks_exact(2),
            max.chunks_exact(2),
            min.chunks_exact(2),
        );
        for ((v, hi), lo) in (&mut v).zip(&mut hi).zip(&mut lo) {
            let v = pair(v);
            let out = _mm_or_pd(_mm_sub_pd(pair(hi), v), _mm_sub_pd(v, pair(lo)));
            signs = _mm_or_pd(signs, out);
        }
        let rest = v.remainder().iter().zip(hi.remainder()).zip(lo.remainder());
        _mm_movemask_pd(signs) != 0 || any_sign(rest, |((&v, &hi), &lo)| test(v, hi, lo))
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
    any_sign(values.iter().zip(max).zip(min), |((&v, &hi), &lo)| {
        test(v, hi, lo)
    })
}

/// The sign bit of [`any_outside`]'s test of one value.
#[inline(always)]
fn test(v: f64, hi: f64, lo: f64) -> u64 {
    (hi - v).to_bits() | (v - lo).to_bits()
}

/// Whether the sign bits of some pair differ: every pair of signs that
/// [`opposite`](super::hermite::opposite) calls opposite, and a few more (0 against -0, NaN).
#[inline(always)]
pub(super) fn signs_differ(a: &[f64], b: &[f64]) -> bool {
    any_sign(a.iter().zip(b), |(&a, &b)| a.to_bits() ^ b.to_bits())
}

/// `sum_sq += (values · inv_scale)²`, channel by channel.
#[inline(always)]
pub(super) fn add_squares(sum_sq: &mut [f64], values: &[f64], inv_scale: &[f64]) {
    // In pairs spelt out, which the vectoriser packs into one register (it left the plain
    // loop, and a loop over the pair, scalar).
    let mut q = sum_sq.chunks_exact_mut(2);
    let (mut v, mut inv) = (values.chunks_exact(2), inv_scale.chunks_exact(2));
    for ((q, v), inv) in (&mut q).zip(&mut v).zip(&mut inv) {
        let (w0, w1) = (v[0] * inv[0], v[1] * inv[1]);
        q[0] += w0 * w0;
        q[1] += w1 * w1;
    }
    let rest = v.remainder().iter().zip(inv.remainder());
    for (q, (&v, &inv)) in q.into_remainder().iter_mut().zip(rest) {
        let w = v * inv;
        *q += w * w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_filters_pass_every_sample_they_must() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-300,
            -1e-300,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for len in 0..11 {
            for &x in &specials {
                for &bound in &specials {
                    for at in 0..len {
                        // Channel `at` holds `x`, the others sit inside wide bounds.
                        let mut values = vec![0.5; len];
                        values[at] = x;
                        let (mut max, mut min) = (vec![2.0; len], vec![-2.0; len]);
                        max[at] = bound;
                        min[at] = bound;
                        let exact = x > bound || x < bound;
                        if exact {
                            assert!(any_outside(&values, &max, &min), "{x} vs {bound}");
                        }
                        let (a, mut b) = (values.clone(), vec![0.5; len]);
                        b[at] = bound;
                        if super::super::hermite::opposite(a[at], b[at]) {
                            assert!(signs_differ(&a, &b), "{x} vs {bound}");
                        }
                    }
                }
            }
            let inside = vec![0.5; len];
            assert!(!any_outside(&inside, &vec![1.0; len], &vec![0.0; len]));
            assert!(!signs_differ(&inside, &vec![2.0; len]));
        }
    }

    #[test]
    fn squares_add_channel_by_channel() {
        for len in 0..11 {
            let values: Vec<f64> = (0..len).map(|i| i as f64 - 3.0).collect();
            let inv: Vec<f64> = (0..len).map(|i| 0.5f64.powi(i as i32)).collect();
            let mut q = vec![1.0; len];
            add_squares(&mut q, &values, &inv);
            for i in 0..len {
                assert_eq!(q[i], 1.0 + (values[i] * inv[i]).powi(2));
            }
        }
    }
}
