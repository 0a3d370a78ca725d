use super::accumulate::Accumulators;
use super::{Channel, Observer, Sample};

/// Running statistics of one channel.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChannelMetrics {
    /// The channel (written as its name, under `name`).
    #[cfg_attr(feature = "serde", serde(rename = "name"))]
    pub channel: Channel,
    /// Unit.
    pub unit: &'static str,
    /// Largest value (signed); refined between samples for the channels whose rate the state
    /// gives (see [`Metrics`]).
    pub max: f64,
    /// Time of the first largest value, s (between samples where refined).
    pub t_max: f64,
    /// Smallest value (signed), refined as `max`.
    pub min: f64,
    /// Time of the first smallest value, s.
    pub t_min: f64,
    /// Root mean square over the samples (set when the run finishes), from scaled sums: it
    /// neither overflows nor underflows where the values themselves do not.
    pub rms: f64,
    /// Value at the last sample.
    pub last: f64,
}

impl ChannelMetrics {
    /// max |value|.
    pub fn max_abs(&self) -> f64 {
        self.max.abs().max(self.min.abs())
    }
    /// Time of the max |value|, s.
    pub fn t_max_abs(&self) -> f64 {
        if self.max.abs() >= self.min.abs() {
            self.t_max
        } else {
            self.t_min
        }
    }
}

/// Peaks, their times, RMS and final values of every channel but time, kept as the samples
/// stream by (so a run of 10^7 steps needs no memory for its history). [`Metrics::channels`]
/// holds the figures once the run has finished ([`Observer::finish`], which
/// [`simulate`](crate::simulate) calls).
///
/// Peaks are the response's, not only the samples': for bounce, pitch, the wheels and the
/// suspension deflections (whose rates the state holds), wherever a rate changes sign between
/// two samples the turning point of the cubic Hermite through both (values and rates) is taken
/// as an extreme where it beats them. Between samples `h = dt` apart a sampled peak lies at
/// most `max|y''| h² / 8` below the true one (the samples are within `h/2` of it, where the rate
/// is 0); the Hermite peak is within `max|y⁗| h⁴ / 384` of it. Peaks also take the states the
/// integrators compute between output times ([`Observer::observe_between`]): where a wheel
/// meets a breakpoint of the road (the top of a step, the corners of a sampled profile) and
/// through a short curved feature, stepped at least [`SUBSTEPS`](crate::integrate::SUBSTEPS)
/// times. So the tyre forces, road heights and accelerations, which depend on the road between
/// samples, see a bump shorter than one output step; their peaks are sampled at those states
/// (within `max|y''| h² / 8`, `h` the step there). RMS values and final values are the output
/// grid's.
///
/// ```
/// use halfcar_core::{simulate, Channel, Metrics, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let opts = SimOptions { speed: 10.0, t_end: 10.0, ..SimOptions::default() };
/// let mut m = Metrics::default();
/// simulate(&car, &Step::builder().height(0.1).at_distance(10.0).unwrap(), &opts, &mut m).unwrap();
/// let b = m.channel(Channel::Bounce).unwrap();
/// assert!(b.max > 0.1 && (b.last - 0.1).abs() < 1e-3);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Metrics {
    /// One entry per channel (time excluded), in [`Channel::all`] order.
    pub channels: Vec<ChannelMetrics>,
    /// Number of samples seen.
    pub samples: usize,
    #[cfg_attr(feature = "serde", serde(skip))]
    acc: Accumulators,
}

impl Metrics {
    /// The figures of `channel`; `None` for [`Channel::Time`] (which has none), for an axle the
    /// run does not have, and before the first sample.
    ///
    /// ```
    /// use halfcar_core::{simulate, Channel, Metrics, Paper4x4, SimOptions, road::Step};
    /// let mut m = Metrics::default();
    /// let opts = SimOptions { speed: 10.0, t_end: 3.0, ..SimOptions::default() };
    /// simulate(&Paper4x4::paper(), &Step::builder().height(0.1).at_distance(10.0).unwrap(), &opts, &mut m).unwrap();
    /// assert!(m.channel(Channel::TyreForce(1)).unwrap().max > 0.0); // the rear tyre, loaded
    /// assert!(m.channel(Channel::TyreForce(2)).is_none()); // a 4x4 has two axles
    /// assert!(m.channel(Channel::Time).is_none());
    /// ```
    pub fn channel(&self, channel: Channel) -> Option<&ChannelMetrics> {
        // Every channel but time, for some number of axles.
        let per_axle = Channel::count(1) - Channel::count(0);
        let axles = (self.channels.len() + 1).checked_sub(Channel::count(0))? / per_axle;
        let j = channel.index(axles)?.checked_sub(1)?;
        self.channels.get(j)
    }

