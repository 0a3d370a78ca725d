use super::*;
use crate::road::{
    CosineBump, HalfRound, HalfSineBump, Iso8608Road, Pothole, ProfileOptions, Ramp, RoadClass,
    RoadPsd, Sampled, Step,
};

/// The roller's definition by brute force, independent of the elements: on each piece of the
/// road within reach (each by its own formula, so that both sides of a jump count), the best
/// of a grid of 200 contact offsets u, each local maximum of the grid refined by a
/// golden-section search (on a straight piece the lifted profile is concave: its one maximum).
fn brute(road: &dyn Road, r: f64, x: f64) -> f64 {
    let lift = |u: f64| ((r - u) * (r + u)).max(0.0).sqrt() - r;
    let bps = road.breakpoints();
    let first = bps.partition_point(|&t| t < x - r);
    let mut best = f64::NEG_INFINITY;
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for k in first..=bps.len() {
        let start = if k == 0 {
            f64::NEG_INFINITY
        } else {
            bps[k - 1]
        };
        if start > x + r {
            break;
        }
        let end = bps.get(k).copied().unwrap_or(f64::INFINITY);
        let (lo, hi) = ((start - x).max(-r), (end - x).min(r));
        let g = |u: f64| road.piece_height(k, x + u) + lift(u);
        let n = 200;
        let du = (hi - lo) / n as f64;
        let grid: Vec<f64> = (0..=n)
            .map(|j| g(if j == n { hi } else { lo + du * j as f64 }))
            .collect();
        for j in 0..=n {
            best = best.max(grid[j]);
            let before = if j == 0 {
                f64::NEG_INFINITY
            } else {
                grid[j - 1]
            };
            let after = grid.get(j + 1).copied().unwrap_or(f64::NEG_INFINITY);
            if grid[j] < before || grid[j] < after {
                continue;
            }
            let u = lo + du * j as f64;
            let (mut a, mut b) = ((u - du).max(lo), (u + du).min(hi));
            for _ in 0..60 {
                let (c, d) = (b - phi * (b - a), a + phi * (b - a));
                if g(c) > g(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            best = best.max(g(0.5 * (a + b)));
        }
    }
    best
}

/// Points from `a` to `b`, with the envelope's breakpoints and points just either side of them.
fn points(env: &Envelope, a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut xs: Vec<f64> = (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect();
    for &t in env.breakpoints() {
        xs.extend([t - 1e-7, t, t + 1e-7]);
    }
    xs
}

fn worst(env: &Envelope, road: &dyn Road, a: f64, b: f64, n: usize) -> (f64, f64) {
    points(env, a, b, n)
        .into_iter()
        .map(|x| ((env.height(x) - brute(road, env.radius(), x)).abs(), x))
        .fold((0.0, 0.0), |m, e| if e.0 > m.0 { e } else { m })
}

#[test]
fn a_step_is_its_closed_form() {
    let (x0, r) = (10.0, 0.55);
    for h in [0.1, 0.3, 0.8, 1e-6, 2.0] {
        let step = Step::builder().height(h).at_distance(x0).unwrap();
        let env = Envelope::new(&step, r).unwrap();
        for k in 0..=4000 {
            let x = x0 - 1.0 + 2.0 * k as f64 / 4000.0;
            let u = x0 - x;
            let exact = if x >= x0 {
                h
            } else if x >= x0 - r {
                (h - r + ((r - u) * (r + u)).max(0.0).sqrt()).max(0.0)
            } else {
                0.0
            };
            let e = env.height(x);
            assert!((e - exact).abs() < 1e-12, "h {h}, x {x}: {e} vs {exact}");
        }
        // One change of element where the tyre first touches the edge, one where it is on top.
        let touch = if h >= r {
            x0 - r
        } else {
            x0 - (r * r - (r - h) * (r - h)).sqrt()
        };
        let b = env.breakpoints();
        assert_eq!(b.len(), 2, "h {h}: {b:?}");
        assert!((b[0] - touch).abs() < 1e-12 && b[1] == x0, "h {h}: {b:?}");
        // A wall taller than the tyre is met by its side: the centre jumps.
        if h > r {
            assert_eq!(env.height(touch - 1e-12), 0.0);
            assert!((env.height(touch) - (h - r)).abs() < 1e-12);
        }
    }
    // Down a step the tyre rolls off the corner: max(h, sqrt(R² - (x - x0)²) - R) after it.
    let d = -0.2;
    let step = Step::builder().height(d).at_distance(x0).unwrap();
    let env = Envelope::new(&step, r).unwrap();
    for k in 0..=2000 {
        let x = x0 - 0.5 + 1.5 * k as f64 / 2000.0;
        let exact = if x < x0 {
            0.0
        } else if x <= x0 + r {
            d.max((r * r - (x - x0) * (x - x0)).sqrt() - r)
        } else {
            d
        };
        assert!((env.height(x) - exact).abs() < 1e-12, "x {x}");
    }
}

#[test]
fn a_half_round_is_its_closed_form() {
    for (h, r) in [
        (0.0508, 0.55),
        (0.254, 0.55),
        (0.762, 0.55),
        (0.254, 0.3),
        (0.3, 1e-3),
    ] {
        let x0 = 20.0;
        let bump = HalfRound::builder().height(h).at_distance(x0).unwrap();
        let env = Envelope::new(&bump, r).unwrap();
        let c = x0 + h;
        for k in 0..=4000 {
            let x = c - 2.0 + 4.0 * k as f64 / 4000.0;
            let u = x - c;
            let exact = (((r + h) * (r + h) - u * u).max(0.0).sqrt() - r).max(0.0);
            let e = env.height(x);
            assert!(
                (e - exact).abs() < 1e-12,
                "h {h}, R {r}, x {x}: {e} vs {exact}"
            );
        }
        // Two pieces of ground and the arc, which meets the ground where it is R above it.
        let reach = ((r + h) * (r + h) - r * r).sqrt();
        let b = env.breakpoints();
        assert_eq!(b.len(), 2, "{b:?}");
        assert!((b[0] - (c - reach)).abs() < 1e-12 && (b[1] - (c + reach)).abs() < 1e-12);
        assert_eq!(env.piece_circle(1), Some([c, -r, r + h]));
        assert!(env.piece_is_flat(0) && !env.piece_is_flat(1) && env.piece_is_flat(2));
    }
}

#[test]
fn polylines_are_the_brute_force_maximum() {
    let pits = [
        Pothole::builder()
            .depth(0.1)
            .length(0.5)
            .at_distance(5.0)
            .unwrap(),
        Pothole::builder()
            .depth(0.15)
            .length(2.0)
            .at_distance(5.0)
            .unwrap(),
        Pothole::builder()
            .depth(0.1)
            .length(0.8)
            .edge(0.05)
            .at_distance(5.0)
            .unwrap(),
    ];
    for (k, pit) in pits.iter().enumerate() {
        for r in [0.2, 0.55, 2.0] {
            let env = Envelope::new(pit, r).unwrap();
            let (err, x) = worst(&env, pit, 3.0, 10.0, 1500);
            assert!(err < 1e-11, "pothole {k}, R {r}: {err} at {x}");
        }
    }
    let ramp = Ramp::builder()
        .height(0.3)
        .length(0.4)
        .at_distance(2.0)
        .unwrap();
    let env = Envelope::new(&ramp, 0.55).unwrap();
    let (err, x) = worst(&env, &ramp, 0.0, 4.0, 1500);
    assert!(err < 1e-11, "ramp: {err} at {x}");
    // A rough measured profile: sharp and gentle corners, convex and concave, and jumps.
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut x = vec![0.0];
    let mut z = vec![0.0];
    for _ in 0..60 {
        x.push(x.last().unwrap() + 0.01 + 0.3 * next());
        z.push(0.1 * (next() - 0.5));
    }
    let end = *x.last().unwrap();
    let profile = Sampled::new(x, z).unwrap();
    for r in [0.05, 0.55] {
        let env = Envelope::new(&profile, r).unwrap();
        let (err, at) = worst(&env, &profile, -1.0, end + 1.0, 3000);
        assert!(err < 1e-11, "profile, R {r}: {err} at {at}");
        // Every piece is one vertex circle or one offset segment.
        assert!(env.first.windows(2).all(|w| w[1] - w[0] == 1));
    }
}

#[test]
fn curved_roads_are_sampled_within_the_sagitta() {
    let cosine = CosineBump::builder()
        .height(0.1)
        .length(0.5)
        .at_distance(3.0)
        .unwrap();
    let sine = HalfSineBump::builder()
        .height(0.08)
        .length(1.5)
        .at_distance(3.0)
        .unwrap();
    let dip = CosineBump::builder()
        .height(-0.1)
        .length(0.6)
        .at_distance(3.0)
        .unwrap();
    let roads: [&dyn Road; 3] = [&cosine, &sine, &dip];
    for road in roads {
        for r in [0.1, 0.55] {
            let env = Envelope::new(road, r).unwrap();
            let (err, x) = worst(&env, road, 2.0, 5.5, 700);
            assert!(err < 1e-9, "{}: {err} at {x}", env.name());
            // The sampled curve is not cut at its samples: a handful of pieces.
            let n = env.breakpoints().len();
            assert!(
                n < 12,
                "{}: {n} pieces: {:?}",
                env.name(),
                env.breakpoints()
            );
        }
    }
}

/// A tyre of radius R on a tyre of radius R' is one of radius R + R' (the sum of two discs is
/// a disc): the envelope of an envelope, whose arcs are rolled over in closed form, whose
/// segments and sampled curves are sampled.
#[test]
fn an_envelope_of_an_envelope_adds_the_radii() {
    let step = Step::builder().height(0.1).at_distance(3.0).unwrap();
    let round = HalfRound::builder().height(0.254).at_distance(3.0).unwrap();
    let pit = Pothole::builder()
        .depth(0.1)
        .length(0.8)
        .edge(0.05)
        .at_distance(3.0)
        .unwrap();
    let cosine = CosineBump::builder()
        .height(0.1)
        .length(0.5)
        .at_distance(3.0)
        .unwrap();
    let roads: [&dyn Road; 4] = [&step, &round, &pit, &cosine];
    for road in roads {
        let once = Envelope::new(road, 0.55).unwrap();
        let twice = Envelope::new(&Envelope::new(road, 0.3).unwrap(), 0.25).unwrap();
        for k in 0..=3000 {
            let x = 1.5 + 3.5 * k as f64 / 3000.0;
            let (a, b) = (once.height(x), twice.height(x));
            assert!((a - b).abs() < 1e-9, "{}: {a} vs {b} at {x}", once.name());
        }
    }
}

#[test]
fn a_small_tyre_follows_the_road() {
    let cosine = CosineBump::builder()
        .height(0.1)
        .length(0.5)
        .at_distance(3.0)
        .unwrap();
    let ramp = Ramp::builder()
        .height(0.2)
        .length(0.5)
        .at_distance(3.0)
        .unwrap();
    let profile = Sampled::new(vec![3.0, 3.1, 3.15, 3.5], vec![0.0, 0.05, -0.02, 0.01]).unwrap();
    // Slopes: at most π h / L, 0.4 and 1.4.
    let roads: [(&dyn Road, f64); 3] = [(&cosine, 0.63), (&ramp, 0.4), (&profile, 1.4)];
    for (road, slope) in roads {
        for r in [1e-2, 1e-4, 1e-6] {
            let env = Envelope::new(road, r).unwrap();
            for k in 0..=5000 {
                let x = 2.9 + 0.8 * k as f64 / 5000.0;
                let (e, z) = (env.height(x), road.height(x));
                // Never below the road, never above its highest point within R.
                assert!(
                    e >= z - 1e-9 && e - z <= slope * r + 1e-9,
                    "R {r} at {x}: {e} vs {z}"
                );
            }
        }
    }
}

#[test]
fn pieces_are_smooth_and_meet_where_the_tyre_does() {
    let pit = Pothole::builder()
        .depth(0.1)
        .length(0.8)
        .edge(0.05)
        .at_distance(3.0)
        .unwrap();
    let round = HalfRound::builder().height(0.1).at_distance(3.0).unwrap();
    let cosine = CosineBump::builder()
        .height(0.1)
        .length(0.5)
        .at_distance(3.0)
        .unwrap();
    let roads: [&dyn Road; 3] = [&pit, &round, &cosine];
    for road in roads {
        let env = Envelope::new(road, 0.55).unwrap();
        let b = env.breakpoints();
        // Continuous (no wall is taller than the tyre): the two formulas agree at each break.
        for (p, &t) in b.iter().enumerate() {
            let (l, r) = (env.piece_height(p, t), env.piece_height(p + 1, t));
            assert!((l - r).abs() < 1e-12, "{} at {t}: {l} vs {r}", env.name());
        }
        // Inside a piece no kink: second differences of a circle of radius >= R, or of a
        // sampled curve's offset, whose chords turn by under 1e-3 rad.
        for (p, w) in b.windows(2).enumerate() {
            let n = 4000;
            let h = (w[1] - w[0]) / n as f64;
            for k in 1..n {
                let x = w[0] + h * k as f64;
                let z = |x| env.piece_height(p + 1, x);
                let d2 = (z(x - h) - 2.0 * z(x) + z(x + h)).abs();
                assert!(
                    d2 <= 100.0 * h * h + 1e-3 * h,
                    "{}: kink at {x}",
                    env.name()
                );
            }
        }
        // Level pieces are level.
        for p in 0..=b.len() {
            if env.piece_is_flat(p) {
                let (a, c) = (
                    b.get(p.wrapping_sub(1)).copied().unwrap_or(-5.0),
                    b.get(p).copied().unwrap_or(20.0),
                );
                let z0 = env.piece_height(p, a);
                assert!((0..=50).all(|k| env.piece_height(p, a + (c - a) * k as f64 / 50.0) == z0));
            }
        }
    }
}

#[test]
fn a_random_road_is_rolled_over_quickly() {
    let psd = RoadPsd::class(RoadClass::D);
    let options = ProfileOptions {
        length: 200.0,
        ..ProfileOptions::default()
    };
    let road = Iso8608Road::generate(psd, options).unwrap();
    let env = Envelope::new(&road, 0.55).unwrap();
    let (err, x) = worst(&env, &road, 0.0, 200.0, 800);
    assert!(err < 1e-11, "{err} at {x}");
    assert_eq!(env.shortest_feature(), road.shortest_feature());
    // Hints as the integrators give them: the same pieces as the binary search.
    let lags = [0.0, 1.5, 3.0];
    let mut out = [0; 3];
    for k in 0..2000 {
        let front = 0.1 * k as f64;
        env.pieces_behind(front, &lags, &mut out);
        for (p, lag) in out.iter().zip(lags) {
            assert_eq!(*p, env.piece_at(front - lag));
        }
    }
}

#[test]
fn bad_radii_and_roads_are_refused() {
    let step = Step::builder().at_distance(1.0).unwrap();
    for r in [0.0, -0.5, f64::NAN, f64::INFINITY] {
        let Err(e) = Envelope::new(&step, r) else {
            panic!("R = {r} accepted")
        };
        assert!(
            matches!(e, RoadError::OutOfRange(ref o) if o.field == "tyre_radius"),
            "{e}"
        );
    }
    /// A road that rises for ever after its one breakpoint.
    #[derive(Debug)]
    struct Rising;
    impl Road for Rising {
        fn name(&self) -> String {
            "rising".into()
        }
        fn breakpoints(&self) -> &[f64] {
            &[0.0]
        }
        fn piece_height(&self, piece: usize, x: f64) -> f64 {
            if piece == 0 { 0.0 } else { 0.1 * x }
        }
        fn is_piecewise_linear(&self) -> bool {
            true
        }
    }
    let Err(e) = Envelope::new(&Rising, 0.5) else {
        panic!("a rising road accepted")
    };
    assert_eq!(
        e.to_string(),
        "road `rising`: allowed under a tyre envelope is a road level before its first breakpoint and after its last"
    );
    // A bump too sharp to sample within the sagitta.
    let sharp = CosineBump::builder()
        .height(1e3)
        .length(1e-3)
        .at_distance(0.0)
        .unwrap();
    let e = Envelope::new(&sharp, 0.5).unwrap_err();
    assert!(
        matches!(e, RoadError::OutOfRange(ref o) if o.field == "envelope_points"),
        "{e}"
    );
}

#[test]
fn an_envelope_is_a_road_to_box_and_send() {
    fn sendable<T: Send + Sync + 'static>(_: &T) {}
    let round = HalfRound::builder()
        .height(0.254)
        .at_distance(10.0)
        .unwrap();
    let env = Envelope::new(&round, 0.55).unwrap();
    sendable(&env);
    assert_eq!(
        env.name(),
        "halfround(h=0.254 m, x=10 m) under a 0.55 m tyre"
    );
    assert!(!env.is_piecewise_linear());
    assert_eq!(env.shortest_feature(), Some(("half-round length", 0.508)));
    let boxed: Box<dyn Road> = Box::new(env.clone());
    let moved = std::thread::spawn(move || boxed.height(10.3))
        .join()
        .unwrap();
    assert_eq!(moved, env.height(10.3));
    // Through a box the arcs are still seen: the envelope of the boxed road is the same.
    let spec: Box<dyn Road> = "halfround:h=0.254,x=10"
        .parse::<crate::road::RoadSpec>()
        .unwrap()
        .build(10.0)
        .unwrap();
    assert_eq!(Envelope::new(&spec, 0.55).unwrap(), env);
}

#[test]
fn steep_slopes_are_rolled_over_too() {
    // Slopes of 1e5 and 1e8, against the definition.
    for length in [1e-6, 1e-9] {
        let ramp = Ramp::builder()
            .height(0.1)
            .length(length)
            .at_distance(3.0)
            .unwrap();
        let env = Envelope::new(&ramp, 0.5).unwrap();
        let (err, x) = worst(&env, &ramp, 2.0, 4.0, 1000);
        assert!(err < 1e-10, "length {length}: {err} at {x}");
    }
    // A slope that overflows: the ends' circles alone, every height finite.
    let wall = Ramp::builder()
        .height(1e300)
        .length(1e-300)
        .at_distance(3.0)
        .unwrap();
    let env = Envelope::new(&wall, 0.5).unwrap();
    assert!((0..=100).all(|k| env.height(2.0 + 0.02 * k as f64).is_finite()));
    assert_eq!(env.height(2.4), 0.0);
    assert_eq!(env.height(2.5), 1e300);
}
