"""``roughdisks report``: speed against error for every rung and reference.

Writes, atomically, ``report.md`` (tables) and ``speed_vs_error.png`` (error
against time per point, log-log, Pareto front) into the output folder.
Accuracy is measured against the exact model's derived relations evaluated
at 30 digits (themselves checked against 30-digit quadrature of the raw
collision integrals by the test suite).  Times are medians of repeated
timeit runs in this process; the machine is stated in the report.
"""

from __future__ import annotations

import contextlib
import itertools
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from . import friction, references
from .api import Result, evaluate
from .files import OutputFolder, check_folder, write_file
from .models import available_models, load_model

OUTPUTS = ("v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt")
CO = 0.906


@dataclass(frozen=True)
class Settings:
    """How hard the report works (``--quick`` shrinks everything, for smoke tests)."""

    points: int = 10**6
    repeats: int = 7
    scalar_calls: int = 2000
    grid: int = 101
    concentrations: tuple = (0.1, 0.5, 0.85)
    mc_sizes: tuple = (10**4, 10**6)
    quadrature_eps: tuple = (0.8,)
    derive_repeats: int = 3
    #: time the run-time closure choices at finite mu too (most build a plane table)
    finite_mu_closures: bool = True
    friction_points: int = 10**5
    #: distinct (eps, mu) shared by the friction batch (at least TABLE_MIN_DISTINCT = 64
    #: builds the run-time tables, about 100 s in an empty cache)
    friction_combos: int = 100
    #: distinct random (eps, C) of the kinetic model's batch, and its scalar calls (each a solve)
    kinetic_points: int = 200  # at least kinetic_table.TABLE_MIN: the batch builds its law's table
    kinetic_calls: int = 20
    #: whether the targets are judged (full sizes); at --quick sizes the ratios mean nothing
    judged: bool = True


QUICK = Settings(points=10**4, repeats=3, scalar_calls=20, grid=11, mc_sizes=(10**3, 10**4),
                 quadrature_eps=(), derive_repeats=0, friction_points=30, friction_combos=10,
                 finite_mu_closures=False, kinetic_points=10, kinetic_calls=2, judged=False)


@dataclass
class Row:
    name: str
    kind: str  # "rung" or "reference"
    t_vector: dict = field(default_factory=dict)  # output -> s per point (vectorised)
    t_scalar: dict = field(default_factory=dict)  # output -> s per call
    err: dict = field(default_factory=dict)  # output -> (max, median, worst point)
    pareto: bool = False

    @property
    def t_evaluate(self) -> float:
        return self.t_vector["evaluate"]

    @property
    def worst_error(self) -> float:
        return max(e[0] for e in self.err.values())


def median_time(fn, number: int, repeats: int) -> float:
    return statistics.median(timeit.repeat(fn, number=number, repeat=repeats)) / number


def exact_relations() -> dict:
    """The exact model's derived relations as 30-digit-capable mpmath functions."""
    from .derivation import precise
    from .derivation.config import EXACT

    return precise.relations_mp(EXACT)


def reference_values(f: dict, eps, concentrations) -> dict:
    """{output: {C: exact values at eps}} at 30 digits (T21*, T22* at each C, the rest at 0.5)."""
    import mpmath as mp

    ref = {}
    with mp.workdps(30):
        for name in OUTPUTS:
            cs = concentrations if name.startswith("T2") else (0.5,)
            ref[name] = {C: np.array([float(f[name](mp.mpf(e), mp.mpf(C), mp.mpf(CO))) for e in eps]) for C in cs}
    return ref


def errors(values_at, eps, ref) -> dict:
    """{output: (max rel err, median rel err, worst (eps, C))} of values_at(name, eps, C)."""
    out = {}
    for name, by_c in ref.items():
        errs, where = [], []
        for C, r in by_c.items():
            v = np.asarray(values_at(name, eps, C), dtype=float)
            e = np.abs(v / r - 1)
            errs.append(e)
            where += [(float(x), C) for x in np.broadcast_to(eps, e.shape)]
        allerr = np.concatenate(errs)
        i = int(np.argmax(allerr))
        out[name] = (float(allerr[i]), float(np.median(allerr)), where[i])
    return out


def time_rung(name: str, s: Settings, rng) -> Row:
    mod = load_model(name)
    eps = rng.uniform(0, 1, s.points)
    C = rng.uniform(0.05, 0.85, s.points)
    row = Row(name, "rung")
    for out in OUTPUTS + ("evaluate",):
        fn = getattr(mod, out)
        args = (eps, C, CO) if out in ("T21_star", "T22_star", "evaluate") else (eps,)
        sargs = (0.8, 0.5, CO) if len(args) == 3 else (0.8,)
        fn(*args)  # warm-up: first-touch page faults are not the model's cost
        row.t_vector[out] = median_time(lambda: fn(*args), 1, s.repeats) / s.points
        row.t_scalar[out] = median_time(lambda: fn(*sargs), s.scalar_calls, s.repeats)
    return row


