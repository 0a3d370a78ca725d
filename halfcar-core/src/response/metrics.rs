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
    #[serde(skip)]
    sum_sq: f64,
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
/// stream by (so a run of 10^7 steps needs no memory for its history).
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
    row: Vec<f64>,
}

impl Metrics {
    /// The metrics of channel `name`.
    pub fn get(&self, name: &str) -> Option<&ChannelMetrics> {
        self.channels.iter().find(|c| c.name == name)
    }
}

impl Observer for Metrics {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.channels.is_empty() {
            let all = channels(s.axles());
            self.row = vec![0.0; all.len()];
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
                    sum_sq: 0.0,
                })
                .collect();
        }
        s.write_row(&mut self.row);
        self.samples += 1;
        for (c, &v) in self.channels.iter_mut().zip(&self.row[1..]) {
            if v > c.max {
                c.max = v;
                c.t_max = s.t;
            }
            if v < c.min {
                c.min = v;
                c.t_min = s.t;
            }
            c.sum_sq += v * v;
            c.last = v;
        }
    }

    fn finish(&mut self) {
        let n = self.samples.max(1) as f64;
        for c in &mut self.channels {
            c.rms = (c.sum_sq / n).sqrt();
        }
    }
}
