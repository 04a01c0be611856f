#!/usr/bin/env python3
"""Whole-process timings of how analyses grow with the model, side by side in one run: the
flexible vehicle and the 4-, 10- and 20-vehicle files of `benches/trains/` (uncoupled copies,
masses perturbed so that no eigenvalue repeats) and the 20 vehicles coupled end to end, for
`rms` (exact and quadrature), `modes` and a 21-speed `sweep`; each figure with its ratio to
the one-vehicle process. With `--compile`, also the compile time of `vehicle!` on each file
(a crate of one macro call under target/scale-compile, its dependencies built first; release
and debug).

    cargo build --release && python3 benches/scale.py [--compile]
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
    ("20 vehicles coupled (140)", "benches/trains/coupled_20.rv"),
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


def compile_times(profile):
    """Seconds of `cargo build` for a crate holding one `vehicle!` call on each file."""
    crate = os.path.join(ROOT, "target", "scale-compile")
    os.makedirs(os.path.join(crate, "src"), exist_ok=True)
    with open(os.path.join(crate, "Cargo.toml"), "w") as f:
        f.write(
            '[package]\nname = "scale-compile"\nversion = "0.0.0"\nedition = "2021"\n'
            "publish = false\n\n[dependencies]\n"
            f'model-macro = {{ path = "{ROOT}/model-macro" }}\n'
            f'model-runtime = {{ path = "{ROOT}/model-runtime" }}\n\n[workspace]\n'
        )
    lib = os.path.join(crate, "src", "lib.rs")
    env = dict(os.environ, RAILVIB_MANIFEST_DIR=ROOT)
    flags = ["--release"] if profile == "release" else []
    build = ["cargo", "build", "--quiet"] + flags
    times = []
    for _, path in FILES:
        with open(lib, "w") as f:
            f.write(f'model_macro::vehicle!(pub V = "{path}");\n')
        subprocess.run(build, cwd=crate, env=env, check=True)
        os.utime(lib)
        start = time.perf_counter()
        subprocess.run(build, cwd=crate, env=env, check=True)
        times.append(time.perf_counter() - start)
    return times


def main():
    print("| command | " + " | ".join(name for name, _ in FILES) + " |")
    print("|---|" + "---|" * len(FILES))
    for label, args in COMMANDS:
        cells, base = [], None
        for name, path in FILES:
            t = timed([RAILVIB] + args + ["--model", path], 7)
            base = base or t
            cells.append(f"{t * 1e3:.0f} ms ({t / base:.0f}x)" if base != t else f"{t * 1e3:.1f} ms")
        print(f"| {label} | " + " | ".join(cells) + " |")
    if "--compile" in sys.argv:
        for profile in ["release", "debug"]:
            times = compile_times(profile)
            cells = [f"{times[0]:.1f} s"] + [f"{t:.1f} s ({t / times[0]:.0f}x)" for t in times[1:]]
            print(f"| `vehicle!` compile, {profile} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
