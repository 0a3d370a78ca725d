use super::*;
use crate::road::{
    CosineBump, Envelope, Excitation, HalfRound, Iso8608Road, Pothole, ProfileOptions, RoadClass,
    RoadPsd, Sampled, Step,
};
use crate::{Channel, Method, RuntimeModel, SimOptions, record};

const POSITIONS: [f64; 4] = [2.38, 0.79, -0.79, -2.38];

fn roads() -> Vec<Box<dyn Road>> {
    let round = HalfRound::builder().height(0.254).at_distance(3.0).unwrap();
    let options = ProfileOptions {
        length: 100.0,
        ..ProfileOptions::default()
    };
    vec![
        Box::new(Step::builder().height(0.1).at_distance(3.0).unwrap()),
        Box::new(
            Pothole::builder()
                .depth(0.1)
                .length(0.8)
                .edge(0.05)
                .at_distance(3.0)
                .unwrap(),
        ),
        Box::new(Sampled::new(vec![1.0, 2.0, 2.5, 4.0], vec![0.0, 0.05, -0.02, 0.01]).unwrap()),
        Box::new(Iso8608Road::generate(RoadPsd::class(RoadClass::C), options).unwrap()),
        Box::new(Envelope::new(&round, 0.55).unwrap()),
        Box::new(round),
        Box::new(CosineBump::builder().length(2.0).at_distance(3.0).unwrap()),
    ]
}

/// Wheel pieces and heights over a run's stretches as the integrators take them: the pieces
/// of a step judged at its midpoint and kept between steps (the hints), the heights at its
/// two ends and middle.
fn drive<R: Road + ?Sized>(exc: &Excitation<'_, R>, t_end: f64) -> Vec<f64> {
    let n = exc.wheels();
    let mut cuts = exc.breakpoint_times(0.0, t_end);
    cuts.extend((0..=700).map(|k| t_end * k as f64 / 700.0));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let (mut pieces, mut z) = (vec![0; n], vec![0.0; n]);
    let mut out = Vec::new();
    for w in cuts.windows(2) {
        exc.pieces(w[0], w[1], &mut pieces);
        for t in [w[0], 0.5 * (w[0] + w[1]), w[1]] {
            exc.heights(t, &pieces, &mut z);
            out.extend_from_slice(&z);
        }
    }
    out
}

#[test]
fn copies_of_one_road_are_that_road() {
    let v = 10.0;
    for (k, road) in roads().into_iter().enumerate() {
        // The same road again for each wheel, made afresh.
        let copies = (0..POSITIONS.len())
            .map(|_| roads().swap_remove(k))
            .collect();
        let wheels = WheelRoads::new(copies).unwrap();
        assert_eq!(wheels.name(), road.name());
        assert_eq!(wheels.breakpoints(), road.breakpoints());
        assert_eq!(wheels.is_piecewise_linear(), road.is_piecewise_linear());
        assert_eq!(wheels.shortest_feature(), road.shortest_feature());
        let one = Excitation::new(&*road, v, &POSITIONS);
        let all = Excitation::new(&wheels, v, &POSITIONS);
        assert_eq!(
            one.breakpoint_times(0.0, 3.0),
            all.breakpoint_times(0.0, 3.0)
        );
        let (a, b) = (drive(&one, 3.0), drive(&all, 3.0));
        // Bit for bit: the same formulas at the same points.
        assert!(
            a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{}",
            road.name()
        );
        for t in [0.0, 0.31, 0.5, 1.0] {
            assert_eq!(one.heights_at(t), all.heights_at(t), "{}", road.name());
        }
    }
}

