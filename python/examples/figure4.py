"""Figure 4 of Dumitriu & Dihoru (2021) from Python: the RMS vertical acceleration at the
carbody's centre and above its bogies against speed (20-220 km/h), for the rigid carbody and
the flexible one at four bending frequencies, on the ORE B176 high-disturbance track.

    python python/examples/figure4.py [figure4.png]

Draws the figure with matplotlib when it is installed (``pip install matplotlib``), and
otherwise says so and prints the values at a few speeds.
"""

import sys

import numpy as np

import railvib

VARIANTS = [("rigid", "rigid", None), ("fvb = 6 Hz", "flexible", 6.0), ("fvb = 8 Hz", "flexible", 8.0),
            ("fvb = 10 Hz", "flexible", 10.0), ("fvb = 12 Hz", "flexible", 12.0)]
TITLES = {"centre": "(a) carbody centre", "front": "(b) above the front bogie", "rear": "(c) above the rear bogie"}


def curves():
    """``{label: sweep}``: each variant's RMS at every output over the speeds."""
    speeds = np.arange(20.0, 221.0, 1.0)
    out = {}
    for label, name, fvb in VARIANTS:
        model = railvib.load(name)
        out[label] = model.sweep(speeds, set=None if fvb is None else {"fvb": fvb})
    return out


def main(path="figure4.png"):
    data = curves()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): the values instead")
        print(f"{'variant':<12} {'speed':>6} " + " ".join(f"{p:>8}" for p in TITLES))
        for label, sweep in data.items():
            for k in (80, 130, 180):
                i = int(np.searchsorted(sweep["speed_kmh"], k))
                values = " ".join(f"{sweep[p][i]:8.4f}" for p in TITLES)
                print(f"{label:<12} {sweep['speed_kmh'][i]:6.0f} {values}")
        return
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5), sharey=True)
    for ax, (point, title) in zip(axes, TITLES.items()):
        for label, sweep in data.items():
            ax.plot(sweep["speed_kmh"], sweep[point], label=label)
        ax.set_title(title)
        ax.set_xlabel("speed [km/h]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("RMS vertical acceleration [m/s$^2$]")
    axes[0].legend()
    fig.suptitle("Figure 4: RMS acceleration against speed, rigid carbody against four bending frequencies")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
