//! One output file, written so that what was there is never damaged: what the path names now
//! decides how ([`Target`]).

use std::fs::{self, OpenOptions};
use std::io::{self, Seek, Write};
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};

use super::{finish, interrupt, umask};
use crate::error::{CliError, CliResult};

/// How an output path is written, from what it names when the write starts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// `-`, or a path that is this process's standard output (`/dev/stdout`, `/proc/self/fd/1`,
    /// or the file stdout was redirected to): written to stdout.
    Stdout,
    /// Not a regular file (a character device such as `/dev/null`, a FIFO, a socket): opened and
    /// written in place. Renaming a file over it would destroy the node (or, for a FIFO, leave its
    /// reader with nothing).
    InPlace(PathBuf),
    /// A regular file with other hard links: written whole into a temporary first, then copied
    /// into the file itself, so that every name of it sees the new contents (a rename would
    /// detach this name from the others). The copy is not atomic; a failed or interrupted run
    /// never gets that far, so the file is only touched once the new contents are complete.
    Shared(PathBuf),
    /// A regular file, or nothing yet: replaced atomically by a temporary in the same folder
    /// (fsync, rename) with `mode` (the old file's permission bits, else `0666 & !umask`). The
    /// path is resolved through symbolic links first: the target is replaced and a link stays a
    /// link.
    Replace {
        /// The file to replace (links resolved).
        path: PathBuf,
        /// Permission bits to give it.
        mode: u32,
    },
}

/// Whether `path` stands for stdout (`-`).
pub fn is_dash(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Device and inode of this process's stdout, if it has one.
fn stdout_id() -> Option<(u64, u64)> {
    use std::os::fd::AsFd;
    let fd = io::stdout().as_fd().try_clone_to_owned().ok()?;
    let m = fs::File::from(fd).metadata().ok()?;
    Some((m.dev(), m.ino()))
}

/// Follows a chain of symbolic links from `path` to the name it ends at, which need not exist
/// (a dangling link names the file to create). At most 40 links, as the kernel allows.
fn follow_links(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) => dir.join(to),
                    None => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

/// What writing `path` will do (see [`Target`]).
pub fn target(path: &Path) -> io::Result<Target> {
    if is_dash(path) {
        return Ok(Target::Stdout);
    }
    match fs::metadata(path) {
        Ok(m) => {
            if Some((m.dev(), m.ino())) == stdout_id() {
                return Ok(Target::Stdout);
            }
            let kind = m.file_type();
            if kind.is_file() {
                let real = fs::canonicalize(path)?;
                if m.nlink() > 1 {
                    Ok(Target::Shared(real))
                } else {
                    Ok(Target::Replace {
                        path: real,
                        mode: m.permissions().mode() & 0o777,
                    })
                }
            } else if kind.is_char_device()
                || kind.is_fifo()
                || kind.is_socket()
                || kind.is_block_device()
            {
                Ok(Target::InPlace(path.to_path_buf()))
            } else {
                Err(io::Error::new(
                    io::ErrorKind::IsADirectory,
                    "it is a folder",
                ))
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(Target::Replace {
            path: follow_links(path)?,
            mode: 0o666 & !umask(),
        }),
        Err(e) => Err(e),
    }
}

/// A writer that fails once SIGINT or SIGTERM has arrived, so that a stream (a CSV of millions
/// of rows) stops at its next write.
pub(super) struct Guarded<W>(pub W);

impl<W: Write> Write for Guarded<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if interrupt::interrupted() {
            return Err(io::Error::other("interrupted"));
        }
        self.0.write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.0.flush()
    }
}

/// Writes `path` as its [`Target`] says; `write` produces the bytes. A path that names a folder,
/// or nothing at all, is refused (exit 2) before anything is written.
///
/// Whatever fails (the run, the disk, a signal) leaves a regular file as it was and removes the
/// temporary.
pub fn write_atomic(
    con: &mut super::Console<'_>,
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> CliResult {
    let shown = path.display();
    if path.as_os_str().is_empty() || (!is_dash(path) && path.file_name().is_none()) {
        return Err(CliError::input(format!(
            "cannot write {shown}: allowed is a file name"
        )));
    }
    let fail = |e: io::Error| CliError::io(format!("cannot write {shown}"), e);
    let target = match target(path) {
        Err(e) if e.kind() == io::ErrorKind::IsADirectory => {
            return Err(CliError::input(format!(
                "cannot write {shown}: it is a folder: allowed is a file name"
            )));
        }
        other => other.map_err(fail)?,
    };
    match target {
        Target::Stdout => con.write_stdout(write),
        Target::InPlace(p) => {
            let file = OpenOptions::new().write(true).open(&p).map_err(fail)?;
            let mut out = io::BufWriter::new(Guarded(file));
            let result = write(&mut out).and_then(|()| out.flush());
            finish(result, &path.display().to_string())
        }
        Target::Shared(real) => {
            let (mut tmp, _registered) = staged(&real, write, path)?;
            let result = (|| {
                let mut file = OpenOptions::new().write(true).truncate(true).open(&real)?;
                tmp.as_file_mut().rewind()?;
                io::copy(tmp.as_file_mut(), &mut file)?;
                file.sync_all()
            })();
            result.map_err(fail)
        }
        Target::Replace { path: real, mode } => {
            let made = super::MadeDirs::create(parent_of(&real)).map_err(fail)?;
            let (tmp, _registered) = staged(&real, write, path)?;
            fs::set_permissions(tmp.path(), fs::Permissions::from_mode(mode)).map_err(fail)?;
            tmp.persist(&real).map_err(|e| fail(e.error))?;
            made.keep();
            Ok(())
        }
    }
}

/// The folder `real` is in (`.` for a bare name).
fn parent_of(real: &Path) -> &Path {
    match real.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// The complete new contents in a temporary beside `real` (fsynced), or the error that stopped
/// them; the temporary is removed on every error path (its destructor), and by the signal
/// handler while its [`interrupt::Registration`] lives (a second signal).
fn staged(
    real: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    shown: &Path,
) -> CliResult<(tempfile::NamedTempFile, interrupt::Registration)> {
    let fail = |e: io::Error| CliError::io(format!("cannot write {}", shown.display()), e);
    let dir = parent_of(real);
    let mut tmp = tempfile::Builder::new()
        .prefix(".halfcar-")
        .tempfile_in(dir)
        .map_err(fail)?;
    let registered = interrupt::Registration::new(tmp.path());
    let result = {
        let mut buf = io::BufWriter::new(Guarded(tmp.as_file_mut()));
        write(&mut buf).and_then(|()| buf.flush())
    };
    finish(result, &shown.display().to_string())?;
    tmp.as_file().sync_all().map_err(fail)?;
    // A signal during the fsync: the new file is complete, but the user asked to stop.
    interrupt::check()?;
    Ok((tmp, registered))
}
