//! Work too large for memory is refused before it starts (exit 2, naming the flags to change),
//! never an allocation abort: every command estimates what it will keep against one cap.

use crate::support::assert_refused;

#[test]
fn an_optimisation_too_long_for_memory_is_refused() {
    // Was: "memory allocation of 80000000008 bytes failed", SIGABRT.
    let err = assert_refused(
        &["optimise", "--t-end", "1e7"],
        "optimise keeps every sample's response and sensitivities in memory",
    );
    assert!(err.contains("allowed is at most 5e7 values"), "{err}");
    assert!(err.contains("--t-end") && err.contains("--dt"), "{err}");
    // Many speeds and constraints count too.
    assert_refused(
        &[
            "optimise",
            "--t-end",
            "60",
            "--speeds",
            "10,20,30,40,50,60,70,80,90,100",
            "--max-travel",
            "0.1",
            "--max-tyre-force",
            "2e5",
        ],
        "--speeds",
    );
}

#[test]
fn a_paper_run_too_fine_for_memory_is_refused() {
    assert_refused(
        &["paper", "--out", "/nonexistent/never", "--dt", "1e-7"],
        "paper keeps every sample of its nine cases in memory",
    );
}

#[test]
fn simulate_and_ride_keep_their_caps() {
    assert_refused(
        &["simulate", "--t-end", "1e6", "--format", "json"],
        "allowed is at most 5e7 values",
    );
    assert_refused(
        &["simulate", "--t-end", "1e6", "--plot", "x.svg"],
        "drop --plot",
    );
    assert_refused(
        &["ride", "--length", "3e5", "--speed", "1"],
        "allowed is at most 5e7 values",
    );
}
