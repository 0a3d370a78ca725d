//! The one random-number generator of halfcar: seeded, portable and fixed by its definition,
//! so a seed gives the same road or multistart on every platform and in every version.

/// SplitMix64 (Steele, Lea & Flood 2014): a small, fast generator whose stream is fixed by its
/// definition, so a seed gives the same road in every version and on every platform.
///
/// ```
/// let mut r = halfcar_core::rng::SplitMix64::new(7);
/// let u = r.uniform();
/// assert!((0.0..1.0).contains(&u));
/// assert_eq!(halfcar_core::rng::SplitMix64::new(7).uniform(), u); // same seed, same stream
/// ```
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on [0, 1), 53 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}
