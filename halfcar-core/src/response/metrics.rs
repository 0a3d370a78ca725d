use super::hermite::{hermite_turning_point, opposite};
use super::scan::Scan;
use super::{Channel, Observer, Sample, channels};

/// Running statistics of one channel.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChannelMetrics {
    /// Channel name.
    pub name: String,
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
    /// One entry per channel (time excluded), in [`channels`] order.
    pub channels: Vec<ChannelMetrics>,
    /// Number of samples seen.
    pub samples: usize,
    #[cfg_attr(feature = "serde", serde(skip))]
    acc: Accumulators,
}

/// The running figures, one array per figure (channel `i` at index `i`), so that the update of
/// a sample is a few straight loops the compiler vectorises: at 10^7 samples a per-channel
/// record with branches cost as much as the integration.
#[derive(Clone, Debug, Default, PartialEq)]
struct Accumulators {
    /// The current sample, time first.
    row: Vec<f64>,
    /// The previous sample, time first (NaN time before the first).
    prev: Vec<f64>,
    /// Time derivative of the refined channels (bounce, pitch, wheels, deflections: those whose
    /// rate the state gives) at the current sample, and at the previous one.
    slope: Vec<f64>,
    prev_slope: Vec<f64>,
    max: Vec<f64>,
    t_max: Vec<f64>,
    min: Vec<f64>,
    t_min: Vec<f64>,
    /// Sum of `(v · inv_scale)²`: with the scale a power of two near the largest |v| so far,
    /// the squares neither overflow (a road of 1e300 m) nor underflow (values of 1e-194).
    sum_sq: Vec<f64>,
    /// `sum_sq` with the current sample's squares, as [`Scan`] writes it.
    next_sum_sq: Vec<f64>,
    inv_scale: Vec<f64>,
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
    fn new(len: usize, refined: usize) -> Self {
        Accumulators {
            row: vec![0.0; len + 1],
            prev: vec![f64::NAN; len + 1],
            slope: vec![0.0; refined],
            prev_slope: vec![0.0; refined],
            max: vec![f64::NEG_INFINITY; len],
            t_max: vec![0.0; len],
            min: vec![f64::INFINITY; len],
            t_min: vec![0.0; len],
            sum_sq: vec![0.0; len],
            next_sum_sq: vec![0.0; len],
            inv_scale: vec![1.0; len],
        }
    }

    /// Takes sample `s` of `n` axles; `on_grid` samples count for the RMS, the others for peaks
    /// only. Inlined where the caller knows `n` as a constant, so that the pass is unrolled.
    #[inline(always)]
    fn take(&mut self, s: &Sample<'_>, n: usize, on_grid: bool) {
        let len = 4 + 4 * n;
        self.row[0] = s.t;
        let found = Scan {
            values: &mut self.row[1..1 + len],
            max: &self.max[..len],
            min: &self.min[..len],
            inv_scale: &self.inv_scale[..len],
            sum_sq: &self.sum_sq[..len],
            next_sum_sq: &mut self.next_sum_sq[..len],
            slope: &mut self.slope[..2 + 2 * n],
            prev_slope: &self.prev_slope[..2 + 2 * n],
        }
        .run(s, n, on_grid);
        // New extremes grow rare as a run goes on (a step response settles, a random record's
        // record highs come ever later): only then are times (and the scales of the sums)
        // updated channel by channel, and the squares added again at the scales they set.
        if found.outside {
            self.record_extremes();
            if on_grid {
                self.add_squares();
            }
        } else if on_grid {
            core::mem::swap(&mut self.sum_sq, &mut self.next_sum_sq);
        }
        // A rate that changes sign between two samples brackets a turning point of its channel
        // that the samples may cut short: found by the cubic Hermite through both samples.
        if found.turning && !self.prev[0].is_nan() {
            self.refine();
        }
        // Swapped, not copied: the next sample writes every entry of `row` and `slope`
        // (small copies of run-time length are a call to memmove each, per sample).
        core::mem::swap(&mut self.prev, &mut self.row);
        core::mem::swap(&mut self.prev_slope, &mut self.slope);
    }

