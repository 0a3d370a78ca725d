//! # halfcar-equations
//!
//! The equations of motion of one axle layout as a small IR ([`System`]) and their text
//! ([`System::text`]). The `halfcar!` macro renders the same [`System`] to the Rust tokens of
//! `Model::derivative` and to the string its generated `equations()` returns, and
//! `halfcar_core` renders it for models built at run time (`RuntimeModel`, TOML vehicles), so
//! that every model of a layout prints one text, and that text describes the code that runs.
//! Dependency-free: the proc-macro crate and the runtime crate both build it.
//!
//! Paper eqs. 1-3, with the suspension force on the hull `F_i` (up positive):
//!
//! ```text
//! F_i         = Kb_i (Zb + l_i θ − Zw_i) + Cb_i (Zb' + l_i θ' − Zw_i')
//! mb Zb''     = −Σ F_i
//! Iy θ''      = −Σ l_i F_i
//! mw_i Zw_i'' = F_i − Kw_i (Zw_i − Zr_i)
//! ```
//!
//! The positions `l_i` are folded in: a negative one becomes a subtraction, a zero one drops its
//! pitch terms and its pitch moment, a unit one its coefficient.
//!
//! ```
//! use halfcar_equations::System;
//! let text = System::new(&[-1.0, -2.0]).text();
//! assert!(text.contains("F2 = Kb2·(Zb − 2·θ − Zw2) + Cb2·(Zb' − 2·θ' − Zw2')"));
//! assert!(text.contains("Iy·θ'' = −(−F1 − 2·F2)"));
//! ```

/// The largest number of axles a layout may have. The `halfcar!` macro checks it at compile time
/// and `halfcar_core::check_layout` at run time; it lives here because both depend on this crate
/// (a proc-macro crate cannot depend on the runtime crate), so the two limits cannot drift apart.
///
/// ```
/// let largest = vec![0.0; halfcar_equations::MAX_AXLES];
/// assert_eq!(largest.len(), 64);
/// ```
pub const MAX_AXLES: usize = 64;

/// The sign in front of a term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sign {
    /// `+`
    Plus,
    /// `−`
    Minus,
}

/// A quantity that appears in the equations. Axles are 0-based.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Var {
    /// Hull bounce `Zb`, m.
    Bounce,
    /// Hull pitch `θ`, rad.
    Pitch,
    /// Wheel displacement `Zw_i`, m.
    Wheel(usize),
    /// Hull bounce velocity `Zb'`, m/s.
    BounceRate,
    /// Pitch rate `θ'`, rad/s.
    PitchRate,
    /// Wheel velocity `Zw_i'`, m/s.
    WheelRate(usize),
    /// Suspension force on the hull `F_i`, N.
    Force(usize),
}

/// `sign · coef · var`; `coef` is a positive magnitude, `None` for 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The sign.
    pub sign: Sign,
    /// The magnitude of the coefficient, if not 1.
    pub coef: Option<f64>,
    /// The quantity.
    pub var: Var,
}

/// A sum of terms, in order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sum(pub Vec<Term>);

/// One line of the system.
#[derive(Clone, Debug, PartialEq)]
pub enum Equation {
    /// `F_i = Kb_i·(spring) + Cb_i·(damper)`.
    Force {
        /// Axle (0-based).
        axle: usize,
        /// Suspension deflection, m.
        spring: Sum,
        /// Suspension deflection rate, m/s.
        damper: Sum,
    },
    /// `mb·Zb'' = −(sum)`.
    Bounce(Sum),
    /// `Iy·θ'' = −(sum)`.
    Pitch(Sum),
    /// `mw_i·Zw_i'' = F_i − Kw_i·(Zw_i − Zr_i)`.
    Wheel {
        /// Axle (0-based).
        axle: usize,
    },
}

/// The equations of motion of one layout.
#[derive(Clone, Debug, PartialEq)]
pub struct System {
    /// Axle positions, m, front positive.
    pub positions: Vec<f64>,
    /// Forces first, then hull bounce and pitch, then the wheels.
    pub equations: Vec<Equation>,
}

impl Term {
    fn new(sign: Sign, coef: Option<f64>, var: Var) -> Self {
        Term { sign, coef, var }
    }
}

/// The lever `l` as a signed coefficient: `None` for `l = 0` (the term vanishes), and a magnitude
/// of `None` for `|l| = 1` (multiplying by 1 is exact, so it is dropped).
fn lever(l: f64) -> Option<(Sign, Option<f64>)> {
    let sign = if l < 0.0 { Sign::Minus } else { Sign::Plus };
    match l.abs() {
        0.0 => None,
        1.0 => Some((sign, None)),
        magnitude => Some((sign, Some(magnitude))),
    }
}

/// `Zb + l θ − Zw_i` (or its rate form), with `l` folded in.
fn deflection(l: f64, hull: Var, pitch: Var, wheel: Var) -> Sum {
    let mut terms = vec![Term::new(Sign::Plus, None, hull)];
    if let Some((sign, magnitude)) = lever(l) {
        terms.push(Term::new(sign, magnitude, pitch));
    }
    terms.push(Term::new(Sign::Minus, None, wheel));
    Sum(terms)
}

