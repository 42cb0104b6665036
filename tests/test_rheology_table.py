"""roughdisks.rheology from its per-law table (roughdisks.rheology_table) against the direct
solve (the same function with no table: fewer than TABLE_MIN cells in an empty cache), the
fallback of the cells outside the table's domain, the symmetries on the tabled path and the
strict reader of the stored table.

The table's accuracy, measured on 300 random cells of its domain (eps = 0.8, mu = inf,
B = 0.1; docs/rheology.md): the largest stress error 2.0e-2 of the cell's largest |sigma_ij|,
median 2.5e-4; pressure 2.4e-2, v' 1.2e-2, w' 1.5e-2, collision rate 7e-3 relative, the mean
spin 3e-4 of |L|.  The tolerances below keep a 10x margin on those (the median is the sharper
check: a 4 x 5 x 5 table fails it).
"""

import json
import math
import os

import numpy as np
import pytest

from roughdisks import rheology, rheology_table, store

LAW = {"epsilon": 0.8, "mu": math.inf, "B": 0.1, "K": 0.5}  # no other test's law
ICE = {"diameter": 80.0, "thickness": 1.2, "density": 917.0}
pytestmark = pytest.mark.xdist_group("rheology_table")  # one worker: `cases` builds the law's table once
STRESS_TOL = 0.2  # 10 x the largest stress error measured (2.0e-2 of the cell's largest |sigma_ij|)
MEDIAN_TOL = 2.5e-3  # 10 x the median measured (2.5e-4)
OTHER_TOL = 0.25  # 10 x the largest relative error measured in the pressure (2.4e-2), v', w', the rate


def _rotation(t):
    return np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])


def _cells(rng, n):
    """n random gradients (1/s) inside the table's domain, their C, and cells outside it."""
    L = rng.normal(size=(4 * n, 2, 2)) * 1e-5
    kappa = rheology_table.frame(L)[-1]
    L = L[kappa >= rheology_table.COMPRESSION_MIN][:n]
    C = rng.uniform(rheology_table.C_MIN, rheology_table.C_TABLE, n)
    return L, C


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    """(the number of cells in the domain, the direct solve at them and at cells outside, the
    same from the table built by a batch, the cells' gradients)."""
    old = os.environ.get("ROUGHDISKS_CACHE_DIR")
    os.environ["ROUGHDISKS_CACHE_DIR"] = str(tmp_path_factory.mktemp("rheology-table-cache"))
    try:
        rng = np.random.default_rng(2026)
        L, C = _cells(rng, 24)
        q = np.zeros(len(C))
        # outside: a weak compression (0.1 of the rate scale), C above C_TABLE and below C_MIN, a source
        weak = np.array([[0.9, 0.0], [0.0, -0.1]]) * 1e-5 / math.hypot(0.9, 0.1)
        out_L = np.stack([weak, L[0], L[1], L[2]])
        out_C = np.array([0.5, 0.88, 0.1, 0.5])
        out_q = np.array([0.0, 0.0, 0.0, 1e-9])
        allL, allC, allq = np.concatenate([L, out_L]), np.concatenate([C, out_C]), np.concatenate([q, out_q])
        assert len(allC) < rheology_table.TABLE_MIN
        rheology_table.forget()
        direct = rheology(allL, allC, fluctuation_source=allq, **LAW, **ICE)  # no table: solved
        bL, bC = _cells(rng, rheology_table.TABLE_MIN)
        rheology(bL, bC, table=True, **LAW, **ICE)  # builds the law's table (and keeps it on disk)
        rheology_table.forget()  # read back from disk, strictly
        tabled = rheology(allL, allC, fluctuation_source=allq, table=True, **LAW, **ICE)
        # without table=True the table, now in memory, is not used: the direct solve, bit for bit
        again = rheology(allL, allC, fluctuation_source=allq, **LAW, **ICE)
        np.testing.assert_array_equal(again.stress, direct.stress)
        yield len(C), direct, tabled, L
    finally:
        rheology_table.forget()
        if old is None:
            del os.environ["ROUGHDISKS_CACHE_DIR"]
        else:
            os.environ["ROUGHDISKS_CACHE_DIR"] = old


