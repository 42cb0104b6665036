"""Speed benchmarks (pytest-benchmark), not part of the test suite:

    python -m pytest benchmarks --benchmark-only

Each group is measured in one run; pytest-benchmark prints every entry's
ratio to the fastest of its group in parentheses.  Targets (issue 4): the
generated `paper` evaluate within 1.5x of the hand-written printed formulas,
`exact` within 3x of `paper`, one scalar call under 20 us; issue 29: numba
`paper` and `exact` with out= within 1.5x of the np.copyto floor (the same
measure in five separate processes: benchmarks/floor.py).
"""

import numpy as np
import pytest

from roughdisks import Result, evaluate
from roughdisks.models import load_model
from roughdisks.report import SIX, printed_formulas

N = 10**6
rng = np.random.default_rng(0)
EPS = rng.uniform(0, 1, N)
C = rng.uniform(0.05, 0.85, N)


@pytest.mark.benchmark(group="vectorised 1e6 points")
def test_hand_written_printed_formulas(benchmark):
    benchmark(printed_formulas, EPS, C)


@pytest.mark.benchmark(group="vectorised 1e6 points")
@pytest.mark.parametrize("model", ["paper", "series_r8", "exact"])
def test_generated_evaluate(benchmark, model):
    benchmark(load_model(model).evaluate, EPS, C, 0.906)


@pytest.mark.benchmark(group="six outputs, 1e6 points")
def test_hand_written_six_printed_formulas(benchmark):
    benchmark(printed_formulas, EPS, C, nine=False)


@pytest.mark.benchmark(group="six outputs, 1e6 points")
def test_api_six_outputs(benchmark):
    benchmark(evaluate, EPS, C, model="paper", outputs=SIX)


SOURCES = [np.random.default_rng(k).random(N) for k in range(9)]
TARGETS = [np.empty(N) for _ in range(9)]


def copy_nine():
    for src, dst in zip(SOURCES, TARGETS):
        np.copyto(dst, src)


@pytest.mark.benchmark(group="numba against the memory floor, 1e6 points")
def test_memory_floor_copyto_nine_arrays(benchmark):
    benchmark(copy_nine)


@pytest.mark.benchmark(group="numba against the memory floor, 1e6 points")
@pytest.mark.parametrize("model", ["paper", "exact"])
def test_numba_backend(benchmark, model):
    evaluate(EPS[:10], C[:10], model=model, backend="numba")  # compile (or load the cached compile) first
    benchmark(evaluate, EPS, C, model=model, backend="numba")


@pytest.mark.benchmark(group="numba against the memory floor, 1e6 points")
@pytest.mark.parametrize("model", ["paper", "exact"])
def test_numba_backend_out(benchmark, model):
    """out=: the caller's nine arrays, made once (no allocation, no page faults per call)."""
    out = {name: np.empty(N) for name in Result.__dataclass_fields__}
    evaluate(EPS[:10], C[:10], model=model, backend="numba")
    benchmark(evaluate, EPS, C, model=model, backend="numba", out=out)


@pytest.mark.benchmark(group="scalar call")
@pytest.mark.parametrize("model", ["paper", "exact"])
def test_scalar_generated(benchmark, model):
    benchmark(load_model(model).evaluate, 0.8, 0.5, 0.906)


@pytest.mark.benchmark(group="scalar call")
def test_scalar_api(benchmark):
    benchmark(evaluate, 0.8, 0.5)
