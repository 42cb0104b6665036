"""Walton's contact law at run time (roughdisks.friction, evaluate(mu=, B=, K=)).

References, each its own code path: the generated exact model (mu = inf, B = 0,
K = 1/2); references.averages, the A1a-f matrix at every quadrature node (mu = inf,
any B, K); a Monte Carlo of raw Walton collisions (references.walton_map); and an
mpmath quadrature with its own alpha breakpoints (references.mp_walton_averages).
"""

import importlib
import logging
import math

import numpy as np
import pytest

import roughdisks
from roughdisks import friction
from roughdisks.references import averages, mp_walton_averages, outputs, transfers, walton_map

OUTPUTS = ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt", "delta_M1", "delta_M2", "delta_E", "R")
GEN = importlib.import_module("roughdisks.generated.walton")
EPS = np.array([0.0, 0.3, 0.6, 0.8, 0.95, 1.0])


def _one(*values):
    return [np.array([float(v)]) for v in values]


def spin_pair(R, w, eps, mu, K, B, signs, kind="spin", gen=GEN):
    """The eq 9 average (or, kind "fluct", the averages with the spins) of one sign pair,
    by the module's own quadrature."""
    out = friction.pair_sums(gen, kind, *_one(R, w, eps, mu, K, B), *signs)
    return float(out["spin"][0]) if kind == "spin" else {k: float(v[0]) for k, v in out.items()}


@pytest.mark.parametrize("mu", [1e300, math.inf])
def test_infinite_friction_reproduces_the_exact_model(mu):
    ref = roughdisks.evaluate(EPS, 0.5, model="exact")
    got = roughdisks.evaluate(EPS, 0.5, model="exact", mu=mu, B=1e-300)  # B != 0: the run-time path
    for k in OUTPUTS:
        # measured 2.7e-15 on AMD EPYC
        np.testing.assert_allclose(getattr(got, k), getattr(ref, k), rtol=1e-12, err_msg=k)


@pytest.mark.parametrize("B,K", [(-1.0, 0.5), (0.6, 0.5), (0.0, 0.2), (-0.4, 1.0)])
def test_infinite_friction_with_B_and_K_is_the_constant_roughness_law(B, K):
    """mu = inf, any B, K: references.outputs over the A1a-f quadrature (Lun & Savage's law)."""
    eps = 0.7
    ref = outputs(lambda R, e: averages(R, e, n=80, K=K, B=B), eps, C=0.5, K=K)
    got = roughdisks.evaluate(eps, 0.5, model="exact", B=B, K=K)
    for k in ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        assert getattr(got, k) == pytest.approx(ref[k], rel=1e-11), k  # measured 3.4e-15 on AMD EPYC


def _draw_arc(R, n, rng):
    """theta uniform, alpha uniform over the collision arc (weight alpha2, normalised):
    theta, weight, V_AN, V_AP; units sqrt(2) v' = D = 1."""
    th = rng.uniform(0, np.pi, n)
    a2 = np.arccos(R * np.sin(2 * th))
    al = a2 * rng.uniform(-1, 1, n)
    return th, a2 / a2.mean(), np.cos(al) - R * np.sin(2 * th), 2 * R * np.sin(th) ** 2 + np.sin(al)


def monte_carlo(R, eps, mu, B, K, w, n, seed):
    """Raw Walton collisions: theta uniform, alpha uniform over the collision domain,
    spin signs drawn; units sqrt(2) v' = D = 1 (D gamma = 2R, Omega = -R)."""
    rng = np.random.default_rng(seed)
    th, wt, VAN, VAP = _draw_arc(R, n, rng)
    Om = -R + 0 * VAN
    vAN, vAP, vBN, vBP, _, _, _ = walton_map(VAN, VAP, Om, Om, K, eps, B, mu)
    sA, sB = rng.choice([-1.0, 1.0], n), rng.choice([-1.0, 1.0], n)
    *_, wBs, _ = walton_map(VAN, VAP, Om + sA * w, Om + sB * w, K, eps, B, mu)
    samples = {**transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th)), "spin": (wBs - Om) ** 2}
    return {k: ((v * wt).mean(), (v * wt).std() / np.sqrt(n)) for k, v in samples.items()}


# (R, eps, mu, B, K, w): sliding and sticking mixed; thin cone (small mu); apex of the
# same-sign pairs outside the circle (large w); reversal B = -1; light and heavy K
CASES = [(0.6, 0.8, 0.3, 0.0, 0.5, 0.9), (0.7, 0.4, 0.05, -0.5, 0.3, 1.5), (0.3, 0.9, 2.0, 0.5, 1.0, 2.5),
         (0.8, 0.2, 0.01, -1.0, 0.1, 0.3), (0.5, 1.0, 0.5, 0.9, 0.7, 1.1)]


@pytest.mark.parametrize("case", CASES)
def test_averages_agree_with_a_monte_carlo_of_raw_collisions(case):
    R, eps, mu, B, K, w = case
    ref = monte_carlo(R, eps, mu, B, K, w, 400_000, seed=hash(case) % 2**32)
    got = friction.mean_averages(GEN, *_one(R, eps, mu, K, B))
    got["spin"] = friction.spin_average(GEN, *_one(R, w, eps, mu, K, B))
    for k, (mean, se) in ref.items():
        assert abs(float(np.ravel(got[k])[0]) - mean) < 4 * se, (k, got[k], mean, se)


@pytest.mark.parametrize("case,signs,weighting", [((0.6, 0.8, 0.3, 0.0, 0.5, 0.9), (1, 1), "uniform"),
                                                  ((0.7, 0.4, 0.05, -0.5, 0.3, 1.5), (1, -1), "uniform"),
                                                  # R > 1 (Enskog's rate at small eps): the arc
                                                  # vanishes near theta = pi/4, fills the circle near 3 pi/4
                                                  ((1.15, 0.2, 0.4, -0.2, 0.4, 0.3), (1, 1), "flux"),
                                                  # the apex nearly touches the circle (R + w = 0.984), small
                                                  # mu: the worst of 2000 random cases, 2.2e-10 with 32 panel nodes
                                                  ((0.8884846204658681, 0.7387970571800582, 0.002797588948119514,
                                                    -0.013849961631904217, 0.46355998984302305,
                                                    0.09581380440193998), (1, 1), "uniform")])
def test_averages_agree_with_high_precision_quadrature(case, signs, weighting):
    R, eps, mu, B, K, w = case
    gen = importlib.import_module(f"roughdisks.generated.walton{'_flux' if weighting == 'flux' else ''}")
    ref = mp_walton_averages(R, eps, mu, B, K, w, signs, dps=15, weighting=weighting)
    got = friction.mean_averages(gen, *_one(R, eps, mu, K, B))
    for k in ("dM1", "dM2", "dE", "dM1_sin", "dM2_sin"):
        assert float(got[k][0]) == pytest.approx(ref[k], rel=1e-10), k  # measured 2.8e-15 on AMD EPYC
    # measured 3.9e-16 on AMD EPYC
    assert spin_pair(R, w, eps, mu, K, B, signs, gen=gen) == pytest.approx(ref["spin"], rel=1e-10)
    fluct = spin_pair(R, w, eps, mu, K, B, signs, kind="fluct", gen=gen)
    for k in ("dM1", "dM2", "dE"):
        # measured 4.4e-12 on AMD EPYC (the panels' rule)
        assert fluct[k] == pytest.approx(ref[f"fluct_{k}"], rel=1e-10), k


def test_the_mirrored_sign_pairs_average_alike():
    """spin_average uses (-1, -1) = (1, 1) and (-1, 1) = (1, -1) (alpha -> -alpha,
    theta -> pi/2 - theta); check it on the quadrature of each pair."""
    R, eps, mu, B, K, w = CASES[1]
    for a, b in (((1, 1), (-1, -1)), ((1, -1), (-1, 1))):
        # measured 5.8e-16 on AMD EPYC
        assert spin_pair(R, w, eps, mu, K, B, a) == pytest.approx(spin_pair(R, w, eps, mu, K, B, b), rel=1e-12)


def test_pieces_cover_the_arc_and_classify_like_the_law():
    """Five pieces per theta: their widths sum to the arc; a dense sampling of the
    sticking condition gives the same sticking measure (apex inside and outside)."""
    rng = np.random.default_rng(5)
    x0, y0 = rng.uniform(-1.5, 1.5, 300), rng.uniform(-2.5, 2.5, 300)  # |x0| > 1: no arc, or all the circle
    phi = rng.uniform(0, np.pi / 2, 300)
    mid, half, sticks, sign = friction.pieces(x0, y0, np.cos(phi), np.sin(phi))
    a2 = np.arccos(np.clip(x0, -1, 1))
    np.testing.assert_allclose((2 * half).sum(-1), 2 * a2, rtol=1e-12)  # measured 1.3e-14 on AMD EPYC
    al = np.linspace(-1, 1, 20001)[None, :] * a2[:, None]
    stick = np.abs(np.sin(al) - y0[:, None]) * np.cos(phi)[:, None] <= np.sin(phi)[:, None] * (np.cos(al) - x0[:, None])
    # measured 3.7e-4: the 20001-point sampling (< 4 spacings, 1.3e-3), not rounding
    np.testing.assert_allclose((2 * half * sticks).sum(-1), stick.mean(-1) * 2 * a2, atol=2e-3)


