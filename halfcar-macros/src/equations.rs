//! The equations of motion of one layout as a small IR, rendered twice: to Rust tokens (the body
//! of `Model::derivative`) and to the text that the generated `equations()` returns. Both come from
//! the same [`System`], so the text describes exactly the code that runs.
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
//! The positions `l_i` are folded in here: a negative one becomes a subtraction, a zero one drops
//! its pitch terms and its pitch moment.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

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

    /// The body of `Model::derivative`, straight-line: reads `x` (state) and `zr` (road heights)
    /// and `params` (a `FixedParams<N>`), writes every entry of `dx` once, by constant index.
    pub fn tokens(&self, names: &Names) -> TokenStream {
        let n = self.axles();
        let Names {
            x, zr, dx, params, ..
        } = names;
        let (kb, cb, kw, inv_mw) = (&names.kb, &names.cb, &names.kw, &names.inv_mw);
        let mut body = quote! {
            let #kb = #params.kb();
            let #cb = #params.cb();
            let #kw = #params.kw();
            let #inv_mw = #params.inv_mw();
        };
        for equation in &self.equations {
            body.extend(match equation {
                Equation::Force {
                    axle,
                    spring,
                    damper,
                } => {
                    let (f, axle) = (names.force(*axle), index(*axle));
                    let (s, d) = (tokens_sum(spring, n, names), tokens_sum(damper, n, names));
                    quote! { let #f = #kb[#axle] * (#s) + #cb[#axle] * (#d); }
                }
                Equation::Bounce(sum) => {
                    let (i, s) = (index(n + 2), tokens_sum(sum, n, names));
                    quote! { #dx[#i] = -(#s) * #params.inv_mb(); }
                }
                Equation::Pitch(sum) => {
                    let (i, s) = (index(n + 3), tokens_sum(sum, n, names));
                    quote! { #dx[#i] = -(#s) * #params.inv_iy(); }
                }
                Equation::Wheel { axle } => {
                    let (f, i, q) = (names.force(*axle), index(n + 4 + axle), index(2 + axle));
                    let axle = index(*axle);
                    quote! { #dx[#i] = (#f - #kw[#axle] * (#x[#q] - #zr[#axle])) * #inv_mw[#axle]; }
                }
            });
        }
        // Kinematics: the position derivatives are the velocity states.
        for q in 0..n + 2 {
            let (q, v) = (index(q), index(n + 2 + q));
            body.extend(quote! { #dx[#q] = #x[#v]; });
        }
        body
    }
}

/// The identifiers the generated body binds. A binding pattern that names a constant in scope is a
/// constant pattern, and `mixed_site` hygiene does not hide the user's items, so the names are
/// prefixed with `__` (as serde does) as well as `mixed_site`: a user's `const x` cannot turn a
/// `let` or an argument into a pattern match.
pub struct Names {
    /// The state argument.
    pub x: Ident,
    /// The road-height argument.
    pub zr: Ident,
    /// The output argument.
    pub dx: Ident,
    /// An expression of type `&FixedParams<N>`.
    pub params: TokenStream,
    kb: Ident,
    cb: Ident,
    kw: Ident,
    inv_mw: Ident,
}

impl Names {
    /// Hygienic names; `params` is the expression the parameters are read from.
    pub fn new(params: TokenStream) -> Self {
        // A prefix no user item has: a call-site `const __x` would otherwise turn a binding
        // into a constant pattern (mixed-site hygiene hides locals, not items).
        let local = |name: &str| Ident::new(&format!("__halfcar_{name}"), Span::mixed_site());
        Names {
            x: local("x"),
            zr: local("zr"),
            dx: local("dx"),
            params,
            kb: local("kb"),
            cb: local("cb"),
            kw: local("kw"),
            inv_mw: local("inv_mw"),
        }
    }

    fn force(&self, axle: usize) -> Ident {
        format_ident!("__halfcar_f{}", axle + 1, span = Span::mixed_site())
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

fn tokens_var(var: Var, n: usize, names: &Names) -> TokenStream {
    let x = &names.x;
    let index = match var {
        Var::Force(i) => {
            let f = names.force(i);
            return quote!(#f);
        }
        Var::Bounce => 0,
        Var::Pitch => 1,
        Var::Wheel(i) => 2 + i,
        Var::BounceRate => n + 2,
        Var::PitchRate => n + 3,
        Var::WheelRate(i) => n + 4 + i,
    };
    let index = self::index(index);
    quote!(#x[#index])
}

/// An array index as an unsuffixed literal.
fn index(i: usize) -> Literal {
    Literal::usize_unsuffixed(i)
}

fn tokens_sum(sum: &Sum, n: usize, names: &Names) -> TokenStream {
    let mut out = TokenStream::new();
    for (k, term) in sum.0.iter().enumerate() {
        out.extend(match (k, term.sign) {
            (0, Sign::Plus) => quote!(),
            (0, Sign::Minus) => quote!(-),
            (_, Sign::Plus) => quote!(+),
            (_, Sign::Minus) => quote!(-),
        });
        if let Some(c) = term.coef {
            let c = Literal::f64_suffixed(c);
            out.extend(quote!(#c *));
        }
        out.extend(tokens_var(term.var, n, names));
    }
    if out.is_empty() {
        out.extend(quote!(0.0f64));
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

    #[test]
    fn tokens_fold_positions_and_index_by_constants() {
        let names = Names::new(quote!(p));
        let code = System::new(&[2.0, 0.0, -1.5])
            .tokens(&names)
            .to_string()
            .replace("__halfcar_", "");
        assert!(
            code.contains("let f1 = kb [0] * (x [0] + 2f64 * x [1] - x [2])"),
            "{code}"
        );
        assert!(code.contains("let f2 = kb [1] * (x [0] - x [3])"), "{code}");
        assert!(code.contains("x [0] - 1.5f64 * x [1] - x [4]"), "{code}");
        assert!(
            code.contains("dx [6] = - (2f64 * f1 - 1.5f64 * f3) * p . inv_iy ()"),
            "{code}"
        );
        assert!(code.contains("dx [0] = x [5]"), "{code}");
        assert!(!code.contains("for ") && !code.contains("while "));
    }
}
