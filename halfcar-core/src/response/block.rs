//! [`Metrics`](super::Metrics) takes its samples a block at a time. Each sample's channels are
//! written into a row of a block ([`super::scan`]); a full block is tested and its squares
//! summed channel by channel down its rows, with the bounds, scales and sums in registers
//! (where one sample at a time loads and stores them all for every sample). A long summary
//! run takes 10^7 samples, nearly all of them inside the extremes so far and with every rate of
//! the sign it had: a block of those is done. Any other block (a row that may hold a new
//! extreme, a rate that may have changed sign, a sample off the output grid) is taken again
//! row by row, exactly, from the sums it started from: the same numbers to the bit as one
//! sample at a time, since the fast path sums the same squares in the same order.
//!
//! The tests are filters that pass every row they must and a few more. A value `v` beyond
//! `max` makes `max - v` negative and not 0 (`max - v` is `-0` for `v = 0` against
//! `max = -0`, and NaN for infinities and NaN, which pass too), so the tests are sign bits
//! or-ed together; the row by row pass applies the same test to each row, so that a block
//! fails exactly when one of its rows would.

use super::scan::widths;
use super::wide::{LaneOp, Pair, Signs, Wide, by_lanes};
#[cfg(target_arch = "x86_64")]
use super::wide::{Quad, avx};

/// Rows of a block: enough that the bounds and sums loaded once serve many samples, few
/// enough that a block taken again row by row costs little (and below 64, the bits of a mask).
pub(super) const BLOCK: usize = 32;

/// The rows of the block being filled, after the last row of the block before.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Block {
    /// `BLOCK + 1` rows of `width`: time, the values, the rates of the refined channels. Row 0
    /// is the last row of the block before (time NaN, values NaN, rates 0 before the first).
    rows: Vec<f64>,
    width: usize,
    /// Rows filled after row 0.
    filled: usize,
    /// Bit `r` set: row `r` is off the output grid.
    off_grid: u64,
    /// The registers [`passes`] runs in.
    lanes: Lanes,
}

/// The registers [`passes`] runs in: pairs on every CPU, AVX where the CPU has it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Lanes {
    #[default]
    Pairs,
    /// Made only by [`Lanes::of_cpu`], where the CPU has AVX.
    #[cfg(target_arch = "x86_64")]
    Avx,
}

impl Lanes {
    /// The widest registers this CPU has.
    fn of_cpu() -> Self {
        #[cfg(target_arch = "x86_64")]
        if avx() {
            return Lanes::Avx;
        }
        Lanes::Pairs
    }
}

impl Block {
    /// For samples of `n` axles.
    pub fn new(n: usize) -> Self {
        let (len, refined) = widths(n);
        let width = 1 + len + refined;
        let mut rows = vec![0.0; (BLOCK + 1) * width];
        rows[..1 + len].fill(f64::NAN);
        Block {
            rows,
            width,
            filled: 0,
            off_grid: 0,
            lanes: Lanes::of_cpu(),
        }
    }

    /// Rows filled after row 0.
    pub fn filled(&self) -> usize {
        self.filled
    }

    /// Row `r`: time, values, rates.
    #[inline(always)]
    pub fn row(&self, r: usize) -> &[f64] {
        &self.rows[r * self.width..(r + 1) * self.width]
    }

    /// Whether row `r` is on the output grid.
    pub fn on_grid(&self, r: usize) -> bool {
        self.off_grid & (1 << r) == 0
    }

    /// Whether every row is filled.
    #[inline(always)]
    pub fn full(&self) -> bool {
        self.filled == BLOCK
    }

    /// The next row to fill, of a sample of `n` axles at `t` (on the output grid or not),
    /// with its time written. The block must not be full.
    #[inline(always)]
    pub fn push(&mut self, t: f64, on_grid: bool, n: usize) -> &mut [f64] {
        debug_assert!(
            self.filled < BLOCK,
            "a full block is restarted before it takes more"
        );
        let (len, refined) = widths(n);
        let w = 1 + len + refined;
        debug_assert_eq!(w, self.width);
        self.filled += 1;
        self.off_grid |= u64::from(!on_grid) << self.filled;
        let row = &mut self.rows[self.filled * w..(self.filled + 1) * w];
        row[0] = t;
        row
    }

    /// The block is done: its last row becomes row 0 of the next.
    #[inline(always)]
    pub fn restart(&mut self) {
        let w = self.width;
        let last = self.filled * w;
        self.rows.copy_within(last..last + w, 0);
        self.filled = 0;
        self.off_grid = 0;
    }
}

/// The figures a full block is tested against, channel `i` at index `i` (time excluded).
pub(super) struct Bounds<'a> {
    pub max: &'a [f64],
    pub min: &'a [f64],
    pub inv_scale: &'a [f64],
    pub sum_sq: &'a [f64],
    /// `sum_sq` with the squares of every row added, written: the caller keeps it when the
    /// block passes.
    pub next_sum_sq: &'a mut [f64],
}

