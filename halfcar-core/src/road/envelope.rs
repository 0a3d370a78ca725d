//! The tyre envelope: the effective road of a rigid roller of radius R rolling on a road,
//! `ze(x) = max over |u| <= R of [z(x + u) + sqrt(R² - u²)] - R` (the roller centre's height,
//! less R).
//!
//! The road is first made a chain of *contact elements*, each a function whose maximum with the
//! others is the roller centre's height:
//! - a polyline (every piecewise-linear road, and the curved pieces of the others sampled into
//!   chords whose sagitta is below [`ENVELOPE_SAGITTA`]): for each vertex `v` the circle
//!   `v.z + sqrt(R² - (x - v.x)²)` over `|x - v.x| <= R`, and for each segment its offset line
//!   by R along its normal, over the x where the tangency point is inside it (a vertical jump is
//!   no element: its ends' circles already reach everything it can touch);
//! - for a piece that is exactly an arc of radius r (a [`HalfRound`](super::HalfRound), the
//!   hidden `Road::piece_circle` hook) the concentric arc of radius `R + r`, in closed form.
//!
//! The envelope of these elements (upper circles and lines) is computed exactly by divide and
//! conquer: two envelopes are merged by walking their pieces together and splitting each common
//! stretch at the crossings of its two elements (the roots of a quadratic, in closed form), the
//! higher element on each part chosen by its value in the middle. The result is a list of
//! pieces, each one element, ready before the first evaluation: an evaluation is a binary search
//! and one formula, with no allocation.
//!
//! The envelope's breakpoints are where its element changes (its slope may jump there, or its
//! height, where a wall is taller than R), except between neighbouring elements of one sampled
//! curve, whose changes are an artefact of the sampling: those stay inside one piece, so that a
//! smooth bump is not cut into thousands of pieces an integrator would step through one by one.

use super::{Road, RoadError, pieces_from_hints};
use crate::check::{OutOfRange, positive};
use crate::error::Num;

/// The largest sagitta (m) of the chords a curved piece of a road is sampled into (checked at
/// a chord's quarter, half and three-quarter points). The envelope of the chords is within
/// this of the envelope of the curve.
pub const ENVELOPE_SAGITTA: f64 = 2.5e-10;

/// The most points the curved pieces of one road may be sampled into (a road that needs more
/// for [`ENVELOPE_SAGITTA`] is refused).
pub const ENVELOPE_MAX_POINTS: usize = 1 << 20;

/// A rigid roller of radius `R` rolling on another road, seen as a road: the height of its
/// centre less `R`, `ze(x) = max over |u| <= R of [z(x + u) + sqrt(R² - u²)] - R` (the tyre
/// envelope of the nonlinear model's `tyre_radius`).
///
/// Exact (to rounding) on piecewise-linear roads and half-rounds, within [`ENVELOPE_SAGITTA`] on the
/// curved ones. It owns what it needs, so it can be boxed and sent between threads.
///
/// ```
/// use halfcar_core::road::{Envelope, HalfRound, Road, Step};
/// let (h, x0, r) = (0.1, 10.0, 0.55);
/// let step = Step::builder().height(h).at_distance(x0).unwrap();
/// let tyre = Envelope::new(&step, r).unwrap();
/// // Before the step the tyre climbs its edge: h - R + sqrt(R² - (x0 - x)²).
/// let x = 9.8;
/// let climb = h - r + (r * r - (x0 - x) * (x0 - x)).sqrt();
/// assert!((tyre.height(x) - climb).abs() < 1e-12);
/// assert_eq!((tyre.height(9.0), tyre.height(10.5)), (0.0, 0.1));
/// assert_eq!(tyre.name(), "step(h=0.1 m, x=10 m) under a 0.55 m tyre");
/// // Over a half-round of radius 0.254 m centred at c: sqrt((R + r)² - (x - c)²) - R.
/// let bump = HalfRound::builder().height(0.254).at_distance(x0).unwrap();
/// let tyre = Envelope::new(&bump, r).unwrap();
/// let c = x0 + 0.254;
/// let arc = ((r + 0.254f64).powi(2) - (10.5 - c).powi(2)).sqrt() - r;
/// assert!((tyre.height(10.5) - arc).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Envelope {
    radius: f64,
    name: String,
    shortest: Option<(&'static str, f64)>,
    /// The road's breakpoints: where the element changes but not between neighbours of one
    /// sampled curve.
    breaks: Vec<f64>,
    /// Road piece `p` is made of the elements `first[p]..first[p + 1]`.
    first: Vec<u32>,
    /// Where one element gives way to the next: `fine_breaks[f]` ends element `f`.
    fine_breaks: Vec<f64>,
    /// The element of each stretch between `fine_breaks`.
    shapes: Vec<Shape>,
}

