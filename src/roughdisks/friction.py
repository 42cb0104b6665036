"""The run-time path of model "exact": Walton's contact law (friction mu, roughness B,
inertia K) and the closure choices (weighting, distribution, spins, rate).

The generated modules hold the closed-form alpha integrals of every average:
``generated/walton.py`` (or ``walton_flux.py``) per piece of the collision arc
(derivation/friction.py), ``generated/maxwell.py`` (``maxwell_flux.py``) the
Gaussian averages at one theta with the report's law (derivation/maxwell.py),
``generated/maxwell_walton.py`` (``maxwell_walton_flux.py``) those with Walton's
law as linear combinations of Gaussian wedge moments (derivation/maxwell_walton.py,
:func:`wedge_moments`, :class:`MaxwellWaltonAverages`).  What depends on the
numbers is done here:

1. :func:`pieces` -- plane geometry: at each theta the sticking cone
   |g| <= k V_AN cuts the collision arc into at most five sticking and sliding
   pieces, each as its midpoint and half-width, the widths next to the arc's
   edges found from chords so that the thin sliding pieces of large mu keep
   their digits.
2. :func:`mean_averages` -- dM1, dM2, dE with the mean spins (A5): the theta
   integrand is analytic (the cone's apex R(sin 2theta, cos 2theta) lies inside
   the unit circle for R < 1), so one Gauss-Legendre rule on [0, pi] up to
   R_SMOOTH; above it (Enskog's rate at small epsilon) the panels of step 3.
3. :func:`spin_average` and :func:`fluct_averages` -- the eq 9 average and the
   averages with fluctuating spins, over the spin-sign pairs.  For s_A = s_B the
   apex moves by -/+ w and may leave the circle: the pieces then change at angles
   theta known in closed form, which split the theta range into panels
   (:func:`_panels`).
4. :class:`Averages`, :class:`MaxwellAverages` -- the three averages the closure
   needs, for either distribution, in one set of units.
5. :func:`solve` -- eq 14 by Chandrupatla's bracketing method in R, eq 9 by a
   secant in w^2 (coupled, with fluctuating spins); once per distinct
   (epsilon, mu, B, K).
6. :func:`outputs` -- the constitutive relations, free-path or Enskog stresses;
   a large batch at mu = inf from Chebyshev tables in epsilon (:func:`_table`), at
   finite mu with the mean spins from tables in (epsilon, cone angle) of R and the
   averages (:func:`_plane`, :func:`_below_one_fit`) and of w where they hold it
   (:func:`_tabled_spins`, :func:`_inside_fit`, :func:`_outside_fit`,
   :func:`_low_fit`); the per-law values of recent distinct sets kept for later calls
   (:data:`_KEPT`); one point of Python numbers in float arithmetic (:func:`point`).

Units inside: sqrt(2) v' = 1 and D = 1, so D gamma = 2 R and w = w' D / (sqrt(2) v').
"""

from __future__ import annotations

import hashlib
import importlib
import logging
import math
import time
import threading
from collections import OrderedDict
from functools import lru_cache
from math import comb

import numpy as np

_LOG = logging.getLogger("roughdisks")

#: the largest R searched for the constant distribution (every solution of the free-path
#: closures is below 0.85)
R_MAX = 0.9
#: the lower end of eq 14's bracket where it has no root above 1e-3 (R^2 ~ 0.375 mu at
#: eps = 1 as mu -> 0: R = 6e-4 at the smallest mu, 1e-6); below it :func:`solve`
#: refuses the point: R's error grows like 1/R (eq 14's relative residual against
#: mpmath 5e-14 at R = 1.7e-3, 3.5e-13 at 1.7e-4, 3.6e-12 at 1.7e-5), and at eps = 1
#: with mu = 0 the balance is rounding (a root would be found near 1e-16)
R_LOW = 1e-4
#: relative step at which the root iterations stop: R (Chandrupatla's bracket) and
#: W = w^2 (secant, superlinear: its last iterate is far closer; see the mu -> inf tests)
R_STEP_TOL = 1e-13
W_STEP_TOL = 1e-10
#: R up to which the theta integrands with the mean spins are taken as analytic (one
#: Gauss-Legendre rule); above it the collision arc nearly vanishes (R sin 2theta -> 1)
#: and panels are split at the arc's edges (:func:`_panels`)
R_SMOOTH = 0.9
#: half-width below which a sliding piece's moments come from its own 5-point rule
#: (relative error < 1e-15 for the degree-3 trigonometric integrands)
THIN = 0.05
#: mu above which mu is taken as this (the sliding contribution is O(1/mu))
MU_CAP = 1e100
#: cos phi (:func:`cone`) below which a contact is taken to stick everywhere.  The
#: sliding pieces are then O(cos phi) wide and change every average by at most
#: 0.5 cos phi relative (measured at K = 0.5, 1e-3, 1e-9), below rounding, while the
#: rounding of their widths, amplified by the (mu/K)^2 of the sliding terms, grows
#: as cos phi falls: 1e-15 relative at cos phi = 1e-18, 1e-13 at 1e-20, garbage or
#: NaN beyond (mu = 1e50 at K = 1/2; K = 1e-35 at mu = 0.3).  Above it: < 3e-16.
STICK_ALL = 1e-17


@lru_cache(maxsize=None)
def _rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


def _theta_rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    """(theta, weights): the n-point Gauss-Legendre rule on [0, pi], where the integrand is analytic."""
    x, wq = _rule(n)
    return np.pi / 2 * (x + 1), np.pi / 2 * wq


def cone(gen, eps, mu, K, B):
    """(cos phi, sin phi): the direction of the sticking cone's upper edge, slope
    tan phi = mu b / a; phi = pi/2 (sticking everywhere) for mu = inf."""
    a, b = gen.contact(eps, K, B)
    kb = mu * b
    with np.errstate(invalid="ignore", divide="ignore"):
        hyp = np.hypot(a, kb)
        c, s = a / hyp, kb / hyp
    # mu = inf (or so large, or K so small, that no sliding piece shows: STICK_ALL); or
    # B = 1 with mu = 0 (no torque either way)
    vertical = np.isinf(kb) | (hyp == 0) | (a < STICK_ALL * kb)
    return np.where(vertical, 0.0, c), np.where(vertical, 1.0, s)


def _roots(x0, y0, cphi, tsphi, q):
    """The crossings t > 0 of the ray p + t e, e = (cphi, tsphi), with the unit circle:
    (far, near) roots, each NaN where it is not a crossing."""
    pe = x0 * cphi + y0 * tsphi
    disc = pe * pe - q
    sq = np.sqrt(np.maximum(disc, 0.0))
    far = np.where(pe > 0, -q / np.where(pe + sq > 0, pe + sq, 1.0), sq - pe)  # the larger root
    with np.errstate(invalid="ignore", divide="ignore"):
        near = q / far  # the product of the roots is q
    real = disc >= 0
    return np.where(real & (far > 0), far, np.nan), np.where(real & (q > 0) & (pe < 0), near, np.nan)


def _offsets(x0, s0, y0, a2, cphi, tsphi, t):
    """(ccw angle from E_lo = (x0, -s0) to Q = p + t e, ccw angle from Q to E_hi = (x0, s0)).

    Each from the chord Q - E, whose x part t cphi keeps its digits, so a thin
    piece next to a collision edge has an accurate width.  Where x0 < -1 the whole
    circle collides (a2 = pi, E_lo = E_hi = (-1, 0)) and the plain angles are used."""
    dx = t * cphi
    qx, qy = x0 + dx, y0 + t * tsphi
    root = s0 + np.sqrt(np.maximum(1 - qx * qx, 0.0))
    root = np.where(root > 0, root, 1.0)  # zero only on an empty arc (x0 = 1) or a full one
    dy = np.where(qy < 0, dx * (qx + x0) / root, qy + s0)  # Q - E_lo
    coarse = np.mod(np.arctan2(qy, qx) + a2, 2 * np.pi)
    # near the edge (or just short of it, rounded to near 2 pi): the chord form, signed
    edge = x0 >= -1  # the arc has edges at (x0, -+s0)
    near_edge = edge & ((coarse < 1) | (coarse > a2 + np.pi))
    from_lo = np.where(near_edge, np.arctan2(x0 * dy + s0 * dx, 1 + x0 * dx - s0 * dy), coarse)
    dy = np.where(qy > 0, -dx * (qx + x0) / root, qy - s0)  # Q - E_hi
    coarse = np.mod(a2 - np.arctan2(qy, qx), 2 * np.pi)
    near_edge = edge & ((coarse < 1) | (coarse > a2 + np.pi))
    to_hi = np.where(near_edge, np.arctan2(s0 * dx - x0 * dy, 1 + x0 * dx + s0 * dy), coarse)
    return from_lo, to_hi


