"""Numerical stability on hard cases, against the derivation evaluated at 40 digits."""

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from roughdisks import evaluate
from roughdisks.derivation import precise
from roughdisks.derivation.config import EXACT, PAPER


CO = 0.906
REF = {"paper": precise.relations_mp(PAPER), "exact": precise.relations_mp(EXACT)}
OUT = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt")


def rel_err(model, name, eps, C, value):
    with mp.workdps(40):
        ref = REF[model][name](mp.mpf(float(eps)), mp.mpf(float(C)), mp.mpf(CO))
        return abs(float((mp.mpf(float(value)) - ref) / ref))


@pytest.mark.parametrize("model", ["paper", "exact"])
@pytest.mark.parametrize("k", [1, 3, 6, 9, 12, 15])
def test_close_packing_limit_keeps_full_precision(model, k):
    """C = Co (1 - 10^-k): the gap (Co/C)^(1/2) - 1 ~ 10^-k/2 is evaluated
    without cancellation, so T21* and T22* keep ~1e-15 relative accuracy."""
    C = CO * (1 - 10.0**-k)
    res = evaluate(0.7, C, model=model)
    for name in ("T21_star", "T22_star"):
        assert rel_err(model, name, 0.7, C, getattr(res, name)) < 1e-13, name  # measured 4.9e-16 on AMD EPYC


@pytest.mark.parametrize("model", ["paper", "exact"])
@pytest.mark.parametrize("C", [1e-3, 1e-30, 1e-150, 1e-300, 5e-324])
def test_dilute_limit_has_no_spurious_zero_inf_or_nan(model, C):
    res = evaluate(0.7, C, model=model)
    for name in OUT:
        value = float(getattr(res, name))
        assert math.isfinite(value) and value > 0, name
        assert rel_err(model, name, 0.7, C, value) < 1e-13, name  # measured 5.0e-16 on AMD EPYC


@pytest.mark.parametrize("model", ["paper", "exact"])
@pytest.mark.parametrize("eps", [0.0, np.nextafter(0.0, 1.0), np.nextafter(1.0, 0.0), 1.0])
def test_restitution_end_points_and_one_ulp_inside(model, eps):
    res = evaluate(eps, 0.5, model=model)
    for name in OUT:
        assert rel_err(model, name, eps, 0.5, getattr(res, name)) < 1e-13, name  # measured 2.5e-16 on AMD EPYC


def test_zero_d_empty_and_broadcast_inputs():
    zero_d = evaluate(np.array(0.5), np.array(0.4))
    assert np.ndim(zero_d.T21_star) == 0
    empty = evaluate(np.array([]), 0.5)
    assert empty.T21_star.shape == (0,) and empty.v_prime.shape == (0,)
    grid = evaluate(np.linspace(0, 1, 3)[:, None, None], np.array([0.2, 0.4])[None, :, None])
    assert grid.T22_star.shape == (3, 2, 1) and grid.v_prime.shape == (3, 2, 1)
    with pytest.raises(ValueError, match=r"must broadcast together; got shapes \(3,\) and \(4,\)"):
        evaluate(np.zeros(3), np.full(4, 0.5))


def test_nan_propagates_without_warning():
    # the suite runs with warnings as errors (pyproject filterwarnings)
    res = evaluate(np.array([np.nan, 0.5]), np.array([0.5, np.nan]))
    for name in OUT:
        assert np.isnan(getattr(res, name)[0]), name
    assert np.isfinite(res.v_prime[1]) and np.isnan(res.T21_star[1])


def test_float32_rule_is_float64_out():
    res = evaluate(np.float32(0.3), np.float32(0.6), model="exact")
    assert res.T21_star.dtype == np.float64
    assert res.T21_star == evaluate(float(np.float32(0.3)), float(np.float32(0.6)), model="exact").T21_star


@pytest.mark.parametrize("bad,match", [
    (1 + 2j, "real number"), (np.array([0.5 + 1j]), "real number"), ("0.5", "real number"),
    (True, "real number"), ([0.5, "a"], "real number"), (None, "real number"),
])
def test_non_numbers_are_rejected(bad, match):
    with pytest.raises(ValueError, match=f"epsilon must be a {match}"):
        evaluate(bad, 0.5)


@settings(max_examples=200, deadline=None)
@given(eps=st.floats(0.0, 1.0), c1=st.floats(1e-12, CO, exclude_max=True),
       c2=st.floats(1e-12, CO, exclude_max=True), model=st.sampled_from(["paper", "exact", "series_r4"]))
def test_outputs_finite_positive_and_stresses_increase_with_concentration(eps, c1, c2, model):
    lo, hi = sorted((c1, c2))
    a, b = evaluate(eps, lo, model=model), evaluate(eps, hi, model=model)
    for name in OUT:
        assert math.isfinite(getattr(a, name)) and getattr(a, name) > 0, name
    assert a.delta_M2 < 0 < a.delta_M1
    # T* = f(eps) / (s/D): s/D falls as C rises (eq 13), so both stresses rise
    # (to rounding: two concentrations one ulp apart may round either way)
    assert b.T21_star >= a.T21_star * (1 - 1e-15) and b.T22_star >= a.T22_star * (1 - 1e-15)
    assert a.v_prime == b.v_prime
