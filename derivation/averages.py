"""Step 4: the collision averages dM1, dM2, w'^2 and dE (eq 19-32).

All are per unit disk mass m and written as functions of R (eq 16) and v';
each takes the post-collision state ``s`` of :func:`post_collision_state`
(with the spin fluctuations of eq 8 for w'^2, without them for the others).
"""

from __future__ import annotations

from itertools import product

import sympy as sp

from .averaging import collision_average
from .config import ModelConfig
from .kinematics import pre_collision_state
from .symbols import (
    V_AN, V_AP, V_BN, V_BP, B, K, omega_A, omega_B, sA, sB, theta, v, w,
)


def post_collision_state(config: ModelConfig, solution: dict, spin: sp.Expr,
                         with_spin_fluctuation: bool) -> dict[str, sp.Expr]:
    """A2a-f (``solution``) with the pre-collision state of eq A4a-b and the
    mean ``spin`` substituted (A5a-e for K = 1/2, B = 0)."""
    pre = pre_collision_state(spin, with_spin_fluctuation)
    subs = {V_AN: pre["V_AN"], V_AP: pre["V_AP"], V_BN: pre["V_BN"], V_BP: pre["V_BP"],
            omega_A: pre["omega_A"], omega_B: pre["omega_B"], K: config.K, B: config.B}
    post = {str(u).removesuffix("_s") + "_star": sp.expand(e.subs(subs)) for u, e in solution.items()}
    return {**pre, **post}


def _sign_average(expr: sp.Expr) -> sp.Expr:
    """Mean over the four spin-sign combinations of eq 28."""
    return sp.expand(sum(expr.subs({sA: a, sB: b}) for a, b in product((1, -1), repeat=2)) / 4)


def weight(config: ModelConfig, s: dict) -> sp.Expr:
    """How each collision counts in an average: 1 (the report), or its approach speed
    V_AN, in units of sqrt(2) v' (a constant factor, so the averages are unchanged
    and free of v')."""
    if config.weighting == "flux":
        return sp.expand(s["V_AN"] / (sp.sqrt(2) * v))
    return sp.Integer(1)


def delta_M1(config: ModelConfig, s: dict) -> sp.Expr:
    """dM1/m = <V*_B . i> = <-V*_BN cos(theta) + V*_BP sin(theta)> (eq 19-21, 23)."""
    return collision_average(-s["V_BN_star"] * sp.cos(theta) + s["V_BP_star"] * sp.sin(theta), config,
                             weight(config, s))


def delta_M2(config: ModelConfig, s: dict) -> sp.Expr:
    """dM2/m = <V*_B . j> = <-V*_BN sin(theta) - V*_BP cos(theta)> (eq 24-25)."""
    return collision_average(-s["V_BN_star"] * sp.sin(theta) - s["V_BP_star"] * sp.cos(theta), config,
                             weight(config, s))


def delta_E(config: ModelConfig, s: dict) -> sp.Expr:
    """dE/m = (1/2) <V_A^2 - V*_A^2 - V*_B^2> in B's frame (eq 30-32), with the
    mean spins of A5a-d (the rotational energy is steady, eq 7)."""
    loss = (s["V_AN"] ** 2 + s["V_AP"] ** 2 - s["V_AN_star"] ** 2 - s["V_AP_star"] ** 2
            - s["V_BN_star"] ** 2 - s["V_BP_star"] ** 2) / 2
    return collision_average(loss, config, weight(config, s))


def w_prime_squared(config: ModelConfig, s: dict) -> sp.Expr:
    """w'^2 from eq 9: <(omega*_B - Omega)^2>, averaged over theta, alpha and the
    four sign choices of eq 28, equals w'^2; solved for w'^2 (eq 29, B5)."""
    fluct = _sign_average(sp.expand((s["omega_B_star"] - s["Omega"]) ** 2))
    lhs = collision_average(fluct, config, weight(config, s))
    (sol,) = sp.solve(sp.Eq(lhs, w**2), w**2)
    return sp.expand(sol)
