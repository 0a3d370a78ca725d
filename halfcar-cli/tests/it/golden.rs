//! The review set: every command run as a user runs it, its whole output compared with a file
//! kept in `halfcar-cli/tests/golden/`. An output that changes without meaning to (a renamed
//! key, a reordered column, a digit more) fails here, however plausible the new text looks.
//!
//! Each case runs the binary in a folder laid out like the repository root (a copy of
//! `vehicles/`, and the case's own input files), and its golden file holds the exit status,
//! stdout, stderr and every file the run wrote: text in full; an SVG as its size, hash and
//! the words it draws (its labels, legends and captions); anything else (PNG, HTML) as its size
//! and hash; an FMU as its `modelDescription.xml` and vehicle file (its library is this build's
//! machine code, which any change to the code moves).
//!
//! When changing an output is the point, regenerate the goldens and read every line of the
//! diff before committing it:
//!
//! ```sh
//! HALFCAR_BLESS=1 cargo test -p halfcar-cli --test it golden -- --include-ignored
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use crate::support::{halfcar_bin, run_command, runtime_library, workspace_root};

/// One run of the review set.
struct Case {
    /// Its golden file's stem.
    name: &'static str,
    /// The arguments after `halfcar`, split at spaces.
    args: &'static str,
}

const fn case(name: &'static str, args: &'static str) -> Case {
    Case { name, args }
}

/// A measured profile for `--road csv:road.csv`.
const ROAD_CSV: &str = "x_m,z_m\n0,0\n5,0\n5.5,0.05\n6,0\n20,0\n";

const SIMULATE: &[Case] = &[
    case(
        "simulate-4x4-summary",
        "simulate --vehicle 4x4 --speed 10 --format summary",
    ),
    case(
        "simulate-4x4-csv",
        "simulate --vehicle 4x4 --speed 10 --t-end 0.2 --dt 0.01",
    ),
    case(
        "simulate-6x6-csv",
        "simulate --vehicle 6x6 --speed 40 --t-end 0.05 --dt 0.005",
    ),
    case(
        "simulate-8x8-summary",
        "simulate --vehicle 8x8 --speed 40 --format summary",
    ),
    case(
        "simulate-8x8-json",
        "simulate --vehicle 8x8 --speed 40 --t-end 0.1 --dt 0.01 --format json",
    ),
    case(
        "simulate-6x6-dopri5",
        "simulate --vehicle 6x6 --speed 30 --method dopri5 --format summary",
    ),
    case(
        "simulate-6x6-exact",
        "simulate --vehicle 6x6 --speed 30 --method exact --format summary",
    ),
    case(
        "simulate-4x4-exact-csv",
        "simulate --vehicle 4x4 --speed 20 --method exact --t-end 0.05 --dt 0.01",
    ),
    case(
        "simulate-4x4-dopri5-json",
        "simulate --vehicle 4x4 --method dopri5 --rtol 1e-8 --atol 1e-10 --t-end 0.2 --dt 0.02 --format json",
    ),
    case(
        "simulate-8x8-runtime",
        "simulate --vehicle 8x8 --model runtime --speed 40 --format summary",
    ),
    case(
        "simulate-axles-bump",
        "simulate --axles=2.4,-2.4 --road bump:h=0.08,length=1.5 --format summary",
    ),
    case(
        "simulate-4x4-pothole",
        "simulate --vehicle 4x4 --road pothole:depth=0.08,length=0.6,t=1 --speed 30 --format summary",
    ),
    case(
        "simulate-ramp",
        "simulate --vehicle 6x6 --road ramp:h=0.1,length=5,x=20 --speed 50 --format summary",
    ),
    case(
        "simulate-cosine-dopri5",
        "simulate --vehicle 4x4 --road cosine:h=0.08,length=1 --method dopri5 --format summary",
    ),
    case(
        "simulate-csv-road",
        "simulate --vehicle 4x4 --road csv:road.csv --speed 20 --format summary",
    ),
    case(
        "simulate-8x8-iso-c",
        "simulate --vehicle 8x8 --road iso8608:C --speed 60 --t-end 2 --format summary",
    ),
    case(
        "simulate-8x8-halfround",
        "simulate --vehicle 8x8 --road halfround:h=0.2 --speed 20 --format summary",
    ),
    case(
        "simulate-8x8-halfround-json",
        "simulate --vehicle 8x8 --road halfround:h=0.3 --speed 30 --format json --t-end 0.05 --dt 0.01",
    ),
    case(
        "simulate-8x8-halfround-linear",
        "simulate --vehicle 8x8 --road halfround:h=0.3 --speed 30 --contact linear --format summary",
    ),
    case(
        "simulate-stops-step",
        "simulate --vehicle vehicles/8x8-stops.toml --road step:h=0.3 --speed 30 --format summary",
    ),
    case(
        "simulate-stops-json",
        "simulate --vehicle vehicles/8x8-stops.toml --road halfround:h=0.3 --speed 30 --t-end 0.5 --dt 0.01 --format json",
    ),
    case(
        "simulate-4x4-zero-initial",
        "simulate --vehicle 4x4 --speed 10 --initial zero --road step:h=0.05 --format summary",
    ),
    case(
        "simulate-4x4-plot",
        "simulate --vehicle 4x4 --speed 10 --t-end 0.5 --dt 0.02 --plot run.svg",
    ),
    case(
        "simulate-4x4-output",
        "simulate --vehicle 4x4 --speed 10 --t-end 0.1 --dt 0.01 -o run.csv",
    ),
    case(
        "simulate-4x4-json-output",
        "simulate --vehicle 4x4 --speed 10 --t-end 0.05 --dt 0.01 --format json -o run.json",
    ),
];