def printed_formulas(eps, C, Co=CO, nine: bool = True):
    """A hand-written numpy implementation of the printed formulas (the baseline):
    the same nine outputs as a generated ``evaluate`` (six with ``nine=False``:
    R, v', w', T21*, T22*, Tr/Tt), from eq 16, 23, 25, 32, 33, 34 (with 0.386),
    36 and 38."""
    e2 = eps * eps
    den = 0.386 - 0.244 * e2
    v2 = (0.0261 * e2 + 0.106 * eps + 0.0776) / den
    v = np.sqrt(v2)
    inv_gap = 1 / (np.sqrt(Co / C) - 1)
    dM1 = 0.106 * eps + 0.124
    out = {
        "R": 1 / (2 * np.sqrt(2) * v),
        "v_prime": v,
        "w_prime": np.sqrt((-0.0038 * e2 + 0.109 * eps + 0.128) / den),
        "T21_star": dM1 * v * inv_gap,
        "T22_star": (((0.0075 * eps + 0.035) * eps + 0.053) * eps + 0.027) / den * inv_gap,
        "Tr_over_Tt": (0.06 - 0.04 * e2) / ((0.3 * eps + 1.1) * eps + 0.8) + 0.128,
    }
    if nine:
        out.update(delta_M1=dM1, delta_M2=-(0.012 / v + 0.287 * (1 + eps) * v), delta_E=0.0464 - 0.0261 * e2 + v2 * den)
    return out


SIX = ("R", "v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt")


def reference_rows(s: Settings, f: dict) -> list[Row]:
    """Monte Carlo at each size, and 30-digit raw quadrature, closed by eq 14."""
    rows = []
    routes = [(f"monte_carlo_{n:.0e}".replace("+0", ""), lambda R, e, n=n: references.monte_carlo(R, e, n, seed=1)[0])
              for n in s.mc_sizes]
    if s.quadrature_eps:
        routes.append(("mpmath_quadrature_30", lambda R, e: {k: float(v) for k, v in
                                                              references.mp_averages(R, e, dps=30).items()}))
    for name, route in routes:
        pts = s.quadrature_eps if name.startswith("mpmath") else (0.2, 0.5, 0.8)
        t0 = time.perf_counter()
        vals = [references.outputs(route, e) for e in pts]
        per_point = (time.perf_counter() - t0) / len(pts)
        row = Row(name, "reference")
        for out in OUTPUTS + ("evaluate",):
            row.t_vector[out] = per_point
            row.t_scalar[out] = per_point
        sub = np.array(pts)
        sub_ref = reference_values(f, sub, s.concentrations)
        scale = {C: ((CO / 0.5) ** 0.5 - 1) / ((CO / C) ** 0.5 - 1) for C in s.concentrations}

        def values_at(out, _eps, C):
            v = np.array([d[out] for d in vals])
            return v * scale[C] if out.startswith("T2") else v

        row.err = errors(values_at, sub, sub_ref)
        rows.append(row)
    return rows


def mark_pareto(rows: list[Row]) -> None:
    """A row is on the front when no other is both faster and more accurate."""
    for a in rows:
        a.pareto = not any(
            (b.t_evaluate <= a.t_evaluate and b.worst_error <= a.worst_error)
            and (b.t_evaluate < a.t_evaluate or b.worst_error < a.worst_error)
            for b in rows if b is not a
        )


def derive_times(s: Settings) -> dict:
    """Median wall time of `roughdisks derive` (all models), cold and warm cache."""
    if not s.derive_repeats:
        return {}
    cold, warm = [], []
    for _ in range(s.derive_repeats):
        with tempfile.TemporaryDirectory() as tmp:
            env = {**os.environ, "ROUGHDISKS_CACHE_DIR": os.path.join(tmp, "cache")}
            cmd = [sys.executable, "-m", "roughdisks.cli", "derive", "--out", os.path.join(tmp, "gen")]
            for bucket in (cold, warm):
                t0 = time.perf_counter()
                subprocess.run(cmd, check=True, env=env, capture_output=True)
                bucket.append(time.perf_counter() - t0)
    return {"cold": statistics.median(cold), "warm": statistics.median(warm)}


def targets(s: Settings, rng) -> dict:
    eps = rng.uniform(0, 1, s.points)
    C = rng.uniform(0.05, 0.85, s.points)
    paper, exact = load_model("paper"), load_model("exact")
    t_hand = median_time(lambda: printed_formulas(eps, C), 1, s.repeats)
    t_paper = median_time(lambda: paper.evaluate(eps, C, CO), 1, s.repeats)
    t_exact = median_time(lambda: exact.evaluate(eps, C, CO), 1, s.repeats)
    t_api = median_time(lambda: evaluate(0.8, 0.5), s.scalar_calls, s.repeats)
    t_gen = median_time(lambda: paper.evaluate(0.8, 0.5, CO), s.scalar_calls, s.repeats)
    t_hand6 = median_time(lambda: printed_formulas(eps, C, nine=False), 1, s.repeats)
    t_six = median_time(lambda: evaluate(eps, C, model="paper", outputs=SIX), 1, s.repeats)
    try:
        import numba  # noqa: F401  (the numba extra)
    except ImportError:
        return {NO_NUMBA: (None, None), **_numpy_targets(t_paper, t_hand, t_six, t_hand6, t_exact, t_gen, t_api)}
    numba_rows, fl = {}, numba_against_floor(eps, C, s.repeats)
    for model in NUMBA_MODELS:
        numba_rows[f"numba {model}, out= (the caller's arrays) / memory floor (np.copyto of nine arrays)"] = (
            fl[model, "out"], 1.5)
        numba_rows[f"numba {model}, fresh outputs / memory floor"] = (fl[model, "fresh"], 2.5)
        numba_rows[f"numba {model}: first call in this process, compile or cached load (s)"] = (fl[model, "compile"],
                                                                                               None)
    return {**numba_rows, **_numpy_targets(t_paper, t_hand, t_six, t_hand6, t_exact, t_gen, t_api)}


