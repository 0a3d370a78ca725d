//! Canonical bases of repeated eigenvalues.
//!
//! A symmetric layout gives exactly repeated frequencies (the two wheel-hop modes of an 8x8 that
//! neither bounce nor pitch the hull share one frequency; a uniform 32-axle model has 30). Any
//! combination of their shapes is a mode, so an eigensolver returns an arbitrary basis of the
//! eigenspace. To make reports reproducible, whatever the solver or model representation, each
//! cluster's basis is replaced by one that depends only on the eigenspace: greedily, the
//! normalised projection of the coordinate axis with the largest remaining projection (ties to the
//! lowest index), made orthogonal to those already chosen. A layout symmetric front to rear uses
//! mirror-even and mirror-odd combinations of the axes instead, so each shape is even or odd.

use nalgebra::{Complex, DMatrix, DVector};

/// Eigenvalues within this distance, relative to the largest magnitude, form one cluster. Rotating
/// a basis inside a cluster leaves a residual of at most this order.
pub(crate) const CLUSTER_TOLERANCE: f64 = 1e-10;

/// Groups the indices of `values` (in the order given) into clusters of nearly equal values.
pub(crate) fn clusters(values: &[Complex<f64>]) -> Vec<Vec<usize>> {
    let scale = values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let tol = CLUSTER_TOLERANCE * scale;
    let mut taken = vec![false; values.len()];
    let mut out = Vec::new();
    for i in 0..values.len() {
        if taken[i] {
            continue;
        }
        let group: Vec<usize> = (i..values.len())
            .filter(|&j| !taken[j] && (values[j] - values[i]).norm() <= tol)
            .collect();
        for &j in &group {
            taken[j] = true;
        }
        out.push(group);
    }
    out
}

/// The front-to-rear mirror of a half-car as a signed permutation of `[Zb, θ, Zw_1 .. Zw_N]`:
/// `(R q)_j = sign_j q_{perm_j}`, bounce kept, pitch negated, wheel `i` swapped with `N+1-i`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Mirror {
    perm: Vec<usize>,
    sign: Vec<f64>,
}

impl Mirror {
    /// The mirror of a system of `dofs` degrees of freedom, if it leaves every matrix in
    /// `matrices` unchanged (`R A Rᵀ = A` to 1e-12 relative): the layout and parameters are
    /// symmetric front to rear.
    pub(crate) fn of(dofs: usize, matrices: &[&DMatrix<f64>]) -> Option<Mirror> {
        let wheels = dofs.checked_sub(2)?;
        let mut perm = vec![0, 1];
        perm.extend((0..wheels).map(|i| 2 + wheels - 1 - i));
        let mut sign = vec![1.0; dofs];
        sign[1] = -1.0;
        let mirror = Mirror { perm, sign };
        let symmetric = matrices.iter().all(|a| {
            let ra = DMatrix::from_fn(dofs, dofs, |r, c| {
                mirror.sign[r] * mirror.sign[c] * a[(mirror.perm[r], mirror.perm[c])]
            });
            (ra - *a).norm() <= 1e-12 * a.norm()
        });
        symmetric.then_some(mirror)
    }

    /// The even or odd part of `y`, whichever is larger: for a mirror-symmetric system every
    /// mode is one or the other, so this removes the rounding that mixes them.
    pub(crate) fn purify(&self, y: &DVector<Complex<f64>>) -> DVector<Complex<f64>> {
        let ry = DVector::from_fn(y.len(), |r, _| y[self.perm[r]] * self.sign[r]);
        let half = Complex::from(0.5);
        let (even, odd) = ((y + &ry) * half, (y - &ry) * half);
        if even.norm() >= odd.norm() { even } else { odd }
    }

    /// `(e_j + s R e_j)` normalised, or `None` when it vanishes.
    fn axis(&self, j: usize, s: f64) -> Option<DVector<Complex<f64>>> {
        let mut v = DVector::from_element(self.perm.len(), Complex::from(0.0));
        v[j] += Complex::from(1.0);
        // R e_j has its entry at the row r with perm[r] = j.
        let r = self
            .perm
            .iter()
            .position(|&p| p == j)
            .expect("a permutation");
        v[r] += Complex::from(s * self.sign[r]);
        let norm = v.norm();
        (norm > 0.5).then(|| v.unscale(norm))
    }
}

