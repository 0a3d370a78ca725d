//! Every `halfcar ...` example of the README and of the `--help` texts, run exactly as written
//! (through `sh`, redirections included) and checked for a meaningful result; and the shape of
//! the help itself (one line per command, one road text for every command that takes a road).

use std::path::Path;

use crate::support::{ExampleRun, halfcar_ok, help_examples, readme_examples, run_example};

/// Every subcommand, as `halfcar --help` lists them.
const COMMANDS: &[&str] = &[
    "simulate",
    "ride",
    "ride-limit",
    "shock-limit",
    "speed-table",
    "paper",
    "modes",
    "frf",
    "optimise",
    "fmu",
];

/// Commands whose example the README's Commands section does not have yet (the README is the
/// docs' to write): checked everywhere but there. Empty this once it has them.
const NOT_IN_README_YET: &[&str] = &[];

/// Runs `lines` two at a time (the examples take 0.1 to 1.5 s each) and checks each.
fn run_all(lines: &[String]) {
    assert!(!lines.is_empty(), "no examples found");
    std::thread::scope(|s| {
        for chunk in lines.chunks(lines.len().div_ceil(2)) {
            s.spawn(move || {
                for line in chunk {
                    check(&run_example(line));
                }
            });
        }
    });
}

#[test]
fn readme_examples_run_as_written() {
    let lines = readme_examples();
    for command in COMMANDS.iter().filter(|c| !NOT_IN_README_YET.contains(c)) {
        assert!(
            lines
                .iter()
                .any(|l| l.split_whitespace().nth(1) == Some(command)),
            "the README's Commands section has no `halfcar {command}` example: {lines:#?}"
        );
    }
    run_all(&lines);
}

#[test]
fn help_examples_run_as_written() {
    let mut lines = Vec::new();
    for command in COMMANDS {
        let examples = help_examples(command);
        assert!(
            !examples.is_empty(),
            "`halfcar {command} --help` has no example"
        );
        lines.extend(examples);
    }
    run_all(&lines);
}

/// What the example's words say it writes: files (`> FILE`, `-o FILE`, `--plot FILE`) and
/// folders (`--out DIR`; `paper -o DIR`).
fn outputs(line: &str) -> (Vec<&str>, Vec<&str>, bool) {
    let words: Vec<&str> = line.split_whitespace().collect();
    let paper = words.get(1) == Some(&"paper");
    let (mut files, mut dirs, mut redirected) = (Vec::new(), Vec::new(), false);
    for pair in words.windows(2) {
        match pair[0] {
            ">" => {
                files.push(pair[1]);
                redirected = true;
            }
            "-o" | "--out" if paper => dirs.push(pair[1]),
            "--out" => dirs.push(pair[1]),
            "-o" | "--output" | "--plot" => files.push(pair[1]),
            _ => {}
        }
    }
    (files, dirs, redirected)
}

#[track_caller]
fn check(run: &ExampleRun) {
    let (line, o) = (&run.line, &run.outcome);
    assert_eq!(o.code, Some(0), "`{line}` failed: {}", o.stderr);
    assert!(!o.stderr.contains("panicked"), "`{line}`: {}", o.stderr);
    let (files, dirs, redirected) = outputs(line);
    let stdout = String::from_utf8_lossy(&o.stdout);
    if files.is_empty() && dirs.is_empty() {
        assert!(!stdout.trim().is_empty(), "`{line}` printed nothing");
    }
    if !redirected && !files.is_empty() && dirs.is_empty() && !line.contains("--plot") {
        assert!(stdout.is_empty(), "`{line}`: -o FILE, yet stdout: {stdout}");
    }
    let mut reports = vec![stdout.into_owned()];
    for f in &files {
        let path = run.dir.path().join(f);
        reports.push(check_file(line, &path));
    }
    for d in &dirs {
        let dir = run.dir.path().join(d);
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("`{line}`: {}: {e}", dir.display()))
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert!(
            names
                .iter()
                .any(|n| n.starts_with("report.") || n == "index.html"),
            "`{line}`: {d}/ holds no report: {names:?}"
        );
        for n in names.iter().filter(|n| !n.starts_with('.')) {
            reports.push(check_file(line, &dir.join(n)));
        }
    }
    let json = line.contains("--format json");
    if line.split_whitespace().nth(1) == Some("ride-limit") {
        let speeds: Vec<f64> = reports
            .iter()
            .flat_map(|r| ride_limited_speeds(r, json))
            .collect();
        assert!(
            speeds.iter().any(|v| v.is_finite() && *v > 0.0),
            "`{line}` gives no finite ride-limited speed: {reports:#?}"
        );
    }
    if json && !redirected && files.is_empty() && dirs.is_empty() {
        let v: serde_json::Value = serde_json::from_str(&reports[0])
            .unwrap_or_else(|e| panic!("`{line}`: stdout is not JSON: {e}"));
        assert!(v.is_object(), "`{line}`: {v}");
    }
}

