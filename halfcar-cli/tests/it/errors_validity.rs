//! What the model cannot answer is refused, in one line naming what was typed: a layout the hull
//! cannot stand on, axles too close for a pitch stiffness, dopri5 tolerances that control
//! nothing, a random-road band that the profile cannot hold, an undamped vehicle on a random
//! road, a speed that is 0 in m/s, a `ride` whose length cannot be run. The binary's cases are in
//! `docs/errors.md` (section `errors_validity`, rendered from [`CASES`]); the warnings (exit 0)
//! are tested in `halfcar-cli/tests/it/validity.rs`.

use crate::cases::{Case, check_cases, check_doc_section, render};

const CASES: &[Case] = &[
    Case {
        id: "axles-behind-cg",
        class: "every axle behind the centre of gravity: an axle load is negative",
        args: &["simulate", "--axles=-1,-2"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --axles: static load on axle 2 is -106000 N (of the vehicle's weight 111600 N): allowed is every axle carrying a positive load, i.e. axles on both sides of the centre of gravity",
    },
    Case {
        id: "axles-too-close",
        class: "axles so close that the pitch stiffness is rounding noise",
        args: &["modes", "--axles=1e-9,0"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --axles: wheelbase 1e-9 m gives a pitch stiffness 1.96e-22 of the model's stiffest (below 1e-10 its pitch frequency is rounding noise): allowed is axles further apart, a wheelbase of about 7.1e-4 m or more for these parameters",
    },
    Case {
        id: "rtol-too-large",
        class: "dopri5 tolerance above 0.1",
        args: &["simulate", "--method", "dopri5", "--rtol", "1"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: invalid value '1' for '--rtol <RTOL>': 1: allowed is > 0 and <= 0.1 (see --help)",
    },
    Case {
        id: "atol-too-large",
        class: "dopri5 absolute tolerance above 0.1",
        args: &["simulate", "--method", "dopri5", "--atol", "1e10"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: invalid value '1e10' for '--atol <ATOL>': 1e10: allowed is > 0 and <= 0.1 (see --help)",
    },
    Case {
        id: "iso-band-above-nyquist",
        class: "random-road band above the sampling's Nyquist limit",
        args: &["ride", "--road", "iso8608:C,dx=1000"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --road: road nmax = 10: allowed range is <= 1/(2 dx) = 5e-4 cycle/m, the shortest wavelength that samples dx = 1000 m apart can hold (lower dx to 0.05 m or less, or nmax)",
    },
    Case {
        id: "iso-band-longer-than-road",
        class: "random-road band longer than the road",
        args: &["simulate", "--road", "iso8608:C,length=50"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --road: road nmin = 0.011: allowed range is >= 1/length = 0.02 cycle/m, the longest wavelength a road of length = 50 m holds (raise length to 90.91 m or more, or nmin)",
    },
    Case {
        id: "undamped-random",
        class: "undamped vehicle on a random road: the spectral integral diverges",
        args: &["ride", "--vehicle", "undamped.toml", "--length", "1000"],
        files: &[(
            "undamped.toml",
            b"axles = [2.38, -2.38]\nmb = 11000.0\niy = 57499.2\nkb = 200000.0\ncb = 0.0\nkw = 1250000.0\nmw = 190.0\n",
        )],
        shown: "halfcar ride --vehicle undamped.toml (cb = 0.0) --length 1000",
        code: 2,
        message: "halfcar: random response: the mode at 0.8908 Hz has damping ratio 9.2e-16, inside the road's band 0.1833..166.7 Hz: the random response diverges at an undamped resonance: allowed is a vehicle with damping (cb > 0)",
    },
    Case {
        id: "speed-zero-in-m-per-s",
        class: "speed so small it is 0 in m/s",
        args: &["simulate", "--speed", "5e-324"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: invalid value '5e-324' for '--speed <KM/H>': 5e-324: allowed is a speed in km/h, finite and > 0 and at least 3.5e-323 (this one is 0 m/s in f64) (see --help)",
    },
    Case {
        id: "ride-too-short",
        class: "`ride` over a road too short for one step (ride has no --t-end)",
        args: &["ride", "--road", "step", "--length", "1e-9"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --speed 60 km/h over 1e-9 m of road lasts 6e-11 s, 6e-8 steps of --dt 0.001 s: allowed is 1 to 1e10 steps (change --speed, --length or the road, or --dt)",
    },
    Case {
        id: "huge-length-exponent",
        class: "huge values are shown in exponent form",
        args: &["ride", "--road", "iso8608:C", "--length", "1e300"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: --length 1e300 m: road length = 1e300: allowed range is at most 16777216 samples of dx = 0.02 m, i.e. length <= 335544.3 m",
    },
    Case {
        id: "exact-with-stops",
        class: "method exact on a vehicle with stops or rebound damping",
        args: &["simulate", "--vehicle", "8x8-stops.toml", "--method", "exact", "--t-end", "1"],
        files: &[("8x8-stops.toml", include_bytes!("../../../vehicles/8x8-stops.toml"))],
        shown: "vehicles/8x8-stops.toml",
        code: 2,
        message: "halfcar: --method exact solves the linear model, and this vehicle has a bump stop on axle 1: allowed are methods rk4 and dopri5 for it",
    },
    Case {
        id: "exact-lift-off",
        class: "method exact on a run where a wheel leaves the ground",
        args: &["simulate", "--method", "exact", "--road", "step:h=-0.2,t=0.5", "--t-end", "2", "--format", "summary"],
        files: &[],
        shown: "",
        code: 2,
        message: "halfcar: the tyre of axle 1 would pull at t = 0.5 s (the wheel leaves the ground), and method exact solves the linear model: allowed are methods rk4 and dopri5 for this run, or contact linear for the textbook tyre that pulls",
    },
];

#[test]
fn what_the_model_cannot_answer_is_refused() {
    check_cases(CASES);
}

#[test]
fn docs_table_lists_every_case() {
    check_doc_section("errors_validity", &render("errors_validity", CASES));
}
