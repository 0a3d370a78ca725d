//! The tables of bad input: each case runs the binary and must give exactly its line, and
//! `docs/errors.md` holds the tables rendered from the cases (`HALFCAR_BLESS_DOCS=1` rewrites
//! them), so the documentation cannot drift from what the binary says.
#![allow(dead_code)] // each errors_* module uses part of it

use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;

use crate::support::{assert_clean, owned, run_in, workspace_root};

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

/// One class of bad input, with the exact line it is refused with.
pub struct Case {
    /// Stable name, shown in the table.
    pub id: &'static str,
    /// What is wrong, for the table.
    pub class: &'static str,
    /// The arguments after `halfcar`.
    pub args: &'static [&'static str],
    /// Files written into the working folder first: (name, content); a name may hold folders
    /// (`thesis/chapter1.tex`), which are made.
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
            let path = dir.path().join(name);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent).expect("fixture folder");
            }
            std::fs::write(path, content).expect("write fixture");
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
/// instead.
pub fn check_doc_section(section: &str, body: &str) {
    // The errors_* modules run on parallel threads of one test binary and share the file: one
    // read-modify-write at a time, or a bless would lose sections.
    static DOC: Mutex<()> = Mutex::new(());
    let _one_at_a_time = DOC.lock().unwrap_or_else(|e| e.into_inner());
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