def test_the_table_agrees_with_the_direct_solve(cases):
    n, direct, tabled, L = cases
    big = np.abs(direct.stress[:n]).max(axis=(1, 2))
    err = np.abs(tabled.stress[:n] - direct.stress[:n]).max(axis=(1, 2)) / big
    print(f"table against direct: largest stress error {err.max():.2g}, median {np.median(err):.2g}")
    assert err.max() < STRESS_TOL
    assert np.median(err) < MEDIAN_TOL
    assert not np.array_equal(tabled.stress[:n], direct.stress[:n])  # (they do come from the table)
    for name in ("pressure", "fluctuation_velocity", "spin_fluctuation", "collision_rate"):
        np.testing.assert_allclose(getattr(tabled, name)[:n], getattr(direct, name)[:n], rtol=OTHER_TOL)
    scale = np.sqrt((L**2).sum(axis=(1, 2)))
    assert (np.abs(tabled.mean_spin[:n] - direct.mean_spin[:n]) < 3e-3 * scale).all()  # 10 x 3e-4 |L|


def test_cells_outside_the_table_are_solved_directly(cases):
    """A weak compression, C above C_TABLE or below C_MIN, a source: the direct solve's values."""
    n, direct, tabled, L = cases
    np.testing.assert_allclose(tabled.stress[n:], direct.stress[n:], rtol=1e-12, atol=0)
    np.testing.assert_allclose(tabled.pressure[n:], direct.pressure[n:], rtol=1e-12)


def test_the_tabled_path_is_objective_and_homogeneous(cases):
    """sigma(Q L Q^T) = Q sigma(L) Q^T, sigma(R L R) = R sigma(L) R for the reflection x -> -x,
    sigma(lambda L) = lambda^2 sigma(L): the frame maps them onto the same table point (to rounding)."""
    rng = np.random.default_rng(7)
    L, C = _cells(rng, 4)
    Q, R, lam = _rotation(0.9), np.diag([-1.0, 1.0]), 6.5
    cells = np.concatenate([L, Q @ L @ Q.T, R @ L @ R, lam * L])
    s = rheology(cells, np.tile(C, 4), table=True, **LAW, **ICE).stress  # (the table of `cases`, from its disk cache)
    assert not np.isnan(s).any()
    base, rot, ref, scaled = s[:4], s[4:8], s[8:12], s[12:]
    big = np.abs(base).max()
    np.testing.assert_allclose(rot, Q @ base @ Q.T, rtol=0, atol=1e-12 * big)
    np.testing.assert_allclose(ref, R @ base @ R, rtol=0, atol=1e-12 * big)
    np.testing.assert_allclose(scaled, lam**2 * base, rtol=1e-12)


def _entry(coef):
    return json.dumps({k: np.asarray(v).tolist() for k, v in coef.items()})


def test_the_stored_table_is_read_strictly():
    good = {name: np.zeros(rheology_table.NODES) for name in rheology_table.FIELDS}
    assert rheology_table._well_formed(_entry(good)) is not None
    five = {k: v for k, v in good.items() if k in rheology_table.FIELDS[:5]}
    assert rheology_table._well_formed(_entry(five)) is not None
    bad = [{**good, "log_trP": np.zeros((2, 2, 2))}, {**good, "aniso": np.full(rheology_table.NODES, np.nan)},
           {**good, "__import__": np.zeros(rheology_table.NODES)},
           {k: v for k, v in good.items() if k != "log_trM"},
           {k: v for k, v in good.items() if k != "Omega"}]
    for b in bad:
        assert rheology_table._well_formed(_entry(b)) is None
    for text in ("[]", "{", "null", json.dumps({"log_trP": "x"}), None):
        assert rheology_table._well_formed(text) is None


def test_a_corrupt_stored_table_is_a_miss(tmp_path, monkeypatch):
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(tmp_path))
    key = rheology_table._key(0.5, 0.3, 0.0, 0.5, "henderson")
    store.store_text("rheology_table", key, json.dumps({"log_trP": [[1.0]]}))
    assert rheology_table.table(0.5, 0.3, 0.0, 0.5, "henderson", make=False) is None


def test_a_scalar_call_is_the_batch_s_cell(cases):
    """The one-cell path (plain floats) gives the batch's values from the same table (to rounding)."""
    rng = np.random.default_rng(3)
    L, C = _cells(rng, 3)
    L[2] = np.array([[0.0, 1.0], [0.0, 0.0]]) * 1e-5  # simple shear, w < 0
    batch = rheology(L, C, table=True, **LAW, **ICE)
    for j in range(3):
        one = rheology(L[j].tolist(), float(C[j]), table=True, **LAW, **ICE)
        assert one.stress.shape == (2, 2) and np.ndim(one.pressure) == 0
        for name in batch.__dataclass_fields__:
            np.testing.assert_allclose(getattr(one, name), getattr(batch, name)[j], rtol=1e-12, atol=0)
