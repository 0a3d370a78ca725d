//! A claim of the paper and its verdict: what every family of claims returns.

use serde::Serialize;
use serde_json::Value;

/// One claim of the paper and its verdict.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Claim {
    /// Stable identifier, e.g. `pitch-peak-at-40`.
    pub id: &'static str,
    /// The claim, in words close to the paper's.
    pub claim: &'static str,
    /// Where the paper makes it.
    pub source: &'static str,
    /// Whether the computation bears it out, for every layout and speed it names.
    pub holds: bool,
    /// What the computation shows, in one or two sentences.
    pub finding: String,
    /// The numbers that decide it (SI units; speeds in km/h as keys).
    pub numbers: Value,
}
