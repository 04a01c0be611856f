#!/usr/bin/env python3
"""Whole-process timings of how analyses grow with the model, side by side in one run: the
flexible vehicle and the 4-, 10- and 20-vehicle files of `benches/trains/` (uncoupled copies,
masses perturbed so that no eigenvalue repeats), for `rms` (exact and quadrature), `modes` and
a 21-speed `sweep`; each figure with its ratio to the one-vehicle process.

    cargo build --release && python3 benches/scale.py [--quick]

`--quick` skips the quadrature of the 20-vehicle file (tens of seconds per run).
"""
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RAILVIB = os.path.join(ROOT, "target", "release", "railvib")
FILES = [
    ("1 vehicle (7 coordinates)", "models/flexible.rv"),
    ("4 vehicles (28)", "benches/trains/vehicles_4.rv"),
    ("10 vehicles (70)", "benches/trains/vehicles_10.rv"),
    ("20 vehicles (140)", "benches/trains/vehicles_20.rv"),
]
COMMANDS = [
    ("rms, exact", ["rms", "--speed", "160", "--method", "exact"]),
    ("rms, quadrature", ["rms", "--speed", "160", "--method", "quadrature"]),
    ("modes", ["modes"]),
    ("sweep, 21 speeds, exact", ["sweep", "--speed", "20:220:10", "--method", "exact"]),
]


def timed(cmd, repeat):
    """Median wall time (s) over `repeat` runs."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    quick = "--quick" in sys.argv
    print("| command | " + " | ".join(name for name, _ in FILES) + " |")
    print("|---|" + "---|" * len(FILES))
    for label, args in COMMANDS:
        cells, base = [], None
        for name, path in FILES:
            if quick and "quadrature" in label and "20" in name:
                cells.append("skipped")
                continue
            slow = "quadrature" in label and ("10" in name or "20" in name)
            t = timed([RAILVIB] + args + ["--model", path], 1 if slow else 7)
            base = base or t
            cells.append(f"{t * 1e3:.0f} ms ({t / base:.0f}x)" if base != t else f"{t * 1e3:.1f} ms")
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
