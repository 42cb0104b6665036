"""The theta-alpha averages of the constant distribution: the generated alpha
integrals on each piece, theta by Gauss-Legendre (on panels where the pieces change),
the spin-sign pairs; the Gaussian wedge moments of the Maxwellian with Walton's law.

Units: sqrt(2) v' = 1 and D = 1.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import numpy as np

from .geometry import MU_CAP, cone, pieces


#: R up to which the theta integrands with the mean spins are taken as analytic (one
#: Gauss-Legendre rule); above it the collision arc nearly vanishes (R sin 2theta -> 1)
#: and panels are split at the arc's edges (:func:`_panels`)
R_SMOOTH = 0.9
#: half-width below which a sliding piece's moments come from its own 5-point rule
#: (relative error < 1e-15 for the degree-3 trigonometric integrands)
THIN = 0.05


@lru_cache(maxsize=None)
def _rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


def _theta_rule(n: int) -> tuple[np.ndarray, np.ndarray]:
    """(theta, weights): the n-point Gauss-Legendre rule on [0, pi], where the integrand is analytic."""
    x, wq = _rule(n)
    return np.pi / 2 * (x + 1), np.pi / 2 * wq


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
