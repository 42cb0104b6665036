"""Run-time tables of the rheology (roughdisks.rheology) without a fluctuation source: for
one contact law (epsilon, mu, B, K, g0), the dimensionless state over the concentration and
the shape of the velocity gradient, built once from the direct solve and kept in memory and
on disk (the derivation cache, as roughdisks.kinetic_table), so that a solver's cells cost
an interpolation instead of a Newton solve each.

The structure used.  Homogeneity: without a source sigma(lambda L) = lambda^2 sigma(L), so
the state is tabled in units of the rate scale |L| (Frobenius) and the diameter D.
Objectivity: each L is rotated into the frame of its strain rate's principal axes, the
extension axis x and the compression axis y (L' = R^T L R = [[div + dev, -w], [w, div - dev]],
dev >= 0), and reflected x -> -x where its vorticity w < 0 (which flips sigma_xy and the
mean spin).  The unit vector u = (div, dev, w) / |(div, dev, w)| is then a point of a sphere;
its angular distance delta from uniaxial compression (-1, 1, 0)/sqrt 2 and its azimuth zeta
about it (the shape parameters) satisfy cos delta = -(div - dev) / |L|, the compression as a
fraction of the rate scale, and tan zeta = sqrt 2 w / (div + dev).  The state depends on
(C, delta, zeta) and the law only.

Tabled: log(tr P C^2), (Pxx - Pyy) / tr P, Pxy / tr P (P = -sigma / (rho h C) in units of
D^2 |L|^2, the pressure tensor in the frame), log(tr M C^2) (the fluctuations' second
moment), log(W C^2) and Omega / |L| (the spins, where collisions exert a torque) and
log(collision rate / |L|): a 3-D Chebyshev series over C in [C_MIN, C_TABLE],
delta in [0, acos COMPRESSION_MIN] and zeta in [0, pi], fitted on NODES Chebyshev points
(the direct solves, the build), then sampled on GRID evenly spaced points, evaluated by
trilinear interpolation (the run time).  Cells with less compression, C < C_MIN or
C > C_TABLE, a source, or a law with no table are solved directly (roughdisks.rheology);
docs/rheology.md gives the measured accuracy.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import store
from .kinetic_table import C_TABLE, _from_values, _points  # Chebyshev points of the first kind, and
# values there -> coefficients

#: cells whose compression -d_min / |L| is below this are solved directly (d_min the strain
#: rate's lowest eigenvalue): near no compression the state is not smooth in the shape
COMPRESSION_MIN = 0.3
#: cells below this concentration are solved directly (the state's dependence on C steepens)
C_MIN = 0.2
#: Chebyshev points of the build in (C, delta, zeta)
NODES = (10, 12, 12)
#: evenly spaced points of the run-time grid in (C, delta, zeta)
GRID = (49, 65, 65)
#: a batch of at least this many tabled cells at one law builds its table
TABLE_MIN = 64
#: the tabled fields (FIELDS[:5] always; the spins' where collisions exert a torque)
FIELDS = ("log_trP", "aniso", "shear", "log_trM", "log_rate", "log_W", "Omega")
DELTA_MAX = math.acos(COMPRESSION_MIN)
_E1 = np.array([-1.0, 1.0, 0.0]) / math.sqrt(2)  # uniaxial compression along y
_E2 = np.array([1.0, 1.0, 0.0]) / math.sqrt(2)
_E3 = np.array([0.0, 0.0, 1.0])
_RANGES = ((C_MIN, C_TABLE), (0.0, DELTA_MAX), (0.0, math.pi))

_LOG = logging.getLogger("roughdisks")
_TABLES: dict = {}
_BUILDING: set = set()  # the keys of the tables being built (their nodes are solved directly)


def forget() -> None:
    """Drop the tables kept in memory (those on disk stay)."""
    _TABLES.clear()


@lru_cache(maxsize=1)
def _source_hash() -> str:
    """sha256 of the code a table depends on: this file, rheology.py, kinetic.py and the
    generated module's inputs."""
    from .generated import kinetic as gen

    here = Path(__file__)
    source = b"".join(here.with_name(n).read_bytes() for n in ("rheology_table.py", "rheology.py", "kinetic.py"))
    return hashlib.sha256(source + gen.INPUTS_SHA256.encode()).hexdigest()