def pieces(x0, y0, cphi, sphi):
    """The collision arc [-a2, a2] (a2 = arccos(clip(x0, -1, 1)): empty where x0 > 1, the
    whole circle where x0 < -1) cut by the sticking cone with apex (x0, y0) and edges
    along (cphi, +-sphi): up to five pieces (some empty), each as (m, h, sticks, slip
    sign), m its midpoint and h its half-width."""
    s0 = np.sqrt(np.maximum(1 - x0 * x0, 0.0))
    a2 = np.arctan2(s0, x0)
    q = x0 * x0 + y0 * y0 - 1
    crossings, roots = [], []
    for tsphi in (sphi, -sphi):
        for t in _roots(x0, y0, cphi, tsphi, q):
            roots.append(t)
            lo, hi = _offsets(x0, s0, y0, a2, cphi, tsphi, np.nan_to_num(t))
            ok = ~np.isnan(t)
            crossings.append((np.where(ok, np.clip(lo, 0, 2 * a2), 2 * a2), np.where(ok, np.clip(hi, 0, 2 * a2), 0.0)))
    # crossings that occur nowhere (near roots, when every apex is inside) add no piece
    crossings = [c for c, t in zip(crossings, roots) if not np.isnan(t).all()] or crossings[:1]
    lo = np.stack([c[0] for c in crossings], axis=-1)
    hi = np.stack([c[1] for c in crossings], axis=-1)
    order = np.argsort(lo, axis=-1, kind="stable")
    lo, hi = np.take_along_axis(lo, order, -1), np.take_along_axis(hi, order, -1)
    a2e = a2[..., None] * np.ones_like(lo[..., :1])
    start = np.concatenate([np.zeros_like(a2e), lo], axis=-1)  # offsets of the piece starts from E_lo
    end = np.concatenate([lo, 2 * a2e], axis=-1)
    to_hi = np.concatenate([2 * a2e, hi], axis=-1)  # from each start to E_hi
    last = end >= 2 * a2e  # the piece ending at E_hi (and empty ones after it)
    width = np.where(last, np.where(start >= 2 * a2e, 0.0, to_hi), end - start)
    half = np.maximum(width, 0.0) / 2
    mid = np.where(last, a2e - half, -a2e + start + half)
    c, s = np.cos(mid), np.sin(mid)
    g, van = s - y0[..., None], c - x0[..., None]
    sticks = np.abs(g) * cphi[..., None] <= sphi[..., None] * van
    return mid, half, sticks, np.sign(g)


def _shifted_moments(monomials, M, mid, half, x0, y0, use):
    """int V_AN^p g^q dalpha over each piece where ``use``, V_AN = cos - x0,
    g = sin - y0: from the moments M of cos^p sin^q by the binomial theorem, except on
    thin pieces (h < THIN), where a Gauss-Legendre rule on the piece avoids the
    cancellation."""
    index = {pq: i for i, pq in enumerate(monomials)}
    X = [np.ones_like(x0), -x0, x0 * x0, -x0 * x0 * x0]
    Y = [np.ones_like(y0), -y0, y0 * y0, -y0 * y0 * y0]
    N = np.stack([sum(comb(p, i) * comb(q, j) * X[p - i] * Y[q - j] * M[index[(i, j)]]
                      for i in range(p + 1) for j in range(q + 1)) for p, q in monomials])
    thin = np.nonzero(use & (half < THIN) & (half > 0))
    if thin[0].size:
        x, wq = _rule(5)
        alpha = mid[thin][:, None] + half[thin][:, None] * x
        V, G = np.cos(alpha) - x0[thin][:, None], np.sin(alpha) - y0[thin][:, None]
        for k, (p, q) in enumerate(monomials):
            N[(k, *thin)] = (V**p * G**q) @ wq * half[thin]
    return N


def _integrands(gen, kind, theta, R, eps, mu, K, B, cphi, sphi, w=0.0, sA=0, sB=0):
    """The generated alpha integrals at every theta node (arrays broadcast together)."""
    st, ct = np.sin(theta), np.cos(theta)
    x0, y0 = gen.apex(st, ct, R, w, sA, sB)
    shape = np.broadcast_shapes(np.shape(x0), np.shape(y0), np.shape(cphi))
    mid, half, sticks, sign = pieces(*(np.broadcast_to(a, shape) for a in (x0, y0, cphi, sphi)))
    M = np.stack(gen.moments(mid, half), axis=0)  # (monomial, ..., piece)
    slides = ~sticks
    N = _shifted_moments(gen.MONOMIALS, M, mid, half, x0[..., None] + 0 * mid, y0[..., None] + 0 * mid, slides)
    # the sliding contribution is O(1/mu): beyond MU_CAP it is below 1e-100, and
    # capping keeps mu^2 finite
    mu_s = np.minimum(mu, MU_CAP)
    args = (tuple((M * sticks).sum(-1)), tuple((N * slides).sum(-1)), tuple((N * (slides * sign)).sum(-1)),
            st, ct, R, eps, mu_s, K, B)
    return gen.mean(*args) if kind == "mean" else getattr(gen, kind)(*args, w, sA, sB)


def _sums(f: dict, theta, weights) -> dict:
    """The theta integrals of the alpha integrals ``f``: dM1, dM2, dE averaged (divided by
    the integral of the weight); dM1_sin, dM2_sin the same with the factor sin(theta)
    (Enskog's transfer across a line: the pair straddles it with probability
    D sin(theta)); flux the integral of the weight itself.  For the eq 9 integrand
    ("spin" in ``f``): {"spin": its average}."""
    norm = (f["norm"] * weights).sum(axis=-1)
    if "spin" in f:
        return {"spin": (f["spin"] * weights).sum(axis=-1) / norm}
    out = {k: (f[k] * weights).sum(axis=-1) / norm for k in ("dM1", "dM2", "dE")}
    for k in ("dM1", "dM2"):
        out[f"{k}_sin"] = (f[k] * np.sin(theta) * weights).sum(axis=-1) / norm
    out["flux"] = norm
    return out


def mean_averages(gen, R, eps, mu, K, B) -> dict:
    """dM1/m, dM2/m, dE/m (mean spins, units sqrt(2) v' = D = 1) at R, with :func:`_sums`'
    sin-weighted averages and flux; 1-D parameter arrays."""
    return pair_sums(gen, "mean", R, 0 * np.asarray(R, dtype=float), eps, mu, K, B)


def _panels(R, w, phi, sigma, k: int):
    """theta nodes and weights (shape (..., panels * k)) on panels split where the pieces of
    the sign pair s_A + s_B = sigma change formula: the apex on the circle
    (cos 2theta = (R^2 + w^2 sigma^2/4 - 1)/(sigma w R)), a cone edge tangent
    to it (cos(2theta + tau phi) = (sigma w cos(phi)/2 + rho)/R, tau, rho = +-1) and
    the collision arc's edges meeting (R sin 2theta = +-1: no collision beyond +1,
    the whole circle beyond -1).  Where an event does not occur its cosine is
    clipped to +-1: the panel edge goes where it comes closest, at the near-singularity
    that would otherwise slow the rule (R -> 1: the arc nearly vanishes and the apex
    nearly touches the circle)."""
    cands = []
    with np.errstate(invalid="ignore", divide="ignore"):
        c2 = (R * R + (sigma * w / 2) ** 2 - 1) / (sigma * w * R)
        # (only where the arc can nearly vanish: R <= R_SMOOTH keeps the 11 panels)
        edges = [(rho / R, -np.pi / 2) for rho in (1, -1)] if np.any(R > R_SMOOTH) else []
        for c, shift in [(c2, 0.0)] + [((sigma * w * np.cos(phi) / 2 + rho) / R, tau * phi)
                                        for tau in (1, -1) for rho in (1, -1)] + edges:
            a = np.arccos(np.clip(c, -1, 1))
            cands += [np.mod((a - shift) / 2, np.pi), np.mod((-a - shift) / 2, np.pi)]
    cands = np.stack(cands, axis=-1)
    # a candidate that does not occur still splits the range: evenly, so that every
    # panel stays short
    spread = np.pi * np.arange(1, cands.shape[-1] + 1) / (cands.shape[-1] + 1)
    cands = np.sort(np.where(np.isnan(cands), spread, cands), axis=-1)
    edges = np.concatenate([np.zeros_like(cands[..., :1]), cands, np.full_like(cands[..., :1], np.pi)], axis=-1)
    a, b = edges[..., :-1, None], edges[..., 1:, None]
    x, wq = _rule(k)
    # theta = a + (b - a) u^2 (3 - 2u): at a breakpoint a piece appears with a width
    # growing like a square root; in u that is analytic again, so Gauss-Legendre in u
    # converges geometrically
    u = (x + 1) / 2
    theta = (a + (b - a) * u * u * (3 - 2 * u)).reshape(*edges.shape[:-1], -1)
    weights = ((b - a) * 3 * u * (1 - u) * wq).reshape(theta.shape)
    return theta, weights


def needs_panels(R, mu, B, sigma) -> np.ndarray:
    """Per point, whether the theta integrand of the sign pair s_A + s_B = sigma has
    breakpoints (the panels of :func:`_panels`) rather than being analytic (one
    Gauss-Legendre rule): R > R_SMOOTH (the collision arc may vanish), or, for
    sigma != 0, a contact that can slide (finite mu > 0, B < 1: the apex may leave the
    circle).  With sigma = 0 and R <= R_SMOOTH the apex stays inside the circle."""
    slides = np.isfinite(mu) & (mu > 0) & (B < 1)
    return (R > R_SMOOTH) | (slides & (sigma != 0))


