"""Chebyshev series: interpolation points and maps, fits, trimming, and the evaluation
of the run-time tables' series (1-D in epsilon, 2-D in (epsilon, phi)).
"""

from __future__ import annotations

import math

import numpy as np


#: a table is kept only if its last four coefficients are below this, relative to the
#: largest (the analytic cases reach 1e-15; a kink in epsilon leaves 1e-7)
TABLE_TAIL = 1e-13


def _nodes_to_eps(t, lo, hi, edge):
    """The epsilon of Chebyshev variable t on a table piece [lo, hi]: affine, or with
    u = (t + 1)/2 measuring sqrt(distance / width) from a singular ``edge`` ("lo" or
    "hi"), where the averages have half-integer powers of R - 1 (analytic in u)."""
    u = (t + 1) / 2
    if edge == "none":
        return lo + (hi - lo) * u
    return lo + (hi - lo) * u * u if edge == "lo" else hi - (hi - lo) * u * u


def _eps_to_nodes(e, lo, hi, edge):
    """The inverse of :func:`_nodes_to_eps`."""
    if edge == "none":
        x = (e - lo) / (hi - lo)
    else:
        x = np.sqrt(np.maximum(e - lo if edge == "lo" else hi - e, 0) / (hi - lo))
    return 2 * x - 1


def _chebyshev_points(degree: int) -> np.ndarray:
    """The degree + 1 Chebyshev points of the first kind on [-1, 1] (interpolation nodes)."""
    return np.cos(np.pi * (np.arange(degree + 1) + 0.5) / (degree + 1))


def _converged(c: np.ndarray) -> bool:
    """Whether a Chebyshev series (1-D, or 2-D: along both axes) has its last four
    coefficients below TABLE_TAIL relative to the largest."""
    tail = max(np.abs(np.take(c, range(-4, 0), axis=ax)).max() for ax in range(c.ndim))
    return bool(tail <= TABLE_TAIL * np.abs(c).max())


def _coef2(v: np.ndarray, te, tp) -> np.ndarray:
    """2-D Chebyshev coefficients [x degree, y degree] of the values v at the tensor grid
    of interpolation points te x tp (flattened with te outer)."""
    cheb = np.polynomial.chebyshev
    return cheb.chebfit(tp, cheb.chebfit(te, v.reshape(te.size, tp.size), te.size - 1).T, tp.size - 1).T


def _fit2(values: dict, te, tp) -> dict | None:
    """The :func:`_coef2` of every value, trimmed; None where some value is not finite or
    some series has not converged."""
    if not all(np.isfinite(v).all() for v in values.values()):
        return None
    coef = {k: _coef2(v, te, tp) for k, v in values.items()}
    if not all(_converged(c) for c in coef.values()):
        return None
    return {k: _trimmed(c) for k, c in coef.items()}


_K = np.arange(128.0)


def _basis(t: np.ndarray, n: int) -> np.ndarray:
    """T_0 .. T_{n-1} at the points t in [-1, 1], shape (t.size, n): for a few points
    by T_k(t) = cos(k arccos t) (chebvander's Python loop over k costs 40 us at one
    point), else by the recurrence."""
    if t.size <= 64 and n <= _K.size:
        return np.cos(np.arccos(np.minimum(np.maximum(t, -1.0), 1.0))[:, None] * _K[:n])
    return np.polynomial.chebyshev.chebvander(t, n - 1)


def _series2(coef: dict, x: np.ndarray, y: np.ndarray, keys) -> dict:
    """sum c_jk T_j(x) T_k(y) of the 2-D series coef[key] at (x, y) (1-D arrays in [-1, 1]),
    one matrix product per key and chunk of points."""
    out = {k: np.empty(x.shape) for k in keys}
    coef = {k: np.asarray(coef[k]) for k in keys}
    nx = max(coef[k].shape[0] for k in keys)
    ny = max(coef[k].shape[1] for k in keys)
    for s in range(0, x.size, 16384):
        Tx, Ty = _basis(x[s:s + 16384], nx), _basis(y[s:s + 16384], ny)
        for k in keys:
            c = coef[k]
            out[k][s:s + 16384] = np.einsum("ij,ij->i", Tx[:, :c.shape[0]] @ c, Ty[:, :c.shape[1]])
    return out


def _plane_values(table: list, e: np.ndarray, phi: np.ndarray, keys) -> dict:
    """The plane table's values at (e, phi) (1-D arrays); for a table of the side R < 1
    (:func:`_below_one_fit`), NaN past the curve R = 1."""
    coef, y = table[0]["coef"], 4 / np.pi * phi - 1
    if "eps1" not in coef:
        return _series2(coef, 2 * e - 1, y, keys)
    e1 = np.polynomial.chebyshev.chebval(y, coef["eps1"])
    out, i = {k: np.full(e.shape, np.nan) for k in keys}, np.nonzero(e >= e1)[0]
    for k, v in _series2(coef, _eps_to_nodes(e[i], e1[i], 1.0, "lo"), y[i], keys).items():
        out[k][i] = v
    return out


def _stack(piece: dict, keys: tuple) -> np.ndarray:
    """The 1-D series of ``keys`` as the rows of one zero-padded matrix, kept in the piece
    (in memory): one matrix product evaluates them all."""
    stacks = piece.setdefault("stacks", {})
    if keys not in stacks:
        series = [piece["coef"][k] for k in keys]
        stacks[keys] = np.zeros((len(keys), max(c.size for c in series)))
        for row, c in zip(stacks[keys], series):
            row[:c.size] = c
    return stacks[keys]


def _table_values(table: list, e: np.ndarray, keys) -> dict:
    """The tabled results at epsilon values e (within [0, 1]), every key at once: a few
    points by :func:`_basis` and a matrix product, many by :func:`chebyshev_sums` (the
    generated models' recurrence)."""
    from ..derivation.chebyshev import chebyshev_sums

    out = {}
    for n, piece in enumerate(table):
        inside = slice(None) if len(table) == 1 else (e >= piece["lo"]) & ((e < piece["hi"]) | (n == len(table) - 1))
        t = _eps_to_nodes(e[inside], piece["lo"], piece["hi"], piece["edge"])
        if t.size <= 64:
            S = _stack(piece, tuple(keys))
            values = list((_basis(t, S.shape[1]) @ S.T).T)
        else:
            values = chebyshev_sums([piece["coef"][k] for k in keys], (t + 1) / 2)
        if len(table) == 1:
            return dict(zip(keys, values))
        for k, v in zip(keys, values):
            out.setdefault(k, np.empty(e.shape))[inside] = v
    return out


def _table_point(table: list, e: float, keys: tuple) -> list:
    """:func:`_table_values` at one epsilon in [0, 1], as floats in the order of ``keys``."""
    piece = next((p for p in table[:-1] if e < p["hi"]), table[-1])
    t = float(_eps_to_nodes(e, piece["lo"], piece["hi"], piece["edge"]))
    S = _stack(piece, keys)
    return (S @ np.cos(np.arange(S.shape[1]) * math.acos(min(max(t, -1.0), 1.0)))).tolist()


def _trimmed(c: np.ndarray) -> list:
    """A Chebyshev series (1-D or 2-D) cut, along each axis, after the last coefficient
    above 1e-15 of the largest (the rest is the solve's rounding), as nested lists."""
    big = np.argwhere(np.abs(c) > 1e-15 * np.abs(c).max())
    if not big.size:
        return np.zeros((1,) * c.ndim).tolist()
    return c[tuple(slice(0, n + 1) for n in big.max(axis=0))].tolist()