/// Whether a full block of samples of `n` axles passes: every row on the output grid, inside
/// the extremes, with the signs of the rates of the row before. `b.next_sum_sq` is written
/// unless a row is off the grid (which fails at once). `N` is `n` where the caller knows it as a constant (so that the passes are
/// unrolled and no index is checked), else 0. In AVX registers where the CPU has them: four
/// channels to an operation, and operations of three operands (no copies).
#[inline(always)]
pub(super) fn passes<const N: usize>(block: &Block, n: usize, b: Bounds<'_>) -> bool {
    passes_in_lanes::<N>(block, n, b, block.lanes)
}

/// [`passes`] in the registers `lanes`, which the tests choose to run every kind the CPU has.
#[inline(always)]
fn passes_in_lanes<const N: usize>(block: &Block, n: usize, b: Bounds<'_>, lanes: Lanes) -> bool {
    if block.off_grid != 0 {
        return false;
    }
    match lanes {
        // SAFETY: a `Lanes::Avx` is made only where the CPU has AVX.
        #[cfg(target_arch = "x86_64")]
        Lanes::Avx => unsafe { passes_avx::<N>(block, n, b) },
        Lanes::Pairs => passes_in::<Pair>(block, if N == 0 { n } else { N }, b),
    }
}

/// [`passes`] in AVX registers.
///
/// # Safety
/// Only where the CPU has AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn passes_avx<const N: usize>(block: &Block, n: usize, b: Bounds<'_>) -> bool {
    passes_in::<Quad>(block, if N == 0 { n } else { N }, b)
}

/// [`passes`] with `W` the widest lanes.
#[inline(always)]
fn passes_in<W: Wide>(block: &Block, n: usize, b: Bounds<'_>) -> bool {
    debug_assert_eq!(block.filled, BLOCK);
    let (len, refined) = widths(n);
    let width = 1 + len + refined;
    let rows = &block.rows[..(BLOCK + 1) * width];
    let mut signs = Signs::<W>::new();
    let mut values = Values {
        rows,
        width,
        max: &b.max[..len],
        min: &b.min[..len],
        inv_scale: &b.inv_scale[..len],
        sum_sq: &b.sum_sq[..len],
        next_sum_sq: &mut b.next_sum_sq[..len],
    };
    by_lanes(len, &mut signs, &mut values);
    by_lanes(
        refined,
        &mut signs,
        &mut Rates {
            rows,
            width,
            at: 1 + len,
        },
    );
    !signs.any()
}

/// The values of channels `j..j + LANES` down the rows: tested against the extremes, their
/// squares summed.
struct Values<'a, 'b> {
    rows: &'a [f64],
    width: usize,
    max: &'a [f64],
    min: &'a [f64],
    inv_scale: &'a [f64],
    sum_sq: &'a [f64],
    next_sum_sq: &'b mut [f64],
}

impl LaneOp for Values<'_, '_> {
    #[inline(always)]
    fn apply<T: Wide>(&mut self, j: usize) -> T {
        let (hi, lo, inv) = (
            T::load(self.max, j),
            T::load(self.min, j),
            T::load(self.inv_scale, j),
        );
        let (mut sum, mut signs) = (T::load(self.sum_sq, j), T::zero());
        for row in self.rows[self.width..].chunks_exact(self.width) {
            let v = T::load(row, 1 + j);
            signs = signs.or((hi - v).or(v - lo));
            let w = v * inv;
            sum = sum + w * w;
        }
        sum.store(self.next_sum_sq, j);
        signs
    }
}

/// The rates of refined channels `j..j + LANES` down the rows (from row 0's): their signs
/// tested against the row before's.
struct Rates<'a> {
    rows: &'a [f64],
    width: usize,
    /// Index of the first rate in a row.
    at: usize,
}

impl LaneOp for Rates<'_> {
    #[inline(always)]
    fn apply<T: Wide>(&mut self, j: usize) -> T {
        let mut before = T::load(self.rows, self.at + j);
        let mut signs = T::zero();
        for row in self.rows[self.width..].chunks_exact(self.width) {
            let d = T::load(row, self.at + j);
            signs = signs.or(d.xor(before));
            before = d;
        }
        signs
    }
}

/// The test of one row, as the block's applies it to every row: whether some value may be a
/// new extreme, and whether some rate may have changed sign since the row before.
pub(super) fn row_test(
    row: &[f64],
    before: &[f64],
    len: usize,
    max: &[f64],
    min: &[f64],
) -> RowTest {
    let sign = |x: f64| x.is_sign_negative();
    let values = &row[1..1 + len];
    let outside = values
        .iter()
        .zip(max.iter().zip(min))
        .fold(false, |any, (&v, (&hi, &lo))| {
            any | sign((hi - v).or(v - lo))
        });
    let rates = row[1 + len..].iter().zip(&before[1 + len..]);
    let turning = rates.fold(false, |any, (&d, &p)| any | sign(d.xor(p)));
    RowTest { outside, turning }
}

