//! A model behind one virtual call per right-hand side, for the integrators whose cost is not
//! the right-hand side: the exact method spends its time in matrix exponentials and products,
//! so compiling it once (for [`Erased`]) rather than once per generated layout saves a user's
//! crate the code of a whole integrator per `halfcar!` vehicle, and changes no bit of the
//! result (the right-hand side called is the model's own).

use core::fmt;

use crate::error::LayoutError;
use crate::matrices::SystemMatrices;
use crate::model::{LinearModel, Model};
use crate::nonlinear::Contact;
use crate::params::Params;

/// What the exact method needs of a model, over slices (object safe).
pub(crate) trait SliceModel: Sync {
    fn slice_positions(&self) -> &[f64];
    fn slice_params(&self) -> Params;
    fn slice_tyre_stiffness(&self) -> &[f64];
    fn slice_contact(&self) -> Contact;
    fn slice_tyre_floor(&self) -> &[f64];
    fn slice_matrices(&self) -> SystemMatrices;
    /// `dx = ẋ(x, road)`, through the model's own `derivative`.
    fn slice_derivative(&self, x: &[f64], road: &[f64], dx: &mut [f64]);
}

impl<M: LinearModel> SliceModel for M {
    fn slice_positions(&self) -> &[f64] {
        self.positions()
    }

    fn slice_params(&self) -> Params {
        self.params()
    }

    fn slice_tyre_stiffness(&self) -> &[f64] {
        self.tyre_stiffness()
    }

    fn slice_contact(&self) -> Contact {
        self.contact()
    }

    fn slice_tyre_floor(&self) -> &[f64] {
        self.tyre_floor()
    }

    fn slice_matrices(&self) -> SystemMatrices {
        self.matrices()
    }

    fn slice_derivative(&self, x: &[f64], road: &[f64], dx: &mut [f64]) {
        let mut state = self.zero_state();
        state.as_mut().copy_from_slice(x);
        let mut wheels = self.zero_wheels();
        wheels.as_mut().copy_from_slice(road);
        let mut rate = self.zero_state();
        self.derivative(&state, &wheels, &mut rate);
        dx.copy_from_slice(rate.as_ref());
    }
}

/// A read-only view of a model as `Vec` states.
#[derive(Clone, Copy)]
pub(crate) struct Erased<'a>(pub &'a dyn SliceModel);

impl fmt::Debug for Erased<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Erased")
            .field("positions", &self.0.slice_positions())
            .finish()
    }
}

impl Model for Erased<'_> {
    type State = Vec<f64>;
    type Wheels<T: Copy + Default + fmt::Debug + Send + Sync + 'static> = Vec<T>;

    fn positions(&self) -> &[f64] {
        self.0.slice_positions()
    }

    fn params(&self) -> Params {
        self.0.slice_params()
    }

    /// A view does not change the model it shows; nothing inside a run sets parameters.
    fn set_params(&mut self, params: &Params) -> Result<(), LayoutError> {
        Err(LayoutError::ParamsMismatch {
            axles: self.axles(),
            params: params.axles(),
        })
    }

    fn tyre_stiffness(&self) -> &[f64] {
        self.0.slice_tyre_stiffness()
    }

    fn contact(&self) -> Contact {
        self.0.slice_contact()
    }

    /// A view does not change the model it shows: [`simulate`](crate::simulate) sets the
    /// contact on the model before it makes the view.
    fn set_contact(&mut self, _contact: Contact) {}

    fn tyre_floor(&self) -> &[f64] {
        self.0.slice_tyre_floor()
    }

    fn zero_state(&self) -> Vec<f64> {
        vec![0.0; crate::model::states(self.axles())]
    }

    fn zero_wheels<T: Copy + Default + fmt::Debug + Send + Sync + 'static>(&self) -> Vec<T> {
        vec![T::default(); self.axles()]
    }

    fn derivative(&self, x: &Vec<f64>, road: &Vec<f64>, dx: &mut Vec<f64>) {
        self.0.slice_derivative(x, road, dx);
    }
}

impl LinearModel for Erased<'_> {
    fn matrices(&self) -> SystemMatrices {
        self.0.slice_matrices()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::drive::Drive;
    use crate::{Observer, Paper8x8, Response, SimOptions, integrate::Method, record, road::Ramp};

    #[test]
    fn the_view_gives_the_models_own_bits() {
        let car = Paper8x8::paper();
        let view = Erased(&car);
        let x: Vec<f64> = (0..12).map(|i| 1e-2 * (i as f64 - 5.0)).collect();
        let road = vec![0.01, 0.02, -0.03, 0.04];
        let mut dx = vec![0.0; 12];
        view.derivative(&x, &road, &mut dx);
        let mut want = [0.0; 12];
        car.derivative(
            &x.clone().try_into().unwrap(),
            &[0.01, 0.02, -0.03, 0.04],
            &mut want,
        );
        assert_eq!(dx, want.to_vec());
        assert_eq!(view.matrices(), car.matrices());
        // And a whole exact run through `simulate` (which takes the view) is the run of the
        // exact integrator on the generated model itself.
        let opts = SimOptions {
            speed: 10.0,
            t_end: 2.0,
            method: Method::Exact,
            ..SimOptions::default()
        };
        let road = Ramp::builder()
            .height(0.1)
            .length(5.0)
            .at_distance(2.0)
            .unwrap();
        let through_view: Response = record(&car, &road, &opts).unwrap();
        let mut direct = Response::new(car.axles());
        crate::integrate::exact::run(&mut Drive::new(&car, &road, &opts), &mut direct).unwrap();
        direct.finish();
        assert_eq!(through_view, direct);
    }
}
