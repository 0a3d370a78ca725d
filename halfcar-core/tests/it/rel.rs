//! Relative comparison with a message that names the quantity.

/// Asserts `|actual / expected - 1| < tol`, naming `what` and both values (and the error in %);
/// returns `actual / expected - 1`.
#[track_caller]
pub fn assert_rel(what: &str, actual: f64, expected: f64, tol: f64) -> f64 {
    let err = actual / expected - 1.0;
    assert!(
        err.abs() < tol,
        "{what}: {actual:.4e} vs {expected:.4e} ({:+.2} %, tolerance {:.1} %)",
        100.0 * err,
        100.0 * tol
    );
    err
}
