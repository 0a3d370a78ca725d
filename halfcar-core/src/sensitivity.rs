//! Forward sensitivities of the response to the damping coefficients, as a [`Model`] of its own.
//!
//! The equations of motion are linear, `ẋ = A(c) x + B z_r`, and only the damping rows of `A`
//! depend on the damping coefficients `c`. The sensitivity `s_j = ∂x/∂c_j` therefore obeys another
//! linear system, driven by the state itself:
//!
//! ```text
//! ṡ_j = A s_j + (∂A/∂c_j) x,      s_j(0) = 0
//! ```
//!
//! where `(∂A/∂c_j) x` touches only the velocity equations, through the relative velocity of the
//! damper, `δ_i = Zb' + l_i θ' - Zw_i'`: hull `-δ_i / mb`, pitch `-l_i δ_i / Iy`, wheel
//! `+δ_i / mw_i`. A parameter may tie several axles (a group): its sensitivity is the sum over them.
//!
//! [`Sensitivity`] integrates the augmented state `[x, s_1 .. s_m]` with the very integrators of
//! [`simulate_explicit`](crate::integrate::simulate_explicit), reusing the base model's `derivative` (with zero road) for each
//! `A s_j`. Since the state comes first, every [`Observer`](crate::Observer) written for the base
//! model (peaks, records) reads the same values from the wrapper; [`Sensitivity::derivative_sample`]
//! gives the sensitivities of every output channel through the same [`Sample`] methods.
//!
//! Because the integrator steps the augmented system as one, the sensitivities are the exact
//! derivatives of the *discrete* (sampled) solution: for Runge-Kutta methods, differentiating the
//! scheme and applying it to the sensitivity equations give the same numbers.

use core::fmt::Debug;

use crate::error::{LayoutError, ParamError};
use crate::model::{Model, states};
use crate::nonlinear::{Contact, Nonlinear};
use crate::params::Params;
use crate::response::Sample;

/// The state of a [`Sensitivity`] model: `[x, s_1, .., s_m]`, each block in the base model's
/// layout (see [`crate::model`]), plus two scratch states of the base model that the derivative
/// works in (so that evaluating it allocates nothing and needs no lock).
///
/// Only `values` is the state; the scratch is not part of it, and `as_ref` shows `values` alone.
#[derive(Clone, Debug)]
pub struct AugmentedState<S> {
    values: Vec<f64>,
    scratch: [S; 2],
}

impl<S> AsRef<[f64]> for AugmentedState<S> {
    fn as_ref(&self) -> &[f64] {
        &self.values
    }
}

impl<S> AsMut<[f64]> for AugmentedState<S> {
    fn as_mut(&mut self) -> &mut [f64] {
        &mut self.values
    }
}

/// A groups list that does not partition (part of) the axles.
#[derive(Clone, Debug, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum GroupError {
    /// No parameter at all.
    #[error("groups: none given: allowed is at least one group of axles")]
    Empty,
    /// A group without axles.
    #[error("group {}: no axles: allowed is at least one axle per group", group + 1)]
    EmptyGroup {
        /// 0-based group.
        group: usize,
    },
    /// An axle index past the last axle.
    #[error("group {}: axle {} does not exist: allowed is 1 to {axles}", group + 1, axle + 1)]
    NoSuchAxle {
        /// 0-based group.
        group: usize,
        /// 0-based axle.
        axle: usize,
        /// Number of axles.
        axles: usize,
    },
    /// One axle in two groups (or twice in one).
    #[error("axle {} is in more than one group: allowed is each axle at most once", axle + 1)]
    Repeated {
        /// 0-based axle.
        axle: usize,
    },
}

