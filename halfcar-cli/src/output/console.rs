//! Where a run writes what is not a named file: its stdout and stderr, handed to the run as
//! writers. The binary gives the process's own ([`Console::process`]); [`crate::run_captured`]
//! gives buffers in memory, so that another program (the in-process fuzzer, the Python package)
//! runs the CLI without a process per run.

use std::io::{self, Write};

use super::file::Guarded;
use super::finish;
use crate::error::CliResult;

/// The streams of a run.
///
/// ```
/// use halfcar_cli::output::{Console, warn};
/// let (mut out, mut err) = (Vec::new(), Vec::new());
/// let mut con = Console::new(&mut out, &mut err, false);
/// warn(&mut con, "a test");
/// halfcar_cli::output::print(&mut con, "42\n").unwrap();
/// assert_eq!(err, b"halfcar: warning: a test\n");
/// assert_eq!(out, b"42\n");
/// ```
pub struct Console<'a> {
    stdout: &'a mut dyn Write,
    stderr: &'a mut dyn Write,
    terminal: bool,
}

impl<'a> Console<'a> {
    /// A console writing to `stdout` and `stderr`; `terminal` says whether a person watches
    /// stderr (progress bars are drawn only then).
    pub fn new(stdout: &'a mut dyn Write, stderr: &'a mut dyn Write, terminal: bool) -> Self {
        Console {
            stdout,
            stderr,
            terminal,
        }
    }

    /// Runs `f` with the process's stdout and stderr.
    pub fn process<R>(f: impl FnOnce(&mut Console<'_>) -> R) -> R {
        use std::io::IsTerminal;
        let (mut out, mut err) = (io::stdout(), io::stderr());
        let terminal = err.is_terminal();
        f(&mut Console::new(&mut out, &mut err, terminal))
    }

    /// Whether a person may be watching stderr: progress bars are drawn only then (never into
    /// a pipe, a file or memory).
    pub fn terminal(&self) -> bool {
        self.terminal
    }

    /// Writes to stdout through one buffer, flushed at the end; a signal stops the writing at
    /// its next write.
    pub(crate) fn write_stdout(
        &mut self,
        write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> CliResult {
        let mut out = io::BufWriter::new(Guarded(&mut *self.stdout));
        let result = write(&mut out).and_then(|()| out.flush());
        finish(result, "to stdout")
    }

    /// Writes `text` to stderr as it is; a closed stderr loses it silently.
    pub(crate) fn write_stderr(&mut self, text: &str) {
        let _ = self.stderr.write_all(text.as_bytes());
        let _ = self.stderr.flush();
    }
}
