//! Every byte the CLI writes goes through here, so that nothing the user had is destroyed:
//!
//! - a file output ([`write_atomic`], [`emit`]): a regular file is replaced atomically and keeps
//!   its permission bits, a symbolic link's target is replaced (the link stays), anything else
//!   (a device, a FIFO, `/dev/stdout`) is written in place, `-` is stdout ([`file::Target`]);
//! - a report folder ([`OutDir`]): replaced as a whole, and only if halfcar wrote it (its
//!   [`MARKER`] file), it is empty, or `--force` says so; never the current folder or one above;
//! - an output that is an input, or two outputs that are one file, are refused before the run
//!   ([`paths::check_apart`]);
//! - SIGINT/SIGTERM stop the run at its next check and remove its temporaries ([`interrupt`]);
//! - a closed stdout (`| head`) is [`CliError::ClosedPipe`] (exit 0, silent) and a full disk an
//!   I/O error (exit 1, one line), for every command the same way ([`finish`]); where other
//!   outputs follow (`--plot`), the closed pipe waits until they are written
//!   ([`defer_closed_pipe`]).

pub mod console;
pub mod dir;
pub mod file;
pub mod interrupt;
pub mod paths;

use std::io::{self, Write};
use std::path::Path;

use crate::error::{CliError, CliResult};

pub use console::Console;
pub use dir::{MARKER, OutDir};
pub use file::{Target, write_atomic};
pub use paths::check_apart;

/// Writes one CSV record of numbers, each as [`halfcar_core::error::Num`] writes every number
/// (plain decimals from 1e-3 to 1e6, exponent form outside, always the shortest text that reads
/// back as the same `f64`, and never `-0`); `buf` is scratch space kept between rows, so that a
/// long run formats without allocating.
///
/// ```
/// let mut out = csv::Writer::from_writer(Vec::new());
/// let mut buf = String::new();
/// halfcar_cli::output::csv_numbers(&mut out, &[0.1, 2.5e-4, -0.0, 125000.0], &mut buf).unwrap();
/// let text = String::from_utf8(out.into_inner().unwrap()).unwrap();
/// assert_eq!(text, "0.1,2.5e-4,0,125000\n");
/// ```
pub fn csv_numbers<W: Write>(
    out: &mut csv::Writer<W>,
    row: &[f64],
    buf: &mut String,
) -> csv::Result<()> {
    use std::fmt::Write as _;
    for v in row {
        buf.clear();
        // + 0.0: -0.0 reads as a sign where there is none.
        let _ = write!(buf, "{}", halfcar_core::error::Num(*v + 0.0));
        out.write_field(buf.as_bytes())?;
    }
    out.write_record(None::<&[u8]>)
}

/// Writes the JSON object `doc` as `serde_json::to_writer_pretty` writes it, and a newline,
/// with `value` serialized straight into `w` in place of `doc`'s entry `key` (which holds a
/// placeholder, so that the entries keep their order): the bulk of a document (every sample)
/// is written from where it is kept, never copied into a `serde_json::Value` first, which
/// takes four times its bytes and more. The text is the same byte for byte as that of `doc`
/// with `value` put in at `key`.
///
/// ```
/// let doc = serde_json::json!({"a": 1, "samples": null, "z": "end"});
/// let big = vec![0.5, -0.0, f64::NAN];
/// let mut out = Vec::new();
/// halfcar_cli::output::write_json_with(&mut out, &doc, "samples", &big).unwrap();
/// let mut whole = doc.clone();
/// whole["samples"] = serde_json::to_value(&big).unwrap();
/// assert_eq!(out, format!("{}\n", serde_json::to_string_pretty(&whole).unwrap()).into_bytes());
/// ```
pub fn write_json_with<T: serde::Serialize + ?Sized>(
    w: &mut dyn Write,
    doc: &serde_json::Value,
    key: &str,
    value: &T,
) -> io::Result<()> {
    struct Spliced<'a, T: ?Sized> {
        doc: &'a serde_json::Value,
        key: &'a str,
        value: &'a T,
    }
    impl<T: serde::Serialize + ?Sized> serde::Serialize for Spliced<'_, T> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            use serde::ser::SerializeMap;
            let Some(entries) = self.doc.as_object() else {
                return self.doc.serialize(s);
            };
            // As `Value::Object` serializes itself: its length, then its entries in order.
            let mut map = s.serialize_map(Some(entries.len()))?;
            for (k, v) in entries {
                if k == self.key {
                    map.serialize_entry(k, self.value)?;
                } else {
                    map.serialize_entry(k, v)?;
                }
            }
            map.end()
        }
    }
    serde_json::to_writer_pretty(&mut *w, &Spliced { doc, key, value })?;
    writeln!(w)
}

