//! Lanes of `f64` side by side, for the passes of [`Metrics`](super::Metrics) over its
//! channels: a [`Pair`] is one SSE2 register on x86-64 (which every x86-64 has; an array
//! elsewhere), a [`Quad`] an AVX register (where the CPU has one), and a lone `f64` takes what
//! is left over. Spelt out because the vectoriser left those passes scalar in every form of
//! plain loop tried (and packed a `bool` per channel where one or of sign bits does). Lane by
//! lane, the arithmetic is the scalar arithmetic (Rust never fuses a multiply and an add): the
//! same numbers to the bit. AVX pays once a block of samples ([`super::block`]): called once
//! per sample, a pass in AVX registers measured slower (126-133 against 122-125 ms for
//! `long_run`'s metrics, 2026-12-18).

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
    /// `self`, or `floor` in the lanes where `self` is not above it (`maxpd`'s rule, which
    /// [`Lane::at_least`](crate::lanes::Lane::at_least) shares).
    fn at_least(self, floor: Self) -> Self;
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
    #[inline(always)]
    fn at_least(self, floor: Self) -> Self {
        crate::lanes::Lane::at_least(self, floor)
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
    #[inline(always)]
    fn at_least(self, floor: Self) -> Self {
        Pair(unsafe { _mm_max_pd(self.0, floor.0) })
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
    #[inline(always)]
    fn at_least(self, floor: Self) -> Self {
        Lanes2([
            self.0[0].at_least(floor.0[0]),
            self.0[1].at_least(floor.0[1]),
        ])
    }
}

/// `+`, `-`, `*` lane by lane, by `$op` on arrays or by the intrinsics on registers.
macro_rules! arithmetic {
    ($($trait:ident, $method:ident, $op:tt, $intrinsic:expr);*) => {$(
        #[cfg(target_arch = "x86_64")]
        impl $trait for Pair {
            type Output = Pair;
            #[inline(always)]
            fn $method(self, rhs: Pair) -> Pair {
                // SAFETY: as for `Pair`'s other operations.
                Pair(unsafe { $intrinsic.0(self.0, rhs.0) })
            }
        }
        #[cfg(target_arch = "x86_64")]
        impl $trait for Quad {
            type Output = Quad;
            #[inline(always)]
            fn $method(self, rhs: Quad) -> Quad {
                // SAFETY: as for `Quad`'s other operations.
                Quad(unsafe { $intrinsic.1(self.0, rhs.0) })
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

arithmetic!(
    Add, add, +, (_mm_add_pd, _mm256_add_pd);
    Sub, sub, -, (_mm_sub_pd, _mm256_sub_pd);
    Mul, mul, *, (_mm_mul_pd, _mm256_mul_pd)
);

/// Sign bits or-ed together, of `W`s, of pairs and of single values: the tests of the passes.
pub(super) struct Signs<W> {
    wide: W,
    pair: Pair,
    one: f64,
}

impl<W: Wide> Signs<W> {
    #[inline(always)]
    pub fn new() -> Self {
        Signs {
            wide: W::zero(),
            pair: Pair::zero(),
            one: 0.0,
        }
    }
    #[inline(always)]
    pub fn any(&self) -> bool {
        self.wide.any_sign() | self.pair.any_sign() | self.one.any_sign()
    }
}

/// What a pass does for entry `j` of a group of channels, `T::LANES` entries at once: it
/// returns its test, whose sign bits are or-ed together.
pub(super) trait LaneOp {
    fn apply<T: Wide>(&mut self, j: usize) -> T;
}

/// Entries `0..len` by `op`: `W::LANES` at a time, then a pair, then one, as they fit; their
/// tests or-ed into `signs`.
#[inline(always)]
pub(super) fn by_lanes<W: Wide>(len: usize, signs: &mut Signs<W>, op: &mut impl LaneOp) {
    let mut j = 0;
    while j + W::LANES <= len {
        signs.wide = signs.wide.or(op.apply::<W>(j));
        j += W::LANES;
    }
    while j + Pair::LANES <= len {
        signs.pair = signs.pair.or(op.apply::<Pair>(j));
        j += Pair::LANES;
    }
    if j < len {
        signs.one = signs.one.or(op.apply::<f64>(j));
    }
}

/// Four lanes: an AVX register. Only for code compiled with AVX enabled and run where the CPU
/// has it ([`avx`]): elsewhere its operations are calls to functions in AVX instructions.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub(super) struct Quad(__m256d);

/// Whether this CPU has AVX, for [`Quad`].
#[cfg(target_arch = "x86_64")]
pub(super) fn avx() -> bool {
    std::is_x86_feature_detected!("avx")
}

// SAFETY (every `unsafe` block of `Quad`): the intrinsics need AVX, which the code that makes
// a `Quad` has checked for ([`avx`]); the one that writes memory writes four `f64` within a
// slice whose bounds were checked.
#[cfg(target_arch = "x86_64")]
impl Wide for Quad {
    const LANES: usize = 4;
    #[inline(always)]
    fn load(s: &[f64], i: usize) -> Self {
        let s = &s[i..i + 4];
        Quad(unsafe { _mm256_loadu_pd(s.as_ptr()) })
    }
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Quad(unsafe { _mm256_set1_pd(v) })
    }
    #[inline(always)]
    fn zero() -> Self {
        Quad(unsafe { _mm256_setzero_pd() })
    }
    #[inline(always)]
    fn store(self, s: &mut [f64], i: usize) {
        let s = &mut s[i..i + 4];
        unsafe { _mm256_storeu_pd(s.as_mut_ptr(), self.0) }
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Quad(unsafe { _mm256_or_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn xor(self, other: Self) -> Self {
        Quad(unsafe { _mm256_xor_pd(self.0, other.0) })
    }
    #[inline(always)]
    fn any_sign(self) -> bool {
        unsafe { _mm256_movemask_pd(self.0) != 0 }
    }
    #[inline(always)]
    fn at_least(self, floor: Self) -> Self {
        Quad(unsafe { _mm256_max_pd(self.0, floor.0) })
    }
}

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
        // Floors: a NaN or a tie gives the floor, as `maxpd` does.
        let floors = [-1.0, 0.0, 3.0, f64::NAN, -8.0, 1.0];
        let mut floored = vec![0.0; 8];
        W::load(&a, 1)
            .at_least(W::load(&floors, 1))
            .store(&mut floored, 1);
        for j in 0..W::LANES {
            let (v, f) = (a[1 + j], floors[1 + j]);
            let want = if v > f { v } else { f };
            assert_eq!(floored[1 + j].to_bits(), want.to_bits(), "lane {j}");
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
        #[cfg(target_arch = "x86_64")]
        if avx() {
            /// # Safety
            /// Only where the CPU has AVX.
            #[target_feature(enable = "avx")]
            unsafe fn quads() {
                computes_as_scalars::<Quad>();
            }
            // SAFETY: AVX was detected.
            unsafe { quads() }
        }
    }
}
