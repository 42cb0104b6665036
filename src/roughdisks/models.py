"""The model registry: every name ``roughdisks.evaluate(model=...)`` takes, what computes
it and what it offers (:class:`Model`); and the look-up of the generated modules
(imported on first use).

The generated models come from ``generated/__init__.py`` (MODELS, which
``roughdisks derive`` writes from derivation/config.py); the run-time models are named
here.  The API's routes and checks, the CLI's model lists, :func:`roughdisks.derivatives`
and ``roughdisks coefficients`` all read :func:`registry`.
"""

from __future__ import annotations

import functools
import importlib
import json
from dataclasses import dataclass
from importlib import resources
from types import ModuleType


@dataclass(frozen=True)
class Model:
    """One model name and its capabilities.

    route: "generated" (``generated/<module>.py``, the report's contact law; with
    ``contact``, other laws and closure choices by roughdisks.friction), "friction"
    (a named combination of closure choices, ``preset``, on ``base``: roughdisks.friction
    only) or "kinetic" (roughdisks.kinetic).  ``variants``: (weighting, generated module)
    of the weightings other than the report's it is derived for.  ``derivatives``:
    roughdisks.derivatives takes it; ``coefficients``: it has the report-form
    coefficients (roughdisks coefficients); ``backends``: evaluate's backends with the
    report's law; ``native``: exported to C and Fortran (roughdisks derive --lang)."""

    name: str
    route: str
    module: str | None = None
    variants: tuple = ()
    contact: bool = False
    base: str | None = None
    preset: tuple = ()
    derivatives: bool = False
    coefficients: bool = False
    backends: tuple = ("numpy",)
    native: bool = False

    def generated(self, weighting: str = "uniform") -> str | None:
        """The generated module under ``weighting`` (None where it is not derived for it)."""
        return self.module if weighting == "uniform" else dict(self.variants).get(weighting)


def available_models() -> tuple[str, ...]:
    """Names of the generated models (``generated/<name>.py``)."""
    return importlib.import_module("roughdisks.generated").MODELS


#: generated models that take Walton's law and the closure choices at run time
#: (roughdisks.friction), and the weightings they are derived for besides the report's
CONTACT = {"exact": (("flux", "exact_flux"),)}
#: the run-time models: a named combination of closure choices and the kinetic theory.
#: exact_flux_maxwellian: the combination of the report's framework closest to the LAMMPS
#: dataset (docs/assumptions.md): collisions counted by approach speed, Maxwellian
#: fluctuations, spins averaged with their fluctuations (still the free-path rate and
#: collisional stress only: not a kinetic theory, which is model="kinetic")
RUN_TIME = (
    Model("exact_flux_maxwellian", "friction", base="exact",
          preset=(("weighting", "flux"), ("distribution", "maxwellian"), ("spins", "fluctuating"))),
    Model("kinetic", "kinetic", derivatives=True),
)


@functools.lru_cache(maxsize=1)
def registry() -> dict[str, Model]:
    """Name -> :class:`Model`, the generated models first (in generated/'s order), then
    the run-time ones."""
    out = {}
    flux = {module for variants in CONTACT.values() for _, module in variants}  # (no report forms: not its weighting)
    for name in available_models():
        out[name] = Model(name, "generated", module=name, variants=CONTACT.get(name, ()), contact=name in CONTACT,
                          derivatives=True, coefficients=name not in flux, backends=("numpy", "numba"), native=True)
    return {**out, **{m.name: m for m in RUN_TIME}}


def all_models() -> tuple[str, ...]:
    """Every name ``roughdisks.evaluate(model=...)`` takes: the generated models, then the run-time ones."""
    return (*available_models(), *(m.name for m in RUN_TIME))


def models_with(capability: str) -> tuple[str, ...]:
    """The names of the models that have ``capability`` (a :class:`Model` field)."""
    return tuple(name for name, m in registry().items() if getattr(m, capability))


_LOADED: dict[str, ModuleType] = {}


def load_model(model: str) -> ModuleType:
    """The generated module of ``model``; ValueError naming the valid names otherwise."""
    try:
        return _LOADED[model]
    except (KeyError, TypeError):
        pass
    names = available_models()
    if not isinstance(model, str) or model not in names:
        raise ValueError(f"model must be one of {', '.join(all_models())}; got {model!r}")
    _LOADED[model] = importlib.import_module(f"roughdisks.generated.{model}")
    return _LOADED[model]


def ladder_errors() -> dict:
    """The committed ``generated/ladder_errors.json``: every rung's error against exact."""
    return json.loads(resources.files("roughdisks.generated").joinpath("ladder_errors.json").read_text())


def ladder_markdown() -> str:
    """Markdown: each rung's maximum relative error (dimensionless) against `exact` over epsilon
    in [0, 1], per output, from the committed ``generated/ladder_errors.json`` (the rungs in the
    order of ``roughdisks.generated.LADDER``)."""
    rungs = ladder_errors()["rungs"]
    outputs = ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt")
    lines = ["| rung | " + " | ".join(outputs) + " |", "|---|" + "---|" * len(outputs)]
    for name in importlib.import_module("roughdisks.generated").LADDER:
        lines.append(f"| `{name}` | " + " | ".join(f"{rungs[name][k]['max']:.2g}" for k in outputs) + " |")
    return "\n".join(lines) + "\n"
