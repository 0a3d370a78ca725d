//! The shock-limited speed (`ride::shock_limits`) against an independent computation of its
//! definition (issue 29): the 8x8 of `vehicles/8x8-stops.toml` (bump and rebound stops, a damper
//! stiffer in rebound, a 0.55 m tyre) with unilateral contact, the seat 1.2 m ahead of the centre
//! of gravity, half-rounds of 0.1, 0.2, 0.25 and 0.3 m met by the front wheel 3 m from the start
//! (the CLI's place), the grid 5..80 km/h every 5, the library's runs by dopri5 at rtol 1e-10.
//!
//! The reference uses none of the library's shock pipeline (roads, envelope, integrators,
//! filter, search):
//! - the model is the nonlinear tests' (`definitions::Car`);
//! - the road under each wheel is the rigid roller's envelope of the half-round,
//!   `ze(x) = max over |u| <= R of [z(x + u) + sqrt(R² - u²)] - R`, by brute force: every
//!   0.1 mm of u for each x of a 0.5 mm grid, interpolated linearly in between (0.15 µm from
//!   the closed form, 70 µm within a grid step of its two kinks:
//!   `half_round_envelope_is_the_rolling_circle`);
//! - fixed-step RK4 at dt/20 (5e-5 s; halving it moves a peak by 2e-7 of itself,
//!   `the_reference_converges`); the seat's acceleration `Zb'' + x_seat θ''` is the
//!   definitions' derivative at each sample `t = k dt`, dt = 1 ms;
//! - the 4th-order Butterworth as one transfer function: the bilinear transform of the
//!   analogue prototype `1/(p⁴ + a p³ + (2 + √2) p² + a p + 1)`, `a = sqrt(4 + 2√2)`, with the
//!   cut-off pre-warped, run in direct form I from rest;
//! - the first grid speed whose peak (largest filtered value, in g) reaches 2.5 g, bisected to
//!   0.1 km/h against the grid speed before.
//!
//! They agree (Done-when of issue 29): the same bound per height, the reached speeds within
//! 0.5 km/h, every grid peak within 0.5 %. Measured: the same bounds (0.1 and 0.2 m above
//! 80 km/h, 0.25 m reached at 42.42 km/h, 0.3 m at 31.72), the same speeds to the bisection's
//! last bit, the grid peaks within 6e-6 of each other.

use core::ops::ControlFlow;
use std::f64::consts::PI;

use halfcar_core::ride::{ShockOptions, shock_limits};
use halfcar_core::road::HalfRound;
use halfcar_core::{Contact, Method, Nonlinear, Paper8x8, Params, SimOptions};

use crate::definitions::{Car, G, Rk4};

/// Axle positions of the 8x8, m.
const L8: [f64; 4] = [2.38, 0.79, -0.79, -2.38];
/// Seat, m ahead of the centre of gravity.
const SEAT: f64 = 1.2;
/// Obstacle heights (= radii), m.
const HEIGHTS: [f64; 4] = [0.1, 0.2, 0.25, 0.3];
/// Where the front wheel meets the half-round, m of travel.
const X0: f64 = 3.0;
/// NRMM's limit, g, and cut-off, Hz.
const LIMIT_G: f64 = 2.5;
const CUTOFF_HZ: f64 = 30.0;
/// Output step, s: the sampling of the filter.
const DT: f64 = 1e-3;
/// Time after the rear wheel leaves the half-round, s.
const SETTLE: f64 = 2.0;
/// Width of the bisection's last bracket, km/h.
const RESOLUTION_KMH: f64 = 0.1;
/// The grid, km/h.
const VMIN: f64 = 5.0;
const VMAX: f64 = 80.0;
const VSTEP: f64 = 5.0;
/// Tyre radius, m.
const R: f64 = 0.55;
/// RK4 steps per output step.
const SUBSTEPS: usize = 20;