/// A model `M` augmented with the sensitivities of its state to `m` damping parameters.
///
/// Parameter `j` is the common damping coefficient (N·s/m) of the axles in `groups()[j]`; the
/// sensitivity block `s_j` is in (state unit)/(N·s/m). The base model must be linear in its state
/// and road, as every half-car is.
///
/// What the [`Model`] methods mean here:
/// - `positions`, `params`, `set_params`, `tyre_stiffness`, `zero_wheels`: those of the base.
/// - `derivative`: of the augmented state, road acting on `x` only.
///
/// It is not a [`LinearModel`](crate::LinearModel): its state is longer than the `[q, q̇]` of any
/// [`SystemMatrices`](crate::SystemMatrices), and no ordering of `[x, s_1 ..]` that keeps `x` first matches that layout,
/// so the exact method cannot serve it and [`simulate`](crate::simulate) does not take it.
/// Integrate it with [`simulate_explicit`](crate::integrate::simulate_explicit) by
/// [`Method::Rk4`](crate::Method::Rk4) or [`Method::Dopri5`](crate::Method::Dopri5). The options'
/// checks read the base's positions and parameters: the augmented state matrix is block
/// lower-triangular with the base `A` in every diagonal block, so it has the base's eigenvalues,
/// and the base's [`SystemMatrices::rk4_stability_limit`](crate::SystemMatrices::rk4_stability_limit) is the wrapper's too (an eigen-solve of
/// the augmented matrix, with its repeated eigenvalues, would only blur it).
///
/// ```compile_fail,E0277
/// # use halfcar_core::{sensitivity::Sensitivity, simulate, Metrics, RuntimeModel, SimOptions, road::Step};
/// let sens = Sensitivity::per_axle(RuntimeModel::paper(&[2.38, -2.38]).unwrap());
/// // error[E0277]: the trait bound `Sensitivity<RuntimeModel>: LinearModel` is not satisfied
/// simulate(&sens, &Step::builder().height(0.1).at_distance(10.0).unwrap(), &SimOptions::default(), &mut Metrics::default());
/// ```
///
/// ```
/// use halfcar_core::sensitivity::Sensitivity;
/// use halfcar_core::{integrate::simulate_explicit, from_kmh, Observer, RuntimeModel, Sample, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let sens = Sensitivity::per_axle(car); // one parameter per axle
/// let v = from_kmh(40.0);
/// struct Last(f64, f64);
/// impl Observer for Last {
///     fn observe(&mut self, s: &Sample<'_>) {
///         self.0 = s.bounce();
///         self.1 = s.state[8]; // ∂bounce/∂cb_1: first entry of block s_1
///     }
/// }
/// let mut last = Last(0.0, 0.0);
/// let opts = SimOptions { speed: v, t_end: 2.0, ..Default::default() };
/// simulate_explicit(&sens, &Step::builder().height(0.1).at_time(1.0, v).unwrap(), &opts, &mut last).unwrap();
/// assert!(last.0 > 0.05 && last.1.abs() < 1e-4);
/// ```
#[derive(Clone, Debug)]
pub struct Sensitivity<M: Model> {
    base: M,
    groups: Vec<Vec<usize>>,
    /// Length of one block, `2 (N + 2)`.
    block: usize,
    zero_road: M::Wheels<f64>,
    zeros: Vec<f64>,
    /// No floor on the sensitivities' tyre forces: they are derivatives, not forces.
    no_floor: Vec<f64>,
    inv_mb: f64,
    inv_iy: f64,
    inv_mw: Vec<f64>,
}

