//! The channels of a sample, computed from its state in one pass and written into a row of
//! [`Metrics`](super::Metrics)' block ([`super::block`]): the values in channel order, then the
//! rates of the refined channels. Each formula exists once, as a [`Group`], for pairs of
//! channels and for one alike; [`Sample`]'s accessors and rows use the same.

use super::Sample;
use super::wide::{LaneOp, Pair, Signs, Wide, by_lanes};

/// Channels in a row, from the first value: bounce, pitch and the wheels, the deflections, the
/// tyre forces, the road, the two accelerations (the channel order); then the rates of the
/// first `2 + 2n` of them, the refined channels (bounce, pitch, the wheels, the deflections).
pub(super) fn widths(n: usize) -> (usize, usize) {
    (crate::Channel::count(n) - 1, 2 + 2 * n)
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

/// Tyre forces `max(Kw (z_e - Zw), floor)`, as [`Sample::tyre_force`].
pub(super) struct TyreForces<'a> {
    stiffness: &'a [f64],
    road: &'a [f64],
    floor: &'a [f64],
    state: &'a [f64],
}

impl<'a> TyreForces<'a> {
    /// The tyre forces of sample `s`.
    #[inline(always)]
    pub fn of(s: &Sample<'a>) -> Self {
        TyreForces {
            stiffness: s.tyre_stiffness,
            road: s.envelope,
            floor: s.tyre_floor,
            state: s.state,
        }
    }
}

impl Group for TyreForces<'_> {
    #[inline(always)]
    fn at<W: Wide>(&self, j: usize) -> W {
        (W::load(self.stiffness, j) * (W::load(self.road, j) - W::load(self.state, 2 + j)))
            .at_least(W::load(self.floor, j))
    }
}

/// A group's entries, stored from index `at` of `row`.
struct Store<'s, G> {
    row: &'s mut [f64],
    at: usize,
    group: &'s G,
}

impl<G: Group> LaneOp for Store<'_, G> {
    #[inline(always)]
    fn apply<T: Wide>(&mut self, j: usize) -> T {
        self.group.at::<T>(j).store(self.row, self.at + j);
        T::zero()
    }
}

/// Writes the channels of sample `s` of `n` axles into `row` (`widths(n)` long together, time
/// excluded). Inlined where the caller knows `n` as a constant, so that no index is checked.
#[inline(always)]
pub(super) fn write(row: &mut [f64], s: &Sample<'_>, n: usize) {
    let (len, refined) = widths(n);
    let row = &mut row[..len + refined];
    // Sliced to their lengths once, so that with `n` a constant no index is checked.
    let s = &Sample {
        t: s.t,
        state: &s.state[..4 + 2 * n],
        rate: &s.rate[..4 + 2 * n],
        road: &s.road[..n],
        envelope: &s.envelope[..n],
        positions: &s.positions[..n],
        tyre_stiffness: &s.tyre_stiffness[..n],
        tyre_floor: &s.tyre_floor[..n],
    };
    let (x, rate, road) = (s.state, s.rate, s.road);
    let (deflections, tyres) = (Deflections::of(s), TyreForces::of(s));
    store(row, 0, 2 + n, &Entries(x, 0));
    store(row, 2 + n, n, &deflections);
    store(row, 2 + 2 * n, n, &tyres);
    store(row, 2 + 3 * n, n, &Entries(road, 0));
    store(row, 2 + 4 * n, 2, &Entries(rate, n + 2));
    // The rates: of bounce, pitch and the wheels (the state's derivative holds them), and of
    // the deflections.
    store(row, len, 2 + n, &Entries(rate, 0));
    store(row, len + 2 + n, n, &Deflections::rates_of(s));
}

/// The `len` entries of `group` into `row` from `at`.
#[inline(always)]
fn store(row: &mut [f64], at: usize, len: usize, group: &impl Group) {
    // Nothing is tested: the signs are never read.
    by_lanes(
        len,
        &mut Signs::<Pair>::new(),
        &mut Store { row, at, group },
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Channel;

    /// The row holds what `Sample::write_row` writes (time aside), then the rates: of bounce,
    /// pitch and the wheels from the state's derivative, of the deflections from the rates.
    #[test]
    fn a_row_holds_the_channels_then_their_rates() {
        for n in 1..6 {
            let k = 4 + 2 * n;
            let state: Vec<f64> = (0..k).map(|i| 0.5 + i as f64).collect();
            let rate: Vec<f64> = (0..k).map(|i| -0.25 * i as f64).collect();
            let road: Vec<f64> = (0..n).map(|i| 0.125 * i as f64).collect();
            let positions: Vec<f64> = (0..n).map(|i| 2.0 - i as f64).collect();
            let stiffness = vec![1000.0; n];
            let s = Sample {
                t: 3.0,
                state: &state,
                rate: &rate,
                road: &road,
                envelope: &road,
                positions: &positions,
                tyre_stiffness: &stiffness,
                tyre_floor: &vec![-1e300; n],
            };
            let (len, refined) = widths(n);
            let mut row = vec![f64::NAN; len + refined];
            write(&mut row, &s, n);
            let mut all = vec![0.0; Channel::count(n)];
            s.write_row(&mut all);
            assert_eq!(&row[..len], &all[1..], "{n} axles");
            let rates = &row[len..];
            assert_eq!(&rates[..2 + n], &rate[..2 + n]);
            for i in 0..n {
                let d = rate[0] + positions[i] * rate[1] - rate[2 + i];
                assert_eq!(rates[2 + n + i], d, "{n} axles, axle {i}");
            }
        }
    }
}
