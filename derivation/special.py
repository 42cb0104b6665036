"""The two families of theta integrals left by the exact model, as hypergeometric series.

    J_asin(a, b, R) = int_0^pi sin^a cos^b asin(R sin 2theta) dtheta   (b odd)
    J_sqrt(a, b, R) = int_0^pi sin^a cos^b sqrt(1 - R^2 sin^2 2theta) dtheta   (b even)

Expanding asin and the square root in x = R sin 2theta and integrating term by
term with the Beta moments gives a power series in y = R^2 whose term ratio
is rational in the index: a generalised hypergeometric function,

    J = R^s * t0 * pFq(a_1..a_p; b_1..b_q; y)      (s = 1 for J_asin, 0 for J_sqrt),

convergent for R < 1.  :func:`hypergeometric_form` finds (t0, a, b) with
SymPy; :func:`evaluate` sums it with mpmath at any precision.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath as mp
import sympy as sp

from .averaging import J_asin, J_sqrt

_k = sp.Symbol("k", integer=True, nonnegative=True)
_y = sp.Symbol("y", positive=True)


def _beta_moment(a, b):
    h = sp.Rational(1, 2)
    return sp.gamma((a + 1) * h) * sp.gamma((b + 1) * h) / sp.gamma((a + b) * h + 1)


def series_term(kind: str, a: int, b: int) -> sp.Expr:
    """The k-th term of J/R^s as a function of k and y = R^2."""
    if kind == "asin":  # asin x = sum (2k)! / (4^k k!^2 (2k+1)) x^(2k+1)
        c = sp.factorial(2 * _k) / (4**_k * sp.factorial(_k) ** 2 * (2 * _k + 1))
        return c * 2 ** (2 * _k + 1) * _y**_k * _beta_moment(a + 2 * _k + 1, b + 2 * _k + 1)
    if kind == "sqrt":  # sqrt(1 - x^2) = sum binomial(1/2, k) (-x^2)^k
        c = sp.binomial(sp.Rational(1, 2), _k) * (-1) ** _k
        return c * 4**_k * _y**_k * _beta_moment(a + 2 * _k, b + 2 * _k)
    raise ValueError(kind)


@lru_cache(maxsize=None)
def hypergeometric_form(kind: str, a: int, b: int) -> tuple[sp.Expr, tuple, tuple]:
    """(t0, upper, lower) with J/R^s = t0 * pFq(upper; lower; R^2)."""
    term = series_term(kind, a, b)
    ratio = sp.factor(sp.hypersimp(term, _k) / _y)
    num, den = sp.fraction(ratio)
    upper, lower, scale = [], [], sp.Integer(1)
    for poly, out, sign in ((num, upper, 1), (den, lower, -1)):
        p = sp.Poly(poly, _k)
        scale *= p.LC() ** sign
        for root, mult in sp.roots(p).items():
            out.extend([-root] * mult)
    if scale != 1:
        raise RuntimeError(f"unexpected argument scale {scale} in the series of J_{kind}({a}, {b})")
    # pFq's term ratio carries 1/(k + 1) from its k!: take it from the ratio's
    # denominator, or compensate with an upper parameter 1
    if sp.Integer(1) in lower:
        lower.remove(sp.Integer(1))
    else:
        upper.append(sp.Integer(1))
    t0 = sp.nsimplify(sp.gammasimp(term.subs(_k, 0)))
    return t0, tuple(sorted(upper)), tuple(sorted(lower))


def evaluate(func: sp.Function, R) -> mp.mpf:
    """mpmath value of J_asin(a, b, R) or J_sqrt(a, b, R) at the working precision."""
    kind = "asin" if func.func is J_asin else "sqrt"
    a, b = int(func.args[0]), int(func.args[1])
    if (kind == "asin") != (b % 2 == 1):
        return mp.mpf(0)
    t0, upper, lower = hypergeometric_form(kind, a, b)
    R = mp.mpf(R)
    value = mp.mpf(sp.N(t0, mp.mp.dps + 5)) * mp.hyper([mp.mpf(sp.N(u, mp.mp.dps + 5)) for u in upper],
                                                       [mp.mpf(sp.N(l, mp.mp.dps + 5)) for l in lower], R**2)
    return value * R if kind == "asin" else value


def lambdify_mp(args, expr, cse: bool = False):
    """``sympy.lambdify`` to mpmath, with J_asin and J_sqrt summed by :func:`evaluate`
    (``cse``: each repeated subexpression, a J function above all, evaluated once)."""
    R = sp.Symbol("R")
    J = {
        "J_asin": lambda a, b, x: evaluate(J_asin(a, b, R), x),
        "J_sqrt": lambda a, b, x: evaluate(J_sqrt(a, b, R), x),
    }
    return sp.lambdify(args, expr, modules=[J, "mpmath"], cse=cse)
