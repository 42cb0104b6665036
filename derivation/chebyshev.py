"""Chebyshev representation of a function of epsilon on [0, 1], computed with mpmath.

Used for the exact model's averages that have no elementary closed form: the
function is sampled at n Chebyshev points of the first kind at high precision,
its Chebyshev coefficients follow from the discrete cosine sum, and the series
is cut where the coefficients fall below the requested tolerance.  The
generated code evaluates it with Clenshaw's recurrence (numerically stable).
"""

from __future__ import annotations

import mpmath as mp
import numpy


def coefficients(f, n: int, dps: int = 40) -> list:
    """c_0..c_{n-1} with f(eps) ~ sum c_k T_k(2 eps - 1) (c_0 not halved)."""
    with mp.workdps(dps):
        nodes = [mp.cos(mp.pi * (j + mp.mpf(1) / 2) / n) for j in range(n)]
        values = [f((t + 1) / 2) for t in nodes]
        coeffs = []
        for k in range(n):
            s = mp.fsum(values[j] * mp.cos(mp.pi * k * (j + mp.mpf(1) / 2) / n) for j in range(n))
            coeffs.append(s * (1 if k == 0 else 2) / n)
        return coeffs


def truncated(f, tol: float = 1e-17, n: int = 64, dps: int = 40) -> tuple[float, ...]:
    """The shortest series whose dropped coefficients sum below ``tol`` times
    the function's scale; raises if n points do not resolve f that far."""
    c = coefficients(f, n, dps)
    scale = max(abs(x) for x in c)
    tail = mp.mpf(0)
    for m in range(n - 1, -1, -1):
        tail += abs(c[m])
        if tail > tol * scale:
            break
    keep = m + 1
    if keep > n - 8:
        raise RuntimeError(f"{n} Chebyshev points do not resolve the function to {tol:g}")
    return tuple(float(x) for x in c[:keep])


def clenshaw(coeffs, epsilon):
    """sum_k coeffs[k] T_k(2 epsilon - 1), by Clenshaw's recurrence."""
    t2 = 4.0 * epsilon - 2.0
    b1 = b2 = 0.0
    for c in coeffs[:0:-1]:
        b1, b2 = c + t2 * b1 - b2, b1
    return coeffs[0] + 0.5 * t2 * b1 - b2


def chebyshev_sums(tables, epsilon):
    """(sum_k c[k] T_k(2 epsilon - 1) for each coefficient tuple c in ``tables``), all at
    once: for an array, the polynomials T_k by their three-term recurrence on chunks of
    16384 points (small enough to stay in cache), then one matrix product per chunk;
    for a scalar, Clenshaw's recurrence per series.  Both are stable on [0, 1]."""
    if type(epsilon) is float or numpy.ndim(epsilon) == 0:
        return tuple([clenshaw(c, epsilon) for c in tables])
    eps = numpy.asarray(epsilon, dtype=float)
    n = max(2, max(len(c) for c in tables))
    coef = numpy.zeros((len(tables), n))
    for j, c in enumerate(tables):
        coef[j, :len(c)] = c
    flat = eps.ravel()
    out = numpy.empty((len(tables), flat.size))
    T = numpy.empty((n, min(16384, flat.size)))
    for start in range(0, flat.size, 16384):
        t = 2.0 * flat[start:start + 16384] - 1.0
        Tm = T[:, :t.size]
        Tm[0], Tm[1] = 1.0, t
        t2 = 2.0 * t
        for k in range(2, n):
            numpy.multiply(t2, Tm[k - 1], out=Tm[k])
            Tm[k] -= Tm[k - 2]
        out[:, start:start + t.size] = coef @ Tm
    return tuple(row.reshape(eps.shape) for row in out)
