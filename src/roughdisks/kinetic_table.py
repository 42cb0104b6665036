"""Run-time tables of the kinetic model: one 2-D Chebyshev series per output over
(epsilon, C) for one contact law and contact value, built once from the solved balances
and kept in memory and on disk (the derivation cache), so that a solver's repeated calls
cost a matrix product instead of a Newton solve per point.

Each output is tabled as log(|output| C^p) (p = 2 for the total stresses, which grow as
1/C^2 as C -> 0, 1 for the collisional stresses, v' and w', 0 otherwise; the mean spin
as it is), a smooth function on epsilon in [0, 1] and C in [0, C_TABLE], on the
Chebyshev points of the first kind.  Where a contact loses no energy at epsilon = 1
(kinetic.loses_no_energy_at_one) the state diverges there and no table is made.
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
#: a batch of at least this many points at one law builds its table (smaller calls solve,
#: or use a table already built)
TABLE_MIN = 64

_ORDERS = (np.arange(NODES[0]), np.arange(NODES[1]))  # T_k(x) = cos(k acos x) at one point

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
    Ve = np.polynomial.chebyshev.chebvander(te, NODES[0] - 1)
    Vc = np.polynomial.chebyshev.chebvander(tc, NODES[1] - 1)
    coef = {}
    for name, p in POWERS.items():
        v = out[name].reshape(NODES)
        if not np.all(np.isfinite(v)):
            continue  # w', Tr/Tt, mean spin where collisions exert no torque
        f = v if p is None else np.log(np.abs(v) * C**p)
        coef[name] = np.linalg.solve(Ve, np.linalg.solve(Vc, f.T).T)
    return coef


class Table:
    """A law's series, packed for evaluation: the output names, their log powers and the
    coefficients as one (NODES[0], outputs x NODES[1]) matrix."""

    def __init__(self, coef: dict):
        self.names = list(coef)
        self.powers = [POWERS[n] for n in self.names]
        self.coef = np.stack([coef[n] for n in self.names], axis=1).reshape(NODES[0], -1)

    def values(self, epsilon, C) -> dict:
        """Every tabled output at the points (flat arrays or floats, C <= C_TABLE)."""
        if isinstance(epsilon, float):  # one point: the bases as cosines
            Ve = np.cos(_ORDERS[0] * math.acos(2 * epsilon - 1))
            Vc = np.cos(_ORDERS[1] * math.acos(2 * C / C_TABLE - 1))
            f = (Ve @ self.coef).reshape(len(self.names), NODES[1]) @ Vc
            return {n: float(v) if p is None else math.exp(v) / C**p for n, v, p in zip(self.names, f, self.powers)}
        Ve = np.polynomial.chebyshev.chebvander(2 * epsilon - 1, NODES[0] - 1)
        Vc = np.polynomial.chebyshev.chebvander(2 * C / C_TABLE - 1, NODES[1] - 1)
        stacked = (Ve @ self.coef).reshape(len(epsilon), len(self.names), NODES[1])
        f = np.matmul(stacked, Vc[:, :, None])[..., 0]  # (points, outputs)
        # every tabled output but the mean spin is positive: tabled as a log
        return {n: f[:, i] if p is None else np.exp(f[:, i]) / C**p
                for i, (n, p) in enumerate(zip(self.names, self.powers))}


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
