"""The closure choices of the run-time path as one value: :class:`Choices`, which names
its generated module (by the distribution, the weighting and whether mu is finite) and
its tag (part of the tables' cache keys and of their log lines)."""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from functools import lru_cache
from types import ModuleType


@dataclass(frozen=True)
class Choices:
    """weighting: "uniform" (the report) or "flux" (collisions counted by approach speed);
    distribution: "constant" (the report) or "maxwellian"; spins: "mean" (the report,
    A5) or "fluctuating" (dM1, dM2, dE averaged over Omega +- w' too); rate: "free_path"
    (the report, eq 10-14) or "enskog" (dense-gas collisional transfer).  The values
    are checked by roughdisks.evaluate, which documents each."""

    weighting: str = "uniform"
    distribution: str = "constant"
    spins: str = "mean"
    rate: str = "free_path"

    @property
    def maxwellian(self) -> bool:
        return self.distribution == "maxwellian"

    @property
    def enskog(self) -> bool:
        return self.rate == "enskog"

    @property
    def fluctuating(self) -> bool:
        return self.spins == "fluctuating"

    @property
    def closed_form_spins(self) -> bool:
        """Whether eq 9 is linear in w^2 while the cone's apex stays inside the circle
        (the constant distribution under the uniform weighting: w in closed form there)."""
        return not self.maxwellian and self.weighting == "uniform"

    def module(self, finite_mu: bool) -> str:
        """The name of the generated module of the averages: walton (the constant
        distribution, per piece of the collision arc), maxwell (the Maxwellian's
        closed-form half-plane, where nothing slides: mu = inf) or maxwell_walton (its
        wedge moments at finite mu), with _flux under the flux weighting."""
        base = ("maxwell_walton" if finite_mu else "maxwell") if self.maxwellian else "walton"
        return base + ("_flux" if self.weighting == "flux" else "")

    def generated(self, finite_mu: bool) -> ModuleType:
        """The generated module :meth:`module` names, imported."""
        return _imported(self.module(finite_mu))

    @property
    def tag(self) -> str:
        """The four choices as text, e.g. "weighting=uniform distribution=constant spins=mean rate=free_path"."""
        return " ".join(f"{k}={getattr(self, k)}" for k in ("weighting", "distribution", "spins", "rate"))


@lru_cache(maxsize=None)
def _imported(name: str) -> ModuleType:
    return importlib.import_module(f"roughdisks.generated.{name}")


@lru_cache(maxsize=None)
def choices_of(weighting: str, distribution: str, spins: str, rate: str) -> Choices:
    """:class:`Choices` of these values, made once (the one-point path's calls)."""
    return Choices(weighting, distribution, spins, rate)
