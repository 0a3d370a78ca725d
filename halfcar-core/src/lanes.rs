//! The number type of batched runs: `L` values of `f64` side by side, one per scenario, with the
//! elementwise arithmetic the generated equations use. A leaf: it knows nothing of models,
//! roads or integrators, so the parameter storage ([`Coefficients`](crate::batch::Coefficients))
//! and the batch engine can both build on it.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// `L` values of `f64`, one per scenario, with elementwise arithmetic (which the compiler maps to
/// SIMD registers: 2 lanes per SSE2 register, 4 per AVX2 one).
///
/// ```
/// use halfcar_core::batch::Lanes;
/// let a = Lanes([1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(2.0 * a - a * a, Lanes([1.0, 0.0, -3.0, -8.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> Lanes<L> {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        Lanes([v; L])
    }
}

/// `lanes` as one slice of `f64`, lane values of a component side by side.
#[inline(always)]
pub(crate) fn flat<const L: usize>(lanes: &[Lanes<L>]) -> &[f64] {
    // SAFETY: `Lanes<L>` is `repr(transparent)` over `[f64; L]`, so a slice of `n` of them is
    // `n * L` contiguous, aligned, initialised `f64`s borrowed for the same lifetime.
    unsafe { core::slice::from_raw_parts(lanes.as_ptr().cast::<f64>(), lanes.len() * L) }
}

/// As [`flat`], mutably.
#[inline(always)]
pub(crate) fn flat_mut<const L: usize>(lanes: &mut [Lanes<L>]) -> &mut [f64] {
    // SAFETY: as in `flat`; the borrow is unique because `lanes` is.
    unsafe { core::slice::from_raw_parts_mut(lanes.as_mut_ptr().cast::<f64>(), lanes.len() * L) }
}

impl<const L: usize> Default for Lanes<L> {
    #[inline(always)]
    fn default() -> Self {
        Lanes([0.0; L])
    }
}

macro_rules! elementwise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(mut self, rhs: Self) -> Self {
                // An indexed loop over the array in place: `array::from_fn` or `map` build a
                // new array through a closure, which LLVM left scalar and through the stack.
                for j in 0..L {
                    self.0[j] $op rhs.0[j];
                }
                self
            }
        }
    };
}
elementwise!(Add, add, +=);
elementwise!(Sub, sub, -=);
elementwise!(Mul, mul, *=);
elementwise!(Div, div, /=);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(mut self) -> Self {
        for j in 0..L {
            self.0[j] = -self.0[j];
        }
        self
    }
}

impl<const L: usize> Mul<Lanes<L>> for f64 {
    type Output = Lanes<L>;
    #[inline(always)]
    fn mul(self, mut rhs: Lanes<L>) -> Lanes<L> {
        for j in 0..L {
            rhs.0[j] *= self;
        }
        rhs
    }
}

/// A number type the generated equations of motion can run on: `f64` (one vehicle) or
/// [`Lanes<L>`] (`L` vehicles). Code generic over it also needs `f64: Mul<T, Output = T>`, for
/// the folded axle positions.
pub trait Lane:
    Copy
    + Default
    + Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `self`, or `floor` where `self` is not above it, lane by lane: a tyre force floored at
    /// its static load, a stop's penetration at 0. The comparison of x86's `maxsd`/`maxpd`
    /// (`floor` where either is NaN), so one vehicle and its lanes round alike.
    fn at_least(self, floor: Self) -> Self;
}

impl Lane for f64 {
    #[inline(always)]
    fn at_least(self, floor: f64) -> f64 {
        if self > floor { self } else { floor }
    }
}

impl<const L: usize> Lane for Lanes<L> {
    #[inline(always)]
    fn at_least(mut self, floor: Self) -> Self {
        for j in 0..L {
            self.0[j] = self.0[j].at_least(floor.0[j]);
        }
        self
    }
}
