"""The derivation's step cache (see :mod:`.steps`): SymPy values as entries of the
on-disk cache (:mod:`roughdisks.store`, which keeps the folder, its checks, the JSON
envelope and pruning), and the checks made before a value is trusted.

An entry's value holds each SymPy expression as its ``srepr`` text.  Loading never
runs code: the text is parsed with :mod:`ast` and only a fixed set of SymPy
constructors is applied, to literal numbers and to what they built (strings only as
a Symbol's name or a Float's digits), a Symbol only of the engine's own
(:mod:`.symbols`), and nothing larger than the bounds of :func:`parse_srepr` (so a
name can never reach generated code as Python, and a planted ``10**10**10`` is
refused, not computed).  An entry that does not parse is a miss.
"""

from __future__ import annotations

import ast
import functools
import keyword

import sympy as sp

from .. import store as _store
# (the store's names that the derivation's callers and tests know by this module)
from ..store import FORMAT, CacheWarning, _digest, _pruned, cache_dir, source_hash, usable_dir  # noqa: F401
from . import symbols
from .averaging import J_asin, J_sqrt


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
    names = ("Add", "Mul", "Pow", "Symbol", "Integer", "Rational", "Float", "Tuple", "hyper",
             "sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "erfc", "Abs", "sign")
    return {**{n: getattr(sp, n) for n in names}, "J_asin": J_asin, "J_sqrt": J_sqrt}


@functools.lru_cache(maxsize=None)
def engine_symbols(extra: tuple = ()) -> dict[str, sp.Symbol]:
    """Name -> symbol, for every symbol a cached expression may hold: those of
    :mod:`.symbols` (``r`` among them: the cached steps') and the symbols ``extra`` that
    the loader of an entry names (the run-time modules' expressions:
    :func:`.writer.runtime_symbols`)."""
    found = [*vars(symbols).values(), *extra]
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


def _bounded(name: str, args: list, kwargs: dict, known: dict) -> None:
    """ValueError if calling constructor ``name`` on these would build more than the bounds allow."""
    for a in (*args, *kwargs.values()):
        if type(a) is int and a.bit_length() > MAX_BITS:
            raise ValueError(f"an integer of {a.bit_length()} bits")
    if name == "Symbol":
        if args[0] not in known:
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


def parse_srepr(text: str, extra: tuple = ()) -> sp.Basic:
    """Rebuild a SymPy object from its ``srepr`` text without evaluating code.

    Only the constructors of :func:`_constructors` are called, a Symbol only of
    the engine's own (:func:`engine_symbols`, with the ``extra`` symbols its loader
    names; with its own assumptions), and within the bounds above; anything else (names, attributes, strings elsewhere,
    operators, a foreign symbol, a huge number) raises ValueError.
    """
    if len(text) > MAX_TEXT:
        raise ValueError(f"an expression of {len(text)} characters")
    ctors, known = _constructors(), engine_symbols(tuple(extra))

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
            _bounded(name, args, kwargs, known)
            result = ctors[name](*args, **kwargs)
            if not isinstance(result, sp.Basic):
                raise ValueError(f"{name} did not build a SymPy object")
            if name == "Symbol" and result != known[result.name]:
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


def _decode(data, extra: tuple = ()):
    if not isinstance(data, dict) or len(data) != 1:
        raise ValueError("malformed cache entry")
    (kind, body), = data.items()
    if kind == "expr" and isinstance(body, str):
        return parse_srepr(body, extra)
    if kind == "str" and isinstance(body, str):
        return body
    if kind == "dict" and isinstance(body, list):
        return {_decode(k, extra): _decode(v, extra) for k, v in body}
    raise ValueError("malformed cache entry")


# --------------------------------------------------------------------------- entries

def load(step: str, key: str, extra: tuple = ()):
    """The cached value of ``step`` under ``key``, or None (a miss: see
    :func:`roughdisks.store.load`, and an entry that does not parse); ``extra``: the
    symbols besides :mod:`.symbols`' that its expressions may hold."""
    value_json = _store.load(step, key)
    if value_json is None:
        return None
    try:
        return _decode(value_json, extra)
    except (ValueError, TypeError, KeyError, RecursionError, SyntaxError, sp.SympifyError):
        return None


def store(step: str, key: str, value) -> None:
    """Write an entry (:func:`roughdisks.store.store`); on any failure, warn once and stop caching."""
    _store.store(step, key, _encode(value))
