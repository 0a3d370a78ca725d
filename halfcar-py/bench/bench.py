"""Python against Rust, in one process: a 10 s 8x8 `simulate` (RK4, dt = 1 ms, every sample
into numpy) and the 64-run `sweep` of halfcar-bench's `batch` benchmark (8 speeds x 8 damping
sets, 2 s at dt = 1e-4), each against the same Rust call timed inside the module
(`_rust_simulate_seconds`, `_rust_sweep_seconds`). The fastest of several runs (the least
disturbed by other work on the machine), and the median; install a release
build first (HALFCAR_PY_PROFILE=release halfcar-py/tests/run.sh, or pip install ./halfcar-py).

    python bench.py [REPEAT]
"""

import statistics
import sys
import timeit

import halfcar


def figures(times):
    return min(times), statistics.median(times)


def report(what, py, rust, target):
    (py_min, py_med), (rust_min, rust_med) = figures(py), figures(rust)
    print(f"{what}: python {py_min * 1e3:.2f} ms (median {py_med * 1e3:.2f}), rust "
          f"{rust_min * 1e3:.2f} ms (median {rust_med * 1e3:.2f}), ratio {py_min / rust_min:.3f} "
          f"(median {py_med / rust_med:.3f}; target {target})")


def main(repeat=31):
    repeat = int(repeat)
    halfcar.simulate("8x8", t_end=1.0)  # warm up
    py = timeit.repeat(lambda: halfcar.simulate("8x8", road="step", speed_kmh=40.0,
                                                 t_end=10.0, dt=1e-3, method="rk4"),
                       number=1, repeat=repeat)
    rust = halfcar._rust_simulate_seconds("8x8", "step", 40.0, 10.0, 1e-3, "rk4", repeat)
    report("simulate 8x8 10 s rk4", py, rust, "<= 1.1")

    cars = [halfcar.Vehicle.preset("8x8").replace(cb=14e3 + 4e3 * d) for d in range(8)]
    speeds = [10.0 + 10.0 * s for s in range(8)]
    # Damper-major, as the Rust reference builds them: the same 64 runs in the same batches.
    py = timeit.repeat(lambda: halfcar.sweep(cars, speeds_kmh=speeds, road="step", t_end=2.0,
                                             dt=1e-4), number=1, repeat=repeat)
    rust = halfcar._rust_sweep_seconds(repeat)
    report("sweep of 64 runs vs par_sweep", py, rust, "within 1.1")


if __name__ == "__main__":
    main(*sys.argv[1:])
