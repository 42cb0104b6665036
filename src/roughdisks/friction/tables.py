"""The run-time tables (Chebyshev, kept in memory and on disk): in epsilon at mu = inf
(:func:`_table`), in (epsilon, phi) at finite mu (:func:`_plane`, with its pieces of
w from :mod:`.spin_tables`) and the low-epsilon table of w (:func:`_low`).
"""

from __future__ import annotations

import hashlib
import logging
import time
from functools import lru_cache

import numpy as np

from .. import store
from . import balance
from .choices import Choices
from .geometry import _mu_at
from .quadrature import mean_averages
from .distributions import averages_for
from .balance import _chandrupatla
from .series import _chebyshev_points, _coef2, _converged, _fit2, _nodes_to_eps, _trimmed
from .spin_tables import OUTSIDE_EPS, _apex_top, _closed_form, _inside_fit, _low_fit, _outside_fit


_LOG = logging.getLogger("roughdisks")


#: distinct epsilon values from which a batch at mu = inf (one B, K) is evaluated from a
#: Chebyshev table in epsilon instead of solving at every value
TABLE_MIN_DISTINCT = 64
#: Chebyshev degree of those tables (interpolation at the Chebyshev points of the first kind)
TABLE_DEGREE = 63


def _fit(gen, B, K, choices, lo, hi, edge):
    """(Chebyshev coefficients of every solve() result on one piece, R at the nodes), or
    (None, R) where some epsilon has no solution (a NaN would spoil every coefficient)
    or the series has not converged by its last coefficients."""
    t = _chebyshev_points(TABLE_DEGREE)
    n = t.size
    sol = balance.solve(gen, _nodes_to_eps(t, lo, hi, edge), np.full(n, np.inf), np.full(n, K), np.full(n, B), choices)
    if not all(np.isfinite(v).all() for v in sol.values()):
        return None, sol["R"]
    coef = {k: np.polynomial.chebyshev.chebfit(t, v, TABLE_DEGREE) for k, v in sol.items()}
    if not all(_converged(c) for c in coef.values()):
        return None, sol["R"]
    return {k: _trimmed(c) for k, c in coef.items()}, sol["R"]


def _stored(kind: str, gen, B: float, K: float, choices: Choices, build: bool, make) -> list | None:
    """The table that ``make()`` builds (a list of pieces, each with a dict "coef" of
    coefficient lists, or None where it does not converge), kept in memory and in the
    on-disk cache (:mod:`roughdisks.store`), keyed by ``kind``, the generated module, this
    package's source, B, K and the choices; None where none is stored yet and ``build`` is false.  A build (from
    seconds to about two minutes, once) is logged at INFO level on the "roughdisks"
    logger, when it starts and when it ends."""
    key = _table_key(kind, gen.INPUTS_SHA256, B, K, choices)
    if key in _TABLES:
        return _TABLES[key]
    import json

    stored = None if key in _DISTRUSTED else _well_formed(store.load_text("run_time_table", key))
    if stored is not None:
        _READ.add(key)
    if stored is None and not build:
        return None
    if stored is None:
        what = f"the run-time {kind} table of {gen.MODEL} at B = {B:g}, K = {K:g}, {choices.tag}"
        _LOG.info("building %s (once: kept on disk)", what)
        start = time.perf_counter()
        table = make()
        _LOG.info("built %s in %.1f s%s", what, time.perf_counter() - start,
                  "" if table is not None else " (not converged: those values are solved)")
        store.store_text("run_time_table", key, json.dumps(table))
    else:
        table = stored[0]
    _TABLES[key] = None if table is None else [{**p, "coef": {k: np.array(v) for k, v in p["coef"].items()}}
                                               for p in table]
    return _TABLES[key]


def _well_formed(text) -> tuple | None:
    """(table,) from a stored table's text, or None (a miss) unless it is JSON of the shape
    :func:`_stored` writes: null, or a list of objects, each with a "coef" object of
    (nested) lists of finite numbers, its other values numbers or strings."""
    import json

    def numbers(v):  # a (nested, not ragged) list of finite numbers
        try:
            a = np.array(v)
        except ValueError:
            return False
        return isinstance(v, list) and a.dtype.kind in "if" and bool(np.isfinite(a).all())

    try:
        table = json.loads(text) if isinstance(text, str) else None
    except (ValueError, RecursionError):
        return None
    if table is None:
        return (None,) if text == "null" else None
    ok = isinstance(table, list) and table and all(
        isinstance(p, dict) and isinstance(p.get("coef"), dict)
        and all(isinstance(k, str) and numbers(v) for k, v in p["coef"].items())
        and all(type(v) in (int, float, str) for k, v in p.items() if k != "coef") for p in table)
    return (table,) if ok else None


