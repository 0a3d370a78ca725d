//! Parameter storage for macro-generated models: fixed arrays, reciprocals precomputed, so the
//! unrolled equations index constants and divide by nothing.

use crate::error::{LayoutError, ParamError};
use crate::nonlinear::{Contact, Nonlinear};
use crate::params::Params;
use crate::ride::{GRAVITY, static_loads};

/// The parameters of an `N`-axle generated model, held in arrays.
///
/// Read-only from outside: change them through [`FixedParams::from_params`] (which validates and
/// refreshes the reciprocals) or the model's `set_params` / `set_damping`.
///
/// ```
/// use halfcar_core::{FixedParams, Params};
/// let f = FixedParams::<2>::from_params(&[2.38, -2.38], &Params::paper(2)).unwrap();
/// assert_eq!(f.inv_mw()[0], 1.0 / 190.0);
/// assert_eq!(f.to_params(), Params::paper(2));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedParams<const N: usize> {
    coef: Coefficients<f64, N>,
    positions: [f64; N],
    mw: [f64; N],
    mb: f64,
    iy: f64,
    /// The nonlinear elements as given (`None` fields absent), kept to give them back.
    given: Given<N>,
    /// Static tyre load per axle, N (compression positive).
    static_load: [f64; N],
    contact: Contact,
}

/// Which [`Nonlinear`] fields were given, with their values: a `Copy` form of it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Given<const N: usize> {
    fields: [Option<[f64; N]>; 6],
}

impl<const N: usize> Given<N> {
    fn of(n: &Nonlinear) -> Self {
        let arr = |v: &Option<Vec<f64>>| v.as_ref().map(|v| core::array::from_fn(|i| v[i]));
        Given {
            fields: [
                arr(&n.cb_rebound),
                arr(&n.bump_gap),
                arr(&n.bump_k),
                arr(&n.rebound_gap),
                arr(&n.rebound_k),
                arr(&n.tyre_radius),
            ],
        }
    }

    fn nonlinear(&self) -> Nonlinear {
        let vec = |k: usize| self.fields[k].map(|a| a.to_vec());
        Nonlinear {
            cb_rebound: vec(0),
            bump_gap: vec(1),
            bump_k: vec(2),
            rebound_gap: vec(3),
            rebound_k: vec(4),
            tyre_radius: vec(5),
        }
    }
}

/// What the equations of motion read: stiffness, damping and reciprocal masses, the nonlinear
/// elements and the tyres' force floors, in a number type `T` that is `f64` for one vehicle or
/// a SIMD lane type ([`Lanes`](crate::lanes::Lanes)) for several advanced together, one per
/// lane.
///
/// ```
/// use halfcar_core::{FixedParams, batch::Lanes};
/// use halfcar_core::batch::Coefficients;
/// use halfcar_core::Params;
/// let l = [2.38, -2.38];
/// let mut firm = Params::paper(2);
/// firm.cb = vec![28_000.0, 40_000.0];
/// let (a, b) = (FixedParams::<2>::paper(&l), FixedParams::<2>::from_params(&l, &firm).unwrap());
/// let lanes: Coefficients<Lanes<2>, 2> = Coefficients::gather([a.coefficients(), b.coefficients()]);
/// assert_eq!(lanes.cb()[1], Lanes([28_000.0, 40_000.0])); // axle 2: lane 0 from a, lane 1 from b
/// assert!(lanes.plain()); // no stops, no rebound damping: the linear suspension
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<T, const N: usize> {
    kb: [T; N],
    cb: [T; N],
    kw: [T; N],
    inv_mw: [T; N],
    inv_mb: T,
    inv_iy: T,
    cb_extra: [T; N],
    bump_gap: [T; N],
    bump_k: [T; N],
    rebound_gap: [T; N],
    rebound_k: [T; N],
    tyre_floor: [T; N],
    plain: bool,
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
    /// Rebound damping less compression damping per axle, N·s/m (0 when symmetric).
    #[inline(always)]
    pub fn cb_extra(&self) -> &[T; N] {
        &self.cb_extra
    }
    /// Bump-stop gap per axle, m (infinite: none).
    #[inline(always)]
    pub fn bump_gap(&self) -> &[T; N] {
        &self.bump_gap
    }
    /// Bump-stop stiffness per axle, N/m.
    #[inline(always)]
    pub fn bump_k(&self) -> &[T; N] {
        &self.bump_k
    }
    /// Rebound-stop gap per axle, m (infinite: none).
    #[inline(always)]
    pub fn rebound_gap(&self) -> &[T; N] {
        &self.rebound_gap
    }
    /// Rebound-stop stiffness per axle, N/m.
    #[inline(always)]
    pub fn rebound_k(&self) -> &[T; N] {
        &self.rebound_k
    }
    /// Floor of each tyre's force change, N: `-P_i` under unilateral contact, `-inf` under
    /// linear contact.
    #[inline(always)]
    pub fn tyre_floor(&self) -> &[T; N] {
        &self.tyre_floor
    }
    /// Whether every suspension is the linear spring and damper (the equations' fast path).
    #[inline(always)]
    pub fn plain(&self) -> bool {
        self.plain
    }
    /// The nonlinear elements of axle `i` (0-based).
    #[inline(always)]
    pub fn elements(&self, i: usize) -> crate::forces::Elements<T> {
        crate::forces::Elements {
            cb_extra: self.cb_extra[i],
            bump: (self.bump_gap[i], self.bump_k[i]),
            rebound: (self.rebound_gap[i], self.rebound_k[i]),
        }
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
            cb_extra: per_axle(|p| &p.cb_extra),
            bump_gap: per_axle(|p| &p.bump_gap),
            bump_k: per_axle(|p| &p.bump_k),
            rebound_gap: per_axle(|p| &p.rebound_gap),
            rebound_k: per_axle(|p| &p.rebound_k),
            tyre_floor: per_axle(|p| &p.tyre_floor),
            plain: parts.iter().all(|p| p.plain),
        }
    }
}

