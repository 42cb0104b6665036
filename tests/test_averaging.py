"""Step 3-4: the averaging operator and the four averages, against
independent numerics (mpmath moments, Gauss-Legendre over the raw collision map)."""

import math

import mpmath as mp
import pytest
import sympy as sp

from roughdisks.derivation import averaging
from roughdisks.derivation.closure import collision_averages, r
from roughdisks.derivation.config import PAPER, ModelConfig
from roughdisks.derivation.symbols import alpha, epsilon, theta

from roughdisks import references as reference

EXACT_R2 = ModelConfig(name="exact_r2", asin="exact", trig="exact")


@pytest.mark.parametrize("a,b", [(0, 0), (2, 0), (3, 2), (1, 4), (5, 1), (4, 4)])
def test_theta_moments_against_mpmath(a, b):
    ref = mp.quad(lambda t: mp.sin(t) ** a * mp.cos(t) ** b, [0, mp.pi])
    assert float(averaging.theta_moment(a, b)) == pytest.approx(float(ref), abs=1e-14)  # measured 1e-48 (values near 0)


@pytest.mark.parametrize("p,q", [(0, 2), (3, 0), (2, 2), (1, 4), (5, 2)])
def test_cosine_series_reproduces_the_product(p, q):
    series = sum(c * sp.cos(k * alpha) for k, c in averaging.cosine_series(p, q))
    for a in (0.3, 1.1, 2.9):
        # measured 2.2e-16 on AMD EPYC
        assert float(series.subs(alpha, a)) == pytest.approx(math.cos(a) ** p * math.sin(a) ** q, abs=1e-14)


def test_denominator_is_pi_squared_for_both_asin_readings():
    for cfg in (PAPER, EXACT_R2):
        assert sp.simplify(averaging.collision_integral(sp.Integer(1), cfg) - sp.pi**2) == 0


def _series_value(expr, R, eps):
    return float(expr.subs({r: 2 * math.sqrt(2) * R, epsilon: eps}))


@pytest.mark.parametrize("eps", [0.0, 0.6, 1.0])
def test_exact_trig_series_is_the_taylor_polynomial_of_the_true_average(eps):
    """The R^2-truncated averages with exact asin and trig against quadrature of
    the raw collision map: dM1, dE and w'^2 are exact polynomials of degree <= 2
    in R, so they must agree to round-off at every R; dM2 is not, so its error
    is O(R^3) or smaller: above round-off, and halving R cuts it at least 6x
    (a wrong R^0, R^1 or R^2 coefficient gives 2x or 4x)."""
    avg = collision_averages(EXACT_R2)
    errors = {}
    for R in (0.1, 0.05):
        ref = reference.averages(R, eps)
        for name in ("dM1", "dM2", "dE", "w2"):
            errors.setdefault(name, []).append(abs(_series_value(getattr(avg, name), R, eps) - ref[name]))
    for name in ("dM1", "dE", "w2"):  # measured 4.9e-15 on AMD EPYC
        assert max(errors[name]) < 1e-13, (name, errors[name])
    e1, e2 = errors["dM2"]
    assert 1e-10 < e1 < 2e-3 and e2 < e1 / 6, (e1, e2)


def test_exact_r2_coefficients_are_the_known_rationals():
    """The exact low-order averages in closed form (MODEL.md's restatement):
    dE/m = (7/144 - eps^2/32) u^2 + (7/18 - eps^2/4) v'^2,  w'^2 = gamma^2/8 + (v'/D)^2."""
    avg = collision_averages(EXACT_R2)
    expected_dE = (sp.Rational(7, 144) - epsilon**2 / 32) * r**2 + sp.Rational(7, 18) - epsilon**2 / 4
    assert sp.simplify(avg.dE - expected_dE) == 0
    assert sp.simplify(avg.w2 - (r**2 / 8 + 1)) == 0
    # and the quadrature agrees at a small R to O(R^4)
    ref = reference.averages(0.02, 0.5)
    assert _series_value(avg.dE, 0.02, 0.5) == pytest.approx(ref["dE"], rel=1e-6)  # measured 5.1e-16 on AMD EPYC


def test_paper_maclaurin_reading_gives_the_printed_1024():
    """Eq 29's 1.024 is 1 + sin_4(pi)/(-pi)... i.e. the four-term Maclaurin
    polynomial of sin evaluated at 2 alpha2 = pi (product-to-sum argument)."""
    sin4_pi = sum((-1) ** j * math.pi ** (2 * j + 1) / math.factorial(2 * j + 1) for j in range(4))
    expected = 1 - sin4_pi / math.pi  # 2 <sin^2 alpha> = (2/pi^2) * (pi^2/2 - sin4(pi) pi/2)
    avg = collision_averages(PAPER)
    assert float(avg.w2.subs(r, 0)) == pytest.approx(expected, rel=1e-14)  # measured 2.2e-16 on AMD EPYC
    assert round(expected, 3) == 1.024


def test_integrand_must_be_trigonometric_polynomial():
    with pytest.raises(ValueError, match="polynomial"):
        averaging.collision_integral(theta * sp.cos(alpha), PAPER)
