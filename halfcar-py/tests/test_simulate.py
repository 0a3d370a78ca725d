"""simulate: the Rust library's numbers to the bit, numpy arrays, errors."""

import json

import halfcar
import numpy as np
import pytest


def test_exact_step_equals_the_library_to_the_bit(cli):
    run = halfcar.simulate("8x8", road="step", speed_kmh=40.0, t_end=10.0, dt=1e-3, method="exact")
    for name in ("bounce", "t"):
        assert isinstance(run[name], np.ndarray) and run[name].dtype == np.float64
    oracle = cli("simulate", "--vehicle", "8x8", "--road", "step", "--speed", "40",
                 "--t-end", "10", "--dt", "1e-3", "--method", "exact")
    assert run.columns == list(oracle["samples"].keys()) or set(run.columns) == set(oracle["samples"])
    for name in run.columns:
        expected = np.array(oracle["samples"][name])
        # Equal to the bit (and so within the 1e-10 of the exact solution).
        assert np.array_equal(run[name], expected), name
    assert np.max(np.abs(run["bounce"] - np.array(oracle["samples"]["bounce"]))) <= 1e-10
    assert len(run) == 10001 and run["t"][-1] == 10.0


def test_exact_solution_is_independent_of_the_output_step():
    # The matrix exponential is exact: a run sampled 10 times more finely passes through the
    # same states at the common times, to rounding (an independent check of `exact`).
    coarse = halfcar.simulate("8x8", t_end=4.0, dt=1e-2, method="exact")
    fine = halfcar.simulate("8x8", t_end=4.0, dt=1e-3, method="exact")
    assert np.max(np.abs(coarse["bounce"] - fine["bounce"][::10])) < 1e-10
    # The hull ends on the 0.1 m step.
    long = halfcar.simulate("8x8", t_end=30.0, dt=1e-2, method="exact")
    assert abs(long["bounce"][-1] - 0.1) < 1e-6


@pytest.mark.parametrize("method", ["rk4", "dopri5"])
def test_other_methods_equal_the_cli(cli, method):
    run = halfcar.simulate("6x6", road="bump:h=0.08,length=1.5", speed_kmh=30.0, t_end=3.0,
                           dt=1e-3, method=method)
    oracle = cli("simulate", "--vehicle", "6x6", "--road", "bump:h=0.08,length=1.5",
                 "--speed", "30", "--t-end", "3", "--method", method)
    d = run.to_dict()
    assert d == oracle
    for m in oracle["metrics"]:
        assert run.metrics[m["name"]] == m


def test_custom_vehicle_equals_the_cli_on_its_file(cli, tmp_path):
    v = halfcar.Vehicle(axles=[2.1, 0.3, -1.9], mb=9000.0, cb=[20e3, 25e3, 30e3], kw=1.1e6,
                        name="three")
    path = tmp_path / "three.toml"
    path.write_text(v.to_toml())
    assert halfcar.Vehicle.from_toml(path) == v
    run = halfcar.simulate(v, road="ramp:h=0.05,length=2", speed_kmh=25.0, t_end=2.0)
    oracle = cli("simulate", "--vehicle", str(path), "--road", "ramp:h=0.05,length=2",
                 "--speed", "25", "--t-end", "2")
    assert run.to_dict() == oracle


def test_columns_are_moved_not_copied():
    run = halfcar.simulate("4x4", t_end=1.0)
    a = run["bounce"]
    # The same array every time, over the Vec that Rust filled (rust-numpy's container is its
    # base: the buffer was moved, not copied into numpy's own).
    assert a is run["bounce"]
    assert not a.flags["OWNDATA"] and type(a.base).__name__ == "PySliceContainer"
    assert run["t"].shape == (1001,)


