//! The linear system behind every model: `M q̈ + C q̇ + K q = B z_r`, and its state-space form.

use nalgebra::{Complex, DMatrix};

use crate::params::Params;

/// Mass, damping, stiffness and road-input matrices of an N-axle half-car, over the degrees of
/// freedom `q = [Zb, θ, Zw_1 .. Zw_N]` (m, rad, m).
///
/// `mass`, `damping` and `stiffness` are `(N+2) x (N+2)` and symmetric; `road` is `(N+2) x N` and
/// maps the road heights under the wheels (m) to generalised forces (N): `road[(2+i, i)] = Kw_i`.
///
/// ```
/// use halfcar_core::{Params, SystemMatrices};
/// let m = SystemMatrices::assemble(&[2.38, -2.38], &Params::paper(2));
/// assert_eq!(m.mass[(0, 0)], 11_000.0);
/// assert_eq!(m.stiffness[(0, 0)], 400_000.0); // two suspension springs in parallel
/// assert_eq!(m.stiffness[(1, 1)], 2.0 * 200_000.0 * 2.38 * 2.38);
/// assert_eq!(m.road[(2, 0)], 1_250_000.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SystemMatrices {
    /// Mass matrix, diagonal: `mb`, `iy`, `mw_i` (kg, kg·m², kg).
    pub mass: DMatrix<f64>,
    /// Damping matrix (N·s/m and its rotational forms).
    pub damping: DMatrix<f64>,
    /// Stiffness matrix (N/m and its rotational forms).
    pub stiffness: DMatrix<f64>,
    /// Road-input matrix, N/m.
    pub road: DMatrix<f64>,
}

impl SystemMatrices {
    /// Assembles the matrices of the layout `positions` (m) with parameters `p`.
    #[track_caller]
    pub fn assemble(positions: &[f64], p: &Params) -> Self {
        let n = positions.len();
        assert_eq!(n, p.axles(), "one parameter set per axle");
        let dof = n + 2;
        let mut mass = DMatrix::zeros(dof, dof);
        let mut damping = DMatrix::zeros(dof, dof);
        let mut stiffness = DMatrix::zeros(dof, dof);
        let mut road = DMatrix::zeros(dof, n);
        mass[(0, 0)] = p.mb;
        mass[(1, 1)] = p.iy;
        for (i, &l) in positions.iter().enumerate() {
            let w = 2 + i;
            mass[(w, w)] = p.mw[i];
            // The suspension acts on the deflection g·q = Zb + l θ - Zw_i.
            let g = [(0, 1.0), (1, l), (w, -1.0)];
            for &(r, gr) in &g {
                for &(c, gc) in &g {
                    stiffness[(r, c)] += p.kb[i] * gr * gc;
                    damping[(r, c)] += p.cb[i] * gr * gc;
                }
            }
            stiffness[(w, w)] += p.kw[i];
            road[(w, i)] = p.kw[i];
        }
        SystemMatrices {
            mass,
            damping,
            stiffness,
            road,
        }
    }