impl<const N: usize> FixedParams<N> {
    /// Table 1 of the paper on every axle of the layout `positions` (m, `N` of them), under
    /// unilateral contact.
    ///
    /// ```
    /// assert_eq!(halfcar_core::FixedParams::<3>::paper(&[2.38, 0.0, -2.38]).cb(), &[28_000.0; 3]);
    /// ```
    #[track_caller]
    pub fn paper(positions: &[f64]) -> Self {
        Self::from_params(positions, &Params::paper(N)).expect("Table 1 is valid")
    }

    /// Validated copy of `p`, which must have `N` axles, on the layout `positions` (m, `N` of
    /// them: the static tyre loads depend on it), under unilateral contact.
    ///
    /// ```
    /// use halfcar_core::{FixedParams, Params};
    /// assert!(FixedParams::<3>::from_params(&[1.0, 0.0, -1.0], &Params::paper(2)).is_err());
    /// ```
    pub fn from_params(positions: &[f64], p: &Params) -> Result<Self, LayoutError> {
        if p.axles() != N || positions.len() != N {
            return Err(LayoutError::ParamsMismatch {
                axles: positions.len(),
                params: p.axles(),
            });
        }
        p.validate()?;
        let arr = |v: &[f64]| -> [f64; N] { core::array::from_fn(|i| v[i]) };
        let loads = static_loads(positions, p, GRAVITY);
        let mut f = FixedParams {
            coef: Coefficients {
                kb: arr(&p.kb),
                cb: arr(&p.cb),
                kw: arr(&p.kw),
                inv_mw: core::array::from_fn(|i| 1.0 / p.mw[i]),
                inv_mb: 1.0 / p.mb,
                inv_iy: 1.0 / p.iy,
                cb_extra: [0.0; N],
                bump_gap: [0.0; N],
                bump_k: [0.0; N],
                rebound_gap: [0.0; N],
                rebound_k: [0.0; N],
                tyre_floor: [0.0; N],
                plain: p.nonlinear.suspension_is_linear(),
            },
            positions: arr(positions),
            mw: arr(&p.mw),
            mb: p.mb,
            iy: p.iy,
            given: Given::of(&p.nonlinear),
            static_load: arr(&loads),
            contact: Contact::Unilateral,
        };
        for i in 0..N {
            let e = p.nonlinear.axle(i, p.cb[i]);
            f.coef.cb_extra[i] = e.cb_rebound - p.cb[i];
            f.coef.bump_gap[i] = e.bump_gap;
            f.coef.bump_k[i] = e.bump_k;
            f.coef.rebound_gap[i] = e.rebound_gap;
            f.coef.rebound_k[i] = e.rebound_k;
        }
        f.set_contact(Contact::Unilateral);
        Ok(f)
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
            nonlinear: self.given.nonlinear(),
        }
    }

    /// Replaces the damping coefficients (N·s/m) after checking them; a rebound damping of its
    /// own (`cb_rebound`) stays as it was.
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
        let contact = self.contact;
        *self = Self::from_params(&self.positions, &p)?;
        self.set_contact(contact);
        Ok(())
    }

    /// The tyre contact law the coefficients are for.
    pub fn contact(&self) -> Contact {
        self.contact
    }

    /// Sets the tyre contact law: the tyre force floors become `-P_i` (unilateral) or `-inf`.
    pub fn set_contact(&mut self, contact: Contact) {
        self.contact = contact;
        self.coef.tyre_floor = match contact {
            Contact::Unilateral => self.static_load.map(|p| -p),
            Contact::Linear => [f64::NEG_INFINITY; N],
        };
    }

    /// Static tyre load per axle, N (compression positive): what unilateral contact floors a
    /// tyre's force change at.
    pub fn static_load(&self) -> &[f64; N] {
        &self.static_load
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
