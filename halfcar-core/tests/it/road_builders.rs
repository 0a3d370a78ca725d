//! The obstacle builders against the road specs they share a code path with: the same defaults,
//! the same placement by time or distance, and the same refusals, with the messages the specs
//! give.

use halfcar_core::from_kmh;
use halfcar_core::road::{
    CosineBump, HalfRound, HalfSineBump, Placement, Pothole, Ramp, Road, RoadError, RoadSpec, Step,
};

/// Two roads are the same if their breakpoints are and their heights agree bit for bit on a
/// grid through and around every piece (each piece's formula read at its own points).
fn assert_same_road(a: &dyn Road, b: &dyn Road) {
    assert_eq!(a.name(), b.name());
    assert_eq!(a.breakpoints(), b.breakpoints(), "{}", a.name());
    let (first, last) = (a.breakpoints()[0], *a.breakpoints().last().unwrap());
    for k in 0..=400 {
        let x = first - 1.0 + (last - first + 2.0) * k as f64 / 400.0;
        assert_eq!(
            a.height(x).to_bits(),
            b.height(x).to_bits(),
            "{} at {x}",
            a.name()
        );
    }
}

/// Each builder with no setters is the spec of its kind with no keys, at any speed.
#[test]
fn each_builder_defaults_to_its_spec() {
    for v in [from_kmh(10.0), from_kmh(40.0), 31.7] {
        let spec = |text: &str| text.parse::<RoadSpec>().unwrap().build(v).unwrap();
        assert_same_road(&Step::builder().at_time(1.0, v).unwrap(), &*spec("step"));
        assert_same_road(&Ramp::builder().at_time(1.0, v).unwrap(), &*spec("ramp"));
        assert_same_road(
            &HalfSineBump::builder().at_time(1.0, v).unwrap(),
            &*spec("bump"),
        );
        assert_same_road(
            &CosineBump::builder().at_time(1.0, v).unwrap(),
            &*spec("cosine"),
        );
        assert_same_road(
            &Pothole::builder().at_time(1.0, v).unwrap(),
            &*spec("pothole"),
        );
        assert_same_road(
            &HalfRound::builder().at_time(1.0, v).unwrap(),
            &*spec("halfround"),
        );
        assert_same_road(
            &*RoadSpec::paper().build(v).unwrap(),
            &Step::builder().at_time(1.0, v).unwrap(),
        );
    }
    // The defaults are the values the specs document: h 0.1 m, length 0.5 m (ramp 1 m).
    let d = Ramp::builder().at_distance(0.0).unwrap();
    assert_eq!((d.breakpoints(), d.height(5.0)), (&[0.0, 1.0][..], 0.1));
    let p = Pothole::builder().at_distance(0.0).unwrap();
    assert_eq!((p.breakpoints(), p.height(0.25)), (&[0.0, 0.5][..], -0.1));
}

/// Every setter is the spec key of the same name, and both placements agree with the spec's.
#[test]
fn setters_and_placements_are_the_spec_keys() {
    let v = from_kmh(47.5);
    let spec = |text: &str| text.parse::<RoadSpec>().unwrap().build(v).unwrap();
    let bump = HalfSineBump::builder().height(0.08).length(1.5);
    assert_same_road(
        &bump.at_time(2.5, v).unwrap(),
        &*spec("bump:h=0.08,length=1.5,t=2.5"),
    );
    assert_same_road(
        &bump.at_distance(30.0).unwrap(),
        &*spec("half-sine:length=1.5,h=0.08,x=30"),
    );
    let step = Step::builder().height(-0.05);
    assert_same_road(
        &step.at_distance(-3.0).unwrap(),
        &*spec("step:h=-0.05,x=-3"),
    );
    let ramp = Ramp::builder().height(0.2).length(4.0);
    assert_same_road(
        &ramp.at_time(0.5, v).unwrap(),
        &*spec("ramp:h=0.2,length=4,t=0.5"),
    );
    let cosine = CosineBump::builder().height(0.1).length(2.0);
    assert_same_road(
        &cosine.at_distance(30.0).unwrap(),
        &*spec("cosine:h=0.1,length=2,x=30"),
    );
    let pothole = Pothole::builder().depth(0.1).length(0.8).edge(0.05);
    assert_same_road(
        &pothole.at_time(1.0, v).unwrap(),
        &*spec("pothole:depth=0.1,length=0.8,edge=0.05,t=1"),
    );
    let halfround = HalfRound::builder().height(0.254);
    assert_same_road(
        &halfround.at_distance(10.0).unwrap(),
        &*spec("halfround:h=0.254,x=10"),
    );
    assert_same_road(
        &halfround.at_time(1.5, v).unwrap(),
        &*spec("halfround:t=1.5,h=0.254"),
    );
}