/// One contact element's part of the roller centre's height, less R.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// `e0 + m (x - x0)`: an offset segment, or the level road before and after.
    Line { x0: f64, e0: f64, m: f64 },
    /// `k + sqrt(rho² - (x - c)²)`: a vertex (rho = R) or an arc of radius r (rho = R + r).
    Circle { c: f64, k: f64, rho: f64 },
}

impl Shape {
    #[inline]
    fn at(&self, x: f64) -> f64 {
        match *self {
            Shape::Line { x0, e0, m } => e0 + m * (x - x0),
            // Clamped so that the formula used a little past its stretch stays finite.
            Shape::Circle { c, k, rho } => {
                let u = x - c;
                k + ((rho - u) * (rho + u)).max(0.0).sqrt()
            }
        }
    }
}

/// A contact element while the envelope is built: its shape over `lo..hi`, and where it comes
/// from (`curve`: 0, or 1 + the road piece of a sampled curve it belongs to; `index`: its
/// place along the polyline, vertices and segments counted in turn).
#[derive(Clone, Copy, Debug)]
struct Element {
    shape: Shape,
    lo: f64,
    hi: f64,
    curve: u32,
    index: u32,
}

impl Envelope {
    /// The envelope of a roller of `radius` m (finite, > 0; the vehicle's `tyre_radius`) on
    /// `road`.
    ///
    /// Refuses a bad radius (the error names `tyre_radius`), a road that is not level before
    /// its first breakpoint and after its last ([`RoadError::NotLevelAtEnds`]), and a curved
    /// road that would take more than [`ENVELOPE_MAX_POINTS`] samples.
    ///
    /// ```
    /// use halfcar_core::road::{Envelope, Step};
    /// let step = Step::builder().at_distance(1.0).unwrap();
    /// let e = Envelope::new(&step, 0.0).unwrap_err();
    /// assert_eq!(e.to_string(), "road tyre_radius = 0: allowed range is finite and > 0 m");
    /// ```
    pub fn new<R: Road + ?Sized>(road: &R, radius: f64) -> Result<Envelope, RoadError> {
        let radius = positive("tyre_radius", radius, "m")?;
        let elements = Chain::of(road, radius)?;
        let merged = upper_envelope(&elements);
        Ok(Envelope::from_pieces(road, radius, &elements, &merged))
    }

    /// The roller's radius, m.
    ///
    /// ```
    /// use halfcar_core::road::{Envelope, Step};
    /// let step = Step::builder().at_distance(1.0).unwrap();
    /// assert_eq!(Envelope::new(&step, 0.5).unwrap().radius(), 0.5);
    /// ```
    pub fn radius(&self) -> f64 {
        self.radius
    }

    fn from_pieces<R: Road + ?Sized>(
        road: &R,
        radius: f64,
        elements: &[Element],
        merged: &Pieces,
    ) -> Envelope {
        let mut breaks = Vec::new();
        let mut first = vec![0u32];
        let mut fine_breaks = Vec::with_capacity(merged.ids.len());
        let mut shapes = Vec::with_capacity(merged.ids.len());
        let mut last: Option<&Element> = None;
        for (f, &id) in merged.ids.iter().enumerate() {
            // The upper envelope of a chain that covers the whole line has no gap.
            let element = &elements[id as usize];
            if let Some(before) = last {
                let at = merged.breaks[f];
                fine_breaks.push(at);
                let sampling = before.curve != 0
                    && before.curve == element.curve
                    && before.index.abs_diff(element.index) <= 2;
                if !sampling {
                    breaks.push(at);
                    first.push(f as u32);
                }
            }
            shapes.push(element.shape);
            last = Some(element);
        }
        first.push(shapes.len() as u32);
        Envelope {
            radius,
            name: format!("{} under a {} m tyre", road.name(), Num(radius)),
            shortest: road.shortest_feature(),
            breaks,
            first,
            fine_breaks,
            shapes,
        }
    }