const MODES: &[Case] = &[
    case("modes-4x4", "modes --vehicle 4x4"),
    case("modes-6x6-json", "modes --vehicle 6x6 --format json"),
    case("modes-8x8", "modes --vehicle 8x8"),
    case(
        "modes-8x8-runtime-json",
        "modes --vehicle 8x8 --model runtime --format json",
    ),
    case("modes-stops", "modes --vehicle vehicles/8x8-stops.toml"),
    case("modes-axles-out", "modes --axles=3,1,-1,-3 --out modes-out"),
];

const FRF: &[Case] = &[
    case(
        "frf-4x4-csv",
        "frf --vehicle 4x4 --f-min 0.5 --f-max 5 --points 20",
    ),
    case(
        "frf-6x6-json",
        "frf --vehicle 6x6 --speed 60 --points 10 --format json",
    ),
    case("frf-8x8-json", "frf --vehicle 8x8 --points 8 --format json"),
    case(
        "frf-axles-json",
        "frf --axles=2.4,0,-2.4 --points 5 --format json",
    ),
    case(
        "frf-8x8-plot",
        "frf --vehicle 8x8 --speed 40 --points 50 --plot bode.svg -o bode.csv",
    ),
    case(
        "frf-4x4-json-output",
        "frf --vehicle 4x4 --points 6 --format json -o frf.json",
    ),
];

const RIDE: &[Case] = &[
    case(
        "ride-8x8-iso-c",
        "ride --vehicle 8x8 --road iso8608:C --speed 60",
    ),
    case(
        "ride-4x4-iso-d-json",
        "ride --vehicle 4x4 --road iso8608:D --speed 40 --seat 1.2 --format json",
    ),
    case(
        "ride-pothole-json",
        "ride --road pothole:depth=0.08,length=0.6,t=1 --speed 30 --format json",
    ),
    case(
        "ride-4x4-bump",
        "ride --vehicle 4x4 --road bump:h=0.05,length=1 --speed 20",
    ),
    case(
        "ride-6x6-exact",
        "ride --vehicle 6x6 --road iso8608:B --speed 50 --method exact --length 200",
    ),
    case(
        "ride-6x6-out",
        "ride --vehicle 6x6 --road iso8608:B --speed 50 --length 200 --dt 0.002 --out ride-out",
    ),
];