def _key(epsilon: float, mu: float, B: float, K: float, g0: str) -> str:
    text = f"rheology table\n{_source_hash()}\n{NODES} {COMPRESSION_MIN!r} {C_MIN!r}\n{epsilon!r} {mu!r} {B!r} {K!r} {g0}"
    return hashlib.sha256(text.encode()).hexdigest()


def frame(L: np.ndarray):
    """For gradients L (n, 2, 2): (|L|, cos and sin of the frame's angle, the reflection's
    sign (+1 or -1), delta, zeta, the compression cos delta)."""
    Dxx, Dyy, Dxy = L[:, 0, 0], L[:, 1, 1], (L[:, 0, 1] + L[:, 1, 0]) / 2
    div, dev, w = (Dxx + Dyy) / 2, np.hypot((Dxx - Dyy) / 2, Dxy), (L[:, 1, 0] - L[:, 0, 1]) / 2
    theta = np.arctan2(2 * Dxy, Dxx - Dyy) / 2  # the extension axis
    norm = np.sqrt(div * div + dev * dev + w * w)
    with np.errstate(invalid="ignore", divide="ignore"):
        kappa = (dev - div) / (math.sqrt(2) * norm)
    delta = np.arccos(np.clip(kappa, -1, 1))
    zeta = np.arctan2(math.sqrt(2) * np.abs(w), div + dev)  # the azimuth of u about _E1, from _E2 to _E3
    return math.sqrt(2) * norm, np.cos(theta), np.sin(theta), np.where(w < 0, -1.0, 1.0), delta, zeta, kappa


def state(tab: "Table", fr: tuple, C: np.ndarray, inside: np.ndarray):
    """The tabled cells' state, as roughdisks.rheology's direct path has it: (P (n, 2, 2) in
    units of D^2, tr M in units of D^2, W, Omega, the collision rate), each in SI units of
    the cell's rate scale |L|; ``fr`` the cells' :func:`frame`, C (n,) their concentrations,
    ``inside`` where the table serves (the rest: zeros)."""
    n = len(C)
    s, c, sn, sign, delta, zeta, _ = (v[inside] for v in fr)
    v = tab.values(C[inside], delta, zeta)
    Ci = C[inside]
    trP = np.exp(v["log_trP"]) / Ci**2
    Pxx, Pyy, Pxy = trP * (1 + v["aniso"]) / 2, trP * (1 - v["aniso"]) / 2, sign * trP * v["shear"]
    # P = R P' R^T, R = [[c, -sn], [sn, c]]
    cc, ss, cs = c * c, sn * sn, c * sn
    s2 = s * s
    P = np.zeros((n, 2, 2))
    P[inside, 0, 0] = (cc * Pxx - 2 * cs * Pxy + ss * Pyy) * s2
    P[inside, 1, 1] = (ss * Pxx + 2 * cs * Pxy + cc * Pyy) * s2
    P[inside, 0, 1] = P[inside, 1, 0] = (cs * (Pxx - Pyy) + (cc - ss) * Pxy) * s2
    trM, W, Omega, rate = np.zeros(n), np.full(n, np.nan), np.full(n, np.nan), np.zeros(n)
    trM[inside] = np.exp(v["log_trM"]) / Ci**2 * s2
    rate[inside] = np.exp(v["log_rate"]) * s
    if "log_W" in v:
        W[inside] = np.exp(v["log_W"]) / Ci**2 * s2
        Omega[inside] = sign * v["Omega"] * s
    return P, trM, W, Omega, rate


