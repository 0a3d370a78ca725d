//! The three layouts of Table 1 of the paper as generated models, and [`Vehicle`], which holds any
//! of them or a [`RuntimeModel`] so that a layout chosen at run time (a CLI flag, a file) can still
//! run the unrolled code.
//!
//! Generic code written against [`Model`] runs on a [`Vehicle`] through
//! [`with_vehicle!`](crate::with_vehicle):
//!
//! ```
//! use halfcar_core::{Model, Vehicle, with_vehicle};
//! fn tyre_total<M: Model>(m: &M) -> f64 {
//!     m.tyre_stiffness().iter().sum()
//! }
//! let v = Vehicle::preset("6x6").unwrap();
//! assert_eq!(with_vehicle!(v, m => tyre_total(m)), 3.0 * 1_250_000.0);
//! ```
//!
//! [`PaperLayout`] names the three layouts: the one place their names and positions live.

use std::fmt;
use std::str::FromStr;

use core::fmt::Debug;

use crate::error::LayoutError;
use crate::matrices::SystemMatrices;
use crate::model::{LinearModel, Model};
use crate::nonlinear::Contact;
use crate::params::Params;
use crate::runtime::RuntimeModel;

crate::halfcar! {
    /// The paper's 4x4: two axles, at 2.38 m ahead of and 2.38 m behind the centre of gravity,
    /// with the parameters of Table 1.
    ///
    /// ```
    /// use halfcar_core::{Model, Paper4x4};
    /// let car = Paper4x4::paper();
    /// assert_eq!(car.positions(), &[2.38, -2.38]);
    /// assert_eq!((Paper4x4::AXLES, Paper4x4::STATES), (2, 8));
    /// ```
    pub struct Paper4x4 { axles: [2.38, -2.38] }
}

crate::halfcar! {
    /// The paper's 6x6: the 4x4's axles and a third one at the centre of gravity (which therefore
    /// exerts no pitch moment), with the parameters of Table 1.
    ///
    /// ```
    /// use halfcar_core::{Model, Paper6x6};
    /// let car = Paper6x6::paper();
    /// assert_eq!(car.positions(), &[2.38, 0.0, -2.38]);
    /// assert!(Paper6x6::equations().contains("F2 = Kb2·(Zb − Zw2)"));
    /// ```
    pub struct Paper6x6 { axles: [2.38, 0, -2.38] }
}

crate::halfcar! {
    /// The paper's 8x8: axles at 2.38, 0.79, -0.79 and -2.38 m (l_1 .. l_4 of Table 1), with the
    /// parameters of Table 1.
    ///
    /// ```
    /// use halfcar_core::{Model, Paper8x8};
    /// let car = Paper8x8::default();
    /// assert_eq!(car.positions(), &[2.38, 0.79, -0.79, -2.38]);
    /// assert_eq!(car.mass_matrix()[(1, 1)], 57_499.2);
    /// ```
    pub struct Paper8x8 { axles: [2.38, 0.79, -0.79, -2.38] }
}

/// A model whose layout is picked at run time: one of the generated presets (unrolled equations)
/// or a [`RuntimeModel`] (any layout, loops).
///
/// ```
/// use halfcar_core::Vehicle;
/// let v = Vehicle::preset("8x8").unwrap();
/// assert!(matches!(v, Vehicle::Paper8x8(_)));
/// assert_eq!(v.axles(), 4);
/// assert!(Vehicle::preset("10x10").is_none());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum Vehicle {
    /// The generated 4x4 of Table 1.
    Paper4x4(Paper4x4),
    /// The generated 6x6 of Table 1.
    Paper6x6(Paper6x6),
    /// The generated 8x8 of Table 1.
    Paper8x8(Paper8x8),
    /// Any layout, evaluated with loops.
    Runtime(RuntimeModel),
}

/// The three layouts of the paper's Table 1, in its order. Their names (`4x4`, `6x6`, `8x8`) are
/// what the command line and every report spell; serialised as the name.
///
/// ```
/// use halfcar_core::PaperLayout;
/// let l: PaperLayout = "6x6".parse().unwrap();
/// assert_eq!(l, PaperLayout::SixBySix);
/// assert_eq!((l.name(), l.axles(), l.positions()), ("6x6", 3, &[2.38, 0.0, -2.38][..]));
/// assert_eq!(PaperLayout::ALL.map(PaperLayout::index), [0, 1, 2]);
/// assert_eq!(
///     "10x10".parse::<PaperLayout>().unwrap_err().to_string(),
///     "layout `10x10`: allowed is 4x4, 6x6 or 8x8"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum PaperLayout {
    /// Two axles, [`Paper4x4`].
    #[cfg_attr(feature = "serde", serde(rename = "4x4"))]
    FourByFour,
    /// Three axles, the centre one at the centre of gravity, [`Paper6x6`].
    #[cfg_attr(feature = "serde", serde(rename = "6x6"))]
    SixBySix,
    /// Four axles, [`Paper8x8`].
    #[cfg_attr(feature = "serde", serde(rename = "8x8"))]
    EightByEight,
}

