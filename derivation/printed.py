"""The report's printed formulas as a model (``printed``): no derivation, a transcription.

Eq 33 (v'), 34 (w'), 36a (T21*), 36b (T22*) and 38 (Tr/Tt) exactly as printed,
with the printed eq 23 (dM1), 25 (dM2) and 32 (dE) for the per-collision
outputs, digit for digit from the transcription the coefficient table and the
errata use.  One correction: eq 34's denominator constant is printed 0.372,
a misprint for 0.386 (eq 34 is eq 29 over eq 33's denominator 0.386 - 0.244
eps^2; see the errata), so 0.386 is used.  R = D gamma / (2 sqrt(2) v')
(eq 16); D/s as in every model.

The transcription is ``roughdisks/data/printed_coefficients.toml``; it is part
of this model's inputs hash.
"""

from __future__ import annotations

import tomllib
from importlib import resources

import sympy as sp

from .closure import Averages, ConstitutiveRelations, DerivedModel, gap_ratio, inv_gap, v_hat
from .config import ModelConfig
from .symbols import epsilon

#: the one printed number replaced: eq 34's misprinted denominator constant
CORRECTIONS = {"34/den/eps0": "33/den/eps0"}


def transcription_text() -> str:
    """The transcribed coefficients file (part of the printed model's inputs hash)."""
    return resources.files("roughdisks").joinpath("data/printed_coefficients.toml").read_text(encoding="utf-8")


def printed_numbers() -> dict[str, sp.Rational]:
    """key -> the printed decimal as an exact rational, eq 34's 0.372 replaced by 0.386."""
    rows = tomllib.loads(transcription_text())["coefficient"]
    numbers = {row["key"]: sp.Rational(row["printed"]) for row in rows}
    for key, source in CORRECTIONS.items():
        numbers[key] = numbers[source]
    return numbers


def _poly(numbers: dict, prefix: str) -> sp.Expr:
    return sum((value * epsilon ** int(key.rsplit("eps", 1)[1]) for key, value in numbers.items()
                if key.startswith(prefix + "/eps")), sp.Integer(0))


def printed_model(config: ModelConfig):
    """The printed formulas as a :class:`~.closure.DerivedModel` (blocks are the printed polynomials)."""
    p = printed_numbers()
    block_polys = {
        "dM1_1": _poly(p, "23/Dgamma"),  # eq 23
        "dM2_0": -p["25/v2_over_1plus_eps/eps0"] * (1 + epsilon),  # eq 25
        "dM2_2": -_poly(p, "25/Dgamma2"),
        "dE_0": _poly(p, "32/v2"), "dE_2": _poly(p, "32/Dgamma2"),  # eq 32
        "v2_num": _poly(p, "33/num"), "v2_den": _poly(p, "33/den"),  # eq 33
        "w2_num": _poly(p, "34/num"), "w2_den": _poly(p, "34/den"),  # eq 34 (0.386)
        "T22_num": _poly(p, "35b/num"), "T22_den": _poly(p, "35b/den"),  # eq 36b
        "Tr_num": _poly(p, "38/num"), "Tr_den": _poly(p, "38/den"), "Tr_0": _poly(p, "38/const"),  # eq 38
    }
    sym = {name: sp.Symbol(name, real=True) for name in block_polys}
    outputs = {
        "R": 1 / (2 * sp.sqrt(2) * v_hat),
        "v_prime": v_hat,
        "w_prime": sp.sqrt(sym["w2_num"] / sym["w2_den"]),
        "delta_M1": sym["dM1_1"],
        "delta_M2": sym["dM2_0"] * v_hat + sym["dM2_2"] / v_hat,
        "delta_E": sym["dE_0"] * v_hat**2 + sym["dE_2"],
        "T21_star": sym["dM1_1"] * v_hat * inv_gap,
        "T22_star": sym["T22_num"] / sym["T22_den"] * inv_gap,
        "Tr_over_Tt": sym["Tr_num"] / sym["Tr_den"] + sym["Tr_0"],
    }
    relations = ConstitutiveRelations(
        intermediates=((v_hat, sp.sqrt(sym["v2_num"] / sym["v2_den"])), (inv_gap, 1 / gap_ratio())),
        outputs=outputs)
    return DerivedModel(config=config, averages=Averages(None, None, None, None),
                        blocks={sym[n]: e for n, e in block_polys.items()}, relations=relations,
                        coefficients=dict(sorted(p.items())), chebyshev={})
