"""Run-time tables of the kinetic model: one 2-D Chebyshev series per output over
(epsilon, C) for one contact law and contact value, built once from the solved balances
and kept in memory and on disk (the derivation cache), so that a solver's repeated calls
cost a few small matrix products instead of a Newton solve per point.

Each output is tabled as log(|output| C^p) (p = 2 for the total stresses, which grow as
1/C^2 as C -> 0, 1 for the collisional stresses, v' and w', 0 otherwise; the mean spin
as it is), a smooth function on epsilon in [0, 1] and C in [0, C_TABLE], on the
Chebyshev points of the first kind.  Where a contact loses no energy at epsilon = 1
(kinetic.loses_no_energy_at_one) the state diverges there and no table is made.

What is stored is that global series (NODES terms).  Evaluated, it is re-expanded
exactly, in memory, on a grid of patches (each a rectangle of (epsilon, C)) as series
of PATCH_NODES terms: the ranges are bisected (the ends near the singularities beyond
epsilon = 1 and at close packing most often) until the terms dropped on every patch sum
to at most PATCH_TOLERANCE in each direction -- a bound on the truncation, since
|T_k| <= 1.  A point then costs PATCH_NODES[0] x PATCH_NODES[1] terms per output instead
of NODES[0] x NODES[1].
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
#: the largest concentration tabled (above it the kinetic model solves its balances)
C_TABLE = 0.85

#: Chebyshev points in epsilon and in C
NODES = (36, 56)
#: how each output is tabled: log(|output| C^p) with this p (None: the value itself)
POWERS = {"T11_star": 1, "T21_star": 1, "T22_star": 1, "T11_star_total": 2, "T21_star_total": 2,
          "T22_star_total": 2, "v_prime": 1, "w_prime": 1, "Tr_over_Tt": 0, "mean_spin": None, "collision_rate": 0}
#: terms of the patches' series in epsilon and in C, and the bound on the terms each drops
#: in each direction (in log(|output| C^p): a relative error; absolute for the mean spin)
PATCH_NODES = (10, 10)
PATCH_TOLERANCE = 1e-12
#: the narrowest patch: 2^-MAX_LEVEL of a range
MAX_LEVEL = 8
#: a batch of at least this many points at one law builds its table (smaller calls solve,
#: or use a table already built): a build solves the table's 36 x 56 points, so a smaller
#: batch solved directly costs under a sixteenth of one (a scene's curve of some tens of C)
TABLE_MIN = 128

_ORDERS = (np.arange(PATCH_NODES[0]), np.arange(PATCH_NODES[1]))  # T_k(x) = cos(k acos x) at one point

_LOG = logging.getLogger("roughdisks")
_TABLES: dict = {}


def forget() -> None:
    """Drop the tables kept in memory (those on disk stay)."""
    _TABLES.clear()


def _points(n: int) -> np.ndarray:
    return np.cos(np.pi * (np.arange(n) + 0.5) / n)


@lru_cache(maxsize=1)
def _source_hash() -> str:
    """sha256 of the run-time code a table depends on: this file, kinetic.py, the generated module's inputs."""
    from .generated import kinetic as gen

    source = Path(__file__).read_bytes() + Path(__file__).with_name("kinetic.py").read_bytes()
    return hashlib.sha256(source + gen.INPUTS_SHA256.encode()).hexdigest()


@lru_cache(maxsize=256)
def _key(mu: float, B: float, K: float, g0: str) -> str:
    text = f"kinetic table\n{_source_hash()}\n{NODES}\n{mu!r} {B!r} {K!r} {g0}"
    return hashlib.sha256(text.encode()).hexdigest()


def build(mu: float, B: float, K: float, g0: str, solve) -> dict:
    """{output: (NODES) Chebyshev coefficients} from the balances solved on the nodes by
    ``solve(epsilon, C, mu, B, K, g0)`` (roughdisks.kinetic.kinetic_outputs)."""
    te, tc = _points(NODES[0]), _points(NODES[1])
    E, C = np.meshgrid((te + 1) / 2, C_TABLE * (tc + 1) / 2, indexing="ij")
    with np.errstate(invalid="ignore", divide="ignore"):
        out = solve(E.ravel(), C.ravel(), mu, B, K, g0)
    Fe, Fc = _from_values(NODES[0]), _from_values(NODES[1])
    coef = {}
    for name, p in POWERS.items():
        v = out[name].reshape(NODES)
        if not np.all(np.isfinite(v)):
            continue  # w', Tr/Tt, mean spin where collisions exert no torque
        f = v if p is None else np.log(np.abs(v) * C**p)
        coef[name] = Fe @ f @ Fc.T
    return coef


@lru_cache(maxsize=4)
def _from_values(n: int) -> np.ndarray:
    """(n, n): values on the n Chebyshev points -> the series' coefficients (the discrete
    orthogonality of the T_k there: (2/n) T_k(x_j), 1/n for k = 0)."""
    V = np.polynomial.chebyshev.chebvander(_points(n), n - 1)
    return V.T * np.where(np.arange(n) == 0, 1 / n, 2 / n)[:, None]


