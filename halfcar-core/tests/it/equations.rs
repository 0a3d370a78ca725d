//! One text of the equations of motion per layout: the generated models' `equations()`, the
//! runtime model's and a vehicle's agree byte for byte on every generated layout, and on random
//! layouts (proptest) the runtime model's text, read back as arithmetic, is the right-hand side
//! that `derivative` evaluates, so the text cannot drift from the code either.

use crate::layouts::*;
use crate::lcg::Lcg;
use halfcar_core::{Model, PaperLayout, Params, RuntimeModel, Vehicle};
use proptest::prelude::*;

/// Every layout `layout_gen.rs` generated (2 to 12 axles; wholly ahead of or behind the centre
/// of gravity, an axle on it, integer positions): the macro's text is the runtime model's.
#[test]
fn generated_and_runtime_models_print_the_same_equations() {
    for index in 0..GENERATED {
        with_generated!(index, type G => {
            let runtime = RuntimeModel::paper(&G::POSITIONS).unwrap();
            assert_eq!(G::equations(), runtime.equations(), "layout {index}");
            let vehicle = Vehicle::Runtime(runtime);
            assert_eq!(G::equations(), vehicle.equations(), "layout {index}");
        });
    }
    // The layout of the finding: a rear-only layout starts its moment with a negative term,
    // written without a space after the minus, as the macro writes it.
    let rear = RuntimeModel::paper(&[-1.0, -2.0]).unwrap().equations();
    assert!(rear.contains("Iy·θ'' = −(−F1 − 2·F2)"), "{rear}");
    for layout in PaperLayout::ALL {
        let (generated, runtime) = (layout.vehicle(), Vehicle::Runtime(layout.runtime()));
        assert_eq!(generated.equations(), runtime.equations(), "{layout}");
    }
}

/// The value of one term's quantity (`Zb`, `θ'`, `Zw3`, `F2`, ...), from the state `x` (`n`
/// axles) and the forces computed so far.
fn quantity(name: &str, x: &[f64], n: usize, forces: &[f64]) -> Result<f64, String> {
    let axle = |rest: &str| -> Result<usize, String> {
        match rest.parse::<usize>() {
            Ok(a) if (1..=n).contains(&a) => Ok(a - 1),
            _ => Err(format!("no axle in `{name}`")),
        }
    };
    Ok(match name {
        "Zb" => x[0],
        "θ" => x[1],
        "Zb'" => x[n + 2],
        "θ'" => x[n + 3],
        _ if name.starts_with("Zw") && name.ends_with('\'') => {
            x[n + 4 + axle(&name[2..name.len() - 1])?]
        }
        _ if name.starts_with("Zw") => x[2 + axle(&name[2..])?],
        _ if name.starts_with('F') => *forces
            .get(axle(&name[1..])?)
            .ok_or_else(|| format!("`{name}` used before it is defined"))?,
        _ => return Err(format!("unknown quantity `{name}`")),
    })
}

/// A sum as the text writes it (`Zb − 2.5·θ − Zw1`, `−F1 − 2·F2`, `0`), evaluated.
fn sum(text: &str, x: &[f64], n: usize, forces: &[f64]) -> Result<f64, String> {
    if text == "0" {
        return Ok(0.0);
    }
    let (mut total, mut sign, mut rest) = (0.0, 1.0, text);
    if let Some(r) = rest.strip_prefix('−') {
        (sign, rest) = (-1.0, r);
    }
    loop {
        let (term, next) = match (rest.find(" + "), rest.find(" − ")) {
            (Some(p), Some(m)) if p < m => (&rest[..p], Some((1.0, &rest[p + 3..]))),
            (_, Some(m)) => (&rest[..m], Some((-1.0, &rest[m + " − ".len()..]))),
            (Some(p), None) => (&rest[..p], Some((1.0, &rest[p + 3..]))),
            (None, None) => (rest, None),
        };
        let value = match term.split_once('·') {
            Some((coef, name)) => {
                let c: f64 = coef.parse().map_err(|_| format!("coefficient `{coef}`"))?;
                if !(c > 0.0 && c != 1.0) {
                    return Err(format!("coefficient `{coef}`: a magnitude other than 1"));
                }
                c * quantity(name, x, n, forces)?
            }
            None => quantity(term, x, n, forces)?,
        };
        total += sign * value;
        match next {
            Some((s, r)) => (sign, rest) = (s, r),
            None => return Ok(total),
        }
    }
}

/// The text inside `prefix(` ... `)` + `suffix` of `line`.
fn inside<'a>(line: &'a str, prefix: &str, suffix: &str) -> Option<&'a str> {
    line.strip_prefix(prefix)?.strip_suffix(suffix)
}

