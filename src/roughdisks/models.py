"""Look-up of the generated model modules (imported on first use)."""

from __future__ import annotations

import importlib
import json
from importlib import resources
from types import ModuleType


def available_models() -> tuple[str, ...]:
    """Names of the generated models (``generated/<name>.py``)."""
    return importlib.import_module("roughdisks.generated").MODELS


#: the models evaluated at run time: a named combination of closure choices
#: (roughdisks.api.PRESETS) and the kinetic theory (roughdisks.kinetic)
RUN_TIME_MODELS = ("exact_flux_maxwellian", "kinetic")


def all_models() -> tuple[str, ...]:
    """Every name ``roughdisks.evaluate(model=...)`` takes: the generated models, then the run-time ones."""
    return (*available_models(), *RUN_TIME_MODELS)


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
