"""Error of every rung of the approximation ladder against the exact model.

Computed when the code is generated, from the generated modules themselves
(the exact model's generated code is itself held to <= 1e-13 against mpmath
by the tests), and committed beside them as ``generated/ladder_errors.json``.
T21* and T22* carry the same factor 1/(s/D) in every rung, so their relative
errors do not depend on C; the grid is over epsilon only.
"""

from __future__ import annotations

import json

import numpy as np

OUTPUTS = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt")
GRID = np.linspace(0.0, 1.0, 1001)


def _load(source: str, name: str) -> dict:
    namespace: dict = {"__name__": f"roughdisks.generated.{name}"}
    exec(compile(source, f"<generated {name}>", "exec"), namespace)
    return namespace


def _sig(x: float) -> float:
    return float(f"{x:.3g}")


def ladder_errors(sources: dict[str, str], reference: str = "exact") -> dict:
    """{rung: {output: {max, median, eps_at_max}}} of |rung/exact - 1| over GRID."""
    ref = _load(sources[reference], reference)["evaluate"](GRID, 0.5, 0.906)
    table = {}
    for name, source in sources.items():
        out = _load(source, name)["evaluate"](GRID, 0.5, 0.906)
        row = {}
        for key in OUTPUTS:
            err = np.abs(np.asarray(out[key]) / ref[key] - 1.0)
            i = int(np.argmax(err))
            row[key] = {"max": _sig(err[i]), "median": _sig(float(np.median(err))),
                        "eps_at_max": float(GRID[i])}
        table[name] = row
    return table


def render(sources: dict[str, str]) -> str:
    """The committed JSON text (sorted keys, 3 significant digits: deterministic)."""
    data = {
        "description": "max and median relative error against the exact model over "
                       "epsilon in [0, 1] (1001 points); T21*, T22* errors are independent of C",
        "grid": {"epsilon": [0.0, 1.0], "points": len(GRID)},
        "rungs": ladder_errors(sources),
    }
    return json.dumps(data, indent=1, sort_keys=True) + "\n"
