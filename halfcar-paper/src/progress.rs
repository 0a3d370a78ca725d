//! How a caller follows the sweep (the long part of a reproduction) and stops it.

/// Told of the sweep's progress, and asked whether to go on. Shared by the sweep's threads.
///
/// ```
/// use std::sync::atomic::{AtomicU64, Ordering};
/// use halfcar_core::from_kmh;
/// use halfcar_paper::{Progress, Settings, compute_with};
/// struct Count(AtomicU64);
/// impl Progress for Count {
///     fn advance(&self, work: u64) {
///         self.0.fetch_add(work, Ordering::Relaxed);
///     }
/// }
/// let settings = Settings { sweep_speeds: vec![from_kmh(40.0), from_kmh(80.0)], ..Settings::default() };
/// let count = Count(AtomicU64::new(0));
/// compute_with(&settings, &count).unwrap();
/// assert_eq!(count.0.into_inner(), settings.sweep_work());
/// ```
pub trait Progress: Sync {
    /// `work` more units of the sweep are done (RK4 steps, see
    /// [`Settings::sweep_work`](crate::Settings::sweep_work)).
    fn advance(&self, work: u64) {
        let _ = work;
    }

    /// Whether to stop: the sweep's remaining runs are skipped and the computation returns
    /// [`PaperError::Stopped`](crate::PaperError::Stopped).
    fn stopped(&self) -> bool {
        false
    }
}

/// No progress shown, never stopped.
#[derive(Clone, Copy, Debug, Default)]
pub struct Silent;

impl Progress for Silent {}

/// Asks `inner` whether to stop but tells it nothing: for runs that are not part of the work
/// `inner` counts.
pub(crate) struct UnCounted<'a>(pub &'a dyn Progress);

impl Progress for UnCounted<'_> {
    fn stopped(&self) -> bool {
        self.0.stopped()
    }
}
