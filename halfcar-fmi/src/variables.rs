//! The FMU's variables for an N-axle vehicle: one table that the modelDescription is written
//! from and that `fmi2GetReal`/`fmi2SetReal` look value references up in, so the two cannot
//! disagree.
//!
//! Value reference `vr` is the variable's place in the table (0-based), so its 1-based index in
//! `<ModelVariables>` (which `<ModelStructure>` uses) is `vr + 1`. Order: inputs `zr1..zrN`, the
//! `2(N+2)` states (`bounce`, `pitch`, `zw1..` as outputs, then the local rates), their
//! derivatives `der(..)`, outputs `defl1..`, `ftyre1..`, `bounce_accel`, `pitch_accel`, the
//! parameters `mb`, `iy`, `kb1..`, `cb1..`, `kw1..`, `mw1..`, then those of the nonlinear
//! elements the vehicle has ([`Elements`]: `cb_rebound1..`, `bump_gap1..` and `bump_k1..`,
//! `rebound_gap1..` and `rebound_k1..`), and last the contact law `contact` (an Enumeration,
//! read and written through `fmi2GetInteger`/`fmi2SetInteger`). A vehicle without nonlinear
//! elements has the table of the linear model, so its Real variables keep their indices.

use halfcar_core::{Channel, Params, state_names, states};

/// One variable of the FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    /// Road height under wheel `i` (0-based), m: an input.
    Road(usize),
    /// State `k` of the state vector (see [`halfcar_core::model`]).
    State(usize),
    /// The time derivative of state `k`.
    Derivative(usize),
    /// Suspension deflection of axle `i`, `Zb + l θ - Zw`, m.
    Deflection(usize),
    /// Tyre force change on wheel `i`, `Kw (zr - Zw)`, N.
    TyreForce(usize),
    /// Hull vertical acceleration, m/s².
    BounceAccel,
    /// Hull pitch acceleration, rad/s².
    PitchAccel,
    /// A parameter.
    Param(Param),
    /// The tyre contact law, an Enumeration parameter: 0 unilateral, 1 linear
    /// ([`halfcar_core::Contact`]).
    Contact,
}

/// Which nonlinear elements a vehicle has, and so which of their parameters its FMU declares
/// (for every axle: a stop that only some axles have is given with stiffness 0 on the others).
///
/// ```
/// use halfcar_fmi::variables::Elements;
/// let mut p = halfcar_core::Params::paper(2);
/// assert_eq!(Elements::of(&p), Elements::default());
/// p.nonlinear.cb_rebound = Some(vec![4e4; 2]);
/// assert!(Elements::of(&p).rebound_damping);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Elements {
    /// `cb_rebound1..`: a damper with its own rebound damping.
    pub rebound_damping: bool,
    /// `bump_gap1..` and `bump_k1..`: bump stops.
    pub bump_stop: bool,
    /// `rebound_gap1..` and `rebound_k1..`: rebound stops.
    pub rebound_stop: bool,
}

impl Elements {
    /// The elements `p` gives (a stop counts when its gap is given: a valid `Params` gives its
    /// stiffness too).
    pub fn of(p: &Params) -> Self {
        let n = &p.nonlinear;
        Elements {
            rebound_damping: n.cb_rebound.is_some(),
            bump_stop: n.bump_gap.is_some() || n.bump_k.is_some(),
            rebound_stop: n.rebound_gap.is_some() || n.rebound_k.is_some(),
        }
    }

    /// The kinds (places in [`NONLINEAR`]) of the per-axle parameters these elements add, in
    /// table order.
    fn kinds(self) -> impl Iterator<Item = usize> {
        let on = [
            self.rebound_damping,
            self.bump_stop,
            self.bump_stop,
            self.rebound_stop,
            self.rebound_stop,
        ];
        (0..NONLINEAR.len()).filter(move |&k| on[k])
    }

    /// How many per-axle parameter lists they add.
    fn count(self) -> usize {
        self.kinds().count()
    }
}

