//! A model of any number of axles, built at run time (from a TOML file, a flag, a sweep): its
//! equations as loops over the axles, generic over the number type so that one copy serves a
//! single vehicle (`f64`) and batched lanes ([`Lanes<L>`]).

use core::ops::Mul;

use crate::error::LayoutError;
use crate::forces::{Elements, suspension_force, tyre_force};
use crate::lanes::{Lane, Lanes};
use crate::model::{LaneModel, LinearModel, Model, check_layout, states};
use crate::nonlinear::Contact;
use crate::params::Params;
use crate::ride::{GRAVITY, static_loads};

/// An N-axle half-car whose layout is known only at run time: the same equations as the
/// generated models, evaluated with loops over the axles.
///
/// ```
/// use halfcar_core::{Model, Params, RuntimeModel};
/// let car = RuntimeModel::new(vec![2.38, 0.0, -2.38], Params::paper(3)).unwrap();
/// assert_eq!(car.axles(), 3);
/// assert!(RuntimeModel::new(vec![1.0, 2.0], Params::paper(2)).is_err()); // rear ahead of front
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RuntimeModel {
    positions: Vec<f64>,
    params: Params,
    inv_mw: Vec<f64>,
    /// The nonlinear elements per axle, resolved (absent ones neutral).
    elements: Vec<Elements<f64>>,
    static_load: Vec<f64>,
    tyre_floor: Vec<f64>,
    contact: Contact,
    /// No axle has a stop or rebound damping of its own: the linear suspension forces.
    plain: bool,
}

impl RuntimeModel {
    /// A model with axles at `positions` (m from the centre of gravity, front positive, strictly
    /// decreasing) and parameters `params`, both validated.
    pub fn new(positions: Vec<f64>, params: Params) -> Result<Self, LayoutError> {
        check_layout(&positions)?;
        let mut model = RuntimeModel {
            inv_mw: Vec::new(),
            elements: Vec::new(),
            static_load: Vec::new(),
            tyre_floor: Vec::new(),
            contact: Contact::Unilateral,
            plain: true,
            positions,
            params: Params::paper(0),
        };
        model.set_params(&params)?;
        Ok(model)
    }

    /// Table 1 of the paper on the axles at `positions`.
    ///
    /// ```
    /// let car = halfcar_core::RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    /// assert_eq!(halfcar_core::Model::params(&car).mb, 11_000.0);
    /// ```
    pub fn paper(positions: &[f64]) -> Result<Self, LayoutError> {
        Self::new(positions.to_vec(), Params::paper(positions.len()))
    }

    /// The equations of motion that `derivative` evaluates, as text (axles 1-based): the text
    /// the generated model of the same layout returns from its `equations()`, from the same
    /// renderer ([`crate::equations::System::text`]).
    ///
    /// ```
    /// use halfcar_core::{Paper6x6, RuntimeModel};
    /// let car = RuntimeModel::paper(&Paper6x6::POSITIONS).unwrap();
    /// assert_eq!(car.equations(), Paper6x6::equations());
    /// assert!(car.equations().contains("F2 = Kb2·(Zb − Zw2) + Cb2·(Zb' − Zw2')"));
    /// ```
    pub fn equations(&self) -> String {
        crate::equations::System::new(&self.positions).text()
    }
}

impl Model for RuntimeModel {
    type State = Vec<f64>;
    type Wheels<T: Copy + Default + core::fmt::Debug + Send + Sync + 'static> = Vec<T>;

    fn positions(&self) -> &[f64] {
        &self.positions
    }

    fn params(&self) -> Params {
        self.params.clone()
    }