    /// The elements of road piece `piece` (the last one past the end).
    #[inline]
    fn elements(&self, piece: usize) -> (usize, usize) {
        let p = piece.min(self.first.len() - 2);
        (self.first[p] as usize, self.first[p + 1] as usize)
    }
}

impl Road for Envelope {
    fn name(&self) -> String {
        self.name.clone()
    }
    fn breakpoints(&self) -> &[f64] {
        &self.breaks
    }
    #[inline]
    fn piece_height(&self, piece: usize, x: f64) -> f64 {
        let (a, b) = self.elements(piece);
        let f = if b - a == 1 {
            a
        } else {
            // A sampled curve: the element of x among the piece's own, the end ones extended.
            a + self.fine_breaks[a..b - 1].partition_point(|&t| t <= x)
        };
        self.shapes[f].at(x)
    }
    fn is_piecewise_linear(&self) -> bool {
        false
    }
    fn piece_is_flat(&self, piece: usize) -> bool {
        let (a, b) = self.elements(piece);
        b - a == 1 && matches!(self.shapes[a], Shape::Line { m, .. } if m == 0.0)
    }
    fn shortest_feature(&self) -> Option<(&'static str, f64)> {
        self.shortest
    }
    fn piece_circle(&self, piece: usize) -> Option<[f64; 3]> {
        let (a, b) = self.elements(piece);
        match self.shapes[a] {
            Shape::Circle { c, k, rho } if b - a == 1 => Some([c, k, rho]),
            _ => None,
        }
    }
    fn pieces_behind(&self, front: f64, lags: &[f64], out: &mut [usize]) {
        pieces_from_hints(&self.breaks, front, lags, out)
    }
}

/// The contact elements of a road, built along it vertex by vertex.
struct Chain {
    radius: f64,
    elements: Vec<Element>,
    /// The last vertex, and how it joins the next: `None` a straight segment (of sampled
    /// curve `curve`, 0: none), `Some` an arc `[cx, cz, r]`.
    last: Option<(f64, f64)>,
    join: Option<[f64; 3]>,
    curve: u32,
    index: u32,
    samples: usize,
}

impl Chain {
    fn of<R: Road + ?Sized>(road: &R, radius: f64) -> Result<Vec<Element>, RoadError> {
        let b = road.breakpoints();
        let n = b.len();
        let not_level = || RoadError::NotLevelAtEnds { road: road.name() };
        if !road.piece_is_flat(0) || !road.piece_is_flat(n) {
            return Err(not_level());
        }
        let mut chain = Chain {
            radius,
            elements: Vec::with_capacity(4 * n + 2),
            last: None,
            join: None,
            curve: 0,
            index: 0,
            samples: 0,
        };
        let Some((&x_first, &x_last)) = b.first().zip(b.last()) else {
            // One level piece: the envelope is the road.
            let z = road.piece_height(0, 0.0);
            chain.push(
                Shape::Line {
                    x0: 0.0,
                    e0: z,
                    m: 0.0,
                },
                f64::NEG_INFINITY,
                f64::INFINITY,
                0,
            );
            return Ok(chain.elements);
        };
        let z_first = road.piece_height(0, x_first);
        let level = |z| Shape::Line {
            x0: 0.0,
            e0: z,
            m: 0.0,
        };
        chain.push(level(z_first), f64::NEG_INFINITY, x_first, 0);
        for j in 0..n {
            let x = b[j];
            let (left, right) = (road.piece_height(j, x), road.piece_height(j + 1, x));
            chain.vertex(x, left, 0);
            if right != left {
                chain.vertex(x, right, 0);
            }
            if j + 1 == n {
                break;
            }
            let p = j + 1;
            chain.curve = 0;
            if let Some(circle) = road.piece_circle(p) {
                chain.join = Some(circle);
            } else if !road.is_piecewise_linear() && !road.piece_is_flat(p) {
                chain.curve = p as u32 + 1;
                chain.sample(road, p, x, b[p])?;
            }
        }
        let z_last = road.piece_height(n, x_last);
        chain.push(level(z_last), x_last, f64::INFINITY, 0);
        Ok(chain.elements)
    }

