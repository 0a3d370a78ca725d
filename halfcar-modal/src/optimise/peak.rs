//! Sampled responses with their damping sensitivities, their peaks, and the active set: the
//! samples near the peaks that the QP linearises.

use halfcar_core::integrate::simulate_explicit;
use halfcar_core::response::turning_point;
use halfcar_core::sensitivity::Sensitivity;
use halfcar_core::{Channel, Model, Observer, Sample};

use super::OptimiseError;
use super::problem::{Figure, Limit, Problem};

/// The channel a peak objective's output samples: the hull's bounce, pitch or vertical
/// acceleration; `None` for an RMS output (the frequency domain's, never sampled).
fn sampled(output: Figure) -> Option<Channel> {
    match output {
        Figure::Bounce => Some(Channel::Bounce),
        Figure::Pitch => Some(Channel::Pitch),
        Figure::Accel => Some(Channel::BounceAccel),
        _ => None,
    }
}

/// The value of `channel` in sample `s`, for the channels a [`Layout`] records: the hull's
/// bounce, pitch and acceleration and each axle's deflection and tyre force.
#[inline]
fn value_of(channel: Channel, s: &Sample<'_>) -> f64 {
    match channel {
        Channel::Bounce => s.bounce(),
        Channel::Pitch => s.pitch(),
        Channel::BounceAccel => s.bounce_accel(),
        Channel::Deflection(i) => s.deflection(i),
        Channel::TyreForce(i) => s.tyre_force(i),
        c => unreachable!("{c} is no peak the optimiser records"),
    }
}

/// Its rate, where the state gives it (what the peaks between samples are refined with, as
/// [`halfcar_core::Metrics`] refines them); `None` for the acceleration and tyre forces.
#[inline]
fn rate_of(channel: Channel, s: &Sample<'_>) -> Option<f64> {
    match channel {
        Channel::Bounce => Some(s.rate[0]),
        Channel::Pitch => Some(s.rate[1]),
        Channel::Deflection(i) => Some(s.rate[0] + s.positions[i] * s.rate[1] - s.rate[2 + i]),
        _ => None,
    }
}

/// The quantities recorded at every evaluation, and what each one is for.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    pub quantities: Vec<Channel>,
    /// Per objective term: its quantity's index and weight.
    pub terms: Vec<(usize, f64)>,
    /// Per constraint: the indices of its quantities (one per axle, or the hull's one).
    pub limits: Vec<Vec<usize>>,
}

impl Layout {
    pub fn new(problem: &Problem, axles: usize) -> Self {
        let mut quantities = Vec::new();
        let mut terms = Vec::new();
        // An RMS objective's terms are evaluated in the frequency domain (`rms`), not sampled.
        for t in &problem.settings.objective.terms {
            if let Some(channel) = sampled(t.output) {
                terms.push((quantities.len(), t.weight));
                quantities.push(channel);
            }
        }
        let mut limits = Vec::new();
        for (limit, _) in &problem.limits {
            let first = quantities.len();
            match limit {
                Limit::Travel => quantities.extend((0..axles).map(Channel::Deflection)),
                Limit::TyreForce => quantities.extend((0..axles).map(Channel::TyreForce)),
                Limit::Accel => quantities.push(Channel::BounceAccel),
                // Evaluated in the frequency domain (`rms`), not sampled.
                Limit::TravelRms | Limit::TyreLoadRms | Limit::TyreLoadRatio | Limit::Bound(_) => {}
            }
            limits.push((first..quantities.len()).collect());
        }
        Layout {
            quantities,
            terms,
            limits,
        }
    }
}

/// One quantity over time at one speed, with its sensitivities (per N·s/m) to every parameter.
#[derive(Clone, Debug, Default)]
pub(crate) struct Series {
    pub values: Vec<f64>,
    /// `m` values per sample.
    pub grads: Vec<f64>,
    /// The rate at each sample, where the state gives it (else empty).
    pub rates: Vec<f64>,
    /// Output step, s.
    pub dt: f64,
}

