//! A run kept in memory, one contiguous column per [`Channel`], so that a channel's history is
//! a slice (zero-copy) and a row is gathered on demand.

use super::{Channel, Observer, Sample};

/// Every output sample of a run, kept in memory as one column per [`Channel`].
///
/// ```
/// use halfcar_core::{simulate, Channel, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let v = 10.0;
/// let opts = SimOptions { speed: v, t_end: 2.0, ..SimOptions::default() };
/// let r = halfcar_core::record(&car, &Step::builder().height(0.1).at_time(1.0, v).unwrap(), &opts).unwrap();
/// assert_eq!(r.len(), 2001);
/// let t: &[f64] = r.channel(Channel::Time).unwrap(); // borrowed, not copied
/// assert_eq!(t[1000], 1.0);
/// assert!(r.channel(Channel::Wheel(2)).is_none()); // a 2-axle run has axles 0 and 1
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Response {
    /// Number of axles of the run; the columns follow [`Channel::all`] of it.
    axles: usize,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    /// Scratch space for one sample.
    row: Vec<f64>,
}

impl Response {
    /// An empty record for an `axles`-axle model.
    pub fn new(axles: usize) -> Self {
        let width = Channel::count(axles);
        Response {
            axles,
            names: Channel::all(axles).map(Channel::name).collect(),
            columns: vec![Vec::new(); width],
            row: vec![0.0; width],
        }
    }

    /// An empty record for an `axles`-axle model with room for `samples` samples in every
    /// column: a run that knows its length (`steps + 1`) keeps no more than it records (a
    /// column grown by doubling holds up to twice its samples).
    ///
    /// ```
    /// use halfcar_core::{Channel, Response};
    /// let r = Response::with_capacity(2, 1000);
    /// assert!(r.is_empty());
    /// assert_eq!(r.names().len(), Channel::count(2));
    /// ```
    pub fn with_capacity(axles: usize, samples: usize) -> Self {
        let mut r = Response::new(axles);
        for c in &mut r.columns {
            c.reserve_exact(samples);
        }
        r
    }

    /// Number of axles of the recorded model (0 before the first sample of a
    /// [`Response::default`]).
    pub fn axles(&self) -> usize {
        self.axles
    }

    /// Column names, in order ([`Channel::name`] of each of [`Response::channels`]).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The channels recorded, in column order.
    pub fn channels(&self) -> impl ExactSizeIterator<Item = Channel> + Clone {
        Channel::all(self.axles).take(self.columns.len())
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Whether no sample was kept.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of `channel` over time, one per sample, borrowed; `None` for an axle the
    /// model does not have (or before anything was recorded into a [`Response::default`]).
    pub fn channel(&self, channel: Channel) -> Option<&[f64]> {
        self.columns
            .get(channel.index(self.axles)?)
            .map(Vec::as_slice)
    }

    /// Writes sample `k`, one value per channel in column order, into `row`.
    ///
    /// # Panics
    /// If `k >= self.len()` or `row` is not one value per channel long.
    #[track_caller]
    pub fn row_into(&self, k: usize, row: &mut [f64]) {
        assert_eq!(row.len(), self.columns.len(), "one value per channel");
        for (v, c) in row.iter_mut().zip(&self.columns) {
            *v = c[k];
        }
    }

    /// Sample `k` as a row of values in column order (a copy: see [`Response::row_into`] to
    /// reuse a buffer).
    ///
    /// # Panics
    /// If `k >= self.len()`.
    #[track_caller]
    pub fn row(&self, k: usize) -> Vec<f64> {
        let mut row = vec![0.0; self.columns.len()];
        self.row_into(k, &mut row);
        row
    }

    /// Iterates over the rows (each a copy, as [`Response::row`]).
    pub fn rows(&self) -> impl ExactSizeIterator<Item = Vec<f64>> + '_ {
        (0..self.len()).map(|k| self.row(k))
    }

    /// The columns themselves, in column order, each with its name: for a caller that hands
    /// the history on (to numpy, say) without copying it.
    ///
    /// ```
    /// use halfcar_core::{Channel, Paper4x4, SimOptions, record, road::Step};
    /// let opts = SimOptions { speed: 10.0, t_end: 1.0, ..SimOptions::default() };
    /// let r = record(&Paper4x4::paper(), &Step::builder().height(0.1).at_distance(1.0).unwrap(), &opts).unwrap();
    /// let bounce = r.channel(Channel::Bounce).unwrap().to_vec();
    /// let columns = r.into_columns();
    /// assert_eq!(columns[0].0, "t");
    /// assert_eq!(columns[1], ("bounce".to_string(), bounce));
    /// ```
    pub fn into_columns(self) -> Vec<(String, Vec<f64>)> {
        self.names.into_iter().zip(self.columns).collect()
    }
}

/// As a map from each channel's name to its values over time, in column order:
/// `{"t": [0.0, 0.001, ...], "bounce": [...], ...}` (the `samples` of `halfcar simulate
/// --format json`).
#[cfg(feature = "serde")]
impl serde::Serialize for Response {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.columns.len()))?;
        for (name, column) in self.names.iter().zip(&self.columns) {
            map.serialize_entry(name, column)?;
        }
        map.end()
    }
}

