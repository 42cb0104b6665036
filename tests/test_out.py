"""out=: caller-provided output arrays (issue 29).

The reference is always the same call without out= (fresh outputs): out= must give the
same values bit for bit, in the caller's very arrays, and refuse a bad out with a
one-line ValueError naming the output.
"""

import tracemalloc

import numpy as np
import pytest

from roughdisks import Derivatives, Result, Stresses, derivatives, evaluate, stresses
from roughdisks.kinetic import KineticResult

FIELDS = tuple(Result.__dataclass_fields__)
BACKENDS = ("numpy", "numba")
EPS = np.array([[0.0, 0.3, 0.55, 0.8, 1.0], [0.1, np.nan, 0.45, 0.7, 0.95]])
C = np.array([0.05, 0.3, 0.5, 0.7, 0.85])


def empty(shape, names=FIELDS):
    return {k: np.full(shape, -7.0) for k in names}  # -7: no output is; a write shows


def same(a, b):
    """Bit for bit, NaN included."""
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("model", ["paper", "exact"])
def test_out_gives_the_fresh_values_in_the_callers_arrays(model, backend):
    fresh = evaluate(EPS, C, model=model, backend=backend).as_dict()
    out = empty(EPS.shape)
    res = evaluate(EPS, C, model=model, backend=backend, out=out)
    for k in FIELDS:
        assert getattr(res, k) is out[k], k
        assert same(out[k], fresh[k]), k
    # a Result as out (what an earlier call returned: fill it again)
    again = evaluate(EPS[::-1], C, model=model, backend=backend, out=res)
    ref = evaluate(EPS[::-1], C, model=model, backend=backend)
    assert all(getattr(again, k) is out[k] and same(out[k], getattr(ref, k)) for k in FIELDS)


@pytest.mark.parametrize("backend", BACKENDS)
def test_scalar_inputs_fill_zero_dimensional_arrays(backend):
    out = empty(())
    res = evaluate(0.8, 0.5, model="exact", backend=backend, out=out)
    fresh = evaluate(0.8, 0.5, model="exact", backend=backend)
    assert all(getattr(res, k) is out[k] and same(out[k], np.float64(getattr(fresh, k))) for k in FIELDS)
    res = evaluate(np.float64(0.3), np.array(0.6), model="exact", backend=backend, out=out)  # 0-d arrays in
    fresh = evaluate(0.3, 0.6, model="exact", backend=backend)
    assert all(getattr(res, k) is out[k] and same(out[k], np.float64(getattr(fresh, k))) for k in FIELDS)


@pytest.mark.parametrize("backend", BACKENDS)
def test_outputs_fills_only_the_arrays_named(backend):
    names = ("T22_star", "v_prime")
    out = empty(EPS.shape)  # arrays for every output: the others are left untouched
    res = evaluate(EPS, C, backend=backend, outputs=names, out=out)
    fresh = evaluate(EPS, C, backend=backend, outputs=names)
    for k in FIELDS:
        if k in names:
            assert getattr(res, k) is out[k] and same(out[k], getattr(fresh, k))
        else:
            assert getattr(res, k) is None and np.all(out[k] == -7.0), k
    part = {k: np.empty(EPS.shape) for k in names}  # only those asked for: enough
    assert evaluate(EPS, C, backend=backend, outputs=names, out=part).T22_star is part["T22_star"]


@pytest.mark.parametrize("model", ["paper", "exact"])
def test_numba_writes_straight_into_the_callers_arrays(model):
    """No output-sized allocation: numpy reports its allocations to tracemalloc; fresh
    outputs allocate nine arrays of n points (measured peak 7.2e6 B at n = 1e5), out=
    well under one (measured 7.5e3 B, Python objects; the bound is 8e4 B)."""
    n = 10**5
    e, c = np.linspace(0, 1, n), np.linspace(0.05, 0.85, n)
    out = empty(n)
    evaluate(e, c, model=model, backend="numba", out=out)  # compiled, loaded
    peaks = {}
    for case, kw in (("fresh", {}), ("out", {"out": out})):
        tracemalloc.start()
        evaluate(e, c, model=model, backend="numba", **kw)
        peaks[case] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    assert peaks["fresh"] > 8 * 8 * n  # the measure sees the outputs (nine arrays: 7.2e6 B)
    assert peaks["out"] < 8 * n / 10, peaks


