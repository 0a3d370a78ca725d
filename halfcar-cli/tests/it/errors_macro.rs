//! The `halfcar!` compile-error suite as a table: every case in `tests/ui/` (run by
//! `halfcar-macros/ui/tests/ui.rs`) has an expected `.stderr` whose errors each point at a token of the
//! invocation, with a caret under it. The table in `docs/errors.md` (section `errors_macro`) is
//! rendered from those files (`HALFCAR_BLESS_DOCS=1` rewrites it).

use std::path::Path;

use crate::cases::check_doc_section;
use crate::support::workspace_root;

/// One error of a `.stderr`: message, line and column, and the underlined source text.
struct Diagnostic {
    message: String,
    line: usize,
    underlined: String,
}

/// The errors of one `.stderr` file, in order; panics on a file that is not rustc's layout.
fn diagnostics(stderr: &str, source: &str, file: &str) -> Vec<Diagnostic> {
    let lines: Vec<&str> = stderr.lines().collect();
    let mut out = Vec::new();
    for (k, l) in lines.iter().enumerate() {
        let Some(message) = l.strip_prefix("error: ") else {
            continue;
        };
        let arrow = lines[k + 1..]
            .iter()
            .find_map(|l| l.trim_start().strip_prefix("--> "))
            .unwrap_or_else(|| panic!("{file}: `{message}` has no --> location"));
        let mut parts = arrow.rsplitn(3, ':');
        let col: usize = parts.next().and_then(|c| c.parse().ok()).expect("column");
        let line: usize = parts.next().and_then(|c| c.parse().ok()).expect("line");
        assert!(
            parts.next().is_some_and(|p| p.ends_with(file)),
            "{file}: `{message}` points into another file: {arrow}"
        );
        let carets = lines[k + 1..]
            .iter()
            .take_while(|l| !l.starts_with("error"))
            .find(|l| l.contains('^'))
            .map(|l| l.matches('^').count())
            .unwrap_or_else(|| panic!("{file}: `{message}` has no caret"));
        let code: Vec<char> = source
            .lines()
            .nth(line - 1)
            .expect("line in the case")
            .chars()
            .collect();
        let underlined: String = code
            .iter()
            .skip(col - 1)
            .take(carets)
            .collect::<String>()
            .trim()
            .to_string();
        assert!(
            !underlined.is_empty(),
            "{file}: `{message}` underlines nothing"
        );
        out.push(Diagnostic {
            message: message.to_string(),
            line,
            underlined,
        });
    }
    out
}

fn code_cell(text: &str) -> String {
    let fence = if text.contains('`') { "`` " } else { "`" };
    let close = if text.contains('`') { " ``" } else { "`" };
    format!("{fence}{}{close}", text.replace('|', "\\|"))
}

#[test]
fn every_ui_case_points_at_its_token_and_is_in_the_table() {
    let ui = workspace_root().join("halfcar-macros/ui/tests/ui");
    let mut names: Vec<String> = std::fs::read_dir(&ui)
        .expect("halfcar-macros/ui/tests/ui")
        .filter_map(|e| {
            let p = e.ok()?.path();
            let stem = p.file_stem()?.to_string_lossy().into_owned();
            (p.extension()? == "rs").then_some(stem)
        })
        .collect();
    names.sort();
    assert!(
        names.len() >= 12,
        "the suite has {} cases: the issue asks for at least 12",
        names.len()
    );
    let mut table = String::from(
        "| Mistake | Invocation | First error (exactly) | Points at | Errors | Test |\n|---|---|---|---|---|---|\n",
    );
    for name in &names {
        let rs = ui.join(format!("{name}.rs"));
        let stderr_path = ui.join(format!("{name}.stderr"));
        let source = std::fs::read_to_string(&rs).unwrap();
        let stderr = std::fs::read_to_string(&stderr_path)
            .unwrap_or_else(|_| panic!("{} has no .stderr", Path::new(&rs).display()));
        let found = diagnostics(&stderr, &source, &format!("{name}.rs"));
        assert!(!found.is_empty(), "{name}.stderr has no error");
        let first = &found[0];
        let invocation = source.lines().nth(first.line - 1).unwrap().trim();
        table.push_str(&format!(
            "| {} | {} | {} | {} | {} | `ui.rs` `ui/{name}.rs` |\n",
            name.replace('-', " "),
            code_cell(invocation),
            code_cell(&format!("error: {}", first.message)),
            code_cell(&first.underlined),
            found.len(),
        ));
    }
    check_doc_section("errors_macro", &table);
}
