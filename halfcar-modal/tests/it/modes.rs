//! Modal analysis and frequency response against closed forms derived independently of the code.
//!
//! Symmetric 2-axle vehicle (axles at ±a, equal axles): with `u = a θ`, `ws = (Zw1 + Zw2)/2` and
//! `wa = (Zw1 - Zw2)/2` the equations split exactly into two quarter cars,
//!
//! ```text
//! bounce: mb Zb''      + 2 Kb (Zb - ws) = 0,   mw ws'' - Kb (Zb - ws) + Kw ws = Kw (zr1 + zr2)/2
//! pitch:  (Iy/a²) u''  + 2 Kb (u - wa)  = 0,   mw wa'' - Kb (u - wa)  + Kw wa = Kw (zr1 - zr2)/2
//! ```
//!
//! i.e. a quarter car of sprung mass `mb/2` (bounce) and one of sprung mass `Iy/(2a²)` (pitch),
//! each on `Kb, Cb, Kw, mw`. Its natural frequencies are the roots in ω² of
//! `ms mw ω⁴ - ((Kb + Kw) ms + Kb mw) ω² + Kb Kw = 0`, and with `Iy = mb a²` the two quarter cars
//! are the same one: front and rear corners are independent (the hull's dynamic index is 1).

use std::f64::consts::PI;

use halfcar_core::{
    AxleParams, LinearModel, Paper4x4, Paper6x6, Paper8x8, Params, RuntimeModel, from_kmh,
};
use halfcar_modal::{
    FrfOptions, ModalAnalysis, ModeKind, damped_modes, frequency_response, frequency_response_at,
    undamped_modes,
};
use nalgebra::Complex;

const L4X4: [f64; 2] = [2.38, -2.38];
const L6X6: [f64; 3] = [2.38, 0.0, -2.38];
const L8X8: [f64; 4] = [2.38, 0.79, -0.79, -2.38];

/// Quarter-car natural frequencies (Hz), ascending: sprung `ms`, unsprung `mu`, suspension `ks`,
/// tyre `kt`.
fn quarter_car_hz(ms: f64, mu: f64, ks: f64, kt: f64) -> [f64; 2] {
    let (a, b, c) = (ms * mu, (ks + kt) * ms + ks * mu, ks * kt);
    let disc = (b * b - 4.0 * a * c).sqrt();
    // Stable forms of both roots.
    let hi = (b + disc) / (2.0 * a);
    let lo = c / (a * hi);
    [lo.sqrt() / (2.0 * PI), hi.sqrt() / (2.0 * PI)]
}

