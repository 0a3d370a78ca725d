//! Shared by the process-level tests: the `halfcar` binary cargo built for this test run, and the
//! checks every run or refusal must pass.
#![allow(dead_code)] // each test module uses part of it

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// The `halfcar` binary of this build (cargo builds it before the tests and names it here).
pub fn halfcar_bin() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_halfcar"))
}

/// The output of `halfcar args...`.
pub fn halfcar(args: &[&str]) -> std::process::Output {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(workspace_root())
        .output()
        .expect("halfcar runs")
}

/// The standard output of `halfcar args...`, which must succeed (else the test fails, showing
/// the arguments and stderr).
#[track_caller]
pub fn halfcar_ok(args: &[&str]) -> String {
    let out = halfcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("stdout is UTF-8")
}

/// Asserts that `halfcar args...` is refused: exit status 2, nothing on stdout, and exactly one
/// line on stderr, containing `needle`. Returns that stderr.
#[track_caller]
pub fn assert_refused(args: &[&str], needle: &str) -> String {
    let out = halfcar(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err:?}");
    assert!(err.contains(needle), "{args:?}: no {needle:?} in {err}");
    assert!(
        out.stdout.is_empty(),
        "{args:?}: stdout {}",
        String::from_utf8_lossy(&out.stdout)
    );
    err
}

/// The workspace root (where `vehicles/` is): the examples run from there, as the README says.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("halfcar-cli/ sits in the workspace")
        .to_path_buf()
}

/// What a run of the binary gave.
#[derive(Debug)]
pub struct Outcome {
    /// Exit code (`None`: killed by a signal, or by the deadline).
    pub code: Option<i32>,
    /// Whether the deadline killed it.
    pub timed_out: bool,
    /// Standard output.
    pub stdout: Vec<u8>,
    /// Standard error, as text.
    pub stderr: String,
    /// Wall time.
    pub elapsed: Duration,
}

/// Runs `halfcar args..` in `cwd` with a deadline; stdin is closed. `RUST_BACKTRACE=1` makes any
/// panic show its backtrace, which [`assert_clean`] then refuses.
pub fn run_in(cwd: &Path, args: &[String], deadline: Duration) -> Outcome {
    let mut cmd = Command::new(halfcar_bin());
    cmd.args(args);
    run_command(cmd, cwd, deadline)
}

/// Runs `cmd` (which runs the binary, directly or through a shell) in `cwd` with a deadline,
/// stdin closed and `RUST_BACKTRACE=1`.
pub fn run_command(mut cmd: Command, cwd: &Path, deadline: Duration) -> Outcome {
    let start = Instant::now();
    let mut child = cmd
        .current_dir(cwd)
        .env("RUST_BACKTRACE", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("halfcar starts");
    let mut out = child.stdout.take().expect("piped");
    let mut err = child.stderr.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let err_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let mut timed_out = false;
    let status: ExitStatus = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > deadline {
            timed_out = true;
            let _ = child.kill();
            break child.wait().expect("wait after kill");
        }
        std::thread::sleep(Duration::from_millis(1));
    };
    Outcome {
        code: status.code(),
        timed_out,
        stdout: reader.join().expect("stdout reader"),
        stderr: String::from_utf8_lossy(&err_reader.join().expect("stderr reader")).into_owned(),
        elapsed: start.elapsed(),
    }
}

