#!/usr/bin/env python3
"""numpy baseline: RMS vertical acceleration of the flexible vehicle (docs/model.md, defaults) at
20..220 km/h in 1 km/h steps, computed the way a careful researcher would: matrices built per
element from docs/model.md section 3, speed-independent receptances solved once on a fine uniform
grid (batched), then per speed the delays and the ORE B176 spectrum, trapezoid rule.

Writes CSV (speed_kmh,centre,front,rear) to stdout. Not part of the test suite; run by
benches/compare.py.
"""
import sys

import numpy as np

# Parameters (docs/model.md section 5).
mc, Jc, Lc, ac, hc = 34000.0, 1963840.0, 26.4, 9.5, 1.3
mb, Jb, ab, hb = 3200.0, 2048.0, 1.28, 0.2
kzc, zeta_c, kxc, cxc, kthc, cthc = 0.6e6, 0.12, 2.0e6, 25e3, 128e3, 1e3
kzb, zeta_b, fvb, cmc = 1.1e6, 0.22, 8.0, 53117.0
czc = zeta_c * np.sqrt(4 * kzc * mc) / 2
czb = zeta_b * np.sqrt(4 * kzb * mb) / 2

# First free-free bending mode (docs/model.md section 4).
bl = 4.730040744862704
beta = bl / Lc
g = (np.sin(bl) - np.sinh(bl)) / (np.cos(bl) - np.cosh(bl))


def X(xi):
    x = beta * (xi + Lc / 2)
    return np.sin(x) + np.sinh(x) - g * (np.cos(x) + np.cosh(x))


def dX(xi):
    x = beta * (xi + Lc / 2)
    return beta * (np.cos(x) + np.cosh(x) - g * (np.sinh(x) - np.sin(x)))


xs = np.linspace(0.0, Lc, 200001)
mmc = mc / Lc * np.trapezoid(X(xs - Lc / 2) ** 2, xs)
kmc = (2 * np.pi * fvb) ** 2 * mmc

# Coordinates: zc thc Tc bogie1.z bogie1.th bogie2.z bogie2.th; inputs: axles 1..4.
n, ni = 7, 4
M = np.diag([mc, Jc, mmc, mb, Jb, mb, Jb])
K = np.zeros((n, n)); C = np.zeros((n, n))
Ku = np.zeros((n, ni)); Cu = np.zeros((n, ni))
K[2, 2] += kmc; C[2, 2] += cmc


def element(a, b, k, c):
    global K, C, Ku, Cu
    K += k * np.outer(a, a); C += c * np.outer(a, a)
    Ku += k * np.outer(a, b); Cu += c * np.outer(a, b)


for i, xi in enumerate([ac, -ac]):
    zb, thb = 3 + 2 * i, 4 + 2 * i
    for s, j in [(ab, 2 * i), (-ab, 2 * i + 1)]:
        a = np.zeros(n); a[zb] = 1; a[thb] = s
        b = np.zeros(ni); b[j] = -1
        element(a, b, 2 * kzb, 2 * czb)
    a = np.zeros(n); a[zb] = 1; a[0] = -1; a[1] = -xi; a[2] = -X(xi)
    element(a, np.zeros(ni), 2 * kzc, 2 * czc)
    a = np.zeros(n); a[1] = hc; a[2] = hc * dX(xi); a[thb] = hb
    element(a, np.zeros(ni), 2 * kxc, 2 * cxc)
    a = np.zeros(n); a[thb] = 1; a[1] = -1; a[2] = -dX(xi)
    element(a, np.zeros(ni), 2 * kthc, 2 * cthc)

O = np.array([[1, xi, X(xi)] + [0] * 4 for xi in [0.0, ac, -ac]], dtype=float)
positions = np.array([ac + ab, ac - ab, -ac + ab, -ac - ab])

# Speed-independent receptances on a fine uniform grid, one batched solve.
df, fmax = 0.005, 100.0
f = np.arange(0.0, fmax + df / 2, df)
w = 2 * np.pi * f
D = K[None] - w[:, None, None] ** 2 * M[None] + 1j * w[:, None, None] * C[None]
B = -(Ku[None] + 1j * w[:, None, None] * Cu[None])
H = np.linalg.solve(D, B)                 # (nf, n, ni)
Y = np.einsum("on,fnj->foj", O, H)        # (nf, 3, ni)

A, Oc, Or = 1.080e-6, 0.8246, 0.0206
out = ["speed_kmh,centre,front,rear"]
for v_kmh in range(20, 221):
    V = v_kmh / 3.6
    tau = (positions.max() - positions) / V
    e = np.exp(-1j * w[:, None] * tau[None, :])          # (nf, ni)
    y = np.einsum("foj,fj->fo", Y, e)
    G = A * Oc**2 * V**3 / ((w**2 + (V * Oc) ** 2) * (w**2 + (V * Or) ** 2))
    integrand = (G * w**4)[:, None] * np.abs(y) ** 2 / np.pi
    var = np.trapezoid(integrand, w, axis=0)
    out.append(f"{v_kmh}," + ",".join(repr(float(x)) for x in np.sqrt(var)))
sys.stdout.write("\n".join(out) + "\n")
