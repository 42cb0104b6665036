"""Approximation choices of one derivation, in one frozen object.

Every step of the pipeline takes a :class:`ModelConfig`; nothing else in the
derivation decides how ``asin``, ``sin``/``cos`` or the series in ``R`` are
treated.  The named configurations live in :data:`MODELS`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Literal

import sympy as sp


@dataclass(frozen=True)
class ModelConfig:
    """How the report's collision averages are approximated.

    Attributes
    ----------
    name:
        Name of the generated module (``generated/<name>.py``).
    asin:
        ``"linear"``: the report's eq 17, asin x ~ x, so alpha2 = pi/2 - R sin 2theta.
        ``"exact"``: alpha2 = arccos(R sin 2theta) (eq 15), expanded in R.
    trig:
        ``"maclaurin"``: after the alpha integration, every sin(k alpha2) and
        cos(k alpha2) is replaced by its Maclaurin polynomial in the argument
        k alpha2 with ``maclaurin_terms`` terms (Appendix A; the argument is the
        multiple angle produced by the product-to-sum reduction).
        ``"exact"``: true sin and cos.
    maclaurin_terms:
        Number of non-zero terms kept in each Maclaurin polynomial (the report
        prints four: through x**7 for sin, x**6 for cos).
    r_order:
        Highest power of R kept in every average (Appendix A: "truncated after
        the R**2 term").
    K:
        Squared radius of gyration over squared radius (1/2 for a uniform disk).
    B:
        Tangential coefficient: contact slip after = B * slip before (A1f);
        B = 0 is the report's infinite-friction closure.
    """

    name: str
    asin: Literal["linear", "exact"] = "linear"
    trig: Literal["maclaurin", "exact"] = "maclaurin"
    maclaurin_terms: int = 4
    r_order: int = 2
    K: sp.Rational = sp.Rational(1, 2)
    B: sp.Rational = sp.Integer(0)

    def __post_init__(self):
        if self.asin not in ("linear", "exact"):
            raise ValueError(f"asin must be 'linear' or 'exact', got {self.asin!r}")
        if self.trig not in ("maclaurin", "exact"):
            raise ValueError(f"trig must be 'maclaurin' or 'exact', got {self.trig!r}")
        if self.trig == "maclaurin" and not 1 <= self.maclaurin_terms <= 40:
            raise ValueError(f"maclaurin_terms must be in [1, 40], got {self.maclaurin_terms}")
        if self.r_order not in (2,):
            # The closure (eq 14) is solved in closed form for a quadratic in R;
            # higher orders belong to the approximation ladder.
            raise ValueError(f"r_order must be 2, got {self.r_order}")
        object.__setattr__(self, "K", sp.Rational(self.K))
        object.__setattr__(self, "B", sp.Rational(self.B))

    def key(self) -> str:
        """A stable text form of every choice, used in hashes and cache keys."""
        return ";".join(f"{k}={v}" for k, v in sorted(asdict(self).items()))


#: The report's method: linear asin (eq 17), four-term Maclaurin sin/cos at the
#: multiple-angle arguments, series in R truncated after R**2 (Appendix A).
PAPER = ModelConfig(name="paper")

MODELS: dict[str, ModelConfig] = {c.name: c for c in (PAPER,)}