    /// Number of degrees of freedom, N + 2.
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// State-space form `ẋ = A x + B z_r` over `x = [q, q̇]`: returns `(A, B)`.
    ///
    /// ```
    /// use halfcar_core::{Params, SystemMatrices};
    /// let (a, b) = SystemMatrices::assemble(&[1.0, -1.0], &Params::paper(2)).state_space();
    /// assert_eq!((a.nrows(), b.ncols()), (8, 2));
    /// assert_eq!(a[(0, 4)], 1.0);
    /// ```
    pub fn state_space(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.dofs();
        let axles = self.road.ncols();
        let inv_m = DMatrix::from_diagonal(&self.mass.diagonal().map(|m| 1.0 / m));
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n))
            .copy_from(&(-&inv_m * &self.stiffness));
        a.view_mut((n, n), (n, n))
            .copy_from(&(-&inv_m * &self.damping));
        let mut b = DMatrix::zeros(2 * n, axles);
        b.view_mut((n, 0), (n, axles))
            .copy_from(&(&inv_m * &self.road));
        (a, b)
    }

    /// Eigenvalues of the state matrix `A` (1/s), in no particular order.
    ///
    /// faer's QR algorithm, not nalgebra's: nalgebra's Schur iteration has no exceptional shifts
    /// and never returns on some heavily damped symmetric layouts (six axles 1 m apart at
    /// 80 kN·s/m). Should faer too report no convergence, nalgebra is tried with an iteration cap;
    /// `None` when that gives up too. Without the `faer` feature only nalgebra's capped iteration
    /// runs.
    ///
    /// ```
    /// use halfcar_core::{Params, SystemMatrices};
    /// let mut p = Params::paper(6);
    /// p.cb = vec![80_000.0; 6];
    /// let m = SystemMatrices::assemble(&[3.0, 2.0, 1.0, -1.0, -2.0, -3.0], &p);
    /// let eig = m.eigenvalues().expect("converges");
    /// assert_eq!(eig.len(), 16);
    /// assert!(eig.iter().all(|l| l.re < 0.0));
    /// ```
    pub fn eigenvalues(&self) -> Option<Vec<Complex<f64>>> {
        let (a, _) = self.state_space();
        let n = a.nrows();
        #[cfg(feature = "faer")]
        {
            let f = faer::Mat::<f64>::from_fn(n, n, |r, c| a[(r, c)]);
            if let Ok(values) = f.eigenvalues() {
                return Some(values);
            }
        }
        nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 100 * n)
            .map(|s| s.complex_eigenvalues().iter().copied().collect())
    }

    /// The largest step (s) for which classic RK4 is stable on this system: the smallest, over the
    /// eigenvalues λ of `A`, of the distance along the ray of λ to the edge of RK4's stability
    /// region `|1 + z + z²/2 + z³/6 + z⁴/24| <= 1`.
    ///
    /// ```
    /// use halfcar_core::{Params, SystemMatrices};
    /// let limit = SystemMatrices::assemble(&[2.38, -2.38], &Params::paper(2)).rk4_stability_limit();
    /// assert!(limit > 1e-3 && limit < 0.05);
    /// ```
    pub fn rk4_stability_limit(&self) -> f64 {
        let Some(eigenvalues) = self.eigenvalues() else {
            return self.rk4_stability_bound();
        };
        // A conjugate pair has one limit: the region is symmetric about the real axis.
        eigenvalues
            .into_iter()
            .filter(|l| l.norm() > 0.0 && l.im >= 0.0)
            .map(|l| rk4_ray_limit(l / l.norm()) / l.norm())
            .fold(f64::INFINITY, f64::min)
    }
}

/// The radius of the largest left half-disk inside RK4's stability region: the shortest ray
/// limit over the left half-plane (2.61559 at 122.7°; the test scans 18 001 directions).
const RK4_HALF_DISK: f64 = 2.6155;

impl SystemMatrices {
    /// A step (s) at which RK4 is surely stable, from a bound on the spectral radius alone: the
    /// eigenvalues of a passive model lie in the left half-plane within `ρ(A)`, so any `dt`
    /// with `ρ(A) dt <= 2.6155` is inside the region. The bound is `‖A'‖∞` of `A` in
    /// mass-scaled coordinates with velocities scaled by `σ = √‖K̃‖∞`, which balances the two
    /// blocks: `ρ(A) <= √‖K̃‖∞ + ‖C̃‖∞` with `K̃ = M^-1/2 K M^-1/2`, `C̃` likewise. Below
    /// [`SystemMatrices::rk4_stability_limit`] (1.5-3.6x below it on Table 1 layouts) and much cheaper:
    /// no eigenvalues.
    ///
    /// ```
    /// use halfcar_core::{Params, SystemMatrices};
    /// let m = SystemMatrices::assemble(&[2.38, -2.38], &Params::paper(2));
    /// assert!(m.rk4_stability_bound() < m.rk4_stability_limit());
    /// ```
    pub fn rk4_stability_bound(&self) -> f64 {
        let root: Vec<f64> = self.mass.diagonal().iter().map(|m| m.sqrt()).collect();
        let scaled_norm = |x: &DMatrix<f64>| {
            (0..x.nrows())
                .map(|r| {
                    (0..x.ncols())
                        .map(|c| (x[(r, c)] / (root[r] * root[c])).abs())
                        .sum::<f64>()
                })
                .fold(0.0, f64::max)
        };
        let radius = scaled_norm(&self.stiffness).sqrt() + scaled_norm(&self.damping);
        RK4_HALF_DISK / radius
    }
}

/// Distance r along the unit direction `d` at which `|R(r d)|` first exceeds 1 for RK4's
/// amplification factor R; infinite never happens for a left-half-plane or imaginary direction.
fn rk4_ray_limit(d: Complex<f64>) -> f64 {
    ray_limit_scanned(d, 1e-2)
}

