"""Vehicle: construction, attributes, errors, pickling."""

import pickle

import halfcar
import numpy as np
import pytest


def test_presets_and_attributes():
    v = halfcar.Vehicle.preset("8x8")
    assert v.axles == [2.38, 0.79, -0.79, -2.38] and v.n_axles == 4
    assert (v.mb, v.iy, v.cb) == (11000.0, 57499.2, [28000.0] * 4)
    assert v.model == "generated" and halfcar.Vehicle.preset("8x8", model="runtime").model == "runtime"
    assert "Vehicle(name='8x8'" in repr(v) and "cb=28000.0" in repr(v)
    assert halfcar.Vehicle() == v


def test_per_axle_values_and_errors():
    v = halfcar.Vehicle(axles=[2.0, 0.0, -2.0], cb=[1e4, 2e4, 3e4], kw=1e6)
    assert v.cb == [1e4, 2e4, 3e4] and v.kw == [1e6] * 3 and v.model == "runtime"
    with pytest.raises(ValueError, match="cb has 2 values"):
        halfcar.Vehicle(axles=[2.0, 0.0, -2.0], cb=[1e4, 2e4])
    with pytest.raises(ValueError, match="cb"):
        halfcar.Vehicle(axles=[2.0, -2.0], cb=-1.0)
    with pytest.raises(ValueError, match="10x10"):
        halfcar.Vehicle.preset("10x10")


def test_from_toml_reads_the_repository_files(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("axles = [1.0, -1.0]\nmb = 1000.0\n")
    with pytest.raises(ValueError, match="missing field"):
        halfcar.Vehicle.from_toml(p)


def test_a_pickled_6x6_simulates_identically():
    v = halfcar.Vehicle.preset("6x6")
    w = pickle.loads(pickle.dumps(v))
    assert w == v and w.model == "generated"
    a = halfcar.simulate(v, road="step", speed_kmh=40.0, t_end=5.0)
    b = halfcar.simulate(w, road="step", speed_kmh=40.0, t_end=5.0)
    for name in a.columns:
        assert np.array_equal(a[name], b[name]), name


def test_results_pickle():
    run = halfcar.simulate("4x4", t_end=1.0)
    back = pickle.loads(pickle.dumps(run))
    assert back.columns == run.columns and back.metrics == run.metrics
    assert all(np.array_equal(back[c], run[c]) for c in run.columns)
    m = halfcar.modes("4x4")
    assert pickle.loads(pickle.dumps(m)).to_dict() == m.to_dict()
    s = halfcar.sweep("4x4", speeds_kmh=[20.0, 40.0], t_end=1.0)
    assert pickle.loads(pickle.dumps(s)).to_dict() == s.to_dict()
    custom = halfcar.Vehicle(axles=[1.0, -1.0], mb=5000.0, name="small")
    assert pickle.loads(pickle.dumps(custom)) == custom
