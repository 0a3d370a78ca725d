//! A [`Scenario`]: what one lane of a batch runs (its vehicle, road and speed).

/// One lane of a batch: a vehicle (its layout is the batch's, its parameters its own), its road
/// and its speed (m/s; replaces [`SimOptions::speed`](crate::SimOptions::speed)).
#[derive(Debug)]
pub struct Scenario<'a, M, R: ?Sized> {
    /// The vehicle.
    pub model: &'a M,
    /// The road it drives over.
    pub road: &'a R,
    /// Speed, m/s.
    pub speed: f64,
}

impl<M, R: ?Sized> Clone for Scenario<'_, M, R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M, R: ?Sized> Copy for Scenario<'_, M, R> {}
