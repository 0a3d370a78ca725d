//! Undamped modes: `K φ = ω² M φ`, solved as the symmetric standard problem
//! `(M^-1/2 K M^-1/2) y = ω² y`, `φ = M^-1/2 y`, with faer's self-adjoint eigensolver.

use core::f64::consts::PI;

use faer::{Mat, Side};
use halfcar_core::{LinearModel, SystemMatrices};
use nalgebra::{Complex, DMatrix, DVector};

use crate::cluster::{Mirror, canonical_basis, clusters};
use crate::error::ModalError;
use crate::kind::{EnergyFractions, ModeKind};

/// A real mode shape over `[Zb, θ, Zw_1 .. Zw_N]`.
///
/// Undamped shapes are mass-normalised, `Σ m_j φ_j² = 1`, so translations are in 1/√kg and pitch
/// in 1/√(kg·m²); the sign makes the component holding the most kinetic energy positive (a bounce
/// mode lifts the hull, a pitch mode lifts the nose).
///
/// ```
/// let s = halfcar_modal::ModeShape::from_slice(&[0.5, 0.1, 0.2, 0.2]);
/// assert_eq!((s.bounce, s.pitch, s.wheels.len()), (0.5, 0.1, 2));
/// assert_eq!(s.to_vec(), vec![0.5, 0.1, 0.2, 0.2]);
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ModeShape {
    /// Hull bounce component.
    pub bounce: f64,
    /// Hull pitch component (nose up positive).
    pub pitch: f64,
    /// Wheel components, front to rear.
    pub wheels: Vec<f64>,
}

impl ModeShape {
    /// From a vector over `[Zb, θ, Zw_1 ..]`.
    #[track_caller]
    pub fn from_slice(q: &[f64]) -> Self {
        assert!(q.len() >= 2, "bounce, pitch and the wheels");
        ModeShape {
            bounce: q[0],
            pitch: q[1],
            wheels: q[2..].to_vec(),
        }
    }

    /// As a vector over `[Zb, θ, Zw_1 ..]`.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = vec![self.bounce, self.pitch];
        v.extend_from_slice(&self.wheels);
        v
    }

    /// Vertical displacement of the hull at `x` m from the centre of gravity: `Zb + x θ`.
    ///
    /// ```
    /// let s = halfcar_modal::ModeShape::from_slice(&[0.0, 1.0, 0.0, 0.0]);
    /// assert_eq!(s.hull_at(2.0), 2.0); // pitch, nose up
    /// ```
    pub fn hull_at(&self, x: f64) -> f64 {
        self.bounce + x * self.pitch
    }
}

/// One undamped mode.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct UndampedMode {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Natural angular frequency ω, rad/s.
    pub omega: f64,
    /// Mass-normalised shape.
    pub shape: ModeShape,
    /// Share of kinetic energy per degree of freedom.
    pub energy: EnergyFractions,
    /// What the mode is.
    pub kind: ModeKind,
    /// Relative residual `‖Kφ - ω²Mφ‖ / ((‖K‖_F + ω²‖M‖_F) ‖φ‖)`.
    pub residual: f64,
}

/// A mass-weighted component `|φ_j| √m_j` of a unit shape at or below this is rounding of an
/// exact zero (a symmetric layout's even and odd modes) and is reported as 0.
pub(crate) const ROUNDING_ZERO: f64 = 1e-13;

/// The undamped modes of `model`, ascending in frequency.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::{undamped_modes, ModeKind};
/// let modes = undamped_modes(&RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap()).unwrap();
/// assert_eq!(modes.len(), 6);
/// assert_eq!((modes[0].kind.clone(), modes[1].kind.clone()), (ModeKind::Pitch, ModeKind::Bounce));
/// assert!((modes[1].frequency_hz - 1.26).abs() < 0.01);
/// assert!(modes.iter().all(|m| m.residual < 1e-12));
/// ```
pub fn undamped_modes(model: &impl LinearModel) -> Result<Vec<UndampedMode>, ModalError> {
    undamped_modes_of(&model.matrices())
}

