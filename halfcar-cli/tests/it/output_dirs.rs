//! `--out DIR` never deletes what halfcar did not write: a report folder carries the
//! `.halfcar-output` marker; an existing folder is replaced only if it has the marker or is
//! empty, or with `--force`; the current folder and those above it are never replaced.

use std::fs;
use std::os::unix::fs::PermissionsExt;
use std::path::Path;

use crate::support::{debris, halfcar_in};

const MARKER: &str = ".halfcar-output";

#[track_caller]
fn ok_in(dir: &Path, args: &[&str]) {
    let out = halfcar_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

#[track_caller]
fn refused_in(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = halfcar_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: no {n:?} in {err}");
    }
    err
}

/// A folder `thesis` with a file and a subfolder that halfcar never wrote.
fn thesis(d: &Path) {
    fs::create_dir_all(d.join("thesis/figures")).unwrap();
    fs::write(d.join("thesis/chapter1.tex"), "my work\n").unwrap();
    fs::write(d.join("thesis/figures/a.svg"), "<svg/>\n").unwrap();
}

fn intact(d: &Path) {
    assert_eq!(
        fs::read_to_string(d.join("thesis/chapter1.tex")).unwrap(),
        "my work\n"
    );
    assert!(d.join("thesis/figures/a.svg").exists());
    assert!(!d.join("thesis").join(MARKER).exists());
}

#[test]
fn a_foreign_folder_is_refused_for_every_command_with_out() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    thesis(d);
    for args in [
        &["modes", "--out", "thesis"][..],
        &["paper", "--out", "thesis", "--no-png"],
        &["ride", "--road", "step", "--out", "thesis"],
        &["ride-limit", "--out", "thesis"],
        &["optimise", "--out", "thesis"],
    ] {
        let err = refused_in(
            d,
            args,
            &["--out thesis", "chapter1.tex", "figures", "--force"],
        );
        assert!(err.contains("2 entries"), "{err}");
        intact(d);
    }
    assert!(debris(d).is_empty(), "{:?}", debris(d));
}

#[test]
fn force_replaces_a_foreign_folder_and_marks_it() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    thesis(d);
    ok_in(d, &["modes", "--out", "thesis", "--force"]);
    assert!(!d.join("thesis/chapter1.tex").exists());
    assert!(d.join("thesis/report.md").exists());
    let marker = fs::read_to_string(d.join("thesis").join(MARKER)).unwrap();
    assert!(marker.contains("halfcar modes"), "{marker}");
    // Marked now: the next run replaces it without --force, keeping its mode.
    fs::set_permissions(d.join("thesis"), fs::Permissions::from_mode(0o750)).unwrap();
    fs::write(d.join("thesis/stale.txt"), "old").unwrap();
    ok_in(d, &["modes", "--out", "thesis", "--format", "json"]);
    assert!(!d.join("thesis/stale.txt").exists());
    assert!(d.join("thesis/report.json").exists());
    let mode = fs::metadata(d.join("thesis")).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o750, "{mode:o}");
    assert!(debris(d).is_empty(), "{:?}", debris(d));
}

#[test]
fn an_empty_folder_is_taken_and_a_link_to_one_stays_a_link() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("empty")).unwrap();
    ok_in(d, &["modes", "--out", "empty"]);
    assert!(d.join("empty/report.md").exists() && d.join("empty").join(MARKER).exists());
    std::os::unix::fs::symlink("empty", d.join("link")).unwrap();
    ok_in(d, &["modes", "--out", "link", "--format", "json"]);
    assert!(
        fs::symlink_metadata(d.join("link"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(d.join("empty/report.json").exists());
    // A link to a foreign folder is refused like the folder.
    thesis(d);
    std::os::unix::fs::symlink("thesis", d.join("to-thesis")).unwrap();
    refused_in(d, &["modes", "--out", "to-thesis"], &["--force"]);
    intact(d);
}

#[test]
fn the_current_folder_and_those_above_it_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let w = d.join("w");
    fs::create_dir(&w).unwrap();
    fs::write(w.join("notes.txt"), "mine\n").unwrap();
    fs::write(w.join(MARKER), "even marked\n").unwrap();
    std::os::unix::fs::symlink(".", w.join("self")).unwrap();
    for out in [
        ".",
        "..",
        "../w",
        "./sub/../..",
        "self",
        "/",
        d.to_str().unwrap(),
    ] {
        for command in ["paper", "modes"] {
            refused_in(
                &w,
                &[command, "--out", out, "--force"],
                &[&format!("--out {out}"), "current folder"],
            );
        }
    }
    refused_in(&w, &["modes", "--out", "-"], &["--out -", "folder name"]);
    assert_eq!(fs::read_to_string(w.join("notes.txt")).unwrap(), "mine\n");
    assert!(debris(d).is_empty() && debris(&w).is_empty());
}
