//! The nonlinear model from its definitions (`halfcar_core::nonlinear`), over plain `Vec<f64>`
//! and without the library's derivative, forces, static loads or integrators: the independent
//! reference of `nonlinear` (the model's runs) and `shock_limit` (the shock-limited speed).
//!
//! ```text
//! defl_i = Zb + l_i θ - Zw_i                           (extension +)
//! F_i    = Kb defl + (defl' < 0 ? Cb : Cb_rebound) defl'
//!          + rebound_k max(0, defl - rebound_gap) - bump_k max(0, -defl - bump_gap)
//! T_i    = max(Kw (z_i - Zw_i), -P_i),   K q = -g [mb, 0, mw..], P_i = -Kw_i q_{2+i}
//! mb Zb'' = -Σ F_i,   Iy θ'' = -Σ l_i F_i,   mw_i Zw_i'' = F_i + T_i
//! ```
//!
//! The state is `[Zb, θ, Zw_1.., Zb', θ', Zw_1'..]`, measured from static equilibrium.

use halfcar_core::{Contact, Params};

/// Standard gravity, m/s², as the definitions say.
pub(crate) const G: f64 = 9.80665;

/// A vehicle as the definitions read it, SI units.
#[derive(Clone, Debug)]
pub(crate) struct Car {
    pub(crate) l: Vec<f64>,
    pub(crate) mb: f64,
    pub(crate) iy: f64,
    pub(crate) kb: Vec<f64>,
    /// Compression damping.
    pub(crate) cb: Vec<f64>,
    /// Rebound damping.
    pub(crate) cbr: Vec<f64>,
    pub(crate) kw: Vec<f64>,
    pub(crate) mw: Vec<f64>,
    /// (gap, stiffness) of the bump and rebound stops; (inf, 0) when absent.
    pub(crate) bump: Vec<(f64, f64)>,
    pub(crate) rebound: Vec<(f64, f64)>,
    /// Static tyre loads P_i, N.
    pub(crate) load: Vec<f64>,
    pub(crate) unilateral: bool,
}

impl Car {
    pub(crate) fn new(l: &[f64], p: &Params, contact: Contact) -> Car {
        let n = l.len();
        let nl = &p.nonlinear;
        let or =
            |v: &Option<Vec<f64>>, absent: &[f64]| v.clone().unwrap_or_else(|| absent.to_vec());
        let inf = vec![f64::INFINITY; n];
        let zero = vec![0.0; n];
        let zip = |a: Vec<f64>, b: Vec<f64>| a.into_iter().zip(b).collect::<Vec<_>>();
        let mut car = Car {
            l: l.to_vec(),
            mb: p.mb,
            iy: p.iy,
            kb: p.kb.clone(),
            cb: p.cb.clone(),
            cbr: or(&nl.cb_rebound, &p.cb),
            kw: p.kw.clone(),
            mw: p.mw.clone(),
            bump: zip(or(&nl.bump_gap, &inf), or(&nl.bump_k, &zero)),
            rebound: zip(or(&nl.rebound_gap, &inf), or(&nl.rebound_k, &zero)),
            load: Vec::new(),
            unilateral: contact == Contact::Unilateral,
        };
        car.load = car.static_loads();
        car
    }

    pub(crate) fn n(&self) -> usize {
        self.l.len()
    }

    /// `P_i = -Kw_i Zw_i` of the solution of `K q = -g [mb, 0, mw..]`, K the Hessian of
    /// `½ Σ Kb (Zb + l θ - Zw)² + ½ Σ Kw Zw²`.
    pub(crate) fn static_loads(&self) -> Vec<f64> {
        let n = self.n();
        let mut k = vec![vec![0.0; n + 2]; n + 2];
        for i in 0..n {
            let (kb, l) = (self.kb[i], self.l[i]);
            // The gradient of defl_i over q: [1, l, 0.., -1 at 2+i, ..].
            let mut g = vec![0.0; n + 2];
            g[0] = 1.0;
            g[1] = l;
            g[2 + i] = -1.0;
            for r in 0..n + 2 {
                for c in 0..n + 2 {
                    k[r][c] += kb * g[r] * g[c];
                }
            }
            k[2 + i][2 + i] += self.kw[i];
        }
        let mut f = vec![0.0; n + 2];
        f[0] = -G * self.mb;
        for i in 0..n {
            f[2 + i] = -G * self.mw[i];
        }
        let q = solve(k, f);
        (0..n).map(|i| -self.kw[i] * q[2 + i]).collect()
    }