impl PaperLayout {
    /// Every layout, in the paper's order (fewest axles first).
    pub const ALL: [PaperLayout; 3] = [
        PaperLayout::FourByFour,
        PaperLayout::SixBySix,
        PaperLayout::EightByEight,
    ];

    /// The name the paper and the command line use: `4x4`, `6x6` or `8x8`.
    pub const fn name(self) -> &'static str {
        match self {
            PaperLayout::FourByFour => "4x4",
            PaperLayout::SixBySix => "6x6",
            PaperLayout::EightByEight => "8x8",
        }
    }

    /// Axle positions, m from the centre of gravity, front first.
    pub const fn positions(self) -> &'static [f64] {
        match self {
            PaperLayout::FourByFour => &Paper4x4::POSITIONS,
            PaperLayout::SixBySix => &Paper6x6::POSITIONS,
            PaperLayout::EightByEight => &Paper8x8::POSITIONS,
        }
    }

    /// Number of axles.
    pub const fn axles(self) -> usize {
        self.positions().len()
    }

    /// Position in [`PaperLayout::ALL`]: an index that is always in range for a table with one
    /// entry per layout.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The generated model with the parameters of Table 1.
    pub fn vehicle(self) -> Vehicle {
        match self {
            PaperLayout::FourByFour => Vehicle::Paper4x4(Paper4x4::paper()),
            PaperLayout::SixBySix => Vehicle::Paper6x6(Paper6x6::paper()),
            PaperLayout::EightByEight => Vehicle::Paper8x8(Paper8x8::paper()),
        }
    }

    /// The same layout and parameters as [`PaperLayout::vehicle`], as a [`RuntimeModel`].
    pub fn runtime(self) -> RuntimeModel {
        let model: Result<RuntimeModel, LayoutError> = RuntimeModel::paper(self.positions());
        model.expect("the Table 1 layouts are valid")
    }
}

impl fmt::Display for PaperLayout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the paper's layouts (see [`PaperLayout`]'s `FromStr`).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("layout `{name}`: allowed is 4x4, 6x6 or 8x8")]
pub struct UnknownLayout {
    /// The name given.
    pub name: String,
}

impl FromStr for PaperLayout {
    type Err = UnknownLayout;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        PaperLayout::ALL
            .into_iter()
            .find(|l| l.name() == name)
            .ok_or_else(|| UnknownLayout {
                name: name.to_string(),
            })
    }
}

impl From<PaperLayout> for Vehicle {
    fn from(layout: PaperLayout) -> Vehicle {
        layout.vehicle()
    }
}

impl Vehicle {
    /// The generated model of the Table 1 layout `name` (`"4x4"`, `"6x6"` or `"8x8"`, see
    /// [`PaperLayout`]), with the parameters of Table 1; `None` for any other name.
    ///
    /// ```
    /// use halfcar_core::Vehicle;
    /// assert_eq!(Vehicle::preset("6x6").unwrap().positions(), &[2.38, 0.0, -2.38]);
    /// ```
    pub fn preset(name: &str) -> Option<Vehicle> {
        name.parse::<PaperLayout>().ok().map(PaperLayout::vehicle)
    }

    /// The same layouts and parameters as [`Vehicle::preset`], as a [`RuntimeModel`].
    ///
    /// ```
    /// use halfcar_core::Vehicle;
    /// let runtime = Vehicle::runtime_preset("4x4").unwrap();
    /// assert!(matches!(runtime, Vehicle::Runtime(_)));
    /// assert_eq!(runtime.positions(), Vehicle::preset("4x4").unwrap().positions());
    /// ```
    pub fn runtime_preset(name: &str) -> Option<Vehicle> {
        let layout = name.parse::<PaperLayout>().ok()?;
        Some(Vehicle::Runtime(layout.runtime()))
    }

