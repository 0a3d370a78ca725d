//! Road-to-response frequency response at a given speed.
//!
//! A unit harmonic road `z_r1 = e^{iωt}` (m) under the front wheel reaches wheel `i` with the
//! delay `τ_i = (l_1 - l_i)/v`, so `z_ri = e^{-iωτ_i} e^{iωt}` and the response `q = X e^{iωt}`
//! solves `(K - ω²M + iωC) X = B d(ω)` with `d_i = e^{-iωτ_i}`. The delays are what make a
//! multi-axle vehicle filter its own input (wheelbase filtering): at some frequencies the wheels
//! cancel in bounce or in pitch.

use core::f64::consts::PI;

use halfcar_core::check::{Allowed, OutOfRange, above, count_in, positive};
use halfcar_core::error::Num;
use halfcar_core::{Channel, LinearModel, SystemMatrices};
use nalgebra::Complex;

use crate::error::ModalError;

/// The highest frequency a response is computed at, Hz ([`FrfOptions::validate`]).
pub const MAX_FRF_HZ: f64 = 1e9;

/// Grid and speed of a frequency response.
///
/// ```
/// let o = halfcar_modal::FrfOptions::default();
/// assert_eq!((o.f_min_hz, o.f_max_hz, o.points), (0.1, 50.0, 400));
/// let grid = o.grid().unwrap();
/// assert!((grid[399] - 50.0).abs() < 1e-12 && (grid[0] - 0.1).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FrfOptions {
    /// Vehicle speed, m/s (finite, > 0).
    pub speed: f64,
    /// Lowest frequency of the log-spaced grid, Hz (> 0).
    pub f_min_hz: f64,
    /// Highest frequency, Hz (> `f_min_hz`).
    pub f_max_hz: f64,
    /// Number of grid points (2 to 100 000).
    pub points: usize,
}

impl Default for FrfOptions {
    /// 40 km/h, 0.1 to 50 Hz, 400 points.
    fn default() -> Self {
        FrfOptions {
            speed: 40.0 / 3.6,
            f_min_hz: 0.1,
            f_max_hz: 50.0,
            points: 400,
        }
    }
}

impl FrfOptions {
    /// Checks every option; the error names the field and its allowed range.
    ///
    /// ```
    /// let o = halfcar_modal::FrfOptions { f_max_hz: 0.05, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().to_string(), "f_max_hz = 0.05: allowed range is finite and > f_min_hz (0.1 Hz)");
    /// ```
    pub fn validate(&self) -> Result<(), ModalError> {
        positive("speed", self.speed, "m/s")?;
        positive("f_min_hz", self.f_min_hz, "Hz")?;
        let allowed = Allowed::from("finite and > ")
            .value_of("f_min_hz")
            .then(format!(" ({} Hz)", Num(self.f_min_hz)));
        above("f_max_hz", self.f_max_hz, self.f_min_hz, allowed)?;
        // Ride dynamics end below 1 kHz (a random road of nmax = 1e6 cycle/m at 1000 m/s reaches
        // 1e9 Hz); far above, ω⁴ M² overflows in the solve and the
        // grid point would be reported as a resonance it is not.
        if self.f_max_hz > MAX_FRF_HZ {
            let allowed = format!("at most {} Hz", Num(MAX_FRF_HZ));
            return Err(OutOfRange::new("f_max_hz", self.f_max_hz, allowed).into());
        }
        count_in("points", self.points, 2, 100_000)?;
        Ok(())
    }

    /// The log-spaced grid, Hz, both ends included.
    pub fn grid(&self) -> Result<Vec<f64>, ModalError> {
        self.validate()?;
        let (a, b) = (self.f_min_hz.ln(), self.f_max_hz.ln());
        let last = (self.points - 1) as f64;
        Ok((0..self.points)
            .map(|k| match k {
                0 => self.f_min_hz,
                k if k + 1 == self.points => self.f_max_hz,
                k => (a + (b - a) * k as f64 / last).exp(),
            })
            .collect())
    }
}

