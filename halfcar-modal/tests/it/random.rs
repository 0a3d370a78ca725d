//! The frequency-domain random-road response against long time-domain simulations, and the
//! ride-limited speed it gives.

use halfcar_core::ride::{GRAVITY, RideRecorder, ride_limited_speed, static_loads};
use halfcar_core::road::{Iso8608Road, ProfileOptions, RoadClass, RoadPsd};
use halfcar_core::{Model, RuntimeModel, SimOptions, Vehicle, from_kmh, simulate, with_vehicle};
use halfcar_modal::{RandomOptions, random_response};

/// The frequency-domain random response (|H(f)|² G(f), H with each wheel's delay) against a
/// 2 km time-domain run on a generated class C road at 60 km/h: each RMS agrees within four
/// standard deviations of the record's statistical spread, `(1/T) ∫ G_y² df` for the mean
/// square of a Gaussian record (the generated road, a sum of harmonics with fixed amplitudes,
/// scatters less), plus 2 % for the discrete harmonics and the fade-in.
#[test]
fn random_response_agrees_with_a_long_simulation() {
    let vehicle = Vehicle::preset("8x8").unwrap();
    let v = from_kmh(60.0);
    let seat = 1.2;
    let psd = RoadPsd::class(RoadClass::C);
    let road = Iso8608Road::generate(
        psd,
        ProfileOptions {
            length: 2000.0,
            seed: 3,
            ..Default::default()
        },
    )
    .unwrap();
    let settle = (10.0 + 4.76) / v + 2.0;
    let (td, fd) = with_vehicle!(&vehicle, m => {
        let loads = static_loads(m.positions(), &m.params(), GRAVITY);
        let mut rec = RideRecorder::new(seat, settle, loads);
        let opts = SimOptions { speed: v, t_end: 2000.0 / v, ..Default::default() };
        simulate(m, &road, &opts, &mut rec).unwrap();
        let fd = random_response(m, &psd, &RandomOptions { speed: v, seat, points: 4000 }).unwrap();
        (rec.metrics(), fd)
    });
    let t = td.duration;
    assert!(t > 110.0);
    let check = |name: &str, time: f64, freq: f64, spread: f64| {
        let (err, tol) = (time / freq - 1.0, 4.0 * spread + 0.02);
        assert!(
            err.abs() < tol,
            "{name}: simulated {time:.4e} vs random response {freq:.4e} ({:+.2} %, tolerance {:.1} %)",
            100.0 * err,
            100.0 * tol
        );
    };
    check(
        "bounce",
        td.bounce_rms,
        fd.rms.bounce,
        fd.rms_spread(&fd.bounce, t),
    );
    check(
        "pitch",
        td.pitch_rms,
        fd.rms.pitch,
        fd.rms_spread(&fd.pitch, t),
    );
    check(
        "accel at CG",
        td.accel_cg_rms,
        fd.rms.accel_cg,
        fd.rms_spread(&fd.accel_cg, t),
    );
    let seat_spread = fd.rms_spread(&fd.accel_seat, t);
    check(
        "accel at seat",
        td.accel_seat_rms,
        fd.rms.accel_seat,
        seat_spread,
    );
    check(
        "pitch accel",
        td.pitch_accel_rms,
        fd.rms.pitch_accel,
        fd.rms_spread(&fd.pitch_accel, t),
    );
    // Weighted values: the weighting narrows the band a little; the seat's spread still bounds it.
    check(
        "a_w seat (Wk)",
        td.seat_wk.a_w,
        fd.rms.accel_seat_wk,
        1.5 * seat_spread,
    );
    check(
        "a_w CG (Wk)",
        td.cg_wk.a_w,
        fd.rms.accel_cg_wk,
        1.5 * fd.rms_spread(&fd.accel_cg, t),
    );
    check(
        "a_w pitch (We)",
        td.pitch_we.a_w,
        fd.rms.pitch_accel_we,
        1.5 * fd.rms_spread(&fd.pitch_accel, t),
    );
    check(
        "absorbed power seat",
        td.absorbed_power_seat.sqrt(),
        fd.rms.absorbed_power_seat.sqrt(),
        1.5 * seat_spread,
    );
    for (i, a) in td.axles.iter().enumerate() {
        check(
            &format!("deflection {}", i + 1),
            a.deflection_rms,
            fd.rms.deflection[i],
            fd.rms_spread(&fd.deflection[i], t),
        );
        check(
            &format!("tyre load ratio {}", i + 1),
            a.load_ratio_rms,
            fd.rms.tyre_load_ratio[i],
            fd.rms_spread(&fd.tyre_force[i], t),
        );
        assert!(a.lift_off_at.is_none());
    }
}

#[test]
fn ride_limited_speed_falls_with_roughness() {
    // Absorbed power is proportional to the roughness squared: at any speed, 2 cm gives 4 times
    // what 1 cm gives; so the limit speed of the rougher terrain is lower.
    let car = RuntimeModel::paper(&[2.38, 0.79, -0.79, -2.38]).unwrap();
    let unit = RoadPsd::with_rms(1.0, 2.0, 0.1, 10.0).unwrap();
    let power = |v_kmh: f64| -> Result<f64, halfcar_modal::ModalError> {
        Ok(random_response(
            &car,
            &unit,
            &RandomOptions {
                speed: from_kmh(v_kmh),
                seat: 0.0,
                points: 800,
            },
        )?
        .rms
        .absorbed_power_seat)
    };
    let speeds: Vec<f64> = (1..=60).map(|k| k as f64 * 2.0).collect();
    let limit = |cm: f64| {
        ride_limited_speed(
            |v| power(v).map(|p| p * (cm / 100.0f64).powi(2)),
            &speeds,
            6.0,
        )
        .unwrap()
    };
    let (v3, v5) = (limit(3.0).unwrap(), limit(5.0).unwrap());
    assert!(v5 < v3, "{v5} vs {v3}");
    let p = power(v3).unwrap() * 9e-4;
    assert!((p - 6.0).abs() < 1e-4, "{p}");
}
