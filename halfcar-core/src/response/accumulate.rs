//! The running figures behind [`Metrics`](super::Metrics): the extremes and their times, the
//! scaled sums of squares, and the turning points between samples, taken a block of samples at
//! a time ([`super::block`]) and, where a block does not pass its test, row by row.

use super::block::{self, Block, Bounds};
use super::hermite::{hermite_turning_point, opposite};
use super::{Sample, scan};

/// The figures and the block being filled.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Accumulators {
    block: Block,
    pub figures: Figures,
    /// `figures.sum_sq` with a passing block's squares, as [`block::passes`] writes it.
    next_sum_sq: Vec<f64>,
}

/// One array per figure, channel `i` at index `i` (time excluded).
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Figures {
    pub max: Vec<f64>,
    pub t_max: Vec<f64>,
    pub min: Vec<f64>,
    pub t_min: Vec<f64>,
    /// Sum of `(v · inv_scale)²`: with the scale a power of two near the largest |v| so far,
    /// the squares neither overflow (a road of 1e300 m) nor underflow (values of 1e-194).
    pub sum_sq: Vec<f64>,
    pub inv_scale: Vec<f64>,
}

/// The power of two at or above `a` (> 0, finite) as its reciprocal, kept in the normal range.
fn inv_power_of_two(a: f64) -> f64 {
    if !(a > 0.0 && a.is_finite()) {
        return 1.0;
    }
    let e = (a.log2().ceil() as i64).clamp(-1021, 1022);
    // 2^-e, built from its exponent bits: exact.
    f64::from_bits(((1023 - e) as u64) << 52)
}

impl Accumulators {
    /// For samples of `n` axles.
    pub fn new(n: usize) -> Self {
        let (len, _) = scan::widths(n);
        Accumulators {
            block: Block::new(n),
            figures: Figures {
                max: vec![f64::NEG_INFINITY; len],
                t_max: vec![0.0; len],
                min: vec![f64::INFINITY; len],
                t_min: vec![0.0; len],
                sum_sq: vec![0.0; len],
                inv_scale: vec![1.0; len],
            },
            next_sum_sq: vec![0.0; len],
        }
    }

    /// Starts over for samples of `n` axles.
    pub fn start(&mut self, n: usize) {
        *self = Accumulators::new(n);
    }

    /// Takes sample `s` of `n` axles; `on_grid` samples count for the RMS, the others for peaks
    /// only. A full block is taken at once where it passes its test if `BLOCKS`, else row by
    /// row (the reference the blocks must give to the bit). Inlined where the caller knows `n`
    /// as a constant, so that the row is written without a check or a call.
    #[inline(always)]
    pub fn take<const BLOCKS: bool>(&mut self, s: &Sample<'_>, n: usize, on_grid: bool) {
        scan::write(&mut self.block.push(s.t, on_grid, n)[1..], s, n);
        if self.block.full() {
            self.close::<BLOCKS>(n);
        }
    }

    /// Takes the rows of the full block. Once a block, so a call: the sample's path stays
    /// small enough to be inlined into the integrator's loop.
    #[inline(never)]
    fn close<const BLOCKS: bool>(&mut self, n: usize) {
        // The common layouts with their sizes as constants, so that the passes are unrolled.
        match n {
            2 => self.close_sized::<2, BLOCKS>(n),
            3 => self.close_sized::<3, BLOCKS>(n),
            4 => self.close_sized::<4, BLOCKS>(n),
            n => self.close_sized::<0, BLOCKS>(n),
        }
    }

    /// [`Accumulators::close`] for `n` axles (`N` if not 0): all rows at once where the block
    /// passes (and `BLOCKS`), else row by row.
    #[inline(always)]
    fn close_sized<const N: usize, const BLOCKS: bool>(&mut self, n: usize) {
        let f = &self.figures;
        let pass = BLOCKS
            && block::passes::<N>(
                &self.block,
                n,
                Bounds {
                    max: &f.max,
                    min: &f.min,
                    inv_scale: &f.inv_scale,
                    sum_sq: &f.sum_sq,
                    next_sum_sq: &mut self.next_sum_sq,
                },
            );
        if pass {
            core::mem::swap(&mut self.figures.sum_sq, &mut self.next_sum_sq);
        } else {
            self.by_rows();
        }
        self.block.restart();
    }