def test_thin_sliding_pieces_keep_their_digits():
    """Large mu: the sliding pieces next to the collision edges are O(1/mu) thin and
    contribute O(1/mu); the outputs approach the exact model's like 1/mu."""
    ref = roughdisks.evaluate(0.8, 0.5, model="exact")
    gaps = [abs(roughdisks.evaluate(0.8, 0.5, model="exact", mu=mu).T22_star / ref.T22_star - 1)
            for mu in (1e4, 1e6, 1e8)]
    assert gaps[0] / gaps[1] == pytest.approx(100, rel=0.05)  # measured 6.5e-6
    assert gaps[1] / gaps[2] == pytest.approx(100, rel=0.05)  # measured 3.2e-6


@pytest.mark.parametrize("kw", [{"mu": 0.0}, {"B": 1.0}, {"B": 1.0, "mu": 0.0}, {"mu": 0.0, "distribution": "maxwellian"},
                                {"B": 1.0, "mu": 0.5, "distribution": "maxwellian", "spins": "fluctuating"}])
def test_no_torque_leaves_w_prime_free(kw):
    res = roughdisks.evaluate([0.5, 0.8], 0.5, model="exact", **kw)
    assert np.isnan(res.w_prime).all() and np.isnan(res.Tr_over_Tt).all()
    for k in ("v_prime", "T21_star", "T22_star", "delta_M1", "delta_M2", "delta_E", "R"):
        assert np.isfinite(getattr(res, k)).all(), k


def test_smooth_disks_match_the_smooth_closure():
    """mu = 0: no tangential impulse, so dM1 and dE follow from the normal impulse
    alone; check against the A1a-f quadrature with B = 1 (also torque-free)."""
    got = roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.0)
    with np.errstate(divide="ignore", invalid="ignore"):  # the reference's w'^2 is 0/0 there
        ref = outputs(lambda R, e: averages(R, e, n=80, B=1.0), 0.8, C=0.5)
    for k in ("v_prime", "T21_star", "T22_star"):
        assert getattr(got, k) == pytest.approx(ref[k], rel=1e-11), k  # measured 3.1e-15 on AMD EPYC


def test_broadcasting_and_distinct_combinations():
    eps = np.array([0.6, 0.8, 1.0])
    mu = np.array([[0.1], [0.5]])
    res = roughdisks.evaluate(eps, 0.5, model="exact", mu=mu, B=-0.2, K=0.4)
    assert res.T21_star.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            one = roughdisks.evaluate(float(eps[j]), 0.5, model="exact", mu=float(mu[i, 0]), B=-0.2, K=0.4)
            # measured 0 (the same per-law values)
            assert res.T21_star[i, j] == pytest.approx(float(one.T21_star), rel=1e-13)
    conc = roughdisks.evaluate(0.8, np.array([0.3, 0.6]), model="exact", mu=0.3)
    gap = np.sqrt(0.906 / np.array([0.3, 0.6])) - 1
    # measured 2.8e-16 on AMD EPYC
    np.testing.assert_allclose(conc.T21_star * gap, conc.T21_star[0] * gap[0], rtol=1e-13)


@pytest.mark.parametrize("kw,message", [
    ({"mu": -0.1}, "mu must be in [0, inf]"), ({"B": 1.5}, "B must be in [-1, 1]"),
    ({"K": 0.0}, "K must be in [1e-100, 1]"), ({"K": 1.2}, "K must be in [1e-100, 1]"),
    ({"mu": "x"}, "mu must be a real number"), ({"mu": 0.3, "model": "paper"}, "need model 'exact'"),
    ({"mu": 0.3, "backend": "numba"}, "backend must be 'numpy'"),
])
def test_bad_contact_input_names_the_parameter(kw, message):
    with pytest.raises(ValueError, match=None) as err:
        roughdisks.evaluate(0.8, 0.5, **{"model": "exact", **kw})
    assert message in str(err.value)


