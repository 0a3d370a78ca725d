//! A damped BFGS model of the curvature of the Lagrangian (Powell's damping keeps it positive
//! definite, which the QP needs): the linearised peaks alone see no curvature, and a trust region
//! on a piecewise-linear model crawls into a smooth minimum.

/// A symmetric positive definite `m x m` matrix, row-major, updated from steps and gradient
/// changes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Bfgs {
    m: usize,
    b: Vec<f64>,
}

impl Bfgs {
    /// `mu I`.
    pub fn new(m: usize, mu: f64) -> Self {
        let mut b = vec![0.0; m * m];
        for i in 0..m {
            b[i * m + i] = mu;
        }
        Bfgs { m, b }
    }

    /// The matrix, row-major.
    pub fn matrix(&self) -> &[f64] {
        &self.b
    }

    fn times(&self, s: &[f64]) -> Vec<f64> {
        (0..self.m)
            .map(|i| (0..self.m).map(|j| self.b[i * self.m + j] * s[j]).sum())
            .collect()
    }

    /// Updates with the step `s` and the change `y` of the gradient of the Lagrangian over it.
    /// Where `sᵀy` is below `0.2 sᵀBs` (negative curvature, or a kink), `y` is blended with `Bs`
    /// (Powell) so the matrix stays positive definite.
    pub fn update(&mut self, s: &[f64], y: &[f64]) {
        let bs = self.times(s);
        let sbs: f64 = s.iter().zip(&bs).map(|(a, b)| a * b).sum();
        if sbs.is_nan() || sbs <= 1e-300 {
            return;
        }
        let sy: f64 = s.iter().zip(y).map(|(a, b)| a * b).sum();
        let theta = if sy < 0.2 * sbs {
            0.8 * sbs / (sbs - sy)
        } else {
            1.0
        };
        let r: Vec<f64> = y
            .iter()
            .zip(&bs)
            .map(|(y, b)| theta * y + (1.0 - theta) * b)
            .collect();
        let sr: f64 = s.iter().zip(&r).map(|(a, b)| a * b).sum();
        if sr.is_nan() || sr <= 0.0 || !r.iter().all(|v| v.is_finite()) {
            return;
        }
        let m = self.m;
        for i in 0..m {
            for j in 0..m {
                self.b[i * m + j] += r[i] * r[j] / sr - bs[i] * bs[j] / sbs;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn learns_a_quadratic_and_stays_positive_definite() {
        // f = ½ xᵀ H x with H = [[4, 1], [1, 2]]: y = H s exactly.
        let h = [4.0, 1.0, 1.0, 2.0];
        let mut b = Bfgs::new(2, 1e-3);
        for s in [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]] {
            let y = [h[0] * s[0] + h[1] * s[1], h[2] * s[0] + h[3] * s[1]];
            b.update(&s, &y);
        }
        // Secant condition on the last step.
        let bs = b.times(&[1.0, 1.0]);
        assert!(
            (bs[0] - 5.0).abs() < 1e-9 && (bs[1] - 3.0).abs() < 1e-9,
            "{bs:?}"
        );
        // Negative curvature is damped, not taken.
        b.update(&[1.0, 0.0], &[-3.0, 0.0]);
        let m = b.matrix();
        assert!(m[0] > 0.0 && m[0] * m[3] - m[1] * m[2] > 0.0);
    }
}
