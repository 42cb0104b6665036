"""The tables of w (eq 9) at finite mu with the mean spins: the closed form inside
the curve R + w = 1, the inside (flux weighting), outside and low-epsilon tables beyond
it, and :func:`_tabled_spins`, which reads them.
"""

from __future__ import annotations

import numpy as np

from . import series
from .geometry import _mu_at
from .distributions import averages_for
from .balance import _chandrupatla, _spin_fixed_point, exerts_torque
from .series import _chebyshev_points, _converged, _eps_to_nodes, _fit2, _nodes_to_eps, _plane_values, _trimmed


#: the outside table (R + w > 1): its epsilon range [OUTSIDE_EPS, eps_a] and degrees in
#: (epsilon, u).  Below about eps = 0.34 (B = 0, K = 1/2) a second event appears (a cone
#: edge touches the circle, w cos phi = 1 - R) in a lens of the plane whose fold would
#: spoil the series; from 0.4 the coefficients fall below 1e-15 by degree 30 and 33
OUTSIDE_EPS = 0.4
OUTSIDE_DEGREE = (39, 43)
#: degrees in (epsilon, phi / phi_1) and in (epsilon, phi) of the inside table of w
#: (:func:`_inside_fit`): below and above eps_a
INSIDE_DEGREE = ((39, 31), (23, 31))


def _closed_form(table: list) -> bool:
    """Whether the plane table holds w in closed form inside (:func:`_tabled_spins`)."""
    return "spin0" in table[0]["coef"]


def _piece(table: list, name: str) -> dict | None:
    """The piece ``name`` of a plane table ("outside", "inside"), or None."""
    return next((p for p in table[1:] if p["name"] == name), None)


def _apex_gap(gen, table: list, K: float, B: float, e, phi):
    """R + w - 1 by eq 9 at (e, phi) (1-D arrays), R from the plane table."""
    W, G = _steady_at(gen, table, K, B, e, phi)
    return G + np.sqrt(W) * (1 - np.cos(phi))


def _apex_top(gen, table: list, K: float, B: float) -> float:
    """eps_a, where the curve R + w = 1 meets mu = inf (phi = pi/2): 1 with the closed
    form (the uniform weighting's curve spans every epsilon); under the flux weighting the
    root at phi = pi/2 by Chandrupatla's method (0.637 at B = 0, K = 1/2), or 1 where
    R + w > 1 there for every epsilon."""
    if _closed_form(table):
        return 1.0

    def inside(e, i):  # 1 - R - w at mu = inf: increasing in eps
        return -_apex_gap(gen, table, K, B, e, np.full(e.size, np.pi / 2))

    if inside(np.array([1.0]), None)[0] <= 0:
        return 1.0
    return float(_chandrupatla(inside, np.array([0.0]), np.array([1.0]))[0])


def _first_outside(gen, table: list, K: float, B: float, e: np.ndarray) -> np.ndarray:
    """phi_1(e): the cone angle where the steady spins reach R + w = 1 (e <= eps_a).  With
    the closed form of :func:`_tabled_spins` by bisection (its W rises through
    (1 - R)^2), else by Chandrupatla's method on eq 9 solved."""
    if not _closed_form(table):
        return _chandrupatla(lambda p, i: _apex_gap(gen, table, K, B, e[i], p),
                             np.full(e.shape, 1e-9), np.full(e.shape, np.pi / 2))
    lo, hi = np.full(e.shape, 1e-9), np.full(e.shape, np.pi / 2)
    for _ in range(56):
        mid = (lo + hi) / 2
        c = series._series2(table[0]["coef"], 2 * e - 1, 4 / np.pi * mid - 1, ("R2", "spin0", "spin_gap"))
        below = mid * c["spin0"] / c["spin_gap"] < (1 - np.sqrt(c["R2"])) ** 2
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return (lo + hi) / 2


def _outside_phi(phi1, u):
    """The cone angle at u beyond the curve phi_1: phi = phi_1 + (pi/2 - phi_1) u^2."""
    return phi1 + (np.pi / 2 - phi1) * u * u


