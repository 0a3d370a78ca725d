//! How an integrator's loop ends before its last sample: the observer needs no more of them, or
//! something failed. Private to the crate: [`simulate`](crate::simulate) and
//! [`simulate_lanes`](crate::batch::simulate_lanes) turn `Done` into `Ok`, so the public
//! [`SimError`] holds only real errors and a caller's exhaustive match sees nothing else.

use crate::error::SimError;

/// Why a loop stopped early.
#[derive(Debug)]
pub(crate) enum Stop {
    /// The observer said [`done`](crate::Observer::done): not an error.
    Done,
    /// The run failed.
    Failed(SimError),
}

impl From<SimError> for Stop {
    fn from(e: SimError) -> Self {
        Stop::Failed(e)
    }
}

/// What a run means to its caller: stopping on the observer's word is success.
pub(crate) fn outcome(run: Result<(), Stop>) -> Result<(), SimError> {
    match run {
        Ok(()) | Err(Stop::Done) => Ok(()),
        Err(Stop::Failed(e)) => Err(e),
    }
}
