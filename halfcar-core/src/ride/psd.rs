//! Power spectral density estimates by Welch's method: Hann-windowed segments overlapping by
//! half, each with its mean removed, periodograms averaged.

use nalgebra::Complex;

use super::fft::{Direction, fft};

/// A one-sided power spectral density: `psd[k]` (unit² per Hz, or per cycle/m for a profile in
/// space) at `f[k]` (Hz or cycle/m), so that `Σ psd Δf` is the mean square.
///
/// ```
/// use halfcar_core::ride::welch;
/// // A unit-amplitude sine at 5 Hz has mean square 1/2: the estimate integrates to it.
/// let fs = 100.0;
/// let x: Vec<f64> = (0..8192).map(|k| (2.0 * std::f64::consts::PI * 5.0 * k as f64 / fs).sin()).collect();
/// let p = welch(&x, fs, 1024).unwrap();
/// assert!((p.mean_square() - 0.5).abs() < 0.01);
/// assert!((p.f[p.peak()] - 5.0).abs() < 0.1);
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Psd {
    /// Frequencies, from 0 to the Nyquist frequency, evenly spaced by `fs / segment`.
    pub f: Vec<f64>,
    /// Density at each frequency.
    pub psd: Vec<f64>,
    /// Number of segments averaged (the estimate has about `2 · 1.9 · segments` degrees of freedom).
    pub segments: usize,
}

impl Psd {
    /// The integral of the density over all frequencies: the signal's mean square (less its mean).
    pub fn mean_square(&self) -> f64 {
        let df = self.f.get(1).copied().unwrap_or(0.0);
        self.psd.iter().sum::<f64>() * df
    }

    /// The mean density over the bins with `lo <= f < hi`, or `None` if there are none.
    pub fn band_mean(&self, lo: f64, hi: f64) -> Option<f64> {
        let (mut sum, mut n) = (0.0, 0usize);
        for (f, p) in self.f.iter().zip(&self.psd) {
            if *f >= lo && *f < hi {
                sum += p;
                n += 1;
            }
        }
        (n > 0).then(|| sum / n as f64)
    }

    /// Index of the largest density.
    pub fn peak(&self) -> usize {
        (0..self.psd.len())
            .max_by(|&a, &b| self.psd[a].total_cmp(&self.psd[b]))
            .unwrap_or(0)
    }
}

/// Welch's estimate of the PSD of `x` sampled at `fs` (Hz, or samples per m), with segments of
/// `segment` samples (a power of two, 8 or more) overlapping by half. `None` when `x` is shorter
/// than one segment or `segment` is not a power of two >= 8.
pub fn welch(x: &[f64], fs: f64, segment: usize) -> Option<Psd> {
    if segment < 8 || !segment.is_power_of_two() || x.len() < segment || fs.is_nan() || fs <= 0.0 {
        return None;
    }
    let hop = segment / 2;
    let window: Vec<f64> = (0..segment)
        .map(|j| 0.5 - 0.5 * (2.0 * core::f64::consts::PI * j as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let bins = segment / 2 + 1;
    let mut acc = vec![0.0; bins];
    let mut buf = vec![Complex::new(0.0, 0.0); segment];
    let mut segments = 0;
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for ((b, v), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = Complex::new((v - mean) * w, 0.0);
        }
        fft(&mut buf, Direction::Forward);
        for (k, a) in acc.iter_mut().enumerate() {
            *a += buf[k].norm_sqr();
        }
        segments += 1;
        start += hop;
    }
    let scale = 1.0 / (fs * power * segments as f64);
    let psd = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            // One-sided: double every bin but DC and Nyquist.
            let twice = if k == 0 || k == bins - 1 { 1.0 } else { 2.0 };
            a * scale * twice
        })
        .collect();
    Some(Psd {
        f: (0..bins).map(|k| k as f64 * fs / segment as f64).collect(),
        psd,
        segments,
    })
}
