//! Damped modes: eigenvalues and eigenvectors of the `2n x 2n` state matrix
//! `A = [[0, I], [-M⁻¹K, -M⁻¹C]]`, with faer's general (real, non-symmetric) eigensolver.

use core::f64::consts::PI;

use faer::Mat;
use halfcar_core::{LinearModel, SystemMatrices};
use nalgebra::{Complex, DMatrix, DVector};

use crate::cluster::{Mirror, canonical_basis, clusters};
use crate::error::ModalError;
use crate::kind::{EnergyFractions, ModeKind};
use crate::modes::{ROUNDING_ZERO, argmax, diagonal_mass};

/// An eigenvalue whose imaginary part is at most this share of its magnitude is real.
pub const REAL_TOLERANCE: f64 = 1e-12;

/// A complex mode shape over `[Zb, θ, Zw_1 .. Zw_N]`: amplitude and phase per degree of freedom.
///
/// Normalised so that `Σ m_j |φ_j|² = 1` (amplitudes in 1/√kg, pitch in 1/√(kg·m²)), with the
/// component holding the most kinetic energy at phase 0.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ComplexShape {
    /// `|φ_j|`.
    pub amplitude: Vec<f64>,
    /// `arg φ_j`, degrees in (-180, 180].
    pub phase_deg: Vec<f64>,
}

impl ComplexShape {
    /// From complex components.
    ///
    /// ```
    /// use nalgebra::Complex;
    /// let s = halfcar_modal::ComplexShape::from_components(&[Complex::new(0.0, 2.0)]);
    /// assert_eq!((s.amplitude[0], s.phase_deg[0]), (2.0, 90.0));
    /// ```
    pub fn from_components(phi: &[Complex<f64>]) -> Self {
        ComplexShape {
            amplitude: phi.iter().map(|z| z.norm()).collect(),
            phase_deg: phi.iter().map(|z| z.arg().to_degrees()).collect(),
        }
    }
}

/// One complex-conjugate pair of eigenvalues `λ = -ζω_n ± iω_d`, listed once.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DampedMode {
    /// Undamped natural frequency `|λ|/2π`, Hz.
    pub natural_frequency_hz: f64,
    /// Damped frequency `|Im λ|/2π`, Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio `-Re λ/|λ|`, dimensionless.
    pub damping_ratio: f64,
    /// The eigenvalue with positive imaginary part, `[Re, Im]` in 1/s.
    pub eigenvalue: [f64; 2],
    /// The displacement part of the eigenvector.
    pub shape: ComplexShape,
    /// Share of kinetic energy per degree of freedom.
    pub energy: EnergyFractions,
    /// What the mode is.
    pub kind: ModeKind,
    /// Relative residual `‖Av - λv‖ / ((‖A‖_F + |λ|) ‖v‖)`.
    pub residual: f64,
}

/// One real eigenvalue (overdamped, non-oscillating motion).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RealMode {
    /// The eigenvalue, 1/s (negative for a stable system).
    pub eigenvalue: f64,
    /// Time constant `-1/λ`, s.
    pub time_constant_s: f64,
    /// The displacement part of the eigenvector, `Σ m_j φ_j² = 1`, dominant component positive.
    pub shape: Vec<f64>,
    /// Share of kinetic energy per degree of freedom.
    pub energy: EnergyFractions,
    /// What the motion is.
    pub kind: ModeKind,
    /// Relative residual, as for [`DampedMode::residual`].
    pub residual: f64,
}

/// All eigenvalues of the state matrix: oscillating pairs and real (overdamped) ones.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DampedModes {
    /// One entry per conjugate pair, ascending in natural frequency.
    pub pairs: Vec<DampedMode>,
    /// Real eigenvalues, ascending in magnitude (slowest first).
    pub real: Vec<RealMode>,
}

/// The damped modes of `model`.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// let d = halfcar_modal::damped_modes(&RuntimeModel::paper(&[2.38, -2.38]).unwrap()).unwrap();
/// assert_eq!(2 * d.pairs.len() + d.real.len(), 8);
/// let bounce = d.pairs.iter().find(|m| m.kind.to_string() == "bounce").unwrap();
/// assert!(bounce.damping_ratio > 0.2 && bounce.damped_frequency_hz < bounce.natural_frequency_hz);
/// ```
pub fn damped_modes(model: &impl LinearModel) -> Result<DampedModes, ModalError> {
    damped_modes_of(&model.matrices())
}

