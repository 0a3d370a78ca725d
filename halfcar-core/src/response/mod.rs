//! What a simulation gives: samples at each output time, the output channels (typed, with their
//! names), a recorder that keeps them and streaming metrics (peaks, their times, RMS, final
//! value).

mod accumulate;
mod block;
mod channel;
mod events;
pub(crate) mod hermite;
mod metrics;
mod record;
mod sample;
mod scan;
mod wide;

pub use channel::{Channel, ChannelInfo, UnknownChannel, channels};
pub use events::{AxleEvent, AxleEvents, StopContact};
pub use hermite::turning_point;
pub use metrics::{ChannelMetrics, Metrics};
pub use record::Response;
pub use sample::Sample;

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

    /// A state between output times that the run computed anyway: where a wheel meets a
    /// breakpoint of the road, at the end of each step inside a short curved feature (see
    /// [`SUBSTEPS`](crate::integrate::SUBSTEPS)), at each accepted `dopri5` step. It counts for
    /// peaks, which are the response's and not only the output grid's, never for records or
    /// statistics over the grid; ignored unless an observer takes it. Times still increase.
    ///
    /// ```
    /// use halfcar_core::{simulate, Observer, Paper4x4, Sample, SimOptions, road::CosineBump};
    /// #[derive(Default)]
    /// struct Road { on_grid: f64, anywhere: f64 }
    /// impl Observer for Road {
    ///     fn observe(&mut self, s: &Sample<'_>) {
    ///         self.on_grid = self.on_grid.max(s.road[0]);
    ///         self.observe_between(s);
    ///     }
    ///     fn observe_between(&mut self, s: &Sample<'_>) {
    ///         self.anywhere = self.anywhere.max(s.road[0]);
    ///     }
    /// }
    /// // A 5 mm cosine bump 0.1 m high at 60 km/h lies between two output times 1 ms apart.
    /// let bump = CosineBump::builder().height(0.1).length(0.005).at_distance(10.002).unwrap();
    /// let opts = SimOptions { speed: 60.0 / 3.6, t_end: 1.0, ..SimOptions::default() };
    /// let mut seen = Road::default();
    /// simulate(&Paper4x4::paper(), &bump, &opts, &mut seen).unwrap();
    /// assert_eq!(seen.on_grid, 0.0);
    /// assert!((seen.anywhere - 0.1).abs() < 1e-12); // the crest, stepped through
    /// ```
    fn observe_between(&mut self, sample: &Sample<'_>) {
        let _ = sample;
    }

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
    /// simulate(&Paper4x4::paper(), &Step::builder().height(0.1).at_distance(10.0).unwrap(), &opts, &mut o).unwrap();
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
    fn observe_between(&mut self, sample: &Sample<'_>) {
        self.0.observe_between(sample);
        self.1.observe_between(sample);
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

/// Two observers where the second rides along: it sees every sample of the first, and the run
/// ends when the first needs no more (a tuple ends only when both do).
///
/// ```
/// use halfcar_core::{Metrics, Observer, response::Beside};
/// struct Once(bool);
/// impl Observer for Once {
///     fn observe(&mut self, _: &halfcar_core::Sample<'_>) { self.0 = true; }
///     fn done(&self) -> bool { self.0 }
/// }
/// assert!(!Beside(Once(false), Metrics::default()).done());
/// assert!(Beside(Once(true), Metrics::default()).done());
/// ```
#[derive(Debug, Default)]
pub struct Beside<A, B>(pub A, pub B);

impl<A: Observer, B: Observer> Observer for Beside<A, B> {
    fn observe(&mut self, sample: &Sample<'_>) {
        self.0.observe(sample);
        self.1.observe(sample);
    }
    fn observe_between(&mut self, sample: &Sample<'_>) {
        self.0.observe_between(sample);
        self.1.observe_between(sample);
    }
    fn finish(&mut self) {
        self.0.finish();
        self.1.finish();
    }
    fn done(&self) -> bool {
        self.0.done()
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn observe(&mut self, sample: &Sample<'_>) {
        (**self).observe(sample);
    }
    fn observe_between(&mut self, sample: &Sample<'_>) {
        (**self).observe_between(sample);
    }
    fn finish(&mut self) {
        (**self).finish();
    }
    fn done(&self) -> bool {
        (**self).done()
    }
}