/// Complex responses to a unit road under the front wheel, one value per frequency.
///
/// ```
/// use halfcar_core::RuntimeModel;
/// use halfcar_modal::{frequency_response, FrfOptions};
/// let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
/// let frf = frequency_response(&car, &FrfOptions::default()).unwrap();
/// assert_eq!(frf.f_hz.len(), 400);
/// assert!((frf.bounce[0].norm() - 1.0).abs() < 0.05); // quasi-static: the hull follows the road
/// assert_eq!(&frf.header()[..5], ["f_hz", "bounce_mag", "bounce_phase", "pitch_mag", "pitch_phase"]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Frf {
    /// Speed, m/s.
    pub speed: f64,
    /// Frequencies, Hz.
    pub f_hz: Vec<f64>,
    /// Hull bounce, m per m of road.
    pub bounce: Vec<Complex<f64>>,
    /// Hull pitch (nose up positive), rad per m of road.
    pub pitch: Vec<Complex<f64>>,
    /// Hull vertical acceleration at the centre of gravity, `-ω² Zb`, (m/s²) per m of road.
    pub acceleration: Vec<Complex<f64>>,
    /// Suspension deflection `Zb + l_i θ - Zw_i` per axle (outer index) and frequency, m per m.
    pub deflection: Vec<Vec<Complex<f64>>>,
    /// Dynamic tyre force `Kw_i (z_ri - Zw_i)` (compression positive) per axle, N per m of road.
    pub tyre_force: Vec<Vec<Complex<f64>>>,
}

impl Frf {
    /// Every output with its values, bounce and pitch first, then the hull's acceleration, the
    /// deflections and the tyre forces: the columns of the CSV, named by their [`Channel`].
    ///
    /// ```
    /// # use halfcar_core::{Channel, RuntimeModel};
    /// # use halfcar_modal::{frequency_response, FrfOptions};
    /// let frf = frequency_response(&RuntimeModel::paper(&[2.38, -2.38]).unwrap(), &FrfOptions::default()).unwrap();
    /// let names: Vec<String> = frf.channels().map(|(c, _)| c.name()).collect();
    /// assert_eq!(names, ["bounce", "pitch", "bounce_accel", "defl1", "defl2", "ftyre1", "ftyre2"]);
    /// ```
    pub fn channels(&self) -> impl Iterator<Item = (Channel, &[Complex<f64>])> + '_ {
        let hull = [
            (Channel::Bounce, self.bounce.as_slice()),
            (Channel::Pitch, &self.pitch),
            (Channel::BounceAccel, &self.acceleration),
        ];
        let deflections = self.deflection.iter().enumerate();
        let tyres = self.tyre_force.iter().enumerate();
        hull.into_iter()
            .chain(deflections.map(|(i, d)| (Channel::Deflection(i), d.as_slice())))
            .chain(tyres.map(|(i, f)| (Channel::TyreForce(i), f.as_slice())))
    }

    /// The values of `channel`; `None` for a channel a frequency response does not have (time,
    /// the wheels, the road, the seat) and for an axle beyond the vehicle's.
    ///
    /// ```
    /// # use halfcar_core::{Channel, RuntimeModel};
    /// # use halfcar_modal::{frequency_response, FrfOptions};
    /// let frf = frequency_response(&RuntimeModel::paper(&[2.38, -2.38]).unwrap(), &FrfOptions::default()).unwrap();
    /// assert_eq!(frf.values(Channel::TyreForce(1)), Some(frf.tyre_force[1].as_slice()));
    /// assert_eq!(frf.values(Channel::TyreForce(2)), None);
    /// assert_eq!(frf.values(Channel::Time), None);
    /// ```
    pub fn values(&self, channel: Channel) -> Option<&[Complex<f64>]> {
        match channel {
            Channel::Bounce => Some(&self.bounce),
            Channel::Pitch => Some(&self.pitch),
            Channel::BounceAccel => Some(&self.acceleration),
            Channel::Deflection(i) => self.deflection.get(i).map(Vec::as_slice),
            Channel::TyreForce(i) => self.tyre_force.get(i).map(Vec::as_slice),
            _ => None,
        }
    }

    /// The unit of `channel`'s magnitude, per m of road: `m/m`, `rad/m`, `(m/s^2)/m`, `N/m`.
    ///
    /// ```
    /// use halfcar_core::Channel;
    /// assert_eq!(halfcar_modal::Frf::unit(Channel::BounceAccel), "(m/s^2)/m");
    /// assert_eq!(halfcar_modal::Frf::unit(Channel::TyreForce(0)), "N/m");
    /// ```
    pub fn unit(channel: Channel) -> String {
        match channel.unit() {
            u if u.contains('/') => format!("({u})/m"),
            u => format!("{u}/m"),
        }
    }

    /// CSV header: `f_hz`, then `<channel>_mag`, `<channel>_phase` for each channel.
    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["f_hz".to_string()];
        for (c, _) in self.channels() {
            h.push(format!("{c}_mag"));
            h.push(format!("{c}_phase"));
        }
        h
    }

    /// One row per frequency matching [`Frf::header`]: Hz, then magnitude and phase (degrees,
    /// wrapped to (-180, 180]) of each channel. Each row is made as it is asked for, so that a
    /// table of every row (as large as the response itself) is never held beside it.
    ///
    /// ```
    /// # use halfcar_core::RuntimeModel;
    /// # use halfcar_modal::{frequency_response, FrfOptions};
    /// let frf = frequency_response(&RuntimeModel::paper(&[2.38, -2.38]).unwrap(), &FrfOptions::default()).unwrap();
    /// let rows: Vec<Vec<f64>> = frf.rows().collect();
    /// assert_eq!(rows.len(), frf.f_hz.len());
    /// assert_eq!(rows[7].len(), frf.header().len());
    /// assert_eq!((rows[7][0], rows[7][1]), (frf.f_hz[7], frf.bounce[7].norm()));
    /// ```
    pub fn rows(&self) -> impl ExactSizeIterator<Item = Vec<f64>> + '_ {
        let channels: Vec<_> = self.channels().collect();
        (0..self.f_hz.len()).map(move |k| {
            let mut row = Vec::with_capacity(1 + 2 * channels.len());
            row.push(self.f_hz[k]);
            for (_, values) in &channels {
                row.push(values[k].norm());
                row.push(phase_deg(values[k]));
            }
            row
        })
    }

    /// Index of the largest magnitude of `values` (a channel's values).
    ///
    /// ```
    /// # use halfcar_core::RuntimeModel;
    /// # use halfcar_modal::{frequency_response, FrfOptions};
    /// # let frf = frequency_response(&RuntimeModel::paper(&[2.38, -2.38]).unwrap(), &FrfOptions::default()).unwrap();
    /// let k = frf.peak(&frf.pitch);
    /// assert!(frf.f_hz[k] > 0.5 && frf.f_hz[k] < 2.0);
    /// ```
    pub fn peak(&self, values: &[Complex<f64>]) -> usize {
        crate::modes::argmax(&values.iter().map(|z| z.norm()).collect::<Vec<_>>())
    }
}

