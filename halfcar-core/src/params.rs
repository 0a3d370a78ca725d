//! Physical parameters of a half-car: hull mass and inertia, and per-axle suspension and tyre values.

use crate::check::{OutOfRange, non_negative, positive};
use crate::error::ParamError;
use crate::nonlinear::Nonlinear;

/// Hull mass of Table 1 of the paper (kg).
pub const PAPER_HULL_MASS: f64 = 11_000.0;
/// Hull pitch inertia about the centre of gravity, Table 1 (kg·m²).
pub const PAPER_PITCH_INERTIA: f64 = 57_499.2;
/// Suspension stiffness of every axle, Table 1 (N/m).
pub const PAPER_SUSPENSION_STIFFNESS: f64 = 200_000.0;
/// Suspension damping coefficient of every axle, Table 1 (N·s/m).
pub const PAPER_SUSPENSION_DAMPING: f64 = 28_000.0;
/// Tyre stiffness of every wheel, Table 1 (N/m).
pub const PAPER_TYRE_STIFFNESS: f64 = 1_250_000.0;
/// Wheel (unsprung) mass of every axle, Table 1 (kg).
pub const PAPER_WHEEL_MASS: f64 = 190.0;

/// Parameters of an N-axle half-car, in SI units.
///
/// Axle `i` (0-based here, 1-based in reports) has its own suspension spring `kb[i]` (N/m),
/// damper `cb[i]` (N·s/m), tyre spring `kw[i]` (N/m) and wheel mass `mw[i]` (kg). The hull has mass
/// `mb` (kg) and pitch inertia `iy` (kg·m²) about its centre of gravity.
///
/// ```
/// use halfcar_core::Params;
/// let p = Params::paper(4);
/// assert_eq!(p.axles(), 4);
/// assert_eq!(p.cb, vec![28_000.0; 4]);
/// p.validate().unwrap();
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Params {
    /// Hull (sprung) mass, kg.
    pub mb: f64,
    /// Hull pitch inertia about the centre of gravity, kg·m².
    pub iy: f64,
    /// Suspension stiffness per axle, N/m.
    pub kb: Vec<f64>,
    /// Suspension damping coefficient per axle, N·s/m.
    pub cb: Vec<f64>,
    /// Tyre stiffness per axle, N/m.
    pub kw: Vec<f64>,
    /// Wheel (unsprung) mass per axle, kg.
    pub mw: Vec<f64>,
    /// The elements beyond the linear model (stops, rebound damping, tyre radius); none by
    /// default. In files and JSON their keys stand beside the others (`bump_gap = 0.08`).
    #[cfg_attr(feature = "serde", serde(flatten, default))]
    pub nonlinear: Nonlinear,
}

impl Params {
    /// Table 1 of the paper for `axles` axles: the same hull whatever the number of axles, and the
    /// same suspension, tyre and wheel on every axle.
    ///
    /// ```
    /// let p = halfcar_core::Params::paper(2);
    /// assert_eq!((p.mb, p.iy), (11_000.0, 57_499.2));
    /// ```
    pub fn paper(axles: usize) -> Self {
        Self::uniform(
            axles,
            PAPER_HULL_MASS,
            PAPER_PITCH_INERTIA,
            AxleParams::paper(),
        )
    }

    /// A hull of mass `mb` (kg) and inertia `iy` (kg·m²) with the same `axle` on every axle.
    ///
    /// ```
    /// use halfcar_core::{AxleParams, Params};
    /// let p = Params::uniform(3, 9000.0, 40_000.0, AxleParams { cb: 10_000.0, ..AxleParams::paper() });
    /// assert_eq!(p.cb, vec![10_000.0; 3]);
    /// ```
    pub fn uniform(axles: usize, mb: f64, iy: f64, axle: AxleParams) -> Self {
        Params {
            mb,
            iy,
            kb: vec![axle.kb; axles],
            cb: vec![axle.cb; axles],
            kw: vec![axle.kw; axles],
            mw: vec![axle.mw; axles],
            nonlinear: Nonlinear::default(),
        }
    }

    /// Number of axles, read from the length of `kb`.
    ///
    /// ```
    /// assert_eq!(halfcar_core::Params::paper(3).axles(), 3);
    /// ```
    pub fn axles(&self) -> usize {
        self.kb.len()
    }

