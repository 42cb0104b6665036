"""Render every model, then write them atomically or compare with a folder."""

from __future__ import annotations

import difflib
import os
import tempfile
from pathlib import Path

from . import ladder
from .codegen import derive, render_model, render_package_init
from .config import MODELS, ModelConfig


def render_all(configs: list[ModelConfig] | None = None) -> dict[str, str]:
    """File name -> text for every generated file; nothing is written."""
    configs = list(MODELS.values()) if configs is None else configs
    sources = {c.name: render_model(derive(c)) for c in configs}
    files = {f"{name}.py": text for name, text in sources.items()}
    files["__init__.py"] = render_package_init(list(sources))
    if "exact" in sources:
        files["ladder_errors.json"] = ladder.render(sources)
    return dict(sorted(files.items()))


def write_files(files: dict[str, str], out: Path) -> list[Path]:
    """Write each file through a temporary file in ``out`` and an atomic rename.

    Everything is rendered before this is called, so a derivation that fails
    leaves ``out`` untouched; a crash here leaves each file old or new, never
    half-written.
    """
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in files.items():
        fd, tmp = tempfile.mkstemp(dir=out, prefix=f".{name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
                fh.write(text)
            os.replace(tmp, out / name)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        written.append(out / name)
    return written


def diff_files(files: dict[str, str], out: Path) -> str:
    """Unified diff from the files in ``out`` to ``files`` ('' when identical).

    Extra ``*.py`` and ``*.json`` files in ``out`` that the derivation would not
    write count as differences too.
    """
    chunks = []
    names = sorted(set(files) | {p.name for p in [*out.glob("*.py"), *out.glob("*.json")]})
    for name in names:
        path = out / name
        old = path.read_text(encoding="utf-8") if path.exists() else ""
        new = files.get(name, "")
        if old != new:
            chunks.extend(difflib.unified_diff(
                old.splitlines(keepends=True), new.splitlines(keepends=True),
                fromfile=str(path), tofile=f"derived/{name}",
            ))
    return "".join(chunks)
