"""Independent numerical reference for the collision averages.

The collision map is A1a-f solved numerically (numpy.linalg.solve at every
quadrature node), never the SymPy solution; the theta-alpha integrals are
tensor Gauss-Legendre rules over theta in [0, pi] and alpha in
[-alpha2, alpha2] with the exact alpha2 = arccos(R sin 2 theta) (eq 15).
Units: D = 1, v' = 1, so D gamma = 2 sqrt(2) R.
"""

from __future__ import annotations

import numpy as np


def collision_map(VAN, VAP, VBN, VBP, wA, wB, K=0.5, eps=0.8, B=0.0, D=1.0):
    """Post-collision (V*_AN, V*_AP, V*_BN, V*_BP, w*_A, w*_B) from A1a-f."""
    h = K * D / 2
    M = np.array([
        [1, 0, 1, 0, 0, 0],  # A1a
        [0, 1, 0, 1, 0, 0],  # A1b
        [0, -1, 0, 0, h, 0],  # A1c
        [0, 0, 0, 1, 0, h],  # A1d
        [-1, 0, 1, 0, 0, 0],  # A1e
        [0, 1, 0, -1, D / 2, D / 2],  # A1f: slip after
    ], dtype=float)
    slip = VAP - VBP + D / 2 * (wA + wB)
    rhs = np.stack([VAN + VBN, VAP + VBP, h * wA - VAP, h * wB + VBP, eps * (VAN - VBN), B * slip], axis=-1)
    return np.moveaxis(np.linalg.solve(M, rhs[..., None])[..., 0], -1, 0)


def _nodes(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return x, w


def averages(R, eps, n=48, K=0.5, B=0.0):
    """dM1/m, dM2/m, dE/m and w'^2 at (R, eps), by quadrature (v' = D = 1)."""
    x, wq = _nodes(n)
    theta = np.pi / 2 * (x + 1)
    wt = np.pi / 2 * wq
    a2 = np.arccos(R * np.sin(2 * theta))
    alpha = a2[:, None] * x[None, :]
    wa = a2[:, None] * wq[None, :]
    th = theta[:, None] * np.ones_like(x)[None, :]
    weight = wt[:, None] * wa
    u = 2 * np.sqrt(2) * R  # D gamma
    Omega = -u / 2  # mean spin, eq 6 (D = 1)
    VAN = -u * np.sin(th) * np.cos(th) + np.sqrt(2) * np.cos(alpha)
    VAP = u * np.sin(th) ** 2 + np.sqrt(2) * np.sin(alpha)
    zero = np.zeros_like(VAN)

    def avg(f):
        return (f * weight).sum() / weight.sum()

    vAN, vAP, vBN, vBP, _, _ = collision_map(VAN, VAP, zero, zero, Omega + zero, Omega + zero, K, eps, B)
    dM1 = avg(-vBN * np.cos(th) + vBP * np.sin(th))
    dM2 = avg(-vBN * np.sin(th) - vBP * np.cos(th))
    dE = avg((VAN**2 + VAP**2 - vAN**2 - vAP**2 - vBN**2 - vBP**2) / 2)

    def spin_fluct(w):
        total = 0.0
        for sa in (1, -1):
            for sb in (1, -1):
                *_, wBs = collision_map(VAN, VAP, zero, zero, Omega + sa * w + zero, Omega + sb * w + zero, K, eps, B)
                total = total + avg((wBs - Omega) ** 2) / 4
        return total

    a0 = spin_fluct(0.0)  # <(w*_B - Omega)^2> = a0 + b w'^2
    b = spin_fluct(1.0) - a0
    return {"dM1": dM1, "dM2": dM2, "dE": dE, "w2": a0 / (1 - b)}
