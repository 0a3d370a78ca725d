//! Progress bars for long runs: on stderr, and silent when stderr is not a terminal (CI, pipes).

use crate::output::Console;
use halfcar_core::{Observer, Sample};
use indicatif::{ProgressBar, ProgressStyle};

/// A bar of `len` units with a message, hidden when stderr is not a terminal. Its time estimate
/// appears only once a tenth of the work is done (see [`advance`]): before that the rate is
/// mostly start-up and the estimate is far off.
pub fn bar(con: &Console<'_>, len: u64, message: &str) -> ProgressBar {
    if !con.terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len);
    bar.set_style(style("{msg} [{bar:40}] {pos}/{len}"));
    bar.set_message(message.to_string());
    bar
}

fn style(template: &str) -> ProgressStyle {
    ProgressStyle::with_template(template)
        .expect("valid template")
        .progress_chars("=> ")
}

/// Adds `n` units of work to `bar`; from a tenth of its length on, the bar shows its estimate of
/// the time left. Safe from several threads (the switch is idempotent; the prefix, which the
/// template does not show, records it).
///
/// ```
/// let bar = indicatif::ProgressBar::hidden();
/// bar.set_length(100);
/// halfcar_cli::progress::advance(&bar, 5);
/// assert!(bar.prefix().is_empty());
/// halfcar_cli::progress::advance(&bar, 5);
/// assert_eq!(bar.prefix(), "eta");
/// ```
pub fn advance(bar: &ProgressBar, n: u64) {
    bar.inc(n);
    let len = bar.length().unwrap_or(0);
    if len > 0 && bar.position().saturating_mul(10) >= len && bar.prefix().is_empty() {
        bar.set_prefix("eta");
        bar.set_style(style("{msg} [{bar:40}] {pos}/{len} ({eta} left)"));
    }
}

/// Passes samples on to `inner`, advancing `bar` every `chunk` samples; ends the run (through
/// [`Observer::done`]) when `inner` is done or SIGINT/SIGTERM has arrived.
pub struct Counting<'a, O> {
    /// The observer that does the work.
    pub inner: O,
    /// The bar, in samples.
    pub bar: &'a ProgressBar,
    /// Samples between updates (updates are not free).
    pub chunk: u64,
    /// Samples left before the next update (a countdown: `seen % chunk` divides per sample).
    left: u64,
}

impl<'a, O> Counting<'a, O> {
    /// Wraps `inner`.
    pub fn new(inner: O, bar: &'a ProgressBar) -> Self {
        Counting {
            inner,
            bar,
            chunk: 65_536,
            left: 65_536,
        }
    }
}

impl<O: Observer> Observer for Counting<'_, O> {
    fn observe(&mut self, s: &Sample<'_>) {
        self.inner.observe(s);
        if self.left <= 1 {
            advance(self.bar, self.chunk);
            self.left = self.chunk.max(1);
        } else {
            self.left -= 1;
        }
    }
    fn observe_between(&mut self, s: &Sample<'_>) {
        self.inner.observe_between(s);
    }
    fn finish(&mut self) {
        self.inner.finish();
        self.bar.finish_and_clear();
    }
    fn done(&self) -> bool {
        self.inner.done() || crate::output::interrupt::interrupted()
    }
}