const RIDE_LIMIT: &[Case] = &[
    case(
        "ride-limit-8x8",
        "ride-limit --vehicle 8x8 --roughness 1,2,3,5",
    ),
    case(
        "ride-limit-4x4-json",
        "ride-limit --vehicle 4x4 --roughness 2,3 --seat 1.5 --format json",
    ),
    case(
        "ride-limit-8x8-band-out",
        "ride-limit --vehicle 8x8 --measure band --roughness 5,8,12 --out rl-out",
    ),
    case(
        "ride-limit-6x6-sweep",
        "ride-limit --vehicle 6x6 --roughness 3 --limit 10 --vmin 10 --vmax 80 --step 10 --format json",
    ),
];

/// The short horizon of the library's tests: the optimiser's answers, quickly.
const OPTIMISE: &[Case] = &[
    case(
        "optimise-4x4-bounce",
        "optimise --vehicle 4x4 --speed 40 --objective bounce --c-min 5000 --c-max 80000 --t-end 4 --dt 2e-3 --starts 1",
    ),
    case(
        "optimise-4x4-speeds-json",
        "optimise --vehicle 4x4 --speeds 10,40 --t-end 4 --dt 2e-3 --starts 1 --format json",
    ),
    case(
        "optimise-4x4-weighted",
        "optimise --vehicle 4x4 --objective bounce=1,pitch=10 --max-travel 0.08 --t-end 4 --dt 2e-3 --starts 2 --format json",
    ),
    case(
        "optimise-4x4-accel-bump",
        "optimise --vehicle 4x4 --road bump:h=0.05,length=1,t=1 --objective accel --max-tyre-force 200000 --max-accel 50 --t-end 3 --dt 2e-3 --starts 1",
    ),
    case(
        "optimise-4x4-infeasible",
        "optimise --vehicle 4x4 --max-travel 0.001 --t-end 4 --dt 2e-3 --starts 1 --format json",
    ),
    case(
        "optimise-4x4-out",
        "optimise --vehicle 4x4 --symmetric --t-end 4 --dt 2e-3 --starts 1 --out opt-out",
    ),
    case(
        "optimise-4x4-rms-travel",
        "optimise --vehicle 4x4 --road iso8608:C --speed 60 --max-travel-rms 0.015 --starts 1",
    ),
    case(
        "optimise-4x4-rms-json",
        "optimise --vehicle 4x4 --road iso8608:C --speed 60 --objective accel_wk_rms=1,tyre_load_rms=1e-4 --max-tyre-load-ratio 0.5 --starts 1 --format json",
    ),
    case(
        "optimise-4x4-front",
        "optimise --vehicle 4x4 --road iso8608:C --speed 60 --front accel_wk_rms,tyre_load_rms --points 5",
    ),
];

const SHOCK: &[Case] = &[
    case(
        "shock-limit-4x4",
        "shock-limit --vehicle 4x4 --heights 0.1,0.2 --vmax 40",
    ),
    case(
        "shock-limit-8x8-json",
        "shock-limit --vehicle 8x8 --heights 0.1,0.25 --vmax 60 --format json",
    ),
    case(
        "shock-limit-axles-dopri5-out",
        "shock-limit --axles=2.4,-2.4 --heights 0.15 --vmax 30 --method dopri5 --rtol 1e-8 --out shock-out",
    ),
    case(
        "shock-limit-stops-linear",
        "shock-limit --vehicle vehicles/8x8-stops.toml --heights 0.2 --vmax 30 --contact linear --seat 1.2",
    ),
    case(
        "speed-table-4x4",
        "speed-table --vehicle 4x4 --heights 0.1,0.2 --roughness 2,5 --vmax 40",
    ),
    case(
        "speed-table-4x4-csv",
        "speed-table --vehicle 4x4 --heights 0.1 --roughness 2 --vmax 40 --format csv",
    ),
    case(
        "speed-table-4x4-json",
        "speed-table --vehicle 4x4 --heights 0.1 --roughness 3 --vmax 30 --format json",
    ),
];