def _outside_u(phi1, phi):
    """u of the cone angle phi (:func:`_outside_phi`), clipped to [0, 1]."""
    return np.sqrt(np.clip((phi - phi1) / (np.pi / 2 - phi1), 0.0, 1.0))


def _steady_at(gen, table: list, K: float, B: float, e, phi):
    """(W, G) by eq 9 at (e, phi) (1-D arrays) for a table's build: R from the plane
    table, the iteration from its closed form continued (else from (1 - R)^2, its value
    on the curve R + w = 1); G = w cos(phi) - (1 - R), positive where a cone edge of the
    same-sign spin pairs reaches the circle."""
    closed = _closed_form(table)
    c = _plane_values(table, e, phi, ("R2", "spin0", "spin_gap") if closed else ("R2",))
    R, n = np.sqrt(c["R2"]), e.size
    at = averages_for(gen, e, _mu_at(gen, e, phi, K, B), np.full(n, K), np.full(n, B))
    W = _spin_fixed_point(at, R, start=phi * c["spin0"] / c["spin_gap"] if closed else (1 - R) ** 2)
    return W, np.sqrt(W) * np.cos(phi) - (1 - R)


def _edge(hi: float) -> str:
    """The epsilon map of a piece of the curve phi_1 ending at ``hi`` = eps_a
    (:func:`_nodes_to_eps`): where eps_a < 1 the curve meets phi = pi/2 like
    sqrt(eps_a - eps), so the map is squared (measured at B = 0, K = 1/2: phi_1 affine
    in eps stalls at 1e-4 by degree 39, squared it reaches 3e-15)."""
    return "none" if hi == 1.0 else "hi"


def _phi1_curve(gen, table: list, K: float, B: float, t, lo: float, hi: float, edge: str) -> tuple:
    """(epsilon and phi_1 at the nodes t of [lo, hi] (:func:`_nodes_to_eps`), the
    Chebyshev series through them, trimmed, or None where it has not converged)."""
    e = _nodes_to_eps(t, lo, hi, edge)
    phi1 = _first_outside(gen, table, K, B, e)
    curve = np.polynomial.chebyshev.chebfit(t, phi1, t.size - 1)
    return e, phi1, np.array(_trimmed(curve)) if _converged(curve) else None


def _outside_fit(gen, table: list, K: float, B: float, hi: float) -> dict | None:
    """The table of W = w^2 beyond the curve phi_1(eps) (R + w > 1), for eps in
    [OUTSIDE_EPS, hi = eps_a]: phi_1 as a Chebyshev series in eps, and W in (eps, u)
    (:func:`_outside_phi`), since W - its inside continuation grows like
    (phi - phi_1)^(5/2) (the apex leaving the circle), analytic in u.  None where it does
    not converge."""
    te, tu = (_chebyshev_points(d) for d in OUTSIDE_DEGREE)
    E, phi1, curve = _phi1_curve(gen, table, K, B, te, OUTSIDE_EPS, hi, _edge(hi))
    if curve is None:
        return None
    phi = _outside_phi(phi1[:, None], (tu[None, :] + 1) / 2).ravel()
    coef = _fit2({"W": _steady_at(gen, table, K, B, np.repeat(E, tu.size), phi)[0]}, te, tu)
    return None if coef is None else {"name": "outside", "lo": OUTSIDE_EPS, "hi": hi,
                                      "coef": {"phi1": curve.tolist(), **coef}}


