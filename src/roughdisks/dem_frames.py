"""What a sheared-disk run's output files measure (roughdisks.dem runs LAMMPS): the
steady-state cut (MSER-5), the saved frames, pairs near contact, impacts, the hexatic
order psi6, the radial distribution and its contact value, in the units of dem (D = 1)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

RDF_BIN = 0.005  # width of the radial distribution's bins (D)
RDF_CUTOFF = 1.5  # its range (D)
CHI_FIT = 0.06  # chi_measured: g(r) fitted by a quadratic over D < r < D + CHI_FIT, taken at r = D


def mser5(x: np.ndarray) -> int:
    """MSER-5 truncation: the start (a multiple of 5) that minimises the standard error
    of the mean of what remains, searched over the first half of the series."""
    n = len(x) // 5
    b = x[: 5 * n].reshape(n, 5).mean(axis=1)
    best, start = math.inf, 0
    for d in range(n // 2):
        tail = b[d:]
        se = tail.var() / len(tail) ** 2
        if se < best:
            best, start = se, d
    return 5 * start


def _frames(path: Path, disks: int):
    """(box, data) per saved frame: box = (xlo, xhi, ylo, yhi, xy), data = id x y vx vy omegaz."""
    text = path.read_text().split("ITEM: TIMESTEP")[1:]
    boxes, data = [], []
    for chunk in text:
        lines = chunk.splitlines()
        bounds = [list(map(float, lines[i].split())) for i in (5, 6)]
        xlo_b, xhi_b, xy = bounds[0]
        ylo, yhi = bounds[1][:2]
        xlo, xhi = xlo_b - min(0.0, xy), xhi_b - max(0.0, xy)  # LAMMPS prints the bounding box
        boxes.append((xlo, xhi, ylo, yhi, xy))
        data.append(np.array(" ".join(lines[9: 9 + disks]).split(), dtype=float).reshape(disks, 6))
    return boxes, data


def _pairs(f: np.ndarray, box, cutoff: float):
    """Every ordered pair (i, j), i != j, of a frame's disks closer than ``cutoff`` in the
    sheared periodic box (the nearest image), with the vector (dx, dy) from j to i; through a
    k-d tree of the disks and their 8 neighbouring images (memory and time ~ N, not N^2)."""
    from scipy.spatial import cKDTree

    xlo, xhi, ylo, yhi, xy = box
    lx, ly = xhi - xlo, yhi - ylo
    n = len(f)
    shifts = np.array([(a * lx + b * xy, b * ly) for b in (-1, 0, 1) for a in (-1, 0, 1)])
    pos = f[:, 1:3]
    images = (pos[None, :, :] + shifts[:, None, :]).reshape(-1, 2)
    found = cKDTree(pos).sparse_distance_matrix(cKDTree(images), cutoff, output_type="ndarray")
    i, k = found["i"].astype(int), found["j"].astype(int)
    j = k % n
    keep = i != j
    i, k, j = i[keep], k[keep], j[keep]
    d = pos[i] - images[k]
    return i, j, d[:, 0], d[:, 1]


def _impacts(boxes, frames, psi6_cutoff: float):
    """From the frames: at each new contact, from the frame before it, the contact angle
    theta in [0, pi] (A above B), the approach angle alpha of the relative fluctuation, its
    speed, and the two halves of the contact slip along p: the relative fluctuation velocity
    w.p and the spins' part (D/2)(omega_A - Omega + omega_B - Omega), Omega the frame's mean
    spin, and the two spin fluctuations omega_A - Omega, omega_B - Omega; and per frame the hexatic order |<psi6>| (neighbours closer than ``psi6_cutoff``)."""
    theta, alpha, w_rel, slip_v, slip_w, spin_a, spin_b, psi6 = [], [], [], [], [], [], [], []
    prev_pairs, prev = {}, None
    for box, f in zip(boxes, frames):
        i, j, dx, dy = _pairs(f, box, max(1.0, psi6_cutoff))
        r2 = dx * dx + dy * dy
        bond = r2 < psi6_cutoff**2
        angle = np.arctan2(dy[bond], dx[bond])
        count = np.bincount(i[bond], minlength=len(f))
        bonds = np.bincount(i[bond], np.cos(6 * angle), len(f)) + 1j * np.bincount(i[bond], np.sin(6 * angle), len(f))
        psi6.append(float(abs(np.mean(np.where(count > 0, bonds / np.maximum(count, 1), 0)))))
        touch = (r2 < 1.0) & (i < j)
        pairs = {(a, b): (ddx, ddy) for a, b, ddx, ddy in zip(i[touch].tolist(), j[touch].tolist(),
                                                              dx[touch].tolist(), dy[touch].tolist())}
        if prev is not None:
            pf = prev
            slope, icpt = np.polyfit(pf[:, 2], pf[:, 3], 1)
            spin = pf[:, 5] - pf[:, 5].mean()
            for (a, b) in sorted(pairs.keys() - prev_pairs.keys()):
                ddx, ddy = pairs[a, b]  # vector from b to a, now; direction at impact
                if ddy < 0:
                    a, b, ddx, ddy = b, a, -ddx, -ddy
                th = math.atan2(ddy, ddx)
                u_a = pf[a, 3] - (slope * pf[a, 2] + icpt)
                u_b = pf[b, 3] - (slope * pf[b, 2] + icpt)
                w = np.array([u_a - u_b, pf[a, 4] - pf[b, 4]])
                n = -np.array([math.cos(th), math.sin(th)])  # from A to B
                p = np.array([math.sin(th), -math.cos(th)])  # z x n: slip of A's contact point = w.p + (D/2)(wA + wB)
                theta.append(th)
                alpha.append(math.atan2(w @ p, w @ n))
                w_rel.append(float(np.hypot(*w)))
                slip_v.append(float(w @ p))
                slip_w.append(0.5 * float(spin[a] + spin[b]))
                spin_a.append(float(spin[a]))
                spin_b.append(float(spin[b]))
        prev_pairs, prev = pairs, f
    return {"theta": np.array(theta), "alpha": np.array(alpha), "w_rel": np.array(w_rel),
            "slip_v": np.array(slip_v), "slip_w": np.array(slip_w), "spin_a": np.array(spin_a),
            "spin_b": np.array(spin_b), "psi6": np.array(psi6)}


def _rdf(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """LAMMPS' ``compute rdf`` blocks (fix ave/time mode vector): (timesteps, r, g[block, bin])."""
    steps, g, r, rows = [], [], None, None
    for line in path.read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        words = line.split()
        if rows is None or len(rows) == nrows:
            if rows is not None:
                g.append([w[2] for w in rows])
                r = np.array([w[1] for w in rows])
            steps.append(int(words[0]))
            nrows, rows = int(words[1]), []
        else:
            rows.append([float(v) for v in words])
    if rows is not None and len(rows) == nrows:
        g.append([w[2] for w in rows])
        r = np.array([w[1] for w in rows])
    return np.array(steps[:len(g)]), r, np.array(g)


def contact_value(r: np.ndarray, g: np.ndarray, delta: float = CHI_FIT) -> float:
    """chi: the radial distribution g(r) at contact, from a least-squares quadratic in r - D over
    the bins whose centres lie in D < r < D + delta, evaluated at r = D (D = 1)."""
    sel = (r > 1) & (r < 1 + delta)
    return float(np.polyval(np.polyfit(r[sel] - 1, g[sel], 2), 0.0))


def _moments(x: np.ndarray) -> float:
    return float(np.mean(x**4) / np.mean(x**2) ** 2)


def _theory_mean_sin2theta(R: float, n: int = 2000) -> float:
    """<sin 2 theta> over the report's collision domain (weight 2 alpha2(theta) in theta)."""
    t = (np.arange(n) + 0.5) * math.pi / n
    a2 = np.arccos(np.clip(R * np.sin(2 * t), -1, 1))
    return float(np.sum(np.sin(2 * t) * a2) / np.sum(a2))