#: the targets table's row when numba is not installed (a base install)
NO_NUMBA = 'numba rows: skipped, numba is not installed (the numba extra: pip install ".[numba]" in a checkout)'


def _numpy_targets(t_paper, t_hand, t_six, t_hand6, t_exact, t_gen, t_api) -> dict:
    return {"paper / hand-written printed formulas (vectorised)": (t_paper / t_hand, 1.5),
            "roughdisks.evaluate(outputs=six) / hand-written six (vectorised)": (t_six / t_hand6, 1.5),
            "exact / paper (vectorised)": (t_exact / t_paper, 3.0),
            "scalar generated paper.evaluate (us)": (t_gen * 1e6, 20.0),
            "scalar roughdisks.evaluate (us)": (t_api * 1e6, 20.0)}


NUMBA_MODELS = ("paper", "exact")


def numba_against_floor(eps, C, repeats: int) -> dict:
    """evaluate(eps, C, backend="numba") at the report's law, for each of NUMBA_MODELS, with
    fresh outputs and with out= (the caller's nine arrays, made once), against the memory
    floor, np.copyto of nine float64 arrays of the same size (as many writes as the
    outputs, nine reads): {"floor": s per copy, (model, "fresh"|"out"): the ratio to the
    floor, (model, "compile"): s of the first call}.  Each of ``repeats`` rounds times
    every case right after a floor of its own; a ratio is the median over the rounds of
    case / its floor (paired, so a change of the machine's load between rounds cancels)."""
    n = np.size(eps)
    gen = np.random.default_rng(1)
    sources, copies = [gen.random(n) for _ in range(9)], [np.empty(n) for _ in range(9)]

    def floor():
        for x, d in zip(sources, copies):
            np.copyto(d, x)

    cases, found = {}, {}
    for model in NUMBA_MODELS:
        t0 = time.perf_counter()
        evaluate(eps[:10], C[:10], model=model, backend="numba")
        found[model, "compile"] = time.perf_counter() - t0
        mine = {k: np.empty(n) for k in Result.__dataclass_fields__}
        cases[model, "fresh"] = lambda m=model: evaluate(eps, C, model=m, backend="numba")
        cases[model, "out"] = lambda m=model, o=mine: evaluate(eps, C, model=m, backend="numba", out=o)
    for fn in (floor, *cases.values()):  # untimed: page faults of the first large arrays, the floor's too
        fn()
    floors, ratios = [], {k: [] for k in cases}
    for _ in range(repeats):
        for k, fn in cases.items():
            floors.append(timeit.timeit(floor, number=1))
            ratios[k].append(timeit.timeit(fn, number=1) / floors[-1])
    return {**found, "floor": statistics.median(floors), **{k: statistics.median(v) for k, v in ratios.items()}}


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import sympy

    return (f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"numpy {np.__version__}, sympy {sympy.__version__}, {time.strftime('%Y-%m-%d')}")


#: the outputs that need no eq 9 solve with Walton's law (all but friction.SPIN_OUTPUTS)
STRESSES = tuple(f.name for f in fields(Result) if f.name not in friction.SPIN_OUTPUTS)


@contextlib.contextmanager
def _empty_cache():
    """ROUGHDISKS_CACHE_DIR set to a new empty folder for the block (a build timed from
    nothing), then put back as it was."""
    old = os.environ.get("ROUGHDISKS_CACHE_DIR")
    try:
        with tempfile.TemporaryDirectory() as empty:
            os.environ["ROUGHDISKS_CACHE_DIR"] = empty
            yield
    finally:
        os.environ.pop("ROUGHDISKS_CACHE_DIR") if old is None else os.environ.update(ROUGHDISKS_CACHE_DIR=old)


