"""The edges of Walton's law at run time (issue 28): each limit computed to full
precision where it can be, refused with a one-line ValueError where it cannot, and
checked on both sides against a route other than roughdisks.friction."""

import numpy as np
import pytest

import roughdisks
from roughdisks import friction
from roughdisks.references import averages, mp_walton_averages, outputs

OUTPUTS = ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt", "R")
EPS = np.array([0.0, 0.3, 0.8, 1.0])


@pytest.fixture(autouse=True)
def _solved(monkeypatch):
    """Every value here solved, none read from a table another test left on disk."""
    for name in ("_table", "_plane"):
        monkeypatch.setattr(friction.tables, name, lambda *a, **k: None)


@pytest.mark.parametrize("mu", [1e15, 1e17, 1e20, 1e50, 1e100])
def test_large_mu_is_infinite_friction(mu):
    """The sliding pieces are O(1/mu) thin: far beyond mu ~ 1e16 (cos phi < 1e-17) the
    contact sticks everywhere, below it the pieces are kept; either way the generated
    exact model (mu = inf, its own closed form) is met.  mu = 1e50 and 1e100 gave NaN
    (the pieces' rounding times (mu/K)^2)."""
    ref = roughdisks.evaluate(EPS, 0.5, model="exact")
    got = roughdisks.evaluate(EPS, 0.5, model="exact", mu=mu)
    for k in OUTPUTS:
        # measured 2.7e-15 on AMD EPYC (mu = 1e15: the 1/mu term is 1e-16); 10x margin
        np.testing.assert_allclose(getattr(got, k), getattr(ref, k), rtol=5e-14, err_msg=k)


def _w_at_K0(eps, n=80):
    """w' as K -> 0 with mu = inf, B = 0: Richardson's extrapolation (w' is analytic in
    K, w0 - 7.5 K at eps = 0.8) of references.outputs over the A1a-f matrix quadrature
    at K = 1e-4, 5e-5, 2.5e-5 (that float route loses digits like 1e-16/K)."""
    K = np.array([1e-4, 5e-5, 2.5e-5])
    w = [outputs(lambda R, e, k=k: averages(R, e, n=n, K=k, B=0.0), eps, C=0.5, K=k)["w_prime"] for k in K]
    return float(np.polyval(np.polyfit(K, w, 2), 0.0))


@pytest.mark.parametrize("K", [1e-20, 1e-35, 1e-100])
def test_small_K_at_finite_mu_keeps_w(K):
    """K -> 0 at mu = 0.3: the cone's slope mu b/a grows like 1/K, the contact sticks
    everywhere, and w' tends to its K -> 0 value at mu = inf (the sliding part and the
    K dependence are both O(K)).  K = 1e-35 gave w' = 0, K = 1e-200 NaN (K^2 underflows:
    refused below 1e-100)."""
    got = roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.3, K=K)
    # measured 1.2e-11 on AMD EPYC (the extrapolation's own error); 10x margin
    assert float(got.w_prime) == pytest.approx(_w_at_K0(0.8), rel=1.5e-10)
    assert 0 < float(got.Tr_over_Tt) < K  # Tr/Tt = K w'^2 / (8 v'^2)


def test_K_below_its_floor_is_refused():
    with pytest.raises(ValueError, match=r"^K must be in \[1e-100, 1\]; got 1e-200$"):
        roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.3, K=1e-200)


def test_B_next_to_one_is_refused_and_its_edge_holds():
    """eq 9 loses digits like 1e-17/(1 - B)^2 (its terms cancel to (1 - B)^2): B = 1 - 1e-6
    gave w' = 0.  B = 0.999 still agrees with references.outputs (the A1a-f matrix in
    float, its own error ~1e-16/(1 - B)); above 0.999 (but B = 1, no torque) is refused."""
    got = roughdisks.evaluate(0.8, 0.5, model="exact", B=0.999)
    ref = outputs(lambda R, e: averages(R, e, n=80, K=0.5, B=0.999), 0.8, C=0.5, K=0.5)
    # measured 1.1e-11 on AMD EPYC; 10x margin
    assert float(got.w_prime) == pytest.approx(ref["w_prime"], rel=2e-10)
    for B in (0.9995, 1 - 1e-6):
        with pytest.raises(ValueError, match=r"^B must be in \[-1, 0\.999\] or 1; got "):
            roughdisks.evaluate(0.8, 0.5, model="exact", B=B)
    assert np.isnan(roughdisks.evaluate(0.8, 0.5, model="exact", B=1.0).w_prime)  # no torque: w' free


def test_mu_next_to_zero_is_refused():
    for mu in (9.99e-7, [0.3, 1e-300]):
        with pytest.raises(ValueError, match=r"^mu must be 0 or in \[1e-06, inf\]; got "):
            roughdisks.evaluate(0.8, 0.5, model="exact", mu=mu)
    assert np.isnan(roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.0).w_prime)  # no torque: w' free


@pytest.mark.parametrize("mu,K", [(1e-6, 0.5), (np.inf, 1e-7)])
def test_eps_one_with_little_dissipation_solves_eq_14(mu, K):
    """eps = 1 dissipates only by friction: R -> 0 like sqrt(mu) (or sqrt(K)); mu = 1e-6
    gave NaN (R = 6e-4 was below the bracket).  The R found balances eq 14 in a 25-digit
    mpmath quadrature of the raw impulses (references.mp_walton_averages)."""
    R = float(roughdisks.evaluate(1.0, 0.5, model="exact", mu=mu, K=K).R)
    ref = mp_walton_averages(R, 1.0, mu, 0, K, dps=15)
    # the balance is quadratic in R about 0: its relative residual is twice R's error;
    # measured 6.8e-14 (mu = 1e-6, R = 6e-4) and 3.5e-13 (K = 1e-7, R = 1.7e-4) on AMD
    # EPYC; 10x margin
    assert abs(2 * R * ref["dM1"] - ref["dE"]) < 4e-12 * ref["dE"]


@pytest.mark.parametrize("eps,mu,K", [(1.0, np.inf, 1e-9), (1.0, np.inf, 1e-14), (1 - 1e-9, 0.0, 0.5)])
def test_too_little_dissipation_for_float64_is_refused(eps, mu, K):
    """R below 1e-4 (R's error grows like 1/R: 1.8e-12 at R = 1.7e-5): eps = 1 with
    K = 1e-14, or eps = 1 - 1e-14 without friction, gave NaN silently."""
    with pytest.raises(ValueError, match=r"collisions dissipate too little energy for float64"):
        roughdisks.evaluate(eps, 0.5, model="exact", mu=mu, K=K)