def _restricted(lo: float, hi: float, n: int) -> np.ndarray:
    """(n, n): coefficients of a series of n terms on [0, 1] -> those of the same
    polynomial on [lo, hi] (a part of [0, 1]), exact to rounding."""
    x = lo + (hi - lo) * (_points(n) + 1) / 2
    return _from_values(n) @ np.polynomial.chebyshev.chebvander(2 * x - 1, n - 1)


def _patches(c: np.ndarray, axis: int) -> list[tuple[float, float]]:
    """The patches' intervals along ``axis`` (0: epsilon, 2: C) of the series ``c``
    (NODES[0], outputs, NODES[1]), as parts of [0, 1]: [0, 1] bisected until the terms
    beyond PATCH_NODES along the axis sum to at most PATCH_TOLERANCE, for every output
    and anywhere along the other axis (or the interval is 2^-MAX_LEVEL wide)."""
    n, keep = c.shape[axis], PATCH_NODES[axis // 2]
    todo, done = [(0.0, 1.0)], []
    while todo:
        lo, hi = todo.pop()
        dropped = np.einsum("ki,iob->kob" if axis == 0 else "kj,aoj->aok", _restricted(lo, hi, n)[keep:], c)
        dropped = np.abs(dropped).sum(axis=(0, 2)).max()
        if dropped > PATCH_TOLERANCE and hi - lo > 2.0**-MAX_LEVEL:
            todo += [(lo, (lo + hi) / 2), ((lo + hi) / 2, hi)]
        else:
            done.append((lo, hi))
    return sorted(done)


class Table:
    """A law's series: the output names, their log powers, the global coefficients
    ``coef`` (NODES[0], outputs x NODES[1]) and their patches (:func:`_patches`): for
    each, the coefficients as one (outputs, PATCH_NODES[0] x PATCH_NODES[1]) matrix."""

    def __init__(self, coef: dict):
        self.names = list(coef)
        self.powers = [POWERS[n] for n in self.names]
        self.coef = np.stack([coef[n] for n in self.names], axis=1).reshape(NODES[0], -1)
        c = self.coef.reshape(NODES[0], len(self.names), NODES[1])
        (ne, nc), outputs = PATCH_NODES, len(self.names)
        spans = [_patches(c, 0), _patches(c, 2)]
        to_c = np.concatenate([_restricted(lo, hi, NODES[1])[:nc] for lo, hi in spans[1]])  # (C patches x nc, NODES[1])
        # (einsum, not BLAS: threads started for products this small cost more than they
        # save, x30 measured on a shared 2-core machine)
        blocks = []
        for lo, hi in spans[0]:
            a = np.einsum("ki,iob->kob", _restricted(lo, hi, NODES[0])[:ne], c)  # (ne, outputs, NODES[1])
            blocks.append(np.einsum("aoj,mj->aom", a, to_c).reshape(ne, outputs, len(spans[1]), nc)
                          .transpose(2, 1, 0, 3))
        self.patches = np.ascontiguousarray(np.stack(blocks)).reshape(-1, outputs, ne * nc)
        self.counts = (len(spans[0]), len(spans[1]))
        # each range's finest cells, 2^level of them, -> the patch that holds the cell; a
        # point's local coordinate in its patch is x scale + shift (x: epsilon, C / C_TABLE)
        self._cells, self._scale, self._shift = [], [], []
        for span, scale in zip(spans, (1.0, 1 / C_TABLE)):
            lo, hi = np.array(span).T
            n = round(1 / np.min(hi - lo))
            self._cells.append((n, np.searchsorted(hi, (np.arange(n) + 0.5) / n)))
            self._scale.append(2 * scale / (hi - lo))
            self._shift.append(-(lo + hi) / (hi - lo))
        self._lists = [(cells.tolist(), scale.tolist(), shift.tolist())
                       for (_, cells), scale, shift in zip(self._cells, self._scale, self._shift)]

    def values(self, epsilon, C) -> dict:
        """Every tabled output at the points (flat arrays or floats, C <= C_TABLE)."""
        (ne, nc), (n_e, cells_e), (n_c, cells_c) = PATCH_NODES, *self._cells
        if isinstance(epsilon, float):  # one point: Python numbers, the bases as cosines
            (cells_e, scale_e, shift_e), (cells_c, scale_c, shift_c) = self._lists
            i, j = cells_e[min(int(epsilon * n_e), n_e - 1)], cells_c[min(int(C / C_TABLE * n_c), n_c - 1)]
            xe = min(1.0, max(-1.0, epsilon * scale_e[i] + shift_e[i]))
            xc = min(1.0, max(-1.0, C * scale_c[j] + shift_c[j]))
            w = np.multiply.outer(np.cos(_ORDERS[0] * math.acos(xe)), np.cos(_ORDERS[1] * math.acos(xc)))
            f = (self.patches[i * self.counts[1] + j] @ w.ravel()).tolist()
            return {n: v if p is None else math.exp(v) / C**p for n, v, p in zip(self.names, f, self.powers)}
        i = cells_e[np.minimum((epsilon * n_e).astype(np.intp), n_e - 1)]
        j = cells_c[np.minimum((C * (n_c / C_TABLE)).astype(np.intp), n_c - 1)]
        patch = i * self.counts[1] + j
        # the points patch by patch (a stable sort of small integers: a radix sort)
        order = np.argsort(patch.astype(np.int16 if len(self.patches) < 2**15 else np.int32), kind="stable")
        ends = np.cumsum(np.bincount(patch, minlength=len(self.patches)))
        Ve = _basis((epsilon * self._scale[0][i] + self._shift[0][i])[order], ne)
        Vc = _basis((C * self._scale[1][j] + self._shift[1][j])[order], nc)
        f = np.empty((len(self.names), epsilon.size))
        # products of at most 2^18 multiply-adds: OpenBLAS runs those on one thread (its
        # threads, started for each product this small, cost more than they save: x10 measured
        # on a shared 2-core machine)
        step = max(1, 2**18 // self.patches[0].size)
        start = 0
        for k in np.flatnonzero(np.diff(ends, prepend=0)):
            for a in range(start, ends[k], step):
                b = min(a + step, ends[k])
                w = (Ve[:, None, a:b] * Vc[None, :, a:b]).reshape(ne * nc, b - a)
                np.matmul(self.patches[k], w, out=f[:, a:b])
            start = ends[k]
        out = np.empty_like(f)
        out[:, order] = f
        inverse = {1: 1 / C}
        inverse[2] = inverse[1] * inverse[1]
        # every tabled output but the mean spin is positive: tabled as a log
        for row, p in zip(out, self.powers):
            if p is not None:
                np.exp(row, out=row)
                if p:
                    row *= inverse[p]
        return dict(zip(self.names, out))


def _basis(x: np.ndarray, n: int) -> np.ndarray:
    """(n, points): T_0 .. T_{n-1} at x, by the three-term recurrence."""
    V, twice = np.empty((n, x.size)), 2 * x
    V[0], V[1] = 1.0, x
    for k in range(2, n):
        np.multiply(twice, V[k - 1], out=V[k])
        V[k] -= V[k - 2]
    return V


def derivatives(tab: Table, epsilon: np.ndarray, C: np.ndarray, names=("T21_star", "T22_star")) -> dict:
    """{(name, "epsilon" | "concentration"): derivative} at the points (flat arrays, C <= C_TABLE):
    the series differentiated term by term (output = exp(f) / C^p, so d/dC = output (f_C - p / C))."""
    Ve = np.polynomial.chebyshev.chebvander(2 * epsilon - 1, NODES[0] - 1)
    Vc = np.polynomial.chebyshev.chebvander(2 * C / C_TABLE - 1, NODES[1] - 1)
    out = {}
    for name in names:
        i = tab.names.index(name)
        c = tab.coef.reshape(NODES[0], len(tab.names), NODES[1])[:, i, :]
        p = tab.powers[i]
        f = np.einsum("pi,ij,pj->p", Ve, c, Vc)
        f_e = 2 * np.einsum("pi,ij,pj->p", Ve[:, :-1], np.polynomial.chebyshev.chebder(c, axis=0), Vc)
        f_c = 2 / C_TABLE * np.einsum("pi,ij,pj->p", Ve, np.polynomial.chebyshev.chebder(c, axis=1), Vc[:, :-1])
        value = np.exp(f) / C**p
        out[(name, "epsilon")] = value * f_e
        out[(name, "concentration")] = value * (f_c - p / C)
    return out


def table(mu: float, B: float, K: float, g0: str, make: bool, solve=None) -> Table | None:
    """The law's table from memory or the disk cache; built (and stored) if ``make``, with
    ``solve`` (:func:`build`)."""
    key = _key(mu, B, K, g0)
    if key in _TABLES:
        return _TABLES[key]
    stored = _well_formed(store.load_text("run_time_table", key))
    if stored is None:
        if not make:
            return None
        _LOG.info("building the kinetic model's table at mu = %g, B = %g, K = %g, g0 = %s (once: kept on disk)",
                  mu, B, K, g0)
        start = time.perf_counter()
        stored = build(mu, B, K, g0, solve)
        _LOG.info("built the kinetic model's table in %.1f s", time.perf_counter() - start)
        store.store_text("run_time_table", key, json.dumps({k: v.tolist() for k, v in stored.items()}))
    _TABLES[key] = Table(stored)
    return _TABLES[key]


def _well_formed(text) -> dict | None:
    """The table in ``text``, or None (a miss) unless it is JSON of {output: NODES-shaped
    lists of finite numbers} for outputs of POWERS."""
    try:
        data = json.loads(text) if isinstance(text, str) else None
    except (ValueError, RecursionError):
        return None
    if not isinstance(data, dict) or not data or not set(data) <= set(POWERS):
        return None
    try:
        out = {k: np.array(v, dtype=float) for k, v in data.items()}
    except (TypeError, ValueError):
        return None
    if any(v.shape != NODES or not np.all(np.isfinite(v)) for v in out.values()):
        return None
    return out