    /// `sum_sq += (v · inv_scale)²` over the current row.
    #[cold]
    fn add_squares(&mut self) {
        let sums = self.sum_sq.iter_mut();
        for ((q, &v), &inv) in sums.zip(&self.row[1..]).zip(&self.inv_scale) {
            let w = v * inv;
            *q += w * w;
        }
    }

    /// Strict comparisons keep the first time of a repeated extreme; NaN never replaces one.
    #[cold]
    fn record_extremes(&mut self) {
        let t = self.row[0];
        for i in 0..self.max.len() {
            let v = self.row[i + 1];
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

    /// The turning points of the cubic Hermite through the previous and current samples of
    /// every refined channel whose rate changed sign, taken as extremes where they beat them.
    #[cold]
    fn refine(&mut self) {
        let (t0, t1) = (self.prev[0], self.row[0]);
        let h = t1 - t0;
        for i in 0..self.slope.len() {
            let (d0, d1) = (self.prev_slope[i], self.slope[i]);
            if !opposite(d0, d1) {
                continue;
            }
            let (y0, y1) = (self.prev[i + 1], self.row[i + 1]);
            let Some((s, y)) = hermite_turning_point(y0, y1, h * d0, h * d1) else {
                continue;
            };
            let t = t0 + s * h;
            if y > self.max[i] {
                self.max[i] = y;
                self.t_max[i] = t;
            }
            if y < self.min[i] {
                self.min[i] = y;
                self.t_min[i] = t;
            }
            self.rescale(i, y.abs());
        }
    }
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

    /// [`Metrics::channel`] by name (`bounce`, `ftyre2`: the CSV header's), for names a user
    /// typed; `None` for a name that is no channel of this run (or `t`).
    pub fn get(&self, name: &str) -> Option<&ChannelMetrics> {
        self.channel(name.parse().ok()?)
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
                        channel: c.name.clone(),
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
    /// Takes sample `s` into the accumulators; `on_grid` samples count for the RMS too.
    #[inline]
    fn take(&mut self, s: &Sample<'_>, on_grid: bool) {
        // The common layouts with their sizes as constants: a long run spends as long here as
        // in its integration, and loops of known length are unrolled (no remainder, no calls).
        match s.axles() {
            2 => self.take_sized(s, 2, on_grid),
            3 => self.take_sized(s, 3, on_grid),
            4 => self.take_sized(s, 4, on_grid),
            n => self.take_sized(s, n, on_grid),
        }
    }

    /// [`Metrics::take`] of an `n`-axle sample.
    #[inline(always)]
    fn take_sized(&mut self, s: &Sample<'_>, n: usize, on_grid: bool) {
        if self.acc.max.is_empty() {
            let all = channels(n);
            self.acc = Accumulators::new(all.len() - 1, 2 + 2 * n);
            self.channels = all[1..]
                .iter()
                .map(|c| ChannelMetrics {
                    name: c.name.clone(),
                    unit: c.unit,
                    max: f64::NEG_INFINITY,
                    t_max: 0.0,
                    min: f64::INFINITY,
                    t_min: 0.0,
                    rms: 0.0,
                    last: 0.0,
                })
                .collect();
        }
        self.acc.take(s, n, on_grid);
    }
}

impl Observer for Metrics {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        self.take(s, true);
        self.samples += 1;
    }

    /// Peaks between output times (breakpoints, short curved features); the RMS, `samples`
    /// and the final value stay the output grid's.
    fn observe_between(&mut self, s: &Sample<'_>) {
        self.take(s, false);
    }

    fn finish(&mut self) {
        let n = self.samples.max(1) as f64;
        let a = &self.acc;
        for (i, c) in self.channels.iter_mut().enumerate() {
            c.max = a.max[i];
            c.t_max = a.t_max[i];
            c.min = a.min[i];
            c.t_min = a.t_min[i];
            c.rms = (a.sum_sq[i] / n).sqrt() / a.inv_scale[i];
            // The last row taken is `prev` once `take` has swapped.
            c.last = a.prev[i + 1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::HalfSineBump;
    use crate::{Response, RuntimeModel, SimOptions, simulate};

    fn refined(name: &str) -> bool {
        ["bounce", "pitch", "zw", "defl"]
            .iter()
            .any(|p| name.starts_with(p) && !name.ends_with("accel"))
    }

    /// max |y''| over the samples, from second differences (times 2 for the stretch between).
    fn second_difference_bound(v: &[f64], h: f64) -> f64 {
        2.0 * v
            .windows(3)
            .map(|w| ((w[0] - 2.0 * w[1] + w[2]) / (h * h)).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn hermite_turning_point_is_exact_on_cubics() {
        // y = s - s³/3 ... on a parabola 1 - (s - 0.3)²: y0 = 0.91, y1 = 0.51, m0 = 0.6, m1 = -1.4.
        let (s, y) = hermite_turning_point(0.91, 0.51, 0.6, -1.4).unwrap();
        assert!(
            (s - 0.3).abs() < 1e-14 && (y - 1.0).abs() < 1e-14,
            "{s} {y}"
        );
        // A cubic: y = s³ - 1.5 s², minimum at s = 1... shifted: y = (s-0.6)^3 - 0.75 (s-0.6)
        let f = |s: f64| (s - 0.6f64).powi(3) - 0.75 * (s - 0.6);
        let d = |s: f64| 3.0 * (s - 0.6f64).powi(2) - 0.75;
        let (s, y) = hermite_turning_point(f(0.0), f(1.0), d(0.0), d(1.0)).unwrap();
        assert!(
            (s - 0.1).abs() < 1e-12 && (y - f(0.1)).abs() < 1e-14,
            "{s} {y}"
        );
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
                    positions: &[1.0],
                    tyre_stiffness: &[1e5],
                });
            }
            m.finish();
            let rms = m.channel(Channel::Bounce).unwrap().rms;
            assert!((rms / scale - 1.0).abs() < 1e-12, "{scale}: {rms:e}");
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
            let v = r.column(&c.name).unwrap();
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
            if refined(&c.name) {
                // Refined: at or beyond the sampled extreme, by at most max|y''| dt² / 8,
                // and within a step of its sample.
                let curv = second_difference_bound(v, opts.dt);
                let slack = curv * opts.dt * opts.dt / 8.0 + 1e-15;
                assert!(
                    c.max >= v[hi] && c.max - v[hi] <= slack,
                    "{}: {} vs {}",
                    c.name,
                    c.max,
                    v[hi]
                );
                assert!(
                    c.min <= v[lo] && v[lo] - c.min <= slack,
                    "{}: {} vs {}",
                    c.name,
                    c.min,
                    v[lo]
                );
                assert!(
                    (c.t_max - t[hi]).abs() <= opts.dt && (c.t_min - t[lo]).abs() <= opts.dt,
                    "{}",
                    c.name
                );
            } else {
                // The states between samples (here the bump's ends, where the tyre force turns)
                // may beat the samples: by no more than the channel moves in one step, as it
                // is continuous on this road, and within a step of the sampled extreme.
                let step = v
                    .windows(2)
                    .map(|w| (w[1] - w[0]).abs())
                    .fold(0.0, f64::max);
                assert!(c.max >= v[hi] && c.max - v[hi] <= step, "{}", c.name);
                assert!(c.min <= v[lo] && v[lo] - c.min <= step, "{}", c.name);
                assert!(
                    (c.t_max - t[hi]).abs() <= opts.dt && (c.t_min - t[lo]).abs() <= opts.dt,
                    "{}",
                    c.name
                );
            }
            let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            assert!((c.rms - rms).abs() <= 1e-12 * rms.max(1e-300), "{}", c.name);
            assert_eq!(c.last, *v.last().unwrap(), "{}", c.name);
        }
    }
}