    /// Checks that every value is physical: masses, inertia and stiffnesses finite and > 0,
    /// damping finite and >= 0, every per-axle list as long as `kb`, and the
    /// [`Nonlinear`] elements as [`Nonlinear::validate`] checks them.
    ///
    /// ```
    /// let mut p = halfcar_core::Params::paper(2);
    /// p.cb[1] = -1.0;
    /// let e = p.validate().unwrap_err();
    /// assert_eq!(e.to_string(), "cb[2] = -1: allowed range is finite and >= 0 N·s/m");
    /// ```
    pub fn validate(&self) -> Result<(), ParamError> {
        checked(positive, "mb", None, self.mb, "kg")?;
        checked(positive, "iy", None, self.iy, "kg·m²")?;
        let n = self.axles();
        for (field, values) in [("cb", &self.cb), ("kw", &self.kw), ("mw", &self.mw)] {
            if values.len() != n {
                return Err(ParamError::Length {
                    field,
                    expected: n,
                    found: values.len(),
                });
            }
        }
        for i in 0..n {
            checked(positive, "kb", Some(i), self.kb[i], "N/m")?;
            checked(non_negative, "cb", Some(i), self.cb[i], "N·s/m")?;
            checked(positive, "kw", Some(i), self.kw[i], "N/m")?;
            checked(positive, "mw", Some(i), self.mw[i], "kg")?;
        }
        self.nonlinear.validate(n)
    }

    /// The values of axle `i` (0-based).
    ///
    /// ```
    /// let a = halfcar_core::Params::paper(2).axle(1);
    /// assert_eq!(a.kw, 1_250_000.0);
    /// ```
    #[track_caller]
    pub fn axle(&self, i: usize) -> AxleParams {
        AxleParams {
            kb: self.kb[i],
            cb: self.cb[i],
            kw: self.kw[i],
            mw: self.mw[i],
        }
    }
}

/// The suspension, tyre and wheel of one axle, SI units.
///
/// ```
/// let a = halfcar_core::AxleParams::paper();
/// assert_eq!((a.kb, a.cb, a.kw, a.mw), (200_000.0, 28_000.0, 1_250_000.0, 190.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AxleParams {
    /// Suspension stiffness, N/m.
    pub kb: f64,
    /// Suspension damping coefficient, N·s/m.
    pub cb: f64,
    /// Tyre stiffness, N/m.
    pub kw: f64,
    /// Wheel mass, kg.
    pub mw: f64,
}

impl AxleParams {
    /// The axle of Table 1.
    ///
    /// ```
    /// assert_eq!(halfcar_core::AxleParams::paper().mw, 190.0);
    /// ```
    pub fn paper() -> Self {
        AxleParams {
            kb: PAPER_SUSPENSION_STIFFNESS,
            cb: PAPER_SUSPENSION_DAMPING,
            kw: PAPER_TYRE_STIFFNESS,
            mw: PAPER_WHEEL_MASS,
        }
    }
}

/// `check(field, value, unit)` for one field, with the axle for per-axle fields.
fn checked(
    check: fn(&'static str, f64, &str) -> Result<f64, OutOfRange>,
    field: &'static str,
    axle: Option<usize>,
    value: f64,
    unit: &str,
) -> Result<(), ParamError> {
    check(field, value, unit)
        .map(drop)
        .map_err(|range| ParamError::OutOfRange { axle, range })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A way to spoil a valid parameter set, and how its message starts.
    type Spoil = (fn(&mut Params), &'static str);

    #[test]
    fn rejects_each_unphysical_value_by_name() {
        let cases: [Spoil; 6] = [
            (|p| p.mb = 0.0, "mb = 0"),
            (|p| p.iy = f64::NAN, "iy = NaN"),
            (|p| p.kb[0] = -5.0, "kb[1] = -5"),
            (|p| p.kw[1] = f64::INFINITY, "kw[2] = inf"),
            (|p| p.mw[0] = 0.0, "mw[1] = 0"),
            (|p| p.cb.pop().map(|_| ()).unwrap_or(()), "cb has 1 values"),
        ];
        for (spoil, start) in cases {
            let mut p = Params::paper(2);
            spoil(&mut p);
            let msg = p.validate().unwrap_err().to_string();
            assert!(msg.starts_with(start), "{msg}");
        }
        let mut p = Params::paper(2);
        p.cb[0] = 0.0;
        p.validate().unwrap();
    }
}