/// The 8x8 of `vehicles/8x8-stops.toml` (checked against the file by
/// `the_vehicle_is_the_shipped_file`).
fn stops_8x8() -> Params {
    let mut p = Params::paper(4);
    p.nonlinear = Nonlinear {
        cb_rebound: Some(vec![42e3; 4]),
        bump_gap: Some(vec![0.08; 4]),
        bump_k: Some(vec![2e6; 4]),
        rebound_gap: Some(vec![0.10; 4]),
        rebound_k: Some(vec![2e6; 4]),
        tyre_radius: Some(vec![R; 4]),
    };
    p.validate().unwrap();
    p
}

#[test]
fn the_vehicle_is_the_shipped_file() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../vehicles/8x8-stops.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let p = stops_8x8();
    let n = &p.nonlinear;
    let mut seen = 0;
    for line in text.lines() {
        let line = line.split('#').next().unwrap().trim();
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let value = value.trim();
        if value.starts_with('"') {
            continue; // the name
        }
        let file: Vec<f64> = value
            .trim_matches(|c| c == '[' || c == ']')
            .split(',')
            .map(|v| v.trim().parse().unwrap())
            .collect();
        let ours: Vec<f64> = match key.trim() {
            "axles" => L8.to_vec(),
            "mb" => vec![p.mb],
            "iy" => vec![p.iy],
            "kb" => p.kb.clone(),
            "cb" => p.cb.clone(),
            "kw" => p.kw.clone(),
            "mw" => p.mw.clone(),
            "cb_rebound" => n.cb_rebound.clone().unwrap(),
            "bump_gap" => n.bump_gap.clone().unwrap(),
            "bump_k" => n.bump_k.clone().unwrap(),
            "rebound_gap" => n.rebound_gap.clone().unwrap(),
            "rebound_k" => n.rebound_k.clone().unwrap(),
            "tyre_radius" => n.tyre_radius.clone().unwrap(),
            other => panic!("{other}: a key this test does not know"),
        };
        // One number stands for every axle.
        let file = if file.len() == 1 {
            vec![file[0]; ours.len()]
        } else {
            file
        };
        assert_eq!(file, ours, "{key}");
        seen += 1;
    }
    assert_eq!(seen, 13, "every value of the file");
}

// ---------------------------------------------------------------------------------------------
// The road, from its definitions.

/// The half-round of height and radius `h` standing on flat ground from `x0`.
fn half_round(h: f64, x0: f64, x: f64) -> f64 {
    let s = x - x0;
    if (0.0..=2.0 * h).contains(&s) {
        (h * h - (s - h) * (s - h)).max(0.0).sqrt()
    } else {
        0.0
    }
}

/// The envelope of a rigid roller of radius `R` on the half-round, by brute force on a grid.
struct Envelope {
    from: f64,
    dx: f64,
    z: Vec<f64>,
}

impl Envelope {
    /// Grid step in x, and the sampling of u, m.
    const DX: f64 = 5e-4;
    const DU: f64 = 1e-4;

    fn new(h: f64, x0: f64) -> Envelope {
        // Beyond R of the half-round the roller stands on flat ground: 0 there.
        let (from, to) = (x0 - R, x0 + 2.0 * h + R);
        let n = ((to - from) / Self::DX).ceil() as usize;
        let m = (2.0 * R / Self::DU).round() as usize;
        let z = (0..=n)
            .map(|k| {
                let x = from + k as f64 * Self::DX;
                let top = (0..=m)
                    .map(|j| {
                        let u = -R + 2.0 * R * j as f64 / m as f64;
                        half_round(h, x0, x + u) + (R * R - u * u).max(0.0).sqrt()
                    })
                    .fold(f64::NEG_INFINITY, f64::max);
                top - R
            })
            .collect();
        Envelope {
            from,
            dx: Self::DX,
            z,
        }
    }

    fn at(&self, x: f64) -> f64 {
        let s = (x - self.from) / self.dx;
        if s <= 0.0 || s >= (self.z.len() - 1) as f64 {
            return 0.0;
        }
        let k = s.floor() as usize;
        let f = s - k as f64;
        self.z[k] + f * (self.z[k + 1] - self.z[k])
    }
}

