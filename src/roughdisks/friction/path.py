"""The public run-time path: :func:`outputs` (arrays), :func:`point` (one point of
Python numbers) and :func:`forget`; per distinct law from a table where one applies,
else solved, the stresses then scaled by C.
"""

from __future__ import annotations

import math

import numpy as np

from . import balance, kept, tables
from .choices import Choices, choices_of
from .geometry import cone_angle
from .distributions import averages_for
from .balance import exerts_torque
from .series import _plane_values, _table_point, _table_values
from .spin_tables import OUTSIDE_EPS, _low_values, _piece, _tabled_spins
from .tables import ODD, PLANE_R_MIN, TABLE_MIN_DISTINCT, _DISTRUSTED, _READ, _TABLES
from .kept import _KEPT, _KEPT_LOCK, _averages, _keep, _kept_keys, _law_tag, _recall


def henderson_g0(C):
    """Henderson's pair correlation at contact for hard disks, (1 - 7C/16) / (1 - C)^2."""
    return (1 - 7 * C / 16) / (1 - C) ** 2


def forget(tables: bool = True) -> None:
    """Drop what this process keeps in memory: the kept per-law values (:data:`_KEPT`)
    and, with ``tables``, the loaded tables (and which were distrusted); the tables on
    disk stay."""
    if tables:
        _TABLES.clear()
        _READ.clear()
        _DISTRUSTED.clear()
    with _KEPT_LOCK:
        _KEPT.clear()


#: the outputs of :func:`outputs` that need w (eq 9), the costly part off the tables
SPIN_OUTPUTS = ("w_prime", "Tr_over_Tt")


def _distinct(flat: list) -> tuple[np.ndarray, np.ndarray]:
    """(unique rows of the columns ``flat`` = (eps, mu, K, B), inverse).  Where K and B are
    single values: by epsilon alone where mu is the same at equal epsilon (then also by
    mu alone where epsilon is the same at equal mu), else by (eps, mu) as complex
    numbers (a sort of floats is 5 times faster than of complex numbers, which is
    several times faster than of rows); else by rows."""
    eps, mu, K, B = flat
    if eps.size == 1:
        return np.stack(flat, axis=-1), np.zeros(1, dtype=np.intp)
    if all(a.min() == a.max() for a in (K, B)):
        law = [np.full(1, a[0]) for a in (K, B)]
        for by, other in ((0, 1), (1, 0)):
            keys, inverse = np.unique(flat[by], return_inverse=True)
            partner = np.empty(keys.size)
            partner[inverse] = flat[other]
            if np.array_equal(partner[inverse], flat[other], equal_nan=True):
                pair = (keys, partner) if by == 0 else (partner, keys)
                return np.stack(np.broadcast_arrays(*pair, *law), axis=-1), inverse
        z = eps.astype(complex)
        z.imag = mu  # (not eps + 1j * mu: 1j * inf has a NaN real part)
        uz, inverse = np.unique(z, return_inverse=True)
        return np.stack(np.broadcast_arrays(uz.real, uz.imag, *law), axis=-1), inverse
    return np.unique(np.stack(flat, axis=-1), axis=0, return_inverse=True)


def _per_law(gen, e, m, k, b, choices: Choices, enskog: bool, spin: bool) -> dict:
    """R, w (if ``spin``) and the averages at distinct (e, m, k, b): from a table where one
    applies (see :func:`outputs`), else by :func:`solve`.  A table read from disk that
    fails in use (a forged entry of the right shape, a series missing: KeyError,
    IndexError) is distrusted: built afresh, its entry replaced."""
    try:
        return _per_law_from(gen, e, m, k, b, choices, enskog, spin)
    except (KeyError, IndexError, TypeError):
        read = [key for key in _READ if key in _TABLES]
        if not read:
            raise
        for key in read:
            del _TABLES[key]
            _READ.discard(key)
            _DISTRUSTED.add(key)
        return _per_law_from(gen, e, m, k, b, choices, enskog, spin)