def _inside_fit(gen, table: list, K: float, B: float, hi: float) -> dict | None:
    """The table of W = w^2 where the steady spins keep the apex inside (R + w <= 1),
    for a weighting without the closed form (the flux one): W / phi (analytic, W ~ phi
    as mu -> 0) for eps below hi = eps_a in (eps, phi / phi_1(eps)) (phi_1 as a series,
    :func:`_phi1_curve`), and above it, where the whole range of phi is inside, in
    (eps, phi) (INSIDE_DEGREE).  At B = 0, K = 1/2 the coefficients fall below 4e-14
    relative (phi_1: 4e-15).  None where some series does not converge."""
    (dl, dp), (dt, dq) = INSIDE_DEGREE
    tl, tp = _chebyshev_points(dl), _chebyshev_points(dp)
    E, phi1, curve = _phi1_curve(gen, table, K, B, tl, 0.0, hi, _edge(hi))
    if curve is None:
        return None
    phi = (phi1[:, None] * (tp[None, :] + 1) / 2).ravel()
    W = _steady_at(gen, table, K, B, np.repeat(E, tp.size), phi)[0]
    coef = _fit2({"W_in": W / phi}, tl, tp)
    if hi < 1.0:
        tt, tq = _chebyshev_points(dt), _chebyshev_points(dq)
        e, phi = (a.ravel() for a in np.meshgrid(_nodes_to_eps(tt, hi, 1.0, "none"), np.pi / 4 * (tq + 1),
                                                 indexing="ij"))
        top = _fit2({"W_top": _steady_at(gen, table, K, B, e, phi)[0] / phi}, tt, tq)
        coef = None if coef is None or top is None else {**coef, **top}
    return None if coef is None else {"name": "inside", "hi": hi, "coef": {"phi1": curve.tolist(), **coef}}


def _inside_values(piece: dict, e, phi) -> np.ndarray:
    """W from the inside table at (e, phi) (1-D arrays), NaN beyond the curve phi_1."""
    hi, coef, W = piece["hi"], piece["coef"], np.full(e.shape, np.nan)
    top = np.nonzero(e >= hi)[0]
    if top.size:
        x = _eps_to_nodes(e[top], hi, 1.0, "none")
        W[top] = phi[top] * series._series2(coef, x, 4 / np.pi * phi[top] - 1, ("W_top",))["W_top"]
    below = np.nonzero(e < hi)[0]
    x = _eps_to_nodes(e[below], 0.0, hi, _edge(hi))
    s = phi[below] / np.polynomial.chebyshev.chebval(x, coef["phi1"])
    i = np.nonzero(s <= 1)[0]
    W[below[i]] = phi[below[i]] * series._series2(coef, x[i], 2 * s[i] - 1, ("W_in",))["W_in"]
    return W


#: the low-epsilon outside table (:func:`_low_fit`): its pieces and their degrees
#: (along, across the curve where a cone edge reaches the circle)
LOW_DEGREE = {"lens": (71, 39), "upper": (55, 39), "left": (23, 31), "right": (31, 39)}


def _smoothstep(s):
    return s * s * (3 - 2 * s)


def _smoothstep_inverse(r):
    """s in [0, 1] with 3 s^2 - 2 s^3 = r."""
    return 0.5 - np.sin(np.arcsin(np.clip(1 - 2 * r, -1.0, 1.0)) / 3)


def _low_map(name: str, s, t, piece: dict):
    """(eps, u) of the point (s, t) in [0, 1]^2 of the low table's piece ``name``; the
    inverse is in :func:`_low_values`.  The lens is eps < eps_c(u) for u in [u_a, u_b]
    (eps_c the curve G = 0 as a series in s); "upper" lies above it, "left" and "right"
    beside it.  Squares put the curve G = 0 (where W has half-integer powers of G on
    both sides) and the corners where it meets eps = 0 at s = 0 or t = 0."""
    ua, ub, top = piece["ua0"], piece["ub0"], OUTSIDE_EPS
    if name in ("lens", "upper"):
        u = ua + (ub - ua) * _smoothstep(s)
        ec = np.polynomial.chebyshev.chebval(2 * s - 1, piece["coef"]["eps_c"])
        return (ec * (1 - t * t) if name == "lens" else ec + (top - ec) * t * t), u
    u = ua * (1 - s * s) if name == "left" else ub + (1 - ub) * s * s
    return top * t * t, u