impl<M: Model> Sensitivity<M> {
    /// `base` augmented with one parameter per group; `groups[j]` lists the (0-based) axles whose
    /// dampers share parameter `j`. Each axle may appear in at most one group; axles in no group
    /// keep their damping fixed.
    ///
    /// ```
    /// use halfcar_core::{sensitivity::Sensitivity, RuntimeModel};
    /// let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
    /// let s = Sensitivity::new(car.clone(), vec![vec![0, 1], vec![2, 3]]).unwrap();
    /// assert_eq!(s.parameters(), 2);
    /// assert!(Sensitivity::new(car, vec![vec![0], vec![0, 4]]).is_err());
    /// ```
    pub fn new(mut base: M, groups: Vec<Vec<usize>>) -> Result<Self, GroupError> {
        let n = base.axles();
        // The sensitivity equations are those of the linear model: the base is linearised
        // about equilibrium (no stops, a symmetric damper, a tyre that may pull).
        base.set_contact(Contact::Linear);
        let p = base.params();
        if !p.nonlinear.suspension_is_linear() {
            base.set_params(&linearised(&p))
                .expect("the parameters less their nonlinear elements are valid");
        }
        if groups.is_empty() {
            return Err(GroupError::Empty);
        }
        let mut seen = vec![false; n];
        for (group, axles) in groups.iter().enumerate() {
            if axles.is_empty() {
                return Err(GroupError::EmptyGroup { group });
            }
            for &axle in axles {
                if axle >= n {
                    return Err(GroupError::NoSuchAxle {
                        group,
                        axle,
                        axles: n,
                    });
                }
                if std::mem::replace(&mut seen[axle], true) {
                    return Err(GroupError::Repeated { axle });
                }
            }
        }
        let mut s = Sensitivity {
            block: states(n),
            zero_road: base.zero_wheels(),
            zeros: vec![0.0; n],
            no_floor: vec![f64::NEG_INFINITY; n],
            base,
            groups,
            inv_mb: 0.0,
            inv_iy: 0.0,
            inv_mw: Vec::new(),
        };
        s.refresh();
        Ok(s)
    }

    /// `base` with one parameter per axle, in axle order.
    pub fn per_axle(base: M) -> Self {
        let groups = (0..base.axles()).map(|i| vec![i]).collect();
        Self::new(base, groups).expect("one group per axle is a valid partition")
    }

    /// The base model.
    pub fn base(&self) -> &M {
        &self.base
    }

    /// The axles (0-based) of each parameter.
    pub fn groups(&self) -> &[Vec<usize>] {
        &self.groups
    }

    /// Number of parameters `m`.
    pub fn parameters(&self) -> usize {
        self.groups.len()
    }

    /// Length of one block of the state, `2 (N + 2)`; the augmented state has `m + 1` blocks.
    pub fn block_len(&self) -> usize {
        self.block
    }

