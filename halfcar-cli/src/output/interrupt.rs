//! SIGINT and SIGTERM. The handler only sets a flag; every write and the long loops (the
//! integration through [`crate::progress::Counting`], the paper's sweep, the optimiser's
//! iterations) look at it, so an interrupted run stops at its next check and returns
//! [`CliError::Interrupted`]. Its temporary files and staging folders are removed on the way out
//! by their destructors, and `main` exits 130: what the user had is left as it was.

use std::ptr;
use std::sync::atomic::{AtomicBool, AtomicPtr, Ordering};
use std::sync::{Arc, Once, OnceLock};

pub use crate::error::EXIT_INTERRUPTED;
use crate::error::{CliError, CliResult};

static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
static INSTALLED: Once = Once::new();

fn flag() -> &'static Arc<AtomicBool> {
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// Installs the handlers for SIGINT and SIGTERM (the first call does; later ones return at
/// once). A second signal while the first is being handled ends the process at once with 130,
/// after unlinking every temporary file still [`Registration`] holds: the user insists (or a
/// supervisor signals the whole process group, which delivers the signal twice), and nothing
/// may stay behind.
///
/// Only the binary installs them: the library stays free of process-wide state for callers of
/// [`crate::run`] that handle signals their own way.
pub fn install() {
    INSTALLED.call_once(|| {
        for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // Order matters: the shutdown sees the flag as it was before this signal, so only
            // a second one shuts down.
            let seen = Arc::clone(flag());
            // SAFETY: the action is async-signal-safe: atomic loads, unlink(2) on paths that
            // were made before they were published and are never freed, and _exit(2).
            let _ = unsafe {
                signal_hook::low_level::register(signal, move || {
                    if seen.load(Ordering::SeqCst) {
                        unlink_registered();
                        signal_hook::low_level::exit(EXIT_INTERRUPTED);
                    }
                })
            };
            let _ = signal_hook::flag::register(signal, Arc::clone(flag()));
        }
    });
}

/// The temporaries a second signal must remove: NUL-terminated paths, published by
/// [`Registration::new`] and withdrawn by its drop. A slot's path is leaked, never freed, so
/// the handler can read it whatever the other threads do (a few bytes per file written).
static TEMPORARIES: [AtomicPtr<libc::c_char>; SLOTS] =
    [const { AtomicPtr::new(ptr::null_mut()) }; SLOTS];

/// More temporaries than a run has at once (one per output file being written).
const SLOTS: usize = 64;

fn unlink_registered() {
    for slot in &TEMPORARIES {
        let path = slot.load(Ordering::SeqCst);
        if !path.is_null() {
            // SAFETY: a NUL-terminated string that is never freed (see TEMPORARIES).
            unsafe { libc::unlink(path) };
        }
    }
}

/// A temporary file the signal handler removes if a second signal ends the process before the
/// file is renamed into place or dropped; withdrawn when this is dropped. Every slot taken (more
/// than 64 files at once) leaves the file to its destructor alone, as before.
#[derive(Debug)]
pub struct Registration(Option<usize>);

impl Registration {
    /// Publishes `path` for the handler.
    pub fn new(path: &std::path::Path) -> Self {
        use std::os::unix::ffi::OsStrExt;
        let Ok(c) = std::ffi::CString::new(path.as_os_str().as_bytes()) else {
            return Registration(None);
        };
        let raw = c.into_raw();
        for (i, slot) in TEMPORARIES.iter().enumerate() {
            if slot
                .compare_exchange(ptr::null_mut(), raw, Ordering::SeqCst, Ordering::SeqCst)
                .is_ok()
            {
                return Registration(Some(i));
            }
        }
        // SAFETY: `raw` came from `into_raw` above and was published nowhere.
        drop(unsafe { std::ffi::CString::from_raw(raw) });
        Registration(None)
    }
}

impl Drop for Registration {
    fn drop(&mut self) {
        if let Some(i) = self.0 {
            // Withdrawn, and leaked: the handler may be reading it on another thread.
            TEMPORARIES[i].store(ptr::null_mut(), Ordering::SeqCst);
        }
    }
}

/// Whether SIGINT or SIGTERM has arrived.
pub fn interrupted() -> bool {
    FLAG.get().is_some_and(|f| f.load(Ordering::Relaxed))
}

/// `Err(CliError::Interrupted)` once a signal has arrived.
pub fn check() -> CliResult {
    if interrupted() {
        Err(CliError::Interrupted)
    } else {
        Ok(())
    }
}