/// A parameter of the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// Hull mass, kg.
    Mb,
    /// Hull pitch inertia, kg·m².
    Iy,
    /// Suspension stiffness of axle `i`, N/m.
    Kb(usize),
    /// Suspension damping of axle `i`, N·s/m.
    Cb(usize),
    /// Tyre stiffness of axle `i`, N/m.
    Kw(usize),
    /// Wheel mass of axle `i`, kg.
    Mw(usize),
    /// Rebound (extension) damping of axle `i`, N·s/m.
    CbRebound(usize),
    /// Bump-stop gap of axle `i`, m of compression from static.
    BumpGap(usize),
    /// Bump-stop stiffness of axle `i`, N/m.
    BumpK(usize),
    /// Rebound-stop gap of axle `i`, m of extension from static.
    ReboundGap(usize),
    /// Rebound-stop stiffness of axle `i`, N/m.
    ReboundK(usize),
}

/// The per-axle nonlinear parameters, in table order (a parameter's kind is its place here).
const NONLINEAR: [fn(usize) -> Param; 5] = [
    Param::CbRebound,
    Param::BumpGap,
    Param::BumpK,
    Param::ReboundGap,
    Param::ReboundK,
];

impl Param {
    /// Its value in `p`; an element `p` does not have is its neutral value (`cb` for
    /// `cb_rebound`, an infinite gap, a zero stiffness), as [`halfcar_core::Nonlinear::axle`]
    /// reads it.
    pub fn get(self, p: &Params) -> f64 {
        let axle = |i: usize| p.nonlinear.axle(i, p.cb[i]);
        match self {
            Param::Mb => p.mb,
            Param::Iy => p.iy,
            Param::Kb(i) => p.kb[i],
            Param::Cb(i) => p.cb[i],
            Param::Kw(i) => p.kw[i],
            Param::Mw(i) => p.mw[i],
            Param::CbRebound(i) => axle(i).cb_rebound,
            Param::BumpGap(i) => axle(i).bump_gap,
            Param::BumpK(i) => axle(i).bump_k,
            Param::ReboundGap(i) => axle(i).rebound_gap,
            Param::ReboundK(i) => axle(i).rebound_k,
        }
    }

    /// Writes `value` into `p`. An element `p` does not have gets its list for every axle,
    /// the others at `cb` (for `cb_rebound`) or 0 (a stop then needs its other value too,
    /// which [`Params::validate`] asks for).
    pub fn set(self, p: &mut Params, value: f64) {
        let (n, cb) = (p.axles(), p.cb.clone());
        let nl = &mut p.nonlinear;
        let (list, i, absent) = match self {
            Param::Mb => return p.mb = value,
            Param::Iy => return p.iy = value,
            Param::Kb(i) => return p.kb[i] = value,
            Param::Cb(i) => return p.cb[i] = value,
            Param::Kw(i) => return p.kw[i] = value,
            Param::Mw(i) => return p.mw[i] = value,
            Param::CbRebound(i) => (&mut nl.cb_rebound, i, cb),
            Param::BumpGap(i) => (&mut nl.bump_gap, i, vec![0.0; n]),
            Param::BumpK(i) => (&mut nl.bump_k, i, vec![0.0; n]),
            Param::ReboundGap(i) => (&mut nl.rebound_gap, i, vec![0.0; n]),
            Param::ReboundK(i) => (&mut nl.rebound_k, i, vec![0.0; n]),
        };
        list.get_or_insert(absent)[i] = value;
    }

    /// The kind (place in [`NONLINEAR`]) and axle of a nonlinear parameter.
    fn nonlinear(self) -> Option<(usize, usize)> {
        Some(match self {
            Param::CbRebound(i) => (0, i),
            Param::BumpGap(i) => (1, i),
            Param::BumpK(i) => (2, i),
            Param::ReboundGap(i) => (3, i),
            Param::ReboundK(i) => (4, i),
            _ => return None,
        })
    }
}