def friction_measures(s: Settings, rng) -> dict:
    """Walton's law (evaluate(model="exact", mu=...)): time against exact on the same
    points, sharing friction_combos distinct (eps, mu) and all distinct, all outputs and
    the stresses alone (STRESSES: no eq 9), after a first call; the first calls' times
    in an empty cache (the stresses build the plane table, all outputs the tables of w
    too); its error at mu = 1e300 against exact (the infinite-friction limit)."""
    n, k = s.friction_points, s.friction_combos
    eps, C = rng.uniform(0, 1, n), rng.uniform(0.05, 0.85, n)
    combos = rng.integers(0, k, n)
    eps_k, mu_k = rng.uniform(0, 1, k)[combos], 10 ** rng.uniform(-2, 1, k)[combos]
    mu_n = 10 ** rng.uniform(-2, 1, n)
    with _empty_cache():  # the builds, timed in an empty cache (kept in memory after)
        friction.forget()
        t0 = time.perf_counter()
        evaluate(eps_k, C, model="exact", mu=mu_k, outputs=STRESSES)
        t1 = time.perf_counter()
        evaluate(eps_k, C, model="exact", mu=mu_k)
        t_build, t_build_w = t1 - t0, time.perf_counter() - t1
    evaluate(eps, C, model="exact", mu=mu_n)  # the first call (no build: the same (B, K))
    t_exact = median_time(lambda: evaluate(eps, C, model="exact"), 1, s.repeats)
    t_k = median_time(unkept(lambda: evaluate(eps_k, C, model="exact", mu=mu_k)), 1, s.repeats)
    t_ks = median_time(unkept(lambda: evaluate(eps_k, C, model="exact", mu=mu_k, outputs=STRESSES)), 1, s.repeats)
    t_kept = median_time(lambda: evaluate(eps_k, C, model="exact", mu=mu_k), 1, s.repeats)
    t_n = median_time(lambda: evaluate(eps, C, model="exact", mu=mu_n), 1, s.repeats)
    t_ns = median_time(lambda: evaluate(eps, C, model="exact", mu=mu_n, outputs=STRESSES), 1, s.repeats)
    grid = np.linspace(0, 1, s.grid)
    ref, lim = evaluate(grid, 0.5, model="exact"), evaluate(grid, 0.5, model="exact", mu=1e300, B=1e-300)
    err = max(float(np.max(np.abs(getattr(lim, o) / getattr(ref, o) - 1))) for o in OUTPUTS)
    return {"n": n, "k": k, "t_exact": t_exact / n, "t_k": t_k / n, "ratio_k": t_k / t_exact,
            "t_ks": t_ks / n, "ratio_ks": t_ks / t_exact, "t_n": t_n / n, "ratio_n": t_n / t_exact,
            "t_ns": t_ns / n, "ratio_ns": t_ns / t_exact, "err_limit": err, "t_build": t_build,
            "t_build_w": t_build_w, "t_kept": t_kept / n, "ratio_kept": t_kept / t_exact}


def unkept(fn):
    """``fn`` called after forgetting the per-law values kept by earlier calls
    (friction.forget): the cost of a call at (epsilon, mu) not met before."""
    def call():
        friction.forget(tables=False)
        return fn()
    return call


#: the closure choices timed by :func:`closure_measures` (issue 13): name -> evaluate keywords
CLOSURES = {
    "`exact_flux` (generated; at finite μ `weighting=\"flux\"`)": {"model": "exact", "weighting": "flux"},
    "`distribution=\"maxwellian\"`": {"model": "exact", "distribution": "maxwellian"},
    "`spins=\"fluctuating\"`": {"model": "exact", "spins": "fluctuating"},
    "`weighting=\"flux\", rate=\"enskog\"`": {"model": "exact", "weighting": "flux", "rate": "enskog"},
    "`weighting=\"flux\", rate=\"enskog\", distribution=\"maxwellian\"`":
        {"model": "exact", "weighting": "flux", "rate": "enskog", "distribution": "maxwellian"},
    "`model=\"exact_flux_maxwellian\"`": {"model": "exact_flux_maxwellian"},
}


def closure_measures(s: Settings, rng) -> dict:
    """The closure choices: time on friction_points points sharing _shared(s) values of epsilon
    at mu = inf, and (those the run-time path takes) sharing as many distinct (epsilon, mu),
    after a first call (which builds the run-time tables), against exact on the same
    points; and scalar calls (Python numbers) at mu = inf against exact's scalar call:
    at one (epsilon, mu) with C changing from call to call (a solver's cells), and at a
    new epsilon every call (only where the batch built the tables).  {name: {"t", "ratio",
    "finite", "scalar_same", "scalar_new"}} (s per point, x exact, x exact at finite mu or
    None, x exact's scalar call twice, the last None without tables)."""
    n, calls, k = s.friction_points, s.scalar_calls, _shared(s)
    pick = rng.permutation(np.arange(n) % k)  # each of the k values used
    eps, C = rng.uniform(0, 1, k)[pick], rng.uniform(0.05, 0.85, n)
    mu = 10 ** rng.uniform(-2, 1, k)[pick]
    t_exact = median_time(lambda: evaluate(eps, C, model="exact"), 1, s.repeats)
    cells = itertools.cycle(rng.uniform(0.05, 0.85, 97).tolist())
    t_scalar = median_time(lambda: evaluate(0.8, next(cells), model="exact"), calls, s.repeats)
    tabled = np.unique(eps).size >= friction.TABLE_MIN_DISTINCT  # the first batch call builds the tables
    out = {}
    for name, kw in CLOSURES.items():
        evaluate(eps, C, **kw)
        t = median_time(unkept(lambda kw=kw: evaluate(eps, C, **kw)), 1, s.repeats)
        row = {"t": t / n, "ratio": t / t_exact, "finite": None, "finite_kept": None}
        if s.finite_mu_closures and kw["model"] in ("exact", "exact_flux_maxwellian"):
            evaluate(eps, C, mu=mu, **kw)
            row["finite"] = median_time(unkept(lambda kw=kw: evaluate(eps, C, mu=mu, **kw)), 1, s.repeats) / t_exact
            row["finite_kept"] = median_time(lambda kw=kw: evaluate(eps, C, mu=mu, **kw), 1, s.repeats) / t_exact
        row["scalar_same"] = median_time(lambda kw=kw: evaluate(0.8, next(cells), **kw), calls, s.repeats) / t_scalar
        row["scalar_new"] = None
        if tabled:  # (else every call is a solve: tens of ms)
            new_eps = iter(rng.uniform(0, 1, calls * s.repeats).tolist())
            row["scalar_new"] = median_time(lambda kw=kw: evaluate(next(new_eps), 0.5, **kw), calls,
                                            s.repeats) / t_scalar
        out[name] = row
    return out


