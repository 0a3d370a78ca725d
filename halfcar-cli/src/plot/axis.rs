//! One axis of a chart: its range from the data (with a margin), its ticks (1-2-5 steps with one
//! number of decimals, or every decade of a log axis) and the plotters coordinate that maps it.

use std::ops::Range;

use halfcar_core::error::Num;
use plotters::coord::combinators::{IntoLogRange, LogCoord};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;

/// The data range of one axis, widened by a margin so that no curve touches the frame: 5 % of
/// the span on a linear axis, 4 % of the decades on a log one (values <= 0 are left out there).
pub(super) fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (0.1, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        if hi <= lo {
            return (lo / 2.0, hi * 2.0);
        }
        let pad = 10f64.powf(0.04 * (hi / lo).log10());
        return (lo / pad, hi * pad);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1e-12) * 0.1
    };
    (lo - pad, hi + pad)
}

/// One tick: its value, its label (empty for an unlabelled minor tick).
#[derive(Clone, Debug)]
pub(super) struct Tick {
    pub value: f64,
    pub label: String,
}

/// Ticks of a linear axis at a 1-2-5 step giving 4 to 8 of them, every label with the same
/// number of decimals (the step's), in exponent form when the axis lies outside 1e-3..1e6.
fn linear_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    let raw = (hi - lo) / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let big = lo.abs().max(hi.abs());
    let exponent_form = !(Num::PLAIN_MIN..Num::PLAIN_MAX).contains(&big);
    let e = big.log10().floor();
    let decimals = |s: f64| (-(s.log10() + 1e-9).floor()).max(0.0) as usize;
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            let label = if k == 0 {
                "0".to_string()
            } else if exponent_form {
                format!(
                    "{:.*}e{}",
                    decimals(step / 10f64.powf(e)),
                    v / 10f64.powf(e),
                    e
                )
            } else {
                format!("{:.*}", decimals(step), v)
            };
            Tick { value: v, label }
        })
        .collect()
}

/// Ticks of a log axis: every decade labelled (`0.01`, `1`, `100`, `1e-4`: the short form of
/// [`Num`]), minor ticks at 2..9 times each; with fewer than two decades inside, 2 and 5 times
/// each decade are labelled too.
fn log_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    // Parsed rather than `powi`, so that the decades are the exact decimal values.
    let power = |k: i32| format!("1e{k}").parse::<f64>().unwrap_or(f64::NAN);
    let decades = (d0..=d1).filter(|k| (lo..=hi).contains(&power(*k))).count();
    let mut ticks = Vec::new();
    for k in d0..=d1 {
        for m in 1..=9 {
            let v = format!("{m}e{k}").parse::<f64>().unwrap_or(f64::NAN);
            if !(lo..=hi).contains(&v) {
                continue;
            }
            let labelled = m == 1 || (decades < 2 && (m == 2 || m == 5));
            let label = if labelled {
                Num(v).to_string()
            } else {
                String::new()
            };
            ticks.push(Tick { value: v, label });
        }
    }
    ticks
}

/// An axis laid out: range, scale and ticks.
#[derive(Clone, Debug)]
pub(super) struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    pub ticks: Vec<Tick>,
}

impl Axis {
    /// The axis of `values`, ranged with a margin.
    pub fn of(values: impl Iterator<Item = f64>, log: bool) -> Self {
        let (lo, hi) = range(values, log);
        let ticks = if log {
            log_ticks(lo, hi)
        } else {
            linear_ticks(lo, hi)
        };
        Axis { lo, hi, log, ticks }
    }

    /// The label of the tick at `v` (empty if there is none): the formatter plotters calls.
    pub fn label(&self, v: f64) -> String {
        self.ticks
            .iter()
            .find(|t| t.value.total_cmp(&v).is_eq())
            .map_or_else(String::new, |t| t.label.clone())
    }

    /// Where `v` lies along the axis, 0 at `lo` and 1 at `hi`.
    pub fn fraction(&self, v: f64) -> f64 {
        if self.log {
            (v / self.lo).log10() / (self.hi / self.lo).log10()
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// Whether `v` can be drawn on this axis.
    pub fn drawable(&self, v: f64) -> bool {
        v.is_finite() && (!self.log || v > 0.0)
    }

    /// The plotters coordinate of this axis.
    pub fn coord(&self) -> AxisCoord {
        let map = if self.log {
            Map::Log((self.lo..self.hi).log_scale().into())
        } else {
            Map::Linear((self.lo..self.hi).into())
        };
        let pick = |labelled: bool| {
            self.ticks
                .iter()
                .filter(|t| t.label.is_empty() != labelled)
                .map(|t| t.value)
                .collect()
        };
        AxisCoord {
            map,
            range: self.lo..self.hi,
            bold: pick(true),
            light: pick(false),
        }
    }
}

/// plotters' own mapping of a linear or a log axis.
enum Map {
    Linear(RangedCoordf64),
    Log(LogCoord<f64>),
}

/// A plotters coordinate: plotters' linear or log mapping, with our ticks as its key points
/// (labelled ones bold, minor ones light), so that plotters draws the grid and labels we chose.
/// One type for both scales keeps the drawing code free of four generic instantiations.
pub(super) struct AxisCoord {
    map: Map,
    range: Range<f64>,
    bold: Vec<f64>,
    light: Vec<f64>,
}

impl Ranged for AxisCoord {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        match &self.map {
            Map::Linear(m) => m.map(value, limit),
            Map::Log(m) => m.map(value, limit),
        }
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.range.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_share_their_decimals_and_log_ticks_label_every_decade() {
        // 0..0.12 with its margin: a step of 0.05, shown as 0.05 and 0.10, not 0.1.
        let a = Axis::of([0.0, 0.12].into_iter(), false);
        let labels: Vec<&str> = a.ticks.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["0", "0.05", "0.10"]);
        let a = Axis::of([1e-4, 1.0].into_iter(), true);
        let labelled: Vec<&str> = a
            .ticks
            .iter()
            .map(|t| t.label.as_str())
            .filter(|l| !l.is_empty())
            .collect();
        assert_eq!(labelled, ["1e-4", "0.001", "0.01", "0.1", "1"]);
        // plotters is handed the labelled ticks as bold key points, the others as light ones.
        let c = a.coord();
        assert_eq!(c.bold.len(), 5);
        assert_eq!(c.bold.len() + c.light.len(), a.ticks.len());
        assert_eq!(a.label(0.01), "0.01");
    }
}
