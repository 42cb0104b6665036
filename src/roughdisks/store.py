"""The on-disk cache folder and its entries, without SymPy: where the folder lives, the
checks made before it is used, the JSON envelope of an entry, and pruning.  The
derivation's step cache (``roughdisks.derivation.cache``: SymPy expressions as checked
``srepr`` text) and the run-time tables (roughdisks.friction, roughdisks.kinetic_table)
and numba kernels (roughdisks.kernels) all keep their files here.

Location: ``$ROUGHDISKS_CACHE_DIR``, else ``~/.cache/roughdisks``; the value
``off`` (any case), ``--no-cache`` on ``roughdisks derive``/``run``/``report``,
or a folder that fails the checks below turns caching off.

An entry is a JSON file ``step-<source>-<step>-<key>.json``: the format, the step's
name and full key, the source hash (:func:`source_hash`), a sha256 of the stored
value and the value itself, JSON (its meaning is the caller's: text for a run-time
table).  Only a small regular file of this user's is read (never a symlink, FIFO or
device).  An entry whose key or checksum does not match is a miss.

The folder is created 0700; one not owned by the user or writable by group or
others is refused, and so is one that cannot be created or written (a file in its
place, a read-only or full disk): the run goes on uncached after one
:class:`CacheWarning`.  Entries unused for 30 days, entries of other versions of
the derivation unused for a day, and stray temporary files are pruned once per
process, at the first write; only files this cache wrote (:func:`_ours`), never
anything else in the folder.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import importlib.util
import json
import os
import re
import stat
import tempfile
import time
import warnings
from pathlib import Path

from .files import read_small_file

FORMAT = 1
PRUNE_UNUSED_DAYS = 30
PRUNE_OTHER_SOURCE_DAYS = 1
MAX_ENTRY_BYTES = 4 << 20  # the largest entry written: a run-time table, about 170 kB


class CacheWarning(UserWarning):
    """The derivation cache was refused or failed; the run goes on uncached."""


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """sha256 over the SymPy version (from its installed metadata: SymPy is not imported)
    and every ``*.py`` file of the derivation (roughdisks.derivation); part of every
    entry's name and of the derivation steps' keys."""
    spec = importlib.util.find_spec("roughdisks.derivation")  # (found, not imported)
    folder = Path(next(iter(spec.submodule_search_locations))).resolve()
    h = hashlib.sha256(f"sympy={importlib.metadata.version('sympy')}\n".encode())
    for path in sorted(folder.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def cache_dir() -> Path | None:
    """The configured folder, or None when caching is turned off."""
    env = os.environ.get("ROUGHDISKS_CACHE_DIR")
    if env is not None and env.strip().lower() == "off":
        return None
    return Path(env) if env else Path.home() / ".cache" / "roughdisks"


# --------------------------------------------------------------------------- folder checks

_refused: set[str] = set()  # folders already warned about (and so not used again)
_pruned: set[str] = set()


def _refuse(root: Path, why: str) -> None:
    if str(root) not in _refused:
        _refused.add(str(root))
        warnings.warn(f"derivation cache {root}: {why}; running uncached", CacheWarning, stacklevel=4)


def usable_dir() -> Path | None:
    """The cache folder, created 0700 if missing, or None (off, or refused with a warning)."""
    root = cache_dir()
    if root is None or str(root) in _refused:
        return None
    try:
        root.parent.mkdir(parents=True, exist_ok=True)
        try:
            root.mkdir(mode=0o700)
        except FileExistsError:
            pass
        st = root.stat()
    except OSError as exc:
        _refuse(root, f"cannot create it ({exc.strerror or exc})")
        return None
    if not stat.S_ISDIR(st.st_mode):
        _refuse(root, "not a folder")
        return None
    if hasattr(os, "getuid") and st.st_uid != os.getuid():
        _refuse(root, f"owned by another user (uid {st.st_uid})")
        return None
    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        _refuse(root, f"writable by others (mode {stat.S_IMODE(st.st_mode):o}); make it 0700")
        return None
    return root


# --------------------------------------------------------------------------- entries

def _digest(value_json) -> str:
    return hashlib.sha256(json.dumps(value_json, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _path(root: Path, step: str, key: str) -> Path:
    return root / f"step-{source_hash()[:12]}-{step}-{key[:32]}.json"


def load(step: str, key: str):
    """The stored JSON value of ``step`` under ``key``, or None (a miss: no entry, or
    one whose envelope, key or checksum does not match)."""
    root = usable_dir()
    if root is None:
        return None
    path = _path(root, step, key)
    try:
        data = read_small_file(path, MAX_ENTRY_BYTES)  # (not a FIFO, a symlink, a huge file)
        if data is None:
            return None
        entry = json.loads(data.decode("utf-8"))
    except (OSError, ValueError, RecursionError):
        return None
    if not (isinstance(entry, dict) and entry.get("format") == FORMAT and entry.get("step") == step
            and entry.get("key") == key and entry.get("sha256") == _digest(entry.get("value"))):
        return None
    try:
        os.utime(path)  # mark as used, for pruning
    except OSError:
        pass
    return entry["value"]


def store(step: str, key: str, value_json) -> None:
    """Write an entry of the JSON value ``value_json`` (temporary file and rename); on any
    failure, warn once and stop caching."""
    root = usable_dir()
    if root is None:
        return
    entry = {"format": FORMAT, "step": step, "key": key, "source": source_hash(),
             "sha256": _digest(value_json), "value": value_json}
    tmp = None
    try:
        _prune(root)
        fd, tmp = tempfile.mkstemp(dir=root, prefix=".entry-", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(entry, fh)
        os.replace(tmp, _path(root, step, key))
        tmp = None
    except OSError as exc:
        _refuse(root, f"cannot write to it ({exc.strerror or exc})")
    finally:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)


def load_text(step: str, key: str) -> str | None:
    """The text stored by :func:`store_text`, or None (a miss, or a value that is not text)."""
    value = load(step, key)
    if isinstance(value, dict) and len(value) == 1 and isinstance(value.get("str"), str):
        return value["str"]
    return None


def store_text(step: str, key: str, text: str) -> None:
    """:func:`store` of a text (a run-time table's JSON), as {"str": text}: the
    derivation cache's encoding of a string."""
    store(step, key, {"str": text})


# --------------------------------------------------------------------------- pruning

_ENTRY = re.compile(r"step-[0-9a-f]{12}-([A-Za-z0-9_]+)-([0-9a-f]{32})\.json")
_OLD_PICKLE = re.compile(r"step-[A-Za-z0-9_]+-[0-9a-f]{32}\.pkl")  # the format before JSON, never read again
_TEMPORARY = re.compile(r"\.entry-[a-z0-9_]{8}\.tmp")  # mkstemp's names in store()


def _ours(path: Path, name: str) -> bool:
    """Whether ``path`` is a file this cache wrote: its name one of the patterns above and,
    for an entry, its envelope the cache's (format, and the step and key its name says)."""
    match = _ENTRY.fullmatch(name)
    if match is None:
        return bool(_OLD_PICKLE.fullmatch(name) or _TEMPORARY.fullmatch(name))
    data = read_small_file(path, MAX_ENTRY_BYTES)
    try:
        entry = json.loads(data) if data is not None else None
    except ValueError:
        return False
    return (isinstance(entry, dict) and entry.get("format") == FORMAT and entry.get("step") == match[1]
            and isinstance(entry.get("key"), str) and entry["key"][:32] == match[2])


def _prune(root: Path) -> None:
    """Remove unused entries, other derivations' old entries, old pickles and stray temp
    files: only regular files of this user's that :func:`_ours` recognises, never
    anything else in the folder."""
    if str(root) in _pruned:
        return
    _pruned.add(str(root))
    now, day = time.time(), 86400.0
    mine = f"step-{source_hash()[:12]}-"
    for path in root.iterdir():
        try:
            st = path.lstat()
            if not stat.S_ISREG(st.st_mode) or (hasattr(os, "getuid") and st.st_uid != os.getuid()):
                continue
            age, name = now - st.st_mtime, path.name
            if name.endswith(".pkl"):
                stale = True
            elif name.endswith(".tmp"):
                stale = age > 3600
            else:
                stale = age > PRUNE_UNUSED_DAYS * day or (not name.startswith(mine) and age > PRUNE_OTHER_SOURCE_DAYS * day)
            if stale and _ours(path, name):
                path.unlink()
        except OSError:
            pass