/// The variable table of an N-axle vehicle.
///
/// ```
/// use halfcar_fmi::variables::{Layout, Var};
/// let v = Layout::new(2);
/// assert_eq!(v.len(), 35);
/// assert_eq!(v.var(0), Some(Var::Road(0)));
/// assert_eq!(v.name(v.vr(Var::State(2))), "zw1");
/// assert_eq!(v.name(v.vr(Var::Derivative(4))), "der(bounce_rate)");
/// assert_eq!(v.name(34), "contact");
/// assert_eq!(v.var(35), None);
/// ```
#[derive(Clone, Debug)]
pub struct Layout {
    n: usize,
    elements: Elements,
    names: Vec<String>,
}

impl Layout {
    /// The table for `axles` axles of the linear model (no nonlinear element).
    pub fn new(axles: usize) -> Self {
        Self::with_elements(axles, Elements::default())
    }

    /// The table of a vehicle with parameters `p`: its axles and its nonlinear elements.
    ///
    /// ```
    /// let mut p = halfcar_core::Params::paper(2);
    /// p.nonlinear.bump_gap = Some(vec![0.08; 2]);
    /// p.nonlinear.bump_k = Some(vec![2e6; 2]);
    /// let l = halfcar_fmi::variables::Layout::of(&p);
    /// assert_eq!(l.len(), halfcar_fmi::variables::Layout::new(2).len() + 4);
    /// assert_eq!(l.name(34), "bump_gap1");
    /// ```
    pub fn of(p: &Params) -> Self {
        Self::with_elements(p.axles(), Elements::of(p))
    }

    /// The table for `axles` axles with the parameters of `elements`.
    pub fn with_elements(axles: usize, elements: Elements) -> Self {
        let mut layout = Layout {
            n: axles,
            elements,
            names: Vec::new(),
        };
        let states = state_names(axles);
        layout.names = (0..layout.len() as u32)
            .map(|vr| match layout.var(vr).expect("vr within the table") {
                Var::Road(i) => Channel::Road(i).name(),
                Var::State(k) => states[k].clone(),
                Var::Derivative(k) => format!("der({})", states[k]),
                Var::Deflection(i) => Channel::Deflection(i).name(),
                Var::TyreForce(i) => Channel::TyreForce(i).name(),
                Var::BounceAccel => Channel::BounceAccel.name(),
                Var::PitchAccel => Channel::PitchAccel.name(),
                Var::Param(p) => match p {
                    Param::Mb => "mb".into(),
                    Param::Iy => "iy".into(),
                    Param::Kb(i) => format!("kb{}", i + 1),
                    Param::Cb(i) => format!("cb{}", i + 1),
                    Param::Kw(i) => format!("kw{}", i + 1),
                    Param::Mw(i) => format!("mw{}", i + 1),
                    Param::CbRebound(i) => format!("cb_rebound{}", i + 1),
                    Param::BumpGap(i) => format!("bump_gap{}", i + 1),
                    Param::BumpK(i) => format!("bump_k{}", i + 1),
                    Param::ReboundGap(i) => format!("rebound_gap{}", i + 1),
                    Param::ReboundK(i) => format!("rebound_k{}", i + 1),
                },
                Var::Contact => "contact".into(),
            })
            .collect();
        layout
    }

    /// Number of axles.
    pub fn axles(&self) -> usize {
        self.n
    }

    /// The nonlinear elements whose parameters the table has.
    pub fn elements(&self) -> Elements {
        self.elements
    }

    /// Number of variables, `11 N + 13` for the linear model (`N` more per nonlinear
    /// parameter list).
    pub fn len(&self) -> usize {
        let (n, s) = (self.n, states(self.n));
        n + 2 * s + 2 * n + 2 + 2 + (4 + self.elements.count()) * n + 1
    }