def _low_fit(gen, table: list, K: float, B: float) -> dict | None:
    """The table of W beyond phi_1 (R + w > 1) for eps in [0, OUTSIDE_EPS], in (eps, u)
    (:func:`_outside_phi`).  Below eps = 0.34 (B = 0, K = 1/2) W is not analytic there:
    where a cone edge of the same-sign spin pairs reaches the circle, G = w cos(phi) -
    (1 - R) = 0, the eq 9 average has half-integer powers of the distance on both sides
    (measured: fits across it stall near 1e-7).  G > 0 on a lens reaching eps = 0 at
    u_a, u_b; the table has four pieces mapped to squares (:func:`_low_map`), each
    Chebyshev in both variables (LOW_DEGREE).  The lens's edge eps_c(u) comes from
    Chandrupatla's method on G.  None where this picture does not hold (another number
    of sign changes of G) or a series does not converge."""
    cheb = np.polynomial.chebyshev
    te = _chebyshev_points(OUTSIDE_DEGREE[0])
    curve = _phi1_curve(gen, table, K, B, te, 0.0, OUTSIDE_EPS, "none")[2]
    if curve is None:
        return None

    def gap(e, u):
        phi1 = cheb.chebval(_eps_to_nodes(e, 0.0, OUTSIDE_EPS, "none"), curve)
        return _steady_at(gen, table, K, B, e, _outside_phi(phi1, u))

    u = np.linspace(0, 1, 33)
    lens = gap(np.zeros(u.size), u)[1] > 0
    edges = np.nonzero(np.diff(lens.astype(int)))[0]
    if edges.size != 2 or lens[0] or (gap(np.full(u.size, OUTSIDE_EPS), u)[1] > 0).any():
        return None
    sign = np.array([1.0, -1.0])  # G rises through 0 at u_a, falls at u_b
    ua, ub = _chandrupatla(lambda x, i: sign[i] * gap(0 * x, x)[1], u[edges], u[edges + 1])
    piece = {"lo": 0.0, "ua0": float(ua), "ub0": float(ub), "coef": {"phi1": curve}}
    ts = _chebyshev_points(LOW_DEGREE["lens"][0])
    at_s = ua + (ub - ua) * _smoothstep((ts + 1) / 2)
    ec = _chandrupatla(lambda x, i: -gap(x, at_s[i])[1], np.zeros(ts.size), np.full(ts.size, OUTSIDE_EPS))
    series = cheb.chebfit(ts, ec, ts.size - 1)
    if not _converged(series):
        return None
    piece["coef"]["eps_c"] = np.array(_trimmed(series))
    for name, degrees in LOW_DEGREE.items():
        tx, ty = (_chebyshev_points(d) for d in degrees)
        s, t = (a.ravel() for a in np.meshgrid((tx + 1) / 2, (ty + 1) / 2, indexing="ij"))
        fit = _fit2({name: gap(*_low_map(name, s, t, piece))[0]}, tx, ty)
        if fit is None:
            return None
        piece["coef"].update(fit)
    piece["coef"] = {k: np.asarray(v).tolist() for k, v in piece["coef"].items()}  # (as stored)
    return piece


def _low_values(piece: dict, e, phi) -> np.ndarray:
    """W from the low table at (e, phi) (1-D arrays, e < OUTSIDE_EPS, phi beyond phi_1)."""
    cheb = np.polynomial.chebyshev
    coef, ua, ub, top = piece["coef"], piece["ua0"], piece["ub0"], OUTSIDE_EPS
    u = _outside_u(cheb.chebval(_eps_to_nodes(e, 0.0, top, "none"), coef["phi1"]), phi)
    names = list(LOW_DEGREE)  # the piece of each point, by its index in LOW_DEGREE
    s, t = np.empty(e.shape), np.sqrt(e / top)
    piece_of = np.where(u < ua, names.index("left"), np.where(u > ub, names.index("right"), names.index("lens")))
    side = u < ua
    s[side] = np.sqrt(1 - u[side] / ua)
    side = u > ub
    s[side] = np.sqrt((u[side] - ub) / (1 - ub))
    mid = np.nonzero((u >= ua) & (u <= ub))[0]
    s[mid] = _smoothstep_inverse((u[mid] - ua) / (ub - ua))
    ec = cheb.chebval(2 * s[mid] - 1, coef["eps_c"])
    above = e[mid] >= ec
    piece_of[mid[above]] = names.index("upper")
    t[mid] = np.sqrt(np.where(above, (e[mid] - ec) / (top - ec), 1 - e[mid] / ec))
    W = np.empty(e.shape)
    for n, key in enumerate(names):
        i = np.nonzero(piece_of == n)[0]
        if i.size:
            W[i] = series._series2(coef, 2 * s[i] - 1, 2 * t[i] - 1, (key,))[key]
    return W


