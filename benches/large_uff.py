"""Writes a large Universal File and a vehicle reading it, for the whole-process timing of
`railvib check` on a modal body (docs/benchmarks.md): N nodes on a carbody-sized shell (a grid
over the floor, walls and roof of a 26.4 m box), M modes of 3 values a node, in single-precision
fields as FE programs write them.

    python3 benches/large_uff.py DIR [NODES] [MODES]
"""

import math
import os
import sys


def main():
    out = sys.argv[1]
    nodes = int(sys.argv[2]) if len(sys.argv) > 2 else 100_000
    modes = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    os.makedirs(out, exist_ok=True)
    # A grid on the box's surface: along x, and around the section's perimeter.
    around = 40
    along = max(2, nodes // around)
    points = []
    for i in range(along):
        x = -13.2 + 26.4 * i / (along - 1)
        for j in range(around):
            t = 2 * math.pi * j / around
            points.append((x, 1.4 * math.cos(t), 1.5 + 1.5 * math.sin(t)))
    with open(os.path.join(out, "big.unv"), "w") as f:
        f.write("    -1\n  2411\n")
        for n, (x, y, z) in enumerate(points, 1):
            f.write(f"{n:10d}{1:10d}{1:10d}{11:10d}\n{x:25.16E}{y:25.16E}{z:25.16E}\n")
        f.write("    -1\n")
        for m in range(1, modes + 1):
            freq = 0.0 if m <= 6 else 6.0 + 0.5 * m
            f.write("    -1\n    55\n")
            for _ in range(5):
                f.write("NONE" + " " * 76 + "\n")
            f.write(f"{1:10d}{2:10d}{2:10d}{8:10d}{2:10d}{3:10d}\n")
            f.write(f"{2:10d}{4:10d}{1:10d}{m:10d}\n")
            f.write(f"{freq:13.5E}{0.0:13.5E}{0.02:13.5E}{0.0:13.5E}\n")
            k = math.pi * (m % 7 + 1) / 26.4
            lines = []
            for n, (x, y, z) in enumerate(points, 1):
                w = math.cos(k * x) * (1.0 + 0.1 * y)
                lines.append(f"{n:10d}\n{0.0:13.5E}{0.01 * w:13.5E}{w:13.5E}\n")
            f.write("".join(lines))
            f.write("    -1\n")
    with open(os.path.join(out, "big.rv"), "w") as f:
        f.write(
            'vehicle big "a carbody read from a large Universal File"\n'
            'param k = 1e6 [N/m] "suspension stiffness"\n'
            "body car: modal { file = \"big.unv\" modes = frequency < 20 Hz zeta = 0.02 "
            "pick = nearest 0.5 mass = 30000 inertia = 1.5e6 length = 26.4 bounce z pitch th }\n"
            "input front at 9.5\ninput rear at -9.5\n"
            "vertical f { between car at 9.5 height 0 side 0 and front at = 9.5 stiffness = k }\n"
            "vertical r { between car at -9.5 height 0 side 0 and rear at = -9.5 stiffness = k }\n"
            "output centre on car at 0\n"
        )


if __name__ == "__main__":
    main()
