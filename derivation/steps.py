"""The derivation as a dependency graph of cached steps.

Each step names the steps it needs and the configuration fields it reads;
:class:`Pipeline` runs only what a requested result depends on, caching every
step on disk keyed by content: the step's name and parameters, the
configuration fields it reads, the keys of its inputs, the SymPy version and
the derivation's source.  So a rerun derives nothing, and a changed
configuration re-derives only the steps that read what changed.

    collision ──┐
    mean_spin ──┴─ state ─────── dM1, dM2, dE      (averages, eq 19-32)
                 └ state_spin ── w2                (eq 9, 26-29)

Another module may run its own steps through the same cache: :class:`Pipeline`'s
``steps`` (derivation/kinetic.py's ``kinetic_averages``, the kinetic model's
collision integrals).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Callable

import sympy as sp

from . import averages
from . import cache
from .cache import source_hash
from .collision import solve_collision
from .config import ModelConfig
from .kinematics import mean_spin
from .symbols import R, D, r, v


@dataclass(frozen=True)
class Step:
    name: str
    deps: tuple[str, ...]
    fields: tuple[str, ...]  # configuration fields the step reads ("*": all)
    run: Callable
    doc: str
    symbols: Callable[[], tuple] = tuple  # the symbols besides .symbols' that its value may hold


def _in_r(expr: sp.Expr) -> sp.Expr:
    e = sp.expand(expr.subs(R, r / (2 * sp.sqrt(2))))
    if e.has(D) or e.has(v):  # a ratio of averages (flux weighting): let the scales cancel
        e = sp.expand(sp.cancel(e))
    return e


STEPS: dict[str, Step] = {s.name: s for s in (
    Step("collision", (), (), lambda cfg: solve_collision(), "A1a-f solved (A2a-f), K, eps, B symbolic"),
    Step("mean_spin", (), (), lambda cfg: mean_spin(), "Omega from the mean contact slip (eq 4-6)"),
    Step("state", ("collision", "mean_spin"), ("K", "B"),
         lambda cfg, sol, spin: averages.post_collision_state(cfg, sol, spin, False),
         "post-collision state with mean spins (A4, A5)"),
    Step("state_spin", ("collision", "mean_spin"), ("K", "B"),
         lambda cfg, sol, spin: averages.post_collision_state(cfg, sol, spin, True),
         "post-collision state with spins Omega +- w' (eq 8, 28)"),
    Step("dM1", ("state",), ("*",), lambda cfg, s: _in_r(averages.delta_M1(cfg, s) / v),
         "dM1 / (m v') in r (eq 19-23)"),
    Step("dM2", ("state",), ("*",), lambda cfg, s: _in_r(averages.delta_M2(cfg, s) / v),
         "dM2 / (m v') in r (eq 24-25)"),
    Step("dE", ("state",), ("*",), lambda cfg, s: _in_r(averages.delta_E(cfg, s) / v**2),
         "dE / (m v'^2) in r (eq 30-32)"),
    Step("w2", ("state_spin",), ("*",), lambda cfg, s: _in_r(averages.w_prime_squared(cfg, s) * D**2 / v**2),
         "w'^2 / (v'/D)^2 in r (eq 9, 29)"),
)}


def _sympy_only(value) -> bool:
    """Whether ``value`` is made of SymPy objects only, as every step's result is (a dict's
    keys may be names)."""
    if isinstance(value, dict):
        return all(isinstance(k, (str, sp.Basic)) and _sympy_only(v) for k, v in value.items())
    return isinstance(value, sp.Basic)


class Pipeline:
    """Runs steps for one configuration, each at most once, through the disk cache.

    ``executed`` and ``cached`` list the step names computed and loaded, in order.
    ``steps``: name -> :class:`Step` (default :data:`STEPS`).
    """

    def __init__(self, config: ModelConfig, progress: Callable[[str], object] | None = None,
                 steps: dict[str, Step] | None = None):
        self.config = config
        self.steps = STEPS if steps is None else steps
        self.progress = progress
        self.executed: list[str] = []
        self.cached: list[str] = []
        self._memo: dict[str, tuple[str, object]] = {}

    def _key(self, step: Step, dep_keys: list[str]) -> str:
        cfg = self.config
        fields = sorted(vars(cfg)) if "*" in step.fields else step.fields
        text = "\n".join([source_hash(), __package__, step.name, *dep_keys,
                          *(f"{f}={getattr(cfg, f)}" for f in fields if f != "name")])
        return hashlib.sha256(text.encode()).hexdigest()

    def get(self, name: str):
        """The result of step ``name`` (computing its inputs first)."""
        return self._resolve(name)[1]

    def _resolve(self, name: str):
        if name in self._memo:
            return self._memo[name]
        step = self.steps[name]
        deps = [self._resolve(d) for d in step.deps]
        key = self._key(step, [k for k, _ in deps])
        result = cache.load(name, key, step.symbols())
        if result is not None and not _sympy_only(result):
            result = None  # text where an expression belongs would reach sympify (eval) later
        if result is not None:
            self.cached.append(name)
        else:
            if self.progress:
                self.progress(name)
            result = step.run(self.config, *(value for _, value in deps))
            self.executed.append(name)
            cache.store(name, key, result)
        self._memo[name] = (key, result)
        return self._memo[name]