def _tabled_spins(plane: list, e, m, b, R, phi) -> tuple[np.ndarray, np.ndarray | None]:
    """(w of eq 9, a start for its iteration, or None) from a plane table, NaN where the
    table does not hold it and where there is no torque.

    The Maxwellian (Gaussian spins smooth every edge): W / phi tabled over the whole
    plane (W ~ phi as mu -> 0).  The constant distribution: where the steady spins keep
    the cone's apex inside the circle for every theta (R + w <= 1), w in closed form
    under the uniform weighting (below), from the inside table under the flux weighting
    (:func:`_inside_fit`); beyond, from the outside table (eps >= OUTSIDE_EPS; below it
    :func:`_per_law` takes the low table, :func:`_low_fit`).  The start for eq 9 where
    it is still solved is the closed form continued (within 3 % of W), or None.

    Inside, the eq 9 average of every sign pair is linear in W = w^2 (to 2e-14 in 400
    random cases of (eps, mu, B, K, w), and by mpmath in a test; not so under the flux
    weighting), though the sticking and sliding pieces move with w: S(W) = S0 + S1 W
    with S0 = S(0), S1 from S((1 - R)^2 / 4).  S0 ~ phi^2 and 1 - S1 ~ phi as mu -> 0, so
    S0 / phi^2 and (1 - S1) / phi are tabled (analytic in (epsilon, phi)), and
    W = phi (S0 / phi^2) / ((1 - S1) / phi) keeps its digits at small mu.  That is the
    root where it is at most (1 - R)^2: the low-friction side of the curve R + w = 1
    (mu below 0.05 at eps = 0, 0.35 at 0.8, 1.8 at 1 for B = 0, K = 1/2)."""
    w = np.full(R.shape, np.nan)
    torque = exerts_torque(m, b)
    if "W_phi" in plane[0]["coef"]:  # the Maxwellian: W = phi (W / phi) everywhere
        W = phi * _plane_values(plane, e, phi, ("W_phi",))["W_phi"]
        w[torque] = np.sqrt(np.maximum(W[torque], 0.0))
        return w, None
    closed, inside_piece = _closed_form(plane), _piece(plane, "inside")
    if closed:
        c = _plane_values(plane, e, phi, ("spin0", "spin_gap"))
        W = phi * c["spin0"] / c["spin_gap"]
        inside = torque & (W >= 0) & (W <= (1 - R) ** 2)
    elif inside_piece is not None:
        W = _inside_values(inside_piece, e, phi)
        inside = torque & (W >= 0)
    else:
        return w, None
    w[inside] = np.sqrt(W[inside])
    piece = _piece(plane, "outside")
    if piece is not None:
        lo, hi = piece["lo"], piece["hi"]
        i = np.nonzero(torque & ~inside & (e >= lo) & (e <= hi))[0]
        x = _eps_to_nodes(e[i], lo, hi, _edge(hi))
        phi1 = np.polynomial.chebyshev.chebval(x, piece["coef"]["phi1"])
        u = _outside_u(phi1, phi[i])
        w[i] = np.sqrt(np.maximum(series._series2(piece["coef"], x, 2 * u - 1, ("W",))["W"], 0.0))
    return w, np.maximum(W, 0.0) if closed else None