def shape_gradient(delta, zeta) -> np.ndarray:
    """The gradient of unit rate scale in its frame at the shape (delta, zeta): (n, 2, 2)."""
    u = (np.cos(delta)[:, None] * _E1 + np.sin(delta)[:, None] * (np.cos(zeta)[:, None] * _E2
                                                                    + np.sin(zeta)[:, None] * _E3))
    div, dev, w = u.T / math.sqrt(2)
    return np.stack([np.stack([div + dev, -w], -1), np.stack([w, div - dev], -1)], -2)


def build(epsilon: float, mu: float, B: float, K: float, g0: str, solve) -> dict:
    """{field: NODES Chebyshev coefficients} from ``solve(L, C, epsilon=, diameter=1, thickness=1,
    density=1, mu=, B=, K=, g0=)`` (roughdisks.rheology's direct path) on the nodes."""
    t = [_points(n) for n in NODES]
    C, delta, zeta = np.meshgrid(*(lo + (x + 1) / 2 * (hi - lo) for x, (lo, hi) in zip(t, _RANGES)), indexing="ij")
    C, delta, zeta = C.ravel(), delta.ravel(), zeta.ravel()
    key = _key(epsilon, mu, B, K, g0)
    _BUILDING.add(key)  # (the nodes are solved directly, not from this table)
    try:
        r = solve(shape_gradient(delta, zeta), C, epsilon=epsilon, diameter=1.0, thickness=1.0, density=1.0, mu=mu,
                  B=B, K=K, g0=g0)
    finally:
        _BUILDING.discard(key)
    P = -r.stress / C[:, None, None]
    trP = P[:, 0, 0] + P[:, 1, 1]
    trM = r.fluctuation_velocity**2
    with np.errstate(invalid="ignore", divide="ignore"):
        values = {"log_trP": np.log(trP * C**2), "aniso": (P[:, 0, 0] - P[:, 1, 1]) / trP,
                  "shear": P[:, 0, 1] / trP, "log_trM": np.log(trM * C**2), "log_rate": np.log(r.collision_rate),
                  "log_W": np.log(r.spin_fluctuation**2 * C**2), "Omega": r.mean_spin}
    inverse = [_from_values(n) for n in NODES]
    coef = {}
    for name, v in values.items():
        f = v.reshape(NODES)
        if not np.all(np.isfinite(f)):
            if name in FIELDS[:5]:
                raise RuntimeError(f"the rheology's table at epsilon={epsilon}, mu={mu}, B={B}, K={K}: {name} is "
                                   "not finite at a node")
            continue  # the spins where collisions exert no torque
        coef[name] = np.einsum("ai,bj,ck,ijk->abc", *inverse, f)
    return coef


class Table:
    """A law's series sampled on GRID for trilinear interpolation: ``grid`` (cells, fields)."""

    def __init__(self, coef: dict):
        self.names = list(coef)
        V = [np.polynomial.chebyshev.chebvander(np.linspace(-1, 1, g), n - 1) for g, n in zip(GRID, NODES)]
        values = [np.einsum("ai,bj,ck,ijk->abc", *V, coef[n], optimize=True).ravel() for n in self.names]
        self.grid = np.ascontiguousarray(np.stack(values, -1))
        stride = np.array([GRID[1] * GRID[2], GRID[2], 1])
        self.offsets = np.array([a * stride[0] + b * stride[1] + c for a in (0, 1) for b in (0, 1) for c in (0, 1)])
        self.stride = stride

    def values(self, C, delta, zeta) -> dict:
        """{field: value} at the cells (flat arrays inside the table's domain)."""
        idx, w = 0, np.ones((len(C), 1))
        for v, (lo, hi), g, st in zip((C, delta, zeta), _RANGES, GRID, self.stride):
            x = np.clip((v - lo) / (hi - lo), 0, 1) * (g - 1)
            i = np.minimum(x.astype(np.intp), g - 2)
            f = (x - i)[:, None]
            idx = idx + i * st
            w = np.stack([w * (1 - f), w * f], axis=2).reshape(len(C), -1)  # the corners' weights, in offsets' order
        out = np.einsum("nk,nkf->nf", w, self.grid[idx[:, None] + self.offsets])
        return {n: out[:, i] for i, n in enumerate(self.names)}


