//! Which files a command reads and writes are the same file: an output over an input would
//! destroy the input, two outputs into one file would lose the first, and a report folder that
//! holds an input would delete it when replaced. All are refused before the run (exit 2).

use std::fs;
use std::os::unix::fs::MetadataExt;
use std::path::{Component, Path, PathBuf};

use super::file::is_dash;
use crate::error::{CliError, CliResult};

/// `path` made absolute with `..` and symbolic links resolved as far as it exists; the part that
/// does not exist yet (which has no links) is applied as written.
pub fn resolve(path: &Path) -> PathBuf {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .unwrap_or_else(|_| PathBuf::from("/"))
            .join(path)
    };
    let parts: Vec<Component> = abs.components().collect();
    for k in (1..=parts.len()).rev() {
        let head: PathBuf = parts[..k].iter().collect();
        if let Ok(mut out) = fs::canonicalize(&head) {
            for c in &parts[k..] {
                match c {
                    Component::ParentDir => {
                        out.pop();
                    }
                    Component::CurDir => {}
                    other => out.push(other),
                }
            }
            return out;
        }
    }
    abs
}

/// What a path names, for comparing: stdout, an existing file (device and inode, links
/// followed) or a path not there yet (resolved).
#[derive(Clone, Debug, PartialEq, Eq)]
enum Identity {
    Stdout,
    /// Device, inode, and whether it is a regular file.
    Inode(u64, u64, bool),
    Path(PathBuf),
}

fn identity(path: &Path) -> Identity {
    if is_dash(path) {
        return Identity::Stdout;
    }
    match fs::metadata(path) {
        Ok(m) => Identity::Inode(m.dev(), m.ino(), m.file_type().is_file()),
        Err(_) => Identity::Path(resolve(path)),
    }
}

/// Whether two outputs into `id` clash: several outputs into one device (`/dev/null`) or FIFO
/// are the user's business; into one regular file, one path or stdout they are not.
fn exclusive(id: &Identity) -> bool {
    match id {
        Identity::Inode(_, _, regular) => *regular,
        _ => true,
    }
}

/// A flag and the path it names, as the messages show it.
fn named(flag: &str, path: &Path) -> String {
    if is_dash(path) && flag != "--output" {
        format!("{flag} -")
    } else if is_dash(path) {
        format!("{flag} (stdout)")
    } else if flag == "--road" {
        format!("--road csv:{}", path.display())
    } else {
        format!("{flag} {}", path.display())
    }
}

/// Refuses (exit 2, naming both flags): an output that is the same file as an input (same
/// device and inode once links are followed); two outputs that are the same regular file, path
/// or stdout; and a report folder (`out_dir`, replaced as a whole) that is or holds an input.
/// `inputs` and `outputs` pair each flag with its path; `-` is stdout.
pub fn check_apart(
    inputs: &[(&str, &Path)],
    outputs: &[(&str, &Path)],
    out_dir: Option<(&str, &Path)>,
) -> CliResult {
    let ins: Vec<Identity> = inputs.iter().map(|(_, p)| identity(p)).collect();
    let outs: Vec<Identity> = outputs.iter().map(|(_, p)| identity(p)).collect();
    for (k, (oflag, opath)) in outputs.iter().enumerate() {
        for (j, (iflag, ipath)) in inputs.iter().enumerate() {
            if matches!(outs[k], Identity::Inode(..)) && outs[k] == ins[j] {
                return Err(CliError::input(format!(
                    "{} is the same file as {}: allowed is an output that is not an input",
                    named(oflag, opath),
                    named(iflag, ipath)
                )));
            }
        }
        for (j, (flag, path)) in outputs.iter().enumerate().take(k) {
            if outs[j] == outs[k] && exclusive(&outs[k]) {
                return Err(CliError::input(format!(
                    "{} is the same file as {}: allowed is a separate file for each output",
                    named(oflag, opath),
                    named(flag, path)
                )));
            }
        }
    }
    if let Some((dflag, dir)) = out_dir {
        let d = resolve(dir);
        for (flag, path) in inputs {
            if !is_dash(path) && resolve(path).starts_with(&d) {
                return Err(CliError::input(format!(
                    "{} is inside {dflag} {}, which is replaced as a whole: allowed is an input outside the output folder",
                    named(flag, path),
                    dir.display()
                )));
            }
        }
    }
    Ok(())
}