def test_cli_evaluate_takes_the_contact_law(capsys):
    from roughdisks.cli import main

    assert main(["evaluate", "--model", "exact", "--mu", "0.3", "--B", "-0.2", "--K", "0.4", "--json"]) == 0
    import json

    got = json.loads(capsys.readouterr().out)
    ref = roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.3, B=-0.2, K=0.4)
    # measured 0: the same call
    assert got["mu"] == 0.3 and got["T21_star"] == pytest.approx(float(ref.T21_star), rel=1e-15)
    assert main(["evaluate", "--model", "exact", "--mu", "0", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["w_prime"] is None  # NaN: no torque


@pytest.mark.parametrize("argv,message", [
    (["--mu", "0.3"], "need model 'exact'"), (["--model", "exact", "--mu", "-1"], "mu must be in [0, inf]"),
    (["--model", "exact", "--mu", "abc"], "--mu: must be a number or inf"),
    (["--model", "exact", "--K", "2"], "K must be in [1e-100, 1]"),
])
def test_cli_contact_errors_are_one_line(argv, message, capsys):
    from roughdisks.cli import main

    with pytest.raises(SystemExit) as done:
        main(["evaluate", *argv])
    assert done.value.code == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def _scene(material, **scene):
    return {"scene": {"name": "friction", "outputs": ["T21_star", "Tr_over_Tt"], **({"model": "exact"} | scene)},
            "material": {"epsilon": [0.6, 0.8], **material}, "flow": {"concentration": [0.3, 0.5]},
            "output": {"formats": ["csv", "json"]}}


def test_a_scene_runs_every_contact_combination(tmp_path):
    import csv

    from roughdisks.scene import parse_scene, run

    sc = parse_scene(_scene({"mu": [0.1, math.inf], "B": {"start": -0.5, "stop": 0.0, "count": 2}}), base=tmp_path)
    assert sc.contact == ((0.1, -0.5, 0.5), (0.1, 0.0, 0.5), (math.inf, -0.5, 0.5), (math.inf, 0.0, 0.5))
    run(sc, progress_bar=False, echo=lambda *a: None)
    with open(sc.out_dir / "results.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4 * 2 * 2
    for r in rows[::3]:
        assert r["model"] == "exact"
        mu, B = float(r["mu"]), float(r["B"])
        ref = roughdisks.evaluate(float(r["epsilon"]), float(r["concentration"]), model="exact", mu=mu, B=B)
        # measured 0 (root iterations may differ)
        assert float(r["T21_star"]) == pytest.approx(float(ref.T21_star), rel=1e-12)


@pytest.mark.parametrize("material,scene,message", [
    ({"mu": 0.3}, {"model": "paper"}, 'scene.model: expected model = "exact"'),
    ({"mu": -0.3}, {}, "material.mu: expected a number in [0, inf]"),
    ({"K": [0.5, 1.5]}, {}, "material.K[1]: expected a number in [1e-100, 1]"),
    ({"B": "rough"}, {}, "material.B: expected a number, a list"),
    # issue 28: refused before computing, as evaluate() refuses them
    ({"mu": [0.3, 1e-7]}, {}, "material.mu: expected 0 or a number in [1e-06, inf]; got 1e-07"),
    ({"B": [1.0, 0.9995]}, {}, "material.B: expected a number in [-1, 0.999] or 1; got 0.9995"),
    # 10^10 combinations were built before any check; a grid too large for memory was told to add
    # output.chunks, which contact scenes refuse
    ({"mu": {"start": 0, "stop": 1, "count": 100000}, "B": {"start": -1, "stop": 0.999, "count": 100000}}, {},
     "material.mu, B, K: expected at most 1 GiB in memory (contact scenes are evaluated unchunked): 10000000000 "
     "(mu, B, K) x 4 (epsilon, C) points need about 2.68e+04 GiB; got 'too many'"),
])
def test_scene_contact_errors_name_the_key(material, scene, message):
    from roughdisks.scene import SceneError, parse_scene

    with pytest.raises(SceneError) as err:
        parse_scene(_scene(material, **scene))
    assert message in str(err.value)


def test_a_contact_scene_too_large_for_memory_is_not_told_to_add_chunks():
    """2000 x 2000 points at one mu: 2.7 GiB with results.json; a contact scene cannot be chunked, so the
    error names the grid and the limit, not output.chunks."""
    from roughdisks.scene import SceneError, parse_scene

    data = _scene({"mu": 0.3, "epsilon": {"start": 0, "stop": 1, "count": 2000}})
    data["flow"]["concentration"] = {"start": 0.1, "stop": 0.8, "count": 2000}
    with pytest.raises(SceneError, match=r"1 \(mu, B, K\) x 4000000 \(epsilon, C\) points need about 2.68 GiB") as err:
        parse_scene(data)
    assert "chunks" not in str(err.value)


def test_a_scene_with_the_report_law_spelled_out_runs_the_generated_model():
    from roughdisks.scene import parse_scene

    assert parse_scene(_scene({"mu": math.inf, "B": 0, "K": 0.5}, model="paper")).contact == ()


@pytest.mark.parametrize("kw", [{"mu": 0.0}, {"B": 1.0}])
def test_elastic_torque_free_collisions_have_no_steady_state(kw):
    """eps = 1 and no tangential impulse: nothing dissipates, eq 14 has no root (v' -> inf)."""
    res = roughdisks.evaluate([1.0, 0.999], 0.5, model="exact", **kw)
    assert all(np.isnan(v[0]) for v in res.as_dict().values())
    assert res.v_prime[1] > 10  # just below: finite, and large


# --------------------------------------------------------------------------- spins="fluctuating" (issue 13)

@pytest.mark.parametrize("eps,K,B", [(0.8, 0.5, 0.0), (0.3, 0.3, -0.5)])
def test_fluctuating_spins_match_the_A1_matrix_closure(eps, K, B):
    """mu = inf: references.fluctuating_outputs (A1a-f at every node, spins Omega +- w',
    eq 14 and eq 9 alternated) against the coupled closure of roughdisks.friction."""
    from roughdisks.references import fluctuating_outputs

    ref = fluctuating_outputs(eps, C=0.5, K=K, B=B)
    got = roughdisks.evaluate(eps, 0.5, model="exact", K=K, B=B, spins="fluctuating")
    for k in ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        assert getattr(got, k) == pytest.approx(ref[k], rel=1e-11), k  # measured 3.4e-15 on AMD EPYC


@pytest.mark.parametrize("case", CASES[:3])
def test_fluctuating_averages_agree_with_a_monte_carlo(case):
    R, eps, mu, B, K, w = case
    rng = np.random.default_rng(17)
    n = 400_000
    th, wt, VAN, VAP = _draw_arc(R, n, rng)
    sA, sB = rng.choice([-1.0, 1.0], n), rng.choice([-1.0, 1.0], n)
    vAN, vAP, vBN, vBP, *_ = walton_map(VAN, VAP, -R + sA * w, -R + sB * w, K, eps, B, mu)
    samples = transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
    got = friction.fluct_averages(GEN, *_one(R, w, eps, mu, K, B))
    for k, v in samples.items():
        mean, se = (v * wt).mean(), (v * wt).std() / np.sqrt(n)
        assert abs(float(got[k][0]) - mean) < 4 * se, (k, got[k], mean, se)


def test_without_torque_the_spins_do_not_matter():
    mean = roughdisks.evaluate([0.5, 0.9], 0.5, model="exact", mu=0.0)
    fluct = roughdisks.evaluate([0.5, 0.9], 0.5, model="exact", mu=0.0, spins="fluctuating")
    np.testing.assert_allclose(fluct.T21_star, mean.T21_star, rtol=1e-13)  # measured 0
    assert np.isnan(fluct.w_prime).all()


@pytest.mark.parametrize("kw,message", [({"spins": "gaussian"}, "spins must be 'mean' or 'fluctuating'"),
                                        ({"spins": "fluctuating", "model": "paper"}, "needs model 'exact'")])
def test_bad_spins_name_the_choice(kw, message):
    with pytest.raises(ValueError) as err:
        roughdisks.evaluate(0.8, 0.5, **{"model": "exact", **kw})
    assert message in str(err.value)


# --------------------------------------------------------------------------- distribution="maxwellian" (issue 13)

@pytest.mark.parametrize("module", ["maxwell", "maxwell_flux"])
@pytest.mark.parametrize("R,eps,K,B,w", [(0.5, 0.8, 0.5, 0.0, 0.9), (0.3, 0.4, 0.3, -0.5, 1.4)])
def test_maxwellian_averages_agree_with_a_monte_carlo(module, R, eps, K, B, w):
    """Raw collisions (the A1a-f matrix) with Gaussian relative velocities and Gaussian
    spins, kept when approaching, counted alike or by V_AN; units v' = D = 1."""
    from roughdisks.references import collision_map

    gen = importlib.import_module(f"roughdisks.generated.{module}")
    rng = np.random.default_rng(23)
    n = 600_000
    th, uN, uP = rng.uniform(0, np.pi, n), rng.normal(size=n), rng.normal(size=n)
    dg = 2 * np.sqrt(2) * R
    Om = -dg / 2
    VAN, VAP = uN - dg * np.sin(th) * np.cos(th), uP + dg * np.sin(th) ** 2
    keep = VAN > 0
    th, VAN, VAP = th[keep], VAN[keep], VAP[keep]
    wt = VAN if module.endswith("flux") else np.ones_like(VAN)
    wt = wt / wt.mean()
    z = 0 * VAN
    fa, fb = w * rng.normal(size=VAN.size), w * rng.normal(size=VAN.size)
    at = friction.MaxwellAverages(gen, *_one(eps, math.inf, K, B))
    one, Rr, ww = np.array([0]), np.array([R]), np.array([w / np.sqrt(2)])
    for kind, (a, b) in (("mean", (z, z)), ("fluct", (fa, fb))):
        vAN, vAP, vBN, vBP, _, wB = collision_map(VAN, VAP, z, z, Om + a, Om + b, K, eps, B)
        samples = transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
        got = at._theta(kind, Rr, one, None if kind == "mean" else ww)
        if kind == "fluct":
            samples["spin"] = (wB - Om) ** 2
            got["spin"] = at._theta("spin", Rr, one, ww)["spin"]
        for k, v in samples.items():
            mean, se = (v * wt).mean(), (v * wt).std() / np.sqrt(VAN.size)
            assert abs(float(got[k][0]) - mean) < 4 * se, (kind, k, got[k], mean, se)


@pytest.mark.parametrize("module,weighting", [("maxwell", "uniform"), ("maxwell_flux", "flux")])
@pytest.mark.parametrize("R,eps,K,B,w", [(0.5, 0.8, 0.4, -0.3, 0.9), (0.8, 0.2, 1.0, 0.5, 1.7)])
def test_maxwellian_averages_agree_with_quadrature_of_the_raw_map(module, weighting, R, eps, K, B, w):
    from roughdisks.references import maxwell_averages

    ref = maxwell_averages(R, eps, K, B, w, weighting)
    at = _at(module, eps, K, B)
    one, Rr, ww = np.array([0]), np.array([R]), np.array([w / np.sqrt(2)])
    got = {**at._theta("fluct", Rr, one, ww), **at._theta("spin", Rr, one, ww)}
    for k in ("dM1", "dM2", "dE", "spin"):
        assert float(got[k][0]) == pytest.approx(ref[k], rel=1e-12), k  # measured 3.6e-15 on AMD EPYC


# Maxwellian fluctuations with Walton's law (generated/maxwell_walton*.py)

def _maxwell_walton(weighting, eps, mu, K, B):
    gen = importlib.import_module(f"roughdisks.generated.maxwell_walton{'_flux' if weighting == 'flux' else ''}")
    return friction.MaxwellWaltonAverages(gen, *_one(eps, mu, K, B))


def _all_averages(at, R, w):
    """The mean-spin averages, those with the spins (fluct_) and eq 9's, at one point."""
    i, Rr, ww = np.array([0]), np.array([R]), np.array([w])
    mean, fluct = at.mean(Rr, i), at.fluct(Rr, ww, i)
    keys = ("dM1", "dM2", "dE", "dM1_sin", "dM2_sin")
    return {**{k: float(mean[k][0]) for k in keys}, **{f"fluct_{k}": float(fluct[k][0]) for k in keys},
            "spin": float(at.spin(Rr, ww, i)[0])}


@pytest.mark.parametrize("weighting", ["uniform", "flux"])
@pytest.mark.parametrize("R,eps,mu,K,B,w", [(0.5, 0.6, 0.3, 0.5, 0.0, 0.4), (0.9, 0.2, 0.05, 0.3, -0.5, 0.8),
                                            (1.3, 0.9, 2.0, 0.8, 0.5, 0.2)])
def test_maxwellian_with_walton_agrees_with_quadrature_of_raw_impulses(weighting, R, eps, mu, K, B, w):
    """The wedge moments (closed-form radial integrals, spins averaged in the derivation)
    against tensor quadrature of walton_map itself (references.maxwell_walton_averages)."""
    from roughdisks.references import maxwell_walton_averages

    ref = maxwell_walton_averages(R, eps, mu, K, B, w, weighting)
    got = _all_averages(_maxwell_walton(weighting, eps, mu, K, B), R, w)
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-12), k  # measured 2.5e-15 on AMD EPYC


@pytest.mark.parametrize("weighting", ["uniform", "flux"])
def test_maxwellian_with_walton_at_infinite_mu_is_the_closed_form_half_plane(weighting):
    """mu = inf and 1e300 through the wedges equal generated/maxwell*.py, where the
    approaching half-plane is integrated in closed form (units v' = 1 there)."""
    gen = importlib.import_module(f"roughdisks.generated.maxwell{'_flux' if weighting == 'flux' else ''}")
    half_plane = friction.MaxwellAverages(gen, *_one(0.4, math.inf, 0.3, -0.4))
    for mu in (math.inf, 1e300):
        got = _all_averages(_maxwell_walton(weighting, 0.4, mu, 0.3, -0.4), 1.1, 0.6)
        ref = _all_averages(half_plane, 1.1, 0.6)
        for k, v in ref.items():
            assert got[k] == pytest.approx(v, rel=1e-13), (mu, k)  # measured 1.1e-15 on AMD EPYC


@pytest.mark.parametrize("weighting", ["uniform", "flux"])
def test_maxwellian_with_walton_agrees_with_a_monte_carlo(weighting):
    """Gaussian relative velocities (components N(0, 1/2)) and Gaussian spins N(0, w^2),
    kept when approaching, through walton_map; units sqrt(2) v' = D = 1."""
    R, eps, mu, K, B, w = 0.6, 0.5, 0.2, 0.4, -0.2, 0.7
    rng = np.random.default_rng(41)
    n = 800_000
    th, c, s = rng.uniform(0, np.pi, n), rng.normal(scale=np.sqrt(0.5), size=n), rng.normal(scale=np.sqrt(0.5), size=n)
    VAN, VAP = c - R * np.sin(2 * th), s + 2 * R * np.sin(th) ** 2
    keep = VAN > 0
    th, VAN, VAP = th[keep], VAN[keep], VAP[keep]
    wt = VAN if weighting == "flux" else np.ones_like(VAN)
    wt = wt / wt.mean()
    z = 0 * VAN
    samples = {}
    for tag, (a, b) in (("", (z, z)), ("fluct_", (w * rng.normal(size=VAN.size), w * rng.normal(size=VAN.size)))):
        vAN, vAP, vBN, vBP, _, wB, _ = walton_map(VAN, VAP, -R + a, -R + b, K, eps, B, mu)
        samples.update({tag + k: v for k, v in transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th)).items()})
    samples["spin"] = (wB + R) ** 2
    got = _all_averages(_maxwell_walton(weighting, eps, mu, K, B), R, w)
    for k, v in samples.items():
        mean, se = (v * wt).mean(), (v * wt).std() / np.sqrt(VAN.size)
        assert abs(got[k] - mean) < 4 * se, (k, got[k], mean, se)