    /// The rows of the block so far, one by one.
    #[cold]
    fn by_rows(&mut self) {
        for r in 1..=self.block.filled() {
            let (row, before) = (self.block.row(r), self.block.row(r - 1));
            self.figures.take_row(row, before, self.block.on_grid(r));
        }
    }

    /// Takes the rows of a block not yet full (the run has ended).
    pub fn flush(&mut self) {
        if self.block.filled() > 0 {
            self.by_rows();
            self.block.restart();
        }
    }

    /// The last row taken (time, values, rates), once flushed.
    pub fn last(&self) -> &[f64] {
        self.block.row(0)
    }
}

impl Figures {
    /// Takes one row (time, values, rates) after `before`, the row taken last. New extremes
    /// grow rare as a run goes on (a step response settles, a random record's record highs
    /// come ever later): only then are times (and the scales of the sums) updated channel by
    /// channel, before the squares are added at the scales they set.
    fn take_row(&mut self, row: &[f64], before: &[f64], on_grid: bool) {
        let len = self.max.len();
        let test = block::row_test(row, before, len, &self.max, &self.min);
        let values = &row[1..1 + len];
        if test.outside {
            self.record_extremes(row[0], values);
        }
        if on_grid {
            self.add_squares(values);
        }
        // A rate that changes sign between two samples brackets a turning point of its channel
        // that the samples may cut short: found by the cubic Hermite through both samples.
        if test.turning && !before[0].is_nan() {
            self.refine(before, row);
        }
    }

    /// `sum_sq += (v · inv_scale)²` over `values`.
    fn add_squares(&mut self, values: &[f64]) {
        for ((q, &v), &inv) in self.sum_sq.iter_mut().zip(values).zip(&self.inv_scale) {
            let w = v * inv;
            *q += w * w;
        }
    }

    /// Strict comparisons keep the first time of a repeated extreme; NaN never replaces one.
    fn record_extremes(&mut self, t: f64, values: &[f64]) {
        for (i, &v) in values.iter().enumerate() {
            self.take_extreme(i, v, t);
        }
    }

    /// Channel `i`'s value `v` at `t`, as an extreme where it beats one.
    fn take_extreme(&mut self, i: usize, v: f64, t: f64) {
        if v > self.max[i] {
            self.max[i] = v;
            self.t_max[i] = t;
        }
        if v < self.min[i] {
            self.min[i] = v;
            self.t_min[i] = t;
        }
        self.rescale(i, v.abs());
    }

    /// Keeps channel `i`'s scale at or above `a`: the sum so far is rescaled by a power of two
    /// (exact unless its smallest terms underflow, which are then below 1e-300 of the largest).
    fn rescale(&mut self, i: usize, a: f64) {
        let sum_sq = &mut self.sum_sq[i];
        if *sum_sq == 0.0 && a > 0.0 && a.is_finite() {
            // The first value that is not 0 sets the scale (up or down).
            self.inv_scale[i] = inv_power_of_two(a);
        } else if a * self.inv_scale[i] > 1.0 {
            let inv = inv_power_of_two(a);
            let ratio = inv / self.inv_scale[i];
            *sum_sq *= ratio * ratio;
            self.inv_scale[i] = inv;
        }
    }

    /// The turning points of the cubic Hermite through rows `before` and `row` of every refined
    /// channel whose rate changed sign, taken as extremes where they beat them.
    fn refine(&mut self, before: &[f64], row: &[f64]) {
        let len = self.max.len();
        let (t0, t1) = (before[0], row[0]);
        let h = t1 - t0;
        let rates = row[1 + len..].iter().zip(&before[1 + len..]);
        for (i, (&d1, &d0)) in rates.enumerate() {
            if !opposite(d0, d1) {
                continue;
            }
            let (y0, y1) = (before[1 + i], row[1 + i]);
            let Some((s, y)) = hermite_turning_point(y0, y1, h * d0, h * d1) else {
                continue;
            };
            self.take_extreme(i, y, t0 + s * h);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_are_exact_powers_of_two() {
        for (a, inv) in [
            (1.0, 1.0),
            (0.75, 1.0),
            (3.0, 0.25),
            (1e-300, 2f64.powi(996)),
        ] {
            assert_eq!(inv_power_of_two(a), inv, "{a}");
        }
        assert_eq!(inv_power_of_two(f64::INFINITY), 1.0);
        assert_eq!(inv_power_of_two(0.0), 1.0);
    }
}