    fn push(&mut self, shape: Shape, lo: f64, hi: f64, curve: u32) {
        self.elements.push(Element {
            shape,
            lo,
            hi,
            curve,
            index: self.index,
        });
        self.index += 1;
    }

    /// Vertex `(x, z)`, joined to the last by a segment or an arc (none if it is straight above
    /// or below it: a jump), `curve` the sampled curve it is inside (0: none).
    fn vertex(&mut self, x: f64, z: f64, curve: u32) {
        let r = self.radius;
        if let Some((xa, za)) = self.last {
            let m = (z - za) / (x - xa);
            // A slope that overflows is a wall: its ends' circles reach all it can touch.
            if x > xa && (m.is_finite() || self.join.is_some()) {
                match self.join.take() {
                    None => {
                        // The segment's offset by R along its normal (-m, 1)/s: its tangency
                        // point is inside it for centre x in xa + R nx .. x + R nx.
                        let s = m.hypot(1.0);
                        let nx = -m / s;
                        // Held from where its reach starts, the centre on the first vertex:
                        // za + R/s - R, as R (1 - 1/s) = R m² / (s (1 + s)) (no cancellation
                        // for gentle slopes, no overflow for steep ones, and no huge terms
                        // cancelling when it is evaluated, as from xa they would).
                        let x0 = xa + r * nx;
                        let e0 = za - r * (m / s) * (m / (1.0 + s));
                        let shape = Shape::Line { x0, e0, m };
                        self.push(shape, x0, x + r * nx, self.curve);
                    }
                    Some([c, cz, arc]) => {
                        // The contact point at angle φ on the arc puts the centre at angle φ
                        // on the arc of radius R + r: x scales about c by (R + r) / r.
                        let scale = (r + arc) / arc;
                        let shape = Shape::Circle {
                            c,
                            k: cz - r,
                            rho: r + arc,
                        };
                        self.push(shape, c + scale * (xa - c), c + scale * (x - c), 0);
                    }
                }
            } else {
                self.join = None;
                self.index += 1;
            }
        }
        let shape = Shape::Circle {
            c: x,
            k: z - r,
            rho: r,
        };
        self.push(shape, x - r, x + r, curve);
        self.last = Some((x, z));
    }

    /// The inside of curved piece `p` (from `a` to `b`) as vertices, each chord within
    /// [`ENVELOPE_SAGITTA`] of the curve at its quarter, half and three-quarter points (the three, not
    /// the half alone, so that a chord centred on an inflection is not taken for straight).
    fn sample<R: Road + ?Sized>(
        &mut self,
        road: &R,
        p: usize,
        a: f64,
        b: f64,
    ) -> Result<(), RoadError> {
        let z = |x: f64| road.piece_height(p, x);
        let curve = self.curve;
        const START: usize = 16;
        // Intervals to do, the leftmost on top.
        let mut todo: Vec<(f64, f64, f64, f64)> = Vec::new();
        let knots: Vec<f64> = (0..=START)
            .map(|k| {
                if k == START {
                    b
                } else {
                    a + (b - a) * k as f64 / START as f64
                }
            })
            .collect();
        for w in knots.windows(2).rev() {
            todo.push((w[0], z(w[0]), w[1], z(w[1])));
        }
        while let Some((x0, z0, x1, z1)) = todo.pop() {
            let at = |t: f64| x0 + (x1 - x0) * t;
            let chord = |t: f64| z0 + (z1 - z0) * t;
            let xm = at(0.5);
            let zm = z(xm);
            let sag = [(0.25, z(at(0.25))), (0.5, zm), (0.75, z(at(0.75)))]
                .iter()
                .fold(0.0f64, |s, &(t, zt)| s.max((zt - chord(t)).abs()));
            // A chord too short to split (below the spacing of floats) is taken as it is.
            if sag > ENVELOPE_SAGITTA && xm > x0 && xm < x1 {
                todo.push((xm, zm, x1, z1));
                todo.push((x0, z0, xm, zm));
                continue;
            }
            if x1 < b {
                self.samples += 1;
                if self.samples > ENVELOPE_MAX_POINTS {
                    let allowed = format!(
                        "at most {ENVELOPE_MAX_POINTS} samples of the curved pieces of `{}` (chords within {ENVELOPE_SAGITTA} m)",
                        road.name()
                    );
                    return Err(
                        OutOfRange::new("envelope_points", self.samples as f64, allowed).into(),
                    );
                }
                self.vertex(x1, z1, curve);
            }
        }
        Ok(())
    }
}

