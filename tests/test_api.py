"""Public API: evaluate() and stresses() against the report's printed formulas."""

import math

import mpmath as mp
import numpy as np
import pytest

import roughdisks
from roughdisks import evaluate, stresses


def printed_formulas(eps, C, Co=0.906):
    """Eq 33, 34 (with 0.386), 36a, 36b and 38 exactly as printed."""
    den = 0.386 - 0.244 * eps**2
    v2 = (0.0261 * eps**2 + 0.106 * eps + 0.0776) / den
    gap = math.sqrt(Co / C) - 1
    return {
        "v_prime": math.sqrt(v2),
        "w_prime": math.sqrt((-0.0038 * eps**2 + 0.109 * eps + 0.128) / den),
        "T21_star": (0.106 * eps + 0.124) * math.sqrt(v2) / gap,
        "T22_star": (0.0075 * eps**3 + 0.035 * eps**2 + 0.053 * eps + 0.027) / den / gap,
        "Tr_over_Tt": (0.06 - 0.04 * eps**2) / (0.3 * eps**2 + 1.1 * eps + 0.8) + 0.128,
    }


@pytest.mark.parametrize("eps", [0.0, 0.5, 0.8, 1.0])
def test_paper_close_to_printed_formulas_where_the_coefficients_agree(eps):
    """v' and T21* depend only on reproduced coefficients (to rounding): < 0.3 %.
    w', T22* and Tr/Tt inherit eq 25's and eq 29's differences: quoted in the README."""
    res = evaluate(eps, 0.5)
    ref = printed_formulas(eps, 0.5)
    # measured 1.2e-3: the model difference, not rounding
    assert float(res.v_prime) == pytest.approx(ref["v_prime"], rel=4e-3)
    assert float(res.T21_star) == pytest.approx(ref["T21_star"], rel=4e-3)  # measured 3.4e-3 (docs/errata.md: 0.00335)
    assert float(res.R) == pytest.approx(1 / (2 * math.sqrt(2) * ref["v_prime"]), rel=4e-3)  # measured 1.2e-3


def test_identities_between_outputs():
    eps = np.linspace(0, 1, 11)
    res = evaluate(eps, 0.4)
    np.testing.assert_allclose(res.R, 1 / (2 * math.sqrt(2) * res.v_prime), rtol=1e-14)  # measured 1.9e-16 on AMD EPYC
    np.testing.assert_allclose(res.delta_E, res.delta_M1, rtol=2e-15)  # eq 14; measured 1.8e-16 on AMD EPYC; 10x margin
    # Tr/Tt = (I/m) w'^2 / v'^2 with I/m = D^2/8, in these units
    # measured 3.4e-16 on AMD EPYC
    np.testing.assert_allclose(res.Tr_over_Tt, res.w_prime**2 / res.v_prime**2 / 8, rtol=1e-13)


def test_scalar_in_scalar_out_and_broadcasting():
    res = evaluate(0.8, 0.5)
    assert isinstance(res.T21_star, np.float64)
    eps = np.array([[0.2], [0.6], [1.0]])
    C = np.array([0.1, 0.3, 0.5, 0.7])
    grid = evaluate(eps, C)
    for name, value in grid.as_dict().items():
        assert value.shape == (3, 4), name
    assert grid.T21_star[1, 2] == evaluate(0.6, 0.5).T21_star
    assert grid.v_prime[2, 0] == grid.v_prime[2, 3]  # v' does not depend on C


def test_float32_input_gives_float64():
    res = evaluate(np.float32(0.8), np.array([0.5], dtype=np.float32))
    assert res.T21_star.dtype == np.float64


def test_near_close_packing_keeps_full_precision():
    """T21* (s/D) is independent of C; the gap must not lose digits as C -> Co."""
    Co = 0.906
    base = evaluate(0.8, 0.5).T21_star * (math.sqrt(Co / 0.5) - 1)
    mp.mp.dps = 40
    for k in (4, 8, 12, 15):
        C = Co * (1 - 10.0**-k)
        gap = mp.sqrt(mp.mpf(Co) / mp.mpf(C)) - 1
        assert float(evaluate(0.8, C).T21_star * gap) == pytest.approx(base, rel=1e-13)  # measured 6.0e-16 on AMD EPYC


def test_stresses_are_scaled_dimensionless_stresses():
    D, d, rho, g = 5.0, 0.5, 917.0, 1e-3
    s = stresses(D, d, rho, g, 0.5, 0.6)
    res = evaluate(0.5, 0.6)
    scale = rho * d * 0.6 * D**2 * g**2
    assert float(s.T21) == pytest.approx(scale * float(res.T21_star), rel=1e-15)  # measured 0
    assert float(s.T22) == pytest.approx(scale * float(res.T22_star), rel=1e-15)  # measured 0