/// Phase of `z` in degrees, (-180, 180].
///
/// ```
/// assert_eq!(halfcar_modal::phase_deg(nalgebra::Complex::new(0.0, -1.0)), -90.0);
/// ```
pub fn phase_deg(z: Complex<f64>) -> f64 {
    let p = z.arg().to_degrees();
    if p <= -180.0 { p + 360.0 } else { p }
}

/// The frequency response of `model` on the grid and at the speed of `options`.
pub fn frequency_response(
    model: &impl LinearModel,
    options: &FrfOptions,
) -> Result<Frf, ModalError> {
    let grid = options.grid()?;
    frequency_response_at(&model.matrices(), model.positions(), options.speed, &grid)
}

/// The frequency response of the system `matrices` with axles at `positions` (m, front first) at
/// `speed` (m/s) for each frequency of `f_hz` (Hz, >= 0; 0 gives the static response).
#[track_caller]
pub fn frequency_response_at(
    matrices: &SystemMatrices,
    positions: &[f64],
    speed: f64,
    f_hz: &[f64],
) -> Result<Frf, ModalError> {
    let mut solver = Solver::new(matrices, positions, speed)?;
    let axles = positions.len();
    let mut frf = Frf {
        speed,
        f_hz: f_hz.to_vec(),
        bounce: Vec::with_capacity(f_hz.len()),
        pitch: Vec::with_capacity(f_hz.len()),
        acceleration: Vec::with_capacity(f_hz.len()),
        deflection: vec![Vec::with_capacity(f_hz.len()); axles],
        tyre_force: vec![Vec::with_capacity(f_hz.len()); axles],
    };
    let mut x = vec![Complex::from(0.0); solver.dofs()];
    let mut d = vec![Complex::from(0.0); axles];
    for &f in f_hz {
        let w = 2.0 * PI * f;
        solver.phasors(w, &mut d);
        solver.forcing(&d, &mut x);
        if !solver.solve(w, &mut x) {
            return Err(ModalError::Singular { f_hz: f });
        }
        frf.bounce.push(x[0]);
        frf.pitch.push(x[1]);
        frf.acceleration.push(acceleration(&x, w));
        for (i, &l) in positions.iter().enumerate() {
            frf.deflection[i].push(deflection(&x, l, i));
            frf.tyre_force[i].push(tyre_force(&x, d[i], solver.kw[i], i));
        }
    }
    Ok(frf)
}