/// The undamped modes of the system `matrices` (diagonal positive mass matrix), ascending.
///
/// Repeated frequencies (symmetric layouts) get a canonical basis of their eigenspace, so the
/// shapes are the same whichever representation of the model produced the matrices.
pub fn undamped_modes_of(matrices: &SystemMatrices) -> Result<Vec<UndampedMode>, ModalError> {
    let mass = diagonal_mass(&matrices.mass)?;
    let n = mass.len();
    let k = &matrices.stiffness;
    let s: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let kt = Mat::<f64>::from_fn(n, n, |r, c| s[r] * k[(r, c)] * s[c]);
    let evd = kt
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ModalError::NoConvergence {
            problem: "undamped (symmetric)",
        })?;
    let lambda: Vec<f64> = evd.S().column_vector().iter().copied().collect();
    let u = evd.U();
    let mirror = Mirror::of(n, &[&matrices.mass, k]);
    let mut y = DMatrix::<Complex<f64>>::from_fn(n, n, |r, c| Complex::from(u[(r, c)]));
    for group in clusters(&lambda.iter().map(|&l| Complex::from(l)).collect::<Vec<_>>()) {
        if group.len() > 1 {
            let block =
                DMatrix::from_columns(&group.iter().map(|&c| y.column(c)).collect::<Vec<_>>());
            let canon = canonical_basis(&block, mirror.as_ref());
            for (i, &c) in group.iter().enumerate() {
                y.set_column(c, &canon.column(i));
            }
        }
    }
    if let Some(mirror) = &mirror {
        for c in 0..n {
            let pure = mirror.purify(&y.column(c).into_owned());
            y.set_column(c, &pure);
        }
    }
    let (k_norm, m_norm) = (k.norm(), matrices.mass.norm());
    let modes = (0..n)
        .map(|c| {
            let omega2 = lambda[c].max(0.0);
            let mut phi: Vec<f64> = (0..n).map(|r| y[(r, c)].re * s[r]).collect();
            let weights: Vec<f64> = (0..n).map(|r| mass[r] * phi[r] * phi[r]).collect();
            let dominant = argmax(&weights);
            if phi[dominant] < 0.0 {
                phi.iter_mut().for_each(|p| *p = -*p);
            }
            let total: f64 = weights.iter().sum();
            for (p, m) in phi.iter_mut().zip(&mass) {
                *p /= total.sqrt();
                // Rounding-level components (and -0) of an exact zero print as 0.
                if p.abs() * m.sqrt() <= ROUNDING_ZERO {
                    *p = 0.0;
                }
            }
            let energy = EnergyFractions::from_weights(&weights);
            let kind = ModeKind::classify(&energy, &phi[2..]);
            let v = DVector::from_column_slice(&phi);
            let r = k * &v - (&matrices.mass * &v) * omega2;
            let residual = r.norm() / ((k_norm + omega2 * m_norm) * v.norm());
            UndampedMode {
                frequency_hz: omega2.sqrt() / (2.0 * PI),
                omega: omega2.sqrt(),
                shape: ModeShape::from_slice(&phi),
                energy,
                kind,
                residual,
            }
        })
        .collect();
    Ok(modes)
}

/// The diagonal of `mass`, checked: off-diagonal zeros, diagonal finite and positive.
pub(crate) fn diagonal_mass(mass: &DMatrix<f64>) -> Result<Vec<f64>, ModalError> {
    for col in 0..mass.ncols() {
        for row in (0..mass.nrows()).filter(|&row| row != col) {
            let value = mass[(row, col)];
            if value != 0.0 {
                return Err(ModalError::MassNotDiagonal { row, col, value });
            }
        }
    }
    let diag: Vec<f64> = mass.diagonal().iter().copied().collect();
    for (index, &value) in diag.iter().enumerate() {
        if !(value.is_finite() && value > 0.0) {
            return Err(ModalError::NonPositiveMass { index, value });
        }
    }
    Ok(diag)
}

/// Index of the largest value; the first of values equal to it within 1e-8 relative, so that
/// rounding does not decide between the two ends of a symmetric vehicle.
pub(crate) fn argmax(values: &[f64]) -> usize {
    let best = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    values
        .iter()
        .position(|&v| v >= best - 1e-8 * best.abs())
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::{Params, RuntimeModel};

    #[test]
    fn shapes_are_mass_orthonormal() {
        let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
        let m = car.matrices();
        let modes = undamped_modes_of(&m).unwrap();
        let phi = DMatrix::from_columns(
            &modes
                .iter()
                .map(|md| DVector::from_vec(md.shape.to_vec()))
                .collect::<Vec<_>>(),
        );
        let gram = phi.transpose() * &m.mass * &phi;
        assert!((gram - DMatrix::identity(6, 6)).norm() < 1e-12);
        let diag = phi.transpose() * &m.stiffness * &phi;
        for (i, md) in modes.iter().enumerate() {
            assert!((diag[(i, i)] - md.omega * md.omega).abs() < 1e-9 * diag[(i, i)]);
        }
    }

    #[test]
    fn the_8x8_repeated_wheel_hop_pair_gets_a_canonical_basis() {
        let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
        let modes = undamped_modes(&car).unwrap();
        let p = Params::paper(4);
        let hop = ((p.kb[0] + p.kw[0]) / p.mw[0]).sqrt();
        // Two wheel patterns orthogonal to both 1 and l leave the hull still: exactly sqrt((Kb+Kw)/mw).
        let exact: Vec<_> = modes
            .iter()
            .filter(|m| (m.omega - hop).abs() < 1e-9 * hop)
            .collect();
        assert_eq!(exact.len(), 2);
        for m in &exact {
            assert!(m.shape.bounce.abs() < 1e-12 && m.shape.pitch.abs() < 1e-12);
        }
        // The layout is symmetric, so the canonical pair is one even and one odd wheel pattern.
        let w: Vec<Vec<f64>> = exact.iter().map(|m| m.shape.wheels.clone()).collect();
        let even = |w: &[f64]| (w[0] - w[3]).abs() < 1e-12 && (w[1] - w[2]).abs() < 1e-12;
        assert!(even(&w[0]) != even(&w[1]), "{w:?}");
    }

    #[test]
    fn a_non_diagonal_mass_matrix_is_refused() {
        let mut m = RuntimeModel::paper(&[1.0, -1.0]).unwrap().matrices();
        m.mass[(0, 1)] = 1.0;
        assert!(matches!(
            undamped_modes_of(&m),
            Err(ModalError::MassNotDiagonal { row: 0, col: 1, .. })
        ));
    }
}
