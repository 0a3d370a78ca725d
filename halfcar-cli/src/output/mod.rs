//! Writing results so that nothing is lost: files appear whole or not at all (temporary file in
//! the same folder, then rename), and a closed stdout (`| head`) ends the run quietly.

use std::io::{self, Write};
use std::path::Path;

use crate::error::{CliError, CliResult};

/// Writes `path` atomically: the bytes go to a temporary file beside it, which is renamed over
/// `path` only once complete, so a reader sees the old file or the new one, never half of one.
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> CliResult {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let fail = |e: io::Error| CliError::Io(format!("cannot write {}: {e}", path.display()));
    if path.is_dir() || path.file_name().is_none() {
        return Err(CliError::input(format!(
            "cannot write {}: it is a folder: allowed is a file name",
            path.display()
        )));
    }
    std::fs::create_dir_all(dir).map_err(fail)?;
    let mut tmp = tempfile::Builder::new()
        .prefix(".halfcar-")
        .tempfile_in(dir)
        .map_err(fail)?;
    {
        let mut buf = io::BufWriter::new(tmp.as_file_mut());
        write(&mut buf).map_err(fail)?;
        buf.flush().map_err(fail)?;
    }
    tmp.as_file().sync_all().map_err(fail)?;
    // Temporary files are private (0600); the result is an ordinary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = 0o666 & !umask();
        std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(mode))
            .map_err(fail)?;
    }
    tmp.persist(path).map_err(|e| fail(e.error))?;
    Ok(())
}

/// Writes `bytes` to `path` atomically.
pub fn write_file(path: &Path, bytes: &[u8]) -> CliResult {
    write_atomic(path, |w| w.write_all(bytes))
}

/// Sends output to `path` atomically, or to stdout when there is none. A broken pipe on stdout
/// is not an error: the reader has what it wanted.
pub fn emit(
    path: Option<&Path>,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> CliResult {
    match path {
        Some(p) => write_atomic(p, write),
        None => {
            let stdout = io::stdout();
            let mut out = io::BufWriter::new(stdout.lock());
            match write(&mut out).and_then(|_| out.flush()) {
                Err(e) if e.kind() == io::ErrorKind::BrokenPipe => std::process::exit(0),
                other => other.map_err(|e| CliError::Io(format!("cannot write to stdout: {e}"))),
            }
        }
    }
}

/// Fills a report folder atomically: `fill` writes into a fresh temporary folder beside `dir`,
/// which then takes the place of `dir` (an old `dir` is moved aside and removed only after the
/// new one is in place). An interrupted run leaves the old folder, or none, never half of one.
pub fn replace_dir(dir: &Path, fill: impl FnOnce(&Path) -> CliResult) -> CliResult {
    let parent = match dir.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let fail = |e: io::Error| CliError::Io(format!("cannot write {}: {e}", dir.display()));
    // `.`, `..` or `/` cannot be replaced; a file in the way would be moved aside for a folder.
    if dir.file_name().is_none() {
        return Err(CliError::input(format!(
            "cannot write {}: allowed is a folder name (not `.`, `..` or `/`)",
            dir.display()
        )));
    }
    if dir.exists() && !dir.is_dir() {
        return Err(CliError::input(format!(
            "cannot write {}: it is a file: allowed is a folder",
            dir.display()
        )));
    }
    std::fs::create_dir_all(parent).map_err(fail)?;
    let staging = tempfile::Builder::new()
        .prefix(".halfcar-new-")
        .tempdir_in(parent)
        .map_err(fail)?;
    fill(staging.path())?;
    let staged = staging.keep();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = 0o777 & !umask();
        std::fs::set_permissions(&staged, std::fs::Permissions::from_mode(mode)).map_err(fail)?;
    }
    let mut aside = None;
    if dir.exists() {
        let old = tempfile::Builder::new()
            .prefix(".halfcar-old-")
            .tempdir_in(parent)
            .map_err(fail)?
            .keep();
        std::fs::remove_dir(&old).map_err(fail)?;
        std::fs::rename(dir, &old).map_err(fail)?;
        aside = Some(old);
    }
    if let Err(e) = std::fs::rename(&staged, dir) {
        if let Some(old) = &aside {
            let _ = std::fs::rename(old, dir);
        }
        let _ = std::fs::remove_dir_all(&staged);
        return Err(fail(e));
    }
    if let Some(old) = aside {
        std::fs::remove_dir_all(&old).map_err(fail)?;
    }
    Ok(())
}

/// The process's file-creation mask, read without changing it for long.
#[cfg(unix)]
fn umask() -> u32 {
    // Without libc: read it from /proc, falling back to the usual 022.
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Umask:"))
                .and_then(|v| u32::from_str_radix(v.trim(), 8).ok())
        })
        .unwrap_or(0o022)
}
