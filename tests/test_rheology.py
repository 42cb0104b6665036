"""roughdisks.rheology: the kinetic model's stress for any 2-D velocity gradient.

References: the kinetic model's simple-shear totals (the same balances, assembled
by another path), the symmetries every isotropic constitutive law has (rotation,
homogeneity), and the isotropic Maxwellian's pressure and smooth-disk dissipation
rate (KINETIC facts: p = n T (1 + (1 + eps) C chi), Gamma = sqrt(pi) n^2 chi D
(1 - eps^2) T^(3/2) / m^(1/2)), which fix the state at L = 0 with a supply.
"""

import math
import subprocess
import sys

import numpy as np
import pytest

import roughdisks
from roughdisks import kinetic, rheology

ICE = {"diameter": 50.0, "thickness": 1.5, "density": 917.0}
RATE = 2e-5  # 1/s, a sea-ice shear rate


def _rotation(theta):
    return np.array([[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]])


def test_simple_shear_is_the_kinetic_model_s_totals():
    """sigma_xy = T21_total, sigma_xx = -T11_total, sigma_yy = -T22_total times rho h C D^2 gamma^2;
    eta = sigma_xy / gamma; v' = v'* D gamma (largest difference measured: 3.3e-16 relative)."""
    C, eps = np.array([0.2, 0.5, 0.7]), 0.8
    L = np.zeros((3, 2, 2))
    L[:, 0, 1] = RATE
    r = rheology(L, C, epsilon=eps, mu=0.4, B=0.0, K=0.5, **ICE)
    o = kinetic.kinetic_outputs(eps, C, 0.4, 0.0, 0.5)
    scale = ICE["density"] * ICE["thickness"] * C * ICE["diameter"] ** 2 * RATE**2
    np.testing.assert_allclose(r.stress[:, 0, 1] / scale, o["T21_star_total"], rtol=1e-12)
    np.testing.assert_allclose(r.stress[:, 1, 0] / scale, o["T21_star_total"], rtol=1e-12)
    np.testing.assert_allclose(-r.stress[:, 0, 0] / scale, o["T11_star_total"], rtol=1e-12)
    np.testing.assert_allclose(-r.stress[:, 1, 1] / scale, o["T22_star_total"], rtol=1e-12)
    np.testing.assert_allclose(r.shear_viscosity, o["T21_star_total"] * scale / RATE, rtol=1e-12)
    np.testing.assert_allclose(r.fluctuation_velocity, o["v_prime"] * ICE["diameter"] * RATE, rtol=1e-12)
    np.testing.assert_allclose(r.temperature, r.fluctuation_velocity**2 / 2, rtol=1e-14)
    np.testing.assert_allclose(r.mean_spin, o["mean_spin"] * RATE, rtol=1e-12)
    assert np.isnan(r.bulk_viscosity).all()  # tr D = 0


@pytest.mark.parametrize("L", [[[0.0, 1.0], [0.0, 0.0]], [[0.3, 0.8], [-0.4, -0.6]], [[-0.5, 0.2], [0.1, -0.3]]])
def test_rotating_the_flow_rotates_the_stress(L):
    """sigma(Q L Q^T) = Q sigma(L) Q^T: the trapezoidal contact-angle rule is not rotation
    invariant, so this holds to its accuracy (measured 3.3e-14 of |sigma|; tolerance 1e-12)."""
    L = np.array(L) * RATE
    Q = [_rotation(t) for t in (0.3, 1.1, 2.5)]
    r = rheology(np.stack([L] + [q @ L @ q.T for q in Q]), 0.55, epsilon=0.7, **ICE)
    big = np.abs(r.stress[0]).max()
    for j, q in enumerate(Q, 1):
        np.testing.assert_allclose(r.stress[j], q @ r.stress[0] @ q.T, rtol=0, atol=1e-12 * big)
        assert r.pressure[j] == pytest.approx(r.pressure[0], rel=1e-12)


def test_without_a_supply_the_stress_is_quadratic_in_the_gradient():
    """sigma(lambda L) = lambda^2 sigma(L) (measured 3.4e-16 relative; tolerance 1e-12)."""
    L = np.array([[0.3, 0.8], [-0.4, -0.6]]) * RATE
    lam = np.array([1.0, 3.7, 1e-3])
    r = rheology(L * lam[:, None, None], 0.4, epsilon=0.8, **ICE)
    for j in (1, 2):
        np.testing.assert_allclose(r.stress[j], lam[j] ** 2 * r.stress[0], rtol=1e-12)
        assert r.shear_viscosity[j] == pytest.approx(lam[j] * r.shear_viscosity[0], rel=1e-12)


def test_pure_shear_and_compression_are_coaxial_with_the_expected_signs():
    """Pure shear (compression along y): no shear stress, both normal stresses compressive, the
    compressed direction more so.  Isotropic compression: an isotropic compressive stress,
    more compressive than the pressure at its temperature (a positive bulk viscosity)."""
    r = rheology(np.array([np.diag([RATE, -RATE]), np.diag([-RATE, -RATE])]), 0.5, epsilon=0.8, **ICE)
    (sxx, sxy), (syx, syy) = r.stress[0]
    big = abs(syy)
    assert abs(sxy) < 1e-13 * big and abs(syx) < 1e-13 * big
    assert syy < sxx < 0
    assert r.shear_viscosity[0] > 0
    c = r.stress[1]
    assert abs(c[0, 1]) < 1e-13 * abs(c[0, 0]) and c[0, 0] == pytest.approx(c[1, 1], rel=1e-12)
    assert c[0, 0] < -r.pressure[1] < 0
    assert r.bulk_viscosity[1] > 0