@lru_cache(maxsize=256)
def _table_key(kind: str, inputs: str, B: float, K: float, choices: Choices) -> str:
    """The cache key of a run-time table (kept: the hash would be a tenth of a scalar call)."""
    text = f"{kind}\n{inputs}\n{_source_hash()}\n{B!r} {K!r} {choices.tag}"
    return hashlib.sha256(text.encode()).hexdigest()


def _table(gen, B: float, K: float, choices: Choices, build: bool = True) -> list | None:
    """Chebyshev tables in epsilon of every solve() result, at mu = inf and one (B, K), as
    pieces [{"lo", "hi", "edge", "coef"}]: solved once at the interpolation points, then
    kept (:func:`_stored`).

    One piece on [0, 1] where that converges.  The constant distribution with Enskog's
    rate has R crossing 1 at some eps*, where the averages are not analytic in R (a
    single table would be good to only 1e-7): two pieces then, split at eps* (where
    R = 1, Chandrupatla's method on the solve), each in the variable u of
    :func:`_nodes_to_eps` (coefficients below 1e-15 by degree 55).  None where neither
    converges, or where no table is stored yet and ``build`` is false."""

    def make():
        coef, R = _fit(gen, B, K, choices, 0.0, 1.0, "none")
        if coef is not None:
            return [{"lo": 0.0, "hi": 1.0, "edge": "none", "coef": coef}]
        if not (np.isfinite(R).all() and R.max() > 1 > R.min()):
            return None

        def past_one(e, i):  # 1 - R(eps): increasing in eps
            return 1 - balance.solve(gen, e, np.full(e.size, np.inf), np.full(e.size, K), np.full(e.size, B),
                                     choices)["R"]

        e_star = float(_chandrupatla(past_one, np.array([0.0]), np.array([1.0]))[0])
        pieces = [(0.0, e_star, "hi"), (e_star, 1.0, "lo")]
        fits = [_fit(gen, B, K, choices, *piece)[0] for piece in pieces]
        if any(f is None for f in fits):
            return None
        return [{"lo": lo, "hi": hi, "edge": edge, "coef": f} for (lo, hi, edge), f in zip(pieces, fits)]

    return _stored("epsilon", gen, B, K, choices, build, make)


#: the averages odd in R (shear reversed): a plane table holds them divided by R, since
#: R itself is not analytic where it vanishes
ODD = ("dM1", "dM1_sin")
#: Chebyshev degrees in epsilon and in the cone angle phi of the plane tables (finite mu)
PLANE_DEGREE = (39, 31)
#: R below which a plane table's value is not used (R^2 is tabled to about 5e-16
#: absolute: near eps = 1, mu = 0, where R -> 0, its relative error would grow)
PLANE_R_MIN = 0.05


