"""Content-keyed on-disk cache for expensive derivation steps.

A cached result is keyed by the step's name, the configuration's full text,
the SymPy version and a hash of every source file of the derivation, so any
change to what could alter the result misses the cache.  Results are pickled
(SymPy expressions built from named symbols pickle and compare exactly).

Location: ``$ROUGHDISKS_CACHE_DIR``, else ``~/.cache/roughdisks``.  Set
``ROUGHDISKS_CACHE_DIR=off`` (or pass ``--no-cache`` to ``roughdisks derive``)
to disable it.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
import tempfile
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


def cached_step(rebuild):
    """Cache ``func(config) -> rebuild(**fields)`` on disk, keyed by content.

    Only the fields (SymPy expressions) are pickled, not the dataclass, so the
    cache is valid whichever name the package is imported under.  An entry
    that cannot be read is treated as a miss.
    """

    def decorate(func):
        @functools.wraps(func)
        def wrapper(config: ModelConfig):
            root = cache_dir()
            if root is None:
                return func(config)
            # pickles name their classes by module, so the import name is part of the key
            key = hashlib.sha256(f"{inputs_hash(config)}\n{__package__}".encode()).hexdigest()
            path = root / f"{func.__name__}-{key[:32]}.pkl"
            try:
                return rebuild(**pickle.loads(path.read_bytes()))
            except Exception:  # missing, truncated or foreign entry: recompute
                pass
            result = func(config)
            root.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=root, suffix=".tmp")
            with os.fdopen(fd, "wb") as fh:
                pickle.dump(dict(vars(result)), fh)
            os.replace(tmp, path)
            return result

        return wrapper

    return decorate