const PAPER_FMU_HELP: &[Case] = &[
    case(
        "paper-coarse",
        "paper --out paper-out --no-png --dt 0.005 --sweep-max 20 --sweep-step 10",
    ),
    case("fmu-4x4", "fmu --vehicle 4x4 -o car.fmu"),
    case("fmu-8x8", "fmu --vehicle 8x8 -o apc.fmu --dt 5e-4"),
    case(
        "fmu-axles-zip",
        "fmu --axles=2.4,0.8,-0.8,-2.4 -o custom.zip",
    ),
    case("version", "--version"),
    case("help", "--help"),
    case("help-optimise", "optimise --help"),
];

/// Refusals: the message, the exit status, nothing on stdout.
const ERRORS: &[Case] = &[
    case("error-no-command", ""),
    case("error-unknown-flag", "simulate --bogus"),
    case("error-speed-zero", "simulate --speed 0"),
    case("error-dt-unstable", "simulate --vehicle 4x4 --dt 0.1"),
    case("error-road-kind", "simulate --road bogus"),
    case("error-road-key-twice", "simulate --road step:h=0.1,h=0.2"),
    case("error-vehicle-missing", "simulate --vehicle nope.toml"),
    case(
        "error-exact-stops",
        "simulate --vehicle vehicles/8x8-stops.toml --method exact",
    ),
    case("error-modes-one-axle", "modes --axles=1,1"),
    case("error-frf-band", "frf --f-min 5 --f-max 1"),
    case("error-ride-class", "ride --road iso8608:Z"),
    case("error-ride-limit-roughness", "ride-limit --roughness 0"),
    case("error-optimise-objective", "optimise --objective roll"),
    case("error-optimise-speeds", "optimise --speeds 10,0"),
    case(
        "error-optimise-peak-on-random",
        "optimise --road iso8608:C --objective bounce",
    ),
    case("error-shock-heights", "shock-limit --heights 0"),
    case("error-speed-table-sweep", "speed-table --vmin 50 --vmax 10"),
    case("error-paper-dt", "paper --dt 0.05"),
    case(
        "error-fmu-envelope",
        "fmu --vehicle vehicles/8x8-stops.toml -o stops.fmu",
    ),
];

/// The slow tier: the paper at its own settings (its whole report), a full-length optimisation.
const SLOW: &[Case] = &[
    case("paper-default", "paper --out paper-full --no-png"),
    case(
        "optimise-8x8-groups",
        "optimise --vehicle 8x8 --speeds 10,40,60 --groups 1,1,2,2 --starts 2",
    ),
];

const ALL: &[&[Case]] = &[
    SIMULATE,
    MODES,
    FRF,
    RIDE,
    RIDE_LIMIT,
    OPTIMISE,
    SHOCK,
    PAPER_FMU_HELP,
    ERRORS,
    SLOW,
];

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn blessing() -> bool {
    std::env::var_os("HALFCAR_BLESS").is_some_and(|v| v == "1")
}

/// Runs `case` in a fresh folder and renders all it gave as its golden file's text.
fn render(case: &Case) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    let vehicles = dir.path().join("vehicles");
    std::fs::create_dir(&vehicles).expect("vehicles/");
    for entry in std::fs::read_dir(workspace_root().join("vehicles")).expect("vehicles/") {
        let entry = entry.expect("entry");
        std::fs::copy(entry.path(), vehicles.join(entry.file_name())).expect("copy a vehicle");
    }
    std::fs::write(dir.path().join("road.csv"), ROAD_CSV).expect("road.csv");
    let inputs = listing(dir.path());
    let args: Vec<&str> = case.args.split_whitespace().collect();
    let mut cmd = Command::new(halfcar_bin());
    cmd.args(&args)
        .env("HALFCAR_FMI_LIB", runtime_library())
        .env_remove("RUST_LOG");
    let o = run_command(cmd, dir.path(), Duration::from_secs(300));
    assert!(!o.timed_out, "{}: hung", case.name);
    let mut text = format!("$ halfcar {}\nexit {:?}\n", case.args, o.code);
    section(&mut text, "stdout", &String::from_utf8_lossy(&o.stdout));
    section(&mut text, "stderr", &o.stderr);
    for file in listing(dir.path()) {
        if inputs.contains(&file) {
            continue;
        }
        let bytes = std::fs::read(dir.path().join(&file)).expect("a written file");
        section(&mut text, &format!("file {file}"), &describe(&file, &bytes));
    }
    text
}