impl System {
    /// The system of the (validated) layout `positions`, m.
    pub fn new(positions: &[f64]) -> Self {
        let mut equations = Vec::new();
        for (i, &l) in positions.iter().enumerate() {
            equations.push(Equation::Force {
                axle: i,
                spring: deflection(l, Var::Bounce, Var::Pitch, Var::Wheel(i)),
                damper: deflection(l, Var::BounceRate, Var::PitchRate, Var::WheelRate(i)),
            });
        }
        let forces = (0..positions.len()).map(|i| Term::new(Sign::Plus, None, Var::Force(i)));
        equations.push(Equation::Bounce(Sum(forces.collect())));
        let moments = positions.iter().enumerate().filter_map(|(i, &l)| {
            lever(l).map(|(sign, magnitude)| Term::new(sign, magnitude, Var::Force(i)))
        });
        equations.push(Equation::Pitch(Sum(moments.collect())));
        equations.extend((0..positions.len()).map(|axle| Equation::Wheel { axle }));
        System {
            positions: positions.to_vec(),
            equations,
        }
    }

    /// Number of axles.
    pub fn axles(&self) -> usize {
        self.positions.len()
    }

    /// The human-readable equations, one per line, axles 1-based.
    pub fn text(&self) -> String {
        let n = self.axles();
        let mut out = format!(
            "Equations of motion of a {n}-axle half-car, axles at l = {:?} m (front positive);\n\
             state [Zb, θ, Zw1..Zw{n}, Zb', θ', Zw1'..Zw{n}'], road heights Zr1..Zr{n}:\n",
            self.positions
        );
        for equation in &self.equations {
            let line = match equation {
                Equation::Force {
                    axle,
                    spring,
                    damper,
                } => format!(
                    "F{a} = Kb{a}·({}) + Cb{a}·({})",
                    text_sum(spring),
                    text_sum(damper),
                    a = axle + 1
                ),
                Equation::Bounce(sum) => format!("mb·Zb'' = −({})", text_sum(sum)),
                Equation::Pitch(sum) => format!("Iy·θ'' = −({})", text_sum(sum)),
                Equation::Wheel { axle } => {
                    format!("mw{a}·Zw{a}'' = F{a} − Kw{a}·(Zw{a} − Zr{a})", a = axle + 1)
                }
            };
            out.push_str(&line);
            out.push('\n');
        }
        out.push_str(&format!("(Zb, θ, Zw1..Zw{n})' = (Zb', θ', Zw1'..Zw{n}')\n"));
        out
    }
}

fn text_var(var: Var) -> String {
    match var {
        Var::Bounce => "Zb".into(),
        Var::Pitch => "θ".into(),
        Var::Wheel(i) => format!("Zw{}", i + 1),
        Var::BounceRate => "Zb'".into(),
        Var::PitchRate => "θ'".into(),
        Var::WheelRate(i) => format!("Zw{}'", i + 1),
        Var::Force(i) => format!("F{}", i + 1),
    }
}

fn text_sum(sum: &Sum) -> String {
    let mut out = String::new();
    for (k, term) in sum.0.iter().enumerate() {
        match (k, term.sign) {
            (0, Sign::Plus) => {}
            (0, Sign::Minus) => out.push('−'),
            (_, Sign::Plus) => out.push_str(" + "),
            (_, Sign::Minus) => out.push_str(" − "),
        }
        if let Some(c) = term.coef {
            out.push_str(&format!("{c}·"));
        }
        out.push_str(&text_var(term.var));
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_lever_drops_the_pitch_terms_and_the_moment() {
        let s = System::new(&[2.38, 0.0, -2.38]);
        let Equation::Force { spring, damper, .. } = &s.equations[1] else {
            panic!()
        };
        assert_eq!(spring.0.len(), 2);
        assert_eq!(damper.0[1].var, Var::WheelRate(1));
        let Equation::Pitch(moment) = &s.equations[4] else {
            panic!()
        };
        assert_eq!(
            moment.0.iter().map(|t| t.var).collect::<Vec<_>>(),
            [Var::Force(0), Var::Force(2)]
        );
    }

    #[test]
    fn text_has_one_line_per_equation_with_signs_folded() {
        let text = System::new(&[2.38, 0.79, -0.79, -2.38]).text();
        assert!(text.contains("F1 = Kb1·(Zb + 2.38·θ − Zw1) + Cb1·(Zb' + 2.38·θ' − Zw1')"));
        assert!(text.contains("F3 = Kb3·(Zb − 0.79·θ − Zw3) + Cb3·(Zb' − 0.79·θ' − Zw3')"));
        assert!(text.contains("mb·Zb'' = −(F1 + F2 + F3 + F4)"));
        assert!(text.contains("Iy·θ'' = −(2.38·F1 + 0.79·F2 − 0.79·F3 − 2.38·F4)"));
        assert!(text.contains("mw4·Zw4'' = F4 − Kw4·(Zw4 − Zr4)"));
        let centre = System::new(&[2.38, 0.0, -2.38]).text();
        assert!(centre.contains("F2 = Kb2·(Zb − Zw2) + Cb2·(Zb' − Zw2')"));
        assert!(centre.contains("Iy·θ'' = −(2.38·F1 − 2.38·F3)"));
        assert!(!centre.contains("0·θ"));
        // A rear-only layout starts its moment with a negative term.
        assert!(
            System::new(&[-1.0, -2.0])
                .text()
                .contains("Iy·θ'' = −(−F1 − 2·F2)")
        );
    }
}
