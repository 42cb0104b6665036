"""Input checks shared by the public functions: a real number or array as float64, and its
range, refused with a one-line ValueError naming the parameter, its valid range and (for an
array) the first bad index and value."""

from __future__ import annotations

import math
import numbers

import numpy as np


def _as_float_array(name: str, value) -> np.ndarray:
    """float64 view of a real number or array; ValueError naming ``name`` otherwise.

    Refused: strings, bytes, booleans (also inside a list, also as numpy arrays),
    complex numbers, None, masked arrays (also inside a list: their mask would be
    lost; fill them first), and integers too large for a float.
    """
    masked = "is" if isinstance(value, np.ma.MaskedArray) else "holds" if (
        isinstance(value, (list, tuple)) and _holds(value, _is_masked)) else None
    if masked:
        raise ValueError(f"{name} {masked} a masked array; pass numpy.ma.filled({name}, numpy.nan) so that "
                         "masked points give NaN")
    try:
        raw = np.asarray(value)
        if raw.dtype.kind not in "iufO":  # rejects strings, bytes, booleans, complex
            raise TypeError
        if raw.dtype.kind == "O" or (raw.dtype.kind in "iuf" and not isinstance(value, np.ndarray)
                                     and raw.ndim > 0 and _holds(value, _is_bool)):
            if not all(isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))
                       for x in np.asarray(value, dtype=object).ravel()):
                raise TypeError
        return raw.astype(np.float64, copy=False)
    except OverflowError:
        raise ValueError(f"{name} must be a finite real number; got an integer too large for a float") from None
    except (TypeError, ValueError):  # the message only now: repr of a large array costs milliseconds
        raise ValueError(f"{name} must be a real number or an array of real numbers; got {value!r}") from None


def _is_bool(value) -> bool:
    """A boolean (numpy would turn it into 0 or 1), also as a numpy array of booleans."""
    return isinstance(value, (bool, np.bool_)) or (isinstance(value, np.ndarray) and value.dtype.kind == "b")


def _is_masked(value) -> bool:
    """A masked array (numpy would drop its mask when it sits in a list)."""
    return isinstance(value, np.ma.MaskedArray)


def _holds(value, test) -> bool:
    """Whether ``value`` or, nested, a list or tuple in it holds an entry passing ``test``."""
    if test(value):
        return True
    return isinstance(value, (list, tuple)) and any(_holds(v, test) for v in value)


def format_bound(x: float) -> str:
    """A range bound printed exactly (shortest round-trip form: 0.906, 0.9068996821171089, 1)."""
    text = repr(float(x))
    return text[:-2] if text.endswith(".0") else text


def _check_range(name: str, arr: np.ndarray, lo: float, hi: float, lo_open: bool, hi_open: bool,
                 allow_nan: bool = True, allow_inf: bool = False) -> None:
    """Raise ValueError naming ``name``, its range and the first bad entry."""
    if arr.size:  # fast path: two reductions (NaN makes both comparisons false: the full check then)
        a, b = arr.min(), arr.max()
        if (a > lo if lo_open else a >= lo) and (b < hi if hi_open else b <= hi) and (
                allow_inf or (math.isfinite(a) and math.isfinite(b))):
            return
    with np.errstate(invalid="ignore"):
        bad = (arr <= lo if lo_open else arr < lo) | (arr >= hi if hi_open else arr > hi)
        if not allow_inf:
            bad |= np.isinf(arr)
        if not allow_nan:
            bad |= np.isnan(arr)
    if bad.any():
        rng = f"{'(' if lo_open else '['}{format_bound(lo)}, {format_bound(hi)}{')' if hi_open else ']'}"
        if arr.ndim == 0:
            raise ValueError(f"{name} must be in {rng}; got {arr.item()!r}")
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError(f"{name} must be in {rng}; got {arr[idx].item()!r} at index {idx}")


_SCALARS = (float, int)

#: the contact law's computable ranges (:func:`_contact`): mu = 0 or mu >= MU_MIN,
#: B <= B_MAX or B = 1, K >= K_MIN (K^2 stays a normal number in the sliding terms)
MU_MIN, B_MAX, K_MIN = 1e-6, 0.999, 1e-100


def _refuse_between(name: str, value, lo: float, hi: float, valid: str) -> None:
    """ValueError naming ``name``, its valid range and the first entry strictly between lo and hi."""
    arr = np.asarray(value)
    bad = (arr > lo) & (arr < hi)
    if bad.any():
        if arr.ndim == 0:
            raise ValueError(f"{name} must be {valid}; got {arr.item()!r}")
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError(f"{name} must be {valid}; got {arr[idx].item()!r} at index {idx}")


def _real(name: str, value, lo: float, hi: float, lo_open: bool, hi_open: bool, allow_inf: bool = False):
    """``value`` checked as by :func:`_check_range`: a float where it is a Python number in
    the range (the scalar fast path), else a float64 array (NaN allowed)."""
    if type(value) is int and abs(value) > 2**1023:  # float() may overflow
        try:
            float(value)
        except OverflowError:
            raise ValueError(f"{name} must be a finite real number; got an integer too large for a float") from None
    if type(value) in _SCALARS and (lo < value if lo_open else lo <= value) and (
            value < hi if hi_open else value <= hi) and (allow_inf or math.isfinite(value)):
        return float(value)
    arr = _as_float_array(name, value)
    _check_range(name, arr, lo, hi, lo_open, hi_open, allow_inf=allow_inf)
    return arr
