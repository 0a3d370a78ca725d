//! What is said about an optimisation before it runs, beyond the settings' own ranges: the RK4
//! accuracy warnings of its runs.

use halfcar_core::integrate::rk4_warning;
use halfcar_core::{LinearModel, Method};

use super::error::OptimiseError;
use super::problem::Settings;

/// `simulate`'s RK4 accuracy warning ([`rk4_warning`]) for the runs of an optimisation: at each
/// end of the damping box where `settings.dt` is above half the stability limit (the limit
/// falls as damping grows), naming the end. Empty for the defaults; an error where the settings
/// themselves are refused.
///
/// ```
/// use halfcar_core::Paper4x4;
/// use halfcar_modal::optimise::{rk4_warnings, Settings};
/// let car = Paper4x4::paper();
/// assert!(rk4_warnings(&car, &Settings::default()).unwrap().is_empty());
/// let coarse = Settings { dt: 0.005, c_max: 1e6, ..Settings::default() };
/// let w = rk4_warnings(&car, &coarse).unwrap();
/// assert_eq!(w.len(), 1, "{w:?}");
/// assert!(w[0].starts_with("with the optimised dampers at c_max = 1000000 N·s/m: dt = 0.005 s is"), "{}", w[0]);
/// ```
pub fn rk4_warnings<M: LinearModel>(
    model: &M,
    settings: &Settings,
) -> Result<Vec<String>, OptimiseError> {
    let problem = settings.resolve(model)?;
    if settings.method != Method::Rk4 {
        return Ok(Vec::new());
    }
    let mut out = Vec::new();
    for (u, bound, value) in [
        (0.0, "c_min", settings.c_min),
        (1.0, "c_max", settings.c_max),
    ] {
        let mut m = model.clone();
        m.set_damping(&problem.damping(&vec![u; problem.groups.len()]))?;
        if let Some(w) = rk4_warning(&m, settings.dt) {
            out.push(format!(
                "with the optimised dampers at {bound} = {} N·s/m: {w} (lower --dt)",
                halfcar_core::error::Num(value)
            ));
        }
    }
    Ok(out)
}
