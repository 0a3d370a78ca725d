//! Roads: ISO 8608 random profiles (their PSD, class values, reproducibility), obstacles, CSV
//! profiles, road specs, and the CLI's refusals of bad road input.
use halfcar_core::Contact;

use crate::rel::assert_rel;
use halfcar_core::ride::welch;
use halfcar_core::road::{
    CosineBump, Iso8608Road, N0, Pothole, ProfileOptions, Road, RoadClass, RoadPsd, RoadSpec,
    parse_csv,
};
use halfcar_core::{Channel, Method, RuntimeModel, SimOptions, record};

#[test]
fn class_values_are_the_geometric_means_not_the_limits() {
    // ISO 8608 Table: Gd(n0) geometric means 16, 64, ..., 262144 × 1e-6 m³ for A..H; the class
    // limits are half and twice these.
    let expected = [
        16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
    ];
    for (c, g) in RoadClass::ALL.iter().zip(expected) {
        assert_eq!(c.gd_n0(), g * 1e-6, "{c:?}");
        let psd = RoadPsd::class(*c);
        assert_eq!(psd.gd(N0), g * 1e-6);
        assert_eq!(psd.w, 2.0);
        assert_eq!(psd.nearest_class(), Some(*c));
        // Just below the upper limit is still this class; twice the mean is the next one's.
        let below = RoadPsd {
            gd_n0: 1.99 * g * 1e-6,
            ..psd
        };
        assert_eq!(below.nearest_class(), Some(*c));
    }
    let c_upper_limit = RoadPsd {
        gd_n0: 512e-6,
        ..RoadPsd::class(RoadClass::C)
    };
    assert_eq!(c_upper_limit.nearest_class(), Some(RoadClass::D));
    assert_eq!(RoadClass::from_letter("c"), Some(RoadClass::C));
    assert_eq!(RoadClass::from_letter("I"), None);
}

/// The generated profile's Welch PSD matches Gd(n) in every 1/3-octave band from 0.05 to
/// 5 cycle/m, within the statistical tolerance of the estimate (4σ of a band average of
/// `bins × segments` periodograms, with 25 % extra degrees of freedom lost to the Hann window's
/// overlap) plus 5 % for leakage and the discrete harmonics.
#[test]
fn generated_profile_psd_matches_gd_over_the_band() {
    for (class, seed) in [(RoadClass::C, 1), (RoadClass::E, 7)] {
        let psd = RoadPsd::class(class);
        let dx = 0.05;
        let road = Iso8608Road::generate(
            psd,
            ProfileOptions {
                length: 12_000.0,
                dx,
                seed,
                lead_in: 0.0,
            },
        )
        .unwrap();
        let z = road.profile().heights();
        let est = welch(z, 1.0 / dx, 1 << 13).unwrap();
        let mut worst: f64 = 0.0;
        let mut bands = 0;
        let mut centre = 0.05f64;
        while centre <= 5.0 {
            let (lo, hi) = (centre / 2f64.powf(1.0 / 6.0), centre * 2f64.powf(1.0 / 6.0));
            let bins: Vec<usize> = (0..est.f.len())
                .filter(|&k| est.f[k] >= lo && est.f[k] < hi)
                .collect();
            let measured = bins.iter().map(|&k| est.psd[k]).sum::<f64>() / bins.len() as f64;
            let expected = bins.iter().map(|&k| psd.gd(est.f[k])).sum::<f64>() / bins.len() as f64;
            let sigma = (1.25 / (bins.len() * est.segments) as f64).sqrt();
            let tol = 4.0 * sigma + 0.05;
            let what = format!("{class:?} seed {seed}: band {centre:.3} cycle/m, measured vs Gd");
            let err = assert_rel(&what, measured, expected, tol);
            worst = worst.max(err.abs() / tol);
            bands += 1;
            centre *= 2f64.powf(1.0 / 3.0);
        }
        assert!(bands >= 19 && worst < 1.0);
        // And the variance is the PSD's integral (here the band 0.011..10 cycle/m).
        let ms = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
        assert!(
            (ms.sqrt() / psd.rms() - 1.0).abs() < 0.15,
            "{class:?}: rms {} vs {}",
            ms.sqrt(),
            psd.rms()
        );
    }
}

