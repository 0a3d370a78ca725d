//! The command line never panics: the CLI is driven with a few thousand generated and mutated
//! argument lists, vehicle files and road profile files, and every run must end by itself with
//! exit 0, 2 (bad input) or 1 (a documented failure of the run), a one-line message on a
//! refusal, never a panic, a backtrace or a hang (see `support::assert_clean`).
//!
//! The cases run inside this test process, through the CLI's library entry point
//! (`halfcar_cli::run_captured`: the exit code and both streams as the binary would write them),
//! one at a time in a folder of their own (the current folder is the process's, so a case's
//! relative paths land there and nowhere else). A few cases of each family also run through the
//! binary (`process_level_smoke_set`): the real exit status, stderr and signals, and 4 GB of
//! address space, so that an input that would exhaust memory fails there instead of on the
//! machine. In-process runs are held to 8 GB of address space (an allocation beyond aborts this
//! binary, loudly) and a hang aborts it after 120 s naming the case.
//!
//! Each case is generated from a proptest-drawn seed (fixed by default so CI runs the same cases;
//! `PROPTEST_RNG_SEED=n` explores others, `PROPTEST_CASES=n` sets the count of each test). A
//! failure prints the arguments and files to reproduce it.

// Shared with the `it` binary (it allows the dead code of the parts each binary leaves).
#[path = "../it/support.rs"]
mod support;

use std::path::Path;
use std::process::Command;
use std::sync::{Mutex, Once};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use support::{Outcome, assert_clean, halfcar_bin, run_command, workspace_root};

/// Cases per family in the default tier: a few hundred in all, enough to catch a contract break
/// on every command; the slow tier (`--include-ignored`) runs the long budget on other seeds.
const FAST: u32 = 80;

fn config(cases: u32) -> Config {
    config_seeded(cases, 8)
}

fn config_slow(cases: u32) -> Config {
    config_seeded(cases, 9)
}

fn config_seeded(cases: u32, seed: u64) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    let base = Config::default();
    let rng_seed = if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
        base.rng_seed
    } else {
        RngSeed::Fixed(seed)
    };
    Config {
        cases,
        max_shrink_iters: 0, // a case is a seed: shrinking it means nothing
        rng_seed,
        failure_persistence: None,
        ..base
    }
}

/// Small deterministic generator (SplitMix64) driven by the proptest seed.
struct Gen(u64);