    /// Checks that every figure is finite: an output channel can overflow where the state does
    /// not (a tyre force `Kw (z_r - Zw)` on a road of 1e300 m), and an `inf` is no answer.
    ///
    /// ```
    /// use halfcar_core::{Metrics, SimError};
    /// assert!(Metrics::default().check_finite().is_ok());
    /// ```
    pub fn check_finite(&self) -> Result<(), crate::SimError> {
        for c in &self.channels {
            for (figure, value) in [
                ("max", c.max),
                ("min", c.min),
                ("rms", c.rms),
                ("final value", c.last),
            ] {
                if !value.is_finite() {
                    return Err(crate::SimError::NonFiniteOutput {
                        channel: c.channel.name(),
                        figure,
                        value,
                    });
                }
            }
        }
        Ok(())
    }
}

impl Metrics {
    /// Takes sample `s` into the accumulators; `on_grid` samples count for the RMS too. Full
    /// blocks of samples are taken at once where they pass their test if `BLOCKS`, else row by
    /// row: the reference the tests compare the blocks to.
    #[inline]
    fn take<const BLOCKS: bool>(&mut self, s: &Sample<'_>, on_grid: bool) {
        // The common layouts with their sizes as constants: a long run spends as long here as
        // in its integration, and loops of known length are unrolled (no remainder, no calls).
        match s.axles() {
            2 => self.take_sized::<BLOCKS>(s, 2, on_grid),
            3 => self.take_sized::<BLOCKS>(s, 3, on_grid),
            4 => self.take_sized::<BLOCKS>(s, 4, on_grid),
            n => self.take_sized::<BLOCKS>(s, n, on_grid),
        }
    }

    /// [`Metrics::take`] of an `n`-axle sample.
    #[inline(always)]
    fn take_sized<const BLOCKS: bool>(&mut self, s: &Sample<'_>, n: usize, on_grid: bool) {
        if self.acc.figures.max.is_empty() {
            self.acc.start(n);
            self.channels = Channel::all(n)
                .skip(1)
                .map(|channel| ChannelMetrics {
                    channel,
                    unit: channel.unit(),
                    max: f64::NEG_INFINITY,
                    t_max: 0.0,
                    min: f64::INFINITY,
                    t_min: 0.0,
                    rms: 0.0,
                    last: 0.0,
                })
                .collect();
        }
        self.acc.take::<BLOCKS>(s, n, on_grid);
    }
}