    /// Block `j` of an augmented state: `0` is the state `x`, `1 ..= m` the sensitivity to
    /// parameter `j - 1`.
    #[track_caller]
    pub fn block<'a>(&self, augmented: &'a [f64], j: usize) -> &'a [f64] {
        &augmented[j * self.block..(j + 1) * self.block]
    }

    /// Sets the damping of each group (N·s/m, one value per parameter) in the base model; axles in
    /// no group keep theirs.
    ///
    /// ```
    /// use halfcar_core::{sensitivity::Sensitivity, Model, RuntimeModel};
    /// let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
    /// let mut s = Sensitivity::new(car, vec![vec![0, 2]]).unwrap();
    /// s.set_group_damping(&[9000.0]).unwrap();
    /// assert_eq!(s.params().cb, vec![9000.0, 28_000.0, 9000.0]);
    /// ```
    pub fn set_group_damping(&mut self, values: &[f64]) -> Result<(), LayoutError> {
        if values.len() != self.groups.len() {
            return Err(ParamError::Length {
                field: "group damping",
                expected: self.groups.len(),
                found: values.len(),
            }
            .into());
        }
        let mut cb = self.base.params().cb;
        for (axles, &c) in self.groups.iter().zip(values) {
            for &i in axles {
                cb[i] = c;
            }
        }
        self.set_damping(&cb)
    }

    /// The sensitivities of every output of `sample` to parameter `j` (0-based), as a [`Sample`]
    /// of the wrapper's sensitivity block: its `bounce()`, `pitch()`, `deflection(i)`,
    /// `tyre_force(i)`, `bounce_accel()`, `accel_at(x)`, `write_row` return the derivatives (per
    /// N·s/m) of the base sample's values (the road does not depend on the damping, so its
    /// derivative is zero). `sample` must come from simulating this wrapper.
    ///
    /// ```
    /// use halfcar_core::sensitivity::Sensitivity;
    /// use halfcar_core::{integrate::simulate_explicit, Observer, RuntimeModel, Sample, SimOptions, road::Step};
    /// let sens = Sensitivity::per_axle(RuntimeModel::paper(&[2.38, -2.38]).unwrap());
    /// struct Peak<'m>(&'m Sensitivity<RuntimeModel>, f64, [f64; 2]);
    /// impl Observer for Peak<'_> {
    ///     fn observe(&mut self, s: &Sample<'_>) {
    ///         if s.bounce() > self.1 {
    ///             self.1 = s.bounce();
    ///             self.2 = [0, 1].map(|j| self.0.derivative_sample(s, j).bounce());
    ///         }
    ///     }
    /// }
    /// let mut p = Peak(&sens, 0.0, [0.0; 2]);
    /// let opts = SimOptions { speed: 10.0, t_end: 4.0, ..Default::default() };
    /// simulate_explicit(&sens, &Step::builder().height(0.1).at_distance(10.0).unwrap(), &opts, &mut p).unwrap();
    /// assert!(p.2[1] < 0.0); // more rear damping, lower overshoot at the peak
    /// ```
    #[track_caller]
    pub fn derivative_sample<'a>(&'a self, sample: &Sample<'a>, j: usize) -> Sample<'a> {
        Sample {
            t: sample.t,
            state: self.block(sample.state, j + 1),
            rate: self.block(sample.rate, j + 1),
            road: &self.zeros,
            envelope: &self.zeros,
            positions: sample.positions,
            tyre_stiffness: sample.tyre_stiffness,
            tyre_floor: &self.no_floor,
        }
    }

    fn refresh(&mut self) {
        let p = self.base.params();
        self.inv_mb = 1.0 / p.mb;
        self.inv_iy = 1.0 / p.iy;
        self.inv_mw = p.mw.iter().map(|m| 1.0 / m).collect();
    }
}

/// `p` without the elements that make the suspension nonlinear (the tyre radius, which shapes
/// the road, stays).
fn linearised(p: &Params) -> Params {
    Params {
        nonlinear: Nonlinear {
            tyre_radius: p.nonlinear.tyre_radius.clone(),
            ..Nonlinear::default()
        },
        ..p.clone()
    }
}

impl<M: Model> Model for Sensitivity<M> {
    type State = AugmentedState<M::State>;
    type Wheels<T: Copy + Default + Debug + Send + Sync + 'static> = M::Wheels<T>;

    fn positions(&self) -> &[f64] {
        self.base.positions()
    }

    fn params(&self) -> Params {
        self.base.params()
    }

    fn set_params(&mut self, params: &Params) -> Result<(), LayoutError> {
        self.base.set_params(&linearised(params))?;
        self.refresh();
        Ok(())
    }

    fn tyre_stiffness(&self) -> &[f64] {
        self.base.tyre_stiffness()
    }

    /// Linear: the sensitivity equations are those of the linear model (the optimiser's
    /// gradients are of the linearised vehicle).
    fn contact(&self) -> Contact {
        Contact::Linear
    }

    /// The base model stays linear whatever is asked ([`Sensitivity::contact`]).
    fn set_contact(&mut self, _contact: Contact) {}

    fn tyre_floor(&self) -> &[f64] {
        self.base.tyre_floor()
    }

    fn zero_state(&self) -> Self::State {
        AugmentedState {
            values: vec![0.0; self.block * (self.groups.len() + 1)],
            scratch: [self.base.zero_state(), self.base.zero_state()],
        }
    }