impl Gen {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// How a case is run: inside this process, or through the binary.
type Runner = fn(&Path, &[String]) -> Outcome;

/// Runs `halfcar args` through the binary in `dir` within 4 GB of address space and a deadline.
/// The limit is set in the child between fork and exec (no shell in between).
fn run_process(dir: &Path, args: &[String]) -> Outcome {
    use std::os::unix::process::CommandExt;
    let mut cmd = Command::new(halfcar_bin());
    cmd.args(args);
    // SAFETY: setrlimit is async-signal-safe and touches nothing the parent shares.
    unsafe {
        cmd.pre_exec(|| {
            let limit = libc::rlimit {
                rlim_cur: 4 << 30,
                rlim_max: 4 << 30,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    run_command(cmd, dir, Duration::from_secs(60))
}

/// The case running in this process now, and since when: for the watchdog.
static RUNNING: Mutex<Option<(Instant, Vec<String>)>> = Mutex::new(None);

/// One in-process case at a time: they share the process's current folder.
static HERE: Mutex<()> = Mutex::new(());

/// Once per process: the address-space limit and the watchdog that ends a hung case.
fn guard_the_process() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // SAFETY: plain system calls on this process's own limits.
        unsafe {
            let mut limit = libc::rlimit {
                rlim_cur: 0,
                rlim_max: 0,
            };
            if libc::getrlimit(libc::RLIMIT_AS, &mut limit) == 0 {
                limit.rlim_cur = limit.rlim_max.min(8 << 30);
                libc::setrlimit(libc::RLIMIT_AS, &limit);
            }
        }
        std::thread::spawn(|| {
            loop {
                std::thread::sleep(Duration::from_secs(1));
                let running = RUNNING.lock().unwrap_or_else(|e| e.into_inner());
                if let Some((start, args)) = running.as_ref()
                    && start.elapsed() > Duration::from_secs(120)
                {
                    // A thread cannot be killed: the process ends, saying which case hung.
                    let _ = std::io::Write::write_all(
                        &mut std::io::stderr(),
                        format!("hung for 120 s: halfcar {args:?}\n").as_bytes(),
                    );
                    std::process::abort();
                }
            }
        });
    });
}

/// Runs `halfcar args` inside this process in `dir` (`halfcar_cli::run_captured`), as
/// [`run_process`] would through the binary; a panic is caught and reported as the binary's
/// exit 101 with the panic on stderr.
fn run_here(dir: &Path, args: &[String]) -> Outcome {
    guard_the_process();
    let _one = HERE.lock().unwrap_or_else(|e| e.into_inner());
    let back = std::env::current_dir().unwrap();
    std::env::set_current_dir(dir).unwrap();
    *RUNNING.lock().unwrap_or_else(|e| e.into_inner()) = Some((Instant::now(), args.to_vec()));
    let start = Instant::now();
    let argv: Vec<&str> = std::iter::once("halfcar")
        .chain(args.iter().map(String::as_str))
        .collect();
    let run = std::panic::catch_unwind(|| halfcar_cli::run_captured(argv));
    let elapsed = start.elapsed();
    *RUNNING.lock().unwrap_or_else(|e| e.into_inner()) = None;
    std::env::set_current_dir(back).unwrap();
    match run {
        Ok(c) => Outcome {
            code: Some(c.code),
            timed_out: false,
            stdout: c.stdout,
            stderr: String::from_utf8_lossy(&c.stderr).into_owned(),
            elapsed,
        },
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Outcome {
                code: Some(101),
                timed_out: false,
                stdout: Vec::new(),
                stderr: format!("panicked: {what}"),
                elapsed,
            }
        }
    }
}

/// A working folder with the files the argument lists name.
fn workdir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::copy(
        workspace_root().join("vehicles/8x8.toml"),
        d.join("good.toml"),
    )
    .unwrap();
    std::fs::write(d.join("fuzz.toml"), "axles = [1.0, -1.0]\n").unwrap();
    std::fs::write(d.join("road.csv"), "x_m,z_m\n0,0\n2,0.02\n4,-0.01\n6,0\n").unwrap();
    std::fs::write(d.join("bad.csv"), "x_m,z_m\n0,0\n1,NaN\n").unwrap();
    dir
}

// ---------------------------------------------------------------------------------------------
// The argument grammar.

/// Numbers of every awkward kind, for any numeric flag.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "-10",
    "0.5",
    "2",
    "1e-300",
    "-1e-3",
    "1e300",
    "-1e300",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e400",
    "abc",
    "",
    " 5",
    "0x10",
    "1,2",
    "5e-324",
    "1.7976931348623157e308",
    "3.",
    ".5",
    "+4",
    "1_000",
    "١",
];

/// Tokens that are not values at all.
const JUNK: &[&str] = &[
    "--bogus",
    "-x",
    "--",
    "-",
    "extra",
    "--help",
    "-h",
    "--version",
    "--speed",
    "--=",
    "=",
    "--vehicle=",
    "\u{feff}",
    "é",
    "--axles",
    "-o",
    "simulate",
];

#[derive(Clone, Copy)]
struct Flag {
    name: &'static str,
    /// Values to draw from (and sometimes from [`NUMBERS`] or [`JUNK`]), bad ones marked with a
    /// leading `!`; empty: a switch.
    values: &'static [&'static str],
    numeric: bool,
}