/// The response of a system to the road at one frequency after another: the matrices flattened
/// once, one factorisation of `A = K - ω²M + iωC` per frequency in buffers kept across
/// frequencies, and its solves. [`frequency_response_at`] stores what it solves; the optimiser's
/// RMS objectives integrate it as they go ([`crate::optimise`]), with the damping derivatives
/// from the same factors: `dX/dc = -A⁻¹ (iω ∂C/∂c) X`, where a damper `c_i` between the hull point
/// above axle `i` and its wheel adds `c_i v_i v_iᵀ` to `C` (`v_i = e_bounce + l_i e_pitch -
/// e_wheel_i`), so `(∂C/∂c_i) X = v_i · (deflection i)`.
pub(crate) struct Solver {
    n: usize,
    axles: usize,
    /// Axle positions, m, front first.
    pub positions: Vec<f64>,
    /// Each wheel's delay behind the front wheel, s.
    delay: Vec<f64>,
    /// Tyre stiffness per wheel, N/m (the road matrix's entries).
    pub kw: Vec<f64>,
    /// `M`, `C`, `K` (n×n) and `B` (n×axles), row-major.
    mf: Vec<f64>,
    cf: Vec<f64>,
    kf: Vec<f64>,
    bf: Vec<f64>,
    /// Wheels coupled only through the hull (the half-car's arrowhead): eliminated exactly.
    arrow: bool,
    /// The entries of `A` its factorisation reads: with an arrowhead the hull's rows and columns
    /// and the diagonal (the rest stays 0), else all.
    entries: Vec<usize>,
    z: Vec<Complex<f64>>,
    piv: Vec<usize>,
    schur: lu::Arrow,
}

impl Solver {
    /// The solver of the system `matrices` with axles at `positions` (m, front first) at `speed`
    /// (m/s).
    #[track_caller]
    pub fn new(
        matrices: &SystemMatrices,
        positions: &[f64],
        speed: f64,
    ) -> Result<Solver, ModalError> {
        let n = matrices.dofs();
        let axles = positions.len();
        assert_eq!(matrices.road.ncols(), axles, "one road input per axle");
        positive("speed", speed, "m/s")?;
        let (m, c, k, b) = (
            &matrices.mass,
            &matrices.damping,
            &matrices.stiffness,
            &matrices.road,
        );
        let arrow = (2..n).all(|r| {
            (2..n).all(|s| r == s || (m[(r, s)] == 0.0 && c[(r, s)] == 0.0 && k[(r, s)] == 0.0))
        });
        let flat = |a: &nalgebra::DMatrix<f64>| -> Vec<f64> {
            (0..n * n).map(|q| a[(q / n, q % n)]).collect()
        };
        Ok(Solver {
            n,
            axles,
            positions: positions.to_vec(),
            delay: positions
                .iter()
                .map(|l| (positions[0] - l) / speed)
                .collect(),
            kw: (0..axles).map(|i| b[(2 + i, i)]).collect(),
            mf: flat(m),
            cf: flat(c),
            kf: flat(k),
            bf: (0..n * axles).map(|q| b[(q / axles, q % axles)]).collect(),
            arrow,
            entries: (0..n * n)
                .filter(|&q| !arrow || q / n < 2 || q % n < 2 || q / n == q % n)
                .collect(),
            z: vec![Complex::from(0.0); n * n],
            piv: vec![0usize; n],
            schur: lu::Arrow::new(n),
        })
    }

    /// Degrees of freedom: bounce, pitch, one per wheel.
    pub fn dofs(&self) -> usize {
        self.n
    }