    fn set_params(&mut self, params: &Params) -> Result<(), LayoutError> {
        if params.axles() != self.positions.len() {
            return Err(LayoutError::ParamsMismatch {
                axles: self.positions.len(),
                params: params.axles(),
            });
        }
        params.validate()?;
        self.params = params.clone();
        self.inv_mw = params.mw.iter().map(|m| 1.0 / m).collect();
        self.elements = (0..params.axles())
            .map(|i| {
                let e = params.nonlinear.axle(i, params.cb[i]);
                Elements {
                    cb_extra: e.cb_rebound - params.cb[i],
                    bump: (e.bump_gap, e.bump_k),
                    rebound: (e.rebound_gap, e.rebound_k),
                }
            })
            .collect();
        self.plain = params.nonlinear.suspension_is_linear();
        self.static_load = static_loads(&self.positions, params, GRAVITY);
        self.set_contact(self.contact);
        Ok(())
    }

    fn tyre_stiffness(&self) -> &[f64] {
        &self.params.kw
    }

    fn contact(&self) -> Contact {
        self.contact
    }

    fn set_contact(&mut self, contact: Contact) {
        self.contact = contact;
        self.tyre_floor = match contact {
            Contact::Unilateral => self.static_load.iter().map(|p| -p).collect(),
            Contact::Linear => vec![f64::NEG_INFINITY; self.positions.len()],
        };
    }

    fn tyre_floor(&self) -> &[f64] {
        &self.tyre_floor
    }

    fn zero_state(&self) -> Vec<f64> {
        vec![0.0; states(self.positions.len())]
    }

    fn zero_wheels<T: Copy + Default + core::fmt::Debug + Send + Sync + 'static>(&self) -> Vec<T> {
        vec![T::default(); self.positions.len()]
    }

    fn derivative(&self, x: &Vec<f64>, road: &Vec<f64>, dx: &mut Vec<f64>) {
        let p = &self.params;
        let c = Parts {
            positions: &self.positions,
            kb: &p.kb,
            cb: &p.cb,
            kw: &p.kw,
            inv_mw: &self.inv_mw,
            elements: &self.elements,
            tyre_floor: &self.tyre_floor,
            plain: self.plain,
            mb: p.mb,
            iy: p.iy,
        };
        c.derivative(x, road, dx);
    }
}

impl LinearModel for RuntimeModel {}

/// What the runtime equations read, borrowed: the model's own values (`f64`) or a batch's
/// [`RuntimeCoefficients`] (lanes).
struct Parts<'a, T> {
    positions: &'a [f64],
    kb: &'a [T],
    cb: &'a [T],
    kw: &'a [T],
    inv_mw: &'a [T],
    elements: &'a [Elements<T>],
    tyre_floor: &'a [T],
    /// No stop and no rebound damping of its own on any axle: the linear suspension.
    plain: bool,
    mb: T,
    iy: T,
}

impl<T: Lane> Parts<'_, T>
where
    f64: Mul<T, Output = T>,
{
    /// The equations of motion over slices. For `f64` these are the operations, in the order,
    /// that this model has always evaluated (divisions by `mb` and `iy`, not products with
    /// reciprocals), so its numbers are those of earlier releases to the bit.
    #[inline(always)]
    fn derivative(&self, x: &[T], road: &[T], dx: &mut [T]) {
        let n = self.positions.len();
        let (q, v) = x.split_at(n + 2);
        let (dq, dv) = dx.split_at_mut(n + 2);
        dq.copy_from_slice(v);
        let (mut force, mut moment) = (T::default(), T::default());
        for (i, &l) in self.positions.iter().enumerate() {
            // Suspension force on the hull, up positive: spring and damper on the deflection
            // (and, where there are any, the stops and the rebound damping).
            let (defl, rate) = (q[0] + l * q[1] - q[2 + i], v[0] + l * v[1] - v[2 + i]);
            let f = if self.plain {
                self.kb[i] * defl + self.cb[i] * rate
            } else {
                suspension_force(self.kb[i], self.cb[i], &self.elements[i], defl, rate)
            };
            force = force + f;
            moment = moment + l * f;
            let tyre = tyre_force(self.kw[i], road[i], q[2 + i], self.tyre_floor[i]);
            dv[2 + i] = (f + tyre) * self.inv_mw[i];
        }
        dv[0] = -force / self.mb;
        dv[1] = -moment / self.iy;
    }
}