def _per_law_from(gen, e, m, k, b, choices: Choices, enskog: bool, spin: bool) -> dict:
    needed = ("R",) + _averages(enskog)
    one_law = (e.size > 0 and b[0] < 1 and (e.size == 1 or (k.min() == k.max() and b.min() == b.max()))
               and not np.isnan(e).any())
    build = e.size >= TABLE_MIN_DISTINCT
    if one_law and np.isinf(m).all():
        table = tables._table(gen, float(b[0]), float(k[0]), choices, build=build)
        return balance.solve(gen, e, m, k, b, choices, spin=spin) if table is None else \
            _table_values(table, e, _averages(enskog) + ("R", "w"))
    plane = None
    # (the fluctuating spins with the constant distribution are left out: the cone's apex
    # leaves the circle inside the averages, which are not analytic then)
    if one_law and (not choices.fluctuating or choices.maxwellian) and not np.isnan(m).any():
        plane = tables._plane(gen, float(b[0]), float(k[0]), choices, build=build)
    if plane is None:
        return balance.solve(gen, e, m, k, b, choices, spin=spin)
    phi = cone_angle(gen, e, m, k, b)
    at = _plane_values(plane, e, phi, ("R2",) + needed[1:])
    at["R"] = np.sqrt(np.maximum(at.pop("R2"), 0.0))
    for key in ODD:
        if key in at:
            at[key] *= at["R"]
    low = np.nonzero(~(at["R"] >= PLANE_R_MIN))[0]  # near eps = 1, mu = 0, and past R = 1: solved
    if low.size:
        direct = balance.solve(gen, e[low], m[low], k[low], b[low], choices, spin=False)
        for key in needed:
            at[key][low] = direct[key]
    if spin:
        at["w"], start = _tabled_spins(plane, e, m, b, at["R"], phi)
        at["w"][low] = np.nan  # solved there from W = 0, like R by the direct solve
        if start is not None:
            start[low] = 0.0
        rest = np.nonzero(np.isnan(at["w"]) & exerts_torque(m, b))[0]
        deep = rest[e[rest] < OUTSIDE_EPS]  # beyond R + w = 1 at low eps: the low table
        if deep.size and _piece(plane, "outside") is not None:
            low_table = tables._low(gen, float(b[0]), float(k[0]), choices, plane, build=build)
            if low_table is not None:
                at["w"][deep] = np.sqrt(np.maximum(_low_values(low_table[0], e[deep], phi[deep]), 0.0))
                rest = np.setdiff1d(rest, deep)
        if rest.size:
            at["w"][rest] = balance.steady_spins(averages_for(gen, e[rest], m[rest], k[rest], b[rest]), at["R"][rest],
                                         None if start is None else start[rest])
    return at


def _law_outputs(at: dict, k, rate: str, spin: bool) -> dict:
    """The outputs that depend on (epsilon, mu, B, K) alone, from the per-law values
    ``at`` of :func:`_per_law` (arrays or floats), with "T21", "T22": the stresses
    before their factor in C (:func:`_stress_scale`)."""
    R = at["R"]
    out = {"R": R, "v_prime": 1 / (2 * math.sqrt(2) * R),  # v' / (D gamma)
           "delta_M1": at["dM1"] / (2 * R), "delta_M2": at["dM2"] / (2 * R),  # per m D gamma
           "delta_E": at["dE"] / (4 * R * R)}
    if spin:
        out.update(w_prime=at["w"] / (2 * R), Tr_over_Tt=k * at["w"] ** 2 / 2)
    if rate == "enskog":
        # T21 = n^2 g0 D^2 int_0^pi dtheta sin(theta) <(V_AN)+ J_1> (n = 4C/(pi D^2)); with the
        # averages above, int_0^pi <(V_AN)+ J_1 sin> = flux dM1_sin / (2 pi), so
        # T21* = C g0 flux dM1_sin / (2 pi^2 R^2) in these units (D gamma = 2R)
        out["T21"] = at["flux"] * at["dM1_sin"] / (2 * np.pi**2 * R * R)
        out["T22"] = -at["flux"] * at["dM2_sin"] / (2 * np.pi**2 * R * R)
    else:
        out["T21"], out["T22"] = out["v_prime"] * out["delta_M1"], -out["v_prime"] * out["delta_M2"]
    return out


def _stress_scale(C, Co, rate: str):
    """The stresses' factor in the concentration C (arrays or floats): C g0(C) for
    Enskog's rate, 1/((Co/C)^(1/2) - 1) for the free path (eq 14), written without
    its cancellation as C -> Co."""
    if rate == "enskog":
        return C * henderson_g0(C)
    return np.sqrt(C) * (np.sqrt(Co) + np.sqrt(C)) / (Co - C)


