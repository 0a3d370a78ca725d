//! The pass [`Metrics`](super::Metrics) makes over the channels of every sample, in one go: each
//! value is computed from the state, written to the row, tested against its extremes and
//! squared into the sums, and each refined channel's rate tested against its sign at the
//! previous sample. A long summary run makes it 10^7 times: as separate passes over a row that
//! was just written (each value stored alone, then loaded in pairs, which the processor cannot
//! forward from the stores) it cost 61 ns a sample beside 94 ns for the integration step, and
//! 30 ns in one pass (`long_run` bench, 2026-12-18).
//!
//! The two tests are filters that pass every sample they must and a few more: the caller then
//! checks channel by channel, exactly. A value `v` beyond `max` makes `max - v` negative and not
//! 0 (`max - v` is `-0` for `v = 0` against `max = -0`, and NaN for infinities and NaN, which
//! pass too), so the tests are sign bits or-ed together.

use super::Sample;
use super::wide::{Pair, Wide};

/// What the pass reads and writes, channel `i` at index `i` (time excluded).
pub(super) struct Scan<'a> {
    /// This sample's values, written.
    pub values: &'a mut [f64],
    pub max: &'a [f64],
    pub min: &'a [f64],
    pub inv_scale: &'a [f64],
    pub sum_sq: &'a [f64],
    /// `sum_sq` with this sample's squares added (when on the grid), written: the caller keeps
    /// it unless some value is a new extreme, whose scale may change first.
    pub next_sum_sq: &'a mut [f64],
    /// This sample's rates of the refined channels, written, and the previous sample's.
    pub slope: &'a mut [f64],
    pub prev_slope: &'a [f64],
}

/// What the tests found.
pub(super) struct Found {
    /// Some value may be a new extreme.
    pub outside: bool,
    /// Some rate may have changed sign.
    pub turning: bool,
}

/// A group of channels, valued a pair at a time or one: the same formula for both, so the
/// same numbers (and the one [`Sample`]'s accessors and rows use).
pub(super) trait Group {
    fn at<W: Wide>(&self, j: usize) -> W;
}

/// Channels that are consecutive entries of a slice, the first at index `.1`.
struct Entries<'a>(&'a [f64], usize);

impl Group for Entries<'_> {
    #[inline(always)]
    fn at<W: Wide>(&self, j: usize) -> W {
        W::load(self.0, self.1 + j)
    }
}

/// Suspension deflections `Zb + l θ - Zw` (what [`Sample::deflection`] gives), or their rates
/// from the rates.
pub(super) struct Deflections<'a> {
    hull: (f64, f64),
    positions: &'a [f64],
    /// The wheels' displacements (or rates), from index 2.
    state: &'a [f64],
}

impl<'a> Deflections<'a> {
    /// The deflections of sample `s`.
    #[inline(always)]
    pub fn of(s: &Sample<'a>) -> Self {
        Deflections {
            hull: (s.state[0], s.state[1]),
            positions: s.positions,
            state: s.state,
        }
    }
    /// Their rates.
    #[inline(always)]
    pub fn rates_of(s: &Sample<'a>) -> Self {
        Deflections {
            hull: (s.rate[0], s.rate[1]),
            positions: s.positions,
            state: s.rate,
        }
    }
}

impl Group for Deflections<'_> {
    #[inline(always)]
    fn at<W: Wide>(&self, j: usize) -> W {
        let (zb, th) = (W::splat(self.hull.0), W::splat(self.hull.1));
        zb + W::load(self.positions, j) * th - W::load(self.state, 2 + j)
    }
}

/// Tyre forces `Kw (z_r - Zw)`, as [`Sample::tyre_force`].
pub(super) struct TyreForces<'a> {
    stiffness: &'a [f64],
    road: &'a [f64],
    state: &'a [f64],
}

