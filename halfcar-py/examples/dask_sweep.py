"""The speed sweep of speed_sweep.py on dask.distributed: each worker process runs one
`halfcar.simulate` per speed (and, the way to go for many runs, one `halfcar.sweep` per chunk
of speeds); vehicles and results travel by pickle. The numbers are exactly the serial ones.

Here a LocalCluster of two worker processes; on a real cluster install halfcar on every
worker and pass the scheduler's address instead: `Client("tcp://scheduler-host:8786")`.

    pip install "dask[distributed]" pandas && python dask_sweep.py
"""

import halfcar
import numpy as np
from dask.distributed import Client, LocalCluster


def main():
    vehicle = halfcar.Vehicle.preset("8x8")
    speeds = [5.0 * k for k in range(1, 21)]  # km/h
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        # One run per task: the full Run (every sample as numpy arrays) comes back.
        n = len(speeds)
        runs = client.gather(client.map(halfcar.simulate, [vehicle] * n, ["step"] * n,
                                        speeds, [5.0] * n))
        # One sweep per chunk: four runs at a time in SIMD lanes on the worker.
        chunks = [speeds[k:k + 5] for k in range(0, n, 5)]
        sweeps = client.gather([client.submit(halfcar.sweep, vehicle, c, "step", 5.0)
                                for c in chunks])
    peaks = np.array([r.metrics["bounce"]["max"] for r in runs])
    serial = np.array([halfcar.simulate(vehicle, "step", v, 5.0).metrics["bounce"]["max"]
                       for v in speeds])
    assert np.array_equal(peaks, serial), "a worker computed other numbers"
    swept = np.concatenate([s.max_bounce for s in sweeps])
    for v, p, q in zip(speeds, peaks, swept):
        print(f"{v:5.1f} km/h  peak bounce {p * 1e3:8.3f} mm (simulate)  {q * 1e3:8.3f} mm (sweep)")
    return peaks, swept


if __name__ == "__main__":
    main()