def test_flows_that_do_not_compress_are_at_rest():
    """Expansion, rigid rotation and L = 0 with no supply: zero stress, not an error."""
    L = np.array([np.diag([RATE, RATE]), [[0, -RATE], [RATE, 0]], np.zeros((2, 2)), np.diag([RATE, 0])])
    r = rheology(L, 0.5, epsilon=0.8, **ICE)
    assert (r.stress == 0).all() and (r.pressure == 0).all() and (r.fluctuation_velocity == 0).all()
    assert r.mean_spin[1] == RATE  # the floes turn with the flow
    assert r.shear_viscosity[3] == 0 and r.bulk_viscosity[0] == 0


def test_a_supply_at_rest_gives_the_pressure_of_its_temperature():
    """L = 0, smooth disks (mu = 0): the state is an isotropic Maxwellian whose dissipation
    sqrt(pi) n chi D (1 - eps^2) T^(3/2) per unit mass (T the temperature per unit mass)
    equals the supply q; the stress is -n T (1 + (1 + eps) C chi) (measured 7e-16 relative;
    tolerance 1e-11)."""
    C, eps, q = 0.4, 0.7, 2e-7  # W/kg
    r = rheology(np.zeros((2, 2)), C, epsilon=eps, mu=0.0, fluctuation_source=q, **ICE)
    D = ICE["diameter"]
    n, chi = 4 * C / (math.pi * D * D), float(kinetic.g0(C))
    T = (q / (math.sqrt(math.pi) * n * chi * D * (1 - eps**2))) ** (2 / 3)
    areal = ICE["density"] * ICE["thickness"] * C
    p = areal * T * (1 + (1 + eps) * C * chi)
    assert r.temperature == pytest.approx(T, rel=1e-11)
    np.testing.assert_allclose(r.stress, -p * np.eye(2), rtol=1e-11, atol=1e-11 * p)
    assert r.pressure == pytest.approx(p, rel=1e-11)
    # the supply heats a shear flow too: hotter than the same flow without it
    shear = np.array([[0.0, RATE], [0.0, 0.0]])
    hot, cold = (rheology(shear, C, epsilon=eps, mu=0.0, fluctuation_source=s, **ICE) for s in (q, 0.0))
    assert hot.temperature > cold.temperature > 0


def test_arguments_broadcast_against_the_gradient_s_leading_axes():
    L = np.zeros((2, 3, 2, 2))
    L[..., 0, 1] = RATE
    r = rheology(L, np.array([0.3, 0.5, 0.6]), epsilon=np.array([[0.7], [0.9]]), **ICE)
    assert r.stress.shape == (2, 3, 2, 2) and r.pressure.shape == (2, 3)
    single = rheology(L[1, 2], 0.6, epsilon=0.9, **ICE)
    np.testing.assert_allclose(r.stress[1, 2], single.stress, rtol=1e-12)
    assert np.ndim(single.pressure) == 0


@pytest.mark.parametrize("kwargs, message", [
    ({"L": np.zeros(2)}, "L must be a velocity gradient of shape (..., 2, 2)"),
    ({"L": [[0, np.nan], [0, 0]]}, "L must be finite"),
    ({"thickness": -1.0}, "thickness must be"),
    ({"diameter": 0.0}, "diameter must be"),
    ({"fluctuation_source": -1e-9}, "fluctuation_source must be"),
    ({"concentration": 0.95}, "concentration must be"),
    ({"model": "paper"}, "model must be 'kinetic'"),
    ({"L": np.zeros((3, 2, 2)), "concentration": np.ones(2) * 0.5}, "must broadcast together"),
])
def test_bad_input_is_refused_in_one_line(kwargs, message):
    args = {"L": [[0.0, RATE], [0.0, 0.0]], "concentration": 0.5, "epsilon": 0.8, **ICE, **kwargs}
    L, C = args.pop("L"), args.pop("concentration")
    with pytest.raises(ValueError) as info:
        rheology(L, C, **args)
    assert message in str(info.value) and "\n" not in str(info.value)


def test_rheology_is_public():
    out = subprocess.run([sys.executable, "-c", "import roughdisks; print(roughdisks.rheology.__doc__[:40])"],
                         capture_output=True, text=True, check=True)
    assert "stress" in out.stdout


def test_out_arrays_are_filled_and_returned():
    """out= (issue 29's convention): the caller's arrays, checked first, filled with the
    values a call without out gives, bit for bit; a wrong shape is a one-line ValueError."""
    L = np.zeros((2, 2, 2))
    L[:, 0, 1] = RATE
    fresh = rheology(L, 0.5, epsilon=0.8, **ICE)
    out = {name: np.empty(np.shape(getattr(fresh, name))) for name in roughdisks.Rheology.__dataclass_fields__}
    got = rheology(L, 0.5, epsilon=0.8, out=out, **ICE)
    for name, a in out.items():
        assert getattr(got, name) is a
        np.testing.assert_array_equal(a, getattr(fresh, name))
    out["stress"] = np.empty((2, 2))
    with pytest.raises(ValueError) as info:
        rheology(L, 0.5, epsilon=0.8, out=out, **ICE)
    assert "out['stress'] must have the inputs' broadcast shape (2, 2, 2)" in str(info.value)
