//! Bad road input on the command line: one line, exit 2.

use crate::support::assert_refused;

#[test]
fn bad_road_input_is_one_line_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let nan = dir.path().join("nan.csv");
    std::fs::write(&nan, "x_m,z_m\n0,0\n1,0.01\n2,NaN\n").unwrap();
    let nan_spec = format!("csv:{}", nan.display());
    assert_refused(&["ride", "--road", "iso8608:Q"], "class `Q`");
    assert_refused(&["ride", "--length", "-5"], "--length");
    assert_refused(&["ride", "--seed", "x"], "--seed");
    assert_refused(&["ride", "--road", &nan_spec], "line 4: z_m = NaN");
    assert_refused(&["simulate", "--road", &nan_spec], "line 4");
    assert_refused(&["ride", "--road", "csv:/nonexistent/road.csv"], "road.csv");
    assert_refused(&["ride", "--road", "iso8608:C,seed=1.5"], "seed");
    assert_refused(&["ride-limit", "--roughness", "1,-2"], "--roughness");
    assert_refused(&["ride-limit", "--roughness", "1,x"], "--roughness");
}