def test_walton_law_and_closure_choices_fill_out_from_the_fresh_values():
    e = np.array([0.2, 0.6, 0.9])
    for kw in ({"mu": 0.5, "B": 0.1}, {"spins": "fluctuating"}):
        fresh = evaluate(e, 0.4, model="exact", **kw)
        out = empty(3)
        res = evaluate(e, 0.4, model="exact", out=out, **kw)
        assert all(getattr(res, k) is out[k] and same(out[k], getattr(fresh, k)) for k in FIELDS), kw
    out = empty(())
    res = evaluate(0.6, 0.4, model="exact", mu=0.5, out=out)
    assert same(res.T21_star, evaluate(0.6, 0.4, model="exact", mu=0.5).T21_star) and res.T21_star is out["T21_star"]


def test_stresses_and_derivatives_fill_out():
    dims = (np.array([4.0, 5.0])[:, None], 0.5, 917.0, 1e-3)  # D broadcasts against epsilon, C
    fresh = stresses(*dims, EPS[0], C)
    out = {"T21": np.empty((2, 5)), "T22": np.empty((2, 5))}
    res = stresses(*dims, EPS[0], C, out=out)
    assert res.T21 is out["T21"] and res.T22 is out["T22"] and res.T21_total is None
    assert same(res.T21, fresh.T21) and same(res.T22, fresh.T22)
    names = tuple(Derivatives.__dataclass_fields__)
    out = empty(EPS.shape, names)
    d = derivatives(EPS, C, model="exact", out=out)
    ref = derivatives(EPS, C, model="exact")
    assert all(getattr(d, k) is out[k] and same(out[k], getattr(ref, k)) for k in names)


def test_kinetic_model_fills_out_from_its_solution():
    """The kinetic solver allocates its own arrays; out= is filled from them (np.copyto).
    mu = 0: a law that loses no energy at epsilon = 1, so no table is built (solved; its
    derivatives by differences) and the test stays quick."""
    e, c = np.array([0.5, 0.8]), np.array([0.2, 0.4])
    names = tuple(KineticResult.__dataclass_fields__)
    fresh = evaluate(e, c, model="kinetic", mu=0.0)
    out = empty(2, names)
    res = evaluate(e, c, model="kinetic", mu=0.0, out=out)
    assert isinstance(res, KineticResult)
    assert all(getattr(res, k) is out[k] and same(out[k], getattr(fresh, k)) for k in names)
    s_names = tuple(Stresses.__dataclass_fields__)
    s_out = empty(2, s_names)
    s = stresses(5.0, 0.5, 917.0, 1e-3, e, c, model="kinetic", mu=0.0, out=s_out)
    s_ref = stresses(5.0, 0.5, 917.0, 1e-3, e, c, model="kinetic", mu=0.0)
    assert all(getattr(s, k) is s_out[k] and same(s_out[k], getattr(s_ref, k)) for k in s_names)
    d_names = tuple(Derivatives.__dataclass_fields__)
    d_out = empty(2, d_names)
    d = derivatives(e, c, model="kinetic", mu=0.0, out=d_out)
    d_ref = derivatives(e, c, model="kinetic", mu=0.0)
    assert all(getattr(d, k) is d_out[k] and same(d_out[k], getattr(d_ref, k)) for k in d_names)
    with pytest.raises(ValueError, match=r"^out has no array for collision_rate "):
        evaluate(e, c, model="kinetic", mu=0.0, out={k: v for k, v in out.items() if k != "collision_rate"})


