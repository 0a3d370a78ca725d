//! Shared by the bad-input tests (`errors_*.rs`), the fuzzer (`cli_fuzz.rs`) and the interrupt
//! tests (`interrupt.rs`): running the binary with a deadline, the invariants every refusal keeps,
//! and the tables of `docs/errors.md`, which are rendered from the cases the tests run.
#![allow(dead_code)] // each test file uses part of it

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

pub use halfcar_tests::{halfcar_bin, workspace_root};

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
/// stdin closed and `RUST_BACKTRACE=1`; the binary is built before the clock starts.
pub fn run_command(mut cmd: Command, cwd: &Path, deadline: Duration) -> Outcome {
    halfcar_bin();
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

/// A case that needs no files and shows its command line: the common kind.
pub const fn case(
    id: &'static str,
    class: &'static str,
    args: &'static [&'static str],
    code: i32,
    message: &'static str,
) -> Case {
    Case {
        id,
        class,
        args,
        files: &[],
        shown: "",
        code,
        message,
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

/// One class of bad input, with the exact line it is refused with.
pub struct Case {
    /// Stable name, shown in the table.
    pub id: &'static str,
    /// What is wrong, for the table.
    pub class: &'static str,
    /// The arguments after `halfcar`.
    pub args: &'static [&'static str],
    /// Files written into the working folder first: (name, content).
    pub files: &'static [(&'static str, &'static [u8])],
    /// The offending input as the table shows it (defaults to the command line).
    pub shown: &'static str,
    /// Exit code.
    pub code: i32,
    /// The whole line on stderr, without its newline.
    pub message: &'static str,
}

impl Case {
    /// The input as the table shows it.
    pub fn input(&self) -> String {
        if self.shown.is_empty() {
            format!("halfcar {}", self.args.join(" "))
        } else {
            self.shown.to_string()
        }
    }
}

/// Runs every case in a fresh folder and checks its exit code and exact message; reports all
/// mismatches at once.
pub fn check_cases(cases: &[Case]) {
    let mut wrong = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for case in cases {
        assert!(seen.insert(case.id), "case id {} twice", case.id);
        let dir = tempfile::tempdir().expect("temp dir");
        for (name, content) in case.files {
            std::fs::write(dir.path().join(name), content).expect("write fixture");
        }
        let args = owned(case.args);
        let o = run_in(dir.path(), &args, Duration::from_secs(120));
        assert_clean(&args, &o);
        let got = o.stderr.trim_end_matches('\n');
        if o.code != Some(case.code) || got != case.message {
            wrong.push(format!(
                "{}: halfcar {:?}\n  want exit {}: {}\n  got  exit {:?}: {}",
                case.id, case.args, case.code, case.message, o.code, got
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// A Markdown code span holding `text` exactly (pipes escaped for a table cell).
fn code_span(text: &str) -> String {
    let mut longest = 0;
    let mut run = 0;
    for c in text.chars() {
        run = if c == '`' { run + 1 } else { 0 };
        longest = longest.max(run);
    }
    let fence = "`".repeat(longest + 1);
    let pad = if longest > 0 || text.starts_with('`') || text.ends_with('`') {
        " "
    } else {
        ""
    };
    format!("{fence}{pad}{}{pad}{fence}", text.replace('|', "\\|"))
}

/// The table rows of `cases`, as `docs/errors.md` holds them between the markers of `section`.
pub fn render(section: &str, cases: &[Case]) -> String {
    let mut s = String::from(
        "| Bad input | Input | Exit | Message (stderr, exactly) | Test |\n|---|---|---|---|---|\n",
    );
    for c in cases {
        s.push_str(&format!(
            "| {} | {} | {} | {} | `{section}.rs` `{}` |\n",
            c.class.replace('|', "\\|"),
            code_span(&c.input()),
            c.code,
            code_span(c.message),
            c.id
        ));
    }
    s
}

/// `docs/errors.md`.
pub fn errors_doc() -> PathBuf {
    workspace_root().join("docs").join("errors.md")
}

/// Checks that `docs/errors.md` holds exactly `body` between `<!-- begin SECTION -->` and
/// `<!-- end SECTION -->`; with `HALFCAR_BLESS_DOCS=1` in the environment, writes it there
/// instead (run the `errors_*` tests one at a time then: they share the file).
pub fn check_doc_section(section: &str, body: &str) {
    let path = errors_doc();
    let doc = std::fs::read_to_string(&path).expect("docs/errors.md exists");
    let begin = format!("<!-- begin {section} -->\n");
    let end = format!("<!-- end {section} -->");
    let (Some(a), Some(b)) = (doc.find(&begin), doc.find(&end)) else {
        panic!("docs/errors.md has no {begin:?} ... {end:?} section");
    };
    let current = &doc[a + begin.len()..b];
    if current == body {
        return;
    }
    if std::env::var_os("HALFCAR_BLESS_DOCS").is_some() {
        let updated = format!("{}{}{}", &doc[..a + begin.len()], body, &doc[b..]);
        std::fs::write(&path, updated).expect("write docs/errors.md");
        return;
    }
    panic!(
        "docs/errors.md section {section} is out of date (HALFCAR_BLESS_DOCS=1 rewrites it):\n\
         --- in the file\n{current}\n--- from the tests\n{body}"
    );
}