impl Series {
    /// max |value| and its first sample; refined between samples where the rates are known
    /// (the largest |turning point| of the cubic Hermite between two samples whose rates change
    /// sign, as [`halfcar_core::Metrics`] takes it), the sample then being the nearer one.
    pub fn peak(&self) -> (f64, usize) {
        let (mut m, mut k) = self
            .values
            .iter()
            .enumerate()
            .fold(
                (0.0, 0),
                |(m, k), (j, v)| if v.abs() > m { (v.abs(), j) } else { (m, k) },
            );
        if self.rates.len() == self.values.len() {
            for j in 1..self.values.len() {
                let (y0, y1) = (self.values[j - 1], self.values[j]);
                let (r0, r1) = (self.rates[j - 1], self.rates[j]);
                if let Some((t, y)) = turning_point(y0, y1, r0, r1, self.dt)
                    && y.abs() > m
                {
                    m = y.abs();
                    k = if t < 0.5 * self.dt { j - 1 } else { j };
                }
            }
        }
        (m, k)
    }
}

struct Recorder<'a, M: Model> {
    sens: &'a Sensitivity<M>,
    quantities: &'a [Channel],
    series: Vec<Series>,
}

impl<M: Model> Observer for Recorder<'_, M> {
    fn observe(&mut self, s: &Sample<'_>) {
        let m = self.sens.parameters();
        for (q, series) in self.quantities.iter().zip(&mut self.series) {
            series.values.push(value_of(*q, s));
            if let Some(r) = rate_of(*q, s) {
                series.rates.push(r);
            }
        }
        for j in 0..m {
            let d = self.sens.derivative_sample(s, j);
            for (q, series) in self.quantities.iter().zip(&mut self.series) {
                series.grads.push(value_of(*q, &d));
            }
        }
    }
}

/// A linearised peak in scaled units: `value + grad · Δu`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Row {
    pub value: f64,
    pub grad: Vec<f64>,
    /// The lobe (or smooth piece) it linearises, to find the same one at another point.
    pub lobe: Option<Origin>,
    /// An objective row's epigraph variable: 0 for a worst case (one variable over every
    /// speed), the speed for a mean (one per speed, their mean minimised). Unused for limits.
    pub group: usize,
}

/// Where a row comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Origin {
    /// A lobe of a sampled series.
    Lobe(Lobe),
    /// Piece `index` of a smooth evaluation's objective (or, `limit`, constraint) pieces, scaled
    /// by `factor`.
    Smooth {
        limit: bool,
        index: usize,
        factor: f64,
    },
}

/// A smooth function of the damping: its value and its gradient per N·s/m of each parameter.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Piece {
    pub value: f64,
    pub grad: Vec<f64>,
}

/// The pieces of a smooth evaluation (the RMS objectives): the objective is the largest of
/// `objective` (an epigraph, as the peaks' lobes) in each group, weighed by the group's weight
/// (a worst case: one group; a mean over speeds: one group per speed), each constraint the
/// largest of its pieces.
#[derive(Clone, Debug, PartialEq, Default)]
pub(crate) struct Smooth {
    /// The piece's group and the piece.
    pub objective: Vec<(usize, Piece)>,
    /// The constraint's index and the piece.
    pub limits: Vec<(usize, Piece)>,
}

/// A lobe of `a = factor · v` (one sign of one series at one speed) around sample `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Lobe {
    speed: usize,
    quantity: usize,
    k: usize,
    /// `sign · weight`: makes the lobe a positive maximum.
    factor: f64,
}

/// The response at one point of the box: every recorded series at every speed, and their peaks.
#[derive(Clone, Debug)]
pub(crate) struct Evaluation {
    /// Scaled point, in [0, 1] per parameter.
    pub u: Vec<f64>,
    /// `series[speed][quantity]`.
    pub series: Vec<Vec<Series>>,
    /// The objective: max over speeds, terms and samples of `weight |y|`.
    pub objective: f64,
    /// The objective at each speed.
    pub per_speed: Vec<f64>,
    /// The peak of each constraint's quantity, over speeds and axles.
    pub limits: Vec<f64>,
    pub params: usize,
    /// The pieces of a smooth (RMS) evaluation; `series` is then empty.
    pub smooth: Option<Smooth>,
}