def table(epsilon: float, mu: float, B: float, K: float, g0: str, make: bool, solve=None) -> Table | None:
    """The law's table from memory or the disk cache; built (and stored) if ``make``, with
    ``solve`` (:func:`build`)."""
    key = _key(epsilon, mu, B, K, g0)
    if key in _TABLES:
        return _TABLES[key]
    stored = _well_formed(store.load_text("rheology_table", key))
    if stored is None:
        if not make:
            return None
        _LOG.info("building the rheology's table at epsilon = %g, mu = %g, B = %g, K = %g, g0 = %s (once: kept on "
                  "disk)", epsilon, mu, B, K, g0)
        start = time.perf_counter()
        stored = build(epsilon, mu, B, K, g0, solve)
        _LOG.info("built the rheology's table in %.1f s", time.perf_counter() - start)
        store.store_text("rheology_table", key, json.dumps({k: v.tolist() for k, v in stored.items()}))
    _TABLES[key] = Table(stored)
    return _TABLES[key]


def _well_formed(text) -> dict | None:
    """The table in ``text``, or None (a miss) unless it is JSON of {field: NODES-shaped lists
    of finite numbers}, the fields FIELDS[:5] and either both spins' or neither."""
    try:
        data = json.loads(text) if isinstance(text, str) else None
    except (ValueError, RecursionError):
        return None
    if not isinstance(data, dict) or not set(FIELDS[:5]) <= set(data) <= set(FIELDS) or len(data) not in (5, 7):
        return None
    try:
        out = {k: np.array(v, dtype=float) for k, v in data.items()}
    except (TypeError, ValueError):
        return None
    if any(v.shape != NODES or not np.all(np.isfinite(v)) for v in out.values()):
        return None
    return out


def cells(L, C, q, warm, e, m, b, k, g0, solve):
    """The cells roughdisks.rheology takes from a table, and their state: None, or (inside,
    P, tr M, W, Omega, rate) as :func:`state` (P and tr M still to be multiplied by D^2).
    A table serves where one law (e, m, b, k, g0 a name) holds for every compressing cell,
    the table exists or at least TABLE_MIN such cells ask for it, and a cell has no source,
    C <= C_TABLE and a compression of at least COMPRESSION_MIN of its rate scale."""
    if not isinstance(g0, str) or not warm.any():
        return None
    law = [np.unique(v[warm]) for v in (e, m, b, k)]
    if any(len(v) != 1 for v in law):
        return None
    fr = frame(L)
    inside = warm & (q == 0) & (C >= C_MIN) & (C <= C_TABLE) & (fr[-1] >= COMPRESSION_MIN)
    if not inside.any():
        return None
    epsilon, mu, B, K = (float(v[0]) for v in law)
    if _key(epsilon, mu, B, K, g0) in _BUILDING:
        return None
    tab = table(epsilon, mu, B, K, g0, make=int(inside.sum()) >= TABLE_MIN, solve=solve)
    if tab is None:
        return None
    return (inside, *state(tab, fr, C, inside))