/// The files under `root`, relative, sorted (the `.halfcar-output` markers of folders too).
fn listing(root: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).expect("a readable folder") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                let rel = path.strip_prefix(root).expect("under the root");
                out.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    let mut out = Vec::new();
    walk(root, root, &mut out);
    out.sort();
    out
}

fn section(text: &mut String, title: &str, body: &str) {
    let _ = writeln!(text, "--- {title}");
    text.push_str(body);
    if !body.is_empty() && !body.ends_with('\n') {
        text.push_str("\n\\ no newline at the end\n");
    }
}

/// FNV-1a, 64 bits: a fingerprint of a file kept out of the golden text.
fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn fingerprint(bytes: &[u8]) -> String {
    format!("{} bytes, fnv1a64 {:016x}\n", bytes.len(), fnv(bytes))
}

/// Text files longer than this many bytes are kept as a fingerprint, their head and last line.
const LONG: usize = 64 * 1024;
const HEAD_LINES: usize = 30;

/// A written file as its golden text (see the module's documentation).
fn describe(name: &str, bytes: &[u8]) -> String {
    if bytes.starts_with(b"PK\x03\x04") {
        return fmu_entries(bytes);
    }
    let ext = name.rsplit('.').next().unwrap_or("");
    match ext {
        "csv" | "json" | "md" | "toml" | "txt" => match std::str::from_utf8(bytes) {
            Ok(text) if text.len() <= LONG => text.to_string(),
            Ok(text) => {
                // A long record: its head (the header, the first rows) and its last row.
                let lines: Vec<&str> = text.lines().collect();
                let mut out = fingerprint(bytes);
                let _ = writeln!(
                    out,
                    "{} lines; the first {HEAD_LINES} and the last:",
                    lines.len()
                );
                for line in lines.iter().take(HEAD_LINES) {
                    let _ = writeln!(out, "{line}");
                }
                let _ = writeln!(out, "...\n{}", lines.last().copied().unwrap_or(""));
                out
            }
            Err(_) => format!("not UTF-8: {}", fingerprint(bytes)),
        },
        "svg" => {
            let mut out = fingerprint(bytes);
            let text = String::from_utf8_lossy(bytes);
            match roxmltree::Document::parse(&text) {
                Ok(doc) => {
                    for node in doc.descendants().filter(|n| n.has_tag_name("text")) {
                        let words: String = node
                            .descendants()
                            .filter_map(|n| n.text())
                            .collect::<String>();
                        let words = words.trim();
                        if !words.is_empty() {
                            let _ = writeln!(out, "text: {words}");
                        }
                    }
                }
                Err(e) => {
                    let _ = writeln!(out, "not well-formed: {e}");
                }
            }
            out
        }
        _ => fingerprint(bytes),
    }
}

/// An FMU's model description and vehicle file, from its zip (local headers, deflated).
fn fmu_entries(zip: &[u8]) -> String {
    use std::io::Read;
    let u16_at = |k: usize| u16::from_le_bytes([zip[k], zip[k + 1]]) as usize;
    let u32_at =
        |k: usize| u32::from_le_bytes([zip[k], zip[k + 1], zip[k + 2], zip[k + 3]]) as usize;
    let mut out = String::new();
    let mut k = 0;
    while k + 30 <= zip.len() && zip[k..k + 4] == *b"PK\x03\x04" {
        let method = u16_at(k + 8);
        let packed = u32_at(k + 18);
        let name_len = u16_at(k + 26);
        let extra = u16_at(k + 28);
        let name = String::from_utf8_lossy(&zip[k + 30..k + 30 + name_len]).into_owned();
        let start = k + 30 + name_len + extra;
        let data = &zip[start..start + packed];
        if name.ends_with(".so") {
            let _ = writeln!(out, "=== {name}: this build's library");
        } else {
            let mut text = String::new();
            match method {
                0 => text = String::from_utf8_lossy(data).into_owned(),
                8 => {
                    flate2::read::DeflateDecoder::new(data)
                        .read_to_string(&mut text)
                        .expect("a deflated UTF-8 entry");
                }
                m => text = format!("compression method {m}\n"),
            }
            let _ = writeln!(out, "=== {name}");
            out.push_str(&text);
            if !text.ends_with('\n') {
                out.push('\n');
            }
        }
        k = start + packed;
    }
    out
}

