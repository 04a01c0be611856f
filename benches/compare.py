#!/usr/bin/env python3
"""Whole-process timings, side by side in one run: the 201-speed sweep of the flexible model
by railvib (exact RMS and adaptive quadrature) against the numpy baseline, and `reproduce`.
Checks that the sweeps agree (1e-4 relative) and prints the ratios.

    cargo build --release && pip install numpy && python3 benches/compare.py
"""
import csv
import io
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RAILVIB = os.path.join(ROOT, "target", "release", "railvib")


def timed(cmd, repeat):
    """Median wall time (s) over `repeat` runs, and the last run's standard output."""
    times, out = [], ""
    for _ in range(repeat):
        start = time.perf_counter()
        out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def rows(text):
    table = list(csv.reader(io.StringIO(text)))
    keep = [i for i, h in enumerate(table[0]) if h != "method"]
    return [[float(r[i]) for i in keep] for r in table[1:]]


def main():
    sweep = [RAILVIB, "sweep", "--model", "flexible", "--speed", "20:220:1"]
    t_np, out_np = timed([sys.executable, "benches/numpy_sweep.py"], 5)
    t_exact, out_exact = timed(sweep + ["--method", "exact"], 20)
    t_quad, out_quad = timed(sweep + ["--method", "quadrature"], 3)
    with tempfile.TemporaryDirectory() as d:
        t_rep, _ = timed([RAILVIB, "reproduce", "--out", d], 3)
    a, b, c = rows(out_np), rows(out_exact), rows(out_quad)
    diff_np = max(abs(x / y - 1) for ra, rb in zip(a, b) for x, y in zip(ra[1:], rb[1:]))
    diff_quad = max(abs(x / y - 1) for ra, rb in zip(c, b) for x, y in zip(ra[1:], rb[1:]))
    print(f"201-speed sweep, flexible model, whole process (median):")
    print(f"  numpy baseline          {t_np * 1e3:9.1f} ms")
    print(f"  railvib, exact          {t_exact * 1e3:9.1f} ms   {t_np / t_exact:7.1f}x faster than numpy")
    print(f"  railvib, quadrature     {t_quad * 1e3:9.1f} ms   {t_np / t_quad:7.1f}x faster than numpy")
    print(f"  agreement: numpy vs exact {diff_np:.1e}, quadrature vs exact {diff_quad:.1e} (relative)")
    print(f"railvib reproduce, whole process (median): {t_rep * 1e3:.0f} ms")
    if diff_np > 1e-4 or diff_quad > 1e-6:
        sys.exit("results disagree")


if __name__ == "__main__":
    main()