    pub(crate) fn defl(&self, x: &[f64], i: usize) -> f64 {
        x[0] + self.l[i] * x[1] - x[2 + i]
    }

    pub(crate) fn defl_rate(&self, x: &[f64], i: usize) -> f64 {
        let n = self.n();
        x[n + 2] + self.l[i] * x[n + 3] - x[n + 4 + i]
    }

    /// The damper's coefficient in the direction of `rate`.
    pub(crate) fn damping(&self, i: usize, rate: f64) -> f64 {
        if rate < 0.0 { self.cb[i] } else { self.cbr[i] }
    }

    /// `F_i`, tension positive.
    pub(crate) fn suspension(&self, x: &[f64], i: usize) -> f64 {
        let (d, r) = (self.defl(x, i), self.defl_rate(x, i));
        let (bg, bk) = self.bump[i];
        let (rg, rk) = self.rebound[i];
        self.kb[i] * d + self.damping(i, r) * r + rk * (d - rg).max(0.0) - bk * (-d - bg).max(0.0)
    }

    /// `T_i`, more load positive.
    pub(crate) fn tyre(&self, x: &[f64], z: &[f64], i: usize) -> f64 {
        let t = self.kw[i] * (z[i] - x[2 + i]);
        if self.unilateral {
            t.max(-self.load[i])
        } else {
            t
        }
    }

    pub(crate) fn derivative(&self, x: &[f64], z: &[f64], dx: &mut [f64]) {
        let n = self.n();
        dx[..n + 2].copy_from_slice(&x[n + 2..]);
        let (mut sum, mut moment) = (0.0, 0.0);
        for i in 0..n {
            let f = self.suspension(x, i);
            sum += f;
            moment += self.l[i] * f;
            dx[n + 4 + i] = (f + self.tyre(x, z, i)) / self.mw[i];
        }
        dx[n + 2] = -sum / self.mb;
        dx[n + 3] = -moment / self.iy;
    }
}

/// The references' classical RK4 step over plain vectors, with its scratch: the road is read
/// at the stage times `t`, `t + h/2` and `t + h` through `road_at`.
pub(crate) struct Rk4 {
    z: Vec<f64>,
    k: [Vec<f64>; 4],
    y: Vec<f64>,
}

impl Rk4 {
    pub(crate) fn new(car: &Car) -> Rk4 {
        let states = 2 * (car.n() + 2);
        Rk4 {
            z: vec![0.0; car.n()],
            k: std::array::from_fn(|_| vec![0.0; states]),
            y: vec![0.0; states],
        }
    }

    /// Advances `x` from `t` by `h`.
    pub(crate) fn step(
        &mut self,
        car: &Car,
        x: &mut [f64],
        t: f64,
        h: f64,
        road_at: &impl Fn(f64, &mut [f64]),
    ) {
        let Rk4 { z, k, y } = self;
        let [k1, k2, k3, k4] = k;
        road_at(t, z);
        car.derivative(x, z, k1);
        road_at(t + 0.5 * h, z);
        for s in 0..x.len() {
            y[s] = x[s] + 0.5 * h * k1[s];
        }
        car.derivative(y, z, k2);
        for s in 0..x.len() {
            y[s] = x[s] + 0.5 * h * k2[s];
        }
        car.derivative(y, z, k3);
        road_at(t + h, z);
        for s in 0..x.len() {
            y[s] = x[s] + h * k3[s];
        }
        car.derivative(y, z, k4);
        for s in 0..x.len() {
            x[s] += h / 6.0 * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s]);
        }
    }
}

/// `a x = b` by Gaussian elimination with partial pivoting.
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        let (top, rest) = a.split_at_mut(c + 1);
        let pivot = &top[c];
        for (r, row) in rest.iter_mut().enumerate() {
            let f = row[c] / pivot[c];
            for (v, p) in row[c..].iter_mut().zip(&pivot[c..]) {
                *v -= f * p;
            }
            b[c + 1 + r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}