    /// The equations of motion of the vehicle, as text: a preset's generated `equations()`, a
    /// runtime model's [`RuntimeModel::equations`]; one renderer, so the same layout prints the
    /// same text either way.
    ///
    /// ```
    /// use halfcar_core::Vehicle;
    /// let generated = Vehicle::preset("8x8").unwrap().equations();
    /// assert_eq!(generated, Vehicle::runtime_preset("8x8").unwrap().equations());
    /// assert!(generated.contains("Iy·θ'' = −(2.38·F1 + 0.79·F2 − 0.79·F3 − 2.38·F4)"));
    /// ```
    pub fn equations(&self) -> String {
        match self {
            Vehicle::Paper4x4(_) => Paper4x4::equations().to_string(),
            Vehicle::Paper6x6(_) => Paper6x6::equations().to_string(),
            Vehicle::Paper8x8(_) => Paper8x8::equations().to_string(),
            Vehicle::Runtime(m) => m.equations(),
        }
    }

    /// Number of axles.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Vehicle::preset("4x4").unwrap().axles(), 2);
    /// ```
    pub fn axles(&self) -> usize {
        self.positions().len()
    }

    /// Axle positions, m from the centre of gravity, front positive, strictly decreasing.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Vehicle::preset("8x8").unwrap().positions()[1], 0.79);
    /// ```
    pub fn positions(&self) -> &[f64] {
        crate::with_vehicle!(self, m => m.positions())
    }
}

/// A [`Vehicle`] is itself a [`Model`], with `Vec` states, for code that gains nothing from
/// being compiled once per layout: a modal analysis, an optimiser's outer loop, a report. Each
/// right-hand side is the held model's own (a generated one borrows the `Vec` as its array), so
/// results are bit for bit those of the held model; what is lost is only the fixed-size
/// unrolling of the integrator's vector arithmetic. Hot loops use
/// [`with_vehicle!`](crate::with_vehicle) instead.
///
/// ```
/// use halfcar_core::{Channel, SimOptions, Vehicle, record, road::Step, with_vehicle};
/// let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// let opts = SimOptions { speed: 10.0, t_end: 2.0, ..SimOptions::default() };
/// let v = Vehicle::preset("8x8").unwrap();
/// let through_enum = record(&v, &road, &opts).unwrap();
/// let direct = with_vehicle!(&v, m => record(m, &road, &opts)).unwrap();
/// assert_eq!(through_enum.channel(Channel::Bounce).unwrap(), direct.channel(Channel::Bounce).unwrap());
/// assert_eq!(through_enum.channel(Channel::TyreForce(3)).unwrap(), direct.channel(Channel::TyreForce(3)).unwrap());
/// ```
impl Model for Vehicle {
    type State = Vec<f64>;
    type Wheels<T: Copy + Default + Debug + Send + Sync + 'static> = Vec<T>;

    fn positions(&self) -> &[f64] {
        crate::with_vehicle!(self, m => m.positions())
    }

    fn params(&self) -> Params {
        crate::with_vehicle!(self, m => m.params())
    }

    fn set_params(&mut self, params: &Params) -> Result<(), LayoutError> {
        match self {
            Vehicle::Paper4x4(m) => m.set_params(params),
            Vehicle::Paper6x6(m) => m.set_params(params),
            Vehicle::Paper8x8(m) => m.set_params(params),
            Vehicle::Runtime(m) => m.set_params(params),
        }
    }

    fn tyre_stiffness(&self) -> &[f64] {
        crate::with_vehicle!(self, m => m.tyre_stiffness())
    }

    fn contact(&self) -> Contact {
        crate::with_vehicle!(self, m => m.contact())
    }

    fn set_contact(&mut self, contact: Contact) {
        match self {
            Vehicle::Paper4x4(m) => m.set_contact(contact),
            Vehicle::Paper6x6(m) => m.set_contact(contact),
            Vehicle::Paper8x8(m) => m.set_contact(contact),
            Vehicle::Runtime(m) => m.set_contact(contact),
        }
    }

    fn tyre_floor(&self) -> &[f64] {
        crate::with_vehicle!(self, m => m.tyre_floor())
    }

    fn zero_state(&self) -> Vec<f64> {
        vec![0.0; crate::model::states(self.axles())]
    }

    fn zero_wheels<T: Copy + Default + Debug + Send + Sync + 'static>(&self) -> Vec<T> {
        vec![T::default(); self.axles()]
    }

    #[inline]
    fn derivative(&self, x: &Vec<f64>, road: &Vec<f64>, dx: &mut Vec<f64>) {
        // The lengths are the model's own (the integrators allocate through `zero_state`), so a
        // failed conversion is a broken invariant, not an input error.
        fn fixed<const N: usize>(v: &[f64]) -> &[f64; N] {
            v.try_into().expect("state length matches the layout")
        }
        fn fixed_mut<const N: usize>(v: &mut [f64]) -> &mut [f64; N] {
            v.try_into().expect("state length matches the layout")
        }
        match self {
            Vehicle::Paper4x4(m) => m.derivative(fixed(x), fixed(road), fixed_mut(dx)),
            Vehicle::Paper6x6(m) => m.derivative(fixed(x), fixed(road), fixed_mut(dx)),
            Vehicle::Paper8x8(m) => m.derivative(fixed(x), fixed(road), fixed_mut(dx)),
            Vehicle::Runtime(m) => m.derivative(x, road, dx),
        }
    }
}