    /// The road under each wheel at `w` rad/s for a unit road under the front one,
    /// `d_i = e^{-iωτ_i}`.
    pub fn phasors(&self, w: f64, d: &mut [Complex<f64>]) {
        for (di, t) in d.iter_mut().zip(&self.delay) {
            *di = Complex::from_polar(1.0, -w * t);
        }
    }

    /// The road's forcing `B d` for the road `d` under the wheels.
    pub fn forcing(&self, d: &[Complex<f64>], x: &mut [Complex<f64>]) {
        let axles = self.axles;
        for (r, xr) in x.iter_mut().enumerate() {
            *xr = (0..axles).map(|i| d[i] * self.bf[r * axles + i]).sum();
        }
    }

    /// Factors `A` at `w` rad/s and solves `A X = x` in place; `false` when the solution is not
    /// finite (a singular system).
    pub fn solve(&mut self, w: f64, x: &mut [Complex<f64>]) -> bool {
        for &q in &self.entries {
            self.z[q] = Complex::new(self.kf[q] - w * w * self.mf[q], w * self.cf[q]);
        }
        if self.arrow {
            self.schur.factor(&self.z);
            self.schur.solve(&self.z, x, 1);
        } else {
            lu::factor(&mut self.z, self.n, &mut self.piv);
            lu::solve(&self.z, self.n, &self.piv, x, 1);
        }
        x.iter().all(|v| v.re.is_finite() && v.im.is_finite())
    }

    /// The derivatives `dX/dc_g` (row-major n×groups, per N·s/m) of the solution `x` of the
    /// last [`Solver::solve`] at `w` rad/s, for the damping parameters `groups` (each a list of
    /// 0-based axles whose dampers move together), from the same factors.
    pub fn derivatives(
        &self,
        w: f64,
        x: &[Complex<f64>],
        groups: &[Vec<usize>],
        dx: &mut [Complex<f64>],
    ) {
        let ng = groups.len();
        // -(iω ∂C/∂c_g) X per group, one column each.
        dx.fill(Complex::from(0.0));
        for (g, axles_g) in groups.iter().enumerate() {
            for &i in axles_g {
                let a = deflection(x, self.positions[i], i) * Complex::new(0.0, -w);
                dx[g] += a;
                dx[ng + g] += a * self.positions[i];
                dx[(2 + i) * ng + g] -= a;
            }
        }
        if self.arrow {
            self.schur.solve(&self.z, dx, ng);
        } else {
            lu::solve(&self.z, self.n, &self.piv, dx, ng);
        }
    }
}

/// The suspension deflection `Zb + l θ - Zw_i` of axle `i` at `l` m in the response `x`.
#[inline]
pub(crate) fn deflection(x: &[Complex<f64>], l: f64, i: usize) -> Complex<f64> {
    x[0] + x[1] * l - x[2 + i]
}

/// The dynamic tyre force `Kw_i (z_ri - Zw_i)` of wheel `i` in the response `x`, the road at
/// `road` under it (0 for a derivative: the road does not move with the damping).
#[inline]
pub(crate) fn tyre_force(
    x: &[Complex<f64>],
    road: Complex<f64>,
    kw: f64,
    i: usize,
) -> Complex<f64> {
    (road - x[2 + i]) * kw
}

/// The hull's vertical acceleration at the centre of gravity, `-ω² Zb`.
#[inline]
pub(crate) fn acceleration(x: &[Complex<f64>], w: f64) -> Complex<f64> {
    x[0] * (-w * w)
}

/// Dense LU with partial pivoting of a small complex matrix in a row-major buffer: no
/// allocation per frequency, which is what the optimiser's thousands of solves per evaluation
/// spend most on with a general-purpose solver.
mod lu {
    use nalgebra::Complex;