#[test]
fn a_seed_fixes_the_road_and_another_seed_changes_it() {
    let psd = RoadPsd::class(RoadClass::C);
    let o = ProfileOptions {
        length: 300.0,
        ..Default::default()
    };
    let a = Iso8608Road::generate(psd, o).unwrap();
    let b = Iso8608Road::generate(psd, o).unwrap();
    let c = Iso8608Road::generate(psd, ProfileOptions { seed: 2, ..o }).unwrap();
    assert_eq!(a, b);
    let diff: f64 = a
        .profile()
        .heights()
        .iter()
        .zip(c.profile().heights())
        .map(|(x, y)| (x - y).abs())
        .sum();
    assert!(diff > 1.0);
    // The fade-in starts the road at 0 with zero slope; before x = 0 it is flat.
    assert_eq!(a.height(0.0), 0.0);
    assert_eq!(a.height(-3.0), 0.0);
    assert!(a.height(0.02).abs() < 1e-5);
    // Through a spec: the same road.
    let spec: RoadSpec = "iso8608:C,length=300".parse().unwrap();
    let built = spec.build(10.0).unwrap();
    assert_eq!(built.height(123.4), a.height(123.4));
    assert_eq!(
        spec.clone().with_seed(2).build(10.0).unwrap().height(123.4),
        c.height(123.4)
    );
}

#[test]
fn rms_scaled_psd_and_custom_gd_parse() {
    let s: RoadSpec = "iso8608:rms=0.02,nmin=0.05,nmax=5".parse().unwrap();
    let p = s.psd().unwrap();
    assert!((p.rms() - 0.02).abs() < 1e-12);
    assert_eq!((p.n_min, p.n_max), (0.05, 5.0));
    let g: RoadSpec = "iso8608:gd=1e-4,w=2.5".parse().unwrap();
    assert_eq!((g.psd().unwrap().gd_n0, g.psd().unwrap().w), (1e-4, 2.5));
    let o = "iso8608:B,seed=42,length=50,dx=0.01,lead=2"
        .parse::<RoadSpec>()
        .unwrap()
        .profile_options()
        .unwrap();
    assert_eq!((o.seed, o.length, o.dx, o.lead_in), (42, 50.0, 0.01, 2.0));
}

#[test]
fn bad_road_specs_name_what_is_wrong() {
    let cases = [
        ("iso8608:Z", "class `Z`"),
        ("iso8608:C,seed=x", "seed"),
        ("iso8608:C,seed=-1", "seed"),
        ("iso8608:C,length=-5", "length"),
        ("iso8608:C,gd=1e-4", "exactly one"),
        ("iso8608", "exactly one"),
        ("iso8608:C,nmin=2,nmax=1", "nmax"),
        ("iso8608:C,bogus=1", "bogus"),
        ("pothole:depth=0.1,length=1,edge=0.6", "edge"),
        ("pothole:depth=-1", "depth"),
        ("cosine:length=0", "length"),
        ("halfround:h=0", "h = 0"),
        ("halfround:h=-0.1", "h = -0.1"),
        ("halfround:h=inf", "h = inf"),
        ("halfround:length=1", "`length` of halfround"),
    ];
    for (spec, needle) in cases {
        let e = spec.parse::<RoadSpec>().unwrap_err().to_string();
        assert!(e.contains(needle), "{spec}: {e}");
    }
}

#[test]
fn obstacles_have_their_shape_and_run_with_every_method() {
    let b = CosineBump::builder()
        .height(0.08)
        .length(2.0)
        .at_distance(10.0)
        .unwrap();
    assert!((b.height(11.0) - 0.08).abs() < 1e-15);
    assert!((b.height(10.5) - 0.04).abs() < 1e-15);
    assert!(!b.is_piecewise_linear());
    let p = Pothole::builder()
        .depth(0.1)
        .length(1.0)
        .edge(0.0)
        .at_distance(10.0)
        .unwrap();
    assert_eq!(
        (
            p.height(9.99),
            p.height(10.0),
            p.height(10.99),
            p.height(11.0)
        ),
        (0.0, -0.1, -0.1, 0.0)
    );
    let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
    let opts = SimOptions {
        speed: 10.0,
        t_end: 3.0,
        method: Method::Exact,
        contact: Contact::Linear,
        ..Default::default()
    };
    // Exact runs on the pothole and on a random road (linear between samples), not on the bump.
    let r = record(&car, &p, &opts).unwrap();
    assert!(
        r.channel(Channel::Bounce)
            .unwrap()
            .iter()
            .any(|&z| z < -0.01)
    );
    let spec: RoadSpec = "iso8608:D,length=100".parse().unwrap();
    let road = spec.build(10.0).unwrap();
    let exact = record(&car, road.as_ref(), &opts).unwrap();
    let rk4 = record(
        &car,
        road.as_ref(),
        &SimOptions {
            method: Method::Rk4,
            ..opts.clone()
        },
    )
    .unwrap();
    let (a, b) = (
        exact.channel(Channel::Bounce).unwrap(),
        rk4.channel(Channel::Bounce).unwrap(),
    );
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        err < 1e-6 * scale.max(1e-3),
        "rk4 vs exact on a random road: {err}"
    );
    assert!(record(&car, &b_road(), &opts).is_err());
}

