"""The derived relations of a model evaluated with mpmath at any precision.

Blocks stay exact (rationals and pi, J functions summed as hypergeometric
series), so this is the reference for the float64 numerics of the generated
code, and for the accuracy columns of ``roughdisks report``.
"""

from __future__ import annotations

from . import special
from .averaging import J_asin, J_sqrt
from .closure import r
from .codegen import derive
from .config import ModelConfig
from .symbols import C, Co, epsilon

OUTPUTS = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt", "delta_M1", "delta_M2")


def relations_mp(config: ModelConfig) -> dict:
    """{output: f(eps, C, Co)} as mpmath functions, at the caller's working precision."""
    model = derive(config)
    poly = {s: e for s, e in model.blocks.items() if not e.has(J_asin, J_sqrt)}
    v_hat = model.relations.expanded("v_prime").subs(poly)
    out = {}
    for name in OUTPUTS:
        e = model.relations.expanded(name).subs(poly)
        for s in model.blocks:
            if s not in poly:
                e = e.subs(s, model.blocks[s].subs(r, 1 / v_hat))
        out[name] = special.lambdify_mp((epsilon, C, Co), e)
    return out
