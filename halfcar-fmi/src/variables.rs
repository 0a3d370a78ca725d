//! The FMU's variables for an N-axle vehicle: one table that the modelDescription is written
//! from and that `fmi2GetReal`/`fmi2SetReal` look value references up in, so the two cannot
//! disagree.
//!
//! Value reference `vr` is the variable's place in the table (0-based), so its 1-based index in
//! `<ModelVariables>` (which `<ModelStructure>` uses) is `vr + 1`. Order: inputs `zr1..zrN`, the
//! `2(N+2)` states (`bounce`, `pitch`, `zw1..` as outputs, then the local rates), their
//! derivatives `der(..)`, outputs `defl1..`, `ftyre1..`, `bounce_accel`, `pitch_accel`, and the
//! parameters `mb`, `iy`, `kb1..`, `cb1..`, `kw1..`, `mw1..`.

use halfcar_core::{Params, state_names, states};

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
}

impl Param {
    /// Its value in `p`.
    pub fn get(self, p: &Params) -> f64 {
        match self {
            Param::Mb => p.mb,
            Param::Iy => p.iy,
            Param::Kb(i) => p.kb[i],
            Param::Cb(i) => p.cb[i],
            Param::Kw(i) => p.kw[i],
            Param::Mw(i) => p.mw[i],
        }
    }

    /// Writes `value` into `p`.
    pub fn set(self, p: &mut Params, value: f64) {
        match self {
            Param::Mb => p.mb = value,
            Param::Iy => p.iy = value,
            Param::Kb(i) => p.kb[i] = value,
            Param::Cb(i) => p.cb[i] = value,
            Param::Kw(i) => p.kw[i] = value,
            Param::Mw(i) => p.mw[i] = value,
        }
    }
}

/// The variable table of an N-axle vehicle.
///
/// ```
/// use halfcar_fmi::variables::{Layout, Var};
/// let v = Layout::new(2);
/// assert_eq!(v.len(), 34);
/// assert_eq!(v.var(0), Some(Var::Road(0)));
/// assert_eq!(v.name(v.vr(Var::State(2))), "zw1");
/// assert_eq!(v.name(v.vr(Var::Derivative(4))), "der(bounce_rate)");
/// assert_eq!(v.var(34), None);
/// ```
#[derive(Clone, Debug)]
pub struct Layout {
    n: usize,
    names: Vec<String>,
}

impl Layout {
    /// The table for `axles` axles.
    pub fn new(axles: usize) -> Self {
        let mut layout = Layout {
            n: axles,
            names: Vec::new(),
        };
        let states = state_names(axles);
        layout.names = (0..layout.len() as u32)
            .map(|vr| match layout.var(vr).expect("vr within the table") {
                Var::Road(i) => format!("zr{}", i + 1),
                Var::State(k) => states[k].clone(),
                Var::Derivative(k) => format!("der({})", states[k]),
                Var::Deflection(i) => format!("defl{}", i + 1),
                Var::TyreForce(i) => format!("ftyre{}", i + 1),
                Var::BounceAccel => "bounce_accel".into(),
                Var::PitchAccel => "pitch_accel".into(),
                Var::Param(p) => match p {
                    Param::Mb => "mb".into(),
                    Param::Iy => "iy".into(),
                    Param::Kb(i) => format!("kb{}", i + 1),
                    Param::Cb(i) => format!("cb{}", i + 1),
                    Param::Kw(i) => format!("kw{}", i + 1),
                    Param::Mw(i) => format!("mw{}", i + 1),
                },
            })
            .collect();
        layout
    }

    /// Number of axles.
    pub fn axles(&self) -> usize {
        self.n
    }

    /// Number of variables, `11 N + 12`.
    pub fn len(&self) -> usize {
        let (n, s) = (self.n, states(self.n));
        n + 2 * s + 2 * n + 2 + 2 + 4 * n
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
        for make in [Param::Kb, Param::Cb, Param::Kw, Param::Mw] {
            if let Some(i) = take(n) {
                return Some(Var::Param(make(i)));
            }
        }
        None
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
        for n in [2, 3, 4, 9] {
            let l = Layout::new(n);
            let mut names = std::collections::HashSet::new();
            for (vr, var) in l.iter() {
                assert_eq!(l.vr(var), vr, "{var:?}");
                assert!(names.insert(l.name(vr).to_string()), "{}", l.name(vr));
            }
            assert_eq!(names.len(), 11 * n + 12);
            assert!(names.contains("pitch_accel") && names.contains(&format!("mw{n}")));
        }
    }
}