/// What [`row_test`] found.
pub(super) struct RowTest {
    /// Some value may be a new extreme.
    pub outside: bool,
    /// Some rate may have changed sign.
    pub turning: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether a full one-axle block (8 values, 4 rates) passes: every entry 0.5 but entry
    /// `at`, which is `base` in every row (row 0's rates too) and `x` in row `r`; tested
    /// against `max` and `min`. Checks that the block's test is the or of its rows'.
    fn block_passes(r: usize, at: usize, x: f64, base: f64, max: &[f64], min: &[f64]) -> bool {
        let (len, refined) = widths(1);
        let mut block = Block::new(1);
        block.rows[1 + len..1 + len + refined].fill(0.5);
        block.rows[1 + at] = base;
        for k in 1..=BLOCK {
            let row = block.push(k as f64, true, 1);
            row[1..].fill(0.5);
            row[1 + at] = if k == r { x } else { base };
        }
        let pass = both_passes(&block, max, min).0;
        let mut any = false;
        for k in 1..=BLOCK {
            let t = row_test(block.row(k), block.row(k - 1), len, max, min);
            any |= t.outside | t.turning;
        }
        assert_eq!(pass, !any, "row {r}, entry {at}: {x} among {base}");
        pass
    }

    /// [`passes`] of a full one-axle block against `max`, `min`, scales 0.5 and sums 1, and
    /// the sums it wrote: the same in pairs and in AVX registers (where the CPU has them).
    fn both_passes(block: &Block, max: &[f64], min: &[f64]) -> (bool, Vec<f64>) {
        let len = max.len();
        let (inv, sums) = (vec![0.5; len], vec![1.0; len]);
        let mut found = Vec::new();
        for lanes in [Lanes::Pairs, Lanes::of_cpu()] {
            let mut next = vec![0.0; len];
            let b = Bounds {
                max,
                min,
                inv_scale: &inv,
                sum_sq: &sums,
                next_sum_sq: &mut next,
            };
            found.push((passes_in_lanes::<1>(block, 1, b, lanes), next));
        }
        assert!(found[0] == found[1], "pairs and AVX registers differ");
        found.swap_remove(0)
    }

    #[test]
    fn a_block_fails_where_a_row_must() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-300,
            -1e-300,
            f64::INFINITY,
            -f64::INFINITY,
        ];
        let (len, refined) = widths(1);
        // Each value channel and each rate, in a pair or alone, in the first, a middle and
        // the last row; the other rows at the bound (or of the rate's sign), which pass.
        for r in [1, 7, BLOCK] {
            for at in 0..len + refined {
                for &x in &specials {
                    for &bound in &specials {
                        let (mut max, mut min) = (vec![2.0; len], vec![-2.0; len]);
                        if at < len {
                            max[at] = bound;
                            min[at] = bound;
                        }
                        let pass = block_passes(r, at, x, bound, &max, &min);
                        if at < len && x != bound {
                            assert!(!pass, "{x} against {bound}, channel {at}, row {r}");
                        }
                        let opposite = (x > 0.0 && bound < 0.0) || (x < 0.0 && bound > 0.0);
                        if at >= len && opposite {
                            assert!(!pass, "{x} after {bound}, rate {at}, row {r}");
                        }
                        if bound.is_finite() && x == bound && x.to_bits() == bound.to_bits() {
                            assert!(pass, "{x} among {bound}, entry {at}, row {r}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_quiet_block_passes_with_its_squares_summed() {
        let (len, _) = widths(1);
        let mut block = Block::new(1);
        for k in 1..=BLOCK {
            block.push(k as f64, true, 1)[1..].fill(0.5);
        }
        assert!(block.full());
        // Row 0's rates are 0, of the sign of 0.5.
        let (max, min) = (vec![1.0; len], vec![0.0; len]);
        let (pass, next) = both_passes(&block, &max, &min);
        assert!(pass);
        // 1 + BLOCK (0.5 · 0.5)², exactly.
        assert_eq!(next, vec![1.0 + BLOCK as f64 / 16.0; len]);
        // A block with a row off the grid does not pass, and says which.
        block.restart();
        assert_eq!(block.row(0)[0], BLOCK as f64);
        for k in 1..=BLOCK {
            block.push(k as f64, k != 3, 1)[1..].fill(0.5);
        }
        assert!(!block.on_grid(3) && block.on_grid(4));
        assert!(!both_passes(&block, &max, &min).0);
    }
}
