"""The derived results written in the report's printed forms (eq 6, 23-38).

Each printed equation is a polynomial, or a ratio of polynomials, in epsilon;
:func:`report_coefficients` returns its coefficients under one configuration,
keyed ``"<eq>/<part>/eps<k>"`` exactly as in ``printed_coefficients.toml``.
Ratios are normalised as the report does: every denominator is the v'^2
coefficient of dE (eq 32), and eq 38's fraction is scaled by 10.
"""

from __future__ import annotations

import sympy as sp

from .closure import Averages
from .kinematics import mean_spin
from .symbols import epsilon, gamma, r


def _eps_coeffs(expr: sp.Expr, eq: str, part: str) -> dict[str, sp.Expr]:
    p = sp.Poly(sp.expand(expr), epsilon)
    return {f"{eq}/{part}/eps{m}": c for (m,), c in p.terms()}


def _r_coeff(expr: sp.Expr, power: int) -> sp.Expr:
    return sp.Poly(sp.expand(expr), r).coeff_monomial(r**power)


def report_coefficients(avg: Averages, K: sp.Expr) -> dict[str, sp.Expr]:
    """Coefficients of eq 6, 23, 25, 29, 32, 33, 34, 35b/36b and 38 (exact SymPy numbers).

    With u = D gamma:
      dM1/m = u m1                                  (eq 23)
      dM2/m = -(1/v') (a u^2 + b (1 + eps) v'^2)    (eq 25)
      w'^2  = c gamma^2 + d (v'/D)^2                (eq 29)
      dE/m  = u^2 e_u + v'^2 e_v                    (eq 32)
      (v'/u)^2 = (m1 - e_u) / e_v                   (eq 33, and inside eq 36a)
      (w'/gamma)^2 = (c e_v + d (m1 - e_u)) / e_v   (eq 34)
      T22* s/D = (a e_v + b (1+eps) (m1 - e_u)) / e_v   (eq 35b, 36b)
      Tr/Tt = 10 (K/4) c e_v / (10 (m1 - e_u)) + (K/4) d   (eq 38)
    eq 36a repeats the coefficients of eq 23 and 33 and is not listed again.
    """
    m1 = _r_coeff(avg.dM1, 1)
    a, b1 = -_r_coeff(avg.dM2, 2), -_r_coeff(avg.dM2, 0)
    c, d = _r_coeff(avg.w2, 2), _r_coeff(avg.w2, 0)
    e_u, e_v = _r_coeff(avg.dE, 2), _r_coeff(avg.dE, 0)
    b, rem = sp.div(sp.Poly(b1, epsilon), sp.Poly(1 + epsilon, epsilon))
    if not rem.is_zero or b.degree() > 0:
        raise RuntimeError("dM2's v'^2 term is expected to be b (1 + eps)")
    num33 = sp.expand(m1 - e_u)
    out: dict[str, sp.Expr] = {"6/gamma/eps0": mean_spin() / gamma}
    out |= _eps_coeffs(m1, "23", "Dgamma")
    out |= _eps_coeffs(a, "25", "Dgamma2") | {"25/v2_over_1plus_eps/eps0": b.as_expr()}
    out |= _eps_coeffs(c, "29", "gamma2") | _eps_coeffs(d, "29", "v2_over_D2")
    out |= _eps_coeffs(e_u, "32", "Dgamma2") | _eps_coeffs(e_v, "32", "v2")
    out |= _eps_coeffs(num33, "33", "num") | _eps_coeffs(e_v, "33", "den")
    out |= _eps_coeffs(c * e_v + d * num33, "34", "num") | _eps_coeffs(e_v, "34", "den")
    out |= _eps_coeffs(a * e_v + b1 * num33, "35b", "num") | _eps_coeffs(e_v, "35b", "den")
    out |= _eps_coeffs(10 * K / 4 * c * e_v, "38", "num") | _eps_coeffs(10 * num33, "38", "den")
    out["38/const/eps0"] = K / 4 * d
    return dict(sorted(out.items()))
