"""Walton's collision law, collision by collision (groundwork for finite friction, issue 10)."""

import numpy as np
import pytest

from roughdisks.references import collision_map, walton_map

rng = np.random.default_rng(11)
N = 20000
VAN = rng.uniform(0, 2, N)
VAP = rng.normal(0, 1.5, N)
WA, WB = rng.normal(0, 2, N), rng.normal(0, 2, N)


def energy(vAN, vAP, vBN, vBP, wA, wB, K):
    """Kinetic energy per m (D = 1): translational of both disks and rotational, I/m = K/4."""
    return 0.5 * (vAN**2 + vAP**2 + vBN**2 + vBP**2) + 0.5 * K / 4 * (wA**2 + wB**2)


@pytest.mark.parametrize("K,eps,B", [(0.5, 0.8, 0.0), (0.2, 0.3, -0.6), (1.0, 1.0, 0.9)])
def test_infinite_friction_is_the_constant_roughness_law_of_A1a_f(K, eps, B):
    got = walton_map(VAN, VAP, WA, WB, K, eps, B, np.inf)[:6]
    ref = collision_map(VAN, VAP, 0 * VAN, 0 * VAN, WA, WB, K, eps, B)
    for a, b in zip(got, ref):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)  # measured 7.1e-15 absolute on AMD EPYC


@pytest.mark.parametrize("K,eps,B,mu", [(0.5, 0.8, 0.0, 0.3), (0.2, 0.0, -1.0, 0.05), (1.0, 1.0, 0.5, 2.0),
                                        (0.5, 0.6, 1.0, 0.5), (0.5, 0.9, 0.0, 0.0)])
def test_energy_never_increases_and_the_law_holds_collision_by_collision(K, eps, B, mu):
    vAN, vAP, vBN, vBP, wA, wB, stick = walton_map(VAN, VAP, WA, WB, K, eps, B, mu)
    before = energy(VAN, VAP, 0, 0, WA, WB, K)
    after = energy(vAN, vAP, vBN, vBP, wA, wB, K)
    assert np.all(after <= before * (1 + 1e-12) + 1e-12)
    Jn, Jt = vBN, vBP
    slide = ~stick
    np.testing.assert_allclose(np.abs(Jt[slide]), mu * np.abs(Jn[slide]), rtol=1e-12, atol=1e-15)  # measured 0
    g_before = VAP + (WA + WB) / 2
    g_after = (vAP - vBP) + (wA + wB) / 2
    # measured 1.3e-15 absolute on AMD EPYC
    np.testing.assert_allclose(g_after[stick], B * g_before[stick], rtol=1e-10, atol=1e-12)
    assert stick.any() or mu == 0.0
