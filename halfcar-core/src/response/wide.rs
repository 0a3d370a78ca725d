//! Two `f64` side by side, for the per-sample pass of [`Metrics`](super::Metrics): a [`Pair`]
//! is one SSE2 register on x86-64 (which every x86-64 has; an array elsewhere), and a lone
//! `f64` takes what is left over. Spelt out because the vectoriser left that pass scalar in
//! every form of plain loop tried (and packed a `bool` per channel where one or of sign bits
//! does). Lane by lane, the arithmetic is the scalar arithmetic (Rust never fuses a multiply
//! and an add): the same numbers to the bit. A version in AVX registers, four channels to an
//! operation and called once per sample where the CPU has AVX2, measured slower (126-133
//! against 122-125 ms for `long_run`'s metrics).

use core::ops::{Add, Mul, Sub};

#[cfg(target_arch = "x86_64")]
use core::arch::x86_64::*;

/// The operations the pass needs, on `LANES` values at once.
pub(super) trait Wide:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self>
{
    const LANES: usize;
    /// `s[i..i + LANES]`.
    fn load(s: &[f64], i: usize) -> Self;
    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    /// Every lane 0 (no sign bit set).
    fn zero() -> Self;
    /// Into `s[i..i + LANES]`.
    fn store(self, s: &mut [f64], i: usize);
    /// Bitwise or, lane by lane.
    fn or(self, other: Self) -> Self;
    /// Bitwise exclusive or, lane by lane.
    fn xor(self, other: Self) -> Self;
    /// Whether the sign bit of some lane is set.
    fn any_sign(self) -> bool;
}

impl Wide for f64 {
    const LANES: usize = 1;
    #[inline(always)]
    fn load(s: &[f64], i: usize) -> Self {
        s[i]
    }
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn zero() -> Self {
        0.0
    }
    #[inline(always)]
    fn store(self, s: &mut [f64], i: usize) {
        s[i] = self;
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        f64::from_bits(self.to_bits() | other.to_bits())
    }
    #[inline(always)]
    fn xor(self, other: Self) -> Self {
        f64::from_bits(self.to_bits() ^ other.to_bits())
    }
    #[inline(always)]
    fn any_sign(self) -> bool {
        self.is_sign_negative()
    }
}

/// Two lanes: an SSE2 register on x86-64, [`Lanes2`] elsewhere.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub(super) struct Pair(__m128d);

#[cfg(not(target_arch = "x86_64"))]
pub(super) use Lanes2 as Pair;

/// Two lanes in an array, for targets without [`Pair`]'s registers (compiled and tested on
/// every target, so that the fallback is known to give the same numbers).
#[derive(Clone, Copy)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))] // Used by the tests there.
pub(super) struct Lanes2([f64; 2]);

// SAFETY (every `unsafe` block of `Pair`): the intrinsics need SSE2 only, which every x86-64
// has; the one that writes memory writes two `f64` within a slice whose bounds were checked.
#[cfg(target_arch = "x86_64")]
impl Wide for Pair {
    const LANES: usize = 2;
    #[inline(always)]
    fn load(s: &[f64], i: usize) -> Self {
        let s = &s[i..i + 2];
        Pair(unsafe { _mm_set_pd(s[1], s[0]) })
    }
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Pair(unsafe { _mm_set1_pd(v) })
    }
    #[inline(always)]
    fn zero() -> Self {
        Pair(unsafe { _mm_setzero_pd() })
    }
    #[inline(always)]
    fn store(self, s: &mut [f64], i: usize) {
        let s = &mut s[i..i + 2];
        unsafe { _mm_storeu_pd(s.as_mut_ptr(), self.0) }
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Pair(unsafe { _mm_or_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn xor(self, other: Self) -> Self {
        Pair(unsafe { _mm_xor_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn any_sign(self) -> bool {
        unsafe { _mm_movemask_pd(self.0) != 0 }
    }
}

impl Wide for Lanes2 {
    const LANES: usize = 2;
    #[inline(always)]
    fn load(s: &[f64], i: usize) -> Self {
        Lanes2([s[i], s[i + 1]])
    }
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lanes2([v, v])
    }
    #[inline(always)]
    fn zero() -> Self {
        Lanes2([0.0; 2])
    }
    #[inline(always)]
    fn store(self, s: &mut [f64], i: usize) {
        s[i..i + 2].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Lanes2([self.0[0].or(other.0[0]), self.0[1].or(other.0[1])])
    }
    #[inline(always)]
    fn xor(self, other: Self) -> Self {
        Lanes2([self.0[0].xor(other.0[0]), self.0[1].xor(other.0[1])])
    }
    #[inline(always)]
    fn any_sign(self) -> bool {
        self.0[0].any_sign() | self.0[1].any_sign()
    }
}

/// `+`, `-`, `*` lane by lane, by `$op` on arrays or by the intrinsics on registers.
macro_rules! arithmetic {
    ($($trait:ident, $method:ident, $op:tt, $intrinsic:ident);*) => {$(
        #[cfg(target_arch = "x86_64")]
        impl $trait for Pair {
            type Output = Pair;
            #[inline(always)]
            fn $method(self, rhs: Pair) -> Pair {
                // SAFETY: as for `Pair`'s other operations.
                Pair(unsafe { $intrinsic(self.0, rhs.0) })
            }
        }
        impl $trait for Lanes2 {
            type Output = Lanes2;
            #[inline(always)]
            fn $method(self, rhs: Lanes2) -> Lanes2 {
                Lanes2([self.0[0] $op rhs.0[0], self.0[1] $op rhs.0[1]])
            }
        }
    )*};
}

arithmetic!(Add, add, +, _mm_add_pd; Sub, sub, -, _mm_sub_pd; Mul, mul, *, _mm_mul_pd);

#[cfg(test)]
mod tests {
    use super::*;

    /// `W`'s lanes against the scalar arithmetic, on values with a sign and near the edges.
    fn computes_as_scalars<W: Wide>() {
        let a = [1.5, -0.0, 3.0, -7.25, 1e300, f64::MIN_POSITIVE];
        let b = [f64::MIN_POSITIVE, 3.0, -0.5, 2.0, 1e10, 0.5];
        let mut out = vec![0.0; 8];
        (W::load(&a, 1) * W::load(&b, 1) + W::splat(0.25) - W::load(&b, 2)).store(&mut out, 1);
        for j in 0..W::LANES {
            assert_eq!(out[1 + j], a[1 + j] * b[1 + j] + 0.25 - b[2 + j]);
        }
        assert!(W::load(&a, 1).any_sign()); // -0
        assert!(!W::load(&b, 2).xor(W::load(&b, 2)).any_sign());
        assert!(W::zero().or(W::load(&a, 1)).any_sign());
        assert!(!W::zero().or(W::splat(2.0)).any_sign());
    }

    #[test]
    fn lanes_compute_as_scalars() {
        computes_as_scalars::<f64>();
        computes_as_scalars::<Pair>();
        computes_as_scalars::<Lanes2>();
    }
}