/// The brute force is the closed form of a circle rolling on a circle (`tyre-envelope.md`):
/// `max(0, sqrt((R + h)² - (x - c)²) - R)` about the centre c.
#[test]
fn half_round_envelope_is_the_rolling_circle() {
    for h in [0.1, 0.3] {
        let env = Envelope::new(h, X0);
        let c = X0 + h;
        // Where the roller touches ground and half-round at once, the envelope has a kink.
        let reach = ((R + h).powi(2) - R * R).sqrt();
        let (mut smooth, mut kinks) = (0.0f64, 0.0f64);
        for k in 0..=40000 {
            let x = X0 - 1.0 + (2.0 + 2.0 * h) * k as f64 / 40000.0 + 1.234e-6;
            let want = (((R + h).powi(2) - (x - c).powi(2)).max(0.0).sqrt() - R).max(0.0);
            let d = (env.at(x) - want).abs();
            if ((x - c).abs() - reach).abs() < Envelope::DX {
                kinks = kinks.max(d);
            } else {
                smooth = smooth.max(d);
            }
        }
        assert!(smooth < 2e-7, "h = {h}: {smooth:e} m");
        // A slope of reach/R that turns to 0 within a step of the grid.
        assert!(
            kinks < reach / R * Envelope::DX / 4.0,
            "h = {h}: {kinks:e} m"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The filter, from its definition.

/// The 4th-order Butterworth low-pass as one transfer function `B(z⁻¹)/A(z⁻¹)`, in direct form I.
struct Lowpass {
    b: [f64; 5],
    a: [f64; 5],
    x: [f64; 5],
    y: [f64; 5],
}

/// `(1 + s z⁻¹)^k` (s = ±1), coefficients of z⁰..z⁻⁴.
fn binomial(k: usize, s: f64) -> [f64; 5] {
    let mut c = [0.0; 5];
    c[0] = 1.0;
    for _ in 0..k {
        for j in (1..5).rev() {
            c[j] += s * c[j - 1];
        }
    }
    c
}

fn times(p: [f64; 5], q: [f64; 5]) -> [f64; 5] {
    let mut r = [0.0; 5];
    for i in 0..5 {
        for j in 0..5 - i {
            r[i + j] += p[i] * q[j];
        }
    }
    r
}

impl Lowpass {
    fn new(fc: f64, dt: f64) -> Lowpass {
        // The prototype in p = s/ω_c; the bilinear transform with ω_c pre-warped to
        // (2/dt) tan(π fc dt) makes p = (1 - z⁻¹)/(w (1 + z⁻¹)), w = tan(π fc dt). Times
        // w⁴ (1 + z⁻¹)⁴, each p^k becomes w^(4-k) (1 - z⁻¹)^k (1 + z⁻¹)^(4-k).
        let w = (PI * fc * dt).tan();
        let a1 = (4.0 + 2.0 * 2f64.sqrt()).sqrt();
        let prototype = [1.0, a1, 2.0 + 2f64.sqrt(), a1, 1.0]; // of p⁰..p⁴
        let mut a = [0.0; 5];
        for (k, d) in prototype.iter().enumerate() {
            let term = times(binomial(k, -1.0), binomial(4 - k, 1.0));
            for j in 0..5 {
                a[j] += d * w.powi(4 - k as i32) * term[j];
            }
        }
        let mut b = binomial(4, 1.0).map(|c| c * w.powi(4));
        let a0 = a[0];
        for v in a.iter_mut().chain(b.iter_mut()) {
            *v /= a0;
        }
        Lowpass {
            b,
            a,
            x: [0.0; 5],
            y: [0.0; 5],
        }
    }

    fn step(&mut self, v: f64) -> f64 {
        self.x.rotate_right(1);
        self.y.rotate_right(1);
        self.x[0] = v;
        let mut out = 0.0;
        for j in 0..5 {
            out += self.b[j] * self.x[j];
        }
        for j in 1..5 {
            out -= self.a[j] * self.y[j];
        }
        self.y[0] = out;
        out
    }

    /// `|H|` at `f` Hz for the step `dt`.
    fn magnitude(&self, f: f64, dt: f64) -> f64 {
        let eval = |c: &[f64; 5]| {
            let th = 2.0 * PI * f * dt;
            let (re, im) = c.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, v)| {
                (
                    re + v * (j as f64 * th).cos(),
                    im - v * (j as f64 * th).sin(),
                )
            });
            (re * re + im * im).sqrt()
        };
        eval(&self.b) / eval(&self.a)
    }
}

/// The reference filter is the pre-warped Butterworth: `1/sqrt(1 + (tan(π f dt)/tan(π fc dt))^8)`,
/// and a constant comes out unchanged.
#[test]
fn the_reference_low_pass_is_butterworths() {
    let f = Lowpass::new(CUTOFF_HZ, DT);
    for hz in [0.0, 3.0, 15.0, 30.0, 45.0, 100.0, 300.0] {
        let big = (PI * hz * DT).tan() / (PI * CUTOFF_HZ * DT).tan();
        let want = 1.0 / (1.0 + big.powi(8)).sqrt();
        let got = f.magnitude(hz, DT);
        assert!((got - want).abs() < 1e-9 * want.max(1e-6), "{hz} Hz: {got}");
    }
    let mut f = Lowpass::new(CUTOFF_HZ, DT);
    let last = (0..3000).map(|_| f.step(1.0)).last().unwrap();
    assert!((last - 1.0).abs() < 1e-12, "{last}");
}

// ---------------------------------------------------------------------------------------------
// The reference run and search.

/// The peak filtered seat acceleration, g, of `car` over the half-round of height `h` at `v` m/s:
/// RK4 from static equilibrium until `SETTLE` after the rear wheel leaves the half-round.
fn reference_peak(car: &Car, road: &Envelope, h: f64, v: f64, substeps: usize) -> f64 {
    let n = car.n();
    let lag: Vec<f64> = car.l.iter().map(|l| car.l[0] - l).collect();
    let t_end = (X0 + 2.0 * h + lag[n - 1]) / v + SETTLE;
    let samples = (t_end / DT).ceil() as usize;
    let hs = DT / substeps as f64;
    let road_at = |t: f64, z: &mut [f64]| {
        for (zi, d) in z.iter_mut().zip(&lag) {
            *zi = road.at(v * t - d);
        }
    };
    let mut filter = Lowpass::new(CUTOFF_HZ, DT);
    let mut x = vec![0.0; 2 * (n + 2)];
    let (mut z, mut k1) = (vec![0.0; n], x.clone());
    let mut rk4 = Rk4::new(car);
    let mut peak = 0.0f64;
    for k in 0..=samples {
        let t0 = k as f64 * DT;
        road_at(t0, &mut z);
        car.derivative(&x, &z, &mut k1);
        peak = peak.max(filter.step(k1[n + 2] + SEAT * k1[n + 3]) / G);
        if k == samples {
            break;
        }
        for j in 0..substeps {
            rk4.step(car, &mut x, t0 + j as f64 * hs, hs, &road_at);
        }
    }
    peak
}

/// One height's answer: the bound's name as the library spells it, the speed (km/h) when
/// reached, the grid speeds' peaks up to the first crossing (the whole grid when none).
#[derive(Debug)]
struct Found {
    bound: &'static str,
    speed_kmh: Option<f64>,
    peaks: Vec<f64>,
}

/// The first grid speed whose `peak` (of a speed in km/h) reaches the limit, then bisection
/// between it and the grid speed before, keeping a bracket `peak(lo) < limit <= peak(hi)`.
fn first_crossing(grid: &[f64], peak: impl Fn(f64) -> f64) -> Found {
    let mut peaks = Vec::new();
    for (k, &v) in grid.iter().enumerate() {
        peaks.push(peak(v));
        if peaks[k] < LIMIT_G {
            continue;
        }
        if k == 0 {
            return Found {
                bound: "below_vmin",
                speed_kmh: None,
                peaks,
            };
        }
        let (mut lo, mut hi) = (grid[k - 1], v);
        while hi - lo > RESOLUTION_KMH {
            let mid = 0.5 * (lo + hi);
            if peak(mid) >= LIMIT_G {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        return Found {
            bound: "reached",
            speed_kmh: Some(hi),
            peaks,
        };
    }
    Found {
        bound: "above_vmax",
        speed_kmh: None,
        peaks,
    }
}

/// Halving the reference's step changes its peaks by less than 1e-6 of a peak (2e-7 measured;
/// the sampled envelope's pieces, 0.5 mm long, are the same in both).
#[test]
fn the_reference_converges() {
    let car = Car::new(&L8, &stops_8x8(), Contact::Unilateral);
    let h = 0.3;
    let road = Envelope::new(h, X0);
    for kmh in [10.0, 35.0, 80.0] {
        let [a, b] = [SUBSTEPS, 2 * SUBSTEPS].map(|m| reference_peak(&car, &road, h, kmh / 3.6, m));
        assert!((a - b).abs() <= 1e-6 * b, "{kmh} km/h: {a} vs {b} g");
    }
}

#[test]
fn the_shock_limits_of_the_8x8_with_stops_are_the_definitions() {
    let p = stops_8x8();
    let grid: Vec<f64> = (0..)
        .map(|k| VMIN + VSTEP * k as f64)
        .take_while(|v| *v <= VMAX)
        .collect();
    assert_eq!(grid.len(), 16);

    let options = ShockOptions {
        seat: SEAT,
        limit_g: LIMIT_G,
        cutoff_hz: CUTOFF_HZ,
        speeds: grid.iter().map(|v| v / 3.6).collect(),
        resolution: RESOLUTION_KMH / 3.6,
        settle: SETTLE,
        sim: SimOptions {
            method: Method::Dopri5,
            dt: DT,
            rtol: 1e-10,
            atol: 1e-12,
            contact: Contact::Unilateral,
            ..SimOptions::default()
        },
    };
    let model = Paper8x8::with_params(&p).unwrap();
    let got = shock_limits(
        &model,
        &HEIGHTS,
        |h| HalfRound::builder().height(h).at_distance(X0),
        &options,
        &|_| ControlFlow::Continue(()),
    )
    .unwrap();

    let car = Car::new(&L8, &p, Contact::Unilateral);
    let (mut worst_speed, mut worst_peak) = (0.0f64, 0.0f64);
    let mut bounds = Vec::new();
    for (h, lib) in HEIGHTS.iter().zip(&got) {
        let road = Envelope::new(*h, X0);
        let want = first_crossing(&grid, |v| {
            reference_peak(&car, &road, *h, v / 3.6, SUBSTEPS)
        });
        eprintln!(
            "h = {h} m: library {} {:?} km/h, reference {} {:?} km/h",
            lib.bound.name(),
            lib.speed.map(|v| v * 3.6),
            want.bound,
            want.speed_kmh
        );
        assert_eq!(lib.height, *h);
        assert_eq!(lib.bound.name(), want.bound, "h = {h}: the bound");
        if let (Some(v), Some(w)) = (lib.speed, want.speed_kmh) {
            let d = (v * 3.6 - w).abs();
            assert!(d <= 0.5, "h = {h}: {} vs {w} km/h", v * 3.6);
            worst_speed = worst_speed.max(d);
        }
        assert_eq!(
            lib.peak_g.len(),
            want.peaks.len(),
            "h = {h}: grid speeds run"
        );
        for (k, (g, w)) in lib.peak_g.iter().zip(&want.peaks).enumerate() {
            let rel = (g - w).abs() / w;
            assert!(rel <= 0.005, "h = {h}, {} km/h: {g} vs {w} g", grid[k]);
            worst_peak = worst_peak.max(rel);
        }
        bounds.push(want.bound);
    }
    eprintln!(
        "worst speed difference {worst_speed:.3} km/h, worst peak difference {:.4} %",
        100.0 * worst_peak
    );
    // The case covers both outcomes a grid ending at 80 km/h can have here.
    assert!(bounds.contains(&"reached") && bounds.contains(&"above_vmax"));
}
