//! Every class of bad input to the commands other than `simulate` (`paper`, `modes`, `frf`,
//! `optimise`, `ride`, `ride-limit`, `shock-limit`, `fmu`), with the exact line it is refused
//! with. The table in `docs/errors.md` (section `errors_commands`) is rendered from [`CASES`]
//! (`HALFCAR_BLESS_DOCS=1 cargo test -p halfcar-cli --test it errors_commands` rewrites it).
//! The vehicle, road and output-path layers these commands share with `simulate` are in
//! `errors_flags`, `errors_toml` and `errors_csv`.

use crate::cases::{Case, check_cases, check_doc_section, render};

/// The 8x8 preset's file, for a case that needs a file where a folder is asked for.
const GOOD_TOML: &[u8] = include_bytes!("../../../vehicles/8x8.toml");

/// [`crate::cases::case`] with the 8x8 file beside it.
const fn case(
    id: &'static str,
    class: &'static str,
    args: &'static [&'static str],
    code: i32,
    message: &'static str,
) -> Case {
    Case {
        files: &[("good.toml", GOOD_TOML)],
        ..crate::cases::case(id, class, args, code, message)
    }
}

const CASES: &[Case] = &[
    case(
        "paper-dt-unstable",
        "paper: RK4 step above the stability limit",
        &["paper", "--dt", "0.05"],
        2,
        "halfcar: --dt = 0.05 s is above the RK4 stability limit of this model, 0.033962 s (from its fastest eigenvalue): allowed is dt <= 0.033962 s",
    ),
    case(
        "paper-dt-zero",
        "paper: step zero",
        &["paper", "--dt", "0"],
        2,
        "halfcar: invalid value '0' for '--dt <S>': 0: allowed is a time in s, finite and > 0 (see --help)",
    ),
    case(
        "paper-sweep-zero",
        "paper: sweep top speed zero",
        &["paper", "--sweep-max", "0"],
        2,
        "halfcar: invalid value '0' for '--sweep-max <KM/H>': 0: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "paper-sweep-inverted",
        "paper: sweep top below its step",
        &["paper", "--sweep-max", "10", "--sweep-step", "20"],
        2,
        "halfcar: --sweep-max 10: allowed is >= --sweep-step 20",
    ),
    case(
        "paper-sweep-points",
        "paper: a sweep of too many speeds",
        &["paper", "--sweep-step", "1e-300"],
        2,
        "halfcar: --sweep-max 120 with --sweep-step 1e-300: 1.2e302 sweep speeds, allowed is at most 10000",
    ),
    case(
        "paper-out-dot",
        "paper: output folder `.`",
        &["paper", "--out", "."],
        2,
        "halfcar: --out .: it is the current folder or one above it, which would be replaced: allowed is a folder elsewhere (e.g. --out report)",
    ),
    case(
        "paper-out-parent",
        "paper: output folder above the current one",
        &["paper", "--out", ".."],
        2,
        "halfcar: --out ..: it is the current folder or one above it, which would be replaced: allowed is a folder elsewhere (e.g. --out report)",
    ),
    case(
        "paper-memory",
        "paper: a step so fine that the nine cases do not fit in memory",
        &["paper", "--dt", "1e-7"],
        2,
        "halfcar: paper keeps every sample of its nine cases in memory (every channel, at --dt 1e-7 s) = 1.683e10 values: allowed is at most 5e7 values (raise --dt)",
    ),
    Case {
        files: &[
            ("thesis/chapter1.tex", b"my work\n"),
            ("thesis/notes.txt", b"mine\n"),
        ],
        ..case(
            "modes-out-foreign",
            "modes: output folder that halfcar did not write (no `.halfcar-output`)",
            &["modes", "--out", "thesis"],
            2,
            "halfcar: --out thesis: holds 2 entries that halfcar did not write (chapter1.tex, notes.txt) and no .halfcar-output file: allowed is a new or empty folder or one halfcar wrote; name another folder, or add --force to replace it with everything in it",
        )
    },
    case(
        "modes-force-alone",
        "modes: --force without --out",
        &["modes", "--force"],
        2,
        "halfcar: --force: allowed only with --out DIR (it lets --out replace a folder that halfcar did not write)",
    ),
    Case {
        files: &[
            ("rep/.halfcar-output", b"halfcar ride\n"),
            ("rep/road.csv", b"x_m,z_m\n0,0\n100,0.1\n"),
        ],
        ..case(
            "ride-out-holds-input",
            "ride: output folder holding the road profile it reads",
            &["ride", "--road", "csv:rep/road.csv", "--out", "rep"],
            2,
            "halfcar: --road csv:rep/road.csv is inside --out rep, which is replaced as a whole: allowed is an input outside the output folder",
        )
    },
    case(
        "frf-output-is-vehicle",
        "frf: output over the vehicle file it reads",
        &["frf", "--vehicle", "good.toml", "-o", "good.toml"],
        2,
        "halfcar: --output good.toml is the same file as --vehicle good.toml: allowed is an output that is not an input",
    ),
    case(
        "optimise-memory",
        "optimise: a run whose sensitivities do not fit in memory",
        &["optimise", "--t-end", "1e7", "--starts", "1"],
        2,
        "halfcar: optimise keeps every sample's response and sensitivities in memory: 10000000001 samples x 10 values (quantities 1, x5 with their derivatives, x1 speeds, x2 evaluations held at once) = 1.000e11 values: allowed is at most 5e7 values (raise --dt, lower --t-end, or give fewer --speeds or constraints)",
    ),
    case(
        "paper-out-file",
        "paper: output folder is a file",
        &["paper", "--out", "good.toml"],
        2,
        "halfcar: cannot write good.toml: it is a file: allowed is a folder",
    ),
    case(
        "modes-format",
        "modes: unknown format",
        &["modes", "--format", "csv"],
        2,
        "halfcar: invalid value 'csv' for '--format <FORMAT>': allowed is one of md, json (see --help)",
    ),
    case(
        "modes-vehicle",
        "modes: unknown preset",
        &["modes", "--vehicle", "10x10"],
        2,
        "halfcar: --vehicle `10x10`: allowed is 4x4, 6x6, 8x8 or a path to a .toml vehicle file",
    ),
    case(
        "frf-points-one",
        "frf: fewer than 2 frequencies",
        &["frf", "--points", "1"],
        2,
        "halfcar: invalid value '1' for '--points <N>': 1: allowed is an integer from 2 to 100000 (see --help)",
    ),
    case(
        "frf-points-many",
        "frf: too many frequencies",
        &["frf", "--points", "100001"],
        2,
        "halfcar: invalid value '100001' for '--points <N>': 100001: allowed is an integer from 2 to 100000 (see --help)",
    ),
    case(
        "frf-band-inverted",
        "frf: f-max below f-min",
        &["frf", "--f-min", "10", "--f-max", "1"],
        2,
        "halfcar: --f-max = 1: allowed range is finite and > f-min (10 Hz)",
    ),
    case(
        "frf-f-min-zero",
        "frf: f-min zero",
        &["frf", "--f-min", "0"],
        2,
        "halfcar: invalid value '0' for '--f-min <HZ>': 0: allowed is a frequency in Hz, finite and > 0 (see --help)",
    ),
    case(
        "frf-f-max-inf",
        "frf: f-max not finite",
        &["frf", "--f-max", "inf"],
        2,
        "halfcar: invalid value 'inf' for '--f-max <HZ>': inf: allowed is a frequency in Hz, finite and > 0 (see --help)",
    ),
    case(
        "frf-plot-kind",
        "frf: plot of an unknown kind",
        &["frf", "--plot", "p.pdf"],
        2,
        "halfcar: --plot p.pdf: allowed is a file name ending in .svg or .png",
    ),
    case(
        "optimise-box-inverted",
        "optimise: c-min above c-max",
        &["optimise", "--c-min", "9e4"],
        2,
        "halfcar: --c-min = 90000: allowed range is < c-max = 80000 N·s/m",
    ),
    case(
        "optimise-c-min-negative",
        "optimise: negative c-min",
        &["optimise", "--c-min", "-1"],
        2,
        "halfcar: --c-min = -1: allowed range is finite and >= 0 N·s/m",
    ),
    case(
        "optimise-starts-zero",
        "optimise: no starts",
        &["optimise", "--starts", "0"],
        2,
        "halfcar: --starts = 0: allowed range is 1 to 1000",
    ),
    case(
        "optimise-starts-many",
        "optimise: too many starts",
        &["optimise", "--starts", "1000000"],
        2,
        "halfcar: --starts = 1e6: allowed range is 1 to 1000",
    ),
    case(
        "optimise-iterations-zero",
        "optimise: no iterations",
        &["optimise", "--max-iterations", "0"],
        2,
        "halfcar: --max-iterations = 0: allowed range is 1 to 10000",
    ),
    case(
        "optimise-objective",
        "optimise: unknown objective",
        &["optimise", "--objective", "x"],
        2,
        "halfcar: invalid value 'x' for '--objective <SPEC>': x: allowed is bounce, pitch, accel (peaks), bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms (RMS on a random road), or a list like bounce=1,pitch=10 (see --help)",
    ),
    case(
        "optimise-weight",
        "optimise: negative weight",
        &["optimise", "--objective", "bounce=-1"],
        2,
        "halfcar: invalid value 'bounce=-1' for '--objective <SPEC>': bounce=-1: allowed is each of bounce, pitch, accel at most once, weights finite and > 0 (see --help)",
    ),
    case(
        "optimise-groups-length",
        "optimise: groups of the wrong length",
        &["optimise", "--groups", "1"],
        2,
        "halfcar: --groups = 1: allowed is one label per axle (4); 0 keeps an axle fixed",
    ),
    case(
        "optimise-speeds-zero",
        "optimise: a speed zero in the list",
        &["optimise", "--speeds", "0,10"],
        2,
        "halfcar: --speeds: 0: allowed is a speed in km/h, finite and > 0",
    ),
    case(
        "optimise-rms-on-a-step",
        "optimise: an RMS objective on an obstacle road",
        &["optimise", "--objective", "accel_wk_rms"],
        2,
        "halfcar: --objective = accel_wk_rms: allowed is a peak (bounce, pitch, accel) on an obstacle or profile road: the _rms objectives need a random road (--road iso8608:CLASS)",
    ),
    case(
        "optimise-peak-on-a-random-road",
        "optimise: a peak objective on a random road",
        &["optimise", "--road", "iso8608:C", "--objective", "bounce"],
        2,
        "halfcar: --objective = bounce: allowed is an RMS objective (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms) on a random road: peaks need an obstacle or profile road",
    ),
    case(
        "optimise-rms-limit-zero",
        "optimise: an RMS limit of zero",
        &["optimise", "--road", "iso8608:C", "--max-travel-rms", "0"],
        2,
        "halfcar: --max-travel-rms = 0: allowed range is finite and > 0 m",
    ),
    case(
        "optimise-load-ratio-infinite",
        "optimise: an infinite tyre load ratio",
        &[
            "optimise",
            "--road",
            "iso8608:C",
            "--max-tyre-load-ratio",
            "inf",
        ],
        2,
        "halfcar: --max-tyre-load-ratio = inf: allowed range is finite and > 0 (a fraction of each wheel's static load)",
    ),
    case(
        "optimise-peak-limit-with-rms",
        "optimise: a peak limit with an RMS objective",
        &["optimise", "--road", "iso8608:C", "--max-travel", "0.1"],
        2,
        "halfcar: --max-travel = 0.1: allowed is not with an RMS objective (its limits: --max-travel-rms, --max-tyre-load-rms, --max-tyre-load-ratio)",
    ),
    case(
        "optimise-front-on-a-step",
        "optimise: a front on an obstacle road",
        &["optimise", "--front", "accel_wk_rms,tyre_load_rms"],
        2,
        "halfcar: --front accel_wk_rms,tyre_load_rms: allowed only on a random road (--road iso8608:CLASS)",
    ),
    case(
        "optimise-front-unknown",
        "optimise: a front of an unknown objective",
        &[
            "optimise",
            "--road",
            "iso8608:C",
            "--front",
            "accel_wk_rms,roll",
        ],
        2,
        "halfcar: --front accel_wk_rms,roll: allowed is two different RMS objectives, e.g. accel_wk_rms,tyre_load_rms (bounce_rms, pitch_rms, accel_rms, accel_wk_rms, tyre_load_rms, travel_rms)",
    ),
    case(
        "optimise-front-one-point",
        "optimise: a front of one point",
        &[
            "optimise",
            "--road",
            "iso8608:C",
            "--front",
            "accel_wk_rms,tyre_load_rms",
            "--points",
            "1",
        ],
        2,
        "halfcar: --points 1: allowed is 2 to 200",
    ),
    case(
        "optimise-mean-of-peaks",
        "optimise: the mean over speeds of a peak",
        &["optimise", "--over", "mean"],
        2,
        "halfcar: --over = mean: allowed is worst for peak objectives (mean is for RMS objectives on a random road)",
    ),
    case(
        "optimise-speed-and-speeds",
        "optimise: both --speed and --speeds",
        &["optimise", "--speed", "40", "--speeds", "10,20"],
        2,
        "halfcar: the argument '--speed <KM/H>' cannot be used with '--speeds <KM/H,..>' (see --help)",
    ),
    case(
        "optimise-t-end-short",
        "optimise: run ending before the rear wheel meets the step",
        &["optimise", "--t-end", "1"],
        2,
        "halfcar: --t-end = 1: allowed range is finite and past the step at 1 s by more than dt",
    ),
    case(
        "optimise-dt-unstable",
        "optimise: RK4 step above the stability limit at a box corner",
        &["optimise", "--dt", "0.05"],
        2,
        "halfcar: --dt = 0.05: allowed range is <= 0.033876 s, the RK4 stability limit with the optimised dampers at c-min = 5000 N·s/m",
    ),
    case(
        "optimise-infeasible",
        "optimise: a travel limit no damping meets (exit 1, report still written)",
        &[
            "optimise",
            "--max-travel",
            "0.001",
            "--t-end",
            "2",
            "--max-iterations",
            "3",
            "--starts",
            "1",
        ],
        1,
        "halfcar: infeasible: --max-travel 0.001 m (the best point found reaches 0.06788 m) cannot be met; the report gives the best point found",
    ),
    case(
        "optimise-tyre-below-step",
        "optimise: a tyre-force limit below Kw·h (exit 1)",
        &[
            "optimise",
            "--max-tyre-force",
            "1",
            "--t-end",
            "2",
            "--starts",
            "1",
        ],
        1,
        "halfcar: infeasible: --max-tyre-force 1 N (the best point found reaches 125000 N) cannot be met; the report gives the best point found",
    ),
    case(
        "ride-length-long",
        "ride: random road too long",
        &["ride", "--length", "1e7"],
        2,
        "halfcar: --length 1e7 m: road length = 1e7: allowed range is at most 16777216 samples of dx = 0.02 m, i.e. length <= 335544.3 m",
    ),
    case(
        "ride-kept-too-many",
        "ride: record longer than memory holds",
        &["ride", "--length", "3e5", "--speed", "1"],
        2,
        "halfcar: ride keeps every sample in memory: 1079944865 samples x 6 channels = 6.480e9 values: allowed is at most 5e7 values (raise --dt, shorten --length or the road, or raise --speed)",
    ),
    case(
        "ride-seed",
        "ride: seed past u64",
        &["ride", "--seed", "18446744073709551616"],
        2,
        "halfcar: invalid value '18446744073709551616' for '--seed <N>': `18446744073709551616` is not a seed; allowed is an integer 0 to 18446744073709551615 (see --help)",
    ),
    case(
        "ride-format",
        "ride: unknown format",
        &["ride", "--format", "csv"],
        2,
        "halfcar: invalid value 'csv' for '--format <FORMAT>': allowed is one of md, json (see --help)",
    ),
    case(
        "ride-speed-zero",
        "ride: speed zero",
        &["ride", "--speed", "0"],
        2,
        "halfcar: invalid value '0' for '--speed <KM/H>': 0: allowed is a speed in km/h, finite and > 0 (see --help)",
    ),
    case(
        "ride-limit-roughness-zero",
        "ride-limit: a roughness zero",
        &["ride-limit", "--roughness", "0,1"],
        2,
        "halfcar: --roughness: 0: allowed is RMS heights in cm, each > 0",
    ),
    case(
        "ride-limit-roughness-text",
        "ride-limit: a roughness not a number",
        &["ride-limit", "--roughness", "1,x"],
        2,
        "halfcar: --roughness: `x` is not a number; allowed is a comma-separated list of numbers",
    ),
    case(
        "ride-limit-band",
        "ride-limit: nmax below nmin",
        &["ride-limit", "--nmin", "10", "--nmax", "1"],
        2,
        "halfcar: --nmax = 1: allowed range is finite and > nmin = 10 cycle/m",
    ),
    case(
        "ride-limit-waviness",
        "ride-limit: waviness out of range",
        &["ride-limit", "--w", "1e300"],
        2,
        "halfcar: --w = 1e300: allowed range is 0 < w <= 10 (ISO 8608: 2)",
    ),
    case(
        "ride-limit-speeds",
        "ride-limit: vmax below vmin",
        &["ride-limit", "--vmin", "30", "--vmax", "20"],
        2,
        "halfcar: --vmax 20: allowed is > --vmin (30 km/h)",
    ),
    case(
        "ride-limit-step",
        "ride-limit: speed step zero",
        &["ride-limit", "--step", "0"],
        2,
        "halfcar: invalid value '0' for '--step <KM/H>': 0: allowed is a finite number > 0 (see --help)",
    ),
    case(
        "shock-limit-height-zero",
        "shock-limit: an obstacle height zero",
        &["shock-limit", "--heights", "0,0.1"],
        2,
        "halfcar: --heights: 0: allowed is obstacle heights in m, each > 0 and at most 0.79 m (half the smallest axle spacing: a taller half-round is under two wheels at once)",
    ),
    case(
        "shock-limit-height-tall",
        "shock-limit: an obstacle taller than the vehicle straddles",
        &["shock-limit", "--heights", "0.9"],
        2,
        "halfcar: --heights: 0.9: allowed is obstacle heights in m, each > 0 and at most 0.79 m (half the smallest axle spacing: a taller half-round is under two wheels at once)",
    ),
    case(
        "shock-limit-heights-empty",
        "shock-limit: no heights",
        &["shock-limit", "--heights="],
        2,
        "halfcar: --heights: empty: allowed is a comma-separated list of obstacle heights in m, each > 0 and at most 0.79 m (half the smallest axle spacing: a taller half-round is under two wheels at once)",
    ),
    case(
        "shock-limit-height-text",
        "shock-limit: a height not a number",
        &["shock-limit", "--heights", "0.1,x"],
        2,
        "halfcar: --heights: `x` is not a number; allowed is a comma-separated list of numbers",
    ),
    case(
        "shock-limit-speeds",
        "shock-limit: vmax at vmin",
        &["shock-limit", "--vmin", "30", "--vmax", "30"],
        2,
        "halfcar: --vmax 30: allowed is > --vmin (30 km/h)",
    ),
    case(
        "shock-limit-cutoff-nyquist",
        "shock-limit: cut-off at the Nyquist frequency",
        &["shock-limit", "--dt", "0.01", "--cutoff-hz", "50"],
        2,
        "halfcar: --cutoff-hz 50: allowed is below the Nyquist frequency 1/(2·--dt) = 50 Hz",
    ),
    case(
        "shock-limit-limit-zero",
        "shock-limit: limit zero",
        &["shock-limit", "--limit-g", "0"],
        2,
        "halfcar: invalid value '0' for '--limit-g <G>': 0: allowed is a finite number > 0 (see --help)",
    ),
    case(
        "shock-limit-limit-negative",
        "shock-limit: limit negative",
        &["shock-limit", "--limit-g", "-2.5"],
        2,
        "halfcar: invalid value '-2.5' for '--limit-g <G>': -2.5: allowed is a finite number > 0 (see --help)",
    ),
    case(
        "fmu-no-output",
        "fmu: no output file",
        &["fmu", "--vehicle", "8x8"],
        2,
        "halfcar: fmu: --output NAME.fmu is needed: allowed is the FMU file to write (`-`: stdout)",
    ),
    case(
        "fmu-unknown-preset",
        "fmu: unknown vehicle",
        &["fmu", "--vehicle", "9x9", "-o", "a.fmu"],
        2,
        "halfcar: --vehicle `9x9`: allowed is 4x4, 6x6, 8x8 or a path to a .toml vehicle file",
    ),
    Case {
        files: &[("bad.toml", b"axles = [1\n")],
        ..case(
            "fmu-bad-toml",
            "fmu: vehicle file that is not TOML",
            &["fmu", "--vehicle", "bad.toml", "-o", "a.fmu"],
            2,
            "halfcar: --vehicle bad.toml:1: unclosed array, expected `]`",
        )
    },
    case(
        "fmu-output-is-input",
        "fmu: output onto the vehicle file",
        &["fmu", "--vehicle", "good.toml", "-o", "good.toml"],
        2,
        "halfcar: --output good.toml is the same file as --vehicle good.toml: allowed is an output that is not an input",
    ),
    Case {
        files: &[(
            "round.toml",
            b"axles = [2.38, -2.38]\nmb = 4000\niy = 9000\nkb = 2e5\ncb = 28e3\nkw = 1.25e6\nmw = 190\ntyre_radius = 0.55\n",
        )],
        ..case(
            "fmu-tyre-radius",
            "fmu: vehicle with a tyre envelope",
            &["fmu", "--vehicle", "round.toml", "-o", "a.fmu"],
            2,
            "halfcar: fmu: --vehicle round.toml: tyre_radius: an FMU cannot envelop its road, which is the input zr1.. known only up to now; allowed is no tyre_radius (an importer can feed the enveloped profile as zr1..)",
        )
    },
    case(
        "fmu-dt-unstable",
        "fmu: substep above the RK4 stability limit",
        &["fmu", "--dt", "0.05", "-o", "a.fmu"],
        2,
        "halfcar: --dt = 0.05 s is above the RK4 stability limit of this model, 0.032352 s (from its fastest eigenvalue): allowed is dt <= 0.032352 s",
    ),
];

#[test]
fn every_bad_input_is_refused_with_its_message() {
    check_cases(CASES);
}

#[test]
fn docs_table_lists_every_case() {
    check_doc_section("errors_commands", &render("errors_commands", CASES));
}
