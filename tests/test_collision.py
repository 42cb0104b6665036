"""Step 1: the binary collision (A1a-f) against the report's printed solution
and against physics computed independently with 2-D vectors."""

import numpy as np
import pytest
import sympy as sp

from roughdisks.derivation import collision
from roughdisks.derivation.symbols import (
    B, D, K, V_AN, V_AN_s, V_AP, V_AP_s, V_BN, V_BN_s, V_BP, V_BP_s, epsilon, omega_A, omega_A_s,
    omega_B, omega_B_s,
)

SOL = collision.solve_collision()
half = sp.Rational(1, 2)


def test_reduces_to_A2a_f_for_uniform_disk_and_no_slip():
    k = K
    # A2a-f as printed (with the report's 8 -> K), valid for B = 0
    A2 = {
        V_AN_s: ((1 - epsilon) * V_AN + (1 + epsilon) * V_BN) / 2,
        V_BN_s: ((1 + epsilon) * V_AN + (1 - epsilon) * V_BN) / 2,
        V_AP_s: ((k + 2) * V_AP + k * V_BP - D * k * (omega_A + omega_B) / 2) / (2 * (1 + k)),
        V_BP_s: (k * V_AP + (k + 2) * V_BP + D * k * (omega_A + omega_B) / 2) / (2 * (1 + k)),
        omega_A_s: ((1 + 2 * k) * omega_A - omega_B - 2 * (V_AP - V_BP) / D) / (2 * (1 + k)),
        omega_B_s: (-omega_A + (1 + 2 * k) * omega_B - 2 * (V_AP - V_BP) / D) / (2 * (1 + k)),
    }
    for u, printed in A2.items():
        assert sp.simplify(SOL[u].subs(B, 0) - printed) == 0, u
        # and for the uniform disk
        assert sp.simplify((SOL[u] - printed).subs({B: 0, K: half})) == 0, u


def test_A3_A5_and_eq22_with_B_at_rest():
    s = {u: sp.expand(e.subs({B: 0, K: half, V_BN: 0, V_BP: 0})) for u, e in SOL.items()}
    assert sp.simplify(s[V_BN_s] - (1 + epsilon) / 2 * V_AN) == 0  # A5c
    assert sp.simplify(s[V_AN_s] - (1 - epsilon) / 2 * V_AN) == 0  # A5a
    assert sp.simplify(s[V_BP_s] - (V_AP + D / 2 * (omega_A + omega_B)) / 6) == 0  # A5d
    assert sp.simplify(s[omega_B_s] - (-omega_A + 2 * omega_B - 2 * V_AP / D) / 3) == 0  # A3f
    # eq 22 and A5b, A5e: mean spins omega = -gamma/2, A4a-b velocities
    g, v, th, al = sp.symbols("gamma v theta alpha", positive=True)
    mean = {omega_A: -g / 2, omega_B: -g / 2,
            V_AP: D * g * sp.sin(th) ** 2 + sp.sqrt(2) * v * sp.sin(al)}
    eq22 = (-D * g * sp.cos(2 * th) / 2 + sp.sqrt(2) * v * sp.sin(al)) / 6
    assert sp.simplify(s[V_BP_s].subs(mean) - eq22) == 0
    A5b = D * g * (5 * sp.sin(th) ** 2 + half) / 6 + 5 * sp.sqrt(2) * v * sp.sin(al) / 6
    assert sp.simplify(s[V_AP_s].subs(mean) - A5b) == 0
    A5e = -g / 3 * (half + 2 * sp.sin(th) ** 2) - 2 * sp.sqrt(2) / 3 * (v / D) * sp.sin(al)
    assert sp.simplify(s[omega_A_s].subs(mean) - A5e) == 0
    assert sp.simplify(s[omega_B_s].subs(mean) - A5e) == 0


def _numeric_map():
    args = (V_AN, V_AP, V_BN, V_BP, omega_A, omega_B, D, K, epsilon, B)
    return {u: sp.lambdify(args, e, "numpy") for u, e in SOL.items()}


MAP = _numeric_map()


def _post(state, Dv, Kv, eps, Bv):
    vals = (state["VAN"], state["VAP"], state["VBN"], state["VBP"], state["wA"], state["wB"], Dv, Kv, eps, Bv)
    return {str(u): MAP[u](*vals) for u in SOL}


def _random_states(rng, n):
    return {k: rng.normal(size=n) for k in ("VAN", "VAP", "VBN", "VBP", "wA", "wB")}


