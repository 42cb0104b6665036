"""The kinetic model (Enskog, anisotropic Gaussian) against independent routes: exact limits
of dense-gas kinetic theory, a Monte Carlo of raw collisions, its own energy balance."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from scipy.optimize import brentq

import roughdisks
from roughdisks import kinetic
from tests.helpers import cli, one_line_error

# units D = m = gamma = 1; n = 4C/pi; a temperature T (per unit mass) this large makes the
# mean flow's difference across a pair (order 1) negligible: the unsheared gas
HOT = 1e12


def _isotropic(T, W=None, Omega=0.0, **law):
    law = {"epsilon": 0.8, "mu": math.inf, "K": 0.5, "B": 0.0, **law}
    return kinetic.integrals(T, 0.0, T, T if W is None else W, Omega, law["epsilon"], law["mu"], law["K"], law["B"])


@pytest.mark.parametrize("law", [dict(epsilon=0.8, B=1.0), dict(epsilon=0.3, B=0.0), dict(epsilon=0.95, B=-0.5),
                                 dict(epsilon=0.6, mu=0.2, B=0.2, K=0.3)])
def test_collisional_pressure_of_an_isotropic_maxwellian(law):
    """p_c = n T (1 + eps) C chi for any contact law: P_c / (n m) = -n chi I_Pxx, so
    -I_Pxx = (pi/4) T (1 + eps) (KINETIC facts; T = m <V_x^2>)."""
    I = _isotropic(HOT, **law)
    expected = math.pi / 4 * HOT * (1 + law["epsilon"])
    assert -I["Pxx"] == pytest.approx(expected, rel=1e-11)
    assert -I["Pyy"] == pytest.approx(expected, rel=1e-11)


@pytest.mark.parametrize("epsilon", [0.2, 0.8, 1.0])
def test_collisional_viscosity_of_a_smooth_maxwellian(epsilon):
    """The mean flow's difference across a pair carries momentum: at first order in gamma the
    Maxwellian's collisional shear stress is eta_c gamma, eta_c / eta_0 = gamma*/2 =
    (4/pi) C^2 chi (1 + eps) (Garzo-Dufty, c = 0), eta_0 = sqrt(m T / pi) / (2 D), so
    I_Pxy = (1 + eps) sqrt(pi T) / 8."""
    I = _isotropic(HOT, epsilon=epsilon, B=1.0)
    assert I["Pxy"] == pytest.approx((1 + epsilon) * math.sqrt(math.pi * HOT) / 8, rel=1e-9)


@pytest.mark.parametrize("epsilon", [0.0, 0.5, 0.9, 0.99])
def test_dissipation_of_smooth_disks(epsilon):
    """Gamma = sqrt(pi) n^2 chi D (1 - eps^2) T^(3/2) / m^(1/2) per unit area, and the rate
    per unit area n^2 chi I_loss: I_loss = sqrt(pi) (1 - eps^2) T^(3/2) (B = 1 and mu = 0)."""
    expected = math.sqrt(math.pi) * (1 - epsilon**2) * HOT**1.5
    for law in (dict(B=1.0), dict(mu=0.0, B=0.0)):
        I = _isotropic(HOT, epsilon=epsilon, **law)
        assert I["loss"] == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("B,K", [(0.0, 0.5), (-0.6, 0.5), (0.5, 0.25), (-1.0, 0.9)])
def test_rough_maxwellian_spin_balance(B, K):
    """The steady spin energy of an isotropic Maxwellian: T_r/T = (1 + beta) kappa / (1 + 2 kappa - beta),
    beta = -B, kappa = K; T_r = I <xi^2> = K W / 4 (m = D = 1): 1/8 of the translational energy
    at B = 0, K = 1/2."""
    W = brentq(lambda W: _isotropic(HOT, W * HOT, B=B, K=K)["spin"], 1e-6, 20.0, xtol=1e-15, rtol=1e-14)
    assert K * W / 4 == pytest.approx((1 - B) * K / (1 + 2 * K + B), rel=1e-10)


def _raw_collisions(M, W, Omega, epsilon, mu, K, B, n, seed, grad=((0.0, 1.0), (0.0, 0.0)), rho=0.0, pair=0.0):
    """pi E[(g.k)_+ q] over contact angles phi in [0, pi) and pairs drawn from the Gaussians,
    each collision resolved from the impulse (Walton's law, written from the mechanics), and
    the standard errors; the mean flow u = grad x (simple shear by default).  rho: the pair's
    spins eta = (xi_1 + xi_2)/2 drawn correlated with the part of G_t = (C1 - C2).t
    independent of G_n (correlation rho), delta = (xi_2 - xi_1)/2 independent.  pair (with
    rho = 0): the two spin fluctuations xi_1, xi_2 drawn as a bivariate Gaussian, variance W
    each and correlation pair."""
    rng = np.random.default_rng(seed)
    phi = rng.uniform(0, np.pi, n)
    k = np.stack([np.cos(phi), np.sin(phi)])
    t = np.stack([-k[1], k[0]])
    L = np.linalg.cholesky(np.asarray(M))
    C1, C2 = L @ rng.standard_normal((2, n)), L @ rng.standard_normal((2, n))
    G = C1 - C2
    Gn, Gt = (G * k).sum(0), (G * t).sum(0)
    S_nn, S_nt = 2 * np.einsum("in,ij,jn->n", k, np.asarray(M), k), 2 * np.einsum("in,ij,jn->n", k, np.asarray(M), t)
    R = Gt - S_nt / S_nn * Gn  # independent of G_n
    eta = math.sqrt(W / 2) * (rho * R / np.sqrt(4 * np.linalg.det(M) / S_nn)
                              + math.sqrt(1 - rho * rho) * rng.standard_normal(n))
    delta = math.sqrt(W / 2) * rng.standard_normal(n)
    w1, w2 = Omega + eta - delta, Omega + eta + delta
    if pair:
        z1, z2 = rng.standard_normal((2, n))
        w1, w2 = Omega + math.sqrt(W) * z1, Omega + math.sqrt(W) * (pair * z1 + math.sqrt(1 - pair * pair) * z2)
    c1, c2 = C1, C2 + np.asarray(grad) @ k  # disk 1 at the origin, disk 2 at k: u(k) = grad k
    g = c1 - c2
    gn, gt = (g * k).sum(0), (g * t).sum(0)
    ut = gt + (w1 + w2) / 2  # contact slip, D = 1
    Pn = -(1 + epsilon) / 2 * gn  # impulse on disk 1 per unit mass: normal restitution
    stick = -K * (1 - B) / (2 * (1 + K)) * ut  # slip after = B slip before
    slide = -min(mu, 1e300) * (1 + epsilon) / 2 * gn * np.sign(ut)
    Pt = np.where(np.abs(stick) <= min(mu, 1e300) * np.abs(Pn), stick, slide)
    P = Pn * k + Pt * t
    dw = 2 * Pt / K  # (D/2) P_t / I, I = K/4
    C1s, C2s, c1s, c2s, w1s, w2s = C1 + P, C2 - P, c1 + P, c2 - P, w1 + dw, w2 + dw
    energy = lambda a, b, x, y: ((a * a).sum(0) + (b * b).sum(0)) / 2 + K / 8 * (x * x + y * y)  # noqa: E731
    q = {"rate": np.ones(n), "torque": w1s + w2s - w1 - w2,
         "spin": (w1s - Omega) ** 2 + (w2s - Omega) ** 2 - (w1 - Omega) ** 2 - (w2 - Omega) ** 2,
         "loss": energy(c1, c2, w1, w2) - energy(c1s, c2s, w1s, w2s)}
    for name, (i, j) in (("xx", (0, 0)), ("xy", (0, 1)), ("yy", (1, 1))):
        q["Q" + name] = C1s[i] * C1s[j] + C2s[i] * C2s[j] - C1[i] * C1[j] - C2[i] * C2[j]
    for name, (i, j) in (("xx", (0, 0)), ("xy", (0, 1)), ("yx", (1, 0)), ("yy", (1, 1))):
        q["P" + name] = k[i] * P[j]
    weight = np.maximum(gn, 0)
    return ({name: np.pi * np.mean(weight * v) for name, v in q.items()},
            {name: np.pi * np.std(weight * v) / math.sqrt(n) for name, v in q.items()})


@pytest.mark.parametrize("law", [dict(epsilon=0.7, mu=math.inf, K=0.5, B=0.0),
                                 dict(epsilon=0.85, mu=0.25, K=0.4, B=0.3),
                                 dict(epsilon=0.5, mu=0.05, K=0.9, B=-0.7)])
def test_collision_integrals_match_a_monte_carlo_of_raw_collisions(law):
    """Every integral of generated/kinetic.py against 4e6 collisions drawn from the anisotropic
    Gaussian and Gaussian spins, a sheared state (T of order gamma D: the mean flow matters),
    within 5 standard errors; each standard error below 1 % of the quantity's scale."""
    M = [[1.3, -0.35], [-0.35, 0.8]]
    W, Omega = 0.9, -0.45
    I = kinetic.integrals(M[0][0], M[0][1], M[1][1], W, Omega, law["epsilon"], law["mu"], law["K"], law["B"])
    mc, se = _raw_collisions(M, W, Omega, **law, n=4_000_000, seed=7)
    for name in mc:
        assert se[name] < 1e-2 * max(abs(mc[name]), abs(mc["rate"])), name
        assert abs(I[name] - mc[name]) < 5 * se[name], (name, I[name], mc[name], se[name])


@pytest.mark.parametrize("law", [dict(mu=math.inf, B=0.0, K=0.5), dict(mu=0.3, B=0.2, K=0.35),
                                 dict(mu=0.0, B=0.0, K=0.5), dict(mu=math.inf, B=1.0, K=0.5)])
def test_the_solution_balances_stress_work_and_dissipation(law):
    """At the steady state the total shear stress's work (T21_total gamma) equals the collisional
    loss n chi I_loss, and the collisional stress is symmetric (zero net torque), to rounding."""
    eps, C = np.array([0.3, 0.8, 0.95]), np.array([0.1, 0.45, 0.75])
    (Mxx, Mxy, Myy, W, Omega), I, nchi, norm = kinetic.solve(eps, C, law["mu"], law["B"], law["K"])
    assert np.all(norm < 1e-12)
    work = nchi * I["Pxy"] - Mxy
    np.testing.assert_allclose(work, nchi * I["loss"], rtol=1e-11)
    np.testing.assert_allclose(I["Pxy"], I["Pyx"], rtol=1e-11)


def test_infinite_friction_is_the_limit_of_large_friction():
    """mu -> inf: Walton's law is the B law (the sliding wedges shrink as 1/mu)."""
    big = roughdisks.evaluate(0.8, [0.2, 0.6], model="kinetic", mu=1e9, B=-0.2).as_dict()
    inf = roughdisks.evaluate(0.8, [0.2, 0.6], model="kinetic", mu=math.inf, B=-0.2).as_dict()
    for name in big:
        np.testing.assert_allclose(big[name], inf[name], rtol=1e-7, err_msg=name)


def test_frictionless_and_perfectly_smooth_disks_agree():
    """mu = 0 and B = 1 are both smooth disks: same stresses and v', no spin outputs."""
    a = roughdisks.evaluate(0.7, [0.1, 0.5], model="kinetic", mu=0.0, B=0.3, K=0.2).as_dict()
    b = roughdisks.evaluate(0.7, [0.1, 0.5], model="kinetic", B=1.0).as_dict()
    for name in a:
        if name in ("w_prime", "Tr_over_Tt", "mean_spin"):
            assert np.isnan(a[name]).all() and np.isnan(b[name]).all()
        else:
            np.testing.assert_allclose(a[name], b[name], rtol=1e-12, err_msg=name)


def _garzo_dufty_viscosity(epsilon, C, chi):
    """Garzo & Dufty's d = 2 Enskog shear viscosity at Navier-Stokes order, Sonine c = 0, the
    steady reference (no -zeta*/2), reduced by eta_0 = sqrt(m T / pi) / (2 D)."""
    nu = chi * (7 - 3 * epsilon) * (1 + epsilon) / 8
    eta_k = (1 - (1 + epsilon) * (1 - 3 * epsilon) * C * chi / 4) / nu
    gamma = 8 / math.pi * C * C * chi * (1 + epsilon)
    return eta_k * (1 + C * chi * (1 + epsilon) / 2) + gamma / 2


@pytest.mark.parametrize("C", [0.05, 0.3, 0.6])
def test_nearly_elastic_smooth_disks_have_the_navier_stokes_viscosity(C):
    """As eps -> 1 the steady shear becomes slow against the collisions (gamma D / sqrt(T) -> 0)
    and the solution's viscosity tends to the Navier-Stokes one: Gass's elastic hard-disk value
    1/chi + 2C + (1 + 8/pi) C^2 chi at eps = 1, Garzo-Dufty's at eps < 1.  The solution is not
    linearised in gamma: its departure is O(1 - eps) (measured 8.6e-5 at eps = 0.9999, C = 0.05),
    so the ratio to Garzo-Dufty is extrapolated to eps = 1 from eps = 0.999 and 0.9999
    (Richardson): 1 to 1e-6 (measured 2.6e-8 at most)."""
    chi = float(kinetic.g0(C))
    gass = 1 / chi + 2 * C + (1 + 8 / math.pi) * C * C * chi
    assert _garzo_dufty_viscosity(1.0, C, chi) == pytest.approx(gass, rel=1e-14)
    ratios = []
    for eps in (0.999, 0.9999):
        r = roughdisks.evaluate(eps, C, model="kinetic", B=1.0)
        T = r.v_prime**2 / 2
        eta = r.T21_star_total * (4 * C / math.pi) * 2 * math.sqrt(math.pi / T)  # eta / eta_0
        ratios.append(eta / _garzo_dufty_viscosity(eps, C, chi))
    assert abs(ratios[1] - 1) < 1e-3
    assert (10 * ratios[1] - ratios[0]) / 9 == pytest.approx(1.0, abs=1e-6)


def test_spin_and_normal_stress_structure_in_shear():
    """In shear the Gaussian is anisotropic (T11 != T22) and the spins lag the vorticity: the
    mean spin is near -gamma/2, the collisional stress positive."""
    r = roughdisks.evaluate(0.8, 0.4, model="kinetic")
    assert r.T11_star_total != pytest.approx(r.T22_star_total, rel=1e-3)
    assert -0.6 < r.mean_spin < -0.4
    assert r.T21_star > 0 and r.T22_star > 0 and r.collision_rate > 0


def test_contact_values_of_the_pair_distribution():
    """Henderson's and SHY's chi: 1 at C -> 0, the SHY form Z = 1 + 2 C chi without cancellation,
    SHY's pole at close packing."""
    C = np.array([1e-12, 0.3, 0.7])
    h = (1 - 7 * C / 16) / (1 - C) ** 2
    np.testing.assert_allclose(kinetic.g0(C, "henderson"), h, rtol=1e-15)
    C0 = math.pi / (2 * math.sqrt(3))
    Z = 1 / (1 - 2 * C[1:] + (2 * C0 - 1) * C[1:] ** 2 / C0**2)
    np.testing.assert_allclose(kinetic.g0(C[1:], "shy"), (Z - 1) / (2 * C[1:]), rtol=1e-13)
    assert kinetic.g0(1e-12, "shy") == pytest.approx(1.0, rel=1e-11)
    assert kinetic.g0(C0 * (1 - 1e-9), "shy") > 1e8


@pytest.mark.parametrize("angle_nodes,wedge_nodes", [(96, 32), (48, 64)])
def test_quadrature_rules_converged(angle_nodes, wedge_nodes):
    """The trapezoidal contact-angle rule (48 nodes) and the wedge rule (32) against rules twice
    as fine, at dense sheared states (measured: 1e-13 of the collision rate or better)."""
    C, eps = np.array([0.05, 0.7, 0.85]), np.array([0.3, 0.95, 0.6])
    for mu, B, K in ((math.inf, 0.0, 0.5), (0.2, 0.3, 0.4), (0.01, -0.9, 0.9)):
        (Mxx, Mxy, Myy, W, Om), ref, _, _ = kinetic.solve(eps, C, mu, B, K)
        fine = kinetic.integrals(Mxx, Mxy, Myy, W, Om, eps, mu, K, B, angle_nodes, wedge_nodes)
        for q in ref:
            np.testing.assert_allclose(ref[q], fine[q], rtol=0, atol=1e-11 * np.abs(ref["rate"]).max(), err_msg=q)


def test_kinetic_api_inputs():
    """Broadcasting, scalars, and one-line errors naming the parameter."""
    r = roughdisks.evaluate([0.6, 0.8], [[0.2], [0.4]], model="kinetic")
    assert r.v_prime.shape == (2, 2) and isinstance(roughdisks.evaluate(0.8, 0.3, model="kinetic").v_prime, np.float64)
    with pytest.raises(ValueError, match=r"concentration must be in \(0, 0.9068996821171089\)"):
        roughdisks.evaluate(0.8, 0.95, model="kinetic")
    with pytest.raises(ValueError, match="g0 must be 'henderson' or 'shy'"):
        roughdisks.evaluate(0.8, 0.3, model="kinetic", g0="carnahan")
    with pytest.raises(ValueError, match="closure must be"):
        roughdisks.evaluate(0.8, 0.3, model="kinetic", closure="sonine7")
    with pytest.raises(ValueError, match="no steady state"):
        roughdisks.evaluate(1.0, 0.3, model="kinetic", B=1.0)
    with pytest.raises(ValueError, match="weighting='flux' is a closure choice of the report's framework"):
        roughdisks.evaluate(0.8, 0.3, model="kinetic", weighting="flux")
    with pytest.raises(ValueError, match="mu must be in"):
        roughdisks.evaluate(0.8, 0.3, model="kinetic", mu=-1)


def test_kinetic_model_in_a_scene_and_at_the_cli(tmp_path, capsys):
    """A scene naming the kinetic model (with a friction coefficient, then with g0) writes what the API gives;
    the CLI prints every output, and refuses a bad g0 in one line with exit 2."""
    import json

    from roughdisks.cli import main
    from roughdisks.scene import SceneError, parse_scene, run

    data = {"scene": {"outputs": ["T21_star", "v_prime"], "model": "kinetic"},
            "material": {"epsilon": [0.7, 0.9], "mu": 0.3},
            "flow": {"concentration": {"start": 0.2, "stop": 0.6, "count": 3}},
            "output": {"dir": str(tmp_path / "out"), "formats": ["json"]}}
    run(parse_scene(data, "test.toml"), progress_bar=False, echo=lambda *a: None)
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    (values,) = doc["models"].values()
    ref = roughdisks.evaluate(np.array([[0.7], [0.9]]), np.array([0.2, 0.4, 0.6]), model="kinetic", mu=0.3)
    np.testing.assert_array_equal(values["values"]["T21_star"], ref.T21_star)
    data["scene"].update(g0="shy")  # the scene's g0= and closure= are evaluate's
    data["output"]["dir"] = str(tmp_path / "shy")
    run(parse_scene(data, "test.toml"), progress_bar=False, echo=lambda *a: None)
    (label, values), = json.loads((tmp_path / "shy" / "results.json").read_text())["models"].items()
    ref = roughdisks.evaluate(np.array([[0.7], [0.9]]), np.array([0.2, 0.4, 0.6]), model="kinetic", mu=0.3, g0="shy")
    np.testing.assert_array_equal(values["values"]["T21_star"], ref.T21_star)
    assert "g0=shy" in label and values["model"] == "kinetic(g0=shy)"
    for key, bad, message in (("g0", 0.5, "scene.g0: expected 'henderson' or 'shy', or a contact value in [1, 1e+06]"),
                              ("g0", "carnahan", "scene.g0: expected"), ("closure", "sonine", "scene.closure")):
        with pytest.raises(SceneError, match=re.escape(message)):
            parse_scene({**data, "scene": {**data["scene"], key: bad}}, "test.toml")
    with pytest.raises(SceneError, match="no such key unless the scene names model"):
        parse_scene({**data, "scene": {**data["scene"], "model": "exact"}}, "test.toml")
    data["scene"]["outputs"] = ["R"]
    with pytest.raises(SceneError, match="outputs the kinetic model has"):
        parse_scene(data, "test.toml")

    assert main(["evaluate", "--model", "kinetic", "--concentration", "0.4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["T21_star_total"] == float(roughdisks.evaluate(0.8, 0.4, model="kinetic").T21_star_total)
    with pytest.raises(SystemExit) as exc:
        main(["evaluate", "--model", "kinetic", "--g0", "carnahan"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "g0 must be 'henderson' or 'shy'" in err


def test_validation_document_quotes_the_kinetic_model_on_the_current_dataset():
    """The kinetic tables of docs/validation.md (as run, with the dense rows at their
    rigid-contact limit, from the larger runs and at the measured temperature), and the
    README's sentence on the model's error, are what the committed dataset and the model give."""
    from pathlib import Path

    from roughdisks import validation, validation_kinetic

    repo = Path(__file__).resolve().parents[1]
    doc = (repo / "docs" / "validation.md").read_text(encoding="utf-8")
    rows = validation.load(repo / "docs" / "validation" / "dem.csv")
    table = doc.split("kinetic model table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of kinetic model table -->", 1)[0]
    assert table == validation_kinetic.kinetic_table(rows)
    meta = json.loads((repo / "docs" / "validation" / "dem.json").read_text(encoding="utf-8"))
    rigid = doc.split("kinetic rigid table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of kinetic rigid table -->")[0]
    assert rigid == validation_kinetic.rigid_table(meta)
    bigger = doc.split("kinetic size table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of kinetic size table -->")[0]
    assert bigger == validation_kinetic.size_table(meta)
    at_temperature = doc.split("kinetic temperature table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of kinetic temperature table -->")[0]
    assert at_temperature == validation_kinetic.temperature_table(rows)
    readme = (repo / "README.md").read_text(encoding="utf-8")
    quoted = readme.split("kinetic error: written", 1)[1].split("-->\n", 1)[1].split("  <!-- end of kinetic error")[0]
    assert quoted == validation_kinetic.readme_summary(meta)


def test_the_measured_temperature_diagnostic_recovers_a_known_loss_factor():
    """Rows made by the model itself run with a loss factor f0 (0.6, 0.8, 1.4; dilute, dense,
    finite mu): run as hot as they are, the model needs f0 again, and every output equals
    theirs (simulation over model 1).  The measured loss is the rows' shear work: given a
    shear work 1.2 times the model's at the same v' (one row), the loss ratio is 1.2 times
    that row's loss over the model's own collisional loss n chi I_loss, which the loss
    integral itself gives (kinetic.solve), and the factor does not move."""
    from roughdisks import kinetic
    from roughdisks import validation_kinetic as vk

    eps, C, mu, B, f0 = (np.array(v) for v in ([0.8, 0.6, 0.95], [0.2, 0.65, 0.5], [math.inf, math.inf, 0.3],
                                               [0.0, 0.1, -0.2], [0.6, 0.8, 1.4]))
    made = roughdisks.evaluate(eps, C, model="kinetic", mu=mu, B=B, dissipation_factor=f0).as_dict()
    rows = [{"epsilon": eps[i], "concentration": C[i], "mu": 1e6 if math.isinf(mu[i]) else mu[i], "B": B[i],
             **{k: float(made[k][i]) for k in ("v_prime",) + vk.AT_TEMPERATURE}} for i in range(3)]
    rows[1]["T21_star_total"] *= 1.2
    at = vk.at_measured_temperature(rows)
    # measured: 1e-15; the secant stops within 1e-10 in v′, at most 2e-10 in f0
    np.testing.assert_allclose(at["factor"], f0, rtol=1e-8)
    *_, I, nchi, _ = kinetic.solve(eps, C, mu, B, 0.5, dissipation=f0)
    own_loss = nchi * I["loss"]  # per unit mass and time, units D = m = gamma = 1: the shear work's units
    np.testing.assert_allclose(at["loss"], [r["T21_star_total"] for r in rows] / own_loss, rtol=1e-8)
    np.testing.assert_allclose(at["loss"][1], 1.2 * f0[1], rtol=1e-8)
    for k in vk.AT_TEMPERATURE:
        np.testing.assert_allclose(at[k], [1.0, 1.2, 1.0] if k == "T21_star_total" else 1.0, rtol=1e-8)
    rows[0]["v_prime"] *= 100  # as hot as no loss factor in range makes it
    with pytest.raises(RuntimeError, match=r"no loss factor in \[0.05, 5\] gives the measured v'"):
        vk.at_measured_temperature(rows)


def test_the_old_name_of_exact_flux_maxwellian_still_works_with_a_warning():
    """exact_kinetic was the report's framework with flux weighting, Maxwellian fluctuations and
    fluctuating spins: renamed exact_flux_maxwellian, the old name gives the same numbers and a
    DeprecationWarning; every listing of models names both run-time models."""
    from roughdisks.models import all_models

    with pytest.warns(DeprecationWarning, match="now 'exact_flux_maxwellian'"):
        old = roughdisks.evaluate(0.8, 0.5, model="exact_kinetic")
    assert old == roughdisks.evaluate(0.8, 0.5, model="exact_flux_maxwellian")
    assert all_models()[-2:] == ("exact_flux_maxwellian", "kinetic")
    with pytest.raises(ValueError, match="exact_flux_maxwellian, kinetic; got 'nope'"):
        roughdisks.evaluate(0.8, 0.5, model="nope")


def test_the_balances_converge_at_the_corners_of_the_input_ranges():
    """Dilute and nearly close-packed, perfectly plastic and nearly elastic, frictionless to
    perfectly rough, tiny and unit inertia: every combination converges (evaluate raises
    RuntimeError otherwise) to a positive, finite state."""
    E, C, M, B, K = (a.ravel() for a in np.meshgrid([0.0, 0.999], [1e-6, 0.9], [1e-8, 0.1, math.inf],
                                                    [-1.0, 0.9999], [1e-8, 1.0], indexing="ij"))
    r = roughdisks.evaluate(E, C, model="kinetic", mu=M, B=B, K=K)
    for name in ("v_prime", "w_prime", "T21_star", "T22_star", "T21_star_total", "T22_star_total", "collision_rate"):
        v = getattr(r, name)
        assert np.all(np.isfinite(v) & (v > 0)), name


@pytest.fixture(scope="module")
def kinetic_table_law(tmp_path_factory):
    """One law's run-time table, built by a batch call in an empty cache folder (once per module)."""
    import os

    from roughdisks import kinetic_table

    folder = tmp_path_factory.mktemp("kinetic-cache")
    old = os.environ.get("ROUGHDISKS_CACHE_DIR")
    os.environ["ROUGHDISKS_CACHE_DIR"] = str(folder)
    kinetic_table.forget()
    law = {"mu": 0.5, "B": 0.1, "K": 0.4}
    rng = np.random.default_rng(3)
    eps = np.concatenate([[0.0, 1.0, 0.5, 0.5, 0.3, 0.7], rng.uniform(0, 1, 194)])
    C = np.concatenate([[0.3, 0.3, 1e-6, kinetic.C_TABLE, 0.88, 0.9], rng.uniform(0, kinetic.C_TABLE, 194)])
    r = roughdisks.evaluate(eps, C, model="kinetic", **law)
    yield law, eps, C, r, folder
    kinetic_table.forget()
    os.environ.pop("ROUGHDISKS_CACHE_DIR") if old is None else os.environ.update(ROUGHDISKS_CACHE_DIR=old)


# the table (evaluated on its patches) against the direct solve, measured at the fixture's
# 200 points (AMD EPYC): relative 5.2e-11 at most for the stresses (at epsilon = 1),
# 2.6e-11 for v', w' and the rate, 3e-14 for Tr/Tt, 6.1e-12 absolute for the mean spin
# (the global series alone: the same, but 2.2e-14 for Tr/Tt); tolerances 10x above
TABLE_TOLERANCE = {"Tr_over_Tt": 3e-13, "mean_spin": 1.2e-10}


@pytest.mark.xdist_group("kinetic_table")  # one worker: the table is built once
def test_a_batch_builds_the_laws_table_and_it_agrees_with_the_direct_solve(kinetic_table_law):
    """A batch of 200 points (>= 64) at one law builds its table: its values, at random points,
    the corners epsilon = 0 and 1, C = 1e-6 and C = 0.85, equal the balances solved point by
    point; above C = 0.85 the points are solved (so equal to rounding)."""
    from roughdisks import kinetic_table

    law, eps, C, r, folder = kinetic_table_law
    assert len(kinetic_table._TABLES) == 1 and list(folder.rglob("*.json"))  # built, and stored on disk
    direct = kinetic.kinetic_outputs(eps, C, law["mu"], law["B"], law["K"])
    for name in kinetic.OUTPUTS:
        tol = TABLE_TOLERANCE.get(name, 6e-10)
        if name == "mean_spin":
            np.testing.assert_allclose(getattr(r, name), direct[name], rtol=0, atol=tol, err_msg=name)
        else:
            np.testing.assert_allclose(getattr(r, name), direct[name], rtol=tol, err_msg=name)
    solved = C > kinetic.C_TABLE
    np.testing.assert_allclose(r.v_prime[solved], direct["v_prime"][solved], rtol=1e-14)


def test_the_tables_patches_evaluate_the_function_tabled():
    """A table built from functions known in closed form (singular just beyond the range, as
    the state is beyond epsilon = 1 and at close packing: the patches crowd there) is
    evaluated, on its patches, to the functions themselves: batch and scalar calls, at random
    points, the corners and the patches' edges.  Measured (AMD EPYC): relative 9.8e-13 at
    most for v', absolute 6.5e-13 for the mean spin (the global series' own error 7.2e-13
    of it, the patches' truncation 5.8e-13, bounded by PATCH_TOLERANCE = 1e-12 per
    direction); tolerance 1e-11."""
    from roughdisks import kinetic_table as kt

    def g(e, C):  # log(v' C) and the mean spin
        return (-0.5 * np.log(1.13 - e) + 0.3 * np.log(0.95 - C) + e * C,
                np.sin(3 * e) * np.cos(2 * C) / (1.2 - e))

    def solve(e, C, *law):
        f, spin = g(e, C)
        return {name: {"v_prime": np.exp(f) / C, "mean_spin": spin}.get(name, np.full(e.shape, np.nan))
                for name in kt.POWERS}

    tab = kt.Table(kt.build(math.inf, 0.0, 0.5, "henderson", solve))
    assert tab.names == ["v_prime", "mean_spin"] and len(tab.patches) > 1
    rng = np.random.default_rng(7)
    e = np.concatenate([rng.uniform(0, 1, 5000), [0, 1, 0, 1], np.repeat([0.5, 0.125, 0.25, 0.9375], 3)])
    C = np.concatenate([rng.uniform(1e-6, kt.C_TABLE, 5000), [1e-6, 1e-6, kt.C_TABLE, kt.C_TABLE],
                        np.tile([0.2125, 0.425, kt.C_TABLE / 2], 4)])
    f, spin = g(e, C)
    got = tab.values(e, C)
    np.testing.assert_allclose(got["v_prime"], np.exp(f) / C, rtol=1e-11)
    np.testing.assert_allclose(got["mean_spin"], spin, rtol=0, atol=1e-11)
    for i in (0, 5000, 5001, 5002, 5003, 5004, 5010):
        one = tab.values(float(e[i]), float(C[i]))
        assert one["v_prime"] == pytest.approx(got["v_prime"][i], rel=1e-14)
        assert one["mean_spin"] == pytest.approx(got["mean_spin"][i], rel=0, abs=1e-14)


@pytest.mark.xdist_group("kinetic_table")  # one worker: the table is built once
def test_a_scalar_call_reads_the_table_and_a_malformed_stored_table_is_a_miss(kinetic_table_law, tmp_path,
                                                                               monkeypatch):
    """A scalar call at a law with a table takes it (the same value as the batch's to rounding);
    a table entry on disk that is not a table of the right shape is not read (built again).
    (The malformed entry goes to a cache folder of this test's: the module's table stays good
    for the tests after it.)"""
    from roughdisks import kinetic_table
    from roughdisks.derivation import cache

    law, eps, C, r, _ = kinetic_table_law
    one = roughdisks.evaluate(float(eps[10]), float(C[10]), model="kinetic", **law)
    assert one.T21_star_total == pytest.approx(r.T21_star_total[10], rel=1e-13)
    key = kinetic_table._key(law["mu"], law["B"], law["K"], "henderson")
    for junk in ('{"v_prime": [[1, 2], [3, 4]]}', '{"nope": 1}', "[1, 2]", '{"v_prime": [[NaN]]}'):
        assert kinetic_table._well_formed(junk) is None
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(tmp_path))
    cache.store("run_time_table", key, '{"v_prime": [[1, 2], [3, 4]]}')
    kinetic_table.forget()
    assert kinetic_table.table(law["mu"], law["B"], law["K"], "henderson", make=False) is None
    kinetic_table.forget()  # (nothing of this folder's kept for the tests after it)


@pytest.mark.xdist_group("kinetic_table")  # one worker: the table is built once
def test_derivatives_of_the_kinetic_stresses_and_dimensional_totals(kinetic_table_law):
    """dT*/dC and dT*/deps from the table's series against Richardson-extrapolated central
    differences of the solved balances (relative steps 2e-4 and 1e-4: their own error about
    1e-9); above C = 0.85 the derivatives are central differences of step 1e-5 themselves.
    Measured difference 1.1e-8 at most (at C = 0.88: the rounding of the step-1e-5
    differences), 5e-10 elsewhere; tolerance 1.2e-7.  stresses() gives the kinetic
    model's totals in N/m, rho_s d C D^2 gamma^2 T*_total."""
    law = kinetic_table_law[0]
    eps, C = np.array([0.3, 0.8, 0.95, 0.6]), np.array([0.2, 0.6, 0.05, 0.88])
    d = roughdisks.derivatives(eps, C, model="kinetic", **law)

    # every perturbed point in one solve: x in (C, eps), steps 2e-4 and 1e-4, each side
    steps = [(x, h, side) for x in ("concentration", "epsilon") for h in (2e-4, 1e-4) for side in (-1, 1)]
    E = np.concatenate([eps * (1 + side * h) if x == "epsilon" else eps for x, h, side in steps])
    CC = np.concatenate([C * (1 + side * h) if x == "concentration" else C for x, h, side in steps])
    solved = kinetic.kinetic_outputs(E, CC, law["mu"], law["B"], law["K"])
    at = {key: {n: solved[n][i * 4:(i + 1) * 4] for n in ("T21_star", "T22_star")} for i, key in enumerate(steps)}
    for x in ("concentration", "epsilon"):
        base = C if x == "concentration" else eps
        central = {h: {n: (at[(x, h, 1)][n] - at[(x, h, -1)][n]) / (2 * h * base) for n in ("T21_star", "T22_star")}
                   for h in (2e-4, 1e-4)}
        for n in ("T21_star", "T22_star"):
            ref = (4 * central[1e-4][n] - central[2e-4][n]) / 3
            np.testing.assert_allclose(getattr(d, f"d{n}_d{x}"), ref, rtol=1.2e-7, err_msg=f"{n} {x}")
    s = roughdisks.stresses(0.5, 0.2, 917.0, 1e-3, 0.8, 0.4, model="kinetic", **law)
    r = roughdisks.evaluate(0.8, 0.4, model="kinetic", **law)
    scale = 917.0 * 0.2 * 0.4 * 0.5**2 * 1e-6
    assert s.T21_total == pytest.approx(scale * r.T21_star_total, rel=1e-15)
    assert s.T11_total == pytest.approx(scale * r.T11_star_total, rel=1e-15)
    assert roughdisks.stresses(0.5, 0.2, 917.0, 1e-3, 0.8, 0.4).T21_total is None


def test_a_given_contact_value_enters_only_through_n_chi():
    """g0 as a number (a measured contact value): the balances and stresses of eq 36's scaling
    hold n and chi only as their product n chi, so (C, chi) and (C/2, 2 chi) give one state
    (measured 8.9e-16 relative; tolerance 1e-11), and chi = Henderson's value is g0="henderson"."""
    C = np.array([0.3, 0.6])
    chi = kinetic.g0(C)
    a = roughdisks.evaluate(0.8, C, model="kinetic", g0=1.5 * chi, mu=0.4)
    b = roughdisks.evaluate(0.8, C / 2, model="kinetic", g0=3.0 * chi, mu=0.4)
    for name in ("T21_star", "T22_star", "T11_star_total", "v_prime", "w_prime", "Tr_over_Tt", "collision_rate"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-11)
    named = kinetic.kinetic_outputs(0.8, C, 0.4, 0.0, 0.5, "henderson")
    np.testing.assert_allclose(roughdisks.evaluate(0.8, C, model="kinetic", g0=chi, mu=0.4).T21_star,
                               named["T21_star"], rtol=1e-12)
    assert a.T21_star[1] > named["T21_star"][1]


@pytest.mark.parametrize("g0, message", [(0.5, "g0 must be in [1, 1000000]"), ("carnahan", "g0 must be 'henderson'"),
                                         (np.ones(3) * 2, "must broadcast together")])
def test_a_bad_contact_value_is_refused_in_one_line(g0, message):
    with pytest.raises(ValueError) as info:
        roughdisks.evaluate(0.8, [0.3, 0.6], model="kinetic", g0=g0)
    assert message in str(info.value) and "\n" not in str(info.value)


def test_the_outputs_are_the_result_s_fields_in_order():
    """KineticResult is built positionally from OUTPUTS on the scalar path."""
    assert kinetic.OUTPUTS == tuple(kinetic.KineticResult.__dataclass_fields__)


def test_a_dissipation_factor_scales_the_loss_the_shear_work_balances():
    """dissipation_factor f (a measured correlation): at the steady state the total shear
    stress's work equals f n chi I_loss (measured 4.4e-16 relative; tolerance 1e-11); f < 1
    makes the flow hotter and its stresses larger; f = 1 is Enskog's, bit for bit."""
    eps, C, f = np.array([0.6, 0.9]), np.array([0.3, 0.65]), np.array([0.7, 0.85])
    (Mxx, Mxy, Myy, W, Omega), I, nchi, norm = kinetic.solve(eps, C, 0.5, 0.0, 0.5, dissipation=f)
    assert np.all(norm < 1e-12)
    np.testing.assert_allclose(nchi * I["Pxy"] - Mxy, f * nchi * I["loss"], rtol=1e-11)
    low = roughdisks.evaluate(eps, C, model="kinetic", mu=0.5, dissipation_factor=f)
    base = roughdisks.evaluate(eps, C, model="kinetic", mu=0.5, dissipation_factor=np.ones(2))
    assert np.all(low.v_prime > base.v_prime) and np.all(low.T21_star > base.T21_star)
    np.testing.assert_array_equal(base.T21_star, kinetic.kinetic_outputs(eps, C, 0.5)["T21_star"])
    with pytest.raises(ValueError, match="dissipation_factor must be in"):
        roughdisks.evaluate(0.8, 0.5, model="kinetic", dissipation_factor=0.0)
    with pytest.raises(ValueError, match="dissipation_factor is the kinetic model's"):
        roughdisks.evaluate(0.8, 0.5, model="exact", dissipation_factor=0.9)


def test_the_cli_takes_a_contact_value_and_a_dissipation_factor():
    import json
    import subprocess
    import sys

    run = lambda *a: subprocess.run([sys.executable, "-m", "roughdisks.cli", "evaluate", "--model", "kinetic",  # noqa: E731
                                     "--epsilon", "0.8", "--concentration", "0.3", *a], capture_output=True, text=True)
    done = run("--g0", "2.5", "--dissipation-factor", "0.9", "--json")
    assert done.returncode == 0, done.stderr
    printed = json.loads(done.stdout)
    direct = roughdisks.evaluate(0.8, 0.3, model="kinetic", g0=2.5, dissipation_factor=0.9)
    assert printed["g0"] == 2.5 and printed["dissipation_factor"] == 0.9
    assert printed["T21_star"] == pytest.approx(float(direct.T21_star), rel=1e-12)
    bad = run("--dissipation-factor", "-1")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "dissipation_factor must be in" in bad.stderr


def test_collision_integrals_for_a_general_gradient_match_a_monte_carlo():
    """The same Monte Carlo for a gradient with compression, strain off the axes and vorticity
    unlike simple shear's (the derivation's mean relative velocity -L k and G = g + L k)."""
    grad = ((-0.4, 0.7), (-0.3, -0.8))
    M = [[1.1, 0.25], [0.25, 0.9]]
    W, Omega = 1.2, -0.5
    law = dict(epsilon=0.8, mu=0.3, K=0.5, B=0.0)
    I = kinetic.integrals(M[0][0], M[0][1], M[1][1], W, Omega, law["epsilon"], law["mu"], law["K"], law["B"],
                          L=(grad[0][0], grad[0][1], grad[1][0], grad[1][1]))
    mc, se = _raw_collisions(M, W, Omega, **law, n=4_000_000, seed=11, grad=grad)
    for name in mc:
        assert se[name] < 1e-2 * max(abs(mc[name]), abs(mc["rate"])), name
        assert abs(I[name] - mc[name]) < 5 * se[name], (name, I[name], mc[name], se[name])


@pytest.mark.parametrize("rho", [-0.45, 0.3])
def test_collision_integrals_with_correlated_spins_match_a_monte_carlo(rho):
    """spin_velocity_correlation: the same Monte Carlo with the pair's spins drawn correlated
    with its tangential velocity (given the normal one), at finite friction and B != 0 in a
    general gradient; against rho = 0 the integrals move by many standard errors."""
    grad = ((-0.2, 0.9), (-0.1, 0.1))
    M = [[1.2, -0.3], [-0.3, 0.8]]
    W, Omega = 1.1, -0.4
    law = dict(epsilon=0.8, mu=0.4, K=0.5, B=0.3)
    L = (grad[0][0], grad[0][1], grad[1][0], grad[1][1])
    I = kinetic.integrals(M[0][0], M[0][1], M[1][1], W, Omega, *law.values(), L=L, rho_spin=rho)
    I0 = kinetic.integrals(M[0][0], M[0][1], M[1][1], W, Omega, *law.values(), L=L)
    mc, se = _raw_collisions(M, W, Omega, **law, n=4_000_000, seed=13, grad=grad, rho=rho)
    for name in mc:
        assert se[name] < 1e-2 * max(abs(mc[name]), abs(mc["rate"])), name
        assert abs(I[name] - mc[name]) < 5 * se[name], (name, I[name], mc[name], se[name])
    assert max(abs(I0[q] - mc[q]) / se[q] for q in ("spin", "torque", "loss")) > 20


def test_a_spin_velocity_correlation_is_an_input_of_the_kinetic_model_only():
    """rho = 0 is the standard closure (the table's values); a negative rho (spins that cancel
    part of the slip, as measured in dense flow) raises Tr/Tt; NaN gives NaN; out of (-1, 1) is refused,
    and so is rho for another model; the CLI takes it."""
    base = roughdisks.evaluate([0.8, 0.6], 0.6, model="kinetic", mu=0.5)
    zero = roughdisks.evaluate([0.8, 0.6], 0.6, model="kinetic", mu=0.5, spin_velocity_correlation=np.zeros(2))
    low = roughdisks.evaluate([0.8, 0.6], 0.6, model="kinetic", mu=0.5, spin_velocity_correlation=-0.3)
    np.testing.assert_allclose(zero.T21_star, base.T21_star, rtol=1e-10)
    assert np.all(low.Tr_over_Tt > 1.05 * base.Tr_over_Tt)
    assert np.isnan(roughdisks.evaluate(0.8, 0.5, model="kinetic", spin_velocity_correlation=np.nan).T21_star)
    printed = _a_measured_input_of_the_kinetic_model_only("spin_velocity_correlation", r"\(-1, 1\)", (1.0, -1.0),
                                                         "exact", -0.3, 1.5)
    assert printed["Tr_over_Tt"] == pytest.approx(float(roughdisks.evaluate(
        0.8, 0.6, model="kinetic", spin_velocity_correlation=-0.3).Tr_over_Tt), rel=1e-12)


def _a_measured_input_of_the_kinetic_model_only(name, valid, bad, other_model, value, bad_value) -> dict:
    """``name`` refused outside ``valid`` (each of ``bad``) and for ``other_model``; the CLI takes
    ``value`` (printed back in --json: returned) and refuses ``bad_value`` in one line."""
    for b in bad:
        with pytest.raises(ValueError, match=f"{name} must be in {valid}"):
            roughdisks.evaluate(0.8, 0.5, model="kinetic", **{name: b})
    with pytest.raises(ValueError, match=f"{name} is the kinetic model's"):
        roughdisks.evaluate(0.8, 0.5, model=other_model, **{name: -0.2})
    flag = "--" + name.replace("_", "-")
    run = lambda *a: cli("evaluate", "--model", "kinetic", "--epsilon", "0.8", "--concentration", "0.6",  # noqa: E731
                         "--json", *a)
    printed = json.loads(run(flag, str(value)).stdout)
    assert printed[name] == value
    one_line_error(run(flag, str(bad_value)), f"{name} must be in")
    return printed


def test_partners_spin_correlation_is_the_steady_spin_energy_of_raw_collisions():
    """spin_pair_correlation r: at the state the model gives for r (its M, Omega and w_prime),
    1e6 raw collisions with the partners' spins drawn correlated r, variance w'^2 each, leave
    the spin energy in balance and every integral that of the solved state, within five
    standard errors, at finite friction and B != 0; drawn independent at that w'^2, the spin
    energy is many standard errors from balance."""
    eps, C, law, r = 0.75, 0.6, dict(mu=0.4, B=0.2, K=0.45), -0.3
    (Mxx, Mxy, Myy, W, Omega), I, _, norm = kinetic.solve(np.array([eps]), np.array([C]), **law)
    assert norm[0] < 1e-12
    w2 = float(roughdisks.evaluate(eps, C, model="kinetic", spin_pair_correlation=r, **law).w_prime) ** 2
    M = [[Mxx[0], Mxy[0]], [Mxy[0], Myy[0]]]
    mc, se = _raw_collisions(M, w2, Omega[0], eps, n=1_000_000, seed=17, pair=r, **law)
    assert abs(mc["spin"]) < 5 * se["spin"] and se["spin"] < 1e-2 * abs(mc["loss"])
    for name in ("rate", "torque", "loss", "Qxx", "Qxy", "Qyy", "Pxy", "Pyy"):
        assert abs(I[name][0] - mc[name]) < 5 * se[name], (name, I[name][0], mc[name], se[name])
    independent, se0 = _raw_collisions(M, w2, Omega[0], eps, n=1_000_000, seed=17, **law)
    assert abs(independent["spin"]) > 20 * se0["spin"]


def test_a_spin_pair_correlation_is_an_input_of_the_kinetic_model_only():
    """spin_pair_correlation broadcasts with the rest and leaves every output but w_prime and
    Tr_over_Tt as they are; NaN gives NaN (every output, as NaN in any input does); outside
    (-1, 1] it is refused, and so it is for another model, at the API and the CLI (one line)."""
    base = roughdisks.evaluate([0.8, 0.6], 0.6, model="kinetic", mu=0.5)
    paired = roughdisks.evaluate([0.8, 0.6], 0.6, model="kinetic", mu=0.5, spin_pair_correlation=[[-0.3], [np.nan]])
    assert paired.T21_star.shape == (2, 2)
    np.testing.assert_array_equal(paired.T22_star_total[0], base.T22_star_total)
    assert np.all(paired.Tr_over_Tt[0] > 1.3 * base.Tr_over_Tt)
    assert all(np.all(np.isnan(v[1])) for v in paired.as_dict().values())
    _a_measured_input_of_the_kinetic_model_only("spin_pair_correlation", r"\(-1, 1\]", (-1.0, 1.5), "paper", -0.25, -1)
