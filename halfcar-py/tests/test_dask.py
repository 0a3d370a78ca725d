"""A process-based Dask cluster gives exactly the serial numbers."""

import halfcar
import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

SPEEDS = [20.0, 40.0, 60.0]


def test_local_cluster_map_equals_serial():
    serial = [halfcar.simulate("8x8", "step", v, 5.0) for v in SPEEDS]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        futures = client.map(halfcar.simulate, ["8x8"] * 3, ["step"] * 3, SPEEDS, [5.0] * 3)
        remote = client.gather(futures)
        vehicle = halfcar.Vehicle.preset("6x6")
        shipped = client.gather(client.submit(halfcar.simulate, vehicle, "bump", 30.0, 2.0))
    for a, b in zip(serial, remote):
        for name in a.columns:
            assert np.array_equal(a[name], b[name]), name
        assert a.metrics == b.metrics
    local = halfcar.simulate(vehicle, "bump", 30.0, 2.0)
    assert np.array_equal(local["bounce"], shipped["bounce"])