def _invariants(theta, VAN, VAP, VBN, VBP, wA, wB, Dv, Kv):
    """Momentum, angular momenta about the contact point, kinetic energy (m = 1),
    from 2-D vectors: A sits at D(cos, sin) from B, N points from A to B."""
    N = np.stack([-np.cos(theta), -np.sin(theta)])
    P = np.stack([np.sin(theta), -np.cos(theta)])
    VA = VAN * N + VAP * P
    VB = VBN * N + VBP * P
    I = Kv * (Dv / 2) ** 2
    rA = -Dv / 2 * N  # A's centre relative to the contact point
    rB = Dv / 2 * N

    def cross(r, vel):
        return r[0] * vel[1] - r[1] * vel[0]

    return {
        "p": VA + VB,
        "LA": I * wA + cross(rA, VA),
        "LB": I * wB + cross(rB, VB),
        "E": 0.5 * ((VA**2).sum(0) + (VB**2).sum(0)) + 0.5 * I * (wA**2 + wB**2),
    }


@pytest.mark.parametrize("Kv,Bv", [(0.5, 0.0), (0.5, 1.0), (0.5, -1.0), (0.4, 0.3), (2 / 3, -0.7)])
def test_conservation_laws_for_general_K_and_B(Kv, Bv):
    rng = np.random.default_rng(1)
    n, Dv = 500, 1.7
    pre = _random_states(rng, n)
    theta = rng.uniform(0, np.pi, n)
    eps = rng.uniform(0, 1, n)
    post = _post(pre, Dv, Kv, eps, Bv)
    a = _invariants(theta, pre["VAN"], pre["VAP"], pre["VBN"], pre["VBP"], pre["wA"], pre["wB"], Dv, Kv)
    b = _invariants(theta, post["V_AN_s"], post["V_AP_s"], post["V_BN_s"], post["V_BP_s"],
                    post["omega_A_s"], post["omega_B_s"], Dv, Kv)
    np.testing.assert_allclose(b["p"], a["p"], rtol=0, atol=1e-12)  # measured 8.9e-16 on AMD EPYC
    np.testing.assert_allclose(b["LA"], a["LA"], rtol=0, atol=1e-12)  # measured 8.9e-16 on AMD EPYC
    np.testing.assert_allclose(b["LB"], a["LB"], rtol=0, atol=1e-12)  # measured 8.9e-16 on AMD EPYC
    loss = a["E"] - b["E"]
    assert (loss >= -1e-12).all()
    # restitution and tangential closure hold as stated
    # measured 4.4e-16 on AMD EPYC
    np.testing.assert_allclose(post["V_BN_s"] - post["V_AN_s"], eps * (pre["VAN"] - pre["VBN"]), atol=1e-12)
    slip = lambda vap, vbp, wa, wb: vap - vbp + Dv / 2 * (wa + wb)
    np.testing.assert_allclose(  # measured 1.8e-15 on AMD EPYC
        slip(post["V_AP_s"], post["V_BP_s"], post["omega_A_s"], post["omega_B_s"]),
        Bv * slip(pre["VAP"], pre["VBP"], pre["wA"], pre["wB"]), atol=1e-12)


def _energy_loss_symbolic():
    def ke(VAN_, VAP_, VBN_, VBP_, wA_, wB_):
        return (VAN_**2 + VAP_**2 + VBN_**2 + VBP_**2) / 2 + K * (D / 2) ** 2 * (wA_**2 + wB_**2) / 2

    return sp.expand(ke(V_AN, V_AP, V_BN, V_BP, omega_A, omega_B)
                     - ke(*(SOL[u] for u in collision.UNKNOWNS)))


def test_energy_loss_vanishes_for_elastic_smooth_and_elastic_reversing():
    loss = _energy_loss_symbolic()
    for b in (1, -1):
        assert sp.simplify(loss.subs({epsilon: 1, B: b})) == 0


def test_energy_loss_is_a_nonnegative_quadratic_form():
    # loss = a (1 - eps^2) (V_AN - V_BN)^2 + b (1 - B^2) g^2 with a, b > 0
    loss = _energy_loss_symbolic()
    g = collision.contact_slip(V_AP, V_BP, omega_A, omega_B)
    a, b = sp.symbols("a b")
    resid = sp.expand(loss - a * (1 - epsilon**2) * (V_AN - V_BN) ** 2 - b * (1 - B**2) * g**2)
    coeffs = sp.Poly(resid, V_AN, V_BN, V_AP, V_BP, omega_A, omega_B).coeffs()
    sol = sp.solve(coeffs, [a, b], dict=True)
    assert len(sol) == 1
    assert sp.simplify(sol[0][a] - sp.Rational(1, 4)) == 0
    assert sp.simplify(sol[0][b] - K / (4 * (1 + K))) == 0