const fn flag(name: &'static str, values: &'static [&'static str], numeric: bool) -> Flag {
    Flag {
        name,
        values,
        numeric,
    }
}

const VEHICLES: &[&str] = &[
    "4x4",
    "6x6",
    "8x8",
    "good.toml",
    "!10x10",
    "!",
    "!fuzz.toml",
    "!missing.toml",
    "!.",
    "!8X8",
];
const AXLES: &[&str] = &[
    "2.38,-2.38",
    "0.5,-0.5",
    "3,2,1,0,-1,-2,-3",
    "3,2,1,-1,-2,-3",
    "2.38, 0.79 ,-0.79,-2.38",
    "!1",
    "!1,1",
    "!-1,1",
    "!1,,2",
    "!a,b",
    "!nan,1",
    "!1e300,-1e300",
    "!1e-300,-1e-300",
    "!",
    "!1e200,-1e200",
];
const MODELS: &[&str] = &["generated", "runtime", "!hybrid", "!"];
const ROADS: &[&str] = &[
    "step",
    "step:h=0.05,t=0.2",
    "ramp:h=0.1,length=2,x=3",
    "bump:h=0.08,length=1.5,t=0.1",
    "cosine:h=0.1,length=2,x=2",
    "pothole:depth=0.1,length=0.8,edge=0.05,t=0.1",
    "halfround:h=0.254,t=0.1",
    "halfround:h=0.0508,x=1",
    "iso8608:C,length=300",
    "iso8608:rms=0.01,length=300,seed=4",
    "csv:road.csv",
    "!iso8608:Q",
    "!iso8608:C,dx=1e-300",
    "!iso8608:C,length=1e300",
    "!iso8608:gd=1e300,length=300",
    "!csv:bad.csv",
    "!csv:missing.csv",
    "!csv:",
    "!step:h=nan",
    "!step:t=1e308",
    "!step:h=1e300",
    "!step:h=1e305",
    "!puddle",
    "!",
    "!:",
    "!step:h",
    "!step:h=1,h=2",
    "!ramp:length=0",
    "!bump:length=1e-300",
    "!ramp:length=1e-300,x=1",
    "!pothole:depth=-1",
    "!pothole:edge=1e300",
    "!halfround:h=0",
    "!halfround:h=-0.1",
    "!halfround:h=nan",
    "!halfround:length=1",
    "!step:,,,",
    "!bump:h=0.1,length=5e-324",
];
const METHODS: &[&str] = &["rk4", "dopri5", "exact", "!euler", "!RK4", "!"];
const OUTPUTS: &[&str] = &["out.csv", "out.json", "nested/out.csv", "out", "!."];
const PLOTS: &[&str] = &["p.svg", "p.png", "deep/p.svg", "!p.pdf", "!.", "!p"];
const DIRS: &[&str] = &["rep", "nested/rep", "!.", "!good.toml"];

struct Cmd {
    name: &'static str,
    /// Relative weight.
    weight: usize,
    flags: &'static [Flag],
    /// Flags that keep a run short, used unless the case sets them itself.
    cheap: &'static [(&'static str, &'static str)],
}

const VEHICLE_FLAGS: [Flag; 3] = [
    flag("--vehicle", VEHICLES, false),
    flag("--axles", AXLES, false),
    flag("--model", MODELS, false),
];

const COMMANDS: &[Cmd] = &[
    Cmd {
        name: "simulate",
        weight: 40,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag("--speed", &["10", "40", "60", "120"], true),
            flag("--road", ROADS, false),
            flag("--t-end", &["0.05", "0.3", "1.5"], true),
            flag("--dt", &["1e-3", "2e-3", "0.01"], true),
            flag("--method", METHODS, false),
            flag("--rtol", &["1e-9", "1e-3", "!1e-300"], true),
            flag("--atol", &["1e-12", "1e-6", "!1e-300"], true),
            flag("--format", &["csv", "json", "summary", "!xml", "!"], false),
            flag("--output", OUTPUTS, false),
            flag("--plot", PLOTS, false),
        ],
        cheap: &[("--t-end", "0.5")],
    },
    Cmd {
        name: "ride",
        weight: 10,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag("--road", ROADS, false),
            flag("--speed", &["30", "60"], true),
            flag("--length", &["300", "!215", "!1e7"], true),
            flag(
                "--seed",
                &[
                    "1",
                    "0",
                    "18446744073709551615",
                    "!18446744073709551616",
                    "!1.5",
                ],
                true,
            ),
            flag("--seat", &["0", "1.2", "-2"], true),
            flag("--dt", &["1e-3", "2e-3"], true),
            flag("--method", METHODS, false),
            flag("--format", &["md", "json", "!csv", "!"], false),
            flag("--out", DIRS, false),
        ],
        cheap: &[("--length", "300")],
    },
    Cmd {
        name: "ride-limit",
        weight: 4,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag(
                "--roughness",
                &["1", "0.5,1", "!1,x", "!", "!0,1", "!-1"],
                true,
            ),
            flag("--seat", &["0", "1.5"], true),
            flag("--limit", &["6", "0.5"], true),
            flag("--w", &["2", "3"], true),
            flag("--nmin", &["0.011", "0.1"], true),
            flag("--nmax", &["10", "1"], true),
            flag("--vmin", &["1", "10"], true),
            flag("--vmax", &["20", "30"], true),
            flag("--step", &["5", "10"], true),
            flag("--format", &["md", "json", "!"], false),
            flag("--out", DIRS, false),
        ],
        cheap: &[("--vmax", "20"), ("--step", "5")],
    },
    Cmd {
        name: "paper",
        weight: 1,
        flags: &[
            flag("--out", DIRS, false),
            flag(
                "--dt",
                &["1e-3", "2e-3", "0.01", "!0.05", "!0", "!-1", "!nan", "!x"],
                false,
            ),
            flag(
                "--sweep-max",
                &["60", "120", "20", "!0", "!-5", "!nan", "!x", "!1e300"],
                false,
            ),
            flag(
                "--sweep-step",
                &["30", "60", "100", "!0", "!-5", "!nan", "!x", "!1e-300"],
                false,
            ),
            flag("--no-png", &[], false),
        ],
        cheap: &[
            ("--no-png", ""),
            ("--sweep-step", "30"),
            ("--sweep-max", "60"),
            ("--out", "rep"),
        ],
    },
    Cmd {
        name: "modes",
        weight: 8,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag("--format", &["md", "json", "!csv", "!"], false),
            flag("--out", DIRS, false),
        ],
        cheap: &[],
    },
    Cmd {
        name: "frf",
        weight: 8,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag("--speed", &["10", "40"], true),
            flag("--f-min", &["0.1", "1"], true),
            flag("--f-max", &["50", "10"], true),
            flag(
                "--points",
                &["2", "50", "!0", "!1", "!100001", "!x", "!-3"],
                false,
            ),
            flag("--format", &["csv", "json", "!"], false),
            flag("--output", OUTPUTS, false),
            flag("--plot", PLOTS, false),
        ],
        cheap: &[("--points", "40")],
    },
    Cmd {
        name: "optimise",
        weight: 5,
        flags: &[
            VEHICLE_FLAGS[0],
            VEHICLE_FLAGS[1],
            VEHICLE_FLAGS[2],
            flag("--speed", &["20", "40"], true),
            flag("--speeds", &["20,40", "!", "!x", "!0,10", "!10,-1"], false),
            flag(
                "--objective",
                &[
                    "bounce",
                    "pitch",
                    "accel",
                    "rms-bounce",
                    "!x",
                    "!",
                    "!bounce:1",
                ],
                false,
            ),
            flag("--c-min", &["5000", "20000"], true),
            flag("--c-max", &["80000", "1e5"], true),
            flag(
                "--groups",
                &["1,1", "1,2", "1,1,2,2", "!1", "!0,1", "!a"],
                false,
            ),
            flag("--symmetric", &[], false),
            flag("--max-travel", &["0.05", "0.001"], true),
            flag("--max-tyre-force", &["20000", "1"], true),
            flag("--max-accel", &["5", "0.01"], true),
            flag(
                "--starts",
                &["1", "2", "!0", "!-1", "!x", "!1000000"],
                false,
            ),
            flag("--seed", &["1", "!x", "!-1"], false),
            flag(
                "--max-iterations",
                &["3", "1", "!0", "!x", "!100000"],
                false,
            ),
            flag("--t-end", &["1", "2"], true),
            flag("--dt", &["2e-3", "1e-3"], true),
            flag("--format", &["md", "json", "!"], false),
            flag("--out", DIRS, false),
        ],
        cheap: &[("--t-end", "1.5"), ("--max-iterations", "3")],
    },
];