impl Observer for Response {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.columns.is_empty() {
            *self = Response::new(s.axles());
        }
        s.write_row(&mut self.row);
        for (c, &v) in self.columns.iter_mut().zip(&self.row) {
            c.push(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::HalfSineBump;
    use crate::{RuntimeModel, SimOptions, record};

    /// The channels of one axle, by axle.
    const PER_AXLE: [fn(usize) -> Channel; 4] = [
        Channel::Wheel,
        Channel::Deflection,
        Channel::TyreForce,
        Channel::Road,
    ];

    /// A 3-axle layout over a half-sine bump for 2 s: every channel moves.
    fn three_axles_over_a_bump() -> (RuntimeModel, SimOptions, HalfSineBump) {
        let car = RuntimeModel::paper(&[2.4, 0.3, -2.4]).unwrap();
        let opts = SimOptions {
            speed: 8.0,
            t_end: 2.0,
            ..SimOptions::default()
        };
        let road = HalfSineBump::builder()
            .height(0.08)
            .length(1.5)
            .at_distance(2.0)
            .unwrap();
        (car, opts, road)
    }

    /// Every channel of a 3-axle run is the column its index names, and holds the value of the
    /// sample accessor it stands for.
    #[test]
    fn each_channel_is_the_quantity_it_names() {
        let (car, opts, road) = three_axles_over_a_bump();
        let r = record(&car, &road, &opts).unwrap();
        assert_eq!(r.axles(), 3);
        // The same run, sample by sample, through Sample's own accessors.
        struct Expected(Vec<Vec<(Channel, f64)>>);
        impl Observer for Expected {
            fn observe(&mut self, s: &Sample<'_>) {
                let mut v = vec![
                    (Channel::Time, s.t),
                    (Channel::Bounce, s.bounce()),
                    (Channel::Pitch, s.pitch()),
                    (Channel::BounceAccel, s.bounce_accel()),
                    (Channel::PitchAccel, s.pitch_accel()),
                ];
                for i in 0..s.axles() {
                    v.push((Channel::Wheel(i), s.wheel(i)));
                    v.push((Channel::Deflection(i), s.deflection(i)));
                    v.push((Channel::TyreForce(i), s.tyre_force(i)));
                    v.push((Channel::Road(i), s.road[i]));
                }
                self.0.push(v);
            }
        }
        let mut want = Expected(Vec::new());
        crate::simulate(&car, &road, &opts, &mut want).unwrap();
        assert_eq!(want.0.len(), r.len());
        let mut seen = 0;
        for (k, sample) in want.0.iter().enumerate() {
            let row = r.row(k);
            for &(c, v) in sample {
                let j = c.index(3).unwrap();
                assert_eq!(r.channel(c).unwrap()[k], v, "{c} at {k}");
                assert_eq!(row[j], v, "{c} at {k}");
                assert_eq!(c.name().parse::<Channel>(), Ok(c));
                assert_eq!(r.names()[j], c.name());
            }
            seen = sample.len();
        }
        assert_eq!(seen, Channel::count(3), "every channel checked");
        assert!(
            r.channel(Channel::Bounce)
                .unwrap()
                .iter()
                .any(|&z| z > 0.01)
        );
        for make in PER_AXLE {
            assert_eq!(r.channel(make(3)), None);
        }
        assert_eq!(r.channel(Channel::Wheel(3)), None);
        assert!(r.channels().eq(Channel::all(3)));
    }

    /// Metrics::channel finds each channel's own figures: named as it, ending where its column
    /// ends; time and axles the run lacks have none.
    #[test]
    fn metrics_of_each_channel_are_that_channels() {
        let (car, opts, road) = three_axles_over_a_bump();
        let (mut m, mut r) = (crate::Metrics::default(), Response::default());
        crate::simulate(&car, &road, &opts, &mut (&mut m, &mut r)).unwrap();
        assert_eq!(m.channel(Channel::Time), None);
        for c in Channel::all(3).skip(1) {
            let figures = m.channel(c).unwrap();
            assert_eq!(figures.channel, c);
            assert_eq!(figures.unit, c.unit());
            assert_eq!(Some(&figures.last), r.channel(c).unwrap().last(), "{c}");
        }
        for make in PER_AXLE {
            assert_eq!(m.channel(make(3)), None);
        }
        assert_eq!(m.channel(Channel::SeatAccel), None);
        assert_eq!(crate::Metrics::default().channel(Channel::Bounce), None);
    }

    #[test]
    fn an_empty_record_has_no_channel() {
        let r = Response::default();
        assert_eq!((r.len(), r.axles()), (0, 0));
        assert_eq!(r.channel(Channel::Bounce), None);
        assert_eq!(r.rows().count(), 0);
        let r = Response::new(2);
        assert_eq!(r.channel(Channel::Bounce), Some(&[][..]));
    }
}
