"""The on-disk step cache (see :mod:`.steps`): where it lives, what an entry
holds, and the checks made before one is trusted.

Location: ``$ROUGHDISKS_CACHE_DIR``, else ``~/.cache/roughdisks``; the value
``off`` (any case), ``--no-cache`` on ``roughdisks derive``/``run``/``report``,
or a folder that fails the checks below turns caching off.

An entry is a JSON file: the step's name and full key, a sha256 of the stored
value, and the value itself, each SymPy expression as its ``srepr`` text.
Loading never runs code: the text is parsed with :mod:`ast` and only a fixed
set of SymPy constructors is applied, to literal numbers and to what they
built (strings only as a Symbol's name or a Float's digits), a Symbol only
of the engine's own (:mod:`.symbols`), and nothing larger than the bounds of
:func:`parse_srepr` (so a name can never reach generated code as Python, and
a planted ``10**10**10`` is refused, not computed).  Only a small regular
file of this user's is read (never a symlink, FIFO or device).  An entry
whose key or checksum does not match, or that does not parse, is a miss.

The folder is created 0700; one not owned by the user or writable by group
or others is refused, and so is one that cannot be created or written (a file
in its place, a read-only or full disk): the run goes on uncached after one
:class:`CacheWarning`.  Entries unused for 30 days, entries of other
versions of the derivation unused for a day, and stray temporary files are
pruned once per process, at the first write.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import keyword
import os
import re
import stat
import tempfile
import time
import warnings
from pathlib import Path

import sympy as sp

from ..files import read_small_file
from .config import ModelConfig

_SOURCE_DIR = Path(__file__).resolve().parent
FORMAT = 1
PRUNE_UNUSED_DAYS = 30
PRUNE_OTHER_SOURCE_DAYS = 1


class CacheWarning(UserWarning):
    """The derivation cache was refused or failed; the run goes on uncached."""


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """sha256 over the SymPy version and every ``*.py`` file of the derivation."""
    h = hashlib.sha256(f"sympy={sp.__version__}\n".encode())
    for path in sorted(_SOURCE_DIR.glob("*.py")):
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def inputs_hash(config: ModelConfig) -> str:
    """Hash of everything a derivation of ``config`` depends on (for the printed
    model, also the transcribed coefficients)."""
    text = f"{source_hash()}\n{config.key()}"
    if config.averages == "printed":
        from .printed import transcription_text

        text += "\n" + transcription_text()
    return hashlib.sha256(text.encode()).hexdigest()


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


# --------------------------------------------------------------------------- values as text

def _encode(value):
    if isinstance(value, sp.Basic):
        return {"expr": sp.srepr(value)}
    if isinstance(value, str):
        return {"str": value}
    if isinstance(value, dict):
        return {"dict": [[_encode(k), _encode(v)] for k, v in value.items()]}
    raise TypeError(f"cannot cache a {type(value).__name__}")


def _constructors() -> dict:
    from .averaging import J_asin, J_sqrt

    names = ("Add", "Mul", "Pow", "Symbol", "Integer", "Rational", "Float", "Tuple", "hyper",
             "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "erfc", "Abs", "sign")
    return {**{n: getattr(sp, n) for n in names}, "J_asin": J_asin, "J_sqrt": J_sqrt}


@functools.lru_cache(maxsize=1)
def engine_symbols() -> dict[str, sp.Symbol]:
    """Name -> symbol, for every symbol a cached expression may hold: those of
    :mod:`.symbols` (``r`` among them: the cached steps'), and those of the run-time
    modules' expressions (:mod:`.friction`, :mod:`.maxwell`, :mod:`.maxwell_walton`:
    their module-level symbols and moment symbols)."""
    from . import friction, maxwell, maxwell_walton, symbols

    found = [s for module in (symbols, friction, maxwell, maxwell_walton) for s in vars(module).values()]
    found += [*maxwell.moment_symbols().values(),
              *(s for region in ("stick", "slide", "signed") for module in (friction, maxwell_walton)
                for s in module.moment_symbols(region).values())]
    return {s.name: s for s in found
            if isinstance(s, sp.Symbol) and s.name.isidentifier() and not keyword.iskeyword(s.name)}


_CONSTANTS = {"pi": sp.pi, "E": sp.E, "I": sp.I, "oo": sp.oo, "zoo": sp.zoo, "nan": sp.nan}
_TAKES_TEXT = {"Symbol", "Float"}  # constructors whose first argument may be a string
# bounds on what an entry can make the reader build, far above what the derivation writes
# (measured over every model: expressions up to 8 kB of text, integers up to 55 bits,
# exponents up to 14, Floats of 53 bits), so a planted entry cannot hang it or exhaust memory
MAX_TEXT = 1 << 20  # characters of one expression
MAX_BITS = 256  # of a rational's numerator and denominator
MAX_EXPONENT = 64  # of a power's numerator and denominator
MAX_PRECISION = 1000  # bits of a Float
MAX_FLOAT_EXPONENT = 1100  # |binary exponent| of a nonzero Float (a double's: at most 1074)


def _bounded(name: str, args: list, kwargs: dict) -> None:
    """ValueError if calling constructor ``name`` on these would build more than the bounds allow."""
    for a in (*args, *kwargs.values()):
        if type(a) is int and a.bit_length() > MAX_BITS:
            raise ValueError(f"an integer of {a.bit_length()} bits")
    if name == "Symbol":
        if args[0] not in engine_symbols():
            raise ValueError(f"{args[0]!r}: not a symbol of the engine")
    elif name == "Float":
        if set(kwargs) - {"precision"} or not 0 < kwargs.get("precision", 53) <= MAX_PRECISION:
            raise ValueError("a Float's precision out of bounds")
    elif kwargs:
        raise ValueError(f"keyword argument to {name}")
    if name == "Pow" and len(args) == 2:
        exponent = args[1]
        if isinstance(exponent, sp.Rational) and max(abs(exponent.p), exponent.q) > MAX_EXPONENT:
            raise ValueError(f"a power of exponent {exponent}")


def parse_srepr(text: str) -> sp.Basic:
    """Rebuild a SymPy object from its ``srepr`` text without evaluating code.

    Only the constructors of :func:`_constructors` are called, a Symbol only of
    the engine's own (:func:`engine_symbols`, with its own assumptions), and within
    the bounds above; anything else (names, attributes, strings elsewhere,
    operators, a foreign symbol, a huge number) raises ValueError.
    """
    if len(text) > MAX_TEXT:
        raise ValueError(f"an expression of {len(text)} characters")
    ctors = _constructors()

    def build(node):
        if isinstance(node, ast.Constant) and type(node.value) in (int, bool):
            return node.value
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub) \
                and isinstance(node.operand, ast.Constant) and type(node.operand.value) is int:
            return -node.operand.value
        if isinstance(node, ast.Name) and node.id in _CONSTANTS:
            return _CONSTANTS[node.id]
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ctors:
            name = node.func.id
            args = []
            for i, a in enumerate(node.args):
                if isinstance(a, ast.Constant) and isinstance(a.value, str):
                    if i != 0 or name not in _TAKES_TEXT:
                        raise ValueError(f"string argument to {name}")
                    args.append(a.value)
                else:
                    args.append(build(a))
            if name in _TAKES_TEXT and not (args and isinstance(args[0], str)):
                raise ValueError(f"{name} without its text")
            kwargs = {}
            for kw in node.keywords:
                if kw.arg is None or not (isinstance(kw.value, ast.Constant) and type(kw.value.value) in (int, bool)):
                    raise ValueError(f"keyword argument to {name}")
                kwargs[kw.arg] = kw.value.value
            _bounded(name, args, kwargs)
            result = ctors[name](*args, **kwargs)
            if not isinstance(result, sp.Basic):
                raise ValueError(f"{name} did not build a SymPy object")
            if name == "Symbol" and result != engine_symbols()[result.name]:
                raise ValueError(f"{result.name!r}: not the engine's symbol of that name (assumptions)")
            if isinstance(result, sp.Rational) and max(abs(result.p), result.q).bit_length() > MAX_BITS:
                raise ValueError("a rational number out of bounds")
            if isinstance(result, sp.Float) and result._mpf_[1] and abs(result._mpf_[2] + result._mpf_[3]) > MAX_FLOAT_EXPONENT:
                raise ValueError("a Float out of bounds")
            return result
        raise ValueError(f"unexpected {type(node).__name__} in a cache entry")

    result = build(ast.parse(text, mode="eval").body)
    if not isinstance(result, sp.Basic):
        raise ValueError("a cache entry's expression is not a SymPy object")
    return result


def _decode(data):
    if not isinstance(data, dict) or len(data) != 1:
        raise ValueError("malformed cache entry")
    (kind, body), = data.items()
    if kind == "expr" and isinstance(body, str):
        return parse_srepr(body)
    if kind == "str" and isinstance(body, str):
        return body
    if kind == "dict" and isinstance(body, list):
        return {_decode(k): _decode(v) for k, v in body}
    raise ValueError("malformed cache entry")


def _digest(value_json) -> str:
    return hashlib.sha256(json.dumps(value_json, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


# --------------------------------------------------------------------------- entries

def _path(root: Path, step: str, key: str) -> Path:
    return root / f"step-{source_hash()[:12]}-{step}-{key[:32]}.json"


MAX_ENTRY_BYTES = 4 << 20  # the largest entry written: a run-time table, about 170 kB


def load(step: str, key: str):
    """The cached value of ``step`` under ``key``, or None (a miss)."""
    root = usable_dir()
    if root is None:
        return None
    path = _path(root, step, key)
    try:
        data = read_small_file(path, MAX_ENTRY_BYTES)  # (not a FIFO, a symlink, a huge file)
        if data is None:
            return None
        entry = json.loads(data.decode("utf-8"))
        if not (isinstance(entry, dict) and entry.get("format") == FORMAT and entry.get("step") == step
                and entry.get("key") == key and entry.get("sha256") == _digest(entry.get("value"))):
            return None
        value = _decode(entry["value"])
    except (OSError, ValueError, TypeError, KeyError, RecursionError, SyntaxError, sp.SympifyError):
        return None
    try:
        os.utime(path)  # mark as used, for pruning
    except OSError:
        pass
    return value


def store(step: str, key: str, value) -> None:
    """Write an entry (temporary file and rename); on any failure, warn once and stop caching."""
    root = usable_dir()
    if root is None:
        return
    value_json = _encode(value)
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
