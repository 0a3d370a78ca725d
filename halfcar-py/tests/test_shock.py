"""shock_limit, speed_table and ride_limit's roughness: the CLI's JSON, numpy arrays, SI units
(m) and km/h only in keywords named *_kmh."""

import ast
import math
import pathlib

import halfcar
import numpy as np
import pytest

# A small grid: 0.1 m never reaches 2.5 g up to 30 km/h, 0.254 m does between 20 and 30.
GRID = dict(heights=[0.1, 0.254], seat=1.2, vmin_kmh=10.0, vmax_kmh=30.0, step_kmh=10.0)
GRID_FLAGS = ["--heights", "0.1,0.254", "--seat", "1.2", "--vmin", "10", "--vmax", "30",
              "--step", "10"]


def test_shock_limit_equals_the_cli(cli):
    r = halfcar.shock_limit("8x8", **GRID)
    oracle = cli("shock-limit", "--vehicle", "8x8", *GRID_FLAGS)
    assert r.kind == "shock-limit" and r.to_dict() == oracle
    low, high = r.limits
    assert low["bound"] == "above_vmax" and low["speed_kmh"] is None
    assert high["bound"] == "reached" and 20.0 < high["speed_kmh"] <= 30.0
    # The grid up to the first crossing, as numpy arrays: only its last peak reaches the limit.
    assert isinstance(high["peak_g"], np.ndarray) and high["peak_g"].dtype == np.float64
    assert np.array_equal(high["speeds_kmh"], [10.0, 20.0, 30.0])
    assert np.all(high["peak_g"][:-1] < 2.5) and high["peak_g"][-1] >= 2.5
    assert np.array_equal(r.heights_m, [0.1, 0.254])
    speeds = r.limit_speeds_kmh
    assert math.isnan(speeds[0]) and speeds[1] == high["speed_kmh"]
    assert {"heights_m", "limit_speeds_kmh"} <= set(r.keys())


def test_shock_limit_runs_the_vehicles_nonlinear_elements(cli, tmp_path):
    # The stops and the tyre radius of the vehicle file, through the module's own file.
    stops = dict(cb_rebound=42e3, bump_gap=0.08, bump_k=2e6, rebound_gap=0.1, rebound_k=2e6)
    v = halfcar.Vehicle.preset("8x8").replace(tyre_radius=0.55, name="stops", **stops)
    path = tmp_path / "stops.toml"
    path.write_text(v.to_toml())
    kw = dict(heights=[0.3], seat=1.2, vmin_kmh=20.0, vmax_kmh=40.0, step_kmh=10.0,
              method="dopri5", rtol=1e-8)
    r = halfcar.shock_limit(v, **kw)
    oracle = cli("shock-limit", "--vehicle", str(path), "--heights", "0.3", "--seat", "1.2",
                 "--vmin", "20", "--vmax", "40", "--step", "10", "--method", "dopri5",
                 "--rtol", "1e-8")
    assert r.to_dict() == oracle and r.method == "dopri5" and r.rtol == 1e-8
    # The tyre rolls over the half-round: its peaks are below the point contact's.
    point = halfcar.shock_limit(halfcar.Vehicle.preset("8x8").replace(**stops), **kw)
    n = min(len(r.limits[0]["peak_g"]), len(point.limits[0]["peak_g"]))
    assert np.all(r.limits[0]["peak_g"][:n] < point.limits[0]["peak_g"][:n])


def test_shock_limit_refusals_name_the_keywords():
    with pytest.raises(ValueError, match="heights"):
        halfcar.shock_limit("8x8", heights=[-0.1])
    with pytest.raises(ValueError, match="vmax_kmh"):
        halfcar.shock_limit("8x8", heights=[0.1], vmin_kmh=50.0, vmax_kmh=40.0)
    with pytest.raises(ValueError, match="cutoff_hz"):
        halfcar.shock_limit("8x8", heights=[0.1], cutoff_hz=600.0)
    with pytest.raises(TypeError, match="vmax"):
        halfcar.shock_limit("8x8", vmax=80.0)


def test_speed_table_equals_the_cli_with_roughness_in_m(cli):
    r = halfcar.speed_table("8x8", roughness=[0.02, 0.05], **GRID)
    oracle = cli("speed-table", "--vehicle", "8x8", "--roughness", "2,5", *GRID_FLAGS)
    assert r.kind == "speed-table" and r.to_dict() == oracle
    assert [l["roughness_cm"] for l in r.ride["limits"]] == [2.0, 5.0]
    assert r.shock["limits"][1]["bound"] == "reached"


@pytest.mark.parametrize("name", ["shock_limit", "speed_table", "ride_limit"])
def test_the_stubs_list_every_keyword(name):
    # The keywords the function takes, as its refusal of an unknown one lists them, are the
    # installed stub's (maturin installs halfcar.pyi as the package's __init__.pyi).
    with pytest.raises(TypeError) as e:
        getattr(halfcar, name)("8x8", bogus=1.0)
    allowed = str(e.value).split("(allowed: ")[1].rstrip(")").split(", ")
    stub = pathlib.Path(halfcar.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    fn = next(f for f in tree.body if isinstance(f, ast.FunctionDef) and f.name == name)
    assert [a.arg for a in fn.args.kwonlyargs] == allowed