/// An argument list from the grammar: a command, some of its flags in random order with values
/// from their pools (now and then any number, any junk, or the `--flag=value` form).
fn generated(g: &mut Gen) -> Vec<String> {
    generated_with(g, false)
}

/// [`generated`]; with `benign`, never a hostile case (valid pool values only), drawing the same
/// numbers from `g` as otherwise.
fn generated_with(g: &mut Gen, benign: bool) -> Vec<String> {
    let total: usize = COMMANDS.iter().map(|c| c.weight).sum();
    let mut k = g.below(total);
    let cmd = COMMANDS
        .iter()
        .find(|c| {
            if k < c.weight {
                true
            } else {
                k -= c.weight;
                false
            }
        })
        .unwrap();
    let mut args = vec![cmd.name.to_string()];
    let mut chosen: Vec<&Flag> = cmd.flags.iter().filter(|_| g.chance(0.3)).collect();
    if chosen.iter().any(|f| f.name == "--vehicle") && g.chance(0.8) {
        chosen.retain(|f| f.name != "--axles");
    }
    for i in (1..chosen.len()).rev() {
        chosen.swap(i, g.below(i + 1));
    }
    // Half the cases use valid values only, so that runs get past the parser into the work;
    // the other half draw from everything (values marked `!` in the pools are bad ones).
    let hostile = g.chance(0.5) && !benign;
    let mut named = Vec::new();
    for f in &chosen {
        named.push(f.name);
        if f.values.is_empty() {
            args.push(f.name.to_string());
            continue;
        }
        let good: Vec<&str> = f
            .values
            .iter()
            .copied()
            .filter(|v| !v.starts_with('!'))
            .collect();
        let value = if !hostile {
            g.pick(&good).to_string()
        } else if f.numeric && g.chance(0.4) {
            g.pick(NUMBERS).to_string()
        } else if g.chance(0.05) {
            g.pick(JUNK).to_string()
        } else {
            g.pick(f.values).trim_start_matches('!').to_string()
        };
        if g.chance(0.3) {
            args.push(format!("{}={value}", f.name));
        } else {
            args.push(f.name.to_string());
            args.push(value);
        }
    }
    for (name, value) in cmd.cheap {
        if !named.contains(name) {
            args.push(name.to_string());
            if !value.is_empty() {
                args.push(value.to_string());
            }
        }
    }
    args
}

