//! The one trait that generated and runtime models share, and the layout of their state vector.
//!
//! State vector of an N-axle model, `2 (N + 2)` entries, SI units:
//!
//! | index | quantity | unit |
//! |---|---|---|
//! | 0 | hull bounce `Zb`, up positive | m |
//! | 1 | hull pitch `θ`, nose up positive | rad |
//! | 2 .. 2+N | wheel displacement `Zw_i`, up positive | m |
//! | N+2 | bounce velocity | m/s |
//! | N+3 | pitch rate | rad/s |
//! | N+4 .. 2N+4 | wheel velocities | m/s |
//!
//! Displacements are measured from static equilibrium (gravity excluded), so the zero state is the
//! paper's initial condition.

use core::fmt::Debug;
use core::ops::Mul;

use crate::Channel;
use crate::error::{LayoutError, ParamError};
use crate::lanes::{Lane, Lanes};
use crate::matrices::SystemMatrices;
use crate::nonlinear::Contact;
use crate::params::Params;

pub use crate::limits::MAX_AXLES;

/// Number of mechanical degrees of freedom of an N-axle half-car: bounce, pitch and N wheels.
///
/// ```
/// assert_eq!(halfcar_core::dofs(4), 6);
/// ```
pub const fn dofs(axles: usize) -> usize {
    axles + 2
}

/// Length of the state vector of an N-axle half-car: positions, then velocities.
///
/// ```
/// assert_eq!(halfcar_core::states(4), 12);
/// ```
pub const fn states(axles: usize) -> usize {
    2 * dofs(axles)
}

/// A half-car model: its axle layout, parameters and equations of motion `ẋ = f(x, z_r)`.
///
/// Implemented by the types that [`halfcar!`](crate::halfcar) generates (fixed arrays, unrolled
/// equations) and by [`RuntimeModel`](crate::RuntimeModel) (any N, loops). Integrators, roads and
/// outputs are written once against this trait.
///
/// ```
/// use halfcar_core::{Model, RuntimeModel};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let x = car.zero_state();
/// let mut dx = car.zero_state();
/// let road = car.zero_wheels::<f64>();
/// car.derivative(&x, &road, &mut dx);
/// assert!(dx.iter().all(|&d| d == 0.0)); // equilibrium
/// ```
pub trait Model: Clone + Debug + Send + Sync {
    /// State vector storage: `[f64; 2(N+2)]` for generated models, `Vec<f64>` for the runtime one.
    type State: AsRef<[f64]> + AsMut<[f64]> + Clone + Debug + Send + Sync;
    /// One value per wheel: `[T; N]` or `Vec<T>`.
    type Wheels<T: Copy + Default + Debug + Send + Sync + 'static>: AsRef<[T]>
        + AsMut<[T]>
        + Clone
        + Debug
        + Send
        + Sync;

    /// Axle positions, m from the centre of gravity, front positive, strictly decreasing.
    fn positions(&self) -> &[f64];

    /// Number of axles.
    fn axles(&self) -> usize {
        self.positions().len()
    }

    /// A copy of the parameters.
    fn params(&self) -> Params;

    /// Replaces the parameters after checking them (and their number of axles).
    fn set_params(&mut self, params: &Params) -> Result<(), LayoutError>;

    /// Replaces the damping coefficients, N·s/m, one per axle.
    fn set_damping(&mut self, cb: &[f64]) -> Result<(), LayoutError> {
        let mut p = self.params();
        if cb.len() != p.axles() {
            return Err(ParamError::Length {
                field: "cb",
                expected: p.axles(),
                found: cb.len(),
            }
            .into());
        }
        p.cb.copy_from_slice(cb);
        self.set_params(&p)
    }

    /// Tyre stiffness per axle, N/m (for the tyre-force outputs).
    fn tyre_stiffness(&self) -> &[f64];

    /// The tyre contact law `derivative` evaluates ([`Contact::Unilateral`] unless set).
    fn contact(&self) -> Contact;

    /// Sets the tyre contact law. [`simulate`](crate::simulate) sets the one its options name.
    fn set_contact(&mut self, contact: Contact);

    /// Floor of each tyre's force change, N, per axle: `-P_i` (the static load) under
    /// unilateral contact, `-inf` under linear contact (for the tyre-force outputs).
    fn tyre_floor(&self) -> &[f64];

    /// A zero state: static equilibrium.
    fn zero_state(&self) -> Self::State;

    /// A per-wheel buffer of `T::default()`.
    fn zero_wheels<T: Copy + Default + Debug + Send + Sync + 'static>(&self) -> Self::Wheels<T>;

    /// The equations of motion: writes `ẋ` for state `x` and road heights `road` (m, one per
    /// wheel, under that wheel now: the effective profile its tyre meets, see
    /// [`crate::nonlinear`]), with the model's nonlinear elements and [`Model::contact`].
    fn derivative(&self, x: &Self::State, road: &Self::Wheels<f64>, dx: &mut Self::State);
}

