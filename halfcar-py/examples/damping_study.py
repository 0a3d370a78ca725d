"""How the damping of every axle changes the 8x8's ride over the 0.1 m step: peak bounce and
pitch at three speeds for dampers from 10 to 60 kN·s/m (one sweep of 18 vehicles x 3 speeds),
and the undamped and damped modes of the softest and the firmest.

    python damping_study.py
"""

import halfcar
import numpy as np


def main():
    base = halfcar.Vehicle.preset("8x8")
    dampers = np.linspace(10e3, 60e3, 18)  # N·s/m, on every axle
    cars = [base.replace(cb=float(c), name=f"cb={c / 1e3:.1f} kN·s/m") for c in dampers]
    speeds = [20.0, 40.0, 80.0]  # km/h
    s = halfcar.sweep(cars, speeds_kmh=speeds, road="step", t_end=5.0)
    bounce = s.max_bounce.reshape(len(cars), len(speeds))
    pitch = s.max_abs_pitch.reshape(len(cars), len(speeds))
    print("cb (kN·s/m)  " + "  ".join(f"bounce@{v:.0f} (mm)  pitch@{v:.0f} (mrad)" for v in speeds))
    for c, b, p in zip(dampers, bounce, pitch):
        row = "  ".join(f"{bi * 1e3:15.2f}  {pi * 1e3:15.2f}" for bi, pi in zip(b, p))
        print(f"{c / 1e3:11.1f}  {row}")
    best = dampers[np.argmin(bounce, axis=0)]
    for v, c in zip(speeds, best):
        print(f"least peak bounce at {v:.0f} km/h: cb = {c / 1e3:.1f} kN·s/m")
    for car in (cars[0], cars[-1]):
        m = halfcar.modes(car)
        print(car.name, "natural frequencies (Hz):", np.round(m.natural_frequencies_hz, 3),
              "damping ratios:", np.round(m.damping_ratios, 3))
    return dampers, bounce, pitch


if __name__ == "__main__":
    main()