/// The list with one to three random edits: an argument dropped, doubled, swapped, truncated,
/// a character changed, or a token inserted.
fn mutated(g: &mut Gen, mut args: Vec<String>) -> Vec<String> {
    for _ in 0..1 + g.below(3) {
        let n = args.len();
        match g.below(7) {
            0 if n > 1 => {
                args.remove(g.below(n));
            }
            1 if n > 0 => {
                let i = g.below(n);
                let a = args[i].clone();
                args.insert(i, a);
            }
            2 if n > 1 => args.swap(g.below(n), g.below(n)),
            3 if n > 0 => {
                let i = g.below(n);
                let cut = g.below(args[i].chars().count() + 1);
                args[i] = args[i].chars().take(cut).collect();
            }
            4 if n > 0 => {
                let i = g.below(n);
                let mut chars: Vec<char> = args[i].chars().collect();
                let c = *g.pick(&['-', '=', ',', ':', '.', 'e', '9', '0', ' ', 'x', '\u{0}']);
                let at = g.below(chars.len() + 1);
                if at < chars.len() && g.chance(0.5) {
                    chars[at] = c;
                } else {
                    chars.insert(at, c);
                }
                args[i] = chars.into_iter().collect();
            }
            5 => {
                let tok = if g.chance(0.5) {
                    g.pick(JUNK).to_string()
                } else {
                    g.pick(NUMBERS).to_string()
                };
                args.insert(g.below(n + 1), tok);
            }
            _ => {
                // A random printable string.
                let len = g.below(12);
                let s: String = (0..len)
                    .map(|_| char::from(b' ' + g.below(95) as u8))
                    .collect();
                args.insert(g.below(n + 1), s);
            }
        }
    }
    // A NUL cannot be passed to exec; clap never sees one.
    args.retain(|a| !a.contains('\u{0}'));
    args
}

fn check(run: Runner, dir: &Path, args: &[String], files: &str) {
    let o = run(dir, args);
    // HALFCAR_FUZZ_LOG=FILE appends each run (exit code, time, arguments, message), to see what
    // the cases reach.
    if let Some(log) = std::env::var_os("HALFCAR_FUZZ_LOG") {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
            .unwrap();
        let _ = writeln!(
            f,
            "{:?}\t{:.3}\t{args:?}\t{}",
            o.code,
            o.elapsed.as_secs_f64(),
            o.stderr.lines().last().unwrap_or("")
        );
    }
    if o.timed_out || o.code.is_none() || o.code == Some(101) || o.stderr.contains("panicked") {
        eprintln!("reproduce in a folder holding:\n{files}");
    }
    assert_clean(args, &o);
}

