"""Error of every rung of the approximation ladder against the exact model.

Computed when the code is generated, from the generated modules themselves,
against the generated exact model, whose own row is its float64 error against
its derived relations evaluated at 30 digits; committed beside them as
``generated/ladder_errors.json``.
T21* and T22* carry the same factor 1/(s/D) in every rung, so their relative
errors do not depend on C; the grid is over epsilon only.
"""

from __future__ import annotations

import json

import mpmath as mp
import numpy as np

from .codegen import load_source
from .config import EXACT
from .precise import relations_mp

OUTPUTS = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt")
GRID = np.linspace(0.0, 1.0, 1001)
#: epsilon bins [k/BINS, (k+1)/BINS] for the per-range maxima that scenes read
BINS = 20


def _sig(x: float) -> float:
    return float(f"{x:.3g}")


def _row(grid, err_by_output) -> dict:
    edges = np.linspace(0.0, 1.0, BINS + 1)
    row = {}
    for key, err in err_by_output.items():
        i = int(np.argmax(err))
        bins = [_sig(float(err[(grid >= lo) & (grid <= hi)].max())) for lo, hi in zip(edges, edges[1:])]
        row[key] = {"max": _sig(err[i]), "median": _sig(float(np.median(err))),
                    "eps_at_max": float(grid[i]), "bins": bins}
    return row


def exact_errors(module, points: int = 101) -> dict:
    """The exact model's own float64 error against its derived relations at 30 digits."""
    grid = np.linspace(0.0, 1.0, points)
    ref = relations_mp(EXACT)
    out = module.evaluate(grid, 0.5, 0.906)
    errs = {}
    with mp.workdps(30):
        for key in OUTPUTS:
            exact = [ref[key](mp.mpf(float(e)), mp.mpf(0.5), mp.mpf(0.906)) for e in grid]
            errs[key] = np.array([float(abs(mp.mpf(float(v)) / x - 1)) for v, x in zip(out[key], exact)])
    return _row(grid, errs)


def ladder_errors(sources: dict[str, str], reference: str = "exact") -> dict:
    """{rung: {output: {max, median, eps_at_max, bins}}} of |rung/exact - 1| over
    GRID; ``bins`` holds the maximum over each closed epsilon bin of width 1/BINS.
    The exact model's own row is its error against 30-digit evaluation."""
    ref_module = load_source(sources[reference], reference)
    ref = ref_module.evaluate(GRID, 0.5, 0.906)
    table = {}
    for name, source in sources.items():
        if name == reference:
            table[name] = exact_errors(ref_module)
            continue
        out = load_source(source, name).evaluate(GRID, 0.5, 0.906)
        table[name] = _row(GRID, {k: np.abs(np.asarray(out[k]) / ref[k] - 1.0) for k in OUTPUTS})
    return table


def render(sources: dict[str, str]) -> str:
    """The committed JSON text (sorted keys, 3 significant digits: deterministic)."""
    data = {
        "description": "max and median relative error against the exact model over "
                       "epsilon in [0, 1] (1001 points); T21*, T22* errors are independent of C",
        "grid": {"epsilon": [0.0, 1.0], "points": len(GRID), "bins": BINS},
        "rungs": ladder_errors(sources),
    }
    return json.dumps(data, indent=1, sort_keys=True) + "\n"
