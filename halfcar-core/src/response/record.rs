use super::{Observer, Sample, channels};

/// Every output sample of a run, kept in memory as rows of [`channels`].
///
/// ```
/// use halfcar_core::{simulate, Method, RuntimeModel, SimOptions, road::Step};
/// let car = RuntimeModel::paper(&[2.38, -2.38]).unwrap();
/// let v = 10.0;
/// let opts = SimOptions { speed: v, t_end: 2.0, ..SimOptions::default() };
/// let r = halfcar_core::record(&car, &Step::builder().height(0.1).at_time(1.0, v).unwrap(), &opts).unwrap();
/// assert_eq!(r.len(), 2001);
/// assert_eq!(r.column("t").unwrap()[1000], 1.0);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Response {
    names: Vec<String>,
    rows: Vec<f64>,
    row: Vec<f64>,
}

impl Response {
    /// An empty record for an `axles`-axle model.
    pub fn new(axles: usize) -> Self {
        let names: Vec<String> = channels(axles).into_iter().map(|c| c.name).collect();
        Response {
            row: vec![0.0; names.len()],
            names,
            rows: Vec::new(),
        }
    }

    /// Column names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        if self.names.is_empty() {
            0
        } else {
            self.rows.len() / self.names.len()
        }
    }

    /// Whether no sample was kept.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Sample `k` as a row of values in column order.
    pub fn row(&self, k: usize) -> &[f64] {
        let w = self.names.len();
        &self.rows[k * w..(k + 1) * w]
    }

    /// Iterates over the rows.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.rows.chunks_exact(self.names.len().max(1))
    }

    /// The values of column `name` over time, or `None` if there is no such column.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.names.iter().position(|n| n == name)?;
        Some(self.rows().map(|r| r[j]).collect())
    }
}

impl Observer for Response {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.names.is_empty() {
            *self = Response::new(s.axles());
        }
        s.write_row(&mut self.row);
        self.rows.extend_from_slice(&self.row);
    }
}