/// Strings from `&str`s.
pub fn owned(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// The failure classes a command may end with exit code 1 (the run, not the input, failed): the
/// state stopped being finite, dopri5 could not meet its tolerance, a file could not be written,
/// an optimisation did not converge or a modal problem was ill-conditioned (see each command's
/// `--help`, "Exit status").
pub const EXIT_1_MESSAGES: &[&str] = &[
    "became NaN",
    "became inf",
    "became -inf",
    "dopri5 step size fell",
    "cannot write",
    "cannot draw",
    "infeasible",
    "singular",
    "did not converge",
];

/// The invariants of every run, whatever its input: it ends by itself (no deadline kill), with
/// 0, 2, or 1 for a documented failure; no panic, no backtrace; a success prints on stderr only
/// warnings (`halfcar: warning: ...`, one line each); a refusal is one line on stderr,
/// `halfcar: ` and a message, and prints nothing on stdout.
#[track_caller]
pub fn assert_clean(args: &[String], o: &Outcome) {
    let what = || format!("halfcar {args:?}\nexit {:?}\nstderr: {}", o.code, o.stderr);
    assert!(
        !o.timed_out,
        "hung (killed after {:?}): {}",
        o.elapsed,
        what()
    );
    assert!(
        !o.stderr.contains("panicked") && !o.stderr.contains("stack backtrace"),
        "panic: {}",
        what()
    );
    match o.code {
        Some(0) => {
            // Help and version go to stdout; a run says nothing on stderr but its warnings,
            // one line each (the progress bar is hidden when stderr is not a terminal).
            assert!(
                o.stderr
                    .lines()
                    .all(|l| l.starts_with("halfcar: warning: ") && l.len() > 30),
                "success with stderr: {}",
                what()
            );
        }
        Some(code @ (1 | 2)) => {
            let lines: Vec<&str> = o.stderr.lines().collect();
            // A missing subcommand prints the help first (clap), then the one-line refusal.
            let last = lines.last().copied().unwrap_or("");
            let help_first = last == "halfcar: a subcommand is needed (see --help)";
            assert!(
                lines.len() == 1 || help_first,
                "refusal not on one line: {}",
                what()
            );
            let msg = last
                .strip_prefix("halfcar: ")
                .unwrap_or_else(|| panic!("refusal without the `halfcar: ` prefix: {}", what()));
            assert!(msg.trim().len() > 8, "empty refusal: {}", what());
            // Bad input is refused before any output; a run that fails (exit 1) may have
            // streamed rows to stdout already.
            assert!(
                o.stdout.is_empty() || help_first || code == 1,
                "refusal with output on stdout: {}",
                what()
            );
            if code == 1 {
                assert!(
                    EXIT_1_MESSAGES.iter().any(|m| msg.contains(m)),
                    "exit 1 for an undocumented failure (bad input is exit 2): {}",
                    what()
                );
            }
        }
        other => panic!("exit {other:?} (101 is a panic; None a signal): {}", what()),
    }
}

/// The output of `halfcar args...` run in `dir` (for tests of files: relative paths land there).
pub fn halfcar_in(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(halfcar_bin())
        .args(args)
        .current_dir(dir)
        .output()
        .expect("halfcar runs")
}

/// Entries of `dir` whose names start with `.halfcar-` other than the folder marker: the
/// temporaries and staging folders a run must not leave behind.
pub fn debris(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("readable folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".halfcar-") && n != ".halfcar-output")
        .collect();
    names.sort();
    names
}

/// The lines of `stderr` that are not warnings about the run (`halfcar: warning: ...`).
pub fn not_warnings(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr)
        .lines()
        .filter(|l| !l.starts_with("halfcar: warning: "))
        .map(|l| format!("{l}\n"))
        .collect()
}

/// The `halfcar ...` command lines of the README's `sh` blocks, as written (a trailing `# ...`
/// comment removed).
pub fn readme_examples() -> Vec<String> {
    let text = std::fs::read_to_string(workspace_root().join("README.md")).expect("README.md");
    let mut lines = Vec::new();
    let mut in_sh = false;
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("```") {
            in_sh = !in_sh && t == "```sh";
            continue;
        }
        if in_sh && t.starts_with("halfcar ") {
            lines.push(strip_comment(t));
        }
    }
    lines
}

/// The example lines (`  halfcar ...` after `Examples:` or `Example:`) of `halfcar command
/// --help`.
pub fn help_examples(command: &str) -> Vec<String> {
    let help = halfcar_ok(&[command, "--help"]);
    let mut lines = Vec::new();
    let mut in_examples = false;
    for line in help.lines() {
        if line.starts_with("Examples:") || line.starts_with("Example:") {
            in_examples = true;
        } else if in_examples && line.trim().is_empty() {
            in_examples = false;
        } else if in_examples {
            // A line of the block that is not a command is an example wrapped by the help's
            // width: it would not run as typed.
            assert!(
                line.trim_start().starts_with("halfcar "),
                "`halfcar {command} --help`: an example is wrapped at `{line}`"
            );
            lines.push(strip_comment(line.trim()));
        }
    }
    lines
}

fn strip_comment(line: &str) -> String {
    line.split(" #").next().unwrap_or(line).trim().to_string()
}

/// What an example wrote: its outcome and the folder it ran in (removed when dropped).
pub struct ExampleRun {
    /// The command line, as written.
    pub line: String,
    /// Exit code, stdout and stderr.
    pub outcome: Outcome,
    /// Where it ran: a copy of the inputs at the repository root (`vehicles/`), so that every
    /// relative path means what it means there, while the files it writes land here and not in
    /// the checkout.
    pub dir: tempfile::TempDir,
}

/// The runtime FMI library of this build: cargo builds it for the CLI's tests (a
/// dev-dependency) beside the test binary, in `target/<profile>/deps/`.
pub fn runtime_library() -> PathBuf {
    let exe = std::env::current_exe().expect("test path");
    let lib = exe.with_file_name("libhalfcar_fmi_runtime.so");
    assert!(
        lib.exists(),
        "{} missing: cargo builds it for the tests",
        lib.display()
    );
    lib
}

/// Runs an example line through `sh -c` exactly as written, with this build's `halfcar` first
/// on `PATH`, in a folder laid out like the repository root (see [`ExampleRun::dir`]).
pub fn run_example(line: &str) -> ExampleRun {
    let dir = tempfile::tempdir().expect("temp dir");
    let vehicles = workspace_root().join("vehicles");
    std::fs::create_dir(dir.path().join("vehicles")).expect("vehicles/");
    for entry in std::fs::read_dir(&vehicles).expect("vehicles/ is readable") {
        let entry = entry.expect("entry");
        std::fs::copy(
            entry.path(),
            dir.path().join("vehicles").join(entry.file_name()),
        )
        .expect("copy a vehicle file");
    }
    let bin_dir = halfcar_bin().parent().expect("the binary sits in a folder");
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut paths = vec![bin_dir.to_path_buf()];
    paths.extend(std::env::split_paths(&path));
    let mut cmd = Command::new("sh");
    cmd.arg("-c")
        .arg(line)
        .env("PATH", std::env::join_paths(paths).expect("PATH"))
        // `halfcar fmu` as after the README's build, with this build's library.
        .env("HALFCAR_FMI_LIB", runtime_library());
    let outcome = run_command(cmd, dir.path(), Duration::from_secs(120));
    ExampleRun {
        line: line.to_string(),
        outcome,
        dir,
    }
}
