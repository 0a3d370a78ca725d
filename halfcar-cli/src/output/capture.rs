//! Stdout and stderr held in memory instead of written, on one thread: what lets the CLI run
//! inside another program ([`crate::run_captured`]), such as the in-process fuzzer, which drives
//! thousands of argument lists without a process for each.
//!
//! Only the thread that asked captures; output files (`-o`, `--out`) are written as ever.

use std::cell::RefCell;
use std::io::{self, Write};

/// What a run wrote to stdout and stderr.
///
/// ```
/// use halfcar_cli::output::capture;
/// let (value, streams) = capture::streams(|| {
///     halfcar_cli::output::warn("a test");
///     42
/// });
/// assert_eq!(value, 42);
/// assert_eq!(streams.stderr, b"halfcar: warning: a test\n");
/// assert!(streams.stdout.is_empty());
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Streams {
    /// Bytes written to stdout.
    pub stdout: Vec<u8>,
    /// Bytes written to stderr.
    pub stderr: Vec<u8>,
}

thread_local! {
    static CAPTURE: RefCell<Option<Streams>> = const { RefCell::new(None) };
}

/// Runs `f` with this thread's stdout and stderr captured, and returns its value with what it
/// wrote. Captures nest: the inner one takes what is written while it runs.
pub fn streams<R>(f: impl FnOnce() -> R) -> (R, Streams) {
    let outer = CAPTURE.with(|c| c.replace(Some(Streams::default())));
    // Restored on unwinding too, so that a panic caught above leaves no capture behind.
    struct Restore(Option<Option<Streams>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            if let Some(outer) = self.0.take() {
                CAPTURE.with(|c| c.replace(outer));
            }
        }
    }
    let mut restore = Restore(Some(outer));
    let value = f();
    let outer = restore.0.take().unwrap_or_default();
    let taken = CAPTURE.with(|c| c.replace(outer)).unwrap_or_default();
    (value, taken)
}

/// Whether this thread is capturing.
pub fn active() -> bool {
    CAPTURE.with(|c| c.borrow().is_some())
}

/// Runs `write` into this thread's capture (dropped if there is none: ask [`active`] first).
pub(crate) fn stdout(write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> io::Result<()> {
    let mut buf = Vec::new();
    let result = write(&mut buf);
    CAPTURE.with(|c| {
        if let Some(s) = c.borrow_mut().as_mut() {
            s.stdout.extend_from_slice(&buf);
        }
    });
    result
}

/// Appends `text` to the captured stderr; false if this thread is not capturing.
pub(crate) fn stderr(text: &str) -> bool {
    CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(s) => {
            s.stderr.extend_from_slice(text.as_bytes());
            true
        }
        None => false,
    })
}
