"""The per-law values of the most recently used (epsilon, mu, K, B), kept between
calls (a solver's later calls at the same materials and a new C look up instead of
solving); shared by threads under a lock.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from functools import lru_cache


def _averages(enskog: bool) -> tuple:
    """The averages the outputs need (:func:`_law_outputs`): Enskog's rate its flux ones too."""
    return ("dM1", "dM2", "dE") + (("flux", "dM1_sin", "dM2_sin") if enskog else ())


#: the per-law values of the KEEP most recently used (epsilon, mu, K, B) with their
#: closure choices (all choices together), kept between calls (a solver's later calls, at the same materials and a new
#: C, then look up instead of solving): (:func:`_law_tag`, e, mu, K, B) -> floats in the
#: order of :func:`_kept_keys`
_KEPT: OrderedDict = OrderedDict()
KEEP = 4096
#: held while _KEPT is read or changed (threads share it: a solver's dask or thread pool)
_KEPT_LOCK = threading.Lock()


def _law_tag(gen, choices, spin: bool) -> tuple:
    """What besides (epsilon, mu, K, B) sets the kept values: the generated module (the
    weighting, the distribution, the Maxwellian's finite-mu form), spins, rate, and whether w is in."""
    return gen.__name__, choices.spins, choices.rate, spin


@lru_cache(maxsize=None)
def _kept_keys(enskog: bool, spin: bool) -> tuple:
    """The per-law values :data:`_KEPT` holds, in order."""
    return ("R",) + _averages(enskog) + (("w",) if spin else ())


def _recall(row: tuple) -> list | None:
    """The kept values of ``row``, now the most recent, or None."""
    with _KEPT_LOCK:
        values = _KEPT.get(row)
        if values is not None:
            _KEPT.move_to_end(row)
    return values


def _keep(row: tuple, values: list) -> list:
    """Keep ``values`` for ``row`` (not where e, mu, K or B is NaN), the oldest dropped past KEEP."""
    if all(x == x for x in row[1:]):
        with _KEPT_LOCK:
            _KEPT[row] = values
            while len(_KEPT) > KEEP:
                _KEPT.popitem(last=False)
    return values