def _plane(gen, B: float, K: float, choices: Choices, build: bool = True) -> list | None:
    """A Chebyshev table in (epsilon, phi) (:func:`cone_angle`) over [0, 1] x [0, pi/2] of
    R^2, the averages even in R and those odd in R (:data:`ODD`) divided by R, with the
    mean spins (or the Maxwellian's fluctuating spins, whose coupled solution is
    analytic too: exact_flux_maxwellian), at one (B, K): the closure at any mu (kept as
    :func:`_stored`; None where it does not converge).

    With the mean spins eq 14 does not involve w, and these are analytic in
    (epsilon, phi) over the whole square, mu = 0 and mu = inf included: at B = 0,
    K = 1/2 their coefficients fall below 1e-15 relative by degree 20 in both variables
    (38 for R^2 in epsilon, its solve's rounding).  R itself is not: R -> 0 like a
    square root where eps -> 1 and mu -> 0, and with it dM1.  Solved at the
    40 x 32 interpolation points (PLANE_DEGREE), once per (B, K, choices): 5 s for the
    constant distribution under the flux weighting; with w (:func:`_tabled_spins`) 20 s
    under the uniform weighting and 30 s for the Maxwellian (40 s with its
    fluctuating spins, which hold W / phi to 1e-13 only from a solve to that
    tolerance, :func:`_coupled_newton`, started from :func:`_coarse_start`).  For the
    constant distribution w is not analytic in the plane: it has kinks where the apex
    of the same-sign spin pairs leaves the circle (R + w = 1) and, below eps = 0.34,
    where a cone edge touches it (w cos phi = 1 - R); :func:`_tabled_spins` and
    :func:`_low_fit` take them into account.  Under the flux weighting eq 9 has no closed
    form, and w is tabled inside the curve too (:func:`_inside_fit`): the plane with its
    inside and outside tables then takes about 45 s (B = 0, K = 1/2).  With Enskog's
    rate the constant distribution's R crosses 1 in the plane: its table covers the side
    R < 1 only (:func:`_below_one_fit`, about 25 s) and w is solved at the tabled R."""

    def make():
        if not choices.maxwellian and choices.enskog:
            below = _below_one_fit(gen, B, K, choices)
            return None if below is None else [below]
        te, tp = (_chebyshev_points(d) for d in PLANE_DEGREE)
        e, phi = (a.ravel() for a in np.meshgrid((te + 1) / 2, np.pi / 4 * (tp + 1), indexing="ij"))
        n = e.size
        mu, Ks, Bs = _mu_at(gen, e, phi, K, B), np.full(n, K), np.full(n, B)
        sol = balance.solve(gen, e, mu, Ks, Bs, choices, spin=False,
                            start=_coarse_start(gen, K, B, choices, te, tp, phi))
        R, w = sol.pop("R"), sol.pop("w", None)  # (w: the coupled solve of the fluctuating spins)
        values = {"R2": R * R, **{k: v / R if k in ODD else v for k, v in sol.items()}}
        if choices.closed_form_spins:  # eq 9 is linear in W while the apex stays inside (:func:`_tabled_spins`)
            at, i = averages_for(gen, e, mu, Ks, Bs), np.arange(n)
            S0, half = at.spin(R, 0 * R, i), ((1 - R) / 2) ** 2
            values["spin0"] = S0 / phi**2
            values["spin_gap"] = (half - at.spin(R, (1 - R) / 2, i) + S0) / half / phi
        coef = _fit2(values, te, tp)
        if coef is None:
            return None
        if choices.maxwellian:  # Gaussian spins: W is smooth, W/phi tabled if it converges
            w = balance.steady_spins(averages_for(gen, e, mu, Ks, Bs), R) if w is None else w
            coef.update(_fit2({"W_phi": w * w / phi}, te, tp) or {})
        table = [{"coef": coef}]
        if not choices.maxwellian:  # the constant distribution: w in pieces about R + w = 1
            top = _apex_top(gen, table, K, B)
            fits = [] if _closed_form(table) else [_inside_fit(gen, table, K, B, top)]
            fits += [_outside_fit(gen, table, K, B, top)] if top > OUTSIDE_EPS else []
            table += [f for f in fits if f is not None]
        return table

    return _stored("plane", gen, B, K, choices, build, make)


#: Chebyshev degrees in u and in phi of the table of the side R < 1 (:func:`_below_one_fit`)
BELOW_ONE_DEGREE = (55, 23)
#: and of its curve eps_1(phi), where R = 1
CURVE_DEGREE = 31


