//! Serialisers for report fields that hold m/s and are written under a `_kmh` key, the
//! reports' contract: each speed goes out through [`halfcar_core::units::report_kmh`], so a
//! sweep speed reads as the km/h number it was given as.

use halfcar_core::units::report_kmh;
use serde::Serializer;
use serde::ser::SerializeSeq;

/// A speed, m/s, as km/h.
pub(crate) fn value<S: Serializer>(speed: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(report_kmh(*speed))
}

/// Speeds, m/s, as km/h.
pub(crate) fn list<S: Serializer>(speeds: &[f64], s: S) -> Result<S::Ok, S::Error> {
    let mut seq = s.serialize_seq(Some(speeds.len()))?;
    for &v in speeds {
        seq.serialize_element(&report_kmh(v))?;
    }
    seq.end()
}

/// An optional speed, m/s, as km/h (`null` for `None`).
pub(crate) fn option<S: Serializer>(speed: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match speed {
        Some(v) => s.serialize_some(&report_kmh(*v)),
        None => s.serialize_none(),
    }
}

/// `(from, to)` speed pairs, m/s, as km/h pairs.
pub(crate) fn pairs<S: Serializer>(pairs: &[(f64, f64)], s: S) -> Result<S::Ok, S::Error> {
    let mut seq = s.serialize_seq(Some(pairs.len()))?;
    for &(a, b) in pairs {
        seq.serialize_element(&(report_kmh(a), report_kmh(b)))?;
    }
    seq.end()
}