/// [`rk4_ray_limit`] with the scan step as a parameter (the tests check a coarse scan against a
/// fine one). `|R|²` rather than `|R|`: no square root (`hypot`) in the loop, which every
/// validation of a run pays.
fn ray_limit_scanned(d: Complex<f64>, step: f64) -> f64 {
    let outside = |r: f64| {
        let z = d * r;
        let amp = Complex::new(1.0, 0.0) + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
        amp.norm_sqr() > 1.0 + 2e-15
    };
    // Near the imaginary axis |R| dips below 1 at once; scan for the first exit, then bisect.
    let mut r = step;
    while r < 4.0 {
        if outside(r) {
            let (mut lo, mut hi) = (r - step, r);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if outside(mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return lo;
        }
        r += step;
    }
    // A right-half-plane direction is unstable at any step: report the smallest step scanned.
    0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_half_disk_is_inside_the_region() {
        let shortest = (0..=18_000)
            .map(|k| {
                let angle = core::f64::consts::FRAC_PI_2 * (1.0 + k as f64 / 9_000.0);
                ray_limit_scanned(Complex::from_polar(1.0, angle), 1e-3)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            (RK4_HALF_DISK..RK4_HALF_DISK + 1e-3).contains(&shortest),
            "{shortest}"
        );
    }

    #[test]
    fn the_norm_bound_is_below_the_eigenvalue_limit() {
        // What the bound claims: every eigenvalue within RK4_HALF_DISK / bound of the origin.
        let layouts: [(&[f64], f64); 4] = [
            (&[2.38, -2.38], 28_000.0),
            (&[2.38, 0.79, -0.79, -2.38], 28_000.0),
            (&[2.38, 0.79, -0.79, -2.38], 5_000.0),
            (&[3.0, 2.0, 1.0, -1.0, -2.0, -3.0], 80_000.0),
        ];
        for (axles, cb) in layouts {
            let mut p = Params::paper(axles.len());
            p.cb = vec![cb; axles.len()];
            let m = SystemMatrices::assemble(axles, &p);
            let (exact, bound) = (m.rk4_stability_limit(), m.rk4_stability_bound());
            let radius = m
                .eigenvalues()
                .unwrap()
                .iter()
                .map(|l| l.norm())
                .fold(0.0, f64::max);
            assert!(radius <= RK4_HALF_DISK / bound, "{axles:?}: ρ = {radius}");
            assert!(
                bound > 0.0 && bound < exact,
                "{axles:?}: bound {bound} exact {exact}"
            );
            assert!(
                bound > 0.05 * exact,
                "{axles:?}: bound {bound} too pessimistic against {exact}"
            );
        }
    }

    #[test]
    fn the_coarse_scan_finds_the_first_exit_of_a_fine_one() {
        for k in 0..=2000 {
            let angle = core::f64::consts::FRAC_PI_2 * (1.0 + k as f64 / 2000.0);
            let d = Complex::from_polar(1.0, angle);
            let (coarse, fine) = (rk4_ray_limit(d), ray_limit_scanned(d, 1e-4));
            assert!(
                (coarse - fine).abs() < 1e-12,
                "angle {angle}: {coarse} vs {fine}"
            );
        }
    }

    #[test]
    fn rk4_limits_on_the_axes_match_the_textbook() {
        // Real axis: 2.7853; imaginary axis: 2 sqrt 2.
        assert!((rk4_ray_limit(Complex::new(-1.0, 0.0)) - 2.785_293_563).abs() < 1e-6);
        assert!((rk4_ray_limit(Complex::new(0.0, 1.0)) - 8f64.sqrt()).abs() < 2e-3);
    }

    #[test]
    fn matrices_are_symmetric_and_statics_balance() {
        let p = Params::paper(3);
        let m = SystemMatrices::assemble(&[2.0, 0.5, -1.5], &p);
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        // Lifting everything by h is balanced by the road lifted by h: K·1 = B·1.
        let ones_q = nalgebra::DVector::from_element(5, 1.0);
        let ones_r = nalgebra::DVector::from_element(3, 1.0);
        let mut lift = ones_q.clone();
        lift[1] = 0.0;
        assert!((&m.stiffness * &lift - &m.road * &ones_r).norm() < 1e-6);
    }
}
