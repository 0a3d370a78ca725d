//! SIGINT and SIGTERM. The handler only sets a flag; every write and the long loops (the
//! integration through [`crate::progress::Counting`], the paper's sweep, the optimiser's
//! iterations) look at it, so an interrupted run stops at its next check and returns
//! [`CliError::Interrupted`]. Its temporary files and staging folders are removed on the way out
//! by their destructors, and `main` exits 130: what the user had is left as it was.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Once, OnceLock};

pub use crate::error::EXIT_INTERRUPTED;
use crate::error::{CliError, CliResult};

static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
static INSTALLED: Once = Once::new();

fn flag() -> &'static Arc<AtomicBool> {
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
}

/// Installs the handlers for SIGINT and SIGTERM (the first call does; later ones return at
/// once). A second signal while the first is being handled ends the process at once with 130:
/// the user insists, and a temporary may then stay behind.
///
/// Only the binary installs them: the library stays free of process-wide state for callers of
/// [`crate::run`] that handle signals their own way.
pub fn install() {
    INSTALLED.call_once(|| {
        for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // Order matters: the conditional shutdown sees the flag as it was before this
            // signal, so only a second one shuts down.
            let _ = signal_hook::flag::register_conditional_shutdown(
                signal,
                EXIT_INTERRUPTED,
                Arc::clone(flag()),
            );
            let _ = signal_hook::flag::register(signal, Arc::clone(flag()));
        }
    });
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
