//! Parameter storage for macro-generated models: fixed arrays, reciprocals precomputed, so the
//! unrolled equations index constants and divide by nothing.

use crate::error::{LayoutError, ParamError};
use crate::params::{AxleParams, Params};

/// The parameters of an `N`-axle generated model, held in arrays.
///
/// Read-only from outside: change them through [`FixedParams::from_params`] (which validates and
/// refreshes the reciprocals) or the model's `set_params` / `set_damping`.
///
/// ```
/// use halfcar_core::{FixedParams, Params};
/// let f = FixedParams::<2>::from_params(&Params::paper(2)).unwrap();
/// assert_eq!(f.inv_mw()[0], 1.0 / 190.0);
/// assert_eq!(f.to_params(), Params::paper(2));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedParams<const N: usize> {
    kb: [f64; N],
    cb: [f64; N],
    kw: [f64; N],
    mw: [f64; N],
    mb: f64,
    iy: f64,
    inv_mb: f64,
    inv_iy: f64,
    inv_mw: [f64; N],
}

impl<const N: usize> FixedParams<N> {
    /// Table 1 of the paper on every axle.
    ///
    /// ```
    /// assert_eq!(halfcar_core::FixedParams::<3>::paper().cb(), &[28_000.0; 3]);
    /// ```
    pub fn paper() -> Self {
        let a = AxleParams::paper();
        Self::build(
            [a.kb; N],
            [a.cb; N],
            [a.kw; N],
            [a.mw; N],
            crate::params::PAPER_HULL_MASS,
            crate::params::PAPER_PITCH_INERTIA,
        )
    }

    /// Validated copy of `p`, which must have `N` axles.
    ///
    /// ```
    /// use halfcar_core::{FixedParams, Params};
    /// assert!(FixedParams::<3>::from_params(&Params::paper(2)).is_err());
    /// ```
    pub fn from_params(p: &Params) -> Result<Self, LayoutError> {
        if p.axles() != N {
            return Err(LayoutError::ParamsMismatch {
                axles: N,
                params: p.axles(),
            });
        }
        p.validate()?;
        let arr = |v: &[f64]| -> [f64; N] { core::array::from_fn(|i| v[i]) };
        Ok(Self::build(
            arr(&p.kb),
            arr(&p.cb),
            arr(&p.kw),
            arr(&p.mw),
            p.mb,
            p.iy,
        ))
    }

    /// The same values as a [`Params`].
    pub fn to_params(&self) -> Params {
        Params {
            mb: self.mb,
            iy: self.iy,
            kb: self.kb.to_vec(),
            cb: self.cb.to_vec(),
            kw: self.kw.to_vec(),
            mw: self.mw.to_vec(),
        }
    }

    /// Replaces the damping coefficients (N·s/m) after checking them.
    pub fn set_damping(&mut self, cb: &[f64]) -> Result<(), LayoutError> {
        if cb.len() != N {
            return Err(ParamError::Length {
                field: "cb",
                expected: N,
                found: cb.len(),
            }
            .into());
        }
        let mut p = self.to_params();
        p.cb.copy_from_slice(cb);
        *self = Self::from_params(&p)?;
        Ok(())
    }

    fn build(kb: [f64; N], cb: [f64; N], kw: [f64; N], mw: [f64; N], mb: f64, iy: f64) -> Self {
        FixedParams {
            kb,
            cb,
            kw,
            mw,
            mb,
            iy,
            inv_mb: 1.0 / mb,
            inv_iy: 1.0 / iy,
            inv_mw: mw.map(|m| 1.0 / m),
        }
    }

    /// Suspension stiffness per axle, N/m.
    #[inline(always)]
    pub fn kb(&self) -> &[f64; N] {
        &self.kb
    }
    /// Suspension damping per axle, N·s/m.
    #[inline(always)]
    pub fn cb(&self) -> &[f64; N] {
        &self.cb
    }
    /// Tyre stiffness per axle, N/m.
    #[inline(always)]
    pub fn kw(&self) -> &[f64; N] {
        &self.kw
    }
    /// 1 / hull mass, 1/kg.
    #[inline(always)]
    pub fn inv_mb(&self) -> f64 {
        self.inv_mb
    }
    /// 1 / pitch inertia, 1/(kg·m²).
    #[inline(always)]
    pub fn inv_iy(&self) -> f64 {
        self.inv_iy
    }
    /// 1 / wheel mass per axle, 1/kg.
    #[inline(always)]
    pub fn inv_mw(&self) -> &[f64; N] {
        &self.inv_mw
    }
}