#[test]
fn each_wheel_gets_its_own_road() {
    let v = 10.0;
    let round = HalfRound::builder().height(0.254).at_distance(3.0).unwrap();
    let radii = [0.55, 0.5, 0.45, 0.4];
    let tyres: Vec<Envelope> = radii
        .iter()
        .map(|&r| Envelope::new(&round, r).unwrap())
        .collect();
    let boxed = tyres
        .iter()
        .map(|t| Box::new(t.clone()) as Box<dyn Road>)
        .collect();
    let wheels = WheelRoads::new(boxed).unwrap();
    assert!(
        wheels
            .name()
            .starts_with("wheel 1: halfround(h=0.254 m, x=3 m) under a 0.55 m tyre; wheel 2: ")
    );
    let exc = Excitation::new(&wheels, v, &POSITIONS);
    // Every wheel is stopped at each of its road's breakpoints.
    let times = exc.breakpoint_times(0.0, 3.0);
    for (i, tyre) in tyres.iter().enumerate() {
        for &b in tyre.breakpoints() {
            let lag = POSITIONS[0] - POSITIONS[i];
            let t = (b + lag) / v;
            assert!(times.contains(&t), "wheel {i} at {b}");
        }
    }
    let n = POSITIONS.len();
    let (mut pieces, mut z) = (vec![0; n], vec![0.0; n]);
    let mut seen = 0;
    for k in 0..=3000 {
        let t = 3.0 * k as f64 / 3000.0;
        exc.pieces(t, t, &mut pieces);
        exc.heights(t, &pieces, &mut z);
        for (i, tyre) in tyres.iter().enumerate() {
            let x = exc.wheel_x(i, t);
            assert_eq!(z[i], tyre.height(x), "wheel {i} at {t}");
            assert_eq!(
                wheels.piece_is_flat(pieces[i]),
                tyre.piece_is_flat(tyre.piece_at(x))
            );
            seen += usize::from(z[i] > 0.0);
        }
        assert_eq!(exc.heights_at(t), z);
    }
    assert!(seen > 100, "the wheels met the bump");
    // Asked without a wheel, the front wheel's road.
    assert_eq!(wheels.height(3.2), tyres[0].height(3.2));
}

/// Through a whole run: the generated record of a wheel-roads road of one road is that road's,
/// and with a tyre per axle each axle's `zr` is its own tyre's envelope.
#[test]
fn a_run_on_wheel_roads_sees_each_road() {
    let car = RuntimeModel::paper(&POSITIONS).unwrap();
    let round = HalfRound::builder().height(0.1).at_distance(3.0).unwrap();
    let tyre = |r| Envelope::new(&round, r).unwrap();
    for method in [Method::Rk4, Method::Dopri5] {
        let opts = SimOptions {
            speed: 10.0,
            t_end: 1.5,
            dt: 1e-3,
            method,
            ..Default::default()
        };
        let same = (0..4)
            .map(|_| Box::new(tyre(0.5)) as Box<dyn Road>)
            .collect();
        let a = record(&car, &tyre(0.5), &opts).unwrap();
        let b = record(&car, &WheelRoads::new(same).unwrap(), &opts).unwrap();
        assert_eq!(a, b, "{method:?}");
        let radii = [0.55, 0.5, 0.45, 0.4];
        let each = radii
            .iter()
            .map(|&r| Box::new(tyre(r)) as Box<dyn Road>)
            .collect();
        let c = record(&car, &WheelRoads::new(each).unwrap(), &opts).unwrap();
        let t = c.channel(Channel::Time).unwrap();
        for (i, &r) in radii.iter().enumerate() {
            let zr = c.channel(Channel::Road(i)).unwrap();
            let own = tyre(r);
            for (k, (&tk, &z)) in t.iter().zip(zr).enumerate() {
                let x = opts.speed * tk - (POSITIONS[0] - POSITIONS[i]);
                assert!((z - own.height(x)).abs() < 1e-15, "axle {i}, sample {k}");
            }
        }
    }
}

#[test]
#[should_panic(expected = "4 wheels on 2 wheel roads")]
fn more_wheels_than_roads_is_a_mistake_of_the_caller() {
    let step = |x| Box::new(Step::builder().at_distance(x).unwrap()) as Box<dyn Road>;
    let wheels = WheelRoads::new(vec![step(1.0), step(2.0)]).unwrap();
    let exc = Excitation::new(&wheels, 10.0, &POSITIONS);
    exc.heights_at(0.0);
}
