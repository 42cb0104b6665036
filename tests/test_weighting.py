"""The flux weighting (issue 13): every collision counted with its approach speed V_AN.

References: Gauss-Legendre quadrature of the raw collision map with the weight V_AN
and its own secant closure; Monte Carlo of collisions weighted by V_AN."""

import math

import pytest

import roughdisks
from roughdisks import references

CLOSED = ("R", "v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt")


@pytest.mark.parametrize("eps", [0.0, 0.3, 0.6, 0.8, 1.0])
def test_exact_flux_against_an_independent_closure(eps):
    ref = references.outputs(lambda R, e: references.averages(R, e, n=96, weighting="flux"), eps, C=0.4)
    got = roughdisks.evaluate(eps, 0.4, model="exact", weighting="flux")
    for key in CLOSED:
        assert abs(float(getattr(got, key)) / ref[key] - 1) < 1e-12, key  # measured 6.0e-15 on AMD EPYC


@pytest.mark.parametrize("eps", [0.2, 0.9])
def test_flux_averages_against_monte_carlo(eps):
    """dM1, dM2, dE at the model's own R, within 4 standard errors of 4e5 weighted collisions."""
    got = roughdisks.evaluate(eps, 0.5, model="exact", weighting="flux")
    R = float(got.R)
    mc, se = references.monte_carlo(R, eps, 400_000, seed=5, weighting="flux")
    u = 2 * math.sqrt(2) * R  # D gamma in units of v' (v' = D = 1)
    for name, value, scale in (("dM1", got.delta_M1, u), ("dM2", got.delta_M2, u), ("dE", got.delta_E, u * u)):
        assert abs(float(value) * scale - mc[name]) < 4 * se[name], name


def test_weighting_keyword_is_checked():
    with pytest.raises(ValueError, match=r"weighting='flux' is derived for model exact only; got model 'paper'"):
        roughdisks.evaluate(0.8, 0.5, weighting="flux")
    with pytest.raises(ValueError, match=r"weighting must be 'uniform' or 'flux'; got 'speed'"):
        roughdisks.evaluate(0.8, 0.5, model="exact", weighting="speed")
    d = roughdisks.derivatives(0.8, 0.5, model="exact", weighting="flux")
    assert d.dT21_star_dconcentration > 0


def test_uniform_weighting_is_the_default_and_unchanged():
    a = roughdisks.evaluate(0.7, 0.5, model="exact")
    b = roughdisks.evaluate(0.7, 0.5, model="exact", weighting="uniform")
    assert a == b