/// `ẋ` as the text `text` of an `n`-axle model with parameters `p` says it, at state `x` and
/// road heights `zr`: every line read back, none skipped.
fn derivative_from_text(text: &str, p: &Params, x: &[f64], zr: &[f64]) -> Result<Vec<f64>, String> {
    let n = zr.len();
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default();
    if !header.starts_with(&format!("Equations of motion of a {n}-axle half-car")) {
        return Err(format!("header `{header}`"));
    }
    lines.next(); // the state and road names
    let mut forces = Vec::new();
    let mut dx = vec![f64::NAN; 2 * (n + 2)];
    for a in 1..=n {
        let line = lines.next().ok_or("too few lines")?;
        let body = inside(line, &format!("F{a} = Kb{a}·("), ")")
            .ok_or_else(|| format!("force line `{line}`"))?;
        let (spring, damper) = body
            .split_once(&format!(") + Cb{a}·("))
            .ok_or_else(|| format!("force line `{line}`"))?;
        let i = a - 1;
        forces.push(p.kb[i] * sum(spring, x, n, &forces)? + p.cb[i] * sum(damper, x, n, &forces)?);
    }
    let line = lines.next().ok_or("no bounce line")?;
    let bounce = inside(line, "mb·Zb'' = −(", ")").ok_or_else(|| format!("`{line}`"))?;
    dx[n + 2] = -sum(bounce, x, n, &forces)? / p.mb;
    let line = lines.next().ok_or("no pitch line")?;
    let pitch = inside(line, "Iy·θ'' = −(", ")").ok_or_else(|| format!("`{line}`"))?;
    dx[n + 3] = -sum(pitch, x, n, &forces)? / p.iy;
    for a in 1..=n {
        let line = lines.next().ok_or("too few wheel lines")?;
        if line != format!("mw{a}·Zw{a}'' = F{a} − Kw{a}·(Zw{a} − Zr{a})") {
            return Err(format!("wheel line `{line}`"));
        }
        let i = a - 1;
        dx[n + 4 + i] = (forces[i] - p.kw[i] * (x[2 + i] - zr[i])) / p.mw[i];
    }
    let line = lines.next().ok_or("no kinematics line")?;
    if line != format!("(Zb, θ, Zw1..Zw{n})' = (Zb', θ', Zw1'..Zw{n}')") {
        return Err(format!("kinematics line `{line}`"));
    }
    dx[..n + 2].copy_from_slice(&x[n + 2..]);
    if let Some(extra) = lines.next() {
        return Err(format!("a line more: `{extra}`"));
    }
    Ok(dx)
}

/// Strictly decreasing positions, 2 to 9 axles, with the levers the text folds (0, ±1, integers)
/// among arbitrary ones, wholly ahead of or behind the centre of gravity as often as across it.
fn layout() -> impl Strategy<Value = Vec<f64>> {
    let position = prop_oneof![
        3 => -4.0..4.0f64,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => Just(-1.0),
        1 => (-4..=4i32).prop_map(f64::from),
        1 => (-4.0..4.0f64).prop_map(|v| (v * 100.0).round() / 100.0),
    ];
    prop::collection::vec(position, 2..=9)
        .prop_map(|mut l| {
            l.sort_by(|a, b| b.total_cmp(a));
            l.dedup();
            l
        })
        .prop_filter("two distinct axles", |l| l.len() >= 2)
}

proptest! {
    #![proptest_config(crate::properties::config(64))]

    /// The runtime model's text, read back, is its `derivative`, on random states and roads with
    /// uneven parameters.
    #[test]
    fn the_runtime_models_text_is_its_derivative(positions in layout(), seed in any::<u64>()) {
        let n = positions.len();
        let mut rng = Lcg(seed);
        let mut p = Params::paper(n);
        for i in 0..n {
            p.kb[i] *= 0.5 + rng.uniform();
            p.cb[i] *= 0.2 + 1.5 * rng.uniform();
            p.kw[i] *= 0.5 + rng.uniform();
            p.mw[i] *= 0.5 + rng.uniform();
        }
        let mut car = RuntimeModel::new(positions.clone(), p.clone()).unwrap();
        // The text is the linear system's: a tyre that may pull (random states lift wheels).
        car.set_contact(halfcar_core::Contact::Linear);
        let text = car.equations();
        let x: Vec<f64> = (0..2 * (n + 2)).map(|_| rng.uniform() - 0.5).collect();
        let zr: Vec<f64> = (0..n).map(|_| 0.2 * (rng.uniform() - 0.5)).collect();
        let mut want = car.zero_state();
        car.derivative(&x, &zr, &mut want);
        let got = derivative_from_text(&text, &p, &x, &zr);
        prop_assert!(got.is_ok(), "{positions:?}: {}\n{text}", got.unwrap_err());
        let got = got.unwrap();
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            prop_assert!(
                (g - w).abs() <= 1e-12 * scale,
                "{positions:?}: state {k}: text {g} vs derivative {w}\n{text}"
            );
        }
    }
}
