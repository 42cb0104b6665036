"""The exact model, verified independently: 30-digit mpmath quadrature of the
raw collision integrals, Monte Carlo sampling of collisions, Appendix B."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from roughdisks import evaluate
from roughdisks.derivation import precise, special
from roughdisks.derivation.averaging import J_asin, J_sqrt
from roughdisks.derivation.closure import collision_averages, r
from roughdisks.derivation.config import EXACT, MODELS
from roughdisks.derivation.symbols import epsilon

from roughdisks import references as reference

AVG = collision_averages(EXACT)
NAMES = ("dM1", "dM2", "dE", "w2")


def exact_average(name, R, eps):
    """The derived exact average at (R, eps), evaluated with mpmath (v' = D = 1)."""
    f = special.lambdify_mp((r, epsilon), getattr(AVG, name))
    return f(2 * mp.sqrt(2) * mp.mpf(R), mp.mpf(eps))


def test_which_averages_depend_on_R_only_polynomially():
    """Symbolic, not sampled: the theta -> pi - theta parity removes every
    asin and square-root term from dM1, dE and w'^2, so they are exact
    polynomials in R (dM1/(m D gamma), and the coefficients of dE and w'^2,
    do not depend on R at all); only dM2 keeps the J functions."""
    for name in ("dM1", "dE", "w2"):
        assert not getattr(AVG, name).has(J_asin, J_sqrt), name
    assert AVG.dM2.has(J_asin) and AVG.dM2.has(J_sqrt)
    assert sp.simplify(AVG.dM1 - r * (epsilon / (3 * sp.pi) + sp.Rational(7, 18) / sp.pi)) == 0
    assert sp.simplify(AVG.w2 - (1 + r**2 / 8)) == 0


@pytest.mark.parametrize("kind,a,b", [("asin", 2, 1), ("asin", 0, 1), ("sqrt", 1, 0)])
@pytest.mark.parametrize("R", ["0.3", "0.8", "0.999"])
def test_hypergeometric_J_against_direct_quadrature(kind, a, b, R):
    mp.mp.dps = 30
    Rm = mp.mpf(R)
    g = (lambda t: mp.asin(Rm * mp.sin(2 * t))) if kind == "asin" else (lambda t: mp.sqrt(1 - Rm**2 * mp.sin(2 * t) ** 2))
    direct = mp.quad(lambda t: mp.sin(t) ** a * mp.cos(t) ** b * g(t), [0, mp.pi / 4, mp.pi / 2, 3 * mp.pi / 4, mp.pi])
    F = J_asin if kind == "asin" else J_sqrt
    assert abs(special.evaluate(F(a, b, sp.Symbol("R")), Rm) - direct) < mp.mpf(10) ** -27


@pytest.mark.parametrize("eps,R", [(0.8, 0.4), (0.0, 0.8), (0.5, 0.99)])
def test_exact_averages_against_30_digit_quadrature_of_the_raw_collision_map(eps, R):
    mp.mp.dps = 30
    ref = reference.mp_averages(R, eps, dps=30)
    for name in NAMES:
        got = exact_average(name, R, eps)
        assert abs(got / ref[name] - 1) < 1e-13, (name, got, ref[name])  # measured 2e-31 (30-digit arithmetic)


def test_generated_exact_model_to_1e13_over_the_whole_domain():
    """The generated numpy code (Chebyshev block for dM2) against the derived
    relations evaluated at 30 digits, on a grid of epsilon including both ends."""
    exprs = precise.relations_mp(EXACT)
    grid = np.concatenate([np.linspace(0, 1, 41), [1e-9, 1 - 1e-9, 0.123456789]])
    res = evaluate(grid, 0.5, model="exact")
    mp.mp.dps = 30
    worst = 0.0
    for name, f in exprs.items():
        for i, eps in enumerate(grid):
            ref = f(mp.mpf(float(eps)), mp.mpf(0.5), mp.mpf(0.906))
            worst = max(worst, abs(float(getattr(res, name)[i] / ref - 1)))
    assert worst < 1e-13, worst  # measured 4.4e-16 on AMD EPYC


def _sample_collisions(n, rng, R):
    """Uniform (theta, alpha) over the collision domain by rejection, v' = D = 1."""
    theta = rng.uniform(0, np.pi, 3 * n)
    alpha = rng.uniform(-np.pi, np.pi, 3 * n)
    keep = np.abs(alpha) < np.arccos(R * np.sin(2 * theta))
    theta, alpha = theta[keep][:n], alpha[keep][:n]
    assert theta.size == n
    return theta, alpha


def _pre_collision(th, al, R):
    """A4a-b with v' = D = 1: (V_AN, V_AP, mean spin, zeros)."""
    u = 2 * math.sqrt(2) * R
    VAN = -u * np.sin(th) * np.cos(th) + math.sqrt(2) * np.cos(al)
    VAP = u * np.sin(th) ** 2 + math.sqrt(2) * np.sin(al)
    return VAN, VAP, -u / 2, np.zeros_like(VAN)


def _monte_carlo(R, eps, n, rng, w2=None):
    th, al = _sample_collisions(n, rng, R)
    VAN, VAP, Om, z = _pre_collision(th, al, R)
    vAN, vAP, vBN, vBP, _, _ = reference.collision_map(VAN, VAP, z, z, Om + z, Om + z, eps=eps)
    samples = reference.transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
    if w2 is not None:
        w = math.sqrt(w2)
        sA, sB = rng.choice([-1.0, 1.0], n), rng.choice([-1.0, 1.0], n)
        *_, wBs = reference.collision_map(VAN, VAP, z, z, Om + sA * w, Om + sB * w, eps=eps)
        samples["w2"] = (wBs - Om) ** 2
    return samples


@pytest.mark.parametrize("eps,R", [(0.8, 0.4), (0.2, 0.75)])
def test_monte_carlo_agrees_within_four_standard_errors(eps, R):
    rng = np.random.default_rng(20261214)
    w2 = float(exact_average("w2", R, eps))
    samples = _monte_carlo(R, eps, 400_000, rng, w2=w2)
    for name, s in samples.items():
        se = s.std(ddof=1) / math.sqrt(s.size)
        exact = float(exact_average(name, R, eps))
        assert abs(s.mean() - exact) < 4 * se, (name, s.mean(), exact, se)
        assert se < 5e-3 * abs(exact)  # the test has teeth: a 2 % error would fail


def test_appendix_B_iteration_converges_to_eq_9():
    """B4: start from w' = 0 and feed each generation's spin fluctuation back in;
    on fixed samples the iteration converges to the eq 9 fixed point."""
    rng = np.random.default_rng(7)
    R, eps, n = 0.4, 0.8, 200_000
    th, al = _sample_collisions(n, rng, R)
    VAN, VAP, Om, z = _pre_collision(th, al, R)
    sA, sB = rng.choice([-1.0, 1.0], n), rng.choice([-1.0, 1.0], n)
    w2 = 0.0
    history = []
    for _ in range(60):
        w = math.sqrt(w2)
        *_, wBs = reference.collision_map(VAN, VAP, z, z, Om + sA * w, Om + sB * w, eps=eps)
        w2 = float(((wBs - Om) ** 2).mean())
        history.append(w2)
    assert abs(history[-1] - history[-2]) < 1e-12 * history[-1]  # measured 3.8e-16 on AMD EPYC
    exact = float(exact_average("w2", R, eps))
    se = 3 * math.sqrt(2 / n) * exact  # generous bound on the sampling error of a mean of squares
    assert abs(history[-1] - exact) < 4 * se
    assert history[0] < 0.5 * exact  # it really started from w' = 0


def test_only_the_paper_rung_reproduces_the_printed_coefficients():
    from roughdisks.coefficients import load_printed
    from roughdisks.models import load_model

    printed = [row for row in load_printed() if row.reproduced]
    for name in (n for n, c in MODELS.items() if c.averages == "derived"):
        coeffs = load_model(name).COEFFICIENTS
        ok = all(abs(coeffs.get(row.key, 0.0) - row.value) <= row.half_unit + 1e-12 for row in printed)
        assert ok == (name == "paper"), name


def test_ladder_errors_are_committed_for_every_rung_and_output():
    from roughdisks.models import ladder_errors

    table = ladder_errors()["rungs"]
    assert set(table) == set(MODELS)
    for row in table.values():
        assert set(row) == {"v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt"}
    assert all(v["max"] < 1e-13 for v in table["exact"].values())


CLOSED = ("R", "v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt")


def _independent_outputs(eps, C=0.5):
    """The closed outputs from Gauss-Legendre averages of the raw collision map,
    the energy balance solved by its own secant iteration (no derivation code)."""
    return reference.outputs(lambda R, e: reference.averages(R, e, n=64), eps, C=C)


@pytest.mark.parametrize("eps", [0.0, 0.3, 0.6, 0.8, 0.95, 1.0])
@pytest.mark.parametrize("C", [0.1, 0.85])
def test_closed_outputs_of_exact_against_an_independent_closure(eps, C):
    """v', R, w', T21*, T22*, Tr/Tt of the generated exact model against a closure
    of independently computed averages, to 1e-12 relative."""
    ref = _independent_outputs(eps, C)
    got = evaluate(eps, C, model="exact")
    for key in CLOSED:
        assert abs(float(getattr(got, key)) / ref[key] - 1) < 1e-12, key  # measured 8.9e-15 on AMD EPYC


@pytest.mark.parametrize("rung", ["paper", "maclaurin6", "series_r4", "series_r8"])
def test_committed_ladder_errors_recomputed_independently(rung):
    """Each committed maximum error, at the epsilon where it was found, recomputed
    against the independent closure: the committed JSON must be right, not only present."""
    from roughdisks.models import ladder_errors, load_model

    row = ladder_errors()["rungs"][rung]
    module = load_model(rung)
    for key in ("v_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        eps = row[key]["eps_at_max"]
        ref = _independent_outputs(eps)
        value = module.evaluate(eps, 0.5, 0.906)[key]
        err = abs(float(value) / ref[key] - 1)
        # committed to 3 significant digits (half a unit of the third); a committed 0 means "equal to exact"
        committed = row[key]["max"]
        half_unit = 0.5 * 10 ** (math.floor(math.log10(committed)) - 2) if committed else 0.0
        assert abs(err - committed) <= half_unit + 1e-12, (key, eps, err, committed)


def test_series_rungs_converge_towards_exact_for_T22():
    from roughdisks.models import load_model

    ref = _independent_outputs(0.0)["T22_star"]  # R is largest at eps = 0
    errs = [abs(float(load_model(n).evaluate(0.0, 0.5, 0.906)["T22_star"]) / ref - 1)
            for n in ("series_r2", "series_r4", "series_r6", "series_r8")]
    assert errs == sorted(errs, reverse=True) and errs[-1] < errs[0] / 10


def test_clenshaw_matches_numpy_chebval():
    from roughdisks.derivation.chebyshev import clenshaw

    c = np.random.default_rng(2).normal(size=24)
    eps = np.linspace(0, 1, 101)
    # measured 1.4e-14 on AMD EPYC
    np.testing.assert_allclose(clenshaw(tuple(c), eps), np.polynomial.chebyshev.chebval(2 * eps - 1, c),
                               rtol=0, atol=1e-13)


def test_chebyshev_sums_match_mpmath_for_every_shape():
    """Several series at once (the generated evaluate's path) against mpmath's T_k, across
    a chunk boundary (16384 points), for a 2-D array, a scalar and an empty array."""
    import mpmath

    from roughdisks.derivation.chebyshev import chebyshev_sums

    rng = np.random.default_rng(3)
    tables = (tuple(rng.normal(size=51) * 0.7 ** np.arange(51)), (0.3,), tuple(rng.normal(size=7)))
    eps = np.concatenate([rng.uniform(0, 1, 16384 + 37), [0.0, 1.0]])
    got = chebyshev_sums(tables, eps)
    pick = np.r_[0:5, 16380:16390, -2, -1]
    for c, g in zip(tables, got):
        ref = [float(mpmath.fsum(ck * mpmath.chebyt(k, 2 * mpmath.mpf(float(e)) - 1) for k, ck in enumerate(c)))
               for e in eps[pick]]
        np.testing.assert_allclose(g[pick], ref, rtol=1e-13, atol=1e-15)  # measured 1.9e-15 on AMD EPYC
    square = chebyshev_sums(tables, eps[:6].reshape(2, 3))
    assert all(s.shape == (2, 3) for s in square)
    np.testing.assert_allclose(square[0].ravel(), got[0][:6], rtol=1e-14)  # measured 0
    assert [float(s) for s in chebyshev_sums(tables, 0.25)] == pytest.approx(  # measured 2.3e-16 on AMD EPYC
        [float(np.polynomial.chebyshev.chebval(-0.5, c)) for c in tables], rel=1e-14)
    assert all(s.shape == (0,) for s in chebyshev_sums(tables, np.zeros(0)))