/// Runs `cases` (two at a time) and compares each with its golden file, or writes it when
/// blessing; fails listing every case that differs.
fn check(cases: &[Case]) {
    let dir = golden_dir();
    let results: Vec<(&Case, String)> = std::thread::scope(|s| {
        let half = cases.len().div_ceil(2).max(1);
        let handles: Vec<_> = cases
            .chunks(half)
            .map(|chunk| s.spawn(move || chunk.iter().map(|c| (c, render(c))).collect::<Vec<_>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a case ran"))
            .collect()
    });
    let mut failures = Vec::new();
    for (case, actual) in results {
        let path = dir.join(format!("{}.txt", case.name));
        if blessing() {
            std::fs::create_dir_all(&dir).expect("tests/golden/");
            std::fs::write(&path, &actual).expect("write a golden file");
            continue;
        }
        let expected = std::fs::read_to_string(&path).unwrap_or_default();
        if expected != actual {
            failures.push(format!(
                "{}:\n{}",
                case.name,
                first_difference(&expected, &actual)
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} outputs differ from tests/golden/ (if the change is the point: \
         HALFCAR_BLESS=1 cargo test -p halfcar-cli --test it golden -- --include-ignored, \
         then read the diff):\n\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The first line that differs, with a little of what comes after it.
fn first_difference(expected: &str, actual: &str) -> String {
    if expected.is_empty() {
        return "  no golden file (bless to write it)".into();
    }
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let k = e.iter().zip(&a).take_while(|(x, y)| x == y).count();
    let show = |lines: &[&str]| {
        lines
            .iter()
            .skip(k)
            .take(4)
            .map(|l| format!("    {l}\n"))
            .collect::<String>()
    };
    format!(
        "  line {}:\n  golden:\n{}  now:\n{}",
        k + 1,
        show(&e),
        show(&a)
    )
}

#[test]
fn golden_simulate() {
    check(SIMULATE);
}

#[test]
fn golden_modes_and_frf() {
    check(MODES);
    check(FRF);
}

#[test]
fn golden_ride_and_ride_limit() {
    check(RIDE);
    check(RIDE_LIMIT);
}

#[test]
fn golden_optimise() {
    check(OPTIMISE);
}

#[test]
fn golden_shock_limit_and_speed_table() {
    check(SHOCK);
}

#[test]
fn golden_paper_fmu_and_help() {
    check(PAPER_FMU_HELP);
}

#[test]
fn golden_refusals() {
    check(ERRORS);
}

#[test]
#[ignore = "slow: the paper's whole report and an 8x8 optimisation over 10 s"]
fn golden_slow() {
    check(SLOW);
}

/// Every golden file is a case's, and every case's name is its own.
#[test]
fn golden_files_are_the_cases() {
    let mut names: Vec<&str> = ALL.iter().flat_map(|c| c.iter().map(|c| c.name)).collect();
    let count = names.len();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), count, "two cases share a name");
    let mut files: Vec<String> = std::fs::read_dir(golden_dir())
        .expect("tests/golden/")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let mut expected: Vec<String> = names.iter().map(|n| format!("{n}.txt")).collect();
    expected.sort();
    if blessing() {
        for stale in files.iter().filter(|f| !expected.contains(f)) {
            std::fs::remove_file(golden_dir().join(stale)).expect("remove a stale golden file");
        }
        return;
    }
    assert_eq!(
        files, expected,
        "tests/golden/ holds exactly one file per case"
    );
}
