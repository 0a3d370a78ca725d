//! Report folders (`--out DIR`): filled in a staging folder beside DIR and swapped in whole,
//! and only over a folder that halfcar wrote, an empty one, or any with `--force`.

use std::fs;
use std::io;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};

use super::paths::resolve;
use super::{interrupt, umask};
use crate::error::{CliError, CliResult};

/// The file that marks a folder as halfcar's own, so that a later run may replace it: it names
/// the command and version that wrote it. Remove it to keep a folder from being replaced.
pub const MARKER: &str = ".halfcar-output";

/// A report folder a command is to write.
#[derive(Clone, Copy, Debug)]
pub struct OutDir<'a> {
    /// The folder as given.
    pub path: &'a Path,
    /// The command writing it (for the marker), e.g. `modes`.
    pub command: &'static str,
    /// `--force`: replace a folder that halfcar did not write.
    pub force: bool,
}

impl<'a> OutDir<'a> {
    /// The folder `path` for `command`, with `--force` or not.
    pub fn new(path: &'a Path, command: &'static str, force: bool) -> Self {
        OutDir {
            path,
            command,
            force,
        }
    }

    /// Checks, before any work, that the folder may be written; returns it resolved (absolute,
    /// `..` and links resolved: a link to a folder has its target replaced and stays a link).
    ///
    /// Refused (exit 2): the current folder or any folder above it; a file; a folder that holds
    /// anything without the [`MARKER`] (unless `force`).
    pub fn check(&self) -> CliResult<PathBuf> {
        let shown = self.path.display();
        if self.path.as_os_str().is_empty() {
            return Err(CliError::input("--out: empty: allowed is a folder name"));
        }
        if super::file::is_dash(self.path) {
            return Err(CliError::input(
                "--out -: allowed is a folder name (stdout cannot hold a folder of files)",
            ));
        }
        let real = resolve(self.path);
        let here = std::env::current_dir()
            .and_then(fs::canonicalize)
            .map_err(|e| CliError::io(format!("cannot write {shown}: current folder"), e))?;
        if here.starts_with(&real) {
            return Err(CliError::input(format!(
                "--out {shown}: it is the current folder or one above it, which would be replaced: allowed is a folder elsewhere (e.g. --out report)"
            )));
        }
        match fs::metadata(&real) {
            Ok(m) if !m.is_dir() => Err(CliError::input(format!(
                "cannot write {shown}: it is a file: allowed is a folder"
            ))),
            Ok(_) => {
                let foreign = foreign_entries(&real)
                    .map_err(|e| CliError::io(format!("cannot write {shown}"), e))?;
                if foreign.is_empty() || self.force {
                    return Ok(real);
                }
                let count = foreign.len();
                let mut names: Vec<String> = foreign.into_iter().take(3).collect();
                if count > 3 {
                    names.push("...".into());
                }
                Err(CliError::input(format!(
                    "--out {shown}: holds {count} entr{} that halfcar did not write ({}) and no {MARKER} file: allowed is a new or empty folder or one halfcar wrote; name another folder, or add --force to replace it with everything in it",
                    if count == 1 { "y" } else { "ies" },
                    names.join(", ")
                )))
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(real),
            Err(e) => Err(CliError::io(format!("cannot write {shown}"), e)),
        }
    }

    /// Fills the folder: `fill` writes into a fresh staging folder beside it, which then takes
    /// its place (an old folder is moved aside and removed only once the new one is in place).
    /// A failed or interrupted run removes the staging folder and leaves the old folder as it
    /// was; a complete one leaves the new folder, with its [`MARKER`].
    pub fn replace(&self, fill: impl FnOnce(&Path) -> CliResult) -> CliResult {
        let dir = self.check()?;
        let fail = |e: io::Error| CliError::io(format!("cannot write {}", self.path.display()), e);
        let parent = dir.parent().unwrap_or(Path::new("/"));
        let made = super::MadeDirs::create(parent).map_err(fail)?;
        let mode = fs::metadata(&dir)
            .map(|m| m.permissions().mode() & 0o7777)
            .unwrap_or(0o777 & !umask());
        let staging = tempfile::Builder::new()
            .prefix(".halfcar-new-")
            .tempdir_in(parent)
            .map_err(fail)?;
        fill(staging.path())?;
        fs::write(
            staging.path().join(MARKER),
            format!(
                "Written by `halfcar {}` (halfcar {}). A later run replaces this folder as a whole; remove this file to keep it from being replaced.\n",
                self.command,
                env!("CARGO_PKG_VERSION")
            ),
        )
        .map_err(fail)?;
        fs::set_permissions(staging.path(), fs::Permissions::from_mode(mode)).map_err(fail)?;
        // The last moment to stop: from here on the swap runs to its end.
        interrupt::check()?;
        let staged = staging.keep();
        let mut aside = None;
        if dir.exists() {
            let old = tempfile::Builder::new()
                .prefix(".halfcar-old-")
                .tempdir_in(parent)
                .map_err(fail)?
                .keep();
            fs::remove_dir(&old).map_err(fail)?;
            if let Err(e) = fs::rename(&dir, &old) {
                let _ = fs::remove_dir_all(&staged);
                return Err(fail(e));
            }
            aside = Some(old);
        }
        if let Err(e) = fs::rename(&staged, &dir) {
            if let Some(old) = &aside {
                let _ = fs::rename(old, &dir);
            }
            let _ = fs::remove_dir_all(&staged);
            return Err(fail(e));
        }
        made.keep();
        if let Some(old) = aside {
            fs::remove_dir_all(&old).map_err(fail)?;
        }
        Ok(())
    }
}

/// The names in `dir` that halfcar did not write: none if it is empty or carries the marker.
fn foreign_entries(dir: &Path) -> io::Result<Vec<String>> {
    if fs::symlink_metadata(dir.join(MARKER)).is_ok_and(|m| m.is_file()) {
        return Ok(Vec::new());
    }
    let mut names: Vec<String> = fs::read_dir(dir)?
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<io::Result<_>>()?;
    names.sort();
    Ok(names)
}