/// A canonical orthonormal basis of the span of the columns of `y` (`n x k`, full column rank).
///
/// Candidates are the coordinate axes `e_j`; with a `mirror`, the mirror-even and mirror-odd
/// combinations `(e_j ± R e_j)/‖·‖` instead, so each vector of the basis is even or odd.
pub(crate) fn canonical_basis(
    y: &DMatrix<Complex<f64>>,
    mirror: Option<&Mirror>,
) -> DMatrix<Complex<f64>> {
    let (n, k) = y.shape();
    let q = orthonormalise(y);
    if k == 1 {
        return q;
    }
    let axes: Vec<DVector<Complex<f64>>> = match mirror {
        None => (0..n)
            .map(|j| {
                let mut e = DVector::from_element(n, Complex::from(0.0));
                e[j] = Complex::from(1.0);
                e
            })
            .collect(),
        Some(m) => (0..n)
            .flat_map(|j| [m.axis(j, 1.0), m.axis(j, -1.0)])
            .flatten()
            .collect(),
    };
    // Remaining projection of each candidate: P a, minus its parts along the vectors chosen so
    // far (updated as each is chosen: modified Gram-Schmidt).
    let mut remaining: Vec<DVector<Complex<f64>>> =
        axes.iter().map(|a| &q * (q.adjoint() * a)).collect();
    let mut chosen: Vec<DVector<Complex<f64>>> = Vec::with_capacity(k);
    while chosen.len() < k {
        let best = remaining.iter().map(|p| p.norm()).fold(0.0, f64::max);
        let pick = remaining
            .iter()
            .position(|p| p.norm() >= best * (1.0 - 1e-9))
            .expect("a non-empty eigenspace has a non-zero projection");
        let u = remaining[pick].unscale(remaining[pick].norm());
        for p in &mut remaining {
            let c = u.dotc(p);
            p.axpy(-c, &u, Complex::from(1.0));
        }
        chosen.push(u);
    }
    DMatrix::from_columns(&chosen)
}

/// Modified Gram-Schmidt, twice for orthogonality to rounding.
fn orthonormalise(y: &DMatrix<Complex<f64>>) -> DMatrix<Complex<f64>> {
    let mut q = y.clone();
    for _ in 0..2 {
        for c in 0..q.ncols() {
            for prev in 0..c {
                let u = q.column(prev).into_owned();
                let r = u.dotc(&q.column(c));
                q.column_mut(c).axpy(-r, &u, Complex::from(1.0));
            }
            let norm = q.column(c).norm();
            q.column_mut(c).unscale_mut(norm);
        }
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64) -> Complex<f64> {
        Complex::new(re, 0.0)
    }

    #[test]
    fn the_basis_depends_on_the_span_only() {
        // Two different bases of one plane in R^4.
        let a = DMatrix::from_column_slice(4, 2, &[1.0, -1.0, -1.0, 1.0, 0.79, -2.38, 2.38, -0.79])
            .map(c);
        let rot = DMatrix::from_row_slice(2, 2, &[0.6, -0.8, 0.8, 0.6]).map(c);
        let b = &a * rot;
        let (ca, cb) = (canonical_basis(&a, None), canonical_basis(&b, None));
        assert!((&ca - &cb).norm() < 1e-12, "{ca} vs {cb}");
        // Orthonormal, and still in the span: the projection onto span(a) leaves it unchanged.
        let id = ca.adjoint() * &ca;
        assert!((id - DMatrix::identity(2, 2).map(c)).norm() < 1e-12);
        let qa = orthonormalise(&a);
        assert!((&qa * (qa.adjoint() * &ca) - &ca).norm() < 1e-12);
    }

    #[test]
    fn with_a_mirror_each_vector_is_even_or_odd() {
        // Wheels only (bounce and pitch rows zero): the 8x8 plane orthogonal to 1 and l.
        let a = DMatrix::from_column_slice(
            6,
            2,
            &[0.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0],
        )
        .map(c);
        let mirror = Mirror::of(6, &[]).unwrap();
        let basis = canonical_basis(&a, Some(&mirror));
        for col in basis.column_iter() {
            let w: Vec<f64> = col.iter().skip(2).map(|z| z.re).collect();
            let even = (w[0] - w[3]).abs() < 1e-12 && (w[1] - w[2]).abs() < 1e-12;
            let odd = (w[0] + w[3]).abs() < 1e-12 && (w[1] + w[2]).abs() < 1e-12;
            assert!(even ^ odd, "{w:?}");
        }
    }

    #[test]
    fn clusters_group_equal_values_only() {
        let v = [c(1.0), c(2.0), c(1.0 + 1e-14), c(3.0)];
        assert_eq!(clusters(&v), vec![vec![0, 2], vec![1], vec![3]]);
    }
}