/// A model whose state is the `[q, q̇]` of its matrices: `derivative` evaluates
/// `ẋ = A x + B z_r` with `A`, `B` the [`SystemMatrices::state_space`] of
/// [`LinearModel::matrices`]. What the exact (matrix-exponential) method and the modal analyses
/// need. The generated models and [`RuntimeModel`](crate::RuntimeModel) are linear models; a
/// model with more state than its matrices describe (the sensitivity system of
/// [`Sensitivity`](crate::sensitivity::Sensitivity)) is not, so [`simulate`](crate::simulate),
/// which offers the exact method, does not take it (it runs through
/// [`simulate_explicit`](crate::integrate::simulate_explicit)).
///
/// ```
/// use halfcar_core::{LinearModel, Paper4x4};
/// let m = Paper4x4::paper().matrices();
/// assert_eq!(m.mass[(0, 0)], 11_000.0); // the hull's mass, kg
/// let (a, b) = m.state_space();
/// assert_eq!((a.nrows(), b.ncols()), (8, 2)); // [q, q̇] of 4 DOFs, 2 wheels
/// ```
pub trait LinearModel: Model {
    /// Mass, damping, stiffness and road-input matrices of `M q̈ + C q̇ + K q = B z_r`, over the
    /// model's `q`. Implementations keep the provided one (assembled from
    /// [`Model::positions`] and [`Model::params`], as the options' checks assemble them).
    fn matrices(&self) -> SystemMatrices {
        SystemMatrices::assemble(self.positions(), &self.params())
    }
}

/// A model whose right-hand side runs on any [`Lane`] type, so that
/// [`simulate_lanes`](crate::batch::simulate_lanes) can step `L` vehicles of its layout at once.
/// `halfcar!` implements it (its `Model::derivative` is `lane_derivative::<f64>`: one expansion
/// of the equations serves both), and so does [`RuntimeModel`](crate::RuntimeModel) (its loops,
/// generic over the number type in the same way).
///
/// The lanes of one batch share one axle layout: the coefficients of
/// [`LaneModel::lane_coefficients`] hold every lane's parameters but the positions of the first.
pub trait LaneModel: Model {
    /// The state vector in lanes: `[T; 2(N+2)]` for generated models, `Vec<T>` for the runtime
    /// one.
    type LaneState<T: Lane>: AsRef<[T]> + AsMut<[T]> + Clone + Debug + Send + Sync;
    /// The coefficients the equations read: [`Coefficients<T, N>`](crate::batch::Coefficients)
    /// for generated models.
    type LaneCoefficients<T: Lane>: Clone + Debug + Send + Sync;

    /// The zero (equilibrium) state, in lanes.
    fn lane_zero<T: Lane>(&self) -> Self::LaneState<T>;

    /// The coefficients of `models` side by side, lane `j` from `models[j]`; the layout is that
    /// of `models[0]` (callers check that the others share it).
    fn lane_coefficients<const L: usize>(models: [&Self; L]) -> Self::LaneCoefficients<Lanes<L>>;

    /// The equations of motion: `ẋ` for state `x` and road heights `zr` (m), in lanes.
    fn lane_derivative<T: Lane>(
        c: &Self::LaneCoefficients<T>,
        x: &Self::LaneState<T>,
        zr: &Self::Wheels<T>,
        dx: &mut Self::LaneState<T>,
    ) where
        f64: Mul<T, Output = T>;
}

/// Checks an axle layout: 2 to [`MAX_AXLES`] finite, distinct positions, strictly decreasing.
///
/// ```
/// use halfcar_core::{check_layout, LayoutError};
/// assert!(check_layout(&[2.38, 0.0, -2.38]).is_ok());
/// assert!(matches!(check_layout(&[1.0, 1.0]), Err(LayoutError::Duplicate { index: 1, .. })));
/// ```
pub fn check_layout(positions: &[f64]) -> Result<(), LayoutError> {
    if !(2..=MAX_AXLES).contains(&positions.len()) {
        return Err(LayoutError::Count {
            found: positions.len(),
        });
    }
    for (index, &value) in positions.iter().enumerate() {
        if !value.is_finite() {
            return Err(LayoutError::NonFinite { index, value });
        }
    }
    for index in 1..positions.len() {
        let (previous, value) = (positions[index - 1], positions[index]);
        if value == previous {
            return Err(LayoutError::Duplicate { index, value });
        }
        if value > previous {
            return Err(LayoutError::Unsorted {
                index,
                value,
                previous,
            });
        }
    }
    Ok(())
}

/// Names of the state components in state-vector order: `bounce`, `pitch`, `zw1..`, `bounce_rate`,
/// `pitch_rate`, `vw1..`.
///
/// ```
/// assert_eq!(halfcar_core::state_names(2), ["bounce", "pitch", "zw1", "zw2", "bounce_rate", "pitch_rate", "vw1", "vw2"]);
/// ```
pub fn state_names(axles: usize) -> Vec<String> {
    // The displacements are output channels and keep their names; the rates are `<name>_rate`
    // for the hull and `vw<i>` for the wheels.
    let mut names = vec![Channel::Bounce.name(), Channel::Pitch.name()];
    names.extend((0..axles).map(|i| Channel::Wheel(i).name()));
    names.push(format!("{}_rate", Channel::Bounce));
    names.push(format!("{}_rate", Channel::Pitch));
    names.extend((1..=axles).map(|i| format!("vw{i}")));
    names
}