def test_maxwellian_takes_any_mu_through_the_api():
    """evaluate(distribution="maxwellian", mu=...): mu = 1e300 is mu = inf (the closed-form
    module) to 1e-12; they move like 1/mu^2 towards it (the sliding wedges are O(1/mu)
    wide where V_AN = O(1/mu), and the flux weight is V_AN); mu = 0 leaves w' free."""
    kw = {"model": "exact", "distribution": "maxwellian", "weighting": "flux"}
    inf = roughdisks.evaluate(EPS, 0.5, **kw)
    big = roughdisks.evaluate(EPS, 0.5, mu=1e300, **kw)
    for k in ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        # measured 1.1e-15 on AMD EPYC
        np.testing.assert_allclose(getattr(big, k), getattr(inf, k), rtol=1e-12, err_msg=k)
    d100, d1000 = (roughdisks.evaluate(0.8, 0.5, mu=mu, **kw).Tr_over_Tt - inf.Tr_over_Tt[3] for mu in (100, 1000))
    assert 90 < d100 / d1000 < 110
    none = roughdisks.evaluate(0.8, 0.5, mu=0.0, **kw)
    assert np.isnan(none.w_prime) and np.isfinite(none.v_prime)


def test_under_uniform_weighting_only_dM2_sees_the_distribution():
    """theta -> pi - theta pairs each approach threshold c with -c, and H_k(c) + H_k(-c) is
    a full moment: the averages whose integrands pair (dM1, dE, eq 9) depend on the
    fluctuations' second moments only, the same for both distributions; dM2 does not."""
    gm, gw = (importlib.import_module(f"roughdisks.generated.{m}") for m in ("maxwell", "walton"))
    a = friction.MaxwellAverages(gm, *_one(0.7, math.inf, 0.4, -0.3))
    b = friction.Averages(gw, *_one(0.7, math.inf, 0.4, -0.3))
    i, R, w = np.array([0]), np.array([0.5]), np.array([0.7])
    ma, wa = a.mean(R, i), b.mean(R, i)
    for k in ("dM1", "dE"):
        assert float(ma[k][0]) == pytest.approx(float(wa[k][0]), rel=1e-13)  # measured 2.8e-16 on AMD EPYC
    # measured 2.8e-16 on AMD EPYC
    assert float(a.spin(R, w, i)[0]) == pytest.approx(float(b.spin(R, w, i)[0]), rel=1e-13)
    assert abs(float(ma["dM2"][0]) / float(wa["dM2"][0]) - 1) > 0.01


def test_flux_weighting_through_the_run_time_path_is_exact_flux():
    got = roughdisks.evaluate(EPS, 0.5, model="exact", weighting="flux", B=1e-300)
    ref = roughdisks.evaluate(EPS, 0.5, model="exact", weighting="flux")
    for k in ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        # measured 2.7e-15 on AMD EPYC
        np.testing.assert_allclose(getattr(got, k), getattr(ref, k), rtol=1e-12, err_msg=k)


@pytest.mark.parametrize("kw,message", [({"distribution": "gauss"}, "distribution must be 'constant' or 'maxwellian'"),
                                        ({"distribution": "maxwellian", "model": "paper"}, "needs model 'exact'")])
def test_bad_distribution_names_the_choice(kw, message):
    with pytest.raises(ValueError) as err:
        roughdisks.evaluate(0.8, 0.5, **{"model": "exact", **kw})
    assert message in str(err.value)


def test_exact_flux_maxwellian_is_the_named_closest_combination():
    named = roughdisks.evaluate(EPS, 0.5, model="exact_flux_maxwellian")
    spelled = roughdisks.evaluate(EPS, 0.5, model="exact", weighting="flux", distribution="maxwellian",
                                  spins="fluctuating")
    for k in OUTPUTS:
        np.testing.assert_array_equal(getattr(named, k), getattr(spelled, k))
    # the report's value is the default, so it cannot contradict; any other value does
    with pytest.raises(ValueError, match="model 'exact_flux_maxwellian' fixes distribution='maxwellian'; got distribution='x'"):
        roughdisks.evaluate(0.8, 0.5, model="exact_flux_maxwellian", distribution="x")


def test_scene_closure_choices(tmp_path):
    import csv

    from roughdisks.scene import SceneError, parse_scene, run

    sc = parse_scene(_scene({}, weighting="flux", distribution="maxwellian"), base=tmp_path)
    assert sc.choices == {"weighting": "flux", "distribution": "maxwellian"} and sc.contact == ((math.inf, 0.0, 0.5),)
    run(sc, progress_bar=False, echo=lambda *a: None)
    with open(sc.out_dir / "results.csv", encoding="utf-8") as fh:
        row = next(csv.DictReader(fh))
    ref = roughdisks.evaluate(float(row["epsilon"]), float(row["concentration"]), model="exact", weighting="flux",
                              distribution="maxwellian")
    assert float(row["T21_star"]) == pytest.approx(float(ref.T21_star), rel=1e-12)  # measured 0
    assert parse_scene(_scene({}, model="exact_flux_maxwellian")).contact == ((math.inf, 0.0, 0.5),)
    kinetic = parse_scene(_scene({"mu": [0.1]}, model="exact_flux_maxwellian", name="kinetic"), base=tmp_path)
    run(kinetic, progress_bar=False, echo=lambda *a: None)  # the Maxwellian at finite mu, through a scene
    with open(kinetic.out_dir / "results.csv", encoding="utf-8") as fh:
        row = next(csv.DictReader(fh))
    assert (row["model"], row["mu"], row["B"], row["K"]) == ("exact_flux_maxwellian", "0.1", "0.0", "0.5")
    ref = roughdisks.evaluate(float(row["epsilon"]), float(row["concentration"]), model="exact_flux_maxwellian", mu=0.1)
    assert float(row["T21_star"]) == pytest.approx(float(ref.T21_star), rel=1e-12)  # measured 0
    with pytest.raises(SceneError, match="scene.spins: expected one of 'mean', 'fluctuating'"):
        parse_scene(_scene({}, spins="random"))
    with pytest.raises(SceneError, match='scene.model: expected model = "exact", "exact_flux_maxwellian" or "kinetic"'):
        parse_scene(_scene({}, model="paper", weighting="flux"))