/// Simulates `sens` (with its damping set from `u`) at every speed of `problem`.
pub(crate) fn evaluate<M: Model>(
    problem: &Problem,
    layout: &Layout,
    sens: &Sensitivity<M>,
    u: &[f64],
) -> Result<Evaluation, OptimiseError> {
    evaluate_damping(problem, layout, sens, u, &problem.damping(u))
}

/// Simulates `sens` with damping `cb` (N·s/m per axle) at every speed of `problem`; `u` is only
/// recorded (the scaled point `cb` stands for).
pub(crate) fn evaluate_damping<M: Model>(
    problem: &Problem,
    layout: &Layout,
    sens: &Sensitivity<M>,
    u: &[f64],
    cb: &[f64],
) -> Result<Evaluation, OptimiseError> {
    let mut model = sens.clone();
    model.set_damping(cb)?;
    let s = &problem.settings;
    let run = |v: f64| -> Result<Vec<Series>, OptimiseError> {
        let opts = s.sim_options(v);
        let samples = opts.steps() + 1;
        let m = model.parameters();
        let mut rec = Recorder {
            sens: &model,
            quantities: &layout.quantities,
            series: vec![
                Series {
                    values: Vec::with_capacity(samples),
                    grads: Vec::with_capacity(samples * m),
                    rates: Vec::with_capacity(samples),
                    dt: opts.dt,
                };
                layout.quantities.len()
            ],
        };
        simulate_explicit(&model, &*s.road(v)?, &opts, &mut rec)?;
        Ok(rec.series)
    };
    // Speeds are independent runs: share them between threads when the starts do not.
    let series: Vec<Vec<Series>> = if problem.parallel_speeds && problem.speeds.len() > 1 {
        std::thread::scope(|scope| {
            let handles: Vec<_> = problem
                .speeds
                .iter()
                .map(|&v| scope.spawn(move || run(v)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("a speed's simulation panicked"))
                .collect::<Result<_, _>>()
        })?
    } else {
        problem
            .speeds
            .iter()
            .map(|&v| run(v))
            .collect::<Result<_, _>>()?
    };
    let per_speed: Vec<f64> = series
        .iter()
        .map(|at| {
            layout
                .terms
                .iter()
                .map(|&(q, w)| w * at[q].peak().0)
                .fold(0.0, f64::max)
        })
        .collect();
    let limits = layout
        .limits
        .iter()
        .map(|qs| {
            series
                .iter()
                .flat_map(|at| qs.iter().map(|&q| at[q].peak().0))
                .fold(0.0, f64::max)
        })
        .collect();
    Ok(Evaluation {
        u: u.to_vec(),
        objective: per_speed.iter().copied().fold(0.0, f64::max),
        per_speed,
        limits,
        series,
        params: model.parameters(),
        smooth: None,
    })
}

/// How many lobes of one series enter the QP, at most.
const PEAKS_PER_SERIES: usize = 6;

impl Evaluation {
    /// Rows `weight |y| / scale` of the lobes of the objective within `fraction` of the current
    /// objective (see [`Evaluation::lobe_row`]). `width` is N·s/m per scaled unit.
    pub fn objective_rows(
        &self,
        layout: &Layout,
        scale: f64,
        width: f64,
        fraction: f64,
    ) -> Vec<Row> {
        let threshold = (1.0 - fraction) * self.objective / scale;
        if let Some(sm) = &self.smooth {
            // With one group per speed, each speed's pieces near its own largest.
            let grouped = sm.objective.iter().any(|(g, _)| *g > 0);
            return smooth_rows(
                sm.objective.iter().map(|(g, p)| (*g, p)).enumerate(),
                false,
                |_| 1.0 / scale,
                0.0,
                |g| {
                    if grouped {
                        (1.0 - fraction) * self.per_speed[g] / scale
                    } else {
                        threshold
                    }
                },
                width,
            );
        }
        let mut rows = Vec::new();
        for (speed, at) in self.series.iter().enumerate() {
            for &(quantity, w) in &layout.terms {
                let weight = w / scale;
                for k in local_peaks(&at[quantity].values, weight, threshold, PEAKS_PER_SERIES) {
                    let factor = at[quantity].values[k].signum() * weight;
                    let lobe = Lobe {
                        speed,
                        quantity,
                        k,
                        factor,
                    };
                    rows.push(self.lobe_row(lobe, 0.0, width));
                }
            }
        }
        rows
    }

    /// Rows `|z| / limit - target` of the lobes of each constraint's quantities that come within
    /// `fraction` of the target.
    pub fn limit_rows(
        &self,
        layout: &Layout,
        limits: &[f64],
        target: f64,
        width: f64,
        fraction: f64,
    ) -> Vec<Row> {
        let threshold = (1.0 - fraction) * target;
        if let Some(sm) = &self.smooth {
            return smooth_rows(
                sm.limits.iter().map(|(_, p)| (0, p)).enumerate(),
                true,
                |k| 1.0 / limits[sm.limits[k].0],
                target,
                |_| threshold,
                width,
            );
        }
        let mut rows = Vec::new();
        for (qs, &limit) in layout.limits.iter().zip(limits) {
            for (speed, at) in self.series.iter().enumerate() {
                for &quantity in qs {
                    let values = &at[quantity].values;
                    for k in local_peaks(values, 1.0 / limit, threshold, PEAKS_PER_SERIES) {
                        let factor = values[k].signum() / limit;
                        let lobe = Lobe {
                            speed,
                            quantity,
                            k,
                            factor,
                        };
                        rows.push(self.lobe_row(lobe, target, width));
                    }
                }
            }
        }
        rows
    }

    /// The peak of a lobe, less `offset`, with its gradient per scaled unit (`width` N·s/m).
    ///
    /// The peak is that of the parabola through the lobe's largest sample and its neighbours,
    /// and the gradient its exact derivative: the sensitivities interpolated to the vertex (the
    /// envelope theorem). So the row is smooth in the damping while the peak moves from sample
    /// to sample, where the sampled maximum has small kinks; it exceeds the sampled peak by
    /// `O(dt²)` of its curvature.
    fn lobe_row(&self, lobe: Lobe, offset: f64, width: f64) -> Row {
        let series = &self.series[lobe.speed][lobe.quantity];
        let a = |j: usize| lobe.factor * series.values[j];
        let k = lobe.k;
        let n = series.values.len();
        let m = self.params;
        let (value, weights) = if k > 0 && k + 1 < n {
            vertex(a(k - 1), a(k), a(k + 1))
        } else {
            (a(k), [0.0, 1.0, 0.0])
        };
        let mut grad = vec![0.0; m];
        for (d, &w) in weights.iter().enumerate() {
            if w != 0.0 {
                let j = k + d - 1;
                for (g, s) in grad.iter_mut().zip(&series.grads[j * m..(j + 1) * m]) {
                    *g += w * lobe.factor * width * s;
                }
            }
        }
        Row {
            value: value - offset,
            grad,
            lobe: Some(Origin::Lobe(lobe)),
            group: 0,
        }
    }

    /// The gradient, at this point, of the lobe that `row` linearises (found by climbing from
    /// the row's sample to the nearest maximum of the same signed series).
    pub fn gradient_like(&self, row: &Row, width: f64) -> Option<Vec<f64>> {
        let mut lobe = match row.lobe? {
            Origin::Lobe(lobe) => lobe,
            Origin::Smooth {
                limit,
                index,
                factor,
            } => {
                let sm = self.smooth.as_ref()?;
                let piece = if limit {
                    &sm.limits.get(index)?.1
                } else {
                    &sm.objective.get(index)?.1
                };
                return Some(piece.grad.iter().map(|g| g * factor * width).collect());
            }
        };
        let v = &self.series[lobe.speed][lobe.quantity].values;
        let a = |j: usize| lobe.factor * v[j];
        let mut k = lobe.k.min(v.len() - 1);
        if a(k) <= 0.0 {
            return None;
        }
        while k + 1 < v.len() && a(k + 1) > a(k) {
            k += 1;
        }
        while k > 0 && a(k - 1) > a(k) {
            k -= 1;
        }
        lobe.k = k;
        Some(self.lobe_row(lobe, 0.0, width).grad)
    }
}

/// Rows `factor(k) · value_k - offset` of the pieces (each with its group) whose scaled value
/// reaches the `threshold` of their group, with gradients per scaled unit (`width` N·s/m).
fn smooth_rows<'a>(
    pieces: impl Iterator<Item = (usize, (usize, &'a Piece))>,
    limit: bool,
    factor: impl Fn(usize) -> f64,
    offset: f64,
    threshold: impl Fn(usize) -> f64,
    width: f64,
) -> Vec<Row> {
    pieces
        .filter_map(|(index, (group, p))| {
            let f = factor(index);
            (f * p.value >= threshold(group)).then(|| Row {
                group,
                value: f * p.value - offset,
                grad: p.grad.iter().map(|g| g * f * width).collect(),
                lobe: Some(Origin::Smooth {
                    limit,
                    index,
                    factor: f,
                }),
            })
        })
        .collect()
}

/// The vertex of the parabola through `(-1, am)`, `(0, a0)`, `(1, ap)` with `a0` the largest:
/// its value and the weights of the three samples that interpolate to it (Lagrange at the
/// vertex; they sum to 1). A flat or convex triple gives `a0` itself.
fn vertex(am: f64, a0: f64, ap: f64) -> (f64, [f64; 3]) {
    let d = am - 2.0 * a0 + ap;
    if d >= 0.0 {
        return (a0, [0.0, 1.0, 0.0]);
    }
    let x = ((am - ap) / (2.0 * d)).clamp(-0.5, 0.5);
    let value = a0 + 0.5 * x * (ap - am) + 0.5 * x * x * d;
    (
        value,
        [0.5 * x * (x - 1.0), 1.0 - x * x, 0.5 * x * (x + 1.0)],
    )
}

/// The samples of the largest local maxima of `weight |v|` at or above `threshold`: at most
/// `max`, largest first.
pub(crate) fn local_peaks(v: &[f64], weight: f64, threshold: f64, max: usize) -> Vec<usize> {
    let a = |k: usize| weight * v[k].abs();
    let n = v.len();
    let mut peaks: Vec<usize> = (0..n)
        .filter(|&k| {
            a(k) >= threshold && (k == 0 || a(k) >= a(k - 1)) && (k + 1 == n || a(k) > a(k + 1))
        })
        .collect();
    peaks.sort_by(|&i, &j| a(j).total_cmp(&a(i)));
    peaks.truncate(max);
    peaks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_peaks_take_the_largest_lobes_of_the_magnitude() {
        let v = [0.0, 1.0, 3.0, 1.0, -4.0, -1.0, 2.0, 2.5];
        // |v| lobes: 3 at k=2, 4 at k=4, 2.5 at the end (k=7).
        assert_eq!(local_peaks(&v, 1.0, 2.6, 5), vec![4, 2]);
        assert_eq!(local_peaks(&v, 1.0, 0.0, 1), vec![4]);
        assert_eq!(local_peaks(&v, 1.0, 2.4, 5), vec![4, 2, 7]);
    }

    #[test]
    fn vertex_is_exact_on_a_parabola_and_its_weights_interpolate() {
        // a(x) = 2 - (x - 0.3)²: vertex 2 at x = 0.3.
        let a = |x: f64| 2.0 - (x - 0.3) * (x - 0.3);
        let (p, w) = vertex(a(-1.0), a(0.0), a(1.0));
        assert!((p - 2.0).abs() < 1e-15);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        // The weights applied to a linear function give its value at the vertex.
        let lin = |x: f64| 1.0 + 5.0 * x;
        let at = w[0] * lin(-1.0) + w[1] * lin(0.0) + w[2] * lin(1.0);
        assert!((at - lin(0.3)).abs() < 1e-14);
        assert_eq!(vertex(1.0, 1.0, 1.0), (1.0, [0.0, 1.0, 0.0]));
    }
}
