//! What a simulation gives: samples at each output time, the named output channels, a recorder
//! that keeps them and streaming metrics (peaks, their times, RMS, final value).

mod metrics;
mod record;
mod sample;

pub use metrics::{ChannelMetrics, Metrics};
pub use record::Response;
pub use sample::{Channel, Sample, channels};

/// Receives every output sample of a simulation, in time order.
///
/// ```
/// use halfcar_core::{Observer, Sample};
/// struct PeakBounce(f64);
/// impl Observer for PeakBounce {
///     fn observe(&mut self, s: &Sample<'_>) {
///         self.0 = self.0.max(s.bounce());
///     }
/// }
/// ```
pub trait Observer {
    /// One sample; the slices are valid only during the call.
    fn observe(&mut self, sample: &Sample<'_>);

    /// Called once after the last sample (to finish statistics, flush files).
    fn finish(&mut self) {}
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn observe(&mut self, sample: &Sample<'_>) {
        self.0.observe(sample);
        self.1.observe(sample);
    }
    fn finish(&mut self) {
        self.0.finish();
        self.1.finish();
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn observe(&mut self, sample: &Sample<'_>) {
        (**self).observe(sample);
    }
    fn finish(&mut self) {
        (**self).finish();
    }
}
