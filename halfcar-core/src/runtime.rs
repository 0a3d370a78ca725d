//! A model of any number of axles, built at run time (from a TOML file, a flag, a sweep).

use crate::error::LayoutError;
use crate::model::{Model, check_layout, states};
use crate::params::Params;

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
}

impl RuntimeModel {
    /// A model with axles at `positions` (m from the centre of gravity, front positive, strictly
    /// decreasing) and parameters `params`, both validated.
    pub fn new(positions: Vec<f64>, params: Params) -> Result<Self, LayoutError> {
        check_layout(&positions)?;
        let mut model = RuntimeModel {
            inv_mw: Vec::new(),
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
        Ok(())
    }

    fn tyre_stiffness(&self) -> &[f64] {
        &self.params.kw
    }

    fn zero_state(&self) -> Vec<f64> {
        vec![0.0; states(self.positions.len())]
    }

    fn zero_wheels<T: Copy + Default + core::fmt::Debug + Send + Sync + 'static>(&self) -> Vec<T> {
        vec![T::default(); self.positions.len()]
    }

    fn derivative(&self, x: &Vec<f64>, road: &Vec<f64>, dx: &mut Vec<f64>) {
        let n = self.positions.len();
        let p = &self.params;
        let (q, v) = x.split_at(n + 2);
        let (dq, dv) = dx.split_at_mut(n + 2);
        dq.copy_from_slice(v);
        let (mut force, mut moment) = (0.0, 0.0);
        for (i, &l) in self.positions.iter().enumerate() {
            // Suspension force on the hull, up positive: spring and damper on the deflection.
            let f = p.kb[i] * (q[0] + l * q[1] - q[2 + i]) + p.cb[i] * (v[0] + l * v[1] - v[2 + i]);
            force += f;
            moment += l * f;
            dv[2 + i] = (f - p.kw[i] * (q[2 + i] - road[i])) * self.inv_mw[i];
        }
        dv[0] = -force / p.mb;
        dv[1] = -moment / p.iy;
    }
}
