"""The examples run as a user runs them."""

import importlib.util
import pathlib

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def load(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_speed_sweep(tmp_path):
    pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    df = load("speed_sweep").main(str(tmp_path / "sweep.png"))
    assert len(df) == 20 and (tmp_path / "sweep.png").stat().st_size > 0


def test_damping_study():
    dampers, bounce, pitch = load("damping_study").main()
    # Firmer dampers, less overshoot over the step at every speed.
    assert (bounce[0] > bounce[-1]).all()


def test_dask_sweep():
    pytest.importorskip("distributed")
    peaks, swept = load("dask_sweep").main()
    # Four of every five runs of a sweep share lanes: within the method's local error.
    assert abs(peaks - swept).max() < 1e-8
