"""Render every model, then write them atomically or compare with a folder."""

from __future__ import annotations

import difflib
import functools
import hashlib
from pathlib import Path

import sympy as sp

from ..files import OutputFolder, write_file
from . import cache, friction, kinetic, ladder, maxwell, maxwell_walton, native_kinetic
from .codegen import render_model, render_package_init
from .config import CONTACT, MODELS, ModelConfig
from .inputs import inputs_hash
from .model import derive
from .native import RENDER


def render_all(configs: list[ModelConfig] | None = None, lang: str = "python") -> dict[str, str]:
    """File name -> text for every generated file of ``lang`` (python, c, fortran); nothing is written."""
    whole = configs is None  # every model: the kinetic model's module too
    configs = [*MODELS.values(), *CONTACT.values()] if configs is None else configs
    if lang != "python":
        files = {}
        for c in configs:
            if c.name not in {m.name for m in CONTACT.values()}:  # the run-time modules: Python only
                files.update(RENDER[lang](derive(c)))
        if whole:  # the kinetic model and its rheology (derivation/native_kinetic.py)
            files.update(native_kinetic.render(lang))
        return dict(sorted(files.items()))
    runtime = {c.name for c in CONTACT.values()}
    sources = {c.name: render_model(derive(c)) for c in configs if c.name not in runtime}
    contact = {c.name: runtime_module(c) for c in configs if c.name in runtime}
    files = {f"{name}.py": text for name, text in {**sources, **contact}.items()}
    files["__init__.py"] = render_package_init(list(sources), list(contact))
    if whole:
        files["kinetic.py"] = kinetic.render()
    if "exact" in sources:
        files["ladder_errors.json"] = ladder.render(sources)
    return dict(sorted(files.items()))


def runtime_module(config: ModelConfig) -> str:
    """The text of a run-time module (Walton's law or Maxwellian averages), printed afresh
    from its SymPy expressions, which go through the derivation cache (keyed by the
    derivation's inputs; read back by the checked srepr reader).  The text itself is
    never cached: a forged entry could put code into generated/."""
    module = friction if config.distribution != "maxwellian" else (
        maxwell_walton if config.contact == "walton" else maxwell)
    key = hashlib.sha256(f"{inputs_hash(config)}\nrun-time module expressions".encode()).hexdigest()
    exprs = cache.load("runtime_expressions", key, runtime_symbols())
    if _expressions_only(exprs):  # (a string would reach SymPy's sympify, that is eval, in cse)
        try:
            return module.render(config, exprs)
        except Exception:  # a forged entry that is not these expressions: computed again
            pass
    exprs = module.expressions(config)
    cache.store("runtime_expressions", key, exprs)
    return module.render(config, exprs)


@functools.lru_cache(maxsize=1)
def runtime_symbols() -> tuple:
    """The symbols the run-time modules' expressions hold besides :mod:`.symbols`' (what
    their cache entries may name): the module-level symbols and moment symbols of
    :mod:`.friction`, :mod:`.maxwell` and :mod:`.maxwell_walton`."""
    found = [s for module in (friction, maxwell, maxwell_walton) for s in vars(module).values()]
    found += [*maxwell.moment_symbols().values(),
              *(s for region in ("stick", "slide", "signed") for module in (friction, maxwell_walton)
                for s in module.moment_symbols(region).values())]
    return tuple(s for s in found if isinstance(s, sp.Symbol))


def _expressions_only(value) -> bool:
    """Whether ``value`` is {name: {name: SymPy expression}}, nothing else (no text)."""
    return isinstance(value, dict) and all(
        isinstance(k, str) and isinstance(v, dict)
        and all(isinstance(n, str) and isinstance(e, sp.Expr) for n, e in v.items()) for k, v in value.items())


def write_files(files: dict[str, str], out: Path) -> tuple[list[Path], list[str]]:
    """Write every file into a new folder built beside ``out`` and swapped in
    (:class:`roughdisks.files.OutputFolder`); returns the paths written and the
    names of the old files carried over unchanged.

    Everything is rendered before this is called, so a derivation that fails
    leaves ``out`` untouched, and so does a failure while writing (a full disk):
    ``out`` is either the old folder or the whole new one.
    """
    folder = OutputFolder(out)
    with folder as stage:
        for name, text in files.items():
            write_file(stage / name, text)
    return [Path(out) / name for name in files], folder.kept


def diff_files(files: dict[str, str], out: Path) -> str:
    """Unified diff from the files in ``out`` to ``files`` ('' when identical).

    Extra files in ``out`` of the kinds the derivation writes (``.py``, ``.json``;
    ``.c``, ``.h``; ``.f90``) that it would not write count as differences too.
    """
    chunks = []
    suffixes = {Path(name).suffix for name in files}
    names = sorted(set(files) | {p.name for p in out.glob("*") if p.is_file() and p.suffix in suffixes})
    for name in names:
        path = out / name
        new = files.get(name, "")
        try:
            old = path.read_text(encoding="utf-8") if path.exists() else ""
        except UnicodeDecodeError:  # not text the derivation wrote: stale, and named
            chunks.append(f"--- {path}: not UTF-8 text\n+++ derived/{name}\n")
            continue
        if old != new:
            chunks.extend(difflib.unified_diff(
                old.splitlines(keepends=True), new.splitlines(keepends=True),
                fromfile=str(path), tofile=f"derived/{name}",
            ))
    return "".join(chunks)