def test_misspelt_road_names_it():
    with pytest.raises(ValueError, match="stepp"):
        halfcar.simulate("8x8", road="stepp", speed_kmh=40.0, t_end=10.0, dt=1e-3, method="exact")


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(speed_kmh=0.0), ["speed_kmh", "allowed is a speed in km/h"]),
        (dict(dt=0.1), ["dt = 0.1 s is above the RK4 stability limit"]),
        (dict(t_end=-1.0), ["t_end", "allowed is a time in s"]),
        (dict(method="euler"), ["method", "rk4, dopri5, exact"]),
        (dict(road="bump", method="exact"), ["bump", "exact"]),
    ],
)
def test_bad_input_raises_value_error_with_the_cli_message(kwargs, words):
    with pytest.raises(ValueError) as e:
        halfcar.simulate("8x8", **{"t_end": 1.0, **kwargs})
    for w in words:
        assert w in str(e.value)
    assert "--" not in str(e.value)


def test_a_failed_run_is_a_runtime_error():
    # Valid input whose result cannot be what was asked: the CLI's exit code 1.
    with pytest.raises(RuntimeError, match="infeasible: max_tyre_force 1000 N"):
        halfcar.optimise("4x4", max_tyre_force=1000.0, t_end=2.0, starts=1)


def test_warnings_are_listed():
    run = halfcar.simulate("8x8", t_end=1.0, dt=0.03)
    assert run.warnings and all(isinstance(w, str) for w in run.warnings)


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    run = halfcar.simulate("4x4", t_end=1.0)
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert df.index.name == "t" and np.array_equal(df["bounce"].to_numpy(), run["bounce"])


def test_the_json_of_a_run_is_json():
    run = halfcar.simulate("4x4", t_end=0.5)
    json.dumps(run.to_dict())


def test_nonlinear_vehicle_and_contact_equal_the_cli(cli, tmp_path):
    v = halfcar.Vehicle.preset("8x8").replace(cb_rebound=42e3, bump_gap=0.05, bump_k=2e6,
                                              name="stops")
    assert v.cb_rebound == [42e3] * 4 and v.bump_gap == [0.05] * 4 and v.rebound_k is None
    assert "bump_k=2000000.0" in repr(v)
    path = tmp_path / "stops.toml"
    path.write_text(v.to_toml())
    assert halfcar.Vehicle.from_toml(path).bump_k == v.bump_k
    road = "bump:h=0.2,length=0.5"
    for contact in ("unilateral", "linear"):
        run = halfcar.simulate(v, road=road, speed_kmh=60.0, t_end=2.0, contact=contact)
        oracle = cli("simulate", "--vehicle", str(path), "--road", road, "--speed", "60",
                     "--t-end", "2", "--contact", contact)
        # The file gives the runtime model, the preset the generated one: one formula, so the
        # same numbers up to the order of the sums.
        assert run.to_dict()["contact"] == oracle["contact"] == contact
        assert np.max(np.abs(run["bounce"] - np.array(oracle["samples"]["bounce"]))) < 1e-12
    runtime = halfcar.Vehicle.from_toml(path)
    run = halfcar.simulate(runtime, road=road, speed_kmh=60.0, t_end=2.0)
    oracle = cli("simulate", "--vehicle", str(path), "--road", road, "--speed", "60",
                 "--t-end", "2")
    assert run.to_dict() == oracle


def test_unilateral_contact_lifts_the_wheels_the_linear_tyre_pulls():
    road = "bump:h=0.2,length=0.5"
    lifted = halfcar.simulate("8x8", road=road, speed_kmh=60.0, t_end=2.0)
    pulled = halfcar.simulate("8x8", road=road, speed_kmh=60.0, t_end=2.0, contact="linear")
    load = lifted.to_dict()["events"][0]["static_load"]
    # A tyre never pulls: the force change is floored at minus the static load.
    assert lifted["ftyre1"].min() >= -load - 1e-6
    assert pulled["ftyre1"].min() < -load
    assert any("tension" in w for w in pulled.warnings)
    with pytest.raises(ValueError, match="contact"):
        halfcar.simulate("8x8", contact="sticky")


def test_the_gil_is_released_while_rust_runs():
    import threading
    import time

    done = threading.Event()
    span = []

    def work():
        start = time.perf_counter()
        halfcar.simulate("8x8", t_end=30.0)
        span.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=work)
    last, gap = time.perf_counter(), 0.0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        gap, last = max(gap, now - last), now
    worker.join()
    # Holding the GIL, the run would stop this loop for all of its duration.
    assert gap < 0.5 * span[0], (gap, span[0])