@pytest.mark.parametrize("kwargs,match", [
    (dict(epsilon=1.2, concentration=0.5), r"epsilon must be in \[0, 1\]; got 1.2"),
    (dict(epsilon=-0.1, concentration=0.5), r"epsilon must be in \[0, 1\]"),
    (dict(epsilon=0.5, concentration=0.0), r"concentration must be in \(0, 0.906\)"),
    (dict(epsilon=0.5, concentration=0.95), r"concentration must be in \(0, 0.906\)"),
    (dict(epsilon=0.5, concentration=0.5, Co=1.0), r"Co must be in \(0, 0.9068996821171089\]"),
    (dict(epsilon=0.5, concentration=0.5, model="nope"), r"model must be one of paper, maclaurin5, .*, exact, printed, exact_flux, exact_flux_maxwellian, kinetic; got 'nope'"),
    (dict(epsilon="abc", concentration=0.5), r"epsilon must be a real number"),
    (dict(epsilon=[0.5, 0.7, 2.0], concentration=0.5), r"got 2.0 at index \(2,\)"),
    # issue 28: an integer beyond float range was an OverflowError
    (dict(epsilon=0.8, concentration=0.5, model="exact", mu=10**400),
     r"^mu must be a finite real number; got an integer too large for a float$"),
    (dict(epsilon=0.8, concentration=0.5, Co=10**400),
     r"^Co must be in \(0, 0.9068996821171089\]; got an integer too large for a float$"),
    (dict(epsilon=10**400, concentration=0.5), r"^epsilon must be a finite real number; got an integer too large"),
    # issue 28: a masked array in a list lost its mask, a numpy boolean in a list was taken as 1.0
    (dict(epsilon=[np.ma.array([0.3, 0.5], mask=[0, 1])], concentration=0.5),
     r"^epsilon holds a masked array; pass numpy.ma.filled"),
    (dict(epsilon=0.5, concentration=[0.3, (np.ma.array(0.5, mask=True),)]), r"^concentration holds a masked"),
    (dict(epsilon=[np.array(True), 0.5], concentration=0.5), r"^epsilon must be a real number or an array of real"),
    (dict(epsilon=[[np.array([True, False])], [[0.2, 0.3]]], concentration=0.5), r"^epsilon must be a real number"),
    # issue 28: exact_flux_maxwellian ignored contradicting choices given explicitly
    (dict(epsilon=0.8, concentration=0.5, model="exact_flux_maxwellian", spins="mean"),
     r"^model 'exact_flux_maxwellian' fixes spins='fluctuating'; got spins='mean'$"),
    (dict(epsilon=0.8, concentration=0.5, model="exact_flux_maxwellian", weighting="uniform"),
     r"^model 'exact_flux_maxwellian' fixes weighting='flux'; got weighting='uniform'$"),
    (dict(epsilon=0.8, concentration=0.5, model="exact_flux_maxwellian", distribution="constant"),
     r"^model 'exact_flux_maxwellian' fixes distribution='maxwellian'; got distribution='constant'$"),
])
def test_bad_input_names_parameter_and_range(kwargs, match):
    with pytest.raises(ValueError, match=match):
        evaluate(**kwargs)


@pytest.mark.parametrize("name", ["D", "d", "rho_s", "shear_rate"])
@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_bad_dimensional_input(name, bad):
    args = dict(D=1.0, d=0.1, rho_s=900.0, shear_rate=1.0)
    args[name] = bad
    with pytest.raises(ValueError, match=rf"{name} must be in \(0, inf\)"):
        stresses(epsilon=0.5, concentration=0.5, **args)


def test_nan_propagates_silently():
    res = evaluate([0.5, math.nan], 0.5)
    assert np.isfinite(res.T21_star[0]) and np.isnan(res.T21_star[1])


def test_public_names():
    assert roughdisks.available_models()[0] == "paper"
    assert {"exact", "printed", "exact_flux"} <= set(roughdisks.available_models())
    for name in ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt"):
        assert hasattr(evaluate(0.5, 0.5), name)


def test_exact_flux_maxwellian_leaves_the_rate_free():
    """exact_flux_maxwellian fixes weighting, distribution and spins, not the rate: rate="enskog"
    (a KeyError before) is the spelled-out combination with Enskog's rate."""
    spelled = evaluate(0.8, 0.5, model="exact", weighting="flux", distribution="maxwellian", spins="fluctuating",
                       rate="enskog")
    named = evaluate(0.8, 0.5, model="exact_flux_maxwellian", rate="enskog", spins="fluctuating")
    assert named == spelled
    assert named.T21_star != evaluate(0.8, 0.5, model="exact_flux_maxwellian").T21_star