/// The held model's matrices: a vehicle is as linear as every model it can hold.
impl LinearModel for Vehicle {
    fn matrices(&self) -> SystemMatrices {
        crate::with_vehicle!(self, m => m.matrices())
    }
}

/// Runs `body` with `m` bound to a reference to the concrete model inside a [`Vehicle`], so that
/// generic code (`fn f<M: Model>(m: &M)`) runs on whichever model the vehicle holds, monomorphised
/// for each.
///
/// `vehicle` may be a `Vehicle` or a reference to one; it is matched by reference, so it is not
/// moved.
///
/// ```
/// use halfcar_core::{Model, Vehicle, with_vehicle};
/// fn states<M: Model>(m: &M) -> usize {
///     m.zero_state().as_ref().len()
/// }
/// let generated = Vehicle::preset("8x8").unwrap();
/// let runtime = Vehicle::runtime_preset("8x8").unwrap();
/// assert_eq!(with_vehicle!(&generated, m => states(m)), 12);
/// assert_eq!(with_vehicle!(runtime, m => states(m)), 12);
/// assert_eq!(generated.axles(), 4); // not moved
/// ```
#[macro_export]
macro_rules! with_vehicle {
    ($vehicle:expr, $m:ident => $body:expr) => {
        match &$vehicle {
            $crate::presets::Vehicle::Paper4x4($m) => $body,
            $crate::presets::Vehicle::Paper6x6($m) => $body,
            $crate::presets::Vehicle::Paper8x8($m) => $body,
            $crate::presets::Vehicle::Runtime($m) => $body,
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_and_runtime_presets_hold_the_same_layout_and_parameters() {
        for layout in PaperLayout::ALL {
            let name = layout.name();
            let generated = Vehicle::preset(name).unwrap();
            let runtime = Vehicle::runtime_preset(name).unwrap();
            assert_eq!(generated.positions(), layout.positions(), "{name}");
            assert_eq!(generated.positions(), runtime.positions(), "{name}");
            let params = |v: &Vehicle| with_vehicle!(v, m => m.params());
            assert_eq!(params(&generated), params(&runtime), "{name}");
            assert_eq!(params(&generated), crate::Params::paper(generated.axles()));
            assert_eq!(name.parse::<PaperLayout>(), Ok(layout));
            assert_eq!(layout.to_string(), name);
            assert_eq!(PaperLayout::ALL[layout.index()], layout);
        }
        assert!("4X4".parse::<PaperLayout>().is_err() && "".parse::<PaperLayout>().is_err());
        assert!(Vehicle::runtime_preset("2x2").is_none());
    }

    #[test]
    fn a_vehicle_as_a_model_gives_the_held_models_numbers_bit_for_bit() {
        use crate::integrate::{Method, SimOptions, record};
        use crate::road::{HalfSineBump, Step};
        let bump = HalfSineBump::builder()
            .height(0.08)
            .length(1.5)
            .at_distance(5.0)
            .unwrap();
        let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
        let mut vehicles: Vec<Vehicle> = PaperLayout::ALL
            .into_iter()
            .flat_map(|l| [l.vehicle(), Vehicle::Runtime(l.runtime())])
            .collect();
        let mut firm = Vehicle::preset("8x8").unwrap();
        firm.set_damping(&[41e3, 33e3, 27e3, 19e3]).unwrap();
        vehicles.push(firm);
        for v in &vehicles {
            for method in [Method::Rk4, Method::Dopri5, Method::Exact] {
                let opts = SimOptions {
                    speed: 10.0,
                    t_end: 2.0,
                    method,
                    ..SimOptions::default()
                };
                let (through_enum, direct) = if method == Method::Exact {
                    (
                        record(v, &step, &opts),
                        with_vehicle!(v, m => record(m, &step, &opts)),
                    )
                } else {
                    (
                        record(v, &bump, &opts),
                        with_vehicle!(v, m => record(m, &bump, &opts)),
                    )
                };
                let (a, b) = (through_enum.unwrap(), direct.unwrap());
                assert_eq!(a.names(), b.names());
                for c in a.channels() {
                    let (x, y) = (a.channel(c).unwrap(), b.channel(c).unwrap());
                    let same = x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits());
                    assert!(same && x.len() == y.len(), "{v:?} {method:?} {c}");
                }
            }
        }
    }
}