def _below_one_fit(gen, B: float, K: float, choices: Choices) -> dict | None:
    """The plane table of the constant distribution with Enskog's rate: its R crosses 1
    along a curve eps = eps_1(phi) (from eps = 0 at mu = 0, where R = 1 exactly, to 0.101
    at mu = inf for B = 0, K = 1/2; R > 1 below it), where the averages have half-integer
    powers of R - 1.  On the side R < 1, eps = eps_1 + (1 - eps_1) u^2 makes R^2 and the
    averages (those of :data:`ODD` over R) analytic in (u, phi): Chebyshev to 6e-14 by
    degree BELOW_ONE_DEGREE (eps_1 itself to 6e-16 by CURVE_DEGREE, the root in epsilon
    of eq 14 at R = 1 by Chandrupatla's method).  The side R > 1 is a thin strip (it
    holds further edges, where a cone edge meets the circle: the same map reaches only
    4e-10 there) and is solved.  A piece {"coef"} with the series "eps1" in phi; None
    where a series does not converge or eq 14 at R = 1 has no root in [0, 1]."""
    n = CURVE_DEGREE + 1
    tq = _chebyshev_points(CURVE_DEGREE)
    Ks, Bs = np.full(n, K), np.full(n, B)

    def balance_at_one(e, i):  # eq 14 at R = 1: rises through 0 at eps_1
        p = np.pi / 4 * (tq[i] + 1)
        a = mean_averages(gen, np.ones(e.size), e, _mu_at(gen, e, p, K, B), Ks[i], Bs[i])
        return 2 * a["dM1_sin"] - a["dE"]

    e1 = _chandrupatla(balance_at_one, np.zeros(n), np.ones(n))
    curve = np.polynomial.chebyshev.chebfit(tq, e1, CURVE_DEGREE)
    if not (np.isfinite(e1).all() and _converged(curve)):
        return None
    tu, tp = (_chebyshev_points(d) for d in BELOW_ONE_DEGREE)
    e = _nodes_to_eps(tu[:, None], np.polynomial.chebyshev.chebval(tp, curve)[None, :], 1.0, "lo").ravel()
    phi, m = np.tile(np.pi / 4 * (tp + 1), tu.size), e.size
    sol = balance.solve(gen, e, _mu_at(gen, e, phi, K, B), np.full(m, K), np.full(m, B), choices, spin=False)
    R = sol.pop("R")
    coef = _fit2({"R2": R * R, **{k: v / R if k in ODD else v for k, v in sol.items()}}, tu, tp)
    return None if coef is None else {"coef": {"eps1": _trimmed(curve), **coef}}


def _low(gen, B: float, K: float, choices: Choices, plane: list, build: bool = True) -> list | None:
    """The low-epsilon outside table of w (:func:`_low_fit`) of the constant distribution
    at one (B, K), kept as :func:`_stored`; built apart from its plane (about 80 s more
    under the uniform weighting, 90 s under the flux one) and only once a batch needs it."""
    def make():
        piece = _low_fit(gen, plane, K, B)
        return None if piece is None else [piece]

    return _stored("low", gen, B, K, choices, build, make)


def _coarse_start(gen, K: float, B: float, choices: Choices, te, tp, phi, degree=(9, 7)) -> tuple | None:
    """For the coupled closure (fluctuating spins) on the plane grid te x tp (cone angles
    ``phi``, flattened with te outer): (R, W)
    interpolated from a full solve on a coarse Chebyshev grid (``degree``; R^2 and
    W / phi, which are analytic), a start for Newton's method within about 1e-4, which
    then takes 2-3 steps where the mean-spin start takes 4-5 after its own solves:
    the 40 x 32 solve in about half the time.  None for the mean spins."""
    if not choices.fluctuating:
        return None
    cx, cy = (_chebyshev_points(d) for d in degree)
    e, coarse = (a.ravel() for a in np.meshgrid((cx + 1) / 2, np.pi / 4 * (cy + 1), indexing="ij"))
    n = e.size
    sol = balance.solve(gen, e, _mu_at(gen, e, coarse, K, B), np.full(n, K), np.full(n, B), choices)
    R2, W_phi = (np.polynomial.chebyshev.chebgrid2d(te, tp, _coef2(v, cx, cy)).ravel()
                 for v in (sol["R"] ** 2, np.nan_to_num(sol["w"] ** 2 / coarse)))
    return np.sqrt(np.maximum(R2, 1e-6)), np.maximum(W_phi, 0.0) * phi


_TABLES: dict = {}
_READ: set = set()  # keys of the tables in _TABLES read from disk (not built here)
_DISTRUSTED: set = set()  # keys whose entry on disk failed in use: never read again


@lru_cache(maxsize=1)
def _source_hash() -> str:
    """sha256 of this package's source files, part of the tables' cache key (read once,
    not per call)."""
    from pathlib import Path

    files = sorted(Path(__file__).parent.glob("*.py"))
    return hashlib.sha256(b"".join(f.name.encode() + b"\0" + f.read_bytes() for f in files)).hexdigest()
