"""Where the step cache lives, and the hashes that key it (see :mod:`.steps`).

Results are pickled (SymPy expressions built from named symbols pickle and
compare exactly).  Location: ``$ROUGHDISKS_CACHE_DIR``, else
``~/.cache/roughdisks``.  Set ``ROUGHDISKS_CACHE_DIR=off`` (or pass
``--no-cache`` to ``roughdisks derive``) to disable it.
"""

from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path

import sympy as sp

from .config import ModelConfig

_SOURCE_DIR = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """sha256 over the SymPy version and every ``*.py`` file of the derivation."""
    h = hashlib.sha256(f"sympy={sp.__version__}\n".encode())
    for path in sorted(_SOURCE_DIR.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def inputs_hash(config: ModelConfig) -> str:
    """Hash of everything a derivation of ``config`` depends on."""
    return hashlib.sha256(f"{source_hash()}\n{config.key()}".encode()).hexdigest()


def cache_dir() -> Path | None:
    env = os.environ.get("ROUGHDISKS_CACHE_DIR")
    if env == "off":
        return None
    return Path(env) if env else Path.home() / ".cache" / "roughdisks"