/// Checks a file the example wrote by what it is (SVG, PNG, CSV, JSON, markdown, HTML) and
/// returns its text (empty for a PNG).
#[track_caller]
fn check_file(line: &str, path: &Path) -> String {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("`{line}`: {}: {e}", path.display()));
    assert!(!bytes.is_empty(), "`{line}`: {} is empty", path.display());
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext == "png" {
        assert!(
            bytes.starts_with(b"\x89PNG"),
            "`{line}`: {}",
            path.display()
        );
        return String::new();
    }
    if ext == "fmu" {
        // A zip (local file header first) holding the model's description.
        assert!(
            bytes.starts_with(b"PK\x03\x04"),
            "`{line}`: {}",
            path.display()
        );
        let name = b"modelDescription.xml";
        assert!(
            bytes.windows(name.len()).any(|w| w == name),
            "`{line}`: {} has no modelDescription.xml",
            path.display()
        );
        return String::new();
    }
    let text = String::from_utf8(bytes).expect("text output is UTF-8");
    match ext {
        "svg" => {
            let doc = roxmltree::Document::parse(&text)
                .unwrap_or_else(|e| panic!("`{line}`: {}: {e}", path.display()));
            assert!(
                doc.descendants()
                    .any(|n| n.has_tag_name("polyline") || n.has_tag_name("path")),
                "`{line}`: {} draws nothing",
                path.display()
            );
        }
        "csv" => {
            let mut rows = text.lines();
            let header = rows.next().expect("a header");
            let width = header.split(',').count();
            let mut count = 0;
            for row in rows {
                let cells: Vec<&str> = row.split(',').collect();
                assert_eq!(cells.len(), width, "`{line}`: {row}");
                count += 1;
            }
            assert!(count >= 2, "`{line}`: {} has {count} rows", path.display());
        }
        "json" => {
            serde_json::from_str::<serde_json::Value>(&text)
                .unwrap_or_else(|e| panic!("`{line}`: {}: {e}", path.display()));
        }
        _ => {}
    }
    text
}

/// The ride-limited speeds a `ride-limit` report states (km/h; infinite where it says none).
fn ride_limited_speeds(report: &str, json: bool) -> Vec<f64> {
    if json {
        let Ok(v) = serde_json::from_str::<serde_json::Value>(report) else {
            return Vec::new();
        };
        return v["limits"]
            .as_array()
            .map(|ls| {
                ls.iter()
                    .map(|l| l["speed_kmh"].as_f64().unwrap_or(f64::INFINITY))
                    .collect()
            })
            .unwrap_or_default();
    }
    report
        .lines()
        .filter(|l| l.starts_with("| ") && !l.contains("---"))
        .filter_map(|l| {
            let last = l.trim_end_matches('|').rsplit('|').next()?.trim();
            last.parse::<f64>().ok()
        })
        .collect()
}

#[test]
fn top_level_help_lists_each_command_on_one_line() {
    let help = halfcar_ok(&["--help"]);
    let block: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .collect();
    let names: Vec<&str> = block
        .iter()
        .map(|l| l.split_whitespace().next().unwrap_or(""))
        .collect();
    let mut expected = COMMANDS.to_vec();
    expected.push("help");
    assert_eq!(names.len(), expected.len(), "{help}");
    for command in expected {
        assert!(names.contains(&command), "{command}: {block:#?}");
    }
}

/// The `--road` help of every command that takes a road: the text between `--road` and its
/// default.
fn road_help(command: &str) -> String {
    let help = halfcar_ok(&[command, "--help"]);
    let start = help.find("--road <SPEC>").expect("--road");
    let rest = &help[start..];
    let end = rest.find("[default:").expect("a default");
    rest[..end].to_string()
}

#[test]
fn every_road_kind_is_described_once_for_every_command() {
    let simulate = road_help("simulate");
    assert_eq!(simulate, road_help("ride"), "one road text for all");
    for kind in [
        "step",
        "ramp",
        "bump",
        "cosine",
        "halfround",
        "pothole",
        "iso8608",
        "csv:PATH",
    ] {
        let described = simulate
            .lines()
            // A kind's own line is its synopsis alone (the example list at the end names
            // kinds too, on lines with spaces).
            .filter(|l| l.trim_start().starts_with(kind) && !l.trim().contains(' '))
            .count();
        assert_eq!(
            described, 1,
            "{kind} is described {described} times: {simulate}"
        );
    }
    for says in ["t=", "x=", "default", "half-sine", "haversine"] {
        assert!(simulate.contains(says), "no {says:?}: {simulate}");
    }
}