/// The upper envelope of some elements: element `ids[i]` (or [`NONE`]) from `breaks[i]` to
/// `breaks[i + 1]`, the first break -inf and the last +inf.
#[derive(Debug)]
struct Pieces {
    breaks: Vec<f64>,
    ids: Vec<u32>,
}

/// No element: the envelope of a set whose elements do not reach there.
const NONE: u32 = u32::MAX;

impl Pieces {
    fn new() -> Self {
        Pieces {
            breaks: vec![f64::NEG_INFINITY],
            ids: Vec::new(),
        }
    }

    /// Extends the envelope to `to` with element `id`.
    fn push(&mut self, to: f64, id: u32) {
        let end = self.breaks.last_mut().expect("a first break");
        if to <= *end {
            return;
        }
        if self.ids.last() == Some(&id) {
            *end = to;
        } else {
            self.ids.push(id);
            self.breaks.push(to);
        }
    }
}

/// The upper envelope of `elements`. A chain has no gap: the level road reaches to ±inf, each
/// vertex's circle reaches R to either side, further than its segments' offsets.
fn upper_envelope(elements: &[Element]) -> Pieces {
    let ids: Vec<u32> = (0..elements.len() as u32).collect();
    let all = envelope_of(elements, &ids);
    debug_assert!(!all.ids.contains(&NONE), "a gap in {all:?}");
    all
}

fn envelope_of(elements: &[Element], ids: &[u32]) -> Pieces {
    if let [id] = ids {
        let e = &elements[*id as usize];
        let mut p = Pieces::new();
        p.push(e.lo, NONE);
        p.push(e.hi, *id);
        p.push(f64::INFINITY, NONE);
        return p;
    }
    let (left, right) = ids.split_at(ids.len() / 2);
    merge(
        elements,
        &envelope_of(elements, left),
        &envelope_of(elements, right),
    )
}

/// The upper envelope of two envelopes.
fn merge(elements: &[Element], a: &Pieces, b: &Pieces) -> Pieces {
    let mut out = Pieces::new();
    let (mut i, mut j) = (0, 0);
    let mut from = f64::NEG_INFINITY;
    loop {
        let (ea, eb) = (a.breaks[i + 1], b.breaks[j + 1]);
        let to = ea.min(eb);
        let (fa, fb) = (a.ids[i], b.ids[j]);
        if fa == NONE || fa == fb {
            out.push(to, fb);
        } else if fb == NONE {
            out.push(to, fa);
        } else {
            let (sa, sb) = (&elements[fa as usize].shape, &elements[fb as usize].shape);
            let (roots, count) = crossings(sa, sb, from, to);
            let mut lo = from;
            for &hi in roots[..count].iter().chain([to].iter()) {
                let x = probe(lo, hi);
                out.push(hi, if sb.at(x) > sa.at(x) { fb } else { fa });
                lo = hi;
            }
        }
        if to == f64::INFINITY {
            return out;
        }
        i += usize::from(ea == to);
        j += usize::from(eb == to);
        from = to;
    }
}

/// A point inside `(lo, hi)`, either end possibly infinite.
fn probe(lo: f64, hi: f64) -> f64 {
    match (lo.is_finite(), hi.is_finite()) {
        (true, true) => 0.5 * (lo + hi),
        (true, false) => lo + 1.0,
        (false, true) => hi - 1.0,
        (false, false) => 0.0,
    }
}