/// The damped modes of the system `matrices` (diagonal positive mass matrix).
pub fn damped_modes_of(matrices: &SystemMatrices) -> Result<DampedModes, ModalError> {
    let mass = diagonal_mass(&matrices.mass)?;
    let n = mass.len();
    let (a, _) = matrices.state_space();
    let evd = Mat::<f64>::from_fn(2 * n, 2 * n, |r, c| a[(r, c)])
        .eigen()
        .map_err(|_| ModalError::NoConvergence {
            problem: "damped (state matrix)",
        })?;
    let values: Vec<Complex<f64>> = evd.S().column_vector().iter().copied().collect();
    let u = evd.U();
    let sqrt_m: Vec<f64> = mass.iter().map(|m| m.sqrt()).collect();
    // Mass-scaled displacement parts y = M^1/2 φ of the eigenvectors we keep.
    let mut kept: Vec<(Complex<f64>, DVector<Complex<f64>>)> = Vec::new();
    for (c, &lambda) in values.iter().enumerate() {
        let real = lambda.im.abs() <= REAL_TOLERANCE * lambda.norm();
        if real || lambda.im > 0.0 {
            let lambda = if real {
                Complex::from(lambda.re)
            } else {
                lambda
            };
            let y = DVector::from_fn(n, |r, _| u[(r, c)] * sqrt_m[r]);
            kept.push((lambda, y));
        }
    }
    // Ascending natural frequency; a cluster of repeated eigenvalues keeps its canonical order.
    kept.sort_by(|p, q| p.0.norm().total_cmp(&q.0.norm()));
    let mirror = Mirror::of(n, &[&matrices.mass, &matrices.stiffness, &matrices.damping]);
    let lambdas: Vec<Complex<f64>> = kept.iter().map(|k| k.0).collect();
    let scaled = |a: &DMatrix<f64>, r: usize, c: usize| a[(r, c)] / (sqrt_m[r] * sqrt_m[c]);
    for group in clusters(&lambdas).into_iter().filter(|g| g.len() > 1) {
        // The eigenvectors the general solver returns for a repeated eigenvalue can be nearly
        // parallel (a 32-axle vehicle has one 30 times over), so their span is not trusted: the
        // eigenspace is the null space of the mass-scaled quadratic pencil
        // λ²I + λ M^-1/2 C M^-1/2 + M^-1/2 K M^-1/2 at the cluster's mean, from an SVD.
        let k = group.len();
        let lambda = group.iter().map(|&i| kept[i].0).sum::<Complex<f64>>() / k as f64;
        let lambda = if lambda.im == 0.0 || group.iter().all(|&i| kept[i].0.im == 0.0) {
            Complex::from(lambda.re)
        } else {
            lambda
        };
        let pencil = Mat::<Complex<f64>>::from_fn(n, n, |r, c| {
            let id = if r == c { 1.0 } else { 0.0 };
            lambda * lambda * id
                + lambda * scaled(&matrices.damping, r, c)
                + Complex::from(scaled(&matrices.stiffness, r, c))
        });
        let svd = pencil.svd().map_err(|_| ModalError::NoConvergence {
            problem: "damped (repeated-eigenvalue SVD)",
        })?;
        let v = svd.V();
        let block = DMatrix::from_fn(n, k, |r, c| v[(r, n - k + c)]);
        let canon = canonical_basis(&block, mirror.as_ref());
        for (j, &i) in group.iter().enumerate() {
            kept[i] = (lambda, canon.column(j).into_owned());
        }
    }
    if let Some(mirror) = &mirror {
        for k in &mut kept {
            k.1 = mirror.purify(&k.1);
        }
    }
    let a_norm = a.norm();
    let a_c = a.map(Complex::from);
    let mut pairs = Vec::new();
    let mut real = Vec::new();
    for (lambda, y) in kept {
        let weights: Vec<f64> = y.iter().map(|z| z.norm_sqr()).collect();
        let dominant = argmax(&weights);
        // Unit mass-weighted norm, dominant component real positive.
        let turn = y[dominant].conj() / (y[dominant].norm() * y.norm());
        let phi: Vec<Complex<f64>> = (0..n)
            .map(|r| {
                let z = y[r] * turn;
                if z.norm() <= ROUNDING_ZERO {
                    Complex::from(0.0)
                } else {
                    z / sqrt_m[r]
                }
            })
            .collect();
        let mut v = DVector::from_element(2 * n, Complex::from(0.0));
        for r in 0..n {
            v[r] = phi[r];
            v[n + r] = lambda * phi[r];
        }
        let residual = (&a_c * &v - &v * lambda).norm() / ((a_norm + lambda.norm()) * v.norm());
        let energy = EnergyFractions::from_weights(&weights);
        let sign: Vec<f64> = phi[2..].iter().map(|z| z.re).collect();
        let kind = ModeKind::classify(&energy, &sign);
        if lambda.im == 0.0 {
            real.push(RealMode {
                eigenvalue: lambda.re,
                time_constant_s: -1.0 / lambda.re,
                shape: phi.iter().map(|z| z.re).collect(),
                energy,
                kind,
                residual,
            });
        } else {
            let omega_n = lambda.norm();
            pairs.push(DampedMode {
                natural_frequency_hz: omega_n / (2.0 * PI),
                damped_frequency_hz: lambda.im.abs() / (2.0 * PI),
                damping_ratio: -lambda.re / omega_n,
                eigenvalue: [lambda.re, lambda.im],
                shape: ComplexShape::from_components(&phi),
                energy,
                kind,
                residual,
            });
        }
    }
    Ok(DampedModes { pairs, real })
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::{AxleParams, Params, RuntimeModel};

    #[test]
    fn eigenvalues_match_the_core_and_residuals_are_small() {
        let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
        let d = damped_modes(&car).unwrap();
        let mut mine: Vec<f64> = d
            .pairs
            .iter()
            .flat_map(|p| [p.natural_frequency_hz; 2])
            .chain(d.real.iter().map(|r| r.eigenvalue.abs() / (2.0 * PI)))
            .collect();
        let mut core: Vec<f64> = car
            .matrices()
            .eigenvalues()
            .unwrap()
            .iter()
            .map(|l| l.norm() / (2.0 * PI))
            .collect();
        mine.sort_by(f64::total_cmp);
        core.sort_by(f64::total_cmp);
        for (a, b) in mine.iter().zip(&core) {
            assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
        }
        assert!(d.pairs.iter().all(|p| p.residual < 1e-12));
    }

    #[test]
    fn heavy_damping_gives_real_eigenvalues() {
        let axle = AxleParams {
            cb: 400_000.0,
            ..AxleParams::paper()
        };
        let car = RuntimeModel::new(
            vec![2.38, -2.38],
            Params::uniform(2, 11_000.0, 57_499.2, axle),
        )
        .unwrap();
        let d = damped_modes(&car).unwrap();
        assert!(!d.real.is_empty());
        assert!(
            d.real
                .iter()
                .all(|r| r.eigenvalue < 0.0 && r.residual < 1e-12)
        );
        assert_eq!(2 * d.pairs.len() + d.real.len(), 8);
    }

    #[test]
    fn without_damping_the_pairs_are_the_undamped_modes() {
        let axle = AxleParams {
            cb: 0.0,
            ..AxleParams::paper()
        };
        let car = RuntimeModel::new(
            vec![2.38, 0.79, -0.79, -2.38],
            Params::uniform(4, 11_000.0, 57_499.2, axle),
        )
        .unwrap();
        let d = damped_modes(&car).unwrap();
        let u = crate::undamped_modes(&car).unwrap();
        for (p, m) in d.pairs.iter().zip(&u) {
            assert!((p.natural_frequency_hz - m.frequency_hz).abs() < 1e-10 * m.frequency_hz);
            assert!(p.damping_ratio.abs() < 1e-10);
            assert_eq!(p.kind, m.kind);
        }
    }
}
