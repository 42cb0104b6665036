"""Step 1: one binary collision (report Appendix A, eq A1a-f, A2a-f, A3-A5)."""

from __future__ import annotations

import sympy as sp

from .symbols import (
    B, D, K, V_AN, V_AN_s, V_AP, V_AP_s, V_BN, V_BN_s, V_BP, V_BP_s, epsilon, mu,
    omega_A, omega_A_s, omega_B, omega_B_s, slip_sign,
)

UNKNOWNS = (V_AN_s, V_AP_s, V_BN_s, V_BP_s, omega_A_s, omega_B_s)


def contact_slip(VAP, VBP, wA, wB):
    """Tangential slip of A's contact point relative to B's: g = V_AP - V_BP + (D/2)(w_A + w_B)."""
    return VAP - VBP + D / 2 * (wA + wB)


def collision_equations() -> list[sp.Eq]:
    """Eq A1a-f, with the closure A1f generalised to g* = B g (B = 0: the report's)."""
    return [
        sp.Eq(V_AN_s + V_BN_s, V_AN + V_BN),  # A1a normal momentum
        sp.Eq(V_AP_s + V_BP_s, V_AP + V_BP),  # A1b tangential momentum
        sp.Eq(K * D / 2 * omega_A_s - V_AP_s, K * D / 2 * omega_A - V_AP),  # A1c
        sp.Eq(K * D / 2 * omega_B_s + V_BP_s, K * D / 2 * omega_B + V_BP),  # A1d
        sp.Eq(V_BN_s - V_AN_s, epsilon * (V_AN - V_BN)),  # A1e restitution
        sp.Eq(  # A1f tangential closure
            contact_slip(V_AP_s, V_BP_s, omega_A_s, omega_B_s),
            B * contact_slip(V_AP, V_BP, omega_A, omega_B),
        ),
    ]


def sliding_equations() -> list[sp.Eq]:
    """A1a-e with Coulomb sliding in place of A1f: the tangential impulse on B is
    ``slip_sign`` mu times the normal one, V*_BP - V_BP = s mu (V*_BN - V_BN)
    (Walton's law when the contact slides; s = sign of the slip g before contact)."""
    return [*collision_equations()[:5], sp.Eq(V_BP_s - V_BP, slip_sign * mu * (V_BN_s - V_BN))]


def _solve(equations: list[sp.Eq]) -> dict[sp.Symbol, sp.Expr]:
    sol = sp.solve(equations, UNKNOWNS, dict=True)
    if len(sol) != 1:
        raise RuntimeError("the collision equations must have exactly one solution")
    return {u: sp.factor(sol[0][u]) for u in UNKNOWNS}


def solve_collision() -> dict[sp.Symbol, sp.Expr]:
    """Post-collision velocities and spins in terms of the pre-collision ones (A2a-f).

    Keeps K, epsilon and B symbolic.  Returns a mapping from each starred
    unknown (``V_AN_s`` ... ``omega_B_s``) to its solution.
    """
    return _solve(collision_equations())


def solve_sliding_collision() -> dict[sp.Symbol, sp.Expr]:
    """The post-collision state of a sliding contact (:func:`sliding_equations`),
    K, epsilon, mu and the slip sign symbolic."""
    return _solve(sliding_equations())