    fn zero_wheels<T: Copy + Default + Debug + Send + Sync + 'static>(&self) -> Self::Wheels<T> {
        self.base.zero_wheels()
    }

    fn derivative(&self, x: &Self::State, road: &Self::Wheels<f64>, dx: &mut Self::State) {
        let nb = self.block;
        let dofs = nb / 2;
        let [inp, out] = &mut dx.scratch;
        // The state: the base equations with the road.
        inp.as_mut().copy_from_slice(&x.values[..nb]);
        self.base.derivative(inp, road, out);
        dx.values[..nb].copy_from_slice(out.as_ref());
        let v = &x.values[dofs..nb];
        let positions = self.base.positions();
        for (j, axles) in self.groups.iter().enumerate() {
            let range = (j + 1) * nb..(j + 2) * nb;
            // A s_j: the base equations on the sensitivity, with no road.
            inp.as_mut().copy_from_slice(&x.values[range.clone()]);
            self.base.derivative(inp, &self.zero_road, out);
            let ds = &mut dx.values[range];
            ds.copy_from_slice(out.as_ref());
            // (∂A/∂c_j) x: the damper force per unit damping is its relative velocity δ_i.
            for &i in axles {
                let l = positions[i];
                let delta = v[0] + l * v[1] - v[2 + i];
                ds[dofs] -= delta * self.inv_mb;
                ds[dofs + 1] -= l * delta * self.inv_iy;
                ds[dofs + 2 + i] += delta * self.inv_mw[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::simulate_explicit;
    use crate::road::Step;
    use crate::{LinearModel, Method, Observer, RuntimeModel, SimError, SimOptions, from_kmh};

    /// Keeps every sample's state and rate.
    struct Keep(Vec<Vec<f64>>, Vec<Vec<f64>>);
    impl Observer for Keep {
        fn observe(&mut self, s: &Sample<'_>) {
            self.0.push(s.state.to_vec());
            self.1.push(s.rate.to_vec());
        }
    }

    fn run<M: Model>(m: &M, opts: &SimOptions) -> Keep {
        let mut k = Keep(Vec::new(), Vec::new());
        let road = Step::builder()
            .height(0.1)
            .at_time(1.0, opts.speed)
            .unwrap();
        simulate_explicit(m, &road, opts, &mut k).unwrap();
        k
    }

    #[test]
    fn the_exact_method_refuses_an_augmented_state() {
        let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
        let sens = Sensitivity::new(car, vec![vec![0, 1]]).unwrap();
        let opts = SimOptions {
            method: crate::Method::Exact,
            t_end: 1.5,
            ..Default::default()
        };
        let road = crate::road::Step::builder()
            .height(0.1)
            .at_distance(1.0)
            .unwrap();
        // `simulate` does not take it (a compile error: see the type's docs); the explicit
        // methods' entry point says why not.
        let e = simulate_explicit(&sens, &road, &opts, &mut crate::Metrics::default()).unwrap_err();
        assert!(matches!(e, SimError::Unsupported { .. }), "{e:?}");
        assert!(
            e.to_string()
                .starts_with("method exact in simulate_explicit: "),
            "{e}"
        );
    }

    #[test]
    fn state_block_is_the_base_response() {
        let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
        let opts = SimOptions {
            speed: from_kmh(40.0),
            t_end: 3.0,
            ..Default::default()
        };
        let base = run(&car, &opts);
        let sens = Sensitivity::new(car, vec![vec![0, 2], vec![1]]).unwrap();
        let aug = run(&sens, &opts);
        for (b, a) in base.0.iter().zip(&aug.0) {
            assert_eq!(&a[..b.len()], &b[..]);
        }
    }

    #[test]
    fn group_sensitivity_is_the_sum_over_its_axles_and_matches_differences() {
        let positions = [2.38, 0.79, -0.79, -2.38];
        let car = RuntimeModel::paper(&positions).unwrap();
        let opts = SimOptions {
            speed: from_kmh(60.0),
            t_end: 3.0,
            dt: 2e-3,
            method: Method::Dopri5,
            ..Default::default()
        };
        let per = run(&Sensitivity::per_axle(car.clone()), &opts);
        let tied = run(
            &Sensitivity::new(car.clone(), vec![vec![1, 2]]).unwrap(),
            &opts,
        );
        let nb = states(4);
        for (p, t) in per.0.iter().zip(&tied.0) {
            for k in 0..nb {
                let sum = p[2 * nb + k] + p[3 * nb + k];
                assert!((sum - t[nb + k]).abs() <= 1e-12 + 1e-6 * sum.abs());
            }
        }
        // Central differences of the rk4 response on parameter 1 (axles 2 and 3 tied).
        let opts = SimOptions {
            method: Method::Rk4,
            ..opts
        };
        let sens = run(
            &Sensitivity::new(car.clone(), vec![vec![1, 2]]).unwrap(),
            &opts,
        );
        let h = 1.0;
        let shifted = |d: f64| {
            let mut c = car.clone();
            c.set_damping(&[28_000.0, 28_000.0 + d, 28_000.0 + d, 28_000.0])
                .unwrap();
            run(&c, &opts)
        };
        let (up, down) = (shifted(h), shifted(-h));
        let scale = sens.0.iter().map(|s| s[nb].abs()).fold(0.0, f64::max);
        for k in 0..sens.0.len() {
            let fd = (up.0[k][0] - down.0[k][0]) / (2.0 * h);
            assert!((fd - sens.0[k][nb]).abs() < 1e-6 * scale, "t = {k}");
            // Hull acceleration: the sensitivity block's rate.
            let fd = (up.1[k][6] - down.1[k][6]) / (2.0 * h);
            assert!((fd - sens.1[k][nb + 6]).abs() < 1e-6 * sens.1[k][nb + 6].abs().max(1e-9));
        }
    }

    #[test]
    fn bad_groups_are_named() {
        let car = RuntimeModel::paper(&[1.0, -1.0]).unwrap();
        let e = Sensitivity::new(car.clone(), vec![vec![0], vec![1, 0]]).unwrap_err();
        assert_eq!(e, GroupError::Repeated { axle: 0 });
        assert!(Sensitivity::new(car.clone(), vec![vec![]]).is_err());
        assert_eq!(
            Sensitivity::new(car, vec![]).unwrap_err(),
            GroupError::Empty
        );
    }

    #[test]
    fn augmented_matrix_has_the_base_eigenvalues() {
        // Assemble the augmented state matrix column by column from `derivative`, and check that
        // its eigenvalues are the base ones: what makes the base stability limit the wrapper's.
        let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
        let s = Sensitivity::new(car.clone(), vec![vec![0, 2], vec![1]]).unwrap();
        let n = s.zero_state().as_ref().len();
        let road = s.zero_wheels::<f64>();
        let mut a = nalgebra::DMatrix::zeros(n, n);
        let (mut x, mut dx) = (s.zero_state(), s.zero_state());
        for c in 0..n {
            x.as_mut().fill(0.0);
            x.as_mut()[c] = 1.0;
            s.derivative(&x, &road, &mut dx);
            a.column_mut(c).copy_from_slice(dx.as_ref());
        }
        let base = car.matrices().eigenvalues().unwrap();
        for l in a.complex_eigenvalues().iter() {
            let nearest = base
                .iter()
                .map(|b| (b - l).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 1e-5 * l.norm().max(1.0), "{l}");
        }
        // And the options' check holds the wrapper to the base's RK4 limit.
        let limit = car.matrices().rk4_stability_limit();
        let above = SimOptions {
            dt: 1.01 * limit,
            ..Default::default()
        };
        assert_eq!(
            above.validate(&s),
            Err(SimError::StepAboveStabilityLimit {
                dt: 1.01 * limit,
                limit
            })
        );
        let below = SimOptions {
            dt: 0.99 * limit,
            ..above
        };
        assert_eq!(below.validate(&s), Ok(()));
    }
}
