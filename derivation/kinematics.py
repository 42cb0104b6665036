"""Step 2: mean spin (eq 4-6) and the pre-collision state of a pair (eq 8, A4a-b)."""

from __future__ import annotations

import sympy as sp

from .collision import contact_slip
from .symbols import D, Omega, R, alpha, gamma, sA, sB, theta, v, w


def mean_spin() -> sp.Expr:
    """Omega from eq 4-6: the contact slip of two disks moving with the mean
    flow, U_c = Omega D/2 + D gamma sin^2(theta) + Omega D/2, vanishes on
    average over theta in [0, 2 pi].  Returns Omega (= -gamma/2)."""
    U_c = contact_slip(D * gamma * sp.sin(theta) ** 2, 0, Omega, Omega)
    mean_slip = sp.integrate(U_c, (theta, 0, 2 * sp.pi)) / (2 * sp.pi)
    (sol,) = sp.solve(sp.Eq(mean_slip, 0), Omega)
    return sol


def shear_rate_from_R() -> sp.Expr:
    """gamma in terms of R = D gamma / (2 sqrt(2) v') (eq 16)."""
    return 2 * sp.sqrt(2) * R * v / D


def pre_collision_state(spin: sp.Expr, with_spin_fluctuation: bool) -> dict[str, sp.Expr]:
    """Velocities in the frame of disk B before contact (eq A4a-b, V_B = 0).

    V_AN = -D gamma sin(theta) cos(theta) + sqrt(2) v' cos(alpha),
    V_AP =  D gamma sin(theta)^2          + sqrt(2) v' sin(alpha),
    omega_A = Omega + s_A w', omega_B = Omega + s_B w' (eq 8, s = +-1), or the
    mean spin Omega alone when ``with_spin_fluctuation`` is false (the report's
    A5a-d for the momentum and energy averages).  gamma is written through R.
    """
    g = shear_rate_from_R()
    spin = spin.subs(gamma, g)
    fluct_A, fluct_B = (sA * w, sB * w) if with_spin_fluctuation else (0, 0)
    return {
        "V_AN": -D * g * sp.sin(theta) * sp.cos(theta) + sp.sqrt(2) * v * sp.cos(alpha),
        "V_AP": D * g * sp.sin(theta) ** 2 + sp.sqrt(2) * v * sp.sin(alpha),
        "V_BN": sp.Integer(0),
        "V_BP": sp.Integer(0),
        "omega_A": spin + fluct_A,
        "omega_B": spin + fluct_B,
        "Omega": spin,
    }
