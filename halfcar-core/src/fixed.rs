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
    coef: Coefficients<f64, N>,
    mw: [f64; N],
    mb: f64,
    iy: f64,
}

/// What the equations of motion read: stiffness, damping and reciprocal masses, in a number type
/// `T` that is `f64` for one vehicle or a SIMD lane type ([`Lanes`](crate::lanes::Lanes)) for
/// several advanced together, one per lane.
///
/// ```
/// use halfcar_core::{FixedParams, batch::Lanes};
/// use halfcar_core::batch::Coefficients;
/// use halfcar_core::Params;
/// let mut firm = Params::paper(2);
/// firm.cb = vec![28_000.0, 40_000.0];
/// let (a, b) = (FixedParams::<2>::paper(), FixedParams::<2>::from_params(&firm).unwrap());
/// let lanes: Coefficients<Lanes<2>, 2> = Coefficients::gather([a.coefficients(), b.coefficients()]);
/// assert_eq!(lanes.cb()[1], Lanes([28_000.0, 40_000.0])); // axle 2: lane 0 from a, lane 1 from b
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<T, const N: usize> {
    kb: [T; N],
    cb: [T; N],
    kw: [T; N],
    inv_mw: [T; N],
    inv_mb: T,
    inv_iy: T,
}

impl<T: Copy, const N: usize> Coefficients<T, N> {
    /// Suspension stiffness per axle, N/m.
    #[inline(always)]
    pub fn kb(&self) -> &[T; N] {
        &self.kb
    }
    /// Suspension damping per axle, N·s/m.
    #[inline(always)]
    pub fn cb(&self) -> &[T; N] {
        &self.cb
    }
    /// Tyre stiffness per axle, N/m.
    #[inline(always)]
    pub fn kw(&self) -> &[T; N] {
        &self.kw
    }
    /// 1 / wheel mass per axle, 1/kg.
    #[inline(always)]
    pub fn inv_mw(&self) -> &[T; N] {
        &self.inv_mw
    }
    /// 1 / hull mass, 1/kg.
    #[inline(always)]
    pub fn inv_mb(&self) -> T {
        self.inv_mb
    }
    /// 1 / pitch inertia, 1/(kg·m²).
    #[inline(always)]
    pub fn inv_iy(&self) -> T {
        self.inv_iy
    }
}

impl<const N: usize> Coefficients<f64, N> {
    /// The coefficients of `L` vehicles side by side: lane `j` of every value is vehicle `j`'s.
    pub fn gather<const L: usize>(
        parts: [&Coefficients<f64, N>; L],
    ) -> Coefficients<crate::lanes::Lanes<L>, N> {
        use crate::lanes::Lanes;
        let per_axle = |get: fn(&Coefficients<f64, N>) -> &[f64; N]| -> [Lanes<L>; N] {
            core::array::from_fn(|i| Lanes(parts.map(|p| get(p)[i])))
        };
        Coefficients {
            kb: per_axle(|p| &p.kb),
            cb: per_axle(|p| &p.cb),
            kw: per_axle(|p| &p.kw),
            inv_mw: per_axle(|p| &p.inv_mw),
            inv_mb: Lanes(parts.map(|p| p.inv_mb)),
            inv_iy: Lanes(parts.map(|p| p.inv_iy)),
        }
    }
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
            kb: self.coef.kb.to_vec(),
            cb: self.coef.cb.to_vec(),
            kw: self.coef.kw.to_vec(),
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
            coef: Coefficients {
                kb,
                cb,
                kw,
                inv_mw: mw.map(|m| 1.0 / m),
                inv_mb: 1.0 / mb,
                inv_iy: 1.0 / iy,
            },
            mw,
            mb,
            iy,
        }
    }

    /// What the equations of motion read, as the generated `derivative` takes them.
    #[inline(always)]
    pub fn coefficients(&self) -> &Coefficients<f64, N> {
        &self.coef
    }

    /// Suspension stiffness per axle, N/m.
    #[inline(always)]
    pub fn kb(&self) -> &[f64; N] {
        &self.coef.kb
    }
    /// Suspension damping per axle, N·s/m.
    #[inline(always)]
    pub fn cb(&self) -> &[f64; N] {
        &self.coef.cb
    }
    /// Tyre stiffness per axle, N/m.
    #[inline(always)]
    pub fn kw(&self) -> &[f64; N] {
        &self.coef.kw
    }
    /// 1 / hull mass, 1/kg.
    #[inline(always)]
    pub fn inv_mb(&self) -> f64 {
        self.coef.inv_mb
    }
    /// 1 / pitch inertia, 1/(kg·m²).
    #[inline(always)]
    pub fn inv_iy(&self) -> f64 {
        self.coef.inv_iy
    }
    /// 1 / wheel mass per axle, 1/kg.
    #[inline(always)]
    pub fn inv_mw(&self) -> &[f64; N] {
        &self.coef.inv_mw
    }
}