impl<'a> TyreForces<'a> {
    /// The tyre forces of sample `s`.
    #[inline(always)]
    pub fn of(s: &Sample<'a>) -> Self {
        TyreForces {
            stiffness: s.tyre_stiffness,
            road: s.road,
            state: s.state,
        }
    }
}

impl Group for TyreForces<'_> {
    #[inline(always)]
    fn at<W: Wide>(&self, j: usize) -> W {
        W::load(self.stiffness, j) * (W::load(self.road, j) - W::load(self.state, 2 + j))
    }
}

/// Sign bits or-ed together, of pairs and of single values.
struct Signs {
    pair: Pair,
    one: f64,
}

impl Signs {
    #[inline(always)]
    fn new() -> Self {
        Signs {
            pair: Pair::zero(),
            one: 0.0,
        }
    }
    #[inline(always)]
    fn any(&self) -> bool {
        self.pair.any_sign() | self.one.any_sign()
    }
}

/// What is done for entry `j` of a group, `T::LANES` entries at once, or-ing its test into
/// `signs`.
trait Step {
    fn step<T: Wide>(&mut self, signs: &mut T, j: usize);
}

/// Entries `0..len` of a group by `step`, in pairs and the last alone.
#[inline(always)]
fn by_pairs(len: usize, signs: &mut Signs, step: &mut impl Step) {
    let mut j = 0;
    while j + Pair::LANES <= len {
        step.step::<Pair>(&mut signs.pair, j);
        j += Pair::LANES;
    }
    if j < len {
        step.step::<f64>(&mut signs.one, j);
    }
}

/// A group's values: written, tested against the extremes, squared into the sums.
struct Values<'s, 'a, G> {
    scan: &'s mut Scan<'a>,
    at: usize,
    on_grid: bool,
    group: &'s G,
}

impl<G: Group> Step for Values<'_, '_, G> {
    #[inline(always)]
    fn step<T: Wide>(&mut self, signs: &mut T, j: usize) {
        let (s, i, v) = (&mut *self.scan, self.at + j, self.group.at::<T>(j));
        v.store(s.values, i);
        let (hi, lo) = (T::load(s.max, i), T::load(s.min, i));
        *signs = signs.or((hi - v).or(v - lo));
        if self.on_grid {
            let w = v * T::load(s.inv_scale, i);
            (T::load(s.sum_sq, i) + w * w).store(s.next_sum_sq, i);
        }
    }
}

/// A group's rates: written, their signs tested against the previous sample's.
struct Rates<'s, 'a, G> {
    scan: &'s mut Scan<'a>,
    at: usize,
    group: &'s G,
}

impl<G: Group> Step for Rates<'_, '_, G> {
    #[inline(always)]
    fn step<T: Wide>(&mut self, signs: &mut T, j: usize) {
        let (s, i, d) = (&mut *self.scan, self.at + j, self.group.at::<T>(j));
        d.store(s.slope, i);
        *signs = signs.or(d.xor(T::load(s.prev_slope, i)));
    }
}