def pair_sums(gen, kind, R, w, eps, mu, K, B, sA=0, sB=0) -> dict:
    """The theta sums (:func:`_sums`; kind "spin": {"spin": the eq 9 average}) of one sign
    pair's alpha integrals (kind "mean": the mean spins), 1-D parameter arrays: the
    points whose integrand is analytic in theta by the single rule, the others on
    panels (:func:`needs_panels`), each group in one batch."""
    arrays = [np.asarray(a, dtype=float) for a in (R, w, eps, mu, K, B)]
    need = needs_panels(arrays[0], arrays[3], arrays[5], sA + sB)
    out = {}
    for panels in (False, True):
        i = np.nonzero(need == panels)[0]
        if i.size == 0 and (panels or need.size):
            continue
        Ri, wi, *law = (a[i][..., None] for a in arrays)
        cphi, sphi = cone(gen, *law)
        if panels:
            theta, weights = _panels(Ri[..., 0], wi[..., 0], np.arctan2(sphi, cphi)[..., 0], sA + sB, gen.PANEL_NODES)
        else:
            theta, weights = _theta_rule(gen.THETA_NODES)
        f = _integrands(gen, kind, theta, Ri, *law, cphi, sphi, wi, sA, sB)
        for k, v in _sums(f, theta, weights).items():
            out.setdefault(k, np.empty(need.shape))[i] = v
    return out


def spin_average(gen, R, w, eps, mu, K, B) -> np.ndarray:
    """<(omega*_B - Omega)^2> over theta, alpha and the four sign pairs (eq 9, 28),
    units (sqrt(2) v'/D)^2, at R and w (1-D parameter arrays).

    The mirror alpha -> -alpha, theta -> pi/2 - theta, (s_A, s_B) -> (-s_A, -s_B)
    maps the collision domain onto itself and g onto -g, leaving (omega*_B - Omega)^2
    unchanged: the pair (-1, -1) averages as (1, 1), and (-1, 1) as (1, -1)."""
    return sum(pair_sums(gen, "spin", R, w, eps, mu, K, B, sA, sB)["spin"] / 2 for sA, sB in ((1, -1), (1, 1)))


def fluct_averages(gen, R, w, eps, mu, K, B) -> dict:
    """dM1/m, dM2/m, dE/m averaged over the spins Omega +- w as well (eq 8, the four sign
    pairs): the closure choice spins="fluctuating"; units sqrt(2) v' = D = 1."""
    total = {}
    for sA, sB in ((1, -1), (-1, 1), (1, 1), (-1, -1)):
        pair = pair_sums(gen, "fluct", R, w, eps, mu, K, B, sA, sB)
        total = {k: total.get(k, 0.0) + v / 4 for k, v in pair.items()}  # the weight is spin-free: so is flux
    return total