def kinetic_measures(s: Settings, rng) -> dict:
    """The kinetic model: the first call of a batch of kinetic_points distinct random (eps, C)
    at mu = inf, B = 0.1 (a law not met before: it builds the law's table, in an empty cache),
    then that call again with the table on disk only (a new process's first call), then
    friction_points distinct random (eps, C) from the table, x exact on the same points;
    a scalar call from the table; and the direct solve per point (a law's first small call,
    or C > 0.85), in seconds.  With fewer than TABLE_MIN kinetic_points (--quick) no table
    is built and only the direct solve is timed."""
    from . import kinetic, kinetic_table

    n, m, k = s.friction_points, s.kinetic_points, s.kinetic_calls
    eps, C = rng.uniform(0, 1, max(n, m)), rng.uniform(0.01, kinetic.C_TABLE, max(n, m))
    law = {"mu": math.inf, "B": 0.1}
    out = {"n": n, "nodes": " × ".join(map(str, kinetic_table.NODES)),
           "solve": median_time(lambda: kinetic.kinetic_outputs(eps[:k], C[:k], math.inf, 0.1, 0.5), 1, 3) / k}
    out.update(rheology_measures(s, rng))
    if m < kinetic_table.TABLE_MIN:
        return out
    with _empty_cache():
        kinetic_table.forget()
        t0 = time.perf_counter()
        evaluate(eps[:m], C[:m], model="kinetic", **law)
        out["t_build"] = time.perf_counter() - t0
        kinetic_table.forget()  # the table on disk only, as a new process finds it
        t0 = time.perf_counter()
        evaluate(eps[:m], C[:m], model="kinetic", **law)
        out["t_read"] = time.perf_counter() - t0
    eps, C = eps[:n], C[:n]
    t_exact = median_time(lambda: evaluate(eps, C, model="exact"), 1, s.repeats)
    t_table = median_time(lambda: evaluate(eps, C, model="kinetic", **law), 1, s.repeats)
    cells = itertools.cycle(rng.uniform(0.05, 0.85, 97).tolist())
    out["scalar"] = median_time(lambda: evaluate(0.8, next(cells), model="kinetic", **law), s.scalar_calls, s.repeats)
    out.update(t_exact=t_exact / n, t_table=t_table / n, ratio=t_table / t_exact,
               patches=" × ".join(map(str, kinetic_table.table(math.inf, 0.1, 0.5, "henderson", make=False).counts)),
               patch_nodes=" × ".join(map(str, kinetic_table.PATCH_NODES)))
    return out


def rheology_measures(s: Settings, rng) -> dict:
    """roughdisks.rheology at epsilon = 0.8, mu = inf, B = 0 (sea ice, D = 100 m, h = 1 m):
    the direct solve, s per cell over kinetic_calls random gradients (normal entries, 1e-5
    1/s) and C in (0.05, 0.8), in an empty cache (too few cells to build a table); then,
    with at least TABLE_MIN friction_points, the first call of TABLE_MIN such cells inside
    the table's domain (C in [C_MIN, 0.8], compression >= COMPRESSION_MIN of the rate scale:
    it builds the law's table), friction_points cells of that domain from the table against
    `exact` on as many points (medians, same run), and a scalar simple-shear call from it."""
    import warnings

    from . import rheology_table
    from .rheology import rheology

    k, n = s.kinetic_calls, s.friction_points
    L, C = rng.normal(size=(k, 2, 2)) * 1e-5, rng.uniform(0.05, 0.8, k)
    ice = {"epsilon": 0.8, "diameter": 100.0, "thickness": 1.0}
    out = {}
    with warnings.catch_warnings(), _empty_cache():
        warnings.simplefilter("ignore", RuntimeWarning)  # the weakly compressive cells taken as at rest
        rheology_table.forget()
        out["rheology"] = median_time(lambda: rheology(L, C, **ice), 1, 3) / k
        out["rheology_scalar"] = median_time(lambda: rheology([[0.0, 1e-5], [0.0, 0.0]], 0.5, **ice), 1, 3)
    if n < rheology_table.TABLE_MIN:
        return out
    L = rng.normal(size=(2 * n, 2, 2)) * 1e-5
    kappa = rheology_table.frame(L)[-1]
    out["outside"] = float(np.mean(kappa < rheology_table.COMPRESSION_MIN))  # of random normal gradients
    L, C = L[kappa >= rheology_table.COMPRESSION_MIN][:n], rng.uniform(rheology_table.C_MIN, 0.8, n)
    with _empty_cache():
        rheology_table.forget()
        t0 = time.perf_counter()
        rheology(L[: rheology_table.TABLE_MIN], C[: rheology_table.TABLE_MIN], table=True, **ice)
        out["rheology_build"] = time.perf_counter() - t0
        eps = rng.uniform(0, 1, n)
        t_exact = median_time(lambda: evaluate(eps, C, model="exact"), 1, s.repeats)
        t_table = median_time(lambda: rheology(L, C, table=True, **ice), 1, s.repeats)
        shear = [[0.0, 1e-5], [0.0, 0.0]]
        out["rheology_table_scalar"] = median_time(lambda: rheology(shear, 0.5, table=True, **ice), s.scalar_calls // 10 or 1,
                                                   s.repeats)
        rheology_table.forget()
    out.update(rheology_cells=n, rheology_table=t_table / n, rheology_ratio=t_table / t_exact,
               table_min=rheology_table.TABLE_MIN, compression_min=rheology_table.COMPRESSION_MIN,
               c_min=rheology_table.C_MIN)
    return out