    /// Whether the table is empty (never: an FMU has at least two axles).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The variable with value reference `vr`, if any.
    pub fn var(&self, vr: u32) -> Option<Var> {
        let (n, s) = (self.n, states(self.n));
        let mut k = vr as usize;
        let mut take = |len: usize| {
            if k < len {
                Some(k)
            } else {
                k -= len;
                None
            }
        };
        if let Some(i) = take(n) {
            return Some(Var::Road(i));
        }
        if let Some(i) = take(s) {
            return Some(Var::State(i));
        }
        if let Some(i) = take(s) {
            return Some(Var::Derivative(i));
        }
        if let Some(i) = take(n) {
            return Some(Var::Deflection(i));
        }
        if let Some(i) = take(n) {
            return Some(Var::TyreForce(i));
        }
        if let Some(i) = take(2) {
            return Some([Var::BounceAccel, Var::PitchAccel][i]);
        }
        if let Some(i) = take(2) {
            return Some(Var::Param([Param::Mb, Param::Iy][i]));
        }
        let lists = [Param::Kb, Param::Cb, Param::Kw, Param::Mw];
        for make in lists
            .into_iter()
            .chain(self.elements.kinds().map(|k| NONLINEAR[k]))
        {
            if let Some(i) = take(n) {
                return Some(Var::Param(make(i)));
            }
        }
        take(1).map(|_| Var::Contact)
    }

    /// The value reference of `var`.
    pub fn vr(&self, var: Var) -> u32 {
        let (n, s) = (self.n, states(self.n));
        let params = n + 2 * s + 2 * n + 2;
        let k = match var {
            Var::Road(i) => i,
            Var::State(k) => n + k,
            Var::Derivative(k) => n + s + k,
            Var::Deflection(i) => n + 2 * s + i,
            Var::TyreForce(i) => 2 * n + 2 * s + i,
            Var::BounceAccel => 3 * n + 2 * s,
            Var::PitchAccel => 3 * n + 2 * s + 1,
            Var::Param(Param::Mb) => params,
            Var::Param(Param::Iy) => params + 1,
            Var::Param(Param::Kb(i)) => params + 2 + i,
            Var::Param(Param::Cb(i)) => params + 2 + n + i,
            Var::Param(Param::Kw(i)) => params + 2 + 2 * n + i,
            Var::Param(Param::Mw(i)) => params + 2 + 3 * n + i,
            Var::Param(p) => {
                let (kind, i) = p.nonlinear().expect("the linear ones are above");
                let place = self
                    .elements
                    .kinds()
                    .position(|k| k == kind)
                    .expect("a parameter of an element the table has");
                params + 2 + (4 + place) * n + i
            }
            Var::Contact => self.len() - 1,
        };
        k as u32
    }

    /// The name of the variable with value reference `vr` (as in `halfcar simulate`'s CSV).
    #[track_caller]
    pub fn name(&self, vr: u32) -> &str {
        &self.names[vr as usize]
    }

    /// Every variable in value-reference order.
    pub fn iter(&self) -> impl Iterator<Item = (u32, Var)> + '_ {
        (0..self.len() as u32).map(|vr| (vr, self.var(vr).expect("vr within the table")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vr_and_var_are_inverse_and_names_unique() {
        let some = [
            Elements::default(),
            Elements {
                rebound_damping: true,
                ..Elements::default()
            },
            Elements {
                rebound_stop: true,
                ..Elements::default()
            },
            Elements {
                rebound_damping: true,
                bump_stop: true,
                rebound_stop: true,
            },
        ];
        for n in [2, 3, 4, 9] {
            for elements in some {
                let l = Layout::with_elements(n, elements);
                let mut names = std::collections::HashSet::new();
                for (vr, var) in l.iter() {
                    assert_eq!(l.vr(var), vr, "{var:?}");
                    assert!(names.insert(l.name(vr).to_string()), "{}", l.name(vr));
                }
                assert_eq!(names.len(), 11 * n + 13 + elements.count() * n);
                assert!(names.contains("pitch_accel") && names.contains(&format!("mw{n}")));
                assert_eq!(l.var(l.len() as u32 - 1), Some(Var::Contact));
                assert_eq!(
                    names.contains(&format!("rebound_k{n}")),
                    elements.rebound_stop
                );
                // The linear table's variables keep their value references.
                let linear = Layout::new(n);
                for (vr, var) in linear.iter().filter(|(_, v)| *v != Var::Contact) {
                    assert_eq!(l.vr(var), vr);
                }
            }
        }
    }
}