def _chandrupatla(f, lo, hi, tol=R_STEP_TOL, iters=100, low_lo=None):
    """Root of f(x, i) (f at the points i) in [lo, hi] with f(lo) < 0 < f(hi), for every
    point, by Chandrupatla's bracketing method (inverse quadratic interpolation, with
    bisection where it would not be safe); NaN where f does not change sign.
    Each point stops once its bracket is below tol relative."""
    everywhere = np.arange(lo.size)
    a, b = lo.copy(), hi.copy()
    fa, fb = f(a, everywhere), f(b, everywhere)
    # a root below lo (eq 14 as eps -> 1 with mu -> 0): lo moved down to low_lo
    low = everywhere[(fa >= 0) & (fb > 0)]
    if low.size and low_lo is not None:
        a[low] = low_lo
        fa[low] = f(a[low], low)
    c, fc = a.copy(), fa.copy()
    ok = (fa < 0) & (fb > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.clip(np.where(ok, fa / (fa - fb), 0.5), 0.01, 0.99)  # first step: the secant
    root = np.full(lo.shape, np.nan)
    active = everywhere[ok]
    for _ in range(iters):
        if active.size == 0:
            break
        i = active
        xt = a[i] + t[i] * (b[i] - a[i])
        ft = f(xt, i)
        same = np.sign(ft) == np.sign(fa[i])
        c[i] = np.where(same, a[i], b[i])
        fc[i] = np.where(same, fa[i], fb[i])
        b[i] = np.where(same, b[i], a[i])
        fb[i] = np.where(same, fb[i], fa[i])
        a[i], fa[i] = xt, ft
        best = np.abs(fa[i]) < np.abs(fb[i])
        xm = np.where(best, a[i], b[i])
        root[i] = xm
        tl = tol * np.abs(xm) / np.abs(b[i] - c[i])
        done = (tl > 0.5) | (ft == 0)
        with np.errstate(invalid="ignore", divide="ignore"):
            xi = (a[i] - b[i]) / (c[i] - b[i])
            phi = (fa[i] - fb[i]) / (fc[i] - fb[i])
            iqi = (fa[i] / (fb[i] - fa[i]) * fc[i] / (fb[i] - fc[i])
                   + (c[i] - a[i]) / (b[i] - a[i]) * fa[i] / (fc[i] - fa[i]) * fb[i] / (fc[i] - fb[i]))
        safe = (phi**2 < xi) & ((1 - phi) ** 2 < 1 - xi)
        t[i] = np.clip(np.where(safe, iqi, 0.5), tl, 1 - tl)
        active = i[~done]
    return root


#: points per batch of the theta-alpha averages (:class:`Averages`): their arrays take
#: about 0.85 MB per point for the constant distribution's panels (0.22 MB for the
#: Maxwellian's), so a batch of 10^5 distinct sets would need some 85 GB at once; in
#: batches of 64 the peak stays near 55 MB, and batches of 32-256 points cost the same
#: per point as one of 1024 (measured: 5.1-5.6 against 6.1 ms per eq 9 and fluctuating
#: average)
BATCH = 64


class Averages:
    """The three averages the closure needs, at points ``i`` (an index array) of the
    parameter arrays, in units sqrt(2) v' = D = 1: ``mean(R, i)`` (dM1, dM2, dE with
    the mean spins), ``fluct(R, w, i)`` (the same over the spin fluctuations) and
    ``spin(R, w, i)`` (the eq 9 average); each in batches of at most BATCH points."""

    def __init__(self, gen, eps, mu, K, B):
        self.gen, self.eps, self.mu, self.K, self.B = gen, eps, mu, K, B

    def _p(self, i):
        return self.eps[i], self.mu[i], self.K[i], self.B[i]

    @staticmethod
    def _batched(average, i, *values):
        """average(*values, i) over batches of BATCH points, joined."""
        i = np.asarray(i)
        if i.size <= BATCH:
            return average(*values, i)
        values = [np.broadcast_to(v, i.shape) for v in values]
        parts = [average(*(v[s:s + BATCH] for v in values), i[s:s + BATCH]) for s in range(0, i.size, BATCH)]
        if isinstance(parts[0], dict):
            return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        return np.concatenate(parts)

    def mean(self, R, i):
        return self._batched(self._mean, i, R)

    def fluct(self, R, w, i):
        return self._batched(self._fluct, i, R, w)

    def spin(self, R, w, i):
        return self._batched(self._spin, i, R, w)

    def _mean(self, R, i):
        return mean_averages(self.gen, R, *self._p(i))

    def _fluct(self, R, w, i):
        return fluct_averages(self.gen, R, w, *self._p(i))

    def _spin(self, R, w, i):
        return spin_average(self.gen, R, w, *self._p(i))


class MaxwellAverages(Averages):
    """Maxwellian fluctuations with the report's contact law (generated/maxwell.py, units
    v' = D = 1, converted here: velocities / sqrt 2, energies and spins^2 / 2)."""

    def _theta(self, kind, R, i, w=None):
        theta, weights = _theta_rule(self.gen.THETA_NODES)
        st, ct = np.sin(theta), np.cos(theta)
        R = np.asarray(R, dtype=float)[..., None]
        eps, _, K, B = (a[..., None] for a in self._p(i))
        H = self.gen.moments(self.gen.shift(st, ct, R))
        args = (H, st, ct, R, eps, K, B) + (() if w is None else (np.sqrt(2) * np.asarray(w)[..., None],))
        return _sums(getattr(self.gen, kind)(*args), theta, weights)

    def _units(self, a):
        """v' = 1 to sqrt(2) v' = 1: velocities / sqrt 2, energies / 2; the flux (of V_AN
        under the Gaussian density, per theta) / sqrt 2, and times 2 pi, the alpha
        measure the constant distribution's flux carries (see Averages.enskog_flux)."""
        r2 = np.sqrt(2)
        return {"dM1": a["dM1"] / r2, "dM2": a["dM2"] / r2, "dE": a["dE"] / 2, "dM1_sin": a["dM1_sin"] / r2,
                "dM2_sin": a["dM2_sin"] / r2, "flux": a["flux"] / r2 * 2 * np.pi}

    def _mean(self, R, i):
        return self._units(self._theta("mean", R, i))

    def _fluct(self, R, w, i):
        return self._units(self._theta("fluct", R, i, w))

    def _spin(self, R, w, i):
        return self._theta("spin", R, i, w)["spin"] / 2


def wedge_moments(monomials, Px, Py, lo, hi, n: int) -> list:
    """E[X^p Y^q; the angle of (X, Y) in [lo, hi]] for (X, Y) = Z - P, Z a standard 2-D
    normal (arrays broadcast together; lo, hi within [-pi/2, pi/2]).

    In polar coordinates (rho, phi) about P the density is
    exp(-(|P|^2 - A^2)/2) exp(-(rho - A)^2/2) / (2 pi) with A = -P.e(phi), so the
    radial integral is closed form: F_k = exp(-(|P|^2 - A^2)/2) int_0^inf rho^k
    exp(-(rho - A)^2/2) d rho, F_0 = sqrt(pi/2) erfc(-A/sqrt 2) exp(-(|P|^2 - A^2)/2),
    F_1 = exp(-|P|^2/2) + A F_0, F_k = A F_(k-1) + (k - 1) F_(k-2) (no overflow:
    |P|^2 >= A^2).  The angle is integrated by an n-point Gauss-Legendre rule, the
    integrand being analytic in phi."""
    from scipy.special import erfc

    x, wq = _rule(n)
    half, mid = (hi - lo)[..., None] / 2, (hi + lo)[..., None] / 2
    phi = mid + half * x
    ce, se = np.cos(phi), np.sin(phi)
    Px, Py = Px[..., None], Py[..., None]
    A = -(Px * ce + Py * se)
    P2 = Px * Px + Py * Py
    F = [np.sqrt(np.pi / 2) * erfc(-A / np.sqrt(2)) * np.exp(-(P2 - A * A) / 2)]
    F.append(np.exp(-P2 / 2) + A * F[0])
    for k in range(2, 5):
        F.append(A * F[-1] + (k - 1) * F[-2])
    wt = half * wq / (2 * np.pi)
    return [(ce**p * se**q * F[p + q + 1] * wt).sum(axis=-1) for p, q in monomials]


class MaxwellWaltonAverages(Averages):
    """Maxwellian fluctuations with Walton's law (generated/maxwell_walton.py), units
    sqrt(2) v' = D = 1: at each theta the moments of the Gaussian (V_AN, g) over the
    sticking wedge |g| <= k V_AN and the two sliding wedges (:func:`wedge_moments`, in
    coordinates scaled by the standard deviations, where the cone's half-angle is
    arctan(k sigma_V / sigma_g)); theta by one Gauss-Legendre rule (the integrand is
    analytic: the wedges do not change with theta, only the Gaussian's centre)."""

    def _theta(self, kind, R, i, w=None):
        gen = self.gen
        theta, weights = _theta_rule(gen.THETA_NODES)
        st, ct = np.sin(theta), np.cos(theta)
        R = np.asarray(R, dtype=float)[..., None]
        eps, mu, K, B = (a[..., None] for a in self._p(i))
        w = 0.0 * R if w is None else np.asarray(w, dtype=float)[..., None]
        x0, y0 = gen.apex(st, ct, R)
        sx, sy = gen.scales(w)
        cphi, sphi = cone(gen, eps, mu, K, B)
        phic = np.broadcast_to(np.arctan2(sphi * sx, cphi * sy), x0.shape)
        P = (x0 / sx, np.broadcast_to(y0 / sy, x0.shape))
        scale = [sx**p * sy**q for p, q in gen.MONOMIALS]
        stick, plus, minus = (wedge_moments(gen.MONOMIALS, *P, lo, hi, gen.WEDGE_NODES)
                              for lo, hi in ((-phic, phic), (phic, np.pi / 2 + 0 * phic), (-np.pi / 2 + 0 * phic, -phic)))
        N_stick = tuple(c * m for c, m in zip(scale, stick))
        N_slide = tuple(c * (a + b) for c, a, b in zip(scale, plus, minus))
        N_signed = tuple(c * (a - b) for c, a, b in zip(scale, plus, minus))
        args = (N_stick, N_slide, N_signed, st, ct, R, eps, np.minimum(mu, MU_CAP), K, B)
        out = _sums(gen.mean(*args) if kind == "mean" else getattr(gen, kind)(*args, w), theta, weights)
        if "flux" in out:
            out["flux"] = out["flux"] * 2 * np.pi  # per unit alpha measure, as the constant distribution's
        return out

    def _mean(self, R, i):
        return self._theta("mean", R, i)

    def _fluct(self, R, w, i):
        return self._theta("fluct", R, i, w)

    def _spin(self, R, w, i):
        return self._theta("spin", R, i, w)["spin"]


def _spin_fixed_point(avg: Averages, R, start=None, points=None, tol=W_STEP_TOL, iters=40) -> np.ndarray:
    """W = w^2 solving S(W) = W, S the eq 9 average (:func:`spin_average`) at R (for the
    parameter points ``points``, else all), by a secant from W0 (``start``, else 0) and
    W0 + (S(W0) - W0) (exact in two steps for mu = inf, where S is linear in W); each
    point stops once converged."""
    pts = np.arange(R.size) if points is None else points

    def S(W, i):
        return avg.spin(R[i], np.sqrt(W), pts[i]) - W

    everywhere = np.arange(R.size)
    W0 = np.zeros(R.shape) if start is None else np.array(start, dtype=float)
    F0 = S(W0, everywhere)
    W1 = np.maximum(W0 + F0, 0.0)
    F1 = S(W1, everywhere)
    active = everywhere[W1 != W0]
    for _ in range(iters):
        if active.size == 0:
            break
        slope = (F1[active] - F0[active]) / (W1[active] - W0[active])
        W2 = np.maximum(W1[active] - F1[active] / np.where(slope != 0, slope, np.nan), 0.0)
        W0[active], F0[active] = W1[active], F1[active]
        W1[active] = np.where(np.isfinite(W2), W2, W1[active])
        moving = np.abs(W1[active] - W0[active]) > tol * np.abs(W1[active])
        active = active[moving]
        if active.size:
            F1[active] = S(W1[active], active)
    return W1


def averages_for(gen, eps, mu, K, B) -> Averages:
    """The averaging class of the generated module ``gen`` (by its distribution)."""
    cls = {"maxwell": MaxwellAverages, "maxwell_walton": MaxwellWaltonAverages}.get(gen.MODEL.removesuffix("_flux"),
                                                                                    Averages)
    return cls(gen, *(np.asarray(a, dtype=float) for a in (eps, mu, K, B)))


def exerts_torque(mu, B) -> np.ndarray:
    """Whether collisions exert a torque: mu > 0 and B < 1 (else eq 9 leaves w' free)."""
    return (mu > 0) & (B < 1)


def steady_spins(at: Averages, R, start=None) -> np.ndarray:
    """w solving eq 9 with the mean spins at R (every point of ``at``), the iteration from
    W = ``start`` (else 0): NaN where collisions exert no torque (mu = 0 or B = 1: eq 9
    leaves w' free) or R is NaN."""
    torque = exerts_torque(at.mu, at.B) & ~np.isnan(R)
    W = np.full(R.shape, np.nan)
    i = np.nonzero(torque)[0]
    if i.size:
        W[i] = _spin_fixed_point(at, R[i], start=None if start is None else start[i], points=i)
    return np.sqrt(W)


def solve(gen, eps, mu, K, B, spins: str = "mean", distribution: str = "constant", rate: str = "free_path",
          spin: bool = True, start: tuple | None = None) -> dict:
    """R, w and the averages at R for 1-D arrays of distinct (eps, mu, K, B).

    R: the root of 2 R dM1 - dE (eq 14 with D gamma = 2 R) in (0, 1); NaN where
    there is none (collisions that dissipate nothing: eps = 1 with mu = 0 or B = 1).
    w: the root of <(omega*_B - Omega)^2>(w) = w^2 (eq 9); NaN where collisions
    exert no torque (mu = 0 or B = 1), since eq 9 then leaves w' free.  With
    ``spin=False`` (mean spins only) eq 9 is not solved and there is no "w".
    ``spins="fluctuating"``: dM1, dM2, dE averaged over the spin signs too, so eq 14
    depends on w and eq 9 on R: eq 14 is solved in R with, at every trial R, the w of
    eq 9 at that R (where no torque acts the spins do not enter, and w = 0 is used);
    first, though, both together by :func:`_coupled_newton`, from ``start`` = (R, w^2)
    where given (else the mean-spin solution).
    ``rate="enskog"``: the shear work in eq 14 is Enskog's, D gamma <V_AN sin(theta) J_1>
    against <V_AN dE> (flux-weighted averages), so dM1 is replaced by dM1_sin.
    """
    transfer = "dM1_sin" if rate == "enskog" else "dM1"
    at = averages_for(gen, eps, mu, K, B)
    everywhere = np.arange(at.eps.size)

    def balance(R, i):
        a = at.mean(R, i)
        return 2 * R * a[transfer] - a["dE"]

    # the free-path closures' roots are below R_MAX, where the single theta rule holds
    # (:func:`needs_panels`); Enskog's (and the Maxwellian's) reach past 1
    lo = np.full(at.eps.shape, 1e-3)
    hi = np.full(at.eps.shape, R_MAX if distribution == "constant" and rate == "free_path" else 5.0)
    if spins == "fluctuating":
        # eq 14 by Chandrupatla in R, each trial R with its own steady spins W(R) (eq 9,
        # warm-started from the last W at that point): a W held fixed while R moves can
        # feed translation from rotation and leave eq 14 without a root
        torque = exerts_torque(at.mu, at.B)
        if start is None:
            R0 = _chandrupatla(balance, lo, hi, low_lo=R_LOW)
            W_at = np.where(torque, _spin_fixed_point(at, np.where(np.isnan(R0), 0.5, R0)), 0.0)
        else:
            R0, W_at = (np.array(a, dtype=float) for a in start)
            W_at[~torque] = 0.0
        # first Newton's method on both from that start; the points it does not settle
        # (and those without torque) by the bracketing below
        i = everywhere[torque & ~np.isnan(R0)]
        R, W_start = np.full(R0.shape, np.nan), W_at.copy()
        R[i], W_at[i], settled = _coupled_newton(at, transfer, R0[i], W_at[i], i)
        R[i[~settled]] = np.nan
        W_at[i[~settled]] = np.nan_to_num(W_start[i[~settled]])  # (the bracketing's start)
        rest = everywhere[np.isnan(R)]

        def coupled(R, j):
            j = rest[j]
            t = torque[j]
            if t.any():
                W_at[j[t]] = _spin_fixed_point(at, R[t], start=W_at[j[t]], points=j[t])
            a = at.fluct(R, np.sqrt(W_at[j]), j)
            return 2 * R * a[transfer] - a["dE"]

        if rest.size:
            R[rest] = _chandrupatla(coupled, lo[rest], hi[rest], low_lo=R_LOW)
            j = rest[torque[rest]]
            Rs = np.where(np.isnan(R[j]), 0.5, R[j])
            W_at[j] = _spin_fixed_point(at, Rs, start=W_at[j], points=j)
        avg = at.fluct(np.where(np.isnan(R), 0.5, R), np.sqrt(W_at), everywhere)
        w = {"w": np.sqrt(np.where(torque & ~np.isnan(R), W_at, np.nan))}
    else:
        R = _chandrupatla(balance, lo, hi, low_lo=R_LOW)
        avg = at.mean(np.where(np.isnan(R), 0.5, R), everywhere)
        w = {"w": steady_spins(at, R)} if spin else {}
    _refuse_unresolved(at, R, balance)
    return {"R": R, **w, **{k: np.where(np.isnan(R), np.nan, v) for k, v in avg.items()}}


def _refuse_unresolved(at: Averages, R, balance) -> None:
    """ValueError where collisions dissipate (not eps = 1 with mu = 0 or B = 1) but too
    little for float64: eq 14's root below R_LOW, as eps -> 1 with K -> 0 (R^2 ~ 0.29 K)
    or with mu = 0 (R^2 ~ 0.29 (1 - eps))."""
    i = np.nonzero(np.isnan(R) & ~((at.eps == 1) & ((at.mu == 0) | (at.B == 1))))[0]
    if i.size:
        i = i[balance(np.full(i.shape, R_LOW), i) >= 0]
    if i.size:
        e, m, b, k = (float(a[i[0]]) for a in (at.eps, at.mu, at.B, at.K))
        raise ValueError(f"epsilon={e!r} with mu={m!r}, B={b!r}, K={k!r}: collisions dissipate too little energy "
                         f"for float64 (R = D gamma/(2 sqrt(2) v') below {R_LOW:g}); lower epsilon or raise mu, K "
                         "or 1 - B")


def _coupled_newton(at: Averages, transfer: str, R, W, points, tol=1e-13, iters=10):
    """(R, W, settled): eq 14 (2 R transfer = dE, the averages over the spins) and eq 9
    (the eq 9 average = W) together, by Newton's method in (R, W) from (R, W) at the
    parameter points ``points`` (the Jacobian by forward differences, step 1e-7
    relative: each step one batch of three evaluations).  A point has settled once both
    steps are below ``tol`` relative, or, after ``iters`` steps, below 1e-9 (the
    rounding floor: as mu -> 0 eq 9's residual cancels like 1/phi); the others (NaN, W
    driven below 0) are left to the bracketing of :func:`solve`.  From the mean-spin
    solution it takes 4-5 steps, where the bracketing takes about 14 trial R, each with
    its own eq 9."""
    R, W = R.copy(), W.copy()
    settled = np.zeros(R.shape, dtype=bool)
    step = np.full(R.shape, np.inf)
    active = np.arange(R.size)
    for _ in range(iters):
        if active.size == 0:
            break
        r, w = R[active], W[active]
        hr, hw = 1e-7 * r, 1e-7 * np.maximum(w, 1e-300)
        Rs, Ws = np.r_[r, r + hr, r], np.r_[w, w, w + hw]
        at_pts = np.tile(points[active], 3)
        a = at.fluct(Rs, np.sqrt(Ws), at_pts)
        f = (2 * Rs * a[transfer] - a["dE"], at.spin(Rs, np.sqrt(Ws), at_pts) - Ws)
        (f1, a1, b1), (f2, a2, b2) = (np.split(x, 3) for x in f)
        j11, j21, j12, j22 = (a1 - f1) / hr, (a2 - f2) / hr, (b1 - f1) / hw, (b2 - f2) / hw
        with np.errstate(invalid="ignore", divide="ignore"):
            det = j11 * j22 - j12 * j21
            dR, dW = (f1 * j22 - f2 * j12) / det, (j11 * f2 - j21 * f1) / det
            R[active], W[active] = r - dR, w - dW
            step[active] = np.maximum(np.abs(dR) / R[active], np.abs(dW) / W[active])
        ok = np.isfinite(dR) & np.isfinite(dW) & (W[active] >= 0) & (R[active] > 0)
        small = ok & (step[active] <= tol)
        settled[active[small]] = True
        active = active[ok & ~small]
    settled[active[step[active] <= 1e-9]] = True
    return R, W, settled


def henderson_g0(C):
    """Henderson's pair correlation at contact for hard disks, (1 - 7C/16) / (1 - C)^2."""
    return (1 - 7 * C / 16) / (1 - C) ** 2


#: distinct epsilon values from which a batch at mu = inf (one B, K) is evaluated from a
#: Chebyshev table in epsilon instead of solving at every value
TABLE_MIN_DISTINCT = 64
#: Chebyshev degree of those tables (interpolation at the Chebyshev points of the first kind)
TABLE_DEGREE = 63
#: a table is kept only if its last four coefficients are below this, relative to the
#: largest (the analytic cases reach 1e-15; a kink in epsilon leaves 1e-7)
TABLE_TAIL = 1e-13


def _nodes_to_eps(t, lo, hi, edge):
    """The epsilon of Chebyshev variable t on a table piece [lo, hi]: affine, or with
    u = (t + 1)/2 measuring sqrt(distance / width) from a singular ``edge`` ("lo" or
    "hi"), where the averages have half-integer powers of R - 1 (analytic in u)."""
    u = (t + 1) / 2
    if edge == "none":
        return lo + (hi - lo) * u
    return lo + (hi - lo) * u * u if edge == "lo" else hi - (hi - lo) * u * u


def _eps_to_nodes(e, lo, hi, edge):
    """The inverse of :func:`_nodes_to_eps`."""
    if edge == "none":
        x = (e - lo) / (hi - lo)
    else:
        x = np.sqrt(np.maximum(e - lo if edge == "lo" else hi - e, 0) / (hi - lo))
    return 2 * x - 1


def _chebyshev_points(degree: int) -> np.ndarray:
    """The degree + 1 Chebyshev points of the first kind on [-1, 1] (interpolation nodes)."""
    return np.cos(np.pi * (np.arange(degree + 1) + 0.5) / (degree + 1))


def _converged(c: np.ndarray) -> bool:
    """Whether a Chebyshev series (1-D, or 2-D: along both axes) has its last four
    coefficients below TABLE_TAIL relative to the largest."""
    tail = max(np.abs(np.take(c, range(-4, 0), axis=ax)).max() for ax in range(c.ndim))
    return bool(tail <= TABLE_TAIL * np.abs(c).max())


def _fit(gen, B, K, choices, lo, hi, edge):
    """(Chebyshev coefficients of every solve() result on one piece, R at the nodes), or
    (None, R) where some epsilon has no solution (a NaN would spoil every coefficient)
    or the series has not converged by its last coefficients."""
    t = _chebyshev_points(TABLE_DEGREE)
    n = t.size
    sol = solve(gen, _nodes_to_eps(t, lo, hi, edge), np.full(n, np.inf), np.full(n, K), np.full(n, B), **choices)
    if not all(np.isfinite(v).all() for v in sol.values()):
        return None, sol["R"]
    coef = {k: np.polynomial.chebyshev.chebfit(t, v, TABLE_DEGREE) for k, v in sol.items()}
    if not all(_converged(c) for c in coef.values()):
        return None, sol["R"]
    return {k: _trimmed(c) for k, c in coef.items()}, sol["R"]


def _stored(kind: str, gen, B: float, K: float, choices: dict, build: bool, make) -> list | None:
    """The table that ``make()`` builds (a list of pieces, each with a dict "coef" of
    coefficient lists, or None where it does not converge), kept in memory and in the
    on-disk derivation cache, keyed by ``kind``, the generated module, this file, B, K
    and the choices; None where none is stored yet and ``build`` is false.  A build (from
    seconds to about two minutes, once) is logged at INFO level on the "roughdisks"
    logger, when it starts and when it ends."""
    key = _table_key(kind, gen.INPUTS_SHA256, B, K, tuple(choices.items()))
    if key in _TABLES:
        return _TABLES[key]
    import json

    from .derivation import cache

    stored = None if key in _DISTRUSTED else _well_formed(cache.load("run_time_table", key))
    if stored is not None:
        _READ.add(key)
    if stored is None and not build:
        return None
    if stored is None:
        what = f"the run-time {kind} table of {gen.MODEL} at B = {B:g}, K = {K:g}, {choices}"
        _LOG.info("building %s (once: kept on disk)", what)
        start = time.perf_counter()
        table = make()
        _LOG.info("built %s in %.1f s%s", what, time.perf_counter() - start,
                  "" if table is not None else " (not converged: those values are solved)")
        cache.store("run_time_table", key, json.dumps(table))
    else:
        table = stored[0]
    _TABLES[key] = None if table is None else [{**p, "coef": {k: np.array(v) for k, v in p["coef"].items()}}
                                               for p in table]
    return _TABLES[key]


def _well_formed(text) -> tuple | None:
    """(table,) from a stored table's text, or None (a miss) unless it is JSON of the shape
    :func:`_stored` writes: null, or a list of objects, each with a "coef" object of
    (nested) lists of finite numbers, its other values numbers or strings."""
    import json

    def numbers(v):  # a (nested, not ragged) list of finite numbers
        try:
            a = np.array(v)
        except ValueError:
            return False
        return isinstance(v, list) and a.dtype.kind in "if" and bool(np.isfinite(a).all())

    try:
        table = json.loads(text) if isinstance(text, str) else None
    except (ValueError, RecursionError):
        return None
    if table is None:
        return (None,) if text == "null" else None
    ok = isinstance(table, list) and table and all(
        isinstance(p, dict) and isinstance(p.get("coef"), dict)
        and all(isinstance(k, str) and numbers(v) for k, v in p["coef"].items())
        and all(type(v) in (int, float, str) for k, v in p.items() if k != "coef") for p in table)
    return (table,) if ok else None


@lru_cache(maxsize=256)
def _table_key(kind: str, inputs: str, B: float, K: float, choices: tuple) -> str:
    """The cache key of a run-time table (kept: the hash would be a tenth of a scalar call)."""
    text = f"{kind}\n{inputs}\n{_source_hash()}\n{B!r} {K!r} {dict(choices)}"
    return hashlib.sha256(text.encode()).hexdigest()


def _table(gen, B: float, K: float, choices: dict, build: bool = True) -> list | None:
    """Chebyshev tables in epsilon of every solve() result, at mu = inf and one (B, K), as
    pieces [{"lo", "hi", "edge", "coef"}]: solved once at the interpolation points, then
    kept (:func:`_stored`).

    One piece on [0, 1] where that converges.  The constant distribution with Enskog's
    rate has R crossing 1 at some eps*, where the averages are not analytic in R (a
    single table would be good to only 1e-7): two pieces then, split at eps* (where
    R = 1, Chandrupatla's method on the solve), each in the variable u of
    :func:`_nodes_to_eps` (coefficients below 1e-15 by degree 55).  None where neither
    converges, or where no table is stored yet and ``build`` is false."""

    def make():
        coef, R = _fit(gen, B, K, choices, 0.0, 1.0, "none")
        if coef is not None:
            return [{"lo": 0.0, "hi": 1.0, "edge": "none", "coef": coef}]
        if not (np.isfinite(R).all() and R.max() > 1 > R.min()):
            return None

        def past_one(e, i):  # 1 - R(eps): increasing in eps
            return 1 - solve(gen, e, np.full(e.size, np.inf), np.full(e.size, K), np.full(e.size, B), **choices)["R"]

        e_star = float(_chandrupatla(past_one, np.array([0.0]), np.array([1.0]))[0])
        pieces = [(0.0, e_star, "hi"), (e_star, 1.0, "lo")]
        fits = [_fit(gen, B, K, choices, *piece)[0] for piece in pieces]
        if any(f is None for f in fits):
            return None
        return [{"lo": lo, "hi": hi, "edge": edge, "coef": f} for (lo, hi, edge), f in zip(pieces, fits)]

    return _stored("epsilon", gen, B, K, choices, build, make)


#: the averages odd in R (shear reversed): a plane table holds them divided by R, since
#: R itself is not analytic where it vanishes
ODD = ("dM1", "dM1_sin")
#: Chebyshev degrees in epsilon and in the cone angle phi of the plane tables (finite mu)
PLANE_DEGREE = (39, 31)
#: R below which a plane table's value is not used (R^2 is tabled to about 5e-16
#: absolute: near eps = 1, mu = 0, where R -> 0, its relative error would grow)
PLANE_R_MIN = 0.05


def cone_angle(gen, eps, mu, K, B) -> np.ndarray:
    """phi in [0, pi/2], tan phi = mu b / a: the sticking cone's half-angle (pi/2 at mu = inf)."""
    cphi, sphi = cone(gen, eps, mu, K, B)
    return np.arctan2(sphi, cphi)


def _plane(gen, B: float, K: float, choices: dict, build: bool = True) -> list | None:
    """A Chebyshev table in (epsilon, phi) (:func:`cone_angle`) over [0, 1] x [0, pi/2] of
    R^2, the averages even in R and those odd in R (:data:`ODD`) divided by R, with the
    mean spins (or the Maxwellian's fluctuating spins, whose coupled solution is
    analytic too: exact_flux_maxwellian), at one (B, K): the closure at any mu (kept as
    :func:`_stored`; None where it does not converge).

    With the mean spins eq 14 does not involve w, and these are analytic in
    (epsilon, phi) over the whole square, mu = 0 and mu = inf included: at B = 0,
    K = 1/2 their coefficients fall below 1e-15 relative by degree 20 in both variables
    (38 for R^2 in epsilon, its solve's rounding).  R itself is not: R -> 0 like a
    square root where eps -> 1 and mu -> 0, and with it dM1.  Solved at the
    40 x 32 interpolation points (PLANE_DEGREE), once per (B, K, choices): 5 s for the
    constant distribution under the flux weighting; with w (:func:`_tabled_spins`) 20 s
    under the uniform weighting and 30 s for the Maxwellian (40 s with its
    fluctuating spins, which hold W / phi to 1e-13 only from a solve to that
    tolerance, :func:`_coupled_newton`, started from :func:`_coarse_start`).  For the
    constant distribution w is not analytic in the plane: it has kinks where the apex
    of the same-sign spin pairs leaves the circle (R + w = 1) and, below eps = 0.34,
    where a cone edge touches it (w cos phi = 1 - R); :func:`_tabled_spins` and
    :func:`_low_fit` take them into account.  Under the flux weighting eq 9 has no closed
    form, and w is tabled inside the curve too (:func:`_inside_fit`): the plane with its
    inside and outside tables then takes about 45 s (B = 0, K = 1/2).  With Enskog's
    rate the constant distribution's R crosses 1 in the plane: its table covers the side
    R < 1 only (:func:`_below_one_fit`, about 25 s) and w is solved at the tabled R."""

    def make():
        if gen.MODEL.startswith("walton") and choices["rate"] == "enskog":
            below = _below_one_fit(gen, B, K, choices)
            return None if below is None else [below]
        te, tp = (_chebyshev_points(d) for d in PLANE_DEGREE)
        e, phi = (a.ravel() for a in np.meshgrid((te + 1) / 2, np.pi / 4 * (tp + 1), indexing="ij"))
        n = e.size
        mu, Ks, Bs = _mu_at(gen, e, phi, K, B), np.full(n, K), np.full(n, B)
        sol = solve(gen, e, mu, Ks, Bs, spin=False, start=_coarse_start(gen, K, B, choices, te, tp, phi), **choices)
        R, w = sol.pop("R"), sol.pop("w", None)  # (w: the coupled solve of the fluctuating spins)
        values = {"R2": R * R, **{k: v / R if k in ODD else v for k, v in sol.items()}}
        if gen.MODEL == "walton":  # eq 9 is linear in W while the apex stays inside (:func:`_tabled_spins`)
            at, i = averages_for(gen, e, mu, Ks, Bs), np.arange(n)
            S0, half = at.spin(R, 0 * R, i), ((1 - R) / 2) ** 2
            values["spin0"] = S0 / phi**2
            values["spin_gap"] = (half - at.spin(R, (1 - R) / 2, i) + S0) / half / phi
        coef = _fit2(values, te, tp)
        if coef is None:
            return None
        if gen.MODEL.startswith("maxwell_walton"):  # Gaussian spins: W is smooth, W/phi tabled if it converges
            w = steady_spins(averages_for(gen, e, mu, Ks, Bs), R) if w is None else w
            coef.update(_fit2({"W_phi": w * w / phi}, te, tp) or {})
        table = [{"coef": coef}]
        if gen.MODEL.startswith("walton"):  # the constant distribution: w in pieces about R + w = 1
            top = _apex_top(gen, table, K, B)
            fits = [] if _closed_form(table) else [_inside_fit(gen, table, K, B, top)]
            fits += [_outside_fit(gen, table, K, B, top)] if top > OUTSIDE_EPS else []
            table += [f for f in fits if f is not None]
        return table

    return _stored("plane", gen, B, K, choices, build, make)


#: Chebyshev degrees in u and in phi of the table of the side R < 1 (:func:`_below_one_fit`)
BELOW_ONE_DEGREE = (55, 23)
#: and of its curve eps_1(phi), where R = 1
CURVE_DEGREE = 31


def _below_one_fit(gen, B: float, K: float, choices: dict) -> dict | None:
    """The plane table of the constant distribution with Enskog's rate: its R crosses 1
    along a curve eps = eps_1(phi) (from eps = 0 at mu = 0, where R = 1 exactly, to 0.101
    at mu = inf for B = 0, K = 1/2; R > 1 below it), where the averages have half-integer
    powers of R - 1.  On the side R < 1, eps = eps_1 + (1 - eps_1) u^2 makes R^2 and the
    averages (those of :data:`ODD` over R) analytic in (u, phi): Chebyshev to 6e-14 by
    degree BELOW_ONE_DEGREE (eps_1 itself to 6e-16 by CURVE_DEGREE, the root in epsilon
    of eq 14 at R = 1 by Chandrupatla's method).  The side R > 1 is a thin strip (it
    holds further edges, where a cone edge meets the circle: the same map reaches only
    4e-10 there) and is solved.  A piece {"coef"} with the series "eps1" in phi; None
    where a series does not converge or eq 14 at R = 1 has no root in [0, 1]."""
    n = CURVE_DEGREE + 1
    tq = _chebyshev_points(CURVE_DEGREE)
    Ks, Bs = np.full(n, K), np.full(n, B)

    def balance_at_one(e, i):  # eq 14 at R = 1: rises through 0 at eps_1
        p = np.pi / 4 * (tq[i] + 1)
        a = mean_averages(gen, np.ones(e.size), e, _mu_at(gen, e, p, K, B), Ks[i], Bs[i])
        return 2 * a["dM1_sin"] - a["dE"]

    e1 = _chandrupatla(balance_at_one, np.zeros(n), np.ones(n))
    curve = np.polynomial.chebyshev.chebfit(tq, e1, CURVE_DEGREE)
    if not (np.isfinite(e1).all() and _converged(curve)):
        return None
    tu, tp = (_chebyshev_points(d) for d in BELOW_ONE_DEGREE)
    e = _nodes_to_eps(tu[:, None], np.polynomial.chebyshev.chebval(tp, curve)[None, :], 1.0, "lo").ravel()
    phi, m = np.tile(np.pi / 4 * (tp + 1), tu.size), e.size
    sol = solve(gen, e, _mu_at(gen, e, phi, K, B), np.full(m, K), np.full(m, B), spin=False, **choices)
    R = sol.pop("R")
    coef = _fit2({"R2": R * R, **{k: v / R if k in ODD else v for k, v in sol.items()}}, tu, tp)
    return None if coef is None else {"coef": {"eps1": _trimmed(curve), **coef}}


def _low(gen, B: float, K: float, choices: dict, plane: list, build: bool = True) -> list | None:
    """The low-epsilon outside table of w (:func:`_low_fit`) of the constant distribution
    at one (B, K), kept as :func:`_stored`; built apart from its plane (about 80 s more
    under the uniform weighting, 90 s under the flux one) and only once a batch needs it."""
    def make():
        piece = _low_fit(gen, plane, K, B)
        return None if piece is None else [piece]

    return _stored("low", gen, B, K, choices, build, make)


def _coarse_start(gen, K: float, B: float, choices: dict, te, tp, phi, degree=(9, 7)) -> tuple | None:
    """For the coupled closure (fluctuating spins) on the plane grid te x tp (cone angles
    ``phi``, flattened with te outer): (R, W)
    interpolated from a full solve on a coarse Chebyshev grid (``degree``; R^2 and
    W / phi, which are analytic), a start for Newton's method within about 1e-4, which
    then takes 2-3 steps where the mean-spin start takes 4-5 after its own solves:
    the 40 x 32 solve in about half the time.  None for the mean spins."""
    if choices["spins"] != "fluctuating":
        return None
    cx, cy = (_chebyshev_points(d) for d in degree)
    e, coarse = (a.ravel() for a in np.meshgrid((cx + 1) / 2, np.pi / 4 * (cy + 1), indexing="ij"))
    n = e.size
    sol = solve(gen, e, _mu_at(gen, e, coarse, K, B), np.full(n, K), np.full(n, B), **choices)
    R2, W_phi = (np.polynomial.chebyshev.chebgrid2d(te, tp, _coef2(v, cx, cy)).ravel()
                 for v in (sol["R"] ** 2, np.nan_to_num(sol["w"] ** 2 / coarse)))
    return np.sqrt(np.maximum(R2, 1e-6)), np.maximum(W_phi, 0.0) * phi


def _mu_at(gen, e, phi, K, B):
    """mu of the cone angle phi (inside (0, pi/2)) at eps: tan(phi) a / b."""
    a, b = gen.contact(e, K, B)
    return np.tan(phi) * a / b


def _coef2(v: np.ndarray, te, tp) -> np.ndarray:
    """2-D Chebyshev coefficients [x degree, y degree] of the values v at the tensor grid
    of interpolation points te x tp (flattened with te outer)."""
    cheb = np.polynomial.chebyshev
    return cheb.chebfit(tp, cheb.chebfit(te, v.reshape(te.size, tp.size), te.size - 1).T, tp.size - 1).T


def _fit2(values: dict, te, tp) -> dict | None:
    """The :func:`_coef2` of every value, trimmed; None where some value is not finite or
    some series has not converged."""
    if not all(np.isfinite(v).all() for v in values.values()):
        return None
    coef = {k: _coef2(v, te, tp) for k, v in values.items()}
    if not all(_converged(c) for c in coef.values()):
        return None
    return {k: _trimmed(c) for k, c in coef.items()}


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
        c = _series2(table[0]["coef"], 2 * e - 1, 4 / np.pi * mid - 1, ("R2", "spin0", "spin_gap"))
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
        W[top] = phi[top] * _series2(coef, x, 4 / np.pi * phi[top] - 1, ("W_top",))["W_top"]
    below = np.nonzero(e < hi)[0]
    x = _eps_to_nodes(e[below], 0.0, hi, _edge(hi))
    s = phi[below] / np.polynomial.chebyshev.chebval(x, coef["phi1"])
    i = np.nonzero(s <= 1)[0]
    W[below[i]] = phi[below[i]] * _series2(coef, x[i], 2 * s[i] - 1, ("W_in",))["W_in"]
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
            W[i] = _series2(coef, 2 * s[i] - 1, 2 * t[i] - 1, (key,))[key]
    return W


_K = np.arange(128.0)


def _basis(t: np.ndarray, n: int) -> np.ndarray:
    """T_0 .. T_{n-1} at the points t in [-1, 1], shape (t.size, n): for a few points
    by T_k(t) = cos(k arccos t) (chebvander's Python loop over k costs 40 us at one
    point), else by the recurrence."""
    if t.size <= 64 and n <= _K.size:
        return np.cos(np.arccos(np.minimum(np.maximum(t, -1.0), 1.0))[:, None] * _K[:n])
    return np.polynomial.chebyshev.chebvander(t, n - 1)


def _series2(coef: dict, x: np.ndarray, y: np.ndarray, keys) -> dict:
    """sum c_jk T_j(x) T_k(y) of the 2-D series coef[key] at (x, y) (1-D arrays in [-1, 1]),
    one matrix product per key and chunk of points."""
    out = {k: np.empty(x.shape) for k in keys}
    coef = {k: np.asarray(coef[k]) for k in keys}
    nx = max(coef[k].shape[0] for k in keys)
    ny = max(coef[k].shape[1] for k in keys)
    for s in range(0, x.size, 16384):
        Tx, Ty = _basis(x[s:s + 16384], nx), _basis(y[s:s + 16384], ny)
        for k in keys:
            c = coef[k]
            out[k][s:s + 16384] = np.einsum("ij,ij->i", Tx[:, :c.shape[0]] @ c, Ty[:, :c.shape[1]])
    return out


def _plane_values(table: list, e: np.ndarray, phi: np.ndarray, keys) -> dict:
    """The plane table's values at (e, phi) (1-D arrays); for a table of the side R < 1
    (:func:`_below_one_fit`), NaN past the curve R = 1."""
    coef, y = table[0]["coef"], 4 / np.pi * phi - 1
    if "eps1" not in coef:
        return _series2(coef, 2 * e - 1, y, keys)
    e1 = np.polynomial.chebyshev.chebval(y, coef["eps1"])
    out, i = {k: np.full(e.shape, np.nan) for k in keys}, np.nonzero(e >= e1)[0]
    for k, v in _series2(coef, _eps_to_nodes(e[i], e1[i], 1.0, "lo"), y[i], keys).items():
        out[k][i] = v
    return out


def _stack(piece: dict, keys: tuple) -> np.ndarray:
    """The 1-D series of ``keys`` as the rows of one zero-padded matrix, kept in the piece
    (in memory): one matrix product evaluates them all."""
    stacks = piece.setdefault("stacks", {})
    if keys not in stacks:
        series = [piece["coef"][k] for k in keys]
        stacks[keys] = np.zeros((len(keys), max(c.size for c in series)))
        for row, c in zip(stacks[keys], series):
            row[:c.size] = c
    return stacks[keys]


def _table_values(table: list, e: np.ndarray, keys) -> dict:
    """The tabled results at epsilon values e (within [0, 1]), every key at once: a few
    points by :func:`_basis` and a matrix product, many by :func:`chebyshev_sums` (the
    generated models' recurrence)."""
    from .derivation.chebyshev import chebyshev_sums

    out = {}
    for n, piece in enumerate(table):
        inside = slice(None) if len(table) == 1 else (e >= piece["lo"]) & ((e < piece["hi"]) | (n == len(table) - 1))
        t = _eps_to_nodes(e[inside], piece["lo"], piece["hi"], piece["edge"])
        if t.size <= 64:
            S = _stack(piece, tuple(keys))
            values = list((_basis(t, S.shape[1]) @ S.T).T)
        else:
            values = chebyshev_sums([piece["coef"][k] for k in keys], (t + 1) / 2)
        if len(table) == 1:
            return dict(zip(keys, values))
        for k, v in zip(keys, values):
            out.setdefault(k, np.empty(e.shape))[inside] = v
    return out


def _table_point(table: list, e: float, keys: tuple) -> list:
    """:func:`_table_values` at one epsilon in [0, 1], as floats in the order of ``keys``."""
    piece = next((p for p in table[:-1] if e < p["hi"]), table[-1])
    t = float(_eps_to_nodes(e, piece["lo"], piece["hi"], piece["edge"]))
    S = _stack(piece, keys)
    return (S @ np.cos(np.arange(S.shape[1]) * math.acos(min(max(t, -1.0), 1.0)))).tolist()


_TABLES: dict = {}
_READ: set = set()  # keys of the tables in _TABLES read from disk (not built here)
_DISTRUSTED: set = set()  # keys whose entry on disk failed in use: never read again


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


@lru_cache(maxsize=1)
def _source_hash() -> str:
    """sha256 of this file, part of the tables' cache key (read once, not per call)."""
    from pathlib import Path

    return hashlib.sha256(Path(__file__).read_bytes()).hexdigest()


def _trimmed(c: np.ndarray) -> list:
    """A Chebyshev series (1-D or 2-D) cut, along each axis, after the last coefficient
    above 1e-15 of the largest (the rest is the solve's rounding), as nested lists."""
    big = np.argwhere(np.abs(c) > 1e-15 * np.abs(c).max())
    if not big.size:
        return np.zeros((1,) * c.ndim).tolist()
    return c[tuple(slice(0, n + 1) for n in big.max(axis=0))].tolist()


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


def _averages(enskog: bool) -> tuple:
    """The averages the outputs need (:func:`_law_outputs`): Enskog's rate its flux ones too."""
    return ("dM1", "dM2", "dE") + (("flux", "dM1_sin", "dM2_sin") if enskog else ())


def _per_law(gen, e, m, k, b, choices: dict, enskog: bool, spin: bool) -> dict:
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


def _per_law_from(gen, e, m, k, b, choices: dict, enskog: bool, spin: bool) -> dict:
    needed = ("R",) + _averages(enskog)
    one_law = (e.size > 0 and b[0] < 1 and (e.size == 1 or (k.min() == k.max() and b.min() == b.max()))
               and not np.isnan(e).any())
    build = e.size >= TABLE_MIN_DISTINCT
    if one_law and np.isinf(m).all():
        table = _table(gen, float(b[0]), float(k[0]), choices, build=build)
        return solve(gen, e, m, k, b, spin=spin, **choices) if table is None else \
            _table_values(table, e, _averages(enskog) + ("R", "w"))
    plane = None
    # (the fluctuating spins with the constant distribution are left out: the cone's apex
    # leaves the circle inside the averages, which are not analytic then)
    if one_law and (choices["spins"] == "mean" or choices["distribution"] == "maxwellian") and not np.isnan(m).any():
        plane = _plane(gen, float(b[0]), float(k[0]), choices, build=build)
    if plane is None:
        return solve(gen, e, m, k, b, spin=spin, **choices)
    phi = cone_angle(gen, e, m, k, b)
    at = _plane_values(plane, e, phi, ("R2",) + needed[1:])
    at["R"] = np.sqrt(np.maximum(at.pop("R2"), 0.0))
    for key in ODD:
        if key in at:
            at[key] *= at["R"]
    low = np.nonzero(~(at["R"] >= PLANE_R_MIN))[0]  # near eps = 1, mu = 0, and past R = 1: solved
    if low.size:
        direct = solve(gen, e[low], m[low], k[low], b[low], spin=False, **choices)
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
            low_table = _low(gen, float(b[0]), float(k[0]), choices, plane, build=build)
            if low_table is not None:
                at["w"][deep] = np.sqrt(np.maximum(_low_values(low_table[0], e[deep], phi[deep]), 0.0))
                rest = np.setdiff1d(rest, deep)
        if rest.size:
            at["w"][rest] = steady_spins(averages_for(gen, e[rest], m[rest], k[rest], b[rest]), at["R"][rest],
                                         None if start is None else start[rest])
    return at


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
        w[i] = np.sqrt(np.maximum(_series2(piece["coef"], x, 2 * u - 1, ("W",))["W"], 0.0))
    return w, np.maximum(W, 0.0) if closed else None


@lru_cache(maxsize=None)
def _generated(weighting: str, distribution: str, finite_mu: bool):
    """The generated module of the averages under these choices (the Maxwellian's
    closed-form half-plane where nothing slides at mu = inf, its wedge moments else)."""
    base = ("maxwell_walton" if finite_mu else "maxwell") if distribution == "maxwellian" else "walton"
    return importlib.import_module(f"roughdisks.generated.{base}{'_flux' if weighting == 'flux' else ''}")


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
    gen = _generated(weighting, distribution, not np.all(np.isinf(np.asarray(mu))))
    eps, C, mu, B, K = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (eps, C, mu, B, K)))
    spin = names is None or any(n in SPIN_OUTPUTS for n in names)
    if eps.size:
        unique, inverse = _distinct([a.ravel() for a in (eps, mu, K, B)])
    else:
        unique, inverse = np.empty((0, 4)), np.empty(0, dtype=int)
    e, m, k, b = unique.T
    choices = {"spins": spins, "distribution": distribution, "rate": rate}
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
    gen = _generated(weighting, distribution, mu != math.inf)
    choices = {"spins": spins, "distribution": distribution, "rate": rate}
    row = (_law_tag(gen, choices, spin), eps, mu, K, B)
    values = _recall(row)
    if values is None:
        values = _keep(row, _law_point(gen, eps, mu, K, B, choices, spin))
    out = _law_outputs(dict(zip(_kept_keys(rate == "enskog", spin), values)), K, rate, spin)
    scale = _stress_scale(C, Co, rate)
    out["T21_star"], out["T22_star"] = out.pop("T21") * scale, out.pop("T22") * scale
    return out