def bad_outs():
    """(what, change to a good out of shape (2, 5), the message's start)."""
    ro = np.empty((2, 5))
    ro.flags.writeable = False
    return [
        ("wrong shape", {"T21_star": np.empty(5)},
         r"out\['T21_star'\] must have the inputs' broadcast shape \(2, 5\); got shape \(5,\)"),
        ("wrong dtype", {"T21_star": np.empty((2, 5), np.float32)}, r"out\['T21_star'\] must have dtype float64; got float32"),
        ("read-only", {"T21_star": ro}, r"out\['T21_star'\] is read-only"),
        ("overlapping an input", {"T21_star": EPS}, r"out\['T21_star'\] shares memory with the input epsilon"),
        ("overlapping another output", {"T21_star": "v_prime"}, r"out\['T21_star'\] shares memory with out\['v_prime'\]"),
        ("not an array", {"T21_star": [[0.0] * 5] * 2}, r"out\['T21_star'\] must be a numpy array"),
        ("unknown name", {"T12_star": np.empty((2, 5))}, r"out\['T12_star'\] is not an output here; the outputs are v_prime"),
        ("missing name", {"T21_star": None}, r"out has no array for T21_star \(computed here: "),
    ]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("what, change, message", bad_outs(), ids=[b[0] for b in bad_outs()])
def test_a_bad_out_is_a_one_line_value_error(backend, what, change, message):
    out = empty(EPS.shape)
    for k, v in change.items():
        out[k] = out[v] if isinstance(v, str) else v
        if v is None:
            del out[k]
    before = {k: v.copy() for k, v in out.items() if isinstance(v, np.ndarray) and v.flags.writeable}
    with pytest.raises(ValueError, match="^" + message) as err:
        evaluate(EPS, C, backend=backend, out=out)
    assert "\n" not in str(err.value)
    assert all(same(out[k], v) for k, v in before.items())  # checked before computing: nothing written


def test_numba_needs_c_contiguous_arrays_numpy_takes_any():
    out = empty(EPS.shape)
    out["T21_star"] = np.empty((5, 2)).T  # Fortran order
    with pytest.raises(ValueError, match=r"^out\['T21_star'\] must be C-contiguous with backend='numba'"):
        evaluate(EPS, C, backend="numba", out=out)
    res = evaluate(EPS, C, backend="numpy", out=out)
    assert res.T21_star is out["T21_star"] and same(np.ascontiguousarray(res.T21_star), evaluate(EPS, C).T21_star)


def test_out_that_is_no_mapping_and_other_calls_bad_outs():
    with pytest.raises(ValueError, match=r"^out must be a result \(such as roughdisks.Result\) or a mapping"):
        evaluate(EPS, C, out=[np.empty((2, 5))] * 9)
    with pytest.raises(ValueError, match=r"^out\['v_prime'\] is not an output here; the outputs are T21, T22"):
        stresses(5.0, 0.5, 917.0, 1e-3, EPS, C, out=evaluate(EPS, C))  # a Result where a Stresses belongs
    with pytest.raises(ValueError, match=r"^out\['T21'\] shares memory with the input D"):
        D = np.full((2, 5), 5.0)
        stresses(D, 0.5, 917.0, 1e-3, EPS, C, out={"T21": D, "T22": np.empty((2, 5))})
    with pytest.raises(ValueError, match=r"^out\['dT22_star_depsilon'\] must have dtype float64; got int64"):
        derivatives(EPS, C, out={**empty(EPS.shape, tuple(Derivatives.__dataclass_fields__)),
                                 "dT22_star_depsilon": np.zeros((2, 5), np.int64)})
    with pytest.raises(ValueError, match=r"^out\['T21_star'\] shares memory with the input mu"):
        block = np.full((2, 5), 0.5)
        evaluate(EPS, C, model="exact", mu=block[1], out={**empty(EPS.shape), "T21_star": block})
