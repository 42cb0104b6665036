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
        the R**2 term"); None keeps everything (the exact model).
    K:
        Squared radius of gyration over squared radius (1/2 for a uniform disk).
    B:
        Tangential coefficient: contact slip after = B * slip before (A1f);
        B = 0 is the report's infinite-friction closure.
    averages:
        ``"derived"``: everything above applies.  ``"printed"``: no derivation;
        the report's printed formulas, transcribed (:mod:`.printed`).
    weighting:
        How collisions are counted in every average.  ``"uniform"`` (the
        report): the measure d theta d alpha over the approaching pairs.
        ``"flux"``: the same measure times the approach speed V_AN, as a
        collision integral counts collisions (exact averages only).
    contact:
        ``"rough"``: the report's law, slip after = B x slip before (A1f), K and B
        fixed at derivation time.  ``"walton"``: Walton's law, sticking with slip
        B g unless that needs more than mu times the normal impulse, else sliding;
        mu, B and K are run-time inputs (:mod:`.friction`; exact averages only,
        K and B fields unused).
    distribution:
        ``"constant"`` (the report): every relative fluctuation has magnitude
        sqrt(2) v', each spin fluctuation +-w'.  ``"maxwellian"``: Gaussian
        fluctuations (exact averages only): with the report's contact law
        (:mod:`.maxwell`, K and B at run time) or Walton's (:mod:`.maxwell_walton`,
        mu, B and K at run time).
    theta_nodes, panel_nodes:
        The run-time modules' theta rules (roughdisks.friction): Gauss-Legendre
        nodes on [0, pi] where the integrand is analytic in theta (64: relative
        error below 7e-14 for R <= 0.9), and per panel for the same-sign spin
        pairs, whose pieces change at breakpoints (40 on 11 panels; worst of
        2000 random cases with mu >= 0.001 against 96 nodes: 2e-14 for the eq 9
        average, 4.4e-12 for dM1, dM2, dE with the spins, where 32 nodes left
        2.2e-10 with the apex nearly touching the circle).  Unused by the
        generated closed-form models.
    wedge_nodes:
        Gauss-Legendre nodes on each sticking or sliding wedge of the Gaussian
        (V_AN, g) plane (distribution="maxwellian" with contact="walton"; 32:
        relative error below 1e-14 for R <= 1.5, 400 random cases against 128).
    """

    name: str
    asin: Literal["linear", "exact"] = "linear"
    trig: Literal["maclaurin", "exact"] = "maclaurin"
    maclaurin_terms: int = 4
    r_order: int | None = 2
    K: sp.Rational = sp.Rational(1, 2)
    B: sp.Rational = sp.Integer(0)
    averages: Literal["derived", "printed"] = "derived"
    weighting: Literal["uniform", "flux"] = "uniform"
    contact: Literal["rough", "walton"] = "rough"
    distribution: Literal["constant", "maxwellian"] = "constant"
    theta_nodes: int = 64
    panel_nodes: int = 40
    wedge_nodes: int = 32

    def __post_init__(self):
        for name in ("theta_nodes", "panel_nodes", "wedge_nodes"):
            value = getattr(self, name)
            if not (isinstance(value, int) and 8 <= value <= 512):
                raise ValueError(f"{name} must be an integer in [8, 512], got {value!r}")
        if self.distribution not in ("constant", "maxwellian"):
            raise ValueError(f"distribution must be 'constant' or 'maxwellian', got {self.distribution!r}")
        if self.distribution == "maxwellian" and self.r_order is not None:
            raise ValueError("distribution='maxwellian' is derived exactly only (r_order=None)")
        if self.contact not in ("rough", "walton"):
            raise ValueError(f"contact must be 'rough' or 'walton', got {self.contact!r}")
        if self.contact == "walton" and self.r_order is not None:
            raise ValueError("contact='walton' is derived exactly only (r_order=None)")
        if self.weighting not in ("uniform", "flux"):
            raise ValueError(f"weighting must be 'uniform' or 'flux', got {self.weighting!r}")
        if self.weighting == "flux" and self.r_order is not None:
            raise ValueError("weighting='flux' is derived exactly only (r_order=None): its averages are ratios "
                             "of series in R, which are not truncated here")
        if self.averages not in ("derived", "printed"):
            raise ValueError(f"averages must be 'derived' or 'printed', got {self.averages!r}")
        if self.asin not in ("linear", "exact"):
            raise ValueError(f"asin must be 'linear' or 'exact', got {self.asin!r}")
        if self.trig not in ("maclaurin", "exact"):
            raise ValueError(f"trig must be 'maclaurin' or 'exact', got {self.trig!r}")
        if self.trig == "maclaurin" and not 1 <= self.maclaurin_terms <= 40:
            raise ValueError(f"maclaurin_terms must be in [1, 40], got {self.maclaurin_terms}")
        if self.r_order is None:
            if (self.asin, self.trig) != ("exact", "exact"):
                raise ValueError("r_order=None (no series in R) needs asin='exact' and trig='exact'")
        elif not (isinstance(self.r_order, int) and self.r_order >= 2 and self.r_order % 2 == 0):
            raise ValueError(f"r_order must be None or an even integer >= 2, got {self.r_order!r}")
        elif self.trig == "maclaurin" and self.r_order != 2:
            # Maclaurin terms give the energy balance R^4 terms; its closure
            # (eq 14) is solved in closed form only as a quadratic in R.
            raise ValueError("trig='maclaurin' supports r_order=2 only")
        object.__setattr__(self, "K", sp.Rational(self.K))
        object.__setattr__(self, "B", sp.Rational(self.B))

    def key(self) -> str:
        """A stable text form of every choice, used in hashes and cache keys."""
        return ";".join(f"{k}={v}" for k, v in sorted(asdict(self).items()))


#: The report's method: linear asin (eq 17), four-term Maclaurin sin/cos at the
#: multiple-angle arguments, series in R truncated after R**2 (Appendix A).
PAPER = ModelConfig(name="paper")

#: No truncation anywhere: alpha2 = arccos(R sin 2theta), true sin and cos, no
#: series in R.
EXACT = ModelConfig(name="exact", asin="exact", trig="exact", r_order=None)

#: The approximation ladder from the report's method to the exact model.
#: More Maclaurin terms (at R^2); then true sin/cos with series in R of rising
#: order (linear asin is indistinguishable from exact asin at R^2, so the
#: asin choice is shown at R^4).
LADDER: tuple[ModelConfig, ...] = (
    PAPER,
    ModelConfig(name="maclaurin5", maclaurin_terms=5),
    ModelConfig(name="maclaurin6", maclaurin_terms=6),
    ModelConfig(name="maclaurin8", maclaurin_terms=8),
    ModelConfig(name="series_r2", trig="exact", asin="exact", r_order=2),
    ModelConfig(name="series_r4_linear_asin", trig="exact", asin="linear", r_order=4),
    ModelConfig(name="series_r4", trig="exact", asin="exact", r_order=4),
    ModelConfig(name="series_r6", trig="exact", asin="exact", r_order=6),
    ModelConfig(name="series_r8", trig="exact", asin="exact", r_order=8),
    EXACT,
)

#: The report's printed formulas (eq 33, 34 with 0.386, 36a, 36b, 38), not a derivation.
PRINTED = ModelConfig(name="printed", averages="printed")

#: The exact averages with each collision weighted by its approach speed V_AN.
EXACT_FLUX = ModelConfig(name="exact_flux", asin="exact", trig="exact", r_order=None, weighting="flux")

#: Walton's law with mu, B, K at run time (exact averages), for each weighting.
WALTON = ModelConfig(name="walton", asin="exact", trig="exact", r_order=None, contact="walton")
WALTON_FLUX = ModelConfig(name="walton_flux", asin="exact", trig="exact", r_order=None, contact="walton",
                          weighting="flux")

#: the models roughdisks.evaluate loads by name
MODELS: dict[str, ModelConfig] = {c.name: c for c in (*LADDER, PRINTED, EXACT_FLUX)}
#: Maxwellian fluctuations (report's contact law, K and B at run time), for each weighting.
MAXWELL = ModelConfig(name="maxwell", asin="exact", trig="exact", r_order=None, distribution="maxwellian")
MAXWELL_FLUX = ModelConfig(name="maxwell_flux", asin="exact", trig="exact", r_order=None, distribution="maxwellian",
                           weighting="flux")

#: Maxwellian fluctuations with Walton's law (mu, B, K at run time), for each weighting.
MAXWELL_WALTON = ModelConfig(name="maxwell_walton", asin="exact", trig="exact", r_order=None,
                             distribution="maxwellian", contact="walton")
MAXWELL_WALTON_FLUX = ModelConfig(name="maxwell_walton_flux", asin="exact", trig="exact", r_order=None,
                                  distribution="maxwellian", contact="walton", weighting="flux")

#: the run-time modules behind model="exact" with mu, B, K, spins or distribution (roughdisks.friction)
CONTACT: dict[str, ModelConfig] = {c.name: c for c in (WALTON, WALTON_FLUX, MAXWELL, MAXWELL_FLUX, MAXWELL_WALTON,
                                                       MAXWELL_WALTON_FLUX)}