/// Argument lists from the grammar of every command.
fn generated_argument_lists_case(seed: u64, run: Runner) {
    let dir = workdir();
    let mut g = Gen(seed);
    let args = generated(&mut g);
    check(run, dir.path(), &args, "(the fixtures of workdir())");
}

proptest! {
    #![proptest_config(config(FAST))]
    #[test]
    fn generated_argument_lists_never_crash(seed in any::<u64>()) {
        generated_argument_lists_case(seed, run_here);
    }
}

proptest! {
    #![proptest_config(config_slow(700))]
    #[test]
    #[ignore = "slow: the long fuzz budget"]
    fn generated_argument_lists_never_crash_long(seed in any::<u64>()) {
        generated_argument_lists_case(seed, run_here);
    }
}

/// The generated cases do reach the work: of 40 lists of valid values only, at least half run to
/// exit 0 (were a flag renamed or a value pool stale, they would all stop at the parser with 2,
/// and the tests above would still pass).
#[test]
fn benign_generated_argument_lists_mostly_succeed() {
    let dir = workdir();
    let mut ok = 0;
    let mut failed = Vec::new();
    for seed in 0..40u64 {
        let mut g = Gen(seed.wrapping_mul(0x2545_f491_4f6c_dd1d));
        let args = generated_with(&mut g, true);
        let o = run_here(dir.path(), &args);
        assert_clean(&args, &o);
        if o.code == Some(0) {
            ok += 1;
        } else {
            failed.push(format!(
                "{:?} {args:?}: {}",
                o.code,
                o.stderr.lines().last().unwrap_or("")
            ));
        }
    }
    assert!(
        ok >= 20,
        "only {ok} of 40 valid argument lists succeeded:\n{}",
        failed.join("\n")
    );
}

/// The same, with random edits.
fn mutated_argument_lists_case(seed: u64, run: Runner) {
    let dir = workdir();
    let mut g = Gen(seed);
    let args = generated(&mut g);
    let args = mutated(&mut g, args);
    check(run, dir.path(), &args, "(the fixtures of workdir())");
}

proptest! {
    #![proptest_config(config(FAST))]
    #[test]
    fn mutated_argument_lists_never_crash(seed in any::<u64>()) {
        mutated_argument_lists_case(seed, run_here);
    }
}

proptest! {
    #![proptest_config(config_slow(700))]
    #[test]
    #[ignore = "slow: the long fuzz budget"]
    fn mutated_argument_lists_never_crash_long(seed in any::<u64>()) {
        mutated_argument_lists_case(seed, run_here);
    }
}

// ---------------------------------------------------------------------------------------------
// Vehicle files.

/// A TOML value for a number field: mostly numbers, some awkward, some of the wrong type.
fn toml_number(g: &mut Gen, typical: f64) -> String {
    match g.below(12) {
        0..=4 => format!("{:?}", typical * (0.2 + 2.0 * g.unit())),
        5 => g
            .pick(&[
                "0", "-1.0", "0.0", "-0.0", "1e308", "1e-308", "5e-324", "1e-320",
            ])
            .to_string(),
        6 => g.pick(&["nan", "inf", "-inf", "+inf"]).to_string(),
        7 => g
            .pick(&["\"x\"", "true", "{}", "1979-05-27", "'1.0'", "[[1.0]]"])
            .to_string(),
        8 => g.pick(&["0x10", "1_000", "+1.5", "0o7", "1e3"]).to_string(),
        _ => {
            let n = g.below(6);
            let items: Vec<String> = (0..n)
                .map(|_| format!("{:?}", typical * (0.2 + 2.0 * g.unit())))
                .collect();
            format!("[{}]", items.join(", "))
        }
    }
}

fn toml_axles(g: &mut Gen) -> String {
    let n = g.below(8);
    let mut v: Vec<f64> = (0..n).map(|_| 6.0 * g.unit() - 3.0).collect();
    match g.below(5) {
        0 => {}                                // unsorted
        1 if n > 1 => v[1] = v[0],             // a duplicate
        _ => v.sort_by(|a, b| b.total_cmp(a)), // valid order
    }
    let mut items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    if g.chance(0.1) && !items.is_empty() {
        let i = g.below(items.len());
        items[i] = g
            .pick(&["nan", "inf", "\"a\"", "1e308", "-1e308"])
            .to_string();
    }
    if g.chance(0.05) {
        return g.pick(&["\"2.38,-2.38\"", "2.38", "[]", "{}"]).to_string();
    }
    format!("[{}]", items.join(", "))
}