    /// Factors `a` (n×n) in place, `L` below the diagonal (unit diagonal), `U` on and above;
    /// `piv[k]` is the row swapped into row `k`. A zero pivot is left in place: the solve then
    /// gives non-finite values, which the caller reports as a singular system.
    pub fn factor(a: &mut [Complex<f64>], n: usize, piv: &mut [usize]) {
        for k in 0..n {
            let p = (k..n)
                .max_by(|&i, &j| a[i * n + k].norm_sqr().total_cmp(&a[j * n + k].norm_sqr()))
                .unwrap_or(k);
            piv[k] = p;
            if p != k {
                for s in 0..n {
                    a.swap(k * n + s, p * n + s);
                }
            }
            let pivot = a[k * n + k];
            for i in k + 1..n {
                let l = a[i * n + k] / pivot;
                a[i * n + k] = l;
                for s in k + 1..n {
                    let u = a[k * n + s];
                    a[i * n + s] -= l * u;
                }
            }
        }
    }

    /// The solve of an arrowhead matrix (two hull rows and columns full, the wheels' block
    /// diagonal) by the Schur complement on the hull: `S = A_hh - A_hw D⁻¹ A_wh` (2×2).
    pub struct Arrow {
        n: usize,
        /// `1 / a_ii` per wheel.
        inv: Vec<Complex<f64>>,
        /// `S⁻¹`, row-major.
        s_inv: [Complex<f64>; 4],
    }

    impl Arrow {
        pub fn new(n: usize) -> Self {
            Arrow {
                n,
                inv: vec![Complex::from(0.0); n],
                s_inv: [Complex::from(0.0); 4],
            }
        }

        /// Prepares the solves with `a` (n×n row-major, arrowhead). A singular matrix gives
        /// non-finite solutions.
        pub fn factor(&mut self, a: &[Complex<f64>]) {
            let n = self.n;
            let mut s = [a[0], a[1], a[n], a[n + 1]];
            for i in 2..n {
                let inv = a[i * n + i].inv();
                self.inv[i] = inv;
                let (a0, a1) = (a[i], a[n + i]); // A_h,i
                let (b0, b1) = (a[i * n] * inv, a[i * n + 1] * inv); // A_i,h / a_ii
                s[0] -= a0 * b0;
                s[1] -= a0 * b1;
                s[2] -= a1 * b0;
                s[3] -= a1 * b1;
            }
            let det = s[0] * s[3] - s[1] * s[2];
            let id = det.inv();
            self.s_inv = [s[3] * id, -s[1] * id, -s[2] * id, s[0] * id];
        }

        /// Solves `A X = B` in place, `b` row-major n×nrhs.
        pub fn solve(&self, a: &[Complex<f64>], b: &mut [Complex<f64>], nrhs: usize) {
            let n = self.n;
            for j in 0..nrhs {
                let (mut r0, mut r1) = (b[j], b[nrhs + j]);
                for i in 2..n {
                    let y = b[i * nrhs + j] * self.inv[i];
                    r0 -= a[i] * y;
                    r1 -= a[n + i] * y;
                }
                let x0 = self.s_inv[0] * r0 + self.s_inv[1] * r1;
                let x1 = self.s_inv[2] * r0 + self.s_inv[3] * r1;
                b[j] = x0;
                b[nrhs + j] = x1;
                for i in 2..n {
                    let v = b[i * nrhs + j] - a[i * n] * x0 - a[i * n + 1] * x1;
                    b[i * nrhs + j] = v * self.inv[i];
                }
            }
        }
    }

