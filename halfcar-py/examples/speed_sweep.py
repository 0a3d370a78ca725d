"""Peak bounce and pitch of the 8x8 over the paper's 0.1 m step, 5 to 100 km/h: one
`halfcar.sweep` call (SIMD lanes on every core) into a pandas DataFrame, and a figure.

    pip install pandas matplotlib && python speed_sweep.py [OUT.png]
"""

import sys

import halfcar
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out="speed_sweep.png"):
    speeds = [5.0 * k for k in range(1, 21)]  # km/h
    sweep = halfcar.sweep("8x8", speeds_kmh=speeds, road="step", t_end=5.0, dt=1e-3)
    df = sweep.to_pandas()
    print(df.to_string(index=False))

    fig, (bounce, pitch) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    bounce.plot(df["speed_kmh"], df["max_bounce"] * 1e3, "o-")
    bounce.set_ylabel("peak bounce (mm)")
    bounce.set_title("8x8 (Table 1) over a 0.1 m step")
    pitch.plot(df["speed_kmh"], df["max_abs_pitch"] * 1e3, "o-", color="C1")
    pitch.set_ylabel("peak |pitch| (mrad)")
    pitch.set_xlabel("speed (km/h)")
    for ax in (bounce, pitch):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return df


if __name__ == "__main__":
    main(*sys.argv[1:])
