"""Step 3: the collision average over theta in [0, pi], alpha in [alpha1, alpha2].

<f> = int_0^pi int_{-alpha2}^{alpha2} f dalpha dtheta / int_0^pi int_{-alpha2}^{alpha2} dalpha dtheta

with alpha2 = -alpha1 = pi/2 - asin(R sin 2 theta) (eq 15, or eq 17 when asin is
linear).  Nothing here calls ``sympy.integrate``; both integrals are reduced to
closed-form moments:

* alpha: cos^p(alpha) sin^q(alpha) is a finite cosine series (product to sum),
  and int_{-a}^{a} cos(k alpha) dalpha = 2 sin(k a)/k (2a for k = 0);
* alpha2 then enters only through alpha2 and sin(k alpha2), each turned into a
  polynomial in x = R sin 2 theta by the configuration (Appendix A);
* theta: the integrand is a polynomial in sin(theta), cos(theta), and
  int_0^pi sin^a cos^b dtheta = B((a+1)/2, (b+1)/2) for even b, 0 for odd b.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .config import ModelConfig
from .symbols import R, alpha, theta

_ca, _sa, _ct, _st, _x, _z, _y = sp.symbols("c_alpha s_alpha c_theta s_theta x z y")
# markers of the two non-polynomial functions of x = R sin 2theta in the exact model
_ASIN, _SQRT = sp.symbols("asin_x sqrt_1_minus_x2")


class J_asin(sp.Function):
    """J_asin(a, b, R) = int_0^pi sin^a(theta) cos^b(theta) asin(R sin 2theta) dtheta.

    Odd in R; zero for even b (theta -> pi - theta flips the sign of the integrand).
    """

    nargs = 3


class J_sqrt(sp.Function):
    """J_sqrt(a, b, R) = int_0^pi sin^a(theta) cos^b(theta) sqrt(1 - R^2 sin^2 2theta) dtheta.

    Even in R; zero for odd b (theta -> pi - theta flips the sign of the integrand).
    """

    nargs = 3


@lru_cache(maxsize=None)
def cosine_series(p: int, q: int) -> tuple[tuple[int, sp.Expr], ...]:
    """cos(a)^p sin(a)^q for even q as sum_k c_k cos(k a); returns ((k, c_k), ...)."""
    z = _z  # z = exp(i a)
    e = sp.expand(((z + 1 / z) / 2) ** p * ((z - 1 / z) / (2 * sp.I)) ** q)
    coeffs = {}
    for term in sp.Add.make_args(e):
        c, k = term.as_coeff_exponent(z)
        coeffs[int(k)] = coeffs.get(int(k), 0) + c
    out = [(0, sp.nsimplify(coeffs.get(0, 0)))]
    for k in range(1, p + q + 1):
        ck = coeffs.get(k, 0) + coeffs.get(-k, 0)
        if ck != 0:
            out.append((k, sp.nsimplify(ck)))
    return tuple(out)


def _truncate(poly_expr: sp.Expr, var: sp.Symbol, order: int) -> sp.Expr:
    """Drop the powers of ``var`` above ``order`` from a polynomial."""
    p = sp.Poly(sp.expand(poly_expr), var)
    return sp.Add(*(c * var**m for (m,), c in p.terms() if m <= order))


def _series(expr: sp.Expr, var: sp.Symbol, order: int) -> sp.Expr:
    """Taylor polynomial of expr in ``var`` about 0, through var**order."""
    return sp.series(expr, var, 0, order + 1).removeO()


@lru_cache(maxsize=None)
def alpha2_series(config: ModelConfig) -> sp.Expr:
    """alpha2 as a polynomial in x = R sin 2 theta through x**r_order (eq 15/17);
    exactly pi/2 - asin(x) in the exact model (``r_order`` None)."""
    if config.r_order is None:
        return sp.pi / 2 - _ASIN
    if config.asin == "linear":
        return sp.pi / 2 - _x
    return sp.pi / 2 - _series(sp.asin(_x), _x, config.r_order)


def maclaurin_sin(y: sp.Expr, terms: int) -> sp.Expr:
    """sin y by its Maclaurin polynomial with ``terms`` non-zero terms (Appendix A)."""
    return sp.Add(*((-1) ** j * y ** (2 * j + 1) / sp.factorial(2 * j + 1) for j in range(terms)))


@lru_cache(maxsize=None)
def sin_k_alpha2(k: int, config: ModelConfig) -> sp.Expr:
    """sin(k alpha2) as a polynomial in x through x**r_order; in the exact model
    sin(k arccos x) = sqrt(1 - x^2) U_{k-1}(x) exactly."""
    if config.r_order is None:
        return sp.expand(_SQRT * sp.chebyshevu(k - 1, _x))
    a2 = alpha2_series(config)
    if config.trig == "maclaurin":
        return _truncate(maclaurin_sin(k * a2, config.maclaurin_terms), _x, config.r_order)
    # true sine: sin(k pi/2 - k d) with d = pi/2 - alpha2 = O(x)
    d = sp.expand(sp.pi / 2 - a2)
    kp = k * sp.pi / 2
    cos_d = _truncate(_series(sp.cos(_y), _y, config.r_order).subs(_y, d), _x, config.r_order)
    sin_d = _truncate(_series(sp.sin(_y), _y, config.r_order).subs(_y, d), _x, config.r_order)
    return sp.expand(sp.sin(kp) * cos_d - sp.cos(kp) * sin_d)


@lru_cache(maxsize=None)
def alpha_moment(p: int, q: int, config: ModelConfig) -> sp.Expr:
    """int_{-alpha2}^{alpha2} cos^p sin^q dalpha as a polynomial in x."""
    if q % 2:
        return sp.Integer(0)
    total = sp.Integer(0)
    for k, c in cosine_series(p, q):
        total += c * (2 * alpha2_series(config) if k == 0 else 2 * sin_k_alpha2(k, config) / k)
    return sp.expand(total)


@lru_cache(maxsize=None)
def theta_moment(a: int, b: int) -> sp.Expr:
    """int_0^pi sin^a(theta) cos^b(theta) dtheta (Beta function; 0 for odd b)."""
    if b % 2:
        return sp.Integer(0)
    h = sp.Rational(1, 2)
    return sp.simplify(sp.gamma(a * h + h) * sp.gamma(b * h + h) / sp.gamma((a + b) * h + 1))


def _to_polynomial_form(expr: sp.Expr) -> sp.Expr:
    return sp.expand(
        expr.subs({sp.sin(alpha): _sa, sp.cos(alpha): _ca, sp.sin(theta): _st, sp.cos(theta): _ct})
    )


def _theta_integral(poly_expr: sp.Expr) -> sp.Expr:
    """int_0^pi of a polynomial in sin/cos theta, linear in the asin/sqrt markers."""
    result = sp.Integer(0)
    for (a, b, m_asin, m_sqrt), coeff in sp.Poly(poly_expr, _st, _ct, _ASIN, _SQRT).terms():
        if m_asin + m_sqrt > 1:
            raise ValueError("the exact alpha moments are linear in asin(x) and sqrt(1 - x^2)")
        if m_asin:
            term = J_asin(a, b, R) if b % 2 else 0
        elif m_sqrt:
            term = J_sqrt(a, b, R) if b % 2 == 0 else 0
        else:
            term = theta_moment(a, b)
        result += coeff * term
    return result


def collision_integral(expr: sp.Expr, config: ModelConfig) -> sp.Expr:
    """int_0^pi int_{-alpha2}^{alpha2} expr dalpha dtheta, truncated after R**r_order.

    ``expr`` must be a polynomial in sin/cos of theta and alpha with
    coefficients free of theta and alpha.  In the exact model (``r_order``
    None) nothing is truncated: what the theta -> pi - theta parity does not
    cancel is left as the functions J_asin and J_sqrt of R.
    """
    e = _to_polynomial_form(expr)
    if e.has(theta) or e.has(alpha):
        raise ValueError("integrand must be a polynomial in sin/cos of theta and alpha")
    poly_alpha = sp.Poly(e, _ca, _sa)
    after_alpha = sp.Integer(0)
    for (p, q), coeff in poly_alpha.terms():
        after_alpha += coeff * alpha_moment(p, q, config)
    after_alpha = sp.expand(after_alpha.subs(_x, 2 * R * _st * _ct))
    if config.r_order is not None:
        after_alpha = _truncate(after_alpha, R, config.r_order)
    return sp.expand(_theta_integral(after_alpha))


def collision_average(expr: sp.Expr, config: ModelConfig, weight: sp.Expr = sp.Integer(1)) -> sp.Expr:
    """<expr> over the collision domain, each collision counted with ``weight``
    (1: the report's uniform measure, whose denominator is pi**2 for both asin
    choices; V_AN for the flux weighting)."""
    return sp.expand(collision_integral(expr * weight, config) / collision_integral(weight, config))