def one_cell(L, C, epsilon, D, h, rho, mu, B, K, g0):
    """roughdisks.rheology's outputs (a dict) for one cell of plain floats in a table's domain
    whose law's table is in memory or on disk, in pure Python and one small numpy gather (the
    scalar call); None where it is not (the general path then checks and solves).  The same
    values as :func:`state` (to rounding)."""
    if isinstance(L, np.ndarray):
        if L.dtype != np.float64:
            return None
        L = L.tolist()
    try:
        (Lxx, Lxy), (Lyx, Lyy) = L
    except (TypeError, ValueError):
        return None
    if not all(type(v) in (float, int) for v in (Lxx, Lxy, Lyx, Lyy)):  # (no bools, strings, numpy scalars)
        return None
    if not (all(map(math.isfinite, (Lxx, Lxy, Lyx, Lyy, D, h, rho))) and C_MIN <= C <= C_TABLE
            and 0 <= epsilon < 1 and 0 <= mu and -1 <= B <= 1 and 0 < K <= 1 and D > 0 and h > 0 and rho > 0):
        return None
    div, Dxy, w = (Lxx + Lyy) / 2, (Lxy + Lyx) / 2, (Lyx - Lxy) / 2
    dev = math.hypot((Lxx - Lyy) / 2, Dxy)
    norm = math.sqrt(div * div + dev * dev + w * w)
    if not norm > 0 or (dev - div) < COMPRESSION_MIN * math.sqrt(2) * norm:
        return None
    tab = _TABLES.get(_key(epsilon, mu, B, K, g0)) or table(epsilon, mu, B, K, g0, make=False)
    if tab is None:
        return None
    delta = math.acos(min((dev - div) / (math.sqrt(2) * norm), 1.0))
    zeta = math.atan2(math.sqrt(2) * abs(w), div + dev)
    idx, corner = 0, [1.0]
    for v, (lo, hi), g, st in zip((C, delta, zeta), _RANGES, GRID, tab.stride):
        x = min(max((v - lo) / (hi - lo), 0.0), 1.0) * (g - 1)
        i = min(int(x), g - 2)
        f = x - i
        idx += i * int(st)
        corner = [c * u for c in corner for u in (1 - f, f)]
    f = dict(zip(tab.names, (np.array(corner) @ tab.grid[idx + tab.offsets]).tolist()))
    s2, sign = 2 * norm * norm, (-1.0 if w < 0 else 1.0)
    theta = math.atan2(2 * Dxy, Lxx - Lyy) / 2
    c, sn = math.cos(theta), math.sin(theta)
    trP = math.exp(f["log_trP"]) / (C * C)
    Pxx, Pyy, Pxy = trP * (1 + f["aniso"]) / 2, trP * (1 - f["aniso"]) / 2, sign * trP * f["shear"]
    areal = -rho * h * C * D * D * s2
    sxx = areal * (c * c * Pxx - 2 * c * sn * Pxy + sn * sn * Pyy)
    syy = areal * (sn * sn * Pxx + 2 * c * sn * Pxy + c * c * Pyy)
    sxy = areal * (c * sn * (Pxx - Pyy) + (c * c - sn * sn) * Pxy)
    trM = math.exp(f["log_trM"]) / (C * C) * D * D * s2
    from .kinetic import g0 as contact_value

    chi = float(contact_value(C, g0))
    p = rho * h * C * trM / 2 * (1 + (1 + epsilon) * C * chi)
    ddev = (Lxx - div, Dxy, Lyy - div)
    dd = ddev[0] ** 2 + 2 * ddev[1] ** 2 + ddev[2] ** 2
    eta = (sxx * ddev[0] + 2 * sxy * ddev[1] + syy * ddev[2]) / (2 * dd) if dd > 0 else math.nan
    zeta_b = ((sxx + syy) / 2 + p) / (2 * div) if div != 0 else math.nan
    spin = "log_W" in f
    W = math.exp(f["log_W"]) / (C * C) * s2 if spin else math.nan
    F = np.float64
    return {"stress": np.array([[sxx, sxy], [sxy, syy]]), "pressure": F(p), "shear_viscosity": F(eta),
            "bulk_viscosity": F(zeta_b), "fluctuation_velocity": F(math.sqrt(trM)), "temperature": F(trM / 2),
            "spin_fluctuation": F(math.sqrt(W)), "mean_spin": F(sign * f["Omega"] * math.sqrt(s2) if spin else math.nan),
            "collision_rate": F(math.exp(f["log_rate"]) * math.sqrt(s2))}