impl Observer for Metrics {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        self.take::<true>(s, true);
        self.samples += 1;
    }

    /// Peaks between output times (breakpoints, short curved features); the RMS, `samples`
    /// and the final value stay the output grid's.
    fn observe_between(&mut self, s: &Sample<'_>) {
        self.take::<true>(s, false);
    }

    fn finish(&mut self) {
        let n = self.samples.max(1) as f64;
        self.acc.flush();
        let (f, last) = (&self.acc.figures, self.acc.last());
        for (i, c) in self.channels.iter_mut().enumerate() {
            c.max = f.max[i];
            c.t_max = f.t_max[i];
            c.min = f.min[i];
            c.t_min = f.t_min[i];
            c.rms = (f.sum_sq[i] / n).sqrt() / f.inv_scale[i];
            c.last = last[i + 1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::HalfSineBump;
    use crate::{Response, RuntimeModel, SimOptions, simulate};

    fn refined(c: Channel) -> bool {
        matches!(
            c,
            Channel::Bounce | Channel::Pitch | Channel::Wheel(_) | Channel::Deflection(_)
        )
    }

    /// max |y''| over the samples, from second differences (times 2 for the stretch between).
    fn second_difference_bound(v: &[f64], h: f64) -> f64 {
        2.0 * v
            .windows(3)
            .map(|w| ((w[0] - 2.0 * w[1] + w[2]) / (h * h)).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn rms_neither_underflows_nor_overflows() {
        for scale in [1e-194, 1.0, 1e300] {
            let mut m = Metrics::default();
            let rate = [0.0; 6];
            for k in 0..1000 {
                // A one-axle sample whose bounce alternates between ±scale.
                let zb = scale * if k % 2 == 0 { 1.0 } else { -1.0 };
                let state = [zb, 0.0, 0.0, 0.0, 0.0, 0.0];
                m.observe(&Sample {
                    t: k as f64,
                    state: &state,
                    rate: &rate,
                    road: &[0.0],
                    envelope: &[0.0],
                    positions: &[1.0],
                    tyre_stiffness: &[1e5],
                    tyre_floor: &[f64::NEG_INFINITY],
                });
            }
            m.finish();
            let rms = m.channel(Channel::Bounce).unwrap().rms;
            assert!((rms / scale - 1.0).abs() < 1e-12, "{scale}: {rms:e}");
        }
    }

    /// [`Metrics`] that take every block row by row, not at once where it passes.
    #[derive(Default)]
    struct ByRows(Metrics);

    impl Observer for ByRows {
        fn observe(&mut self, s: &Sample<'_>) {
            self.0.take::<false>(s, true);
            self.0.samples += 1;
        }

        fn observe_between(&mut self, s: &Sample<'_>) {
            self.0.take::<false>(s, false);
        }

        fn finish(&mut self) {
            self.0.finish();
        }
    }

    /// Blocks that pass give what taking every sample row by row gives, to the bit: over
    /// steps (new extremes, then a long settled tail), a random road (record highs now and
    /// then, turning rates throughout), a short bump between output times (samples off the
    /// grid), and runs whose sample count is no multiple of a block.
    #[test]
    fn blocks_give_the_figures_of_rows_to_the_bit() {
        use crate::road::{CosineBump, Iso8608Road, ProfileOptions, RoadClass, RoadPsd, Step};
        let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
        let step = Step::builder().height(0.1).at_distance(5.0).unwrap();
        let tiny = Step::builder().height(1e-190).at_distance(5.0).unwrap();
        let bump = CosineBump::builder()
            .height(0.1)
            .length(0.005)
            .at_distance(10.002)
            .unwrap();
        let layout = ProfileOptions {
            length: 100.0,
            lead_in: 1.0,
            ..ProfileOptions::default()
        };
        let random = Iso8608Road::generate(RoadPsd::class(RoadClass::C), layout).unwrap();
        let roads: [&dyn crate::road::Road; 4] = [&step, &tiny, &bump, &random];
        for (k, road) in roads.into_iter().enumerate() {
            for t_end in [0.0105, 3.0] {
                let opts = SimOptions {
                    speed: 10.0,
                    t_end,
                    ..SimOptions::default()
                };
                let mut fast = Metrics::default();
                let mut by_rows = ByRows::default();
                simulate(&car, road, &opts, &mut fast).unwrap();
                simulate(&car, road, &opts, &mut by_rows).unwrap();
                let rows = by_rows.0;
                let bits = |m: &Metrics| -> Vec<[u64; 6]> {
                    m.channels
                        .iter()
                        .map(|c| [c.max, c.t_max, c.min, c.t_min, c.rms, c.last].map(f64::to_bits))
                        .collect()
                };
                assert_eq!(bits(&fast), bits(&rows), "road {k}, t_end {t_end}");
                assert_eq!(fast.samples, rows.samples);
            }
        }
    }

    /// The streamed figures against the same figures taken from every recorded sample.
    #[test]
    fn streamed_figures_match_the_recorded_samples() {
        // Even and odd numbers of axles (the pass goes in pairs), and one the pass does not
        // know as a constant.
        for axles in [
            &[2.38, 0.79, -0.79, -2.38][..],
            &[1.5, 0.0, -1.5],
            &[3.0, 1.5, 0.0, -1.5, -3.0],
        ] {
            figures_match_the_recorded_samples(axles);
        }
    }

    fn figures_match_the_recorded_samples(axles: &[f64]) {
        let car = RuntimeModel::paper(axles).unwrap();
        let road = HalfSineBump::builder()
            .height(0.08)
            .length(1.5)
            .at_distance(2.0)
            .unwrap();
        let opts = SimOptions {
            speed: 8.0,
            t_end: 4.0,
            ..SimOptions::default()
        };
        let (mut m, mut r) = (Metrics::default(), Response::default());
        simulate(&car, &road, &opts, &mut m).unwrap();
        simulate(&car, &road, &opts, &mut r).unwrap();
        let t = r.channel(Channel::Time).unwrap();
        assert_eq!(m.samples, t.len());
        for c in &m.channels {
            let v = r.channel(c.channel).unwrap();
            let first = |better: fn(f64, f64) -> bool| {
                let mut k = 0;
                for (i, &x) in v.iter().enumerate() {
                    if better(x, v[k]) {
                        k = i;
                    }
                }
                k
            };
            let (hi, lo) = (first(|a, b| a > b), first(|a, b| a < b));
            if refined(c.channel) {
                // Refined: at or beyond the sampled extreme, by at most max|y''| dt² / 8,
                // and within a step of its sample.
                let curv = second_difference_bound(v, opts.dt);
                let slack = curv * opts.dt * opts.dt / 8.0 + 1e-15;
                assert!(
                    c.max >= v[hi] && c.max - v[hi] <= slack,
                    "{}: {} vs {}",
                    c.channel,
                    c.max,
                    v[hi]
                );
                assert!(
                    c.min <= v[lo] && v[lo] - c.min <= slack,
                    "{}: {} vs {}",
                    c.channel,
                    c.min,
                    v[lo]
                );
                assert!(
                    (c.t_max - t[hi]).abs() <= opts.dt && (c.t_min - t[lo]).abs() <= opts.dt,
                    "{}",
                    c.channel
                );
            } else {
                // The states between samples (here the bump's ends, where the tyre force turns)
                // may beat the samples: by no more than the channel moves in one step, as it
                // is continuous on this road, and within a step of the sampled extreme.
                let step = v
                    .windows(2)
                    .map(|w| (w[1] - w[0]).abs())
                    .fold(0.0, f64::max);
                assert!(c.max >= v[hi] && c.max - v[hi] <= step, "{}", c.channel);
                assert!(c.min <= v[lo] && v[lo] - c.min <= step, "{}", c.channel);
                assert!(
                    (c.t_max - t[hi]).abs() <= opts.dt && (c.t_min - t[lo]).abs() <= opts.dt,
                    "{}",
                    c.channel
                );
            }
            let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            assert!(
                (c.rms - rms).abs() <= 1e-12 * rms.max(1e-300),
                "{}",
                c.channel
            );
            assert_eq!(c.last, *v.last().unwrap(), "{}", c.channel);
        }
    }
}