/// A vehicle file: each field drawn, sometimes dropped, sometimes an unknown one added; then,
/// sometimes, bytes edited.
fn vehicle_file(g: &mut Gen) -> String {
    let mut lines = Vec::new();
    if g.chance(0.3) {
        lines.push(format!(
            "name = {}",
            g.pick(&["\"fuzz\"", "3", "\"\"", "[1]"])
        ));
    }
    let fields: [(&str, f64); 6] = [
        ("mb", 11_000.0),
        ("iy", 57_499.2),
        ("kb", 2e5),
        ("cb", 2.8e4),
        ("kw", 1.25e6),
        ("mw", 190.0),
    ];
    if !g.chance(0.05) {
        lines.push(format!("axles = {}", toml_axles(g)));
    }
    for (name, typical) in fields {
        if g.chance(0.05) {
            continue;
        }
        lines.push(format!("{name} = {}", toml_number(g, typical)));
    }
    if g.chance(0.05) {
        lines.push(format!(
            "{} = 1",
            g.pick(&["wheels", "mb", "[x]", "axles.x"])
        ));
    }
    for i in (1..lines.len()).rev() {
        if g.chance(0.2) {
            lines.swap(i, g.below(i + 1));
        }
    }
    let mut text = lines.join("\n") + "\n";
    if g.chance(0.3) {
        let mut bytes: Vec<char> = text.chars().collect();
        for _ in 0..1 + g.below(3) {
            let at = g.below(bytes.len() + 1);
            match g.below(3) {
                0 if at < bytes.len() => {
                    bytes.remove(at);
                }
                1 => bytes.insert(
                    at,
                    *g.pick(&['=', '[', ']', '"', ',', '.', '#', '\n', '0', 'e', '-', 'x']),
                ),
                _ => bytes.truncate(at),
            }
        }
        text = bytes.into_iter().collect();
    }
    text
}

/// Random and mutated vehicle files through `simulate` (each method), `modes` and `frf`.
fn vehicle_files_case(seed: u64, run: Runner) {
    let dir = workdir();
    let mut g = Gen(seed);
    let text = vehicle_file(&mut g);
    std::fs::write(dir.path().join("fuzz.toml"), &text).unwrap();
    let args: Vec<String> = match g.below(8) {
        0 => vec!["modes", "--vehicle", "fuzz.toml"],
        1 => vec!["frf", "--vehicle", "fuzz.toml", "--points", "20"],
        k => {
            let method = ["rk4", "dopri5", "exact"][k % 3];
            vec![
                "simulate",
                "--vehicle",
                "fuzz.toml",
                "--t-end",
                "0.3",
                "--format",
                "summary",
                "--method",
                method,
                "--road",
                "step:t=0.1",
            ]
        }
    }
    .into_iter()
    .map(String::from)
    .collect();
    check(run, dir.path(), &args, &format!("fuzz.toml:\n{text}"));
}

proptest! {
    #![proptest_config(config(FAST))]
    #[test]
    fn vehicle_files_never_crash(seed in any::<u64>()) {
        vehicle_files_case(seed, run_here);
    }
}

proptest! {
    #![proptest_config(config_slow(500))]
    #[test]
    #[ignore = "slow: the long fuzz budget"]
    fn vehicle_files_never_crash_long(seed in any::<u64>()) {
        vehicle_files_case(seed, run_here);
    }
}

// ---------------------------------------------------------------------------------------------
// Road profile files.