def outputs(eps, C, Co, mu, B, K, weighting="uniform", spins="mean", distribution="constant",
            rate="free_path", names=None) -> dict:
    """The constitutive relations with Walton's law and the closure choices (units of
    roughdisks.evaluate); arrays already broadcast to one shape; ``names``: the outputs
    wanted (None: all; w_prime and Tr_over_Tt cost the eq 9 solve, the rest not).

    Everything but the stresses depends on (epsilon, mu, B, K) alone, so it is found
    once per distinct set and gathered; the stresses then take C point by point.  For
    a batch with one (B < 1, K) the per-law values come from Chebyshev tables, kept in
    memory and on disk, where one is stored or the batch has at least
    TABLE_MIN_DISTINCT distinct sets (the table is then built): at mu = inf a table in
    epsilon of everything (:func:`_table`); at other mu, with the mean spins, a table in
    (epsilon, phi) of R and the averages (:func:`_plane`; the side R < 1 of it for the
    constant distribution with Enskog's rate, the rest solved), w from it and from the
    low-epsilon table (:func:`_low`) where they hold w (:func:`_tabled_spins`), else by
    eq 9 at that R.
    Both agree with the direct solve to about 1e-13 (see tests).  Otherwise solved
    once per distinct set.  The per-law values of the KEEP most recent distinct sets
    are kept for later calls (:func:`_per_law_kept`)."""
    choices = Choices(weighting, distribution, spins, rate)
    gen = choices.generated(not np.all(np.isinf(np.asarray(mu))))
    eps, C, mu, B, K = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (eps, C, mu, B, K)))
    spin = names is None or any(n in SPIN_OUTPUTS for n in names)
    if eps.size:
        unique, inverse = _distinct([a.ravel() for a in (eps, mu, K, B)])
    else:
        unique, inverse = np.empty((0, 4)), np.empty(0, dtype=int)
    e, m, k, b = unique.T
    law = _law_outputs(_per_law_kept(gen, e, m, k, b, choices, rate == "enskog", spin), k, rate, spin)
    out = {key: v[inverse].reshape(eps.shape) for key, v in law.items()}
    scale = _stress_scale(C, Co, rate)
    out["T21_star"], out["T22_star"] = out.pop("T21") * scale, out.pop("T22") * scale
    return out


def point(eps: float, C: float, Co: float, mu: float, B: float, K: float, weighting="uniform", spins="mean",
          distribution="constant", rate="free_path", names=None) -> dict:
    """:func:`outputs` at one point, of checked floats, as floats: the per-law values
    kept (:data:`_KEPT`; found by :func:`_law_point` the first time), the rest in float
    arithmetic."""
    spin = names is None or any(n in SPIN_OUTPUTS for n in names)
    choices = choices_of(weighting, distribution, spins, rate)
    gen = choices.generated(mu != math.inf)
    row = (_law_tag(gen, choices, spin), eps, mu, K, B)
    values = _recall(row)
    if values is None:
        values = _keep(row, _law_point(gen, eps, mu, K, B, choices, spin))
    out = _law_outputs(dict(zip(_kept_keys(rate == "enskog", spin), values)), K, rate, spin)
    scale = _stress_scale(C, Co, rate)
    out["T21_star"], out["T22_star"] = out.pop("T21") * scale, out.pop("T22") * scale
    return out


def _law_point(gen, e: float, m: float, k: float, b: float, choices: Choices, spin: bool) -> list:
    """:func:`_per_law` at one (e, m, k, b) in the order of :func:`_kept_keys`, as floats:
    at mu = inf from the table in epsilon in float arithmetic where one is stored."""
    keys = _kept_keys(choices.enskog, spin)
    if m == math.inf and b < 1:
        table = tables._table(gen, b, k, choices, build=False)
        if table is not None:
            return _table_point(table, e, keys)
    at = _per_law(gen, *(np.array([v]) for v in (e, m, k, b)), choices, choices.enskog, spin)
    return [float(at[key][0]) for key in keys]


def _per_law_kept(gen, e, m, k, b, choices: Choices, enskog: bool, spin: bool) -> dict:
    """:func:`_per_law` at distinct rows, those kept from earlier calls (:data:`_KEPT`) not
    found again; batches of more than KEEP distinct sets bypass it."""
    if not 0 < e.size <= kept.KEEP:
        return _per_law(gen, e, m, k, b, choices, enskog, spin)
    keys, tag = _kept_keys(enskog, spin), _law_tag(gen, choices, spin)
    rows = [(tag, *r) for r in zip(e.tolist(), m.tolist(), k.tolist(), b.tolist())]
    values = [_recall(r) for r in rows]
    missing = [j for j, v in enumerate(values) if v is None]
    if missing:
        i = np.array(missing)
        at = _per_law(gen, e[i], m[i], k[i], b[i], choices, enskog, spin)
        for j, v in zip(missing, np.stack([at[key] for key in keys], axis=1).tolist()):
            values[j] = _keep(rows[j], v)
    return dict(zip(keys, np.array(values).T))
