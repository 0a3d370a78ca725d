//! `-o FILE` and `--plot FILE` never destroy what the path named: a regular file is replaced
//! whole and keeps its permission bits, a symlink's target is replaced (the link stays a link), a
//! hard-linked file is rewritten for all its names, and anything else (a FIFO, a character
//! device, `/dev/stdout`) is written in place. `-` is stdout.

use std::ffi::CString;
use std::fs;
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::Path;
use std::process::{Command, Stdio};

use crate::support::{debris, halfcar_bin, halfcar_in};

/// A short run whose output is small and known: the metrics table of a 2 s run.
const SUMMARY: &[&str] = &[
    "simulate",
    "--vehicle",
    "4x4",
    "--t-end",
    "2",
    "--format",
    "summary",
];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    SUMMARY.iter().chain(extra).copied().collect()
}

#[track_caller]
fn ok_in(dir: &Path, args: &[&str]) -> Vec<u8> {
    let out = halfcar_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// What the summary says, to compare outputs written different ways.
fn expected() -> Vec<u8> {
    ok_in(Path::new("."), SUMMARY)
}

#[test]
fn a_regular_file_is_replaced_and_keeps_its_mode() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let f = d.join("run.txt");
    fs::write(&f, "old\n").unwrap();
    fs::set_permissions(&f, fs::Permissions::from_mode(0o600)).unwrap();
    ok_in(d, &with(&["-o", "run.txt"]));
    assert_eq!(fs::read(&f).unwrap(), expected());
    let mode = fs::metadata(&f).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600, "mode {mode:o}");
    assert!(debris(d).is_empty(), "{:?}", debris(d));
}

#[test]
fn a_symlink_stays_a_link_and_its_target_is_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("data")).unwrap();
    fs::write(d.join("data/real.txt"), "old\n").unwrap();
    fs::set_permissions(d.join("data/real.txt"), fs::Permissions::from_mode(0o640)).unwrap();
    std::os::unix::fs::symlink("data/real.txt", d.join("link.txt")).unwrap();
    ok_in(d, &with(&["-o", "link.txt"]));
    let link = fs::symlink_metadata(d.join("link.txt")).unwrap();
    assert!(link.file_type().is_symlink(), "the link is still a link");
    assert_eq!(fs::read(d.join("data/real.txt")).unwrap(), expected());
    assert_eq!(
        fs::metadata(d.join("data/real.txt"))
            .unwrap()
            .permissions()
            .mode()
            & 0o777,
        0o640
    );
    assert!(debris(d).is_empty() && debris(&d.join("data")).is_empty());
    // A dangling link names the file to create; it stays a link too.
    std::os::unix::fs::symlink("data/new.txt", d.join("dangling.txt")).unwrap();
    ok_in(d, &with(&["-o", "dangling.txt"]));
    assert!(
        fs::symlink_metadata(d.join("dangling.txt"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(fs::read(d.join("data/new.txt")).unwrap(), expected());
}

/// Hard links: every name sees the new contents (the file is rewritten in place once the new
/// contents are complete), rather than this name being detached from the others.
#[test]
fn a_hard_linked_file_is_rewritten_for_all_its_names() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("a.txt"), "old\n").unwrap();
    fs::hard_link(d.join("a.txt"), d.join("b.txt")).unwrap();
    ok_in(d, &with(&["-o", "a.txt"]));
    assert_eq!(fs::read(d.join("b.txt")).unwrap(), expected());
    assert_eq!(fs::metadata(d.join("a.txt")).unwrap().nlink(), 2);
    assert!(debris(d).is_empty());
}

fn mkfifo(path: &Path) {
    let c = CString::new(path.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0, "mkfifo");
}

#[test]
fn a_fifo_is_written_in_place_for_its_reader() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let fifo = d.join("pipe");
    mkfifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            let mut s = Vec::new();
            fs::File::open(&fifo).unwrap().read_to_end(&mut s).unwrap();
            s
        })
    };
    ok_in(d, &with(&["-o", "pipe"]));
    assert_eq!(reader.join().unwrap(), expected());
    assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
    assert!(debris(d).is_empty());
}

/// A character device made for the test (major 1, minor 3: what /dev/null is), so that the
/// system's own is never at stake; only root may make one, elsewhere the test has nothing to do.
#[test]
fn a_device_node_is_written_in_place() {
    // SAFETY: no arguments, no side effects.
    if unsafe { libc::geteuid() } != 0 {
        eprintln!("skipped: making a device node needs root");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let node = d.join("null");
    let c = CString::new(node.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: a valid path; makedev(1, 3) is the null device.
    let made = unsafe { libc::mknod(c.as_ptr(), libc::S_IFCHR | 0o666, libc::makedev(1, 3)) };
    if made != 0 {
        eprintln!("skipped: mknod refused here (a container without CAP_MKNOD)");
        return;
    }
    ok_in(d, &with(&["-o", "null"]));
    ok_in(d, &with(&["--plot", "null", "-o", "null"]));
    let m = fs::symlink_metadata(&node).unwrap();
    assert!(m.file_type().is_char_device(), "still a device");
    assert_eq!(m.rdev(), libc::makedev(1, 3));
    assert!(debris(d).is_empty());
}

#[test]
fn dash_and_dev_stdout_are_stdout() {
    let want = expected();
    assert_eq!(ok_in(Path::new("."), &with(&["-o", "-"])), want);
    assert_eq!(ok_in(Path::new("."), &with(&["-o", "/dev/stdout"])), want);
    // Stdout redirected to a file: /dev/stdout is that file, written through stdout.
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("redirected.txt");
    let status = Command::new(halfcar_bin())
        .args(with(&["-o", "/dev/stdout"]))
        .stdout(Stdio::from(fs::File::create(&f).unwrap()))
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(fs::read(&f).unwrap(), want);
    // A plot on stdout beside a file output.
    let svg = ok_in(
        dir.path(),
        &["simulate", "--t-end", "1", "-o", "run.csv", "--plot", "-"],
    );
    assert!(String::from_utf8_lossy(&svg).contains("<svg"));
    // The frf CSV the same way.
    let csv = ok_in(dir.path(), &["frf", "--points", "3", "-o", "-"]);
    assert!(csv.starts_with(b"f_hz,"));
}