fn profile_file(g: &mut Gen) -> String {
    let mut lines = Vec::new();
    match g.below(6) {
        0 => {}
        1 => lines.push(
            g.pick(&["x,z", "z_m,x_m", "x_m;z_m", "x_m,z_m,extra", "X_M,Z_M"])
                .to_string(),
        ),
        2 => lines.push("# measured".to_string()),
        _ => lines.push("x_m,z_m".to_string()),
    }
    let n = g.below(12);
    let mut x = 10.0 * g.unit() - 5.0;
    for _ in 0..n {
        let row = match g.below(20) {
            0 => g
                .pick(&["", "# note", "1", "1,2,3", "a,b", ",", "1,", ",1"])
                .to_string(),
            1 => format!(
                "{x:?},{}",
                g.pick(&["nan", "inf", "-inf", "1e300", "abc", "1e-320"])
            ),
            2 => format!("{},0", g.pick(&["nan", "inf", "1e308", "x"])),
            3 => format!("{:?},0", x - 1.0), // x going back
            4 => format!("{x:?},0"),         // x repeated (after the first)
            _ => {
                x += 0.05 + 3.0 * g.unit();
                format!("{x:?},{:?}", 0.1 * (g.unit() - 0.5))
            }
        };
        lines.push(row);
    }
    let mut text = lines.join(if g.chance(0.1) { "\r\n" } else { "\n" });
    if g.chance(0.5) {
        text.push('\n');
    }
    text
}

/// Random profile files through `simulate --road csv:FILE` (RK4 and exact).
fn profile_files_case(seed: u64, run: Runner) {
    let dir = workdir();
    let mut g = Gen(seed);
    let text = profile_file(&mut g);
    std::fs::write(dir.path().join("fuzz.csv"), &text).unwrap();
    let method = if g.chance(0.5) { "exact" } else { "rk4" };
    let args: Vec<String> = [
        "simulate",
        "--road",
        "csv:fuzz.csv",
        "--t-end",
        "1",
        "--format",
        "summary",
        "--method",
        method,
    ]
    .into_iter()
    .map(String::from)
    .collect();
    check(run, dir.path(), &args, &format!("fuzz.csv:\n{text}"));
}

proptest! {
    #![proptest_config(config(FAST))]
    #[test]
    fn profile_files_never_crash(seed in any::<u64>()) {
        profile_files_case(seed, run_here);
    }
}

proptest! {
    #![proptest_config(config_slow(400))]
    #[test]
    #[ignore = "slow: the long fuzz budget"]
    fn profile_files_never_crash_long(seed in any::<u64>()) {
        profile_files_case(seed, run_here);
    }
}

// ---------------------------------------------------------------------------------------------
// Through the binary.

/// A few cases of every family through the binary itself: what the in-process runs cannot show
/// (the process's exit status and stderr, signals, the 4 GB limit) on the same grammar.
#[test]
fn process_level_smoke_set() {
    for seed in 0..6u64 {
        let seed = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        generated_argument_lists_case(seed, run_process);
        mutated_argument_lists_case(seed, run_process);
        vehicle_files_case(seed, run_process);
        profile_files_case(seed, run_process);
    }
}

/// The in-process runner is the binary: the same exit status, stdout and stderr, byte for byte,
/// on runs that succeed, warn, are refused and fail to parse (else the fuzzer above would test
/// something else than what users run).
#[test]
fn in_process_runs_give_what_the_binary_gives() {
    let dir = workdir();
    let cases: &[&[&str]] = &[
        &["modes", "--vehicle", "good.toml"],
        &[
            "simulate",
            "--t-end",
            "0.2",
            "--road",
            "csv:road.csv",
            "--format",
            "summary",
        ],
        &[
            "simulate",
            "--t-end",
            "0.05",
            "--speed",
            "60",
            "--road",
            "cosine:h=0.1,length=0.005,t=0.01",
        ],
        &["simulate", "--speed", "0"],
        &["simulate", "--vehicle", "missing.toml"],
        &["simulate", "--road", "csv:bad.csv"],
        &["frf", "--points", "5", "--format", "csv"],
        &["nonsense"],
        &[],
        &["--help"],
    ];
    let mut codes = Vec::new();
    for args in cases {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        let (here, there) = (run_here(dir.path(), &args), run_process(dir.path(), &args));
        assert_eq!(here.code, there.code, "{args:?}: {}", there.stderr);
        assert_eq!(here.stderr, there.stderr, "{args:?}");
        assert!(here.stdout == there.stdout, "{args:?}: stdout differs");
        codes.push(here.code.unwrap());
    }
    // The cases do reach every outcome: done, refused.
    assert!(codes.contains(&0) && codes.contains(&2), "{codes:?}");
}