def test_cli_closure_choices(capsys):
    import json

    from roughdisks.cli import main

    assert main(["evaluate", "--model", "exact", "--weighting", "flux", "--distribution", "maxwellian",
                 "--spins", "fluctuating", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    # measured 0: the same call
    assert got["T21_star"] == pytest.approx(float(roughdisks.evaluate(0.8, 0.5, model="exact_flux_maxwellian").T21_star),
                                            rel=1e-15)


# --------------------------------------------------------------------------- rate="enskog" (issue 13)

def _at(module, eps, K, B):
    gen = importlib.import_module(f"roughdisks.generated.{module}")
    cls = friction.MaxwellAverages if module.startswith("maxwell") else friction.Averages
    return cls(gen, *_one(eps, math.inf, K, B))


@pytest.mark.parametrize("module", ["walton_flux", "maxwell_flux"])
@pytest.mark.parametrize("e", [0.3, 1.0])
def test_enskog_pressure_of_smooth_disks_at_rest(module, e):
    """gamma = 0, smooth disks (B = 1): the collisional pressure is n T (1 + e) nu g0 with
    T = m <v_x^2> = m v'^2/2 and nu = C = n pi D^2/4, i.e. per n^2 g0 D^2 m,
    int_0^pi sin(theta) <(V_AN)+ (-J_2)> dtheta = (1 + e) pi v'^2/8 = (1 + e) pi/16 here
    (sqrt(2) v' = 1): the same for both distributions, which share v'."""
    a = _at(module, e, 0.5, 1.0).mean(np.array([0.0]), np.array([0]))
    # measured 1.4e-15 on AMD EPYC
    assert float(-a["flux"][0] * a["dM2_sin"][0] / (2 * np.pi)) == pytest.approx((1 + e) * np.pi / 16, rel=1e-13)


@pytest.mark.parametrize("module", ["walton_flux", "maxwell_flux"])
def test_enskog_transfer_agrees_with_a_monte_carlo(module):
    """int_0^pi dtheta sin(theta) <(V_AN)+ J> and int_0^pi <(V_AN)+ dE> over raw collisions
    (A1a-f matrix) of the full fluctuation distribution, against flux x the averages."""
    from roughdisks.references import collision_map

    R, eps, K, B = 0.45, 0.7, 0.4, -0.3
    rng = np.random.default_rng(31)
    n = 1_000_000
    th = rng.uniform(0, np.pi, n)
    if module.startswith("maxwell"):  # units sqrt(2) v' = 1: components N(0, 1/2)
        uN, uP = rng.normal(scale=np.sqrt(0.5), size=n), rng.normal(scale=np.sqrt(0.5), size=n)
    else:
        al = rng.uniform(0, 2 * np.pi, n)
        uN, uP = np.cos(al), np.sin(al)
    VAN = uN - R * np.sin(2 * th)
    VAP = uP + 2 * R * np.sin(th) ** 2
    z = 0 * VAN
    vAN, vAP, vBN, vBP, _, _ = collision_map(VAN, VAP, z, z, -R + z, -R + z, K, eps, B)
    hit = VAN > 0
    t = transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
    J1 = np.where(hit, VAN * np.sin(th) * t["dM1"], 0.0) * np.pi
    J2 = np.where(hit, VAN * np.sin(th) * t["dM2"], 0.0) * np.pi
    dE = np.where(hit, VAN * t["dE"], 0.0) * np.pi
    a = _at(module, eps, K, B).mean(np.array([R]), np.array([0]))
    flux = float(a["flux"][0]) / (2 * np.pi)
    for samples, got in ((J1, flux * a["dM1_sin"][0]), (J2, flux * a["dM2_sin"][0]), (dE, flux * a["dE"][0])):
        assert abs(float(got) - samples.mean()) < 4 * samples.std() / np.sqrt(n)


def test_enskog_needs_the_flux_weighting_and_scales_with_g0():
    with pytest.raises(ValueError, match="rate='enskog' counts collisions by their approach speed"):
        roughdisks.evaluate(0.8, 0.5, model="exact", rate="enskog")
    with pytest.raises(ValueError, match="rate must be 'free_path' or 'enskog'"):
        roughdisks.evaluate(0.8, 0.5, model="exact", rate="boltzmann", weighting="flux")
    C = np.array([0.2, 0.6])
    res = roughdisks.evaluate(0.8, C, model="exact", weighting="flux", rate="enskog")
    g0 = (1 - 7 * C / 16) / (1 - C) ** 2
    assert res.T21_star[1] / res.T21_star[0] == pytest.approx(C[1] * g0[1] / (C[0] * g0[0]), rel=1e-13)  # measured 0
    assert res.v_prime[0] == res.v_prime[1]  # the same rate in both sides of eq 14: v' free of C


@pytest.mark.parametrize("kw", [{"spins": "fluctuating"}, {"distribution": "maxwellian"},
                                {"weighting": "flux", "rate": "enskog", "distribution": "maxwellian"},
                                {"weighting": "flux", "rate": "enskog"},
                                {"B": -0.4, "K": 0.3}, {"model": "exact_flux_maxwellian"}])
def test_large_batches_use_a_chebyshev_table_that_agrees_with_the_direct_solve(kw, monkeypatch):
    """A large batch builds the table; afterwards single points (Python numbers, the
    one-point path; one on each side of R = 1 for the constant distribution with Enskog's
    rate) use it too; all agree with the direct solve (tables switched off) to 1e-12."""
    eps = np.linspace(0.0, 1.0, 97)
    kw = {"model": "exact", **kw}
    tabled = roughdisks.evaluate(eps, 0.5, **kw)
    with monkeypatch.context() as m:  # served by the stored table: nothing is solved
        refuse_solving(m)
        singles = {i: roughdisks.evaluate(float(eps[i]), 0.5, **kw) for i in (3, 40)}
    tables_off(monkeypatch)
    direct = roughdisks.evaluate(eps, 0.5, **kw)
    for k in ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt"):
        # measured 2.8e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(tabled, k), getattr(direct, k), rtol=1e-12, err_msg=k)
        for i, single in singles.items():
            # measured 4.6e-15 on AMD EPYC
            np.testing.assert_allclose(getattr(single, k), getattr(direct, k)[i], rtol=1e-12, err_msg=(k, i))


def test_a_table_build_is_logged_once(cold_cache, caplog):
    """Building a run-time table (once per law and choices, seconds to minutes) is logged
    at INFO on the "roughdisks" logger, start and end; a later batch that finds it
    in memory or on disk logs nothing."""
    friction.forget()
    eps = np.linspace(0.0, 1.0, 70)
    with caplog.at_level(logging.INFO, logger="roughdisks"):
        roughdisks.evaluate(eps, 0.5, model="exact", B=0.3, K=0.4, outputs=("v_prime",))
        built = [r.getMessage() for r in caplog.records]
        caplog.clear()
        friction.forget()  # (from disk now)
        roughdisks.evaluate(eps, 0.5, model="exact", B=0.3, K=0.4, outputs=("v_prime",))
    assert len(built) == 2 and built[0].startswith("building the run-time epsilon table of walton at B = 0.3, K = 0.4")
    assert built[1].startswith("built the run-time epsilon table") and " s" in built[1]
    assert caplog.records == []
    friction.forget()  # (the other tests' tables are on their own disk cache)


@pytest.mark.parametrize("kw", [{"distribution": "maxwellian"}, {"spins": "fluctuating"},
                                {"weighting": "flux", "rate": "enskog"}, {"model": "exact_flux_maxwellian", "mu": 0.4},
                                {"mu": 2.0, "B": -0.4, "K": 0.3}])
def test_one_point_calls_agree_with_a_batch_and_keep_their_per_law_values(kw, monkeypatch):
    """Python numbers take the one-point path (float arithmetic, the per-law values kept
    for the next call at the same (epsilon, mu, B, K)): it gives a batch's values, and a
    second call at the same law but another C uses neither a table nor a solve."""
    kw = {"model": "exact", **kw}
    eps, C = [0.15, 0.5, 0.93], [0.2, 0.5, 0.88]
    batch = roughdisks.evaluate(np.array(eps), np.array(C), **kw)
    other_C = roughdisks.evaluate(np.array(eps[1:2]), np.array([0.3]), **kw)
    friction.forget(tables=False)  # (the one-point calls find their own per-law values)
    for i, (e, c) in enumerate(zip(eps, C)):
        one = roughdisks.evaluate(e, c, **kw)
        for k in OUTPUTS:
            assert type(getattr(one, k)) is np.float64, k
            assert getattr(one, k) == pytest.approx(getattr(batch, k)[i], rel=1e-13), k  # measured 1.3e-15 on AMD EPYC
    with monkeypatch.context() as m:
        refuse_solving(m, forget=False)
        for name in ("_table", "_plane"):
            m.setattr(friction.tables, name, lambda *a, **k: pytest.fail("looked up a table"))
        again = roughdisks.evaluate(eps[1], 0.3, **kw)
    for k in OUTPUTS:
        assert getattr(again, k) == pytest.approx(getattr(other_C, k)[0], rel=1e-13), k  # measured 1.0e-15 on AMD EPYC
    with pytest.raises(ValueError, match=r"^epsilon must be in \[0, 1\]; got 1.5$"):
        roughdisks.evaluate(1.5, 0.5, **kw)
    with pytest.raises(ValueError, match=r"^concentration must be in \(0, 0.906\); got 0.95$"):
        roughdisks.evaluate(0.5, 0.95, **kw)
    assert np.isnan(roughdisks.evaluate(math.nan, 0.5, **kw).T21_star)


def test_later_calls_at_the_same_laws_reuse_the_per_law_values(monkeypatch):
    """A batch keeps the per-law values of its distinct (eps, mu, B, K) (up to KEEP of
    them; a batch of more keeps none): a later call at those laws and another C solves
    nothing and gives what a fresh solve gives; the oldest are dropped first."""
    kw = {"model": "exact", "weighting": "flux", "rate": "enskog", "B": -0.2}  # solved at every law
    eps, mu = np.repeat([0.3, 0.7, 0.9], 4), np.repeat([0.2, 1.0, 5.0], 4)
    C, C2 = np.linspace(0.1, 0.8, 12), np.linspace(0.8, 0.1, 12)
    monkeypatch.setattr(friction.kept, "KEEP", 3)
    roughdisks.evaluate(eps, C, mu=mu, **kw)
    with monkeypatch.context() as m:
        refuse_solving(m, forget=False)
        kept = roughdisks.evaluate(eps, C2, mu=mu, **kw)
    friction.forget(tables=False)
    fresh = roughdisks.evaluate(eps, C2, mu=mu, **kw)
    for k in OUTPUTS:
        np.testing.assert_array_equal(getattr(kept, k), getattr(fresh, k), err_msg=k)
    roughdisks.evaluate([0.5, 0.6], 0.5, mu=[0.3, 0.4], **kw)  # drops the two oldest laws
    assert [row[1:3] for row in friction.kept._KEPT] == [(0.9, 5.0), (0.5, 0.3), (0.6, 0.4)]
    friction.forget(tables=False)
    roughdisks.evaluate(np.r_[eps, 0.1], 0.5, mu=np.r_[mu, 9.0], **kw)  # four laws: more than KEEP
    assert not friction.kept._KEPT


def test_threads_share_the_kept_values_safely(monkeypatch):
    """Threads calling at once (a solver's thread pool), with the interpreter switching
    threads every microsecond and room for two laws, so that one thread drops what
    another is about to find: no error, and every value is the one a lone call gives
    (to rounding: the one-point path sums the table apart)."""
    import sys
    import threading

    kw = {"model": "exact", "distribution": "maxwellian"}
    eps = np.linspace(0.0, 1.0, 100)
    monkeypatch.setattr(friction.kept, "KEEP", 2)
    roughdisks.evaluate(eps, 0.5, **kw)  # (builds the table in epsilon; more laws than KEEP: none kept)
    points = [float(x) for x in eps[:12]]
    alone = {x: float(roughdisks.evaluate(np.array([x]), 0.5, **kw).T21_star[0]) for x in points}
    problems = []

    def work(seed):
        rng = np.random.default_rng(seed)
        try:
            for x in rng.choice(points, 3000):
                if abs(float(roughdisks.evaluate(float(x), 0.5, **kw).T21_star) / alone[x] - 1) > 1e-14:
                    problems.append(x)
        except Exception as err:  # (reported below, with the others)
            problems.append(repr(err))

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        threads = [threading.Thread(target=work, args=(seed,)) for seed in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(interval)
    assert problems == []


@pytest.mark.parametrize("mu", [math.inf, 0.3])
def test_constant_distribution_with_enskog_reaches_past_R_one(mu):
    """Enskog's rate with the constant distribution has R > 1 for eps < 0.10, where the
    collision arc vanishes for part of theta: R is continuous through 1 and the energy
    balance holds there, checked against the mpmath averages at the solved R."""
    eps = np.linspace(0.0, 0.3, 31)
    res = roughdisks.evaluate(eps, 0.5, model="exact", weighting="flux", rate="enskog", mu=mu)
    assert np.isfinite(res.v_prime).all() and res.R[0] > 1.05 and res.R[-1] < 0.9
    assert np.all(np.diff(res.R) < 0) and np.abs(np.diff(res.R, 2)).max() < 1e-3  # smooth through R = 1
    if mu == math.inf:
        # a large batch's Chebyshev table is split where R = 1 (tabled = direct: the table test)
        gen = importlib.import_module("roughdisks.generated.walton_flux")
        table = friction.tables._table(gen, 0.0, 0.5, friction.Choices(weighting="flux", rate="enskog"))
        assert [piece["edge"] for piece in table] == ["hi", "lo"]
        at_split = roughdisks.evaluate(table[0]["hi"], 0.5, model="exact", weighting="flux", rate="enskog")
        assert float(at_split.R) == pytest.approx(1.0, abs=1e-12)  # measured 1.3e-15 on AMD EPYC
        # eq 14 with Enskog's shear work, 2 R <V_AN sin(theta) J_1> = <V_AN dE>, by mpmath
        R = float(res.R[0])
        ref = mp_walton_averages(R, 0.0, mu, 0, "1/2", dps=15, weighting="flux")
        assert 2 * R * ref["dM1_sin"] == pytest.approx(ref["dE"], rel=1e-11)  # measured 2.6e-15 on AMD EPYC


def test_gap_factor_keeps_its_digits_near_close_packing():
    Co = 0.906
    C = Co * (1 - np.array([1e-6, 1e-10]))
    res = roughdisks.evaluate(0.8, C, model="exact", mu=0.5)
    ref = roughdisks.evaluate(0.8, 0.5, model="exact", mu=0.5)
    import mpmath

    with mpmath.workdps(40):  # the reference gap, free of cancellation
        gap = np.array([float(mpmath.sqrt(mpmath.mpf(Co) / mpmath.mpf(float(c))) - 1) for c in C])
    gap_ref = math.sqrt(Co / 0.5) - 1
    np.testing.assert_allclose(res.T21_star * gap, ref.T21_star * gap_ref, rtol=1e-12)  # measured 2.9e-16 on AMD EPYC


HARD = [(0.996, 339.39, -0.95, 0.914),  # nearly elastic, spins reversed: rotation feeds translation
        (0.0, 1e-4, -1.0, 0.01), (1.0, 1e4, 0.99, 1.0), (0.5, 1e-6, 0.5, 0.05), (0.999, 0.01, -1.0, 1.0),
        (0.3, math.inf, -1.0, 0.01), (0.05, 5.0, 0.9, 0.2)]


@pytest.mark.parametrize("kw", [{"spins": "fluctuating"}, {"spins": "fluctuating", "distribution": "maxwellian"},
                                {"weighting": "flux", "rate": "enskog", "spins": "fluctuating"},
                                {"weighting": "flux", "distribution": "maxwellian"}])
def test_hard_parameter_corners_give_finite_physical_outputs(kw):
    """Corners of (eps, mu, B, K): every output finite, v', w', Tr/Tt and T21* positive.
    The first point once gave NaN everywhere with fluctuating spins: a trial w' held
    fixed while R moved left eq 14 without a root."""
    eps, mu, B, K = (np.array(v) for v in zip(*HARD))
    res = roughdisks.evaluate(eps, 0.5, model="exact", mu=mu, B=B, K=K, **kw)
    for k, v in res.as_dict().items():
        assert np.isfinite(v).all(), (k, v)
    for k in ("v_prime", "w_prime", "Tr_over_Tt", "T21_star"):
        assert (getattr(res, k) > 0).all(), k


def refuse_solving(patch, forget: bool = True) -> None:
    """Make the run-time path's solves (eq 14 and eq 9) fail, through the monkeypatch
    ``patch``: what is then computed comes from the tables (or, with ``forget`` false,
    from the per-law values kept from earlier calls)."""

    def refuse(*args, **kwargs):
        raise AssertionError("solved instead of using the table")

    if forget:
        friction.forget(tables=False)
    patch.setattr(friction.balance, "solve", refuse)
    patch.setattr(friction.balance, "steady_spins", refuse)


def tables_off(patch) -> None:
    """Switch the run-time tables off through the monkeypatch ``patch``, the per-law
    values kept from earlier calls forgotten: what is then computed is solved."""
    friction.forget(tables=False)
    for name in ("_table", "_plane"):
        patch.setattr(friction.tables, name, lambda *a, **k: None)


#: tabled against solved, relative: 1e-12, except the eq 9 outputs, where the solve
#: itself settles less tightly as mu -> 0.  Measured on AMD EPYC, worst of the five
#: closure choices: w' 1.8e-12 (exact_flux_maxwellian at eps = 1, mu = 1e-5; Intel Xeon: < 1e-12),
#: Tr/Tt 3.5e-12, every other output 8.3e-14; 10x margin
TABLE_RTOL = {"w_prime": 2e-11, "Tr_over_Tt": 4e-11}


#: the tests that build the report's law's tables of w (about 100 s), in one xdist worker
REPORT_LAW_TABLES = pytest.mark.xdist_group("report_law_tables")


#: the tests that build the flux weighting's tables of w (about 130 s), in one xdist worker
FLUX_TABLES = pytest.mark.xdist_group("flux_tables")


@pytest.mark.parametrize("kw", [pytest.param({}, marks=REPORT_LAW_TABLES), {"B": -0.4, "K": 0.3},
                                pytest.param({"weighting": "flux"}, marks=FLUX_TABLES),
                                {"distribution": "maxwellian", "weighting": "flux", "rate": "enskog"},
                                {"model": "exact_flux_maxwellian"}])
def test_finite_mu_batches_use_a_plane_table_that_agrees_with_the_direct_solve(kw, monkeypatch):
    """A batch of at least 64 distinct (eps, mu) with the mean spins (or the Maxwellian's
    fluctuating ones: exact_flux_maxwellian) builds the (epsilon, phi) table of R and the
    averages; the stresses then need no solve at all,
    w' only eq 9 at the tabled R; everything agrees with the direct solve to 1e-12,
    mu = 0 and mu = inf and the corner eps -> 1, mu -> 0 (where R -> 0) included."""
    rng = np.random.default_rng(7)
    eps = np.r_[rng.uniform(0, 1, 70), 1.0, 0.999, 0.4, 0.0, 1.0]
    mu = np.r_[10 ** rng.uniform(-3, 2, 70), 1e-5, 0.0, math.inf, 0.0, 0.0]
    C = rng.uniform(0.05, 0.85, eps.size)
    kw = {"model": "exact", **kw}
    tabled = roughdisks.evaluate(eps, C, mu=mu, **kw)
    stresses = ("v_prime", "T21_star", "T22_star", "delta_E")
    with monkeypatch.context() as m:  # a later call of the stresses only: no solve, no eq 9
        refuse_solving(m)
        fast = roughdisks.evaluate(eps[:5], C[:5], mu=mu[:5], outputs=stresses, **kw)
        assert fast.w_prime is None
        # w' from the tables too: everywhere for the Maxwellian, where R + w <= 1 for the
        # constant distribution
        low = roughdisks.evaluate([0.9, 0.5, 0.2], 0.5, mu=[0.1, 0.05, 0.01], **kw)
    tables_off(monkeypatch)
    direct_low = roughdisks.evaluate([0.9, 0.5, 0.2], 0.5, mu=[0.1, 0.05, 0.01], **kw)
    np.testing.assert_allclose(low.w_prime, direct_low.w_prime, rtol=1e-12)  # measured 9.8e-15 on AMD EPYC
    tables_off(monkeypatch)
    direct = roughdisks.evaluate(eps, C, mu=mu, **kw)
    for k in OUTPUTS:
        np.testing.assert_allclose(getattr(tabled, k), getattr(direct, k), rtol=TABLE_RTOL.get(k, 1e-12), err_msg=k)
    for k in stresses:
        # measured 1.2e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(fast, k), getattr(direct, k)[:5], rtol=1e-12, err_msg=k)
    assert np.isnan(tabled.R[-1])  # eps = 1, mu = 0: nothing dissipates
    assert np.isnan(tabled.w_prime[-2]) and np.isfinite(tabled.T21_star[-2])  # mu = 0: no torque


def test_enskog_rate_with_the_constant_distribution_tables_the_side_where_R_is_below_one(monkeypatch):
    """The constant distribution with Enskog's rate has R crossing 1 along a curve
    eps_1(phi) of the plane (0.1009 at mu = inf, B = 0, K = 1/2): a batch of at least 64
    distinct (eps, mu) builds the table of the side R < 1, mapped from that curve; a later
    call of the stresses solves only the points of the strip R > 1, and everything
    agrees with the direct solve to 1e-12, just past the curve and at the edges included
    (w' by eq 9 at the tabled R)."""
    rng = np.random.default_rng(9)
    kw = {"model": "exact", "weighting": "flux", "rate": "enskog"}
    stresses = ("v_prime", "T21_star", "T22_star", "delta_E")
    roughdisks.evaluate(rng.uniform(0, 1, 70), 0.5, mu=10 ** rng.uniform(-2, 2, 70), outputs=stresses, **kw)
    eps = np.r_[rng.uniform(0.11, 1, 30), 0.1010, 0.1010, 1.0, 0.999, 0.5, 0.3, 0.05, 0.0, 0.1005]
    mu = np.r_[10 ** rng.uniform(-2, 2, 30), 1e6, math.inf, 0.5, 0.1, 0.0, 1e-3, 1.0, 3.0, 1e6]
    strip = eps < 0.1009  # R > 1: the last three
    solved = []
    real = friction.balance.solve
    with monkeypatch.context() as p:
        friction.forget(tables=False)
        p.setattr(friction.balance, "solve", lambda gen, e, *a, **k: solved.extend(e) or real(gen, e, *a, **k))
        tabled = roughdisks.evaluate(eps, 0.5, mu=mu, outputs=stresses, **kw)
    assert sorted(solved) == sorted(eps[strip])
    with_w = roughdisks.evaluate(eps, 0.5, mu=mu, **kw)
    tables_off(monkeypatch)
    direct = roughdisks.evaluate(eps, 0.5, mu=mu, **kw)
    assert (direct.R[strip] > 1).all() and (direct.R[~strip] < 1).all()
    for k in stresses:
        # measured 9.7e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(tabled, k), getattr(direct, k), rtol=1e-12, err_msg=k)
    for k in OUTPUTS:
        # measured 9.7e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(with_w, k), getattr(direct, k), rtol=1e-12, err_msg=k)


def test_eq9_average_is_linear_in_w_squared_while_the_apex_is_inside():
    """Under the uniform weighting the eq 9 average of a same-sign pair is linear in
    W = w^2 for R + w <= 1 (what the plane tables use to give w' in closed form there),
    by mpmath; under the flux weighting it is not (the module's own quadrature, 1e-2 off
    a line: so the check can fail)."""
    R, eps, mu, B, K = 0.45, 0.7, 0.3, -0.2, 0.4
    ws = [(1 - R) * x for x in (0.0, 0.5, 0.95)]

    def off_line(S):
        return abs((S[0] + (S[1] - S[0]) / ws[1] ** 2 * ws[2] ** 2) / S[2] - 1)

    # measured 0 (the float rounding of 22-digit values)
    assert off_line([mp_walton_averages(R, eps, mu, B, K, w, (1, 1), dps=12)["spin"] for w in ws]) < 1e-12
    flux = importlib.import_module("roughdisks.generated.walton_flux")
    assert off_line([spin_pair(R, w, eps, mu, K, B, (1, 1), gen=flux) for w in ws]) > 1e-3


@REPORT_LAW_TABLES
def test_low_epsilon_w_beyond_the_apex_curve_comes_from_the_low_table(monkeypatch):
    """Below eps = OUTSIDE_EPS, beyond R + w = 1 (the report's choices, B = 0, K = 1/2), a
    batch of at least 64 distinct (eps, mu) builds the four-piece table of w (the lens
    where the cone edges reach the circle, above it, beside it); a later call takes w'
    from it without eq 9, in every piece and at the edges (eps = 0, mu = inf, the
    lens's corners), and agrees with the direct solve to 1e-12."""
    rng = np.random.default_rng(11)
    n = 70
    eps, mu = rng.uniform(0, friction.OUTSIDE_EPS, n), 10 ** rng.uniform(-1.5, 2, n)
    roughdisks.evaluate(eps, 0.5, model="exact", mu=mu)  # builds the tables
    # and just beyond the curve R + w = 1 (mu = 0.084 at eps = 0.2, 0.069 at 0.1): "left"
    e = np.r_[eps[:24], 0.0, 0.0, 0.0, 0.2, friction.OUTSIDE_EPS - 1e-12, 0.05, 0.2, 0.2, 0.1, 0.1]
    m = np.r_[mu[:24], 0.1, 1.0, 30.0, math.inf, 2.0, 1e6, 0.0845, 0.0849, 0.069, 0.0695]
    used = set()
    real = friction.series._series2
    with monkeypatch.context() as p:
        refuse_solving(p)
        p.setattr(friction.series, "_series2", lambda coef, x, y, keys: used.update(keys) or real(coef, x, y, keys))
        tabled = roughdisks.evaluate(e, 0.5, model="exact", mu=m)
    assert {"lens", "upper", "left", "right"} <= used
    tables_off(monkeypatch)
    direct = roughdisks.evaluate(e, 0.5, model="exact", mu=m)
    for k in ("w_prime", "Tr_over_Tt"):
        # measured 2.1e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(tabled, k), getattr(direct, k), rtol=1e-12, err_msg=k)


@FLUX_TABLES
def test_flux_weighting_w_comes_from_its_tables_on_both_sides_of_the_apex_curve(monkeypatch):
    """Under the flux weighting (constant distribution) eq 9 has no closed form, so w is
    tabled in every piece (B = 0, K = 1/2): inside R + w = 1 below eps_a (where that curve
    meets mu = inf, 0.637) and above it, beyond the curve from OUTSIDE_EPS to eps_a, and
    the four-piece low table below OUTSIDE_EPS.  A later call takes w' from them without
    eq 9, on both sides of the curve (mu = 0.1362 at eps = 0.2, 1.61 at 0.63), at the
    lens's corners (mu = 0.092, 0.622 at eps = 0), about eps_a and at the edges, and
    agrees with the direct solve to 1e-12.  (Not at mu -> 0: there the residual of eq 9,
    S(W) - W ~ phi^2 with S, W ~ phi, leaves a solve about 1e-16 / phi relative, which the
    table's nodes inherit: against a solve to 1e-15 the table is 1e-12 off in W at
    mu = 1e-4, 4e-12 at 1e-5.  Near eps = 1, mu = 0 the direct solve is the path anyway,
    PLANE_R_MIN.)"""
    rng = np.random.default_rng(5)
    n = 90
    eps, mu = rng.uniform(0, 1, n), 10 ** rng.uniform(-2, 2, n)
    kw = {"model": "exact", "weighting": "flux"}
    roughdisks.evaluate(eps, 0.5, mu=mu, **kw)  # builds the tables
    e = np.r_[eps[:30], 0.2, 0.2, 0.63, 0.63, 0.0, 0.0, 0.0, 0.0, 0.6366, 0.6368, 0.6368, 1.0, 1.0, 0.999,
              friction.OUTSIDE_EPS, friction.OUTSIDE_EPS - 1e-12, 0.1, 0.5]
    m = np.r_[mu[:30], 0.1355, 0.1370, 1.60, 1.62, 0.0918, 0.0920, 0.622, 0.623, math.inf, math.inf, 30.0,
              0.3, 10.0, 0.1, 3.0, 3.0, math.inf, 1e-3]
    used = set()
    real = friction.series._series2
    with monkeypatch.context() as p:
        refuse_solving(p)
        p.setattr(friction.series, "_series2", lambda coef, x, y, keys: used.update(keys) or real(coef, x, y, keys))
        tabled = roughdisks.evaluate(e, 0.5, mu=m, **kw)
    assert {"W_in", "W_top", "W", "lens", "upper", "left", "right"} <= used
    tables_off(monkeypatch)
    direct = roughdisks.evaluate(e, 0.5, mu=m, **kw)
    for k in ("w_prime", "Tr_over_Tt"):
        # measured 6.2e-14 on AMD EPYC
        np.testing.assert_allclose(getattr(tabled, k), getattr(direct, k), rtol=1e-12, err_msg=k)


def test_coupled_solve_falls_back_to_bracketing_where_newton_does_not_settle(monkeypatch):
    """The fluctuating spins' closure by Newton's method in (R, w^2) and, where it does
    not settle (here forced everywhere, its iterates spoilt), by the bracketing in R with
    eq 9 at every trial R: two algorithms, one solution."""
    gen = importlib.import_module("roughdisks.generated.maxwell_walton_flux")
    e, mu = np.array([0.05, 0.5, 0.9, 0.7]), np.array([0.05, 0.5, 3.0, 20.0])
    args = (gen, e, mu, np.full(4, 0.5), np.array([0.0, 0.0, -0.3, 0.2]))
    choices = friction.Choices("flux", "maxwellian", "fluctuating", "enskog")
    newton = friction.solve(*args, choices)
    monkeypatch.setattr(friction.balance, "_coupled_newton",
                        lambda at, transfer, R, W, points, **kw: (R * np.nan, W * np.nan, np.zeros(R.shape, bool)))
    bracketed = friction.solve(*args, choices)
    for k, v in newton.items():
        np.testing.assert_allclose(v, bracketed[k], rtol=1e-11, err_msg=k)  # measured 2.0e-15 on AMD EPYC


@pytest.mark.parametrize("distribution", ["constant", "maxwellian"])
def test_averages_over_many_distinct_sets_run_in_batches_of_bounded_memory(distribution):
    """A batch of distinct sets is averaged BATCH points at a time: the values are those
    of one pass over every point, bit for bit, while the peak memory (numpy's arrays, by
    tracemalloc) stays that of one batch instead of growing with the number of points
    (in one pass, 0.85 MB per point for the constant distribution's panels)."""
    import tracemalloc

    gen = friction.Choices("flux", distribution).generated(True)
    rng = np.random.default_rng(11)
    n = 6 * friction.BATCH
    e, mu, R, w = rng.uniform(0, 1, n), 10 ** rng.uniform(-2, 1, n), rng.uniform(0.2, 0.8, n), rng.uniform(0, 0.5, n)
    at, i = friction.averages_for(gen, e, mu, np.full(n, 0.5), np.zeros(n)), np.arange(n)

    def peak(run):
        tracemalloc.start()
        try:
            out = run()
            return out, tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()

    at.spin(R[:2], w[:2], i[:2])  # (what a first call allocates once: the theta rules)
    (spin, fluct), batched = peak(lambda: (at.spin(R, w, i), at.fluct(R, w, i)))
    (spin1, fluct1), one_pass = peak(lambda: (at._spin(R, w, i), at._fluct(R, w, i)))
    _, one_batch = peak(lambda: (at._spin(R[:friction.BATCH], w[:friction.BATCH], i[:friction.BATCH]),
                                 at._fluct(R[:friction.BATCH], w[:friction.BATCH], i[:friction.BATCH])))
    np.testing.assert_array_equal(spin, spin1)
    for k in fluct1:
        np.testing.assert_array_equal(fluct[k], fluct1[k], err_msg=k)
    assert batched < 1.5 * one_batch < one_pass / 2, (batched, one_batch, one_pass)


_WITHOUT_SYMPY = """
import json, sys
import numpy as np
import roughdisks
first = roughdisks.evaluate(np.array([0.2, 0.7]), 0.5, model="exact", mu=0.3)  # no table on disk: solved
tabled = roughdisks.evaluate(np.array([0.3, 0.6]), 0.5, model="exact", mu=0.5, distribution="maxwellian")
eps = np.linspace(0.0, 1.0, 64)
built = roughdisks.evaluate(eps, 0.5, model="exact", B=0.3, outputs=("v_prime",)).v_prime  # builds, stores
roughdisks.friction.forget()
read = roughdisks.evaluate(eps, 0.5, model="exact", B=0.3, outputs=("v_prime",)).v_prime  # reads it back
print(json.dumps({"sympy": "sympy" in sys.modules, "finite": bool(np.isfinite(first.T21_star).all()),
                  "v_prime": tabled.v_prime.tolist(), "delta_M1": tabled.delta_M1.tolist(),
                  "read_back": bool(np.array_equal(built, read))}))
"""


def test_the_run_time_path_leaves_sympy_out(cold_cache):
    """The run-time path at finite mu imports no SymPy (0.6 s; roughdisks.store keeps the
    cache folder without it): in a fresh interpreter, a first call (solved), a call whose
    plane table is on disk (planted here, a constant series: its values come out, so it
    was read, not solved) and a batch at mu = inf that builds its table in epsilon and
    then reads it back from disk.  (Was: every table lookup imported derivation.cache.)"""
    import json
    import os
    import subprocess
    import sys

    from roughdisks import store

    choices = friction.Choices(distribution="maxwellian")
    gen = choices.generated(True)
    key = friction.tables._table_key("plane", gen.INPUTS_SHA256, 0.0, 0.5, choices)
    series = {"R2": [[0.25]], "dM1": [[0.4]], "dM2": [[-0.3]], "dE": [[0.2]], "W_phi": [[0.1]]}  # (dM1 / R)
    store.store_text("run_time_table", key, json.dumps([{"coef": series}]))
    done = subprocess.run([sys.executable, "-c", _WITHOUT_SYMPY], capture_output=True, text=True, check=True,
                          env={**os.environ, "ROUGHDISKS_CACHE_DIR": str(cold_cache)})
    got = json.loads(done.stdout)
    assert got["sympy"] is False and got["finite"] and got["read_back"]
    # R = 0.5 from R2: v' / (D gamma) = 1 / (2 sqrt(2) R); delta_M1 = dM1 / (2 R) = 0.4 R / (2 R)
    assert got["v_prime"] == pytest.approx([1 / math.sqrt(2)] * 2, rel=1e-15)
    assert got["delta_M1"] == pytest.approx([0.2] * 2, rel=1e-15)