impl Scan<'_> {
    /// The pass over sample `s` of `n` axles; `on_grid` samples count for the sums.
    #[inline(always)]
    pub fn run(&mut self, s: &Sample<'_>, n: usize, on_grid: bool) -> Found {
        // Sliced to their lengths once, so that with `n` a constant no index is checked.
        let s = &Sample {
            t: s.t,
            state: &s.state[..4 + 2 * n],
            rate: &s.rate[..4 + 2 * n],
            road: &s.road[..n],
            positions: &s.positions[..n],
            tyre_stiffness: &s.tyre_stiffness[..n],
        };
        let (x, rate, road) = (s.state, s.rate, s.road);
        let mut signs = Signs::new();
        // Bounce and pitch, the wheels, the deflections, the tyre forces, the road, the
        // accelerations: the channel order.
        let (deflections, tyres) = (Deflections::of(s), TyreForces::of(s));
        self.group(&mut signs, 0, 2 + n, on_grid, &Entries(x, 0));
        self.group(&mut signs, 2 + n, n, on_grid, &deflections);
        self.group(&mut signs, 2 + 2 * n, n, on_grid, &tyres);
        self.group(&mut signs, 2 + 3 * n, n, on_grid, &Entries(road, 0));
        self.group(&mut signs, 2 + 4 * n, 2, on_grid, &Entries(rate, n + 2));
        let outside = signs.any();
        // The rates: of bounce, pitch and the wheels (the state's derivative holds them), and
        // of the deflections.
        let mut signs = Signs::new();
        let deflections = Deflections::rates_of(s);
        self.rates(&mut signs, 0, 2 + n, &Entries(rate, 0));
        self.rates(&mut signs, 2 + n, n, &deflections);
        Found {
            outside,
            turning: signs.any(),
        }
    }

    /// The `len` channels from `at`, valued by `group`.
    #[inline(always)]
    fn group(
        &mut self,
        signs: &mut Signs,
        at: usize,
        len: usize,
        on_grid: bool,
        group: &impl Group,
    ) {
        let mut values = Values {
            scan: self,
            at,
            on_grid,
            group,
        };
        by_pairs(len, signs, &mut values);
    }

    /// The rates of the `len` refined channels from `at`, valued by `group`.
    #[inline(always)]
    fn rates(&mut self, signs: &mut Signs, at: usize, len: usize, group: &impl Group) {
        let mut rates = Rates {
            scan: self,
            at,
            group,
        };
        by_pairs(len, signs, &mut rates);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The group pass over `values` against bounds `max` / `min` and previous rates `prev`:
    /// (some value outside, some rate's sign changed), and the sums it wrote.
    fn pass(values: &[f64], max: &[f64], min: &[f64], prev: &[f64]) -> (bool, bool, Vec<f64>) {
        let len = values.len();
        let (mut row, mut next, mut slope) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        let (inv, sums) = (vec![0.5; len], vec![1.0; len]);
        let mut scan = Scan {
            values: &mut row,
            max,
            min,
            inv_scale: &inv,
            sum_sq: &sums,
            next_sum_sq: &mut next,
            slope: &mut slope,
            prev_slope: prev,
        };
        let (mut outside, mut turning) = (Signs::new(), Signs::new());
        scan.group(&mut outside, 0, len, true, &Entries(values, 0));
        scan.rates(&mut turning, 0, len, &Entries(values, 0));
        assert_eq!(row, values);
        (outside.any(), turning.any(), next)
    }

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
            -f64::INFINITY,
        ];
        // Lengths with and without an odd last channel, and the channel tested in a pair or
        // alone.
        for len in 1..6 {
            for at in 0..len {
                for &x in &specials {
                    for &bound in &specials {
                        let mut values = vec![0.5; len];
                        values[at] = x;
                        let (mut max, mut min) = (vec![2.0; len], vec![-2.0; len]);
                        max[at] = bound;
                        min[at] = bound;
                        let mut prev = vec![0.25; len];
                        prev[at] = bound;
                        let (outside, turning, _) = pass(&values, &max, &min, &prev);
                        if x != bound {
                            assert!(outside, "{x} against {bound}, channel {at} of {len}");
                        }
                        let opposite = (x > 0.0 && bound < 0.0) || (x < 0.0 && bound > 0.0);
                        if opposite {
                            assert!(turning, "{x} after {bound}, channel {at} of {len}");
                        }
                    }
                }
            }
            // Inside the bounds, rates of one sign: nothing passes.
            let (outside, turning, sums) = pass(
                &vec![0.5; len],
                &vec![1.0; len],
                &vec![0.0; len],
                &vec![2.0; len],
            );
            assert!(!outside && !turning, "{len}");
            // 1 + (0.5 · 0.5)², exactly.
            assert_eq!(sums, vec![1.0625; len]);
        }
    }
}
