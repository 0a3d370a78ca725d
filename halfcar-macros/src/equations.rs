//! The Rust tokens of `Model::derivative` for one layout, rendered from the equations' IR
//! ([`halfcar_equations::System`], shared with the runtime crate, which renders the same IR to
//! the text of `equations()`), so the text describes exactly the code that runs.

use halfcar_equations::{Equation, Sign, Sum, System, Var};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

/// The body of `Model::derivative`, straight-line: reads `x` (state) and `zr` (road heights)
/// and `params` (a `FixedParams<N>`), writes every entry of `dx` once, by constant index.
pub fn tokens(system: &System, names: &Names) -> TokenStream {
    let n = system.axles();
    let Names {
        x, zr, dx, params, ..
    } = names;
    let (kb, cb, kw, inv_mw) = (&names.kb, &names.cb, &names.kw, &names.inv_mw);
    let (floor, private) = (&names.floor, &names.private);
    let mut body = quote! {
        let #kb = #params.kb();
        let #cb = #params.cb();
        let #kw = #params.kw();
        let #inv_mw = #params.inv_mw();
        let #floor = #params.tyre_floor();
    };
    // The suspension forces, all at once: the linear spring and damper when no axle has a stop
    // or a rebound damping of its own (one test per evaluation), else the nonlinear forces.
    let (mut forces, mut linear, mut nonlinear) = (Vec::new(), Vec::new(), Vec::new());
    for equation in &system.equations {
        if let Equation::Force {
            axle,
            spring,
            damper,
        } = equation
        {
            let (f, i) = (names.force(*axle), index(*axle));
            let (s, d) = (tokens_sum(spring, n, names), tokens_sum(damper, n, names));
            linear.push(quote! { #kb[#i] * (#s) + #cb[#i] * (#d) });
            nonlinear.push(quote! {
                #private::suspension_force(#kb[#i], #cb[#i], &#params.elements(#i), #s, #d)
            });
            forces.push(f);
        }
    }
    body.extend(quote! {
        let (#(#forces,)*) = if #params.plain() {
            (#(#linear,)*)
        } else {
            (#(#nonlinear,)*)
        };
    });
    for equation in &system.equations {
        body.extend(match equation {
            Equation::Force { .. } => quote!(),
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
                quote! {
                    #dx[#i] = (#f + #private::tyre_force(#kw[#axle], #zr[#axle], #x[#q], #floor[#axle])) * #inv_mw[#axle];
                }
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
    /// An expression of type `&Coefficients<T, N>`.
    pub params: TokenStream,
    /// The path of the runtime crate's `__private` module.
    pub private: TokenStream,
    kb: Ident,
    cb: Ident,
    kw: Ident,
    inv_mw: Ident,
    floor: Ident,
}

impl Names {
    /// Hygienic names; `params` is the expression the parameters are read from, `private` the
    /// path of the runtime's `__private` module.
    pub fn new(params: TokenStream, private: TokenStream) -> Self {
        // A prefix no user item has: a call-site `const __x` would otherwise turn a binding
        // into a constant pattern (mixed-site hygiene hides locals, not items).
        let local = |name: &str| Ident::new(&format!("__halfcar_{name}"), Span::mixed_site());
        Names {
            x: local("x"),
            zr: local("zr"),
            dx: local("dx"),
            params,
            private,
            kb: local("kb"),
            cb: local("cb"),
            kw: local("kw"),
            inv_mw: local("inv_mw"),
            floor: local("floor"),
        }
    }

    fn force(&self, axle: usize) -> Ident {
        format_ident!("__halfcar_f{}", axle + 1, span = Span::mixed_site())
    }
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
    fn tokens_fold_positions_and_index_by_constants() {
        let names = Names::new(quote!(p), quote!(rt));
        let code = tokens(&System::new(&[2.0, 0.0, -1.5]), &names)
            .to_string()
            .replace("__halfcar_", "");
        assert!(
            code.contains("if p . plain () { (kb [0] * (x [0] + 2f64 * x [1] - x [2])"),
            "{code}"
        );
        assert!(code.contains("kb [1] * (x [0] - x [3])"), "{code}");
        assert!(
            code.contains("rt :: suspension_force (kb [2] , cb [2] , & p . elements (2) ,"),
            "{code}"
        );
        assert!(
            code.contains("rt :: tyre_force (kw [0] , zr [0] , x [2] , floor [0])"),
            "{code}"
        );
        assert!(code.contains("x [0] - 1.5f64 * x [1] - x [4]"), "{code}");
        assert!(
            code.contains("dx [6] = - (2f64 * f1 - 1.5f64 * f3) * p . inv_iy ()"),
            "{code}"
        );
        assert!(code.contains("dx [0] = x [5]"), "{code}");
        assert!(!code.contains("for ") && !code.contains("while "));
    }
}
