//! Every class of bad command-line flag, with the exact line it is refused with. The table in
//! `docs/errors.md` (section `errors_flags`) is rendered from [`CASES`]: a message changed here
//! must change there (`HALFCAR_BLESS_DOCS=1 cargo test -p halfcar-cli --test it errors_flags`
//! rewrites it).

use crate::cases::{Case, case, check_cases, check_doc_section, render};

/// A 65-axle list: one past the largest layout.
const AXLES_65: &str = "--axles=32,31,30,29,28,27,26,25,24,23,22,21,20,19,18,17,16,15,14,13,12,11,10,9,8,7,6,5,4,3,2,1,0,-1,-2,-3,-4,-5,-6,-7,-8,-9,-10,-11,-12,-13,-14,-15,-16,-17,-18,-19,-20,-21,-22,-23,-24,-25,-26,-27,-28,-29,-30,-31,-32";

/// The bad flags of `halfcar simulate` (and the layers every command shares: vehicle choice,
/// roads, output paths, the parser).
const CASES: &[Case] = &[
    case(
        "speed-zero",
        "speed zero",
        &["simulate", "--speed", "0"],
        2,
        "halfcar: invalid value '0' for '--speed <KM/H>': 0: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "speed-negative",
        "speed negative",
        &["simulate", "--speed", "-10"],
        2,
        "halfcar: invalid value '-10' for '--speed <KM/H>': -10: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "speed-negative-exponent",
        "speed negative, in exponent form",
        &["simulate", "--speed", "-1e5"],
        2,
        "halfcar: invalid value '-1e5' for '--speed <KM/H>': -100000: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "speed-nan",
        "speed not finite (NaN)",
        &["simulate", "--speed", "nan"],
        2,
        "halfcar: invalid value 'nan' for '--speed <KM/H>': NaN: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "speed-inf",
        "speed not finite (inf)",
        &["simulate", "--speed", "-inf"],
        2,
        "halfcar: invalid value '-inf' for '--speed <KM/H>': -inf: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "speed-text",
        "speed not a number",
        &["simulate", "--speed", "fast"],
        2,
        "halfcar: invalid value 'fast' for '--speed <KM/H>': `fast` is not a number; allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "dt-zero",
        "dt zero",
        &["simulate", "--dt", "0"],
        2,
        "halfcar: invalid value '0' for '--dt <S>': 0: allowed is a time in s, finite and > 0 (see --help)",
    ),
    case(
        "dt-negative",
        "dt negative",
        &["simulate", "--dt", "-1e-3"],
        2,
        "halfcar: invalid value '-1e-3' for '--dt <S>': -0.001: allowed is a time in s, finite and > 0 (see --help)",
    ),
    case(
        "dt-above-t-end",
        "dt above t-end",
        &["simulate", "--dt", "2", "--t-end", "1"],
        2,
        "halfcar: --dt = 2: allowed range is <= t-end = 1 s",
    ),
    case(
        "dt-above-rk4-limit",
        "RK4 step above the model's stability limit (the limit quoted)",
        &["simulate", "--dt", "0.05"],
        2,
        "halfcar: --dt = 0.05 s is above the RK4 stability limit of this model, 0.032352 s (from its fastest eigenvalue): allowed is dt <= 0.032352 s",
    ),
    case(
        "dt-too-many-steps",
        "more than 1e10 steps (t-end / dt)",
        &["simulate", "--t-end", "1e6", "--dt", "1e-6"],
        2,
        "halfcar: --dt = 1e-6: allowed range is t-end / dt <= 1e10 steps, i.e. dt >= 1e-4 s for t-end = 1e6 s",
    ),
    case(
        "t-end-zero",
        "t-end zero",
        &["simulate", "--t-end", "0"],
        2,
        "halfcar: invalid value '0' for '--t-end <S>': 0: allowed is a time in s, finite and > 0 (see --help)",
    ),
    case(
        "t-end-inf",
        "t-end not finite",
        &["simulate", "--t-end", "inf"],
        2,
        "halfcar: invalid value 'inf' for '--t-end <S>': inf: allowed is a time in s, finite and > 0 (see --help)",
    ),
    case(
        "json-too-large",
        "`--format json` (or `--plot`) over more samples than memory holds",
        &[
            "simulate", "--t-end", "1000", "--dt", "1e-5", "--format", "json",
        ],
        2,
        "halfcar: --format json keeps every sample in memory: 100000001 samples x 21 channels = 2.100e9 values: allowed is at most 5e7 values (raise --dt, lower --t-end, or use --format csv or summary)",
    ),
    case(
        "method-unknown",
        "unknown integrator",
        &["simulate", "--method", "euler"],
        2,
        "halfcar: invalid value 'euler' for '--method <METHOD>': allowed is one of rk4, dopri5, exact (see --help)",
    ),
    case(
        "exact-needs-linear-road",
        "`--method exact` on a road that is not piecewise linear",
        &["simulate", "--road", "bump", "--method", "exact"],
        2,
        "halfcar: --method exact needs a piecewise-linear road (step, ramp, sampled); road `bump(h=0.1 m, length=0.5 m, x=11.1 m)` is not: use rk4 or dopri5",
    ),
    case(
        "rtol-negative",
        "tolerance not > 0",
        &["simulate", "--method", "dopri5", "--rtol", "-1"],
        2,
        "halfcar: invalid value '-1' for '--rtol <RTOL>': -1: allowed is > 0 and <= 0.1 (see --help)",
    ),
    case(
        "atol-text",
        "tolerance not a number",
        &["simulate", "--atol", "tiny"],
        2,
        "halfcar: invalid value 'tiny' for '--atol <ATOL>': `tiny` is not a number; allowed is > 0 and <= 0.1 (see --help)",
    ),
    case(
        "format-unknown",
        "unknown output format",
        &["simulate", "--format", "xml"],
        2,
        "halfcar: invalid value 'xml' for '--format <FORMAT>': allowed is one of csv, json, summary (see --help)",
    ),
    case(
        "model-unknown",
        "unknown model kind",
        &["simulate", "--model", "hybrid"],
        2,
        "halfcar: invalid value 'hybrid' for '--model <MODEL>': allowed is one of generated, runtime (see --help)",
    ),
    case(
        "vehicle-unknown-preset",
        "unknown preset",
        &["simulate", "--vehicle", "10x10"],
        2,
        "halfcar: --vehicle `10x10`: allowed is 4x4, 6x6, 8x8 or a path to a .toml vehicle file",
    ),
    case(
        "vehicle-missing-file",
        "vehicle file that does not exist",
        &["simulate", "--vehicle", "missing.toml"],
        2,
        "halfcar: --vehicle missing.toml: cannot read: No such file or directory (os error 2)",
    ),
    case(
        "vehicle-and-axles",
        "`--vehicle` and `--axles` together",
        &["simulate", "--vehicle", "4x4", "--axles=2,-2"],
        2,
        "halfcar: the argument '--vehicle <PRESET|FILE.toml>' cannot be used with '--axles <M,M,..>' (see --help)",
    ),
    case(
        "axles-one",
        "fewer than 2 axles",
        &["simulate", "--axles=1"],
        2,
        "halfcar: --axles: axles: 1 given, allowed is 2 to 64 (one axle leaves the pitch unrestrained)",
    ),
    case(
        "axles-65",
        "more than 64 axles",
        &["simulate", AXLES_65],
        2,
        "halfcar: --axles: axles: 65 given, allowed is 2 to 64 (one axle leaves the pitch unrestrained)",
    ),
    case(
        "axles-duplicate",
        "two axles at one position",
        &["simulate", "--axles=2.38,2.38"],
        2,
        "halfcar: --axles: axles[2] = 2.38 m repeats axles[1]: allowed is distinct positions",
    ),
    case(
        "axles-unsorted",
        "axles not listed front to rear",
        &["simulate", "--axles=-1,1"],
        2,
        "halfcar: --axles: axles[2] = 1 m is ahead of axles[1] = -1 m: allowed is strictly decreasing positions, front (+) to rear (-)",
    ),
    case(
        "axles-text",
        "axle position not a number",
        &["simulate", "--axles=1,x"],
        2,
        "halfcar: --axles: `x` is not a number; allowed is a comma-separated list of numbers",
    ),
    case(
        "axles-empty-item",
        "empty item in the axle list",
        &["simulate", "--axles=1,,-1"],
        2,
        "halfcar: --axles: `` is not a number; allowed is a comma-separated list of numbers",
    ),
    case(
        "axles-nan",
        "axle position not finite",
        &["simulate", "--axles=1,nan"],
        2,
        "halfcar: --axles: NaN: allowed is finite numbers",
    ),
    case(
        "road-unknown",
        "unknown road",
        &["simulate", "--road", "puddle"],
        2,
        "halfcar: invalid value 'puddle' for '--road <SPEC>': road kind `puddle`: allowed is one of step[:h=M,t=S|x=M], ramp[:h=M,length=M,t=S|x=M], bump[:h=M,length=M,t=S|x=M], cosine[:h=M,length=M,t=S|x=M], halfround[:h=M,t=S|x=M], pothole[:depth=M,length=M,edge=M,t=S|x=M], iso8608:CLASS|gd=M3,w=W|rms=M[,seed=N,length=M,dx=M,nmin=C/M,nmax=C/M,lead=M], csv:PATH (see --help)",
    ),
    case(
        "road-unknown-parameter",
        "road parameter the kind does not take",
        &["simulate", "--road", "step:height=1"],
        2,
        "halfcar: invalid value 'step:height=1' for '--road <SPEC>': road parameter `height` of step: allowed is h, t or x for step (see --help)",
    ),
    case(
        "road-no-equals",
        "road parameter without a value",
        &["simulate", "--road", "step:h"],
        2,
        "halfcar: invalid value 'step:h' for '--road <SPEC>': road parameter `h`: allowed is key=value (see --help)",
    ),
    case(
        "road-text",
        "road parameter not a number",
        &["simulate", "--road", "step:h=abc"],
        2,
        "halfcar: invalid value 'step:h=abc' for '--road <SPEC>': road h: allowed is a number (got `abc`) (see --help)",
    ),
    case(
        "road-nan",
        "road parameter not finite",
        &["simulate", "--road", "step:h=nan"],
        2,
        "halfcar: invalid value 'step:h=nan' for '--road <SPEC>': road h = NaN: allowed range is finite, in m (see --help)",
    ),
    case(
        "road-length-zero",
        "road length not > 0",
        &["simulate", "--road", "ramp:length=0"],
        2,
        "halfcar: invalid value 'ramp:length=0' for '--road <SPEC>': road length = 0: allowed range is finite and > 0 m (see --help)",
    ),
    case(
        "road-halfround-zero",
        "half-round height not > 0",
        &["simulate", "--road", "halfround:h=0"],
        2,
        "halfcar: invalid value 'halfround:h=0' for '--road <SPEC>': road h = 0: allowed range is finite and > 0 m (see --help)",
    ),
    case(
        "road-halfround-negative",
        "half-round height negative",
        &["simulate", "--road", "halfround:h=-0.254"],
        2,
        "halfcar: invalid value 'halfround:h=-0.254' for '--road <SPEC>': road h = -0.254: allowed range is finite and > 0 m (see --help)",
    ),
    case(
        "road-halfround-inf",
        "half-round height not finite",
        &["simulate", "--road", "halfround:h=inf"],
        2,
        "halfcar: invalid value 'halfround:h=inf' for '--road <SPEC>': road h = inf: allowed range is finite and > 0 m (see --help)",
    ),
    case(
        "road-time-overflow",
        "road placed at a time whose distance overflows",
        &["simulate", "--road", "step:t=1e308"],
        2,
        "halfcar: --road: road t = 1e308: allowed range is finite, with speed·t finite (here speed = 11.11111111111111 m/s)",
    ),
    case(
        "road-iso-class",
        "unknown ISO 8608 class",
        &["simulate", "--road", "iso8608:Q"],
        2,
        "halfcar: invalid value 'iso8608:Q' for '--road <SPEC>': road iso8608 class `Q`: allowed is a class letter A to H, or gd=M3,w=W, or rms=M (see --help)",
    ),
    case(
        "plot-extension",
        "plot file that is not .svg or .png",
        &["simulate", "--plot", "run.pdf"],
        2,
        "halfcar: --plot run.pdf: allowed is a file name ending in .svg or .png",
    ),
    case(
        "output-folder",
        "output path that is a folder",
        &["simulate", "--output", "."],
        2,
        "halfcar: --output .: is a folder: allowed is a file name",
    ),
    Case {
        files: &[("v.toml", include_bytes!("../../../vehicles/8x8.toml"))],
        ..case(
            "output-is-vehicle",
            "output over the vehicle file it reads",
            &["simulate", "--vehicle", "v.toml", "-o", "v.toml"],
            2,
            "halfcar: --output v.toml is the same file as --vehicle v.toml: allowed is an output that is not an input",
        )
    },
    Case {
        files: &[("road.csv", b"x_m,z_m\n0,0\n100,0.1\n")],
        ..case(
            "output-is-road",
            "output over the road profile it reads",
            &["simulate", "--road", "csv:road.csv", "-o", "road.csv"],
            2,
            "halfcar: --output road.csv is the same file as --road csv:road.csv: allowed is an output that is not an input",
        )
    },
    case(
        "output-is-plot",
        "output and plot into one file",
        &["simulate", "-o", "run.svg", "--plot", "run.svg"],
        2,
        "halfcar: --plot run.svg is the same file as --output run.svg: allowed is a separate file for each output",
    ),
    case(
        "flag-unknown",
        "unknown flag",
        &["simulate", "--sped", "40"],
        2,
        "halfcar: unexpected argument '--sped' found (see --help)",
    ),
    case(
        "flag-twice",
        "flag given twice",
        &["simulate", "--speed", "40", "--speed", "50"],
        2,
        "halfcar: the argument '--speed <KM/H>' cannot be used multiple times (see --help)",
    ),
    case(
        "flag-no-value",
        "flag without its value",
        &["simulate", "--speed"],
        2,
        "halfcar: a value is required for '--speed <KM/H>' but none was supplied (see --help)",
    ),
    case(
        "subcommand-unknown",
        "unknown subcommand",
        &["simulat"],
        2,
        "halfcar: unrecognized subcommand 'simulat' (see --help)",
    ),
    case(
        "extra-argument",
        "stray argument",
        &["simulate", "extra"],
        2,
        "halfcar: unexpected argument 'extra' found (see --help)",
    ),
];

#[test]
fn every_bad_flag_is_refused_with_its_message() {
    check_cases(CASES);
}

#[test]
fn docs_table_lists_every_case() {
    check_doc_section("errors_flags", &render("errors_flags", CASES));
}