/// Roots strictly inside `(lo, hi)`.
struct Roots {
    lo: f64,
    hi: f64,
    at: [f64; 2],
    count: usize,
}

impl Roots {
    fn keep(&mut self, x: f64) {
        if x > self.lo && x < self.hi && self.count < 2 {
            self.at[self.count] = x;
            self.count += 1;
        }
    }
}

/// Where two shapes are equal strictly inside `(lo, hi)`, increasing, and how many.
fn crossings(a: &Shape, b: &Shape, lo: f64, hi: f64) -> ([f64; 2], usize) {
    let mut roots = Roots {
        lo,
        hi,
        at: [0.0; 2],
        count: 0,
    };
    match (*a, *b) {
        (
            Shape::Line { x0, e0, m },
            Shape::Line {
                x0: x1,
                e0: e1,
                m: m1,
            },
        ) => {
            if m != m1 {
                let gap = e1 + m1 * (x0 - x1) - e0;
                roots.keep(x0 + gap / (m - m1));
            }
        }
        (Shape::Line { x0, e0, m }, Shape::Circle { c, k, rho })
        | (Shape::Circle { c, k, rho }, Shape::Line { x0, e0, m }) => {
            // u = x - c on the circle's upper half: u² + (p + m u)² = rho², p + m u >= 0.
            let p = e0 + m * (c - x0) - k;
            let (us, n) = quadratic(1.0 + m * m, p * m, (p - rho) * (p + rho));
            for &u in &us[..n] {
                if p + m * u >= -1e-12 * rho {
                    roots.keep(c + u);
                }
            }
        }
        (
            Shape::Circle { c, k, rho },
            Shape::Circle {
                c: c2,
                k: k2,
                rho: rho2,
            },
        ) => {
            // About the first centre: X² + E² = rho², (X - d)² + (E - h)² = rho2², both on
            // their upper halves; subtracted, the radical line 2 d X + 2 h E = s.
            let (d, h) = (c2 - c, k2 - k);
            if d != 0.0 || h != 0.0 {
                let s = d * d + h * h + (rho - rho2) * (rho + rho2);
                let tol = -1e-12 * rho.max(rho2);
                let upper = |x: f64, e: f64| (e >= tol && e - h >= tol).then_some(c + x);
                let crossing: [Option<f64>; 2] = if d.abs() >= h.abs() {
                    // X = alpha + beta E.
                    let (alpha, beta) = (s / (2.0 * d), -h / d);
                    let c0 = (alpha - rho) * (alpha + rho);
                    let (es, n) = quadratic(1.0 + beta * beta, alpha * beta, c0);
                    core::array::from_fn(|i| {
                        (i < n)
                            .then(|| upper(alpha + beta * es[i], es[i]))
                            .flatten()
                    })
                } else {
                    // E = alpha + beta X.
                    let (alpha, beta) = (s / (2.0 * h), -d / h);
                    let c0 = (alpha - rho) * (alpha + rho);
                    let (xs, n) = quadratic(1.0 + beta * beta, alpha * beta, c0);
                    core::array::from_fn(|i| {
                        (i < n)
                            .then(|| upper(xs[i], alpha + beta * xs[i]))
                            .flatten()
                    })
                };
                for x in crossing.into_iter().flatten() {
                    roots.keep(x);
                }
            }
        }
    }
    let (mut at, count) = (roots.at, roots.count);
    if count == 2 && at[0] > at[1] {
        at.swap(0, 1);
    }
    (at, count)
}

/// The real roots of `a t² + 2 b t + c = 0` (a > 0), by the form that does not cancel; a
/// double root for a discriminant that rounding alone made negative.
fn quadratic(a: f64, b: f64, c: f64) -> ([f64; 2], usize) {
    let disc = b * b - a * c;
    if disc < 0.0 {
        if disc >= -1e-14 * (b * b).max((a * c).abs()) {
            return ([-b / a, 0.0], 1);
        }
        return ([0.0; 2], 0);
    }
    let q = -(b + disc.sqrt().copysign(b));
    if q == 0.0 {
        return ([0.0, 0.0], 1);
    }
    ([q / a, c / q], 2)
}

#[cfg(test)]
mod tests;
