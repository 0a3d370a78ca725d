//! A deterministic pseudo-random generator for the tests, dependency-free.
//!
//! 64-bit linear congruential generator with Knuth's MMIX constants; the values take the top 53
//! bits of the state. The sequences are part of the tests: `layout_gen.rs` draws the generated layouts
//! from it, so changing the arithmetic changes the layouts compiled.

/// 64-bit LCG; the field is the state (the seed, before the first draw).
#[derive(Clone, Debug)]
pub struct Lcg(pub u64);

impl Lcg {
    /// Advances the state and returns its top 53 bits.
    pub fn bits53(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        self.0 >> 11
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.bits53() as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [-1, 1) (the same draw as [`Lcg::uniform`], stretched: `2 u - 1`, exactly).
    pub fn signed(&mut self) -> f64 {
        self.bits53() as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
}
