//! What a simulation gives: samples at each output time, the named output channels, a recorder
//! that keeps them and streaming metrics (peaks, their times, RMS, final value).

pub(crate) mod hermite;
mod metrics;
mod record;
mod sample;

pub use hermite::turning_point;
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

    /// Whether the observer needs no more samples (its output is gone, say a closed pipe): the
    /// run then ends after this sample, without error, as if `t_end` were there.
    ///
    /// ```
    /// use halfcar_core::{simulate, Observer, Paper4x4, Sample, SimOptions, road::Step};
    /// #[derive(Default)]
    /// struct FirstTen { seen: usize, finished: bool }
    /// impl Observer for FirstTen {
    ///     fn observe(&mut self, _: &Sample<'_>) { self.seen += 1; }
    ///     fn finish(&mut self) { self.finished = true; }
    ///     fn done(&self) -> bool { self.seen == 10 }
    /// }
    /// let mut o = FirstTen::default();
    /// let opts = SimOptions { t_end: 1000.0, ..SimOptions::default() };
    /// simulate(&Paper4x4::paper(), &Step::new(0.1, 10.0).unwrap(), &opts, &mut o).unwrap();
    /// assert_eq!((o.seen, o.finished), (10, true));
    /// ```
    fn done(&self) -> bool {
        false
    }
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
    /// Only when neither needs more.
    fn done(&self) -> bool {
        self.0.done() && self.1.done()
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn observe(&mut self, sample: &Sample<'_>) {
        (**self).observe(sample);
    }
    fn finish(&mut self) {
        (**self).finish();
    }
    fn done(&self) -> bool {
        (**self).done()
    }
}
