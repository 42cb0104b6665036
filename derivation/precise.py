"""The derived relations of a model evaluated with mpmath at any precision.

Blocks stay exact (rationals and pi, J functions summed as hypergeometric
series), so this is the reference for the float64 numerics of the generated
code, and for the accuracy columns of ``roughdisks report``.
"""

from __future__ import annotations

from . import special
from .closure import at_model_R, coefficient_blocks, collision_averages, constitutive_relations, is_opaque
from .config import ModelConfig
from .symbols import C, Co, epsilon

OUTPUTS = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt", "delta_M1", "delta_M2")


def relations_mp(config: ModelConfig) -> dict:
    """{output: f(eps, C, Co)} as mpmath functions, at the caller's working precision."""
    named, blocks = coefficient_blocks(collision_averages(config))
    relations = constitutive_relations(named, config)
    exact_blocks = {s: at_model_R(e, blocks, relations) if is_opaque(e) else e for s, e in blocks.items()}
    return {name: special.lambdify_mp((epsilon, C, Co), relations.expanded(name).subs(exact_blocks))
            for name in OUTPUTS}