    /// Solves `A X = B` in place for `nrhs` right-hand sides (`b` row-major, n×nrhs), `a` and
    /// `piv` from [`factor`].
    pub fn solve(a: &[Complex<f64>], n: usize, piv: &[usize], b: &mut [Complex<f64>], nrhs: usize) {
        for (k, &p) in piv.iter().enumerate().take(n) {
            if p != k {
                for j in 0..nrhs {
                    b.swap(k * nrhs + j, p * nrhs + j);
                }
            }
        }
        for i in 0..n {
            for k in 0..i {
                let l = a[i * n + k];
                for j in 0..nrhs {
                    let v = b[k * nrhs + j];
                    b[i * nrhs + j] -= l * v;
                }
            }
        }
        for i in (0..n).rev() {
            for k in i + 1..n {
                let u = a[i * n + k];
                for j in 0..nrhs {
                    let v = b[k * nrhs + j];
                    b[i * nrhs + j] -= u * v;
                }
            }
            let d = a[i * n + i];
            for j in 0..nrhs {
                b[i * nrhs + j] /= d;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use halfcar_core::{Model, RuntimeModel};

    #[test]
    fn the_static_response_lifts_everything_by_the_road() {
        let car = RuntimeModel::paper(&[2.38, 0.0, -2.38]).unwrap();
        let frf = frequency_response_at(&car.matrices(), car.positions(), 10.0, &[0.0]).unwrap();
        assert!((frf.bounce[0] - Complex::from(1.0)).norm() < 1e-12);
        assert!(frf.pitch[0].norm() < 1e-12);
        for i in 0..3 {
            assert!(frf.deflection[i][0].norm() < 1e-12 && frf.tyre_force[i][0].norm() < 1e-6);
        }
    }

    #[test]
    fn each_damper_adds_its_outer_product_to_the_damping_matrix() {
        // What the derivatives assume: C = C(0) + Σ c_i v_i v_iᵀ, v_i = e_0 + l_i e_1 - e_{2+i}.
        let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
        let mut zero = car.clone();
        zero.set_damping(&[0.0; 4]).unwrap();
        let (c, c0) = (car.matrices().damping, zero.matrices().damping);
        let cb = car.params().cb;
        let l = car.positions();
        for r in 0..6 {
            for s in 0..6 {
                let v = |i: usize, q: usize| match q {
                    0 => 1.0,
                    1 => l[i],
                    q if q == 2 + i => -1.0,
                    _ => 0.0,
                };
                let sum: f64 = (0..4).map(|i| cb[i] * v(i, r) * v(i, s)).sum();
                assert!(
                    (c[(r, s)] - c0[(r, s)] - sum).abs() <= 1e-9 * cb[0],
                    "C[{r},{s}]"
                );
            }
        }
    }

    #[test]
    fn options_are_checked_by_field_name() {
        let bad = [
            (
                FrfOptions {
                    speed: 0.0,
                    ..Default::default()
                },
                "speed",
            ),
            (
                FrfOptions {
                    f_min_hz: -1.0,
                    ..Default::default()
                },
                "f_min_hz",
            ),
            (
                FrfOptions {
                    f_max_hz: f64::NAN,
                    ..Default::default()
                },
                "f_max_hz",
            ),
            (
                FrfOptions {
                    points: 1,
                    ..Default::default()
                },
                "points",
            ),
        ];
        for (o, flag) in bad {
            let msg = o.validate().unwrap_err().to_string();
            assert!(msg.starts_with(flag), "{msg}");
        }
    }

    #[test]
    fn the_arrowhead_solve_is_the_dense_one() {
        // A coupled wheel block takes the dense path: the same matrices with one wheel-wheel
        // entry, solved both ways, agree with a direct residual check.
        let n = 6;
        let a: Vec<Complex<f64>> = (0..n * n)
            .map(|q| {
                let (r, s) = (q / n, q % n);
                if r >= 2 && s >= 2 && r != s {
                    Complex::from(0.0)
                } else {
                    Complex::new(
                        1.0 + (r * 7 + s * 3) as f64 % 5.0 + if r == s { 10.0 } else { 0.0 },
                        0.3 * s as f64 - 0.1 * r as f64,
                    )
                }
            })
            .collect();
        let b: Vec<Complex<f64>> = (0..n * 2)
            .map(|q| Complex::new(q as f64, 1.0 - q as f64))
            .collect();
        let mut arrow = lu::Arrow::new(n);
        arrow.factor(&a);
        let mut x1 = b.clone();
        arrow.solve(&a, &mut x1, 2);
        let (mut lu_a, mut piv, mut x2) = (a.clone(), vec![0; n], b.clone());
        lu::factor(&mut lu_a, n, &mut piv);
        lu::solve(&lu_a, n, &piv, &mut x2, 2);
        for q in 0..n * 2 {
            assert!((x1[q] - x2[q]).norm() < 1e-12 * (1.0 + x2[q].norm()), "{q}");
        }
        for r in 0..n {
            for j in 0..2 {
                let ax: Complex<f64> = (0..n).map(|s| a[r * n + s] * x2[s * 2 + j]).sum();
                assert!((ax - b[r * 2 + j]).norm() < 1e-10);
            }
        }
    }

    #[test]
    fn the_grid_is_geometric() {
        let g = FrfOptions::default().grid().unwrap();
        let ratio = g[1] / g[0];
        assert!(g.windows(2).all(|w| (w[1] / w[0] - ratio).abs() < 1e-12));
    }
}