/// The coefficients of a batch of [`RuntimeModel`]s, lane `j` of each value from vehicle `j`, on
/// the layout they share.
#[derive(Clone, Debug)]
pub struct RuntimeCoefficients<T> {
    positions: Vec<f64>,
    kb: Vec<T>,
    cb: Vec<T>,
    kw: Vec<T>,
    inv_mw: Vec<T>,
    elements: Vec<Elements<T>>,
    tyre_floor: Vec<T>,
    plain: bool,
    mb: T,
    iy: T,
}

impl<T: Lane> RuntimeCoefficients<T> {
    #[inline(always)]
    fn parts(&self) -> Parts<'_, T> {
        Parts {
            positions: &self.positions,
            kb: &self.kb,
            cb: &self.cb,
            kw: &self.kw,
            inv_mw: &self.inv_mw,
            elements: &self.elements,
            tyre_floor: &self.tyre_floor,
            plain: self.plain,
            mb: self.mb,
            iy: self.iy,
        }
    }
}

/// Batched lanes of a runtime layout: [`simulate_lanes`](crate::batch::simulate_lanes) takes
/// `RuntimeModel`s as it takes generated ones (all lanes of one batch on one layout).
///
/// ```
/// use halfcar_core::batch::{LanePeaks, Scenario, simulate_lanes};
/// use halfcar_core::{RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
/// let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
/// let lanes = [8.0, 16.0].map(|speed| Scenario { model: &car, road: &road, speed });
/// let mut peaks = LanePeaks::default();
/// simulate_lanes(lanes, &SimOptions { t_end: 4.0, ..SimOptions::default() }, &mut peaks).unwrap();
/// assert!(peaks.max_bounce.0.iter().all(|&b| b > 0.1));
/// ```
impl LaneModel for RuntimeModel {
    type LaneState<T: Lane> = Vec<T>;
    type LaneCoefficients<T: Lane> = RuntimeCoefficients<T>;

    fn lane_zero<T: Lane>(&self) -> Vec<T> {
        vec![T::default(); states(self.positions.len())]
    }

    fn lane_coefficients<const L: usize>(models: [&Self; L]) -> RuntimeCoefficients<Lanes<L>> {
        let n = models[0].positions.len();
        let per_axle = |get: fn(&RuntimeModel) -> &[f64]| -> Vec<Lanes<L>> {
            (0..n).map(|i| Lanes(models.map(|m| get(m)[i]))).collect()
        };
        RuntimeCoefficients {
            positions: models[0].positions.clone(),
            kb: per_axle(|m| &m.params.kb),
            cb: per_axle(|m| &m.params.cb),
            kw: per_axle(|m| &m.params.kw),
            inv_mw: per_axle(|m| &m.inv_mw),
            elements: (0..n)
                .map(|i| {
                    let lane =
                        |get: fn(&Elements<f64>) -> f64| Lanes(models.map(|m| get(&m.elements[i])));
                    Elements {
                        cb_extra: lane(|e| e.cb_extra),
                        bump: (lane(|e| e.bump.0), lane(|e| e.bump.1)),
                        rebound: (lane(|e| e.rebound.0), lane(|e| e.rebound.1)),
                    }
                })
                .collect(),
            tyre_floor: per_axle(|m| &m.tyre_floor),
            plain: models.iter().all(|m| m.plain),
            mb: Lanes(models.map(|m| m.params.mb)),
            iy: Lanes(models.map(|m| m.params.iy)),
        }
    }

    #[inline(always)]
    fn lane_derivative<T: Lane>(
        c: &RuntimeCoefficients<T>,
        x: &Vec<T>,
        zr: &Vec<T>,
        dx: &mut Vec<T>,
    ) where
        f64: Mul<T, Output = T>,
    {
        c.parts().derivative(x, zr, dx);
    }
}