fn b_road() -> CosineBump {
    CosineBump::builder()
        .height(0.05)
        .length(1.0)
        .at_distance(5.0)
        .unwrap()
}

#[test]
fn csv_rows_that_are_wrong_are_named_by_line() {
    let ok = parse_csv(
        "# measured\nx_m,z_m\n\n0,0\n0.5,0.01\n1.0,-0.02\n",
        "ok.csv",
    )
    .unwrap();
    assert!((ok.height(0.75) + 0.005).abs() < 1e-15);
    let cases = [
        ("x_m,z_m\n0,0\n1,NaN\n", "line 3: z_m = NaN"),
        ("x_m,z_m\n0,0\n1,inf\n", "line 3: z_m = inf"),
        ("0,0\n1\n", "line 2: row"),
        ("0,0\n1,2,3\n", "line 2: row"),
        ("0,0\nabc,1\n", "line 2: x_m"),
        ("0,0\n# note\n\n0,1\n", "line 4: x_m = 0"),
        ("0,0\n2,0\n1,0\n", "strictly greater"),
        ("x_m,z_m\n0,0\n", "at least 2"),
        ("z_m,x_m\n0,0\n1,0\n", "line 1: x_m"),
    ];
    for (text, needle) in cases {
        let e = parse_csv(text, "p.csv").unwrap_err().to_string();
        assert!(e.contains(needle) && e.contains("p.csv"), "{text:?}: {e}");
    }
}

/// A piece a road calls level has one height over its whole stretch (the integrators then
/// compute it once): checked at many points of every piece of every kind of road.
#[test]
fn pieces_called_flat_are_level() {
    let specs = [
        "step:h=0.1,x=3",
        "ramp:h=0.1,length=2,x=3",
        "bump:h=0.08,length=1.5,x=3",
        "cosine:h=0.1,length=2,x=3",
        "pothole:depth=0.1,length=0.8,edge=0.05,x=3",
        "pothole:depth=0.1,length=0.8,edge=0,x=3",
        "halfround:h=0.254,x=3",
        "iso8608:C,length=100,seed=3",
    ];
    let mut csv = String::from("x_m,z_m\n0,0\n1,0.02\n2,0.02\n3,-0.01\n");
    csv.push_str("4,-0.01\n");
    let sampled = parse_csv(&csv, "level.csv").unwrap();
    let mut roads: Vec<Box<dyn Road>> = specs
        .iter()
        .map(|s| s.parse::<RoadSpec>().unwrap().build(10.0).unwrap())
        .collect();
    roads.push(Box::new(sampled));
    for road in &roads {
        let b = road.breakpoints().to_vec();
        let mut flat_pieces = 0;
        for piece in 0..=b.len() {
            if !road.piece_is_flat(piece) {
                continue;
            }
            flat_pieces += 1;
            let lo = if piece == 0 { b[0] - 5.0 } else { b[piece - 1] };
            let hi = if piece == b.len() {
                b[b.len() - 1] + 5.0
            } else {
                b[piece]
            };
            let z0 = road.piece_height(piece, lo);
            for k in 0..=50 {
                let x = lo + (hi - lo) * k as f64 / 50.0;
                assert_eq!(
                    road.piece_height(piece, x),
                    z0,
                    "{} piece {piece} at {x}",
                    road.name()
                );
            }
        }
        assert!(
            flat_pieces >= 2,
            "{}: the run-in and run-out are level",
            road.name()
        );
    }
}