/// Writes `bytes` to `path` (see [`write_atomic`]).
pub fn write_file(con: &mut Console<'_>, path: &Path, bytes: &[u8]) -> CliResult {
    write_atomic(con, path, |w| w.write_all(bytes))
}

/// Sends output to `path` (see [`write_atomic`]), or to stdout when there is none.
pub fn emit(
    con: &mut Console<'_>,
    path: Option<&Path>,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> CliResult {
    match path {
        Some(p) => write_atomic(con, p, write),
        None => con.write_stdout(write),
    }
}

/// Prints `text` on stdout.
pub fn print(con: &mut Console<'_>, text: &str) -> CliResult {
    con.write_stdout(|w| w.write_all(text.as_bytes()))
}

/// Says `text` on stderr as one line, `halfcar: warning: text`: the run goes on and its result
/// stands. A closed stderr loses the line silently (not `eprintln!`, which would panic).
pub fn warn(con: &mut Console<'_>, text: impl std::fmt::Display) {
    say(con, &format!("halfcar: warning: {text}\n"));
}

/// Writes `text` to stderr as it is; a closed stderr loses it silently.
pub fn say(con: &mut Console<'_>, text: &str) {
    con.write_stderr(text);
}

/// The one place a write's outcome becomes the command's: a signal is
/// [`CliError::Interrupted`] whatever the write said, a closed pipe is
/// [`CliError::ClosedPipe`] (the reader has what it wanted), any other error is "cannot write
/// `what`" (exit 1).
pub fn finish(result: io::Result<()>, what: &str) -> CliResult {
    interrupt::check()?;
    match result {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Err(CliError::ClosedPipe),
        Err(e) => Err(CliError::io(format!("cannot write {what}"), e)),
    }
}

/// The outcome of a write to stdout that other outputs follow (`simulate --plot run.svg | head
/// -1`): the reader that closed the pipe has what it wanted, but the plot must still be written,
/// so the closed pipe waits in [`Deferred::finish`] until after them, and `main` then exits 0.
/// Every other failure, and a closed pipe during an interrupt, returns at once.
///
/// ```
/// use halfcar_cli::{CliError, output::defer_closed_pipe};
/// let later = defer_closed_pipe(Err(CliError::ClosedPipe)).unwrap();
/// // ... the other outputs are written here ...
/// assert!(matches!(later.finish(), Err(CliError::ClosedPipe)));
/// assert!(defer_closed_pipe(Ok(())).unwrap().finish().is_ok());
/// assert!(defer_closed_pipe(Err(CliError::input("--speed = 0"))).is_err());
/// ```
pub fn defer_closed_pipe(result: CliResult) -> CliResult<Deferred> {
    match result {
        Err(CliError::ClosedPipe) if !interrupt::interrupted() => Ok(Deferred { closed: true }),
        other => other.map(|()| Deferred { closed: false }),
    }
}

/// A closed stdout held back by [`defer_closed_pipe`] until the run's other outputs are written
/// (`Default`: nothing held).
#[must_use = "finish() reports the closed pipe once the other outputs are written"]
#[derive(Debug, Default)]
pub struct Deferred {
    closed: bool,
}

impl Deferred {
    /// The held outcome: [`CliError::ClosedPipe`] if the reader closed stdout, else `Ok`.
    pub fn finish(self) -> CliResult {
        if self.closed {
            Err(CliError::ClosedPipe)
        } else {
            Ok(())
        }
    }
}

/// The process's file-creation mask, read without changing it (from /proc; the usual 022 where
/// there is none).
fn umask() -> u32 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Umask:"))
                .and_then(|v| u32::from_str_radix(v.trim(), 8).ok())
        })
        .unwrap_or(0o022)
}

/// The folders made for an output that did not exist (`-o new/a/b/out.csv`): removed again,
/// deepest first and each only if still empty, unless [`MadeDirs::keep`] says the output is in
/// place, so a run that fails or is interrupted leaves no empty folders behind.
pub(crate) struct MadeDirs(Vec<std::path::PathBuf>);

impl MadeDirs {
    /// Makes `dir` and whatever of its ancestors is missing.
    pub(crate) fn create(dir: &Path) -> io::Result<MadeDirs> {
        let mut missing = Vec::new();
        let mut d = dir;
        while !d.as_os_str().is_empty() && std::fs::symlink_metadata(d).is_err() {
            missing.push(d.to_path_buf());
            match d.parent() {
                Some(p) => d = p,
                None => break,
            }
        }
        let mut made = MadeDirs(Vec::new());
        for m in missing.into_iter().rev() {
            match std::fs::create_dir(&m) {
                Ok(()) => made.0.push(m),
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {}
                Err(e) => return Err(e),
            }
        }
        Ok(made)
    }

    /// The output is in place: its folders stay.
    pub(crate) fn keep(mut self) {
        self.0.clear();
    }
}

impl Drop for MadeDirs {
    fn drop(&mut self) {
        for d in self.0.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }
}