/// `at_time(t, v)` is `at_distance(v t)` for every kind, and `at` is either.
#[test]
fn at_time_is_at_distance_of_speed_times_time() {
    for (t, v) in [
        (1.0, from_kmh(40.0)),
        (2.5, from_kmh(60.0)),
        (-0.3, 7.0),
        (0.0, 13.9),
    ] {
        let x = v * t;
        let step = Step::builder().height(0.07);
        assert_eq!(step.at_time(t, v), step.at_distance(x));
        assert_eq!(step.at(Placement::Time(t), v), step.at_distance(x));
        let ramp = Ramp::builder().height(0.1).length(3.0);
        assert_eq!(ramp.at_time(t, v), ramp.at_distance(x));
        let bump = HalfSineBump::builder().height(0.08).length(1.5);
        assert_eq!(bump.at_time(t, v), bump.at_distance(x));
        assert_eq!(bump.at(Placement::Distance(x), 1e300), bump.at_distance(x)); // speed unread
        let cosine = CosineBump::builder().length(2.0);
        assert_eq!(cosine.at_time(t, v), cosine.at_distance(x));
        let pothole = Pothole::builder().depth(0.2).length(1.0).edge(0.1);
        assert_eq!(pothole.at_time(t, v), pothole.at_distance(x));
        assert_eq!(pothole.at_time(t, v).unwrap().breakpoints()[0], x);
        let halfround = HalfRound::builder().height(0.3);
        assert_eq!(halfround.at_time(t, v), halfround.at_distance(x));
    }
}

fn message<R: Road>(r: Result<R, RoadError>) -> String {
    r.unwrap_err().to_string()
}

/// Inputs that look swapped (a height given as the length, a position as the height) are
/// refused with the spec's message for the same key.
#[test]
fn bad_shapes_and_placements_give_the_specs_messages() {
    let spec = |text: &str| text.parse::<RoadSpec>().unwrap_err().to_string();
    let nan = f64::NAN;
    let cases: [(String, &str); 14] = [
        (
            message(Ramp::builder().length(-4.0).at_distance(0.2)),
            "ramp:length=-4",
        ),
        (
            message(HalfSineBump::builder().length(0.0).at_distance(1.5)),
            "bump:length=0",
        ),
        (
            message(CosineBump::builder().length(f64::INFINITY).at_distance(0.0)),
            "cosine:length=inf",
        ),
        (
            message(Step::builder().height(nan).at_distance(0.1)),
            "step:h=nan",
        ),
        (
            message(
                HalfSineBump::builder()
                    .height(f64::INFINITY)
                    .at_distance(1.0),
            ),
            "bump:h=inf",
        ),
        (
            message(Pothole::builder().depth(-0.1).at_distance(0.0)),
            "pothole:depth=-0.1",
        ),
        (
            message(Pothole::builder().length(1.0).edge(0.6).at_distance(0.0)),
            "pothole:length=1,edge=0.6",
        ),
        (
            message(Pothole::builder().edge(nan).at_distance(0.0)),
            "pothole:edge=nan",
        ),
        (message(Step::builder().at_distance(nan)), "step:x=nan"),
        (
            message(HalfRound::builder().height(0.0).at_distance(1.0)),
            "halfround:h=0",
        ),
        (
            message(HalfRound::builder().height(-0.2).at_distance(1.0)),
            "halfround:h=-0.2",
        ),
        (
            message(HalfRound::builder().height(nan).at_distance(1.0)),
            "halfround:h=nan",
        ),
        (
            message(HalfRound::builder().height(0.2).at_distance(f64::INFINITY)),
            "halfround:h=0.2,x=inf",
        ),
        (
            message(Ramp::builder().at_time(f64::INFINITY, 10.0)),
            "ramp:t=inf",
        ),
    ];
    for (builder, text) in &cases {
        assert_eq!(builder, &spec(text), "{text}");
        assert!(builder.starts_with("road "), "{builder}");
    }
    assert_eq!(
        cases[0].0,
        "road length = -4: allowed range is finite and > 0 m"
    );
    assert_eq!(cases[3].0, "road h = NaN: allowed range is finite, in m");
    assert_eq!(
        cases[6].0,
        "road edge = 0.6: allowed range is 0 to length/2 = 0.5 m"
    );
    // A time whose distance overflows is refused at the speed, as a spec's is at build.
    let over = message(Step::builder().at_time(1e308, 10.0));
    let built = "step:t=1e308".parse::<RoadSpec>().unwrap().build(10.0);
    assert_eq!(over, built.unwrap_err().to_string());
    assert_eq!(
        over,
        "road t = 1e308: allowed range is finite, with speed·t finite (here speed = 10 m/s)"
    );
}
