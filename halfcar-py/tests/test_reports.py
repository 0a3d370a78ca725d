"""modes, frf, ride, ride_limit, optimise, sweep: the CLI's JSON, numpy arrays."""

import halfcar
import numpy as np
import pytest


def test_modes_equal_the_cli(cli):
    m = halfcar.modes("8x8")
    oracle = cli("modes", "--vehicle", "8x8")
    expected = np.array([u["frequency_hz"] for u in oracle["undamped"]])
    f = m.natural_frequencies_hz
    assert isinstance(f, np.ndarray) and f.dtype == np.float64
    assert np.all(np.diff(f) >= 0)
    assert np.max(np.abs(f - expected)) <= 1e-6
    assert m.to_dict() == oracle
    assert m.shapes.shape == (6, 6)


def test_modes_against_the_closed_form_of_a_hull_on_stiff_tyres():
    # Tyres 1e6 times stiffer than the springs: the wheels stay on the road, and the hull's
    # bounce is sqrt(sum kb / mb) / 2pi (the 4x4 is symmetric: bounce and pitch uncouple).
    v = halfcar.Vehicle(axles=[1.5, -1.5], kw=2e11, kb=1e5, mb=8000.0, iy=3e4)
    f = halfcar.modes(v).natural_frequencies_hz
    bounce = np.sqrt(2e5 / 8000.0) / (2 * np.pi)
    pitch = np.sqrt(2e5 * 1.5 ** 2 / 3e4) / (2 * np.pi)
    assert np.allclose(sorted(f[:2]), sorted([bounce, pitch]), rtol=1e-5)


def test_frf_equals_the_cli(cli):
    r = halfcar.frf("4x4", speed_kmh=30.0, f_min=0.5, f_max=20.0, points=50)
    oracle = cli("frf", "--vehicle", "4x4", "--speed", "30", "--f-min", "0.5", "--f-max", "20",
                 "--points", "50")
    assert r.to_dict() == oracle
    assert isinstance(r.f_hz, np.ndarray) and r.f_hz.shape == (50,)
    assert isinstance(r.channels[0]["magnitude"], np.ndarray)


def test_report_errors_are_value_errors_with_keywords():
    with pytest.raises(ValueError, match="f_max"):
        halfcar.frf("8x8", f_min=5.0, f_max=1.0)
    with pytest.raises(ValueError, match="speed_kmh"):
        halfcar.frf("8x8", speed_kmh=-1.0)
    with pytest.raises(TypeError, match="speed"):
        halfcar.frf("8x8", speed=40.0)


def test_ride_equals_the_cli(cli):
    r = halfcar.ride("4x4", road="bump:h=0.05,length=1", speed_kmh=20.0)
    oracle = cli("ride", "--vehicle", "4x4", "--road", "bump:h=0.05,length=1", "--speed", "20")
    assert r.to_dict() == oracle


def test_ride_limit_takes_roughness_in_m(cli):
    # 0.03 m is 3 cm to the CLI, not 3.0000000000000004.
    r = halfcar.ride_limit("8x8", roughness=[0.01, 0.03], vmax_kmh=60.0)
    oracle = cli("ride-limit", "--vehicle", "8x8", "--roughness", "1,3", "--vmax", "60")
    assert r.to_dict() == oracle
    assert halfcar.ride_limit("8x8", roughness=0.03, vmax_kmh=60.0).limits[0]["roughness_cm"] == 3.0
    with pytest.raises(TypeError, match="roughness"):
        halfcar.ride_limit("8x8", roughness=["rough"])


def test_optimise_equals_the_cli(cli):
    r = halfcar.optimise("4x4", speed_kmh=40.0, t_end=3.0, starts=1, max_iterations=5)
    oracle = cli("optimise", "--vehicle", "4x4", "--speed", "40", "--t-end", "3", "--starts", "1",
                 "--max-iterations", "5")
    assert r.to_dict() == oracle


def test_sweep_equals_single_runs_in_lanes_of_one():
    # Five speeds: four in lanes, the fifth alone, which gives simulate's peak to the bit.
    speeds = [10.0, 20.0, 30.0, 40.0, 50.0]
    s = halfcar.sweep("8x8", speeds_kmh=speeds, t_end=3.0)
    assert np.array_equal(s.speed_kmh, speeds)
    alone = halfcar.simulate("8x8", speed_kmh=50.0, t_end=3.0)
    assert s.max_bounce[4] == alone.metrics["bounce"]["max"]
    for k, v in enumerate(speeds):
        run = halfcar.simulate("8x8", speed_kmh=v, t_end=3.0)
        assert abs(s.max_bounce[k] - run.metrics["bounce"]["max"]) < 1e-8


def test_damping_sweep_over_vehicles():
    cars = [halfcar.Vehicle.preset("8x8").replace(cb=c) for c in (15e3, 30e3, 45e3)]
    s = halfcar.sweep(cars, speeds_kmh=[30.0, 60.0], t_end=3.0)
    assert len(s) == 6 and list(s.vehicle) == [0, 0, 1, 1, 2, 2]
    # More damping, less overshoot over the step.
    at30 = s.max_bounce[s.speed_kmh == 30.0]
    assert at30[0] > at30[1] > at30[2]


def test_sweep_refuses_bad_speeds():
    with pytest.raises(ValueError, match="speeds_kmh"):
        halfcar.sweep("8x8", speeds_kmh=[10.0, 0.0])
