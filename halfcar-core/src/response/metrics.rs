use serde::Serialize;

use super::{Observer, Sample, channels};

/// Running statistics of one channel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChannelMetrics {
    /// Channel name.
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// Largest value (signed).
    pub max: f64,
    /// Time of the first largest value, s.
    pub t_max: f64,
    /// Smallest value (signed).
    pub min: f64,
    /// Time of the first smallest value, s.
    pub t_min: f64,
    /// Root mean square over the samples (set when the run finishes).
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
/// ```
/// use halfcar_core::{simulate, Metrics, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let opts = SimOptions { speed: 10.0, t_end: 10.0, ..SimOptions::default() };
/// let mut m = Metrics::default();
/// simulate(&car, &Step::new(0.1, 10.0).unwrap(), &opts, &mut m).unwrap();
/// let b = m.get("bounce").unwrap();
/// assert!(b.max > 0.1 && (b.last - 0.1).abs() < 1e-3);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Metrics {
    /// One entry per channel (time excluded), in [`channels`] order.
    pub channels: Vec<ChannelMetrics>,
    /// Number of samples seen.
    pub samples: usize,
    #[serde(skip)]
    acc: Accumulators,
}

/// The running figures, one array per figure (channel `i` at index `i`), so that the update of
/// a sample is a few straight loops the compiler vectorises: at 10^7 samples a per-channel
/// record with branches cost as much as the integration.
#[derive(Clone, Debug, Default, PartialEq)]
struct Accumulators {
    /// The current sample, time first.
    row: Vec<f64>,
    max: Vec<f64>,
    t_max: Vec<f64>,
    min: Vec<f64>,
    t_min: Vec<f64>,
    sum_sq: Vec<f64>,
}

impl Accumulators {
    fn new(len: usize) -> Self {
        Accumulators {
            row: vec![0.0; len + 1],
            max: vec![f64::NEG_INFINITY; len],
            t_max: vec![0.0; len],
            min: vec![f64::INFINITY; len],
            t_min: vec![0.0; len],
            sum_sq: vec![0.0; len],
        }
    }

    fn update(&mut self) {
        let values = &self.row[1..];
        // New extremes grow rare as a run goes on (a step response settles, a random record's
        // record highs come ever later): one compare-and-accumulate pass finds whether there is
        // any, and only then are times tracked channel by channel.
        let mut newer = false;
        for (((q, &v), &hi), &lo) in self
            .sum_sq
            .iter_mut()
            .zip(values)
            .zip(&self.max)
            .zip(&self.min)
        {
            *q += v * v;
            newer |= (v > hi) | (v < lo);
        }
        if newer {
            self.record_extremes();
        }
    }

    /// Strict comparisons keep the first time of a repeated extreme; NaN never replaces one.
    #[cold]
    fn record_extremes(&mut self) {
        let t = self.row[0];
        for (i, &v) in self.row[1..].iter().enumerate() {
            if v > self.max[i] {
                self.max[i] = v;
                self.t_max[i] = t;
            }
            if v < self.min[i] {
                self.min[i] = v;
                self.t_min[i] = t;
            }
        }
    }
}

impl Metrics {
    /// The metrics of channel `name`.
    pub fn get(&self, name: &str) -> Option<&ChannelMetrics> {
        self.channels.iter().find(|c| c.name == name)
    }
}

impl Observer for Metrics {
    #[inline]
    fn observe(&mut self, s: &Sample<'_>) {
        if self.acc.row.is_empty() {
            let all = channels(s.axles());
            self.acc = Accumulators::new(all.len() - 1);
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
        s.write_row(&mut self.acc.row);
        self.acc.update();
        self.samples += 1;
    }

    fn finish(&mut self) {
        let n = self.samples.max(1) as f64;
        let a = &self.acc;
        for (i, c) in self.channels.iter_mut().enumerate() {
            c.max = a.max[i];
            c.t_max = a.t_max[i];
            c.min = a.min[i];
            c.t_min = a.t_min[i];
            c.rms = (a.sum_sq[i] / n).sqrt();
            c.last = a.row[i + 1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::HalfSineBump;
    use crate::{Response, RuntimeModel, SimOptions, simulate};

    /// The streamed figures against the same figures taken from every recorded sample.
    #[test]
    fn streamed_figures_match_the_recorded_samples() {
        let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
        let road = HalfSineBump::new(0.08, 1.5, 2.0).unwrap();
        let opts = SimOptions {
            speed: 8.0,
            t_end: 4.0,
            ..SimOptions::default()
        };
        let (mut m, mut r) = (Metrics::default(), Response::default());
        simulate(&car, &road, &opts, &mut m).unwrap();
        simulate(&car, &road, &opts, &mut r).unwrap();
        let t = r.column("t").unwrap();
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
            assert_eq!((c.max, c.t_max), (v[hi], t[hi]), "{}", c.name);
            assert_eq!((c.min, c.t_min), (v[lo], t[lo]), "{}", c.name);
            let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            assert!((c.rms - rms).abs() <= 1e-12 * rms.max(1e-300), "{}", c.name);
            assert_eq!(c.last, *v.last().unwrap(), "{}", c.name);
        }
    }
}