/// Quarter-car transfer functions from road height: (sprung, unsprung), complex, at ω rad/s.
fn quarter_car_frf(ms: f64, a: AxleParams, w: f64) -> (Complex<f64>, Complex<f64>) {
    let i = Complex::i();
    let s = Complex::from(a.kb) + i * w * a.cb; // suspension dynamic stiffness
    let d11 = Complex::from(-ms * w * w) + s;
    let d22 = Complex::from(a.kw - a.mw * w * w) + s;
    let det = d11 * d22 - s * s;
    let zs = s * a.kw / det;
    let zu = d11 * a.kw / det;
    (zs, zu)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn kind_freq(modes: &[halfcar_modal::UndampedMode], kind: ModeKind) -> f64 {
    modes
        .iter()
        .find(|m| m.kind == kind)
        .expect("mode present")
        .frequency_hz
}

#[test]
fn one_axle_pair_matches_the_symmetric_limits() {
    // Bounce: the hull on 2 axles of Kb and Kw in series, wheel mass neglected.
    // Wheel hop: the wheel between Kb and Kw, hull held still.
    // Tolerance 0.5 %: the neglected coupling is of order mw/mb and Kb/Kw (0.07 % and 0.26 % here).
    let p = Params::paper(2);
    let a = p.axle(0);
    let keq = a.kb * a.kw / (a.kb + a.kw);
    let modes = undamped_modes(&RuntimeModel::paper(&L4X4).unwrap()).unwrap();
    let bounce = kind_freq(&modes, ModeKind::Bounce);
    let bounce_limit = (2.0 * keq / p.mb).sqrt() / (2.0 * PI);
    assert!(
        rel(bounce, bounce_limit) < 5e-3,
        "{bounce} vs {bounce_limit}"
    );
    let hop_limit = ((a.kb + a.kw) / a.mw).sqrt() / (2.0 * PI);
    let hops: Vec<f64> = modes
        .iter()
        .filter(|m| matches!(m.kind, ModeKind::WheelHop { .. }))
        .map(|m| m.frequency_hz)
        .collect();
    assert_eq!(hops.len(), 2);
    for hop in hops {
        assert!(rel(hop, hop_limit) < 5e-3, "{hop} vs {hop_limit}");
    }
}

#[test]
fn a_symmetric_two_axle_vehicle_is_two_quarter_cars_exactly() {
    let a = 2.38;
    let p = Params::paper(2);
    let axle = p.axle(0);
    let modes = undamped_modes(&RuntimeModel::paper(&[a, -a]).unwrap()).unwrap();
    let [b_lo, b_hi] = quarter_car_hz(p.mb / 2.0, axle.mw, axle.kb, axle.kw);
    let [p_lo, p_hi] = quarter_car_hz(p.iy / (2.0 * a * a), axle.mw, axle.kb, axle.kw);
    let mut exact = [b_lo, b_hi, p_lo, p_hi];
    exact.sort_by(f64::total_cmp);
    assert_eq!(modes.len(), exact.len());
    for (m, e) in modes.iter().zip(exact) {
        assert!(rel(m.frequency_hz, e) < 1e-12, "{} vs {e}", m.frequency_hz);
    }
    assert!(rel(kind_freq(&modes, ModeKind::Bounce), b_lo) < 1e-12);
    assert!(rel(kind_freq(&modes, ModeKind::Pitch), p_lo) < 1e-12);
}

#[test]
fn with_iy_equal_mb_a_squared_front_and_rear_decouple() {
    let a = 1.7;
    let mb = 9_000.0;
    let p = Params::uniform(2, mb, mb * a * a, AxleParams::paper());
    let car = RuntimeModel::new(vec![a, -a], p.clone()).unwrap();
    let modes = undamped_modes(&car).unwrap();
    let axle = p.axle(0);
    let [lo, hi] = quarter_car_hz(mb / 2.0, axle.mw, axle.kb, axle.kw);
    // Each quarter-car frequency twice: bounce = pitch, in-phase hop = out-of-phase hop.
    assert_eq!(modes.len(), 4);
    for (m, e) in modes.iter().zip([lo, lo, hi, hi]) {
        assert!(rel(m.frequency_hz, e) < 1e-12, "{} vs {e}", m.frequency_hz);
    }
    // The repeated pair is reported as pure bounce and pure pitch (even and odd), not a mixture.
    assert_eq!(modes[0].kind, ModeKind::Bounce);
    assert_eq!(modes[1].kind, ModeKind::Pitch);
    assert!(modes[0].energy.pitch == 0.0 && modes[1].energy.bounce == 0.0);
}

#[test]
fn frequency_response_of_a_symmetric_two_axle_vehicle_is_the_quarter_cars_with_delays() {
    let a = 2.38;
    let p = Params::paper(2);
    let axle = p.axle(0);
    let car = RuntimeModel::paper(&[a, -a]).unwrap();
    let v = from_kmh(40.0);
    let frf = frequency_response(
        &car,
        &FrfOptions {
            speed: v,
            ..Default::default()
        },
    )
    .unwrap();
    let tau = 2.0 * a / v;
    for (k, &f) in frf.f_hz.iter().enumerate() {
        let w = 2.0 * PI * f;
        let delay = Complex::from_polar(1.0, -w * tau);
        let (zb, _) = quarter_car_frf(p.mb / 2.0, axle, w);
        let (u, _) = quarter_car_frf(p.iy / (2.0 * a * a), axle, w);
        let bounce = zb * (Complex::from(1.0) + delay) * 0.5;
        let pitch = u * (Complex::from(1.0) - delay) * 0.5 / a;
        assert!(
            (frf.bounce[k] - bounce).norm() <= 1e-10 * bounce.norm().max(1e-6),
            "bounce at {f} Hz"
        );
        assert!(
            (frf.pitch[k] - pitch).norm() <= 1e-10 * pitch.norm().max(1e-6),
            "pitch at {f} Hz"
        );
        assert!(
            (frf.acceleration[k] + bounce * w * w).norm()
                <= 1e-9 * (bounce * w * w).norm().max(1e-6)
        );
    }
}

#[test]
fn at_zero_frequency_the_hull_follows_the_road() {
    for layout in [&L4X4[..], &L6X6, &L8X8] {
        let car = RuntimeModel::paper(layout).unwrap();
        for speed in [from_kmh(10.0), from_kmh(40.0), from_kmh(60.0)] {
            let frf = frequency_response_at(&car.matrices(), layout, speed, &[0.0, 1e-6]).unwrap();
            assert!((frf.bounce[0] - Complex::from(1.0)).norm() < 1e-12);
            assert!(frf.pitch[0].norm() < 1e-12);
            // And the limit is continuous.
            assert!((frf.bounce[1] - Complex::from(1.0)).norm() < 1e-5);
            assert!(frf.pitch[1].norm() < 1e-5);
        }
    }
}

#[test]
fn a_lightly_damped_peak_lies_at_the_damped_frequency() {
    let p = Params::uniform(
        4,
        11_000.0,
        57_499.2,
        AxleParams {
            cb: 1_000.0,
            ..AxleParams::paper()
        },
    );
    let car = RuntimeModel::new(L8X8.to_vec(), p).unwrap();
    let options = FrfOptions {
        speed: from_kmh(40.0),
        ..Default::default()
    };
    let frf = frequency_response(&car, &options).unwrap();
    let spacing =
        (options.f_max_hz / options.f_min_hz).powf(1.0 / (options.points - 1) as f64) - 1.0;
    let damped = damped_modes(&car).unwrap();
    for (values, kind) in [
        (&frf.bounce, ModeKind::Bounce),
        (&frf.pitch, ModeKind::Pitch),
    ] {
        let mode = damped.pairs.iter().find(|m| m.kind == kind).unwrap();
        assert!(mode.damping_ratio < 0.05);
        let f_peak = frf.f_hz[frf.peak(values)];
        let f_d = mode.damped_frequency_hz;
        assert!(
            (f_peak - f_d).abs() <= spacing * f_d,
            "{kind}: peak {f_peak} Hz vs damped {f_d} Hz"
        );
    }
}

#[test]
fn residuals_are_below_1e_9_everywhere() {
    let uniform32: Vec<f64> = (0..32).map(|i| 4.0 - 8.0 * i as f64 / 31.0).collect();
    let asymmetric = vec![3.1, 1.0, -0.4, -2.2];
    for layout in [
        L4X4.to_vec(),
        L6X6.to_vec(),
        L8X8.to_vec(),
        uniform32,
        asymmetric,
    ] {
        let a = ModalAnalysis::of(&RuntimeModel::paper(&layout).unwrap()).unwrap();
        assert!(a.max_residual() < 1e-9, "{layout:?}: {}", a.max_residual());
        assert!(a.warnings().is_empty());
        assert_eq!(a.undamped.len(), layout.len() + 2);
        assert_eq!(
            2 * a.damped.pairs.len() + a.damped.real.len(),
            2 * (layout.len() + 2)
        );
    }
}

#[test]
fn generated_and_runtime_models_agree() {
    fn freqs(model: &impl LinearModel) -> (Vec<f64>, Vec<f64>) {
        let u = undamped_modes(model)
            .unwrap()
            .iter()
            .map(|m| m.frequency_hz)
            .collect();
        let d = damped_modes(model)
            .unwrap()
            .pairs
            .iter()
            .map(|m| m.natural_frequency_hz)
            .collect();
        (u, d)
    }
    let pairs = [
        (
            freqs(&Paper4x4::paper()),
            freqs(&RuntimeModel::paper(&L4X4).unwrap()),
        ),
        (
            freqs(&Paper6x6::paper()),
            freqs(&RuntimeModel::paper(&L6X6).unwrap()),
        ),
        (
            freqs(&Paper8x8::paper()),
            freqs(&RuntimeModel::paper(&L8X8).unwrap()),
        ),
    ];
    for ((gu, gd), (ru, rd)) in pairs {
        assert_eq!((gu.len(), gd.len()), (ru.len(), rd.len()));
        for (g, r) in gu.iter().zip(&ru).chain(gd.iter().zip(&rd)) {
            assert!(rel(*g, *r) <= 1e-12, "{g} vs {r}");
        }
    }
}

#[test]
fn the_6x6_centre_axle_takes_no_part_in_pitch() {
    let six = ModalAnalysis::of(&RuntimeModel::paper(&L6X6).unwrap()).unwrap();
    let pitch = six
        .undamped
        .iter()
        .position(|m| m.kind == ModeKind::Pitch)
        .unwrap();
    // No lever: no moment from axle 2; the outer axles carry all of it.
    let moments = six.spring_moments(pitch);
    assert_eq!(moments[1], 0.0);
    assert!(moments[0].abs() > 0.0 && (moments[0] - moments[2]).abs() < 1e-9 * moments[0].abs());
    // Its wheel stays still, so road input there cannot excite pitch...
    assert_eq!(six.undamped[pitch].shape.wheels[1], 0.0);
    assert!(six.unexcitable_by(1).contains(&pitch));
    assert!(six.idle_axle_modes(1).contains(&pitch));
    // ...and the pitch mode is the 4x4's exactly (the paper's "pitch is the same for 4x4 and 6x6").
    let four = undamped_modes(&RuntimeModel::paper(&L4X4).unwrap()).unwrap();
    assert!(
        rel(
            six.undamped[pitch].frequency_hz,
            kind_freq(&four, ModeKind::Pitch)
        ) < 1e-12
    );
    let options = FrfOptions::default();
    let f6 = frequency_response(&RuntimeModel::paper(&L6X6).unwrap(), &options).unwrap();
    let f4 = frequency_response(&RuntimeModel::paper(&L4X4).unwrap(), &options).unwrap();
    assert_eq!(f6.pitch.len(), f4.pitch.len());
    for (a, b) in f6.pitch.iter().zip(&f4.pitch) {
        assert!((a - b).norm() <= 1e-10 * b.norm().max(1e-9));
    }
    let notes = six.notes().join("\n");
    assert!(
        notes.contains("Axle 2 sits at the centre of gravity"),
        "{notes}"
    );
}

// The JSON is serde's: with the `serde` feature (on in `cargo test --workspace`, which builds
// the CLI that turns it on).
#[cfg(feature = "serde")]
#[test]
fn the_json_report_keeps_the_contract() {
    use halfcar_modal::ModalReport;
    let a = ModalAnalysis::of(&Paper8x8::paper()).unwrap();
    let report = ModalReport::new("8x8", &a);
    assert_eq!(report.equations, Paper8x8::equations());
    let json = serde_json::to_value(report).unwrap();
    let undamped = json["undamped"].as_array().unwrap();
    let damped = json["damped"].as_array().unwrap();
    assert_eq!((undamped.len(), damped.len()), (6, 6));
    for m in undamped {
        assert!(m["frequency_hz"].is_f64() && m["kind"].is_string());
        assert!(m["shape"]["bounce"].is_f64() && m["shape"]["pitch"].is_f64());
        assert_eq!(m["shape"]["wheels"].as_array().unwrap().len(), 4);
    }
    for m in damped {
        for key in [
            "natural_frequency_hz",
            "damped_frequency_hz",
            "damping_ratio",
        ] {
            assert!(m[key].is_f64(), "{key}");
        }
        assert!(m["kind"].is_string());
    }
    assert!(json["real_eigenvalues"].is_array());
    let ascending = |list: &[serde_json::Value], key: &str| {
        list.windows(2)
            .all(|w| w[0][key].as_f64() <= w[1][key].as_f64())
    };
    assert!(ascending(undamped, "frequency_hz"));
    assert!(ascending(damped, "natural_frequency_hz"));
}

// ---- `halfcar modes` and `halfcar frf`, end to end through the binary ----

/// The notes' isolation sentence is built from the numbers of the tables it sits beside, for
/// light, Table 1, heavy and overdamping dampers on the 4x4 and the 8x8: every frequency it
/// names is an undamped `f` or a damped `f_n`, and it calls the gap between hull and wheel hop
/// isolated only where the frequency response agrees (hull bounce below the road's between
/// them), never where heavy dampers put the hull's resonance inside that gap (Cb = 1e5 N·s/m:
/// "isolated" beside a damped bounce at 2.24 Hz and a gain of 1.37 at 2.15 Hz).
#[test]
fn the_isolation_note_agrees_with_the_tables_and_the_response() {
    let fast = from_kmh(10_000.0); // every wheel in phase: the bounce response of the vehicle itself
    for layout in [&L4X4[..], &L8X8] {
        for cb in [3e3, 2.8e4, 6e4, 1e5, 3e5, 1e6] {
            let p = Params::uniform(
                layout.len(),
                11_000.0,
                57_499.2,
                AxleParams {
                    cb,
                    ..AxleParams::paper()
                },
            );
            let car = RuntimeModel::new(layout.to_vec(), p).unwrap();
            let a = ModalAnalysis::of(&car).unwrap();
            let notes = a.notes();
            let note = notes
                .iter()
                .find(|n| n.contains("isolated from the hull"))
                .unwrap_or_else(|| panic!("cb = {cb}: {notes:?}"));
            let shown: Vec<String> = undamped_modes(&car)
                .unwrap()
                .iter()
                .map(|m| format!("{:.3}", m.frequency_hz))
                .chain(
                    damped_modes(&car)
                        .unwrap()
                        .pairs
                        .iter()
                        .map(|m| format!("{:.3}", m.natural_frequency_hz)),
                )
                .collect();
            let named: Vec<&str> = note
                .split(" Hz")
                .filter_map(|s| s.rsplit(' ').next())
                .filter(|s| s.parse::<f64>().is_ok())
                .collect();
            assert!(named.len() >= 2, "{note}");
            for f in &named {
                assert!(
                    shown.iter().any(|s| s == f),
                    "cb = {cb}: {f} Hz of {note} in {shown:?}"
                );
            }
            let hz = |s: &str| s.parse::<f64>().unwrap();
            let gain = |f: f64| {
                frequency_response_at(&car.matrices(), layout, fast, &[f])
                    .unwrap()
                    .bounce[0]
                    .norm()
            };
            if note.starts_with("Hull modes end at") {
                let middle = (hz(named[0]) * hz(named[1])).sqrt();
                assert!(
                    gain(middle) < 0.5,
                    "cb = {cb}: {note}: gain {} at {middle} Hz",
                    gain(middle)
                );
                assert!(cb <= 2.8e4, "cb = {cb}: {note}");
            } else {
                assert!(
                    note.contains("is not a band where road content is isolated"),
                    "{note}"
                );
                // The damped hull resonance the note names sits inside the undamped gap, and
                // road content there reaches the hull amplified.
                let resonance = hz(named[2]);
                assert!(
                    resonance > hz(named[0]) && resonance < hz(named[1]),
                    "{note}"
                );
                assert!(
                    gain(resonance) > 1.0,
                    "cb = {cb}: {note}: gain {}",
                    gain(resonance)
                );
                assert!(cb >= 6e4, "cb = {cb}: {note}");
            }
        }
    }
}
