"""The sticking cone of Walton's law and the pieces it cuts from the collision arc
(plane geometry at one theta), the cone angle phi and the mu of a cone angle.
"""

from __future__ import annotations

import numpy as np


#: mu above which mu is taken as this (the sliding contribution is O(1/mu))
MU_CAP = 1e100
#: cos phi (:func:`cone`) below which a contact is taken to stick everywhere.  The
#: sliding pieces are then O(cos phi) wide and change every average by at most
#: 0.5 cos phi relative (measured at K = 0.5, 1e-3, 1e-9), below rounding, while the
#: rounding of their widths, amplified by the (mu/K)^2 of the sliding terms, grows
#: as cos phi falls: 1e-15 relative at cos phi = 1e-18, 1e-13 at 1e-20, garbage or
#: NaN beyond (mu = 1e50 at K = 1/2; K = 1e-35 at mu = 0.3).  Above it: < 3e-16.
STICK_ALL = 1e-17


def cone(gen, eps, mu, K, B):
    """(cos phi, sin phi): the direction of the sticking cone's upper edge, slope
    tan phi = mu b / a; phi = pi/2 (sticking everywhere) for mu = inf."""
    a, b = gen.contact(eps, K, B)
    kb = mu * b
    with np.errstate(invalid="ignore", divide="ignore"):
        hyp = np.hypot(a, kb)
        c, s = a / hyp, kb / hyp
    # mu = inf (or so large, or K so small, that no sliding piece shows: STICK_ALL); or
    # B = 1 with mu = 0 (no torque either way)
    vertical = np.isinf(kb) | (hyp == 0) | (a < STICK_ALL * kb)
    return np.where(vertical, 0.0, c), np.where(vertical, 1.0, s)


def _roots(x0, y0, cphi, tsphi, q):
    """The crossings t > 0 of the ray p + t e, e = (cphi, tsphi), with the unit circle:
    (far, near) roots, each NaN where it is not a crossing."""
    pe = x0 * cphi + y0 * tsphi
    disc = pe * pe - q
    sq = np.sqrt(np.maximum(disc, 0.0))
    far = np.where(pe > 0, -q / np.where(pe + sq > 0, pe + sq, 1.0), sq - pe)  # the larger root
    with np.errstate(invalid="ignore", divide="ignore"):
        near = q / far  # the product of the roots is q
    real = disc >= 0
    return np.where(real & (far > 0), far, np.nan), np.where(real & (q > 0) & (pe < 0), near, np.nan)


def _offsets(x0, s0, y0, a2, cphi, tsphi, t):
    """(ccw angle from E_lo = (x0, -s0) to Q = p + t e, ccw angle from Q to E_hi = (x0, s0)).

    Each from the chord Q - E, whose x part t cphi keeps its digits, so a thin
    piece next to a collision edge has an accurate width.  Where x0 < -1 the whole
    circle collides (a2 = pi, E_lo = E_hi = (-1, 0)) and the plain angles are used."""
    dx = t * cphi
    qx, qy = x0 + dx, y0 + t * tsphi
    root = s0 + np.sqrt(np.maximum(1 - qx * qx, 0.0))
    root = np.where(root > 0, root, 1.0)  # zero only on an empty arc (x0 = 1) or a full one
    dy = np.where(qy < 0, dx * (qx + x0) / root, qy + s0)  # Q - E_lo
    coarse = np.mod(np.arctan2(qy, qx) + a2, 2 * np.pi)
    # near the edge (or just short of it, rounded to near 2 pi): the chord form, signed
    edge = x0 >= -1  # the arc has edges at (x0, -+s0)
    near_edge = edge & ((coarse < 1) | (coarse > a2 + np.pi))
    from_lo = np.where(near_edge, np.arctan2(x0 * dy + s0 * dx, 1 + x0 * dx - s0 * dy), coarse)
    dy = np.where(qy > 0, -dx * (qx + x0) / root, qy - s0)  # Q - E_hi
    coarse = np.mod(a2 - np.arctan2(qy, qx), 2 * np.pi)
    near_edge = edge & ((coarse < 1) | (coarse > a2 + np.pi))
    to_hi = np.where(near_edge, np.arctan2(s0 * dx - x0 * dy, 1 + x0 * dx + s0 * dy), coarse)
    return from_lo, to_hi


def pieces(x0, y0, cphi, sphi):
    """The collision arc [-a2, a2] (a2 = arccos(clip(x0, -1, 1)): empty where x0 > 1, the
    whole circle where x0 < -1) cut by the sticking cone with apex (x0, y0) and edges
    along (cphi, +-sphi): up to five pieces (some empty), each as (m, h, sticks, slip
    sign), m its midpoint and h its half-width."""
    s0 = np.sqrt(np.maximum(1 - x0 * x0, 0.0))
    a2 = np.arctan2(s0, x0)
    q = x0 * x0 + y0 * y0 - 1
    crossings, roots = [], []
    for tsphi in (sphi, -sphi):
        for t in _roots(x0, y0, cphi, tsphi, q):
            roots.append(t)
            lo, hi = _offsets(x0, s0, y0, a2, cphi, tsphi, np.nan_to_num(t))
            ok = ~np.isnan(t)
            crossings.append((np.where(ok, np.clip(lo, 0, 2 * a2), 2 * a2), np.where(ok, np.clip(hi, 0, 2 * a2), 0.0)))
    # crossings that occur nowhere (near roots, when every apex is inside) add no piece
    crossings = [c for c, t in zip(crossings, roots) if not np.isnan(t).all()] or crossings[:1]
    lo = np.stack([c[0] for c in crossings], axis=-1)
    hi = np.stack([c[1] for c in crossings], axis=-1)
    order = np.argsort(lo, axis=-1, kind="stable")
    lo, hi = np.take_along_axis(lo, order, -1), np.take_along_axis(hi, order, -1)
    a2e = a2[..., None] * np.ones_like(lo[..., :1])
    start = np.concatenate([np.zeros_like(a2e), lo], axis=-1)  # offsets of the piece starts from E_lo
    end = np.concatenate([lo, 2 * a2e], axis=-1)
    to_hi = np.concatenate([2 * a2e, hi], axis=-1)  # from each start to E_hi
    last = end >= 2 * a2e  # the piece ending at E_hi (and empty ones after it)
    width = np.where(last, np.where(start >= 2 * a2e, 0.0, to_hi), end - start)
    half = np.maximum(width, 0.0) / 2
    mid = np.where(last, a2e - half, -a2e + start + half)
    c, s = np.cos(mid), np.sin(mid)
    g, van = s - y0[..., None], c - x0[..., None]
    sticks = np.abs(g) * cphi[..., None] <= sphi[..., None] * van
    return mid, half, sticks, np.sign(g)


def cone_angle(gen, eps, mu, K, B) -> np.ndarray:
    """phi in [0, pi/2], tan phi = mu b / a: the sticking cone's half-angle (pi/2 at mu = inf)."""
    cphi, sphi = cone(gen, eps, mu, K, B)
    return np.arctan2(sphi, cphi)


def _mu_at(gen, e, phi, K, B):
    """mu of the cone angle phi (inside (0, pi/2)) at eps: tan(phi) a / b."""
    a, b = gen.contact(e, K, B)
    return np.tan(phi) * a / b