def _count(n: int) -> str:
    """A number of points as people read it: 60, 10 000, 1 000 000."""
    return f"{n:,}".replace(",", " ")


def _shared(s: Settings) -> int:
    """How many distinct epsilon (and (epsilon, mu)) the closure choices' points share."""
    return min(100, s.friction_points)


def _blank(value, fmt: str) -> str:
    """A table cell: ``value`` formatted, or empty for None."""
    return "" if value is None else format(value, fmt)


def render_markdown(rows, tg, dt, s: Settings, others=(), friction=None, closures=None, kinetic=None) -> str:
    lines = [
        "# Speed against error", "",
        f"Machine: {machine()}.",
        f"Times: medians of {s.repeats} runs; vectorised over {_count(s.points)} points, scalar over "
        f"{s.scalar_calls} calls. Error: relative, against the exact model at 30 digits, over "
        f"{s.grid} values of epsilon in [0, 1] (and C in {list(s.concentrations)} for T21*, T22*). "
        "Reference rows: time per epsilon (all outputs at once), error at the epsilon values they ran.", "",
        "| model | output | ns/point (vectorised) | µs/call (scalar) | max error | median error | worst (eps, C) | Pareto |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        for out in OUTPUTS:
            mx, med, (we, wc) = row.err[out]
            lines.append(f"| `{row.name}` | {out} | {row.t_vector[out] * 1e9:.3g} | {row.t_scalar[out] * 1e6:.3g} "
                         f"| {mx:.2g} | {med:.2g} | ({we:g}, {wc:g}) | {'yes' if row.pareto else ''} |")
    lines += ["", "Pareto front over (time of `evaluate` per point, worst error over the outputs).", "",
              "## Summary", "", "| model | ns/point, all outputs (vectorised `evaluate`) | "
              "µs/call (scalar `evaluate`) | worst error over the outputs | Pareto |", "|---|---|---|---|---|"]
    for row in rows:
        lines.append(f"| `{row.name}` | {row.t_evaluate * 1e9:.3g} | {row.t_scalar['evaluate'] * 1e6:.3g} "
                     f"| {row.worst_error:.2g} | {'yes' if row.pareto else ''} |")
    if others:
        lines += ["", "## Other closure choices", "",
                  "Models of other physics than the report's (a different assumption, not an approximation of "
                  "`exact`): their speed only.", "",
                  "| model | ns/point, all outputs (vectorised `evaluate`) | µs/call (scalar `evaluate`) | "
                  "× `exact` (vectorised) |", "|---|---|---|---|"]
        t_exact = next((r.t_evaluate for r in rows if r.name == "exact"), float("nan"))
        for row in others:
            lines.append(f"| `{row.name}` | {row.t_evaluate * 1e9:.3g} | {row.t_scalar['evaluate'] * 1e6:.3g} "
                         f"| {row.t_evaluate / t_exact:.2g} |")
    if friction:
        fr = friction
        lines += ["", "## Friction: Walton's law at run time", "",
                  "`evaluate(eps, C, model=\"exact\", mu=..., B=..., K=...)` (roughdisks.friction). With the "
                  "mean spins, R and the averages come from a Chebyshev table in (ε, cone angle φ), and w′ from "
                  "its closed form where R + w ≤ 1, beyond that curve from a table for ε ≥ 0.4 and a four-piece "
                  "one for ε < 0.4 (split where a cone edge reaches the circle); eq 9 is solved only where the "
                  "tabled R < 0.05. A batch of at least 64 distinct (ε, μ) builds the tables, once per "
                  "(B, K, choices), kept on disk (first call in an empty cache: "
                  f"{fr['t_build']:.2g} s for the stresses, {fr['t_build_w']:.2g} s more with w′, {fr['k']} "
                  "distinct (ε, μ)). Times per point, vectorised, medians, after a first call, the per-law "
                  "values kept by earlier calls forgotten before each (but in the last row); × `exact` on the "
                  "same points. \"stresses\": `outputs=` without w_prime and Tr_over_Tt, which need no eq 9.", "",
                  "| case | ns/point | × `exact` |", "|---|---|---|",
                  f"| `exact`, μ = ∞ ({_count(fr['n'])} points) | {fr['t_exact'] * 1e9:.3g} | 1 |",
                  f"| Walton, {_count(fr['n'])} points, {fr['k']} distinct (ε, μ), all outputs | {fr['t_k'] * 1e9:.3g} "
                  f"| {fr['ratio_k']:.3g} |",
                  f"| Walton, {_count(fr['n'])} points, {fr['k']} distinct (ε, μ), stresses | {fr['t_ks'] * 1e9:.3g} "
                  f"| {fr['ratio_ks']:.3g} |",
                  f"| Walton, {_count(fr['n'])} points, all distinct (ε, μ), all outputs | {fr['t_n'] * 1e9:.3g} "
                  f"| {fr['ratio_n']:.3g} |",
                  f"| Walton, {_count(fr['n'])} points, all distinct (ε, μ), stresses | {fr['t_ns'] * 1e9:.3g} "
                  f"| {fr['ratio_ns']:.3g} |",
                  f"| Walton, {fr['k']} distinct (ε, μ), all outputs, called again (per-law values kept) "
                  f"| {fr['t_kept'] * 1e9:.3g} | {fr['ratio_kept']:.3g} |", "",
                  f"Infinite-friction limit: μ = 1e300 against `exact`, worst relative error over the outputs "
                  f"and {s.grid} values of ε: {fr['err_limit']:.2g}."]
    if kinetic:
        k = kinetic
        lines += ["", "## The kinetic model", "",
                  f"`model=\"kinetic\"` (Enskog, anisotropic Gaussian) at μ = ∞, B = 0.1. The balances solved "
                  f"directly (a law's first small call, or C > 0.85): {k['solve'] * 1e3:.3g} ms/point."]
        if "t_build" in k:
            lines[-1] += (f" The first batch call at a law builds its table (the balances solved on {k['nodes']} "
                          f"Chebyshev points in (ε, C), kept on disk): {k['t_build']:.3g} s here. A new process's "
                          f"first call at that law reads it from disk and re-expands it on {k['patches']} patches of "
                          f"{k['patch_nodes']} terms: {k['t_read'] * 1e3:.3g} ms. Then {_count(k['n'])} "
                          f"distinct random (ε, C) from the table cost {k['t_table'] * 1e9:.3g} ns/point, "
                          f"{k['ratio']:.3g} × `exact` on the same points; a scalar call from the table "
                          f"{k['scalar'] * 1e6:.3g} µs.")
        else:
            lines[-1] += " (--quick: no table built.)"
        lines += ["", f"`roughdisks.rheology` at ε = 0.8, μ = ∞, B = 0, solved directly: {k['rheology'] * 1e3:.3g} "
                      f"ms per cell over {s.kinetic_calls} random gradients (normal entries) and C; one "
                      f"simple-shear cell {k['rheology_scalar'] * 1e3:.3g} ms."]
        if "rheology_build" in k:
            lines[-1] += (f" The first call with at least {k['table_min']} cells in the table's domain (no "
                          f"source, {k['c_min']:g} <= C <= 0.85, a compression of at least {k['compression_min']:g} of "
                          f"the rate scale; {k['outside']:.0%} of random normal gradients compress less and are "
                          f"solved directly) builds the law's table: {k['rheology_build']:.3g} s here; then "
                          f"{_count(k['rheology_cells'])} distinct random cells (L, C) in that domain cost "
                          f"{k['rheology_table'] * 1e9:.3g} ns per cell, {k['rheology_ratio']:.3g} × `exact` on as "
                          f"many points; a scalar simple-shear call from the table "
                          f"{k['rheology_table_scalar'] * 1e6:.3g} µs.")
    if closures:
        lines += ["", "## Closure choices", "",
                  f"μ = ∞, {_count(s.friction_points)} points sharing {_count(_shared(s))} values of ε, after a "
                  "first call (which builds the run-time tables in ε), the per-law values kept by earlier calls "
                  "forgotten before each; medians; × `exact` on the same points. \"finite μ\": the same points "
                  f"with {_count(_shared(s))} distinct (ε, μ), μ in [0.01, 10]: the plane tables serve the mean-spin choices and the "
                  "Maxwellian's fluctuating spins (the constant distribution with Enskog's rate: the side "
                  "R < 1, its strip R > 1 and its w′ solved once per distinct set); the constant "
                  "distribution with fluctuating spins is solved once per distinct set; \"kept\": called "
                  "again at the same "
                  "(ε, μ), whose per-law values the first call kept. Scalar calls (Python numbers, medians over "
                  f"{s.scalar_calls} calls), μ = ∞, × `exact`'s scalar call: at one (ε, μ) with C changing from "
                  "call to call (the per-law values kept), and at a new ε every call.", "",
                  "| choice | ns/point | × `exact` | × `exact`, finite μ | × `exact`, finite μ, kept "
                  "| scalar, one (ε, μ): × `exact` | scalar, new ε: × `exact` |", "|---|---|---|---|---|---|---|"]
        lines += [f"| {name} | {r['t'] * 1e9:.3g} | {r['ratio']:.2g} | {_blank(r['finite'], '.3g')} | "
                  f"{_blank(r['finite_kept'], '.3g')} | {r['scalar_same']:.2g} | {_blank(r['scalar_new'], '.2g')} |"
                  for name, r in closures.items()]
    lines += ["", "## Targets", ""]
    if not s.judged:
        lines += ["Not judged: at --quick sizes the times are dominated by per-call overheads and the "
                  "ratios mean nothing; run `roughdisks report` (full sizes) to judge them.", ""]
    lines += ["| measure | value | target | met |", "|---|---|---|---|"]
    for k, (v, t) in tg.items():
        met = "" if t is None or v is None else ("yes" if v <= t else "**no**") if s.judged else "not judged"
        lines.append(f"| {k} | {'' if v is None else format(v, '.3g')} | {'' if t is None else f'≤ {t:g}'} | {met} |")
    if dt:
        lines += ["", "## Cost of the derivation", "",
                  f"`roughdisks derive` (all models, whole command): cold {dt['cold']:.1f} s, "
                  f"warm (cached) {dt['warm']:.1f} s, medians of {s.derive_repeats}."]
    return "\n".join(lines) + "\n"


def plot(rows, path: Path) -> None:
    from matplotlib.figure import Figure  # no pyplot: leaves the caller's backend alone

    fig = Figure(figsize=(8, 5.5))
    ax = fig.subplots()
    floor = 1e-17
    for row in rows:
        x, y = row.t_evaluate, max(row.worst_error, floor)
        ax.scatter(x, y, marker="o" if row.kind == "rung" else "s", s=50,
                   edgecolor="k", facecolor="tab:red" if row.pareto else "tab:blue", zorder=3)
        ax.annotate(row.name, (x, y), textcoords="offset points", xytext=(5, 4), fontsize=8)
    front = sorted((r for r in rows if r.pareto), key=lambda r: r.t_evaluate)
    ax.step([r.t_evaluate for r in front], [max(r.worst_error, floor) for r in front],
            where="post", color="tab:red", lw=1.2, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per point, vectorised evaluate (s)")
    ax.set_ylabel("worst relative error over v', w', T21*, T22*, Tr/Tt")
    ax.set_title("roughdisks: speed against error")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    write_file(path, render=lambda tmp: fig.savefig(tmp, dpi=120, format="png"))


def run(out_dir: Path, s: Settings = Settings(), progress=print) -> list[Path]:
    """Measure everything, then write report.md and speed_vs_error.png into ``out_dir``
    (checked before measuring; built beside it and swapped in)."""
    check_folder(out_dir)
    rng = np.random.default_rng(0)
    progress("reference values at 30 digits ...")
    f = exact_relations()
    eps = np.linspace(0.0, 1.0, s.grid)
    ref = reference_values(f, eps, s.concentrations)
    import roughdisks.generated

    rows, others = [], []
    for name in available_models():
        progress(f"timing {name} ...")
        row = time_rung(name, s, rng)
        if name not in roughdisks.generated.LADDER and name != "printed":
            others.append(row)  # another closure choice: other physics, no error against exact
            continue
        mod = load_model(name)
        row.err = errors(lambda out, e, C, mod=mod: getattr(mod, out)(
            *((e, C, CO) if out.startswith("T2") else (e,))), eps, ref)
        rows.append(row)
    progress("references (Monte Carlo, mpmath quadrature) ...")
    rows += reference_rows(s, f)
    mark_pareto(rows)
    progress("targets ...")
    tg = targets(s, rng)
    progress("friction (Walton's law) ...")
    fr = friction_measures(s, rng)
    tg["Walton's law, ≤ 100 distinct (ε, μ), all outputs: × exact"] = (fr["ratio_k"], 3)
    tg["Walton's law, distinct points, all outputs: × exact"] = (fr["ratio_n"], 50)
    tg["Walton's law, ≤ 100 distinct (ε, μ), stresses: × exact"] = (fr["ratio_ks"], 3)
    tg["Walton's law, distinct points, stresses: × exact"] = (fr["ratio_ns"], 50)
    progress("closure choices ...")
    cl = closure_measures(s, rng)
    run_time = [row for k, row in cl.items() if "generated" not in k]
    tg["closure choices at μ = ∞, worst run-time choice: × exact"] = (max(r["ratio"] for r in run_time), 3)
    tg["closure choices at μ = ∞, scalar calls at one (ε, μ), worst: × exact's scalar call"] = (
        max(r["scalar_same"] for r in run_time), 3)
    if run_time[0]["scalar_new"] is not None:
        tg["closure choices at μ = ∞, scalar calls at a new ε each, worst: × exact's scalar call"] = (
            max(r["scalar_new"] for r in run_time), 3)
    tg["exact_flux (generated), 100 distinct ε: × exact"] = (next(r["ratio"] for k, r in cl.items()
                                                                  if "generated" in k), 3)
    progress("the kinetic model ...")
    kin = kinetic_measures(s, rng)
    if "t_build" in kin:
        tg["kinetic model, distinct (ε, C) after the table's build: × exact"] = (kin["ratio"], 20)
        tg["kinetic model, the table's build: s"] = (kin["t_build"], 60)
        tg["kinetic model, scalar call from the table: µs"] = (kin["scalar"] * 1e6, 50)
    if "rheology_build" in kin:
        tg["rheology, distinct cells in the table's domain after its build: × exact per point"] = (
            kin["rheology_ratio"], 50)
        tg["rheology, the table's build: s"] = (kin["rheology_build"], 60)
        tg["rheology, scalar call from the table: µs"] = (kin["rheology_table_scalar"] * 1e6, 100)
    progress("derivation cost ...")
    dt = derive_times(s)
    with OutputFolder(out_dir) as stage:
        plot(rows, stage / "speed_vs_error.png")
        write_file(stage / "report.md", render_markdown(rows, tg, dt, s, others, fr, cl, kin))
    return [out_dir / "report.md", out_dir / "speed_vs_error.png"]
