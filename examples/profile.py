"""Writes examples/profile.csv: a stand-in for a measured profile (1 km, rows every 25 cm),
the rails' levels and the alignment in mm, as sums of cosines with seeded random phases
whose amplitudes follow ORE B176's high-disturbance spectra over wavelengths 2-100 m
(sqrt(2 Phi(n) dn) with Phi(n) = 2 S(2 pi n), railvib's convention). Standard library only.

    python3 examples/profile.py > examples/profile.csv
"""

import math
import random

OC, OR, OS, B = 0.8246, 0.0206, 0.4380, 0.75
AV, AA = 1.080e-6, 6.125e-7


def vertical(w):
    return AV * OC**2 / ((w * w + OR**2) * (w * w + OC**2))


def alignment(w):
    return AA * OC**2 / ((w * w + OR**2) * (w * w + OC**2))


def cross(w):
    return AV / B**2 * OC**2 * w * w / ((w * w + OR**2) * (w * w + OC**2) * (w * w + OS**2))


def harmonics(spectrum, rng, length=1000.0):
    dn = 1.0 / length
    out = []
    for k in range(int(length / 100.0), int(length / 2.0) + 1):
        n = k * dn
        phi = 2.0 * spectrum(2.0 * math.pi * n)
        out.append((n, math.sqrt(2.0 * phi * dn), rng.uniform(0.0, 2.0 * math.pi)))
    return out


def at(waves, x):
    return sum(a * math.cos(2.0 * math.pi * n * x + p) for n, a, p in waves)


def main():
    rng = random.Random(2026)
    level, angle, lateral = (harmonics(s, rng) for s in (vertical, cross, alignment))
    print("# A stand-in for a measured profile, written by examples/profile.py:")
    print("# ORE B176 high disturbance, wavelengths 2-100 m, seed 2026.")
    print("distance [m], left [mm], right [mm], alignment [mm]")
    for i in range(4001):
        x = 0.25 * i
        z, phi = at(level, x), at(angle, x)
        # Cross-level over the 1.5 m between the rails' centres.
        left, right = z + 0.75 * phi, z - 0.75 * phi
        print(f"{x:.2f}, {1e3 * left:.4f}, {1e3 * right:.4f}, {1e3 * at(lateral, x):.4f}")


if __name__ == "__main__":
    main()