def _law_point(gen, e: float, m: float, k: float, b: float, choices: dict, spin: bool) -> list:
    """:func:`_per_law` at one (e, m, k, b) in the order of :func:`_kept_keys`, as floats:
    at mu = inf from the table in epsilon in float arithmetic where one is stored."""
    keys = _kept_keys(choices["rate"] == "enskog", spin)
    if m == math.inf and b < 1:
        table = _table(gen, b, k, choices, build=False)
        if table is not None:
            return _table_point(table, e, keys)
    at = _per_law(gen, *(np.array([v]) for v in (e, m, k, b)), choices, choices["rate"] == "enskog", spin)
    return [float(at[key][0]) for key in keys]


#: the per-law values of the KEEP most recently used (epsilon, mu, K, B) with their
#: closure choices (all choices together), kept between calls (a solver's later calls, at the same materials and a new
#: C, then look up instead of solving): (:func:`_law_tag`, e, mu, K, B) -> floats in the
#: order of :func:`_kept_keys`
_KEPT: OrderedDict = OrderedDict()
KEEP = 4096
#: held while _KEPT is read or changed (threads share it: a solver's dask or thread pool)
_KEPT_LOCK = threading.Lock()


def _law_tag(gen, choices: dict, spin: bool) -> tuple:
    """What besides (epsilon, mu, K, B) sets the kept values: the generated module (the
    weighting, the distribution, the Maxwellian's finite-mu form), spins, rate, and whether w is in."""
    return gen.__name__, choices["spins"], choices["rate"], spin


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


def _per_law_kept(gen, e, m, k, b, choices: dict, enskog: bool, spin: bool) -> dict:
    """:func:`_per_law` at distinct rows, those kept from earlier calls (:data:`_KEPT`) not
    found again; batches of more than KEEP distinct sets bypass it."""
    if not 0 < e.size <= KEEP:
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
