"""The solves: eq 14 in R (Chandrupatla's bracketing method), eq 9 in w^2 (a secant),
and both together for the fluctuating spins (Newton's method, bracketing where it does
not settle).  Units: sqrt(2) v' = D = 1, D gamma = 2 R.
"""

from __future__ import annotations

import numpy as np

from .choices import Choices
from .distributions import Averages, averages_for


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


def solve(gen, eps, mu, K, B, choices: Choices = Choices(), spin: bool = True, start: tuple | None = None) -> dict:
    """R, w and the averages at R for 1-D arrays of distinct (eps, mu, K, B).

    R: the root of 2 R dM1 - dE (eq 14 with D gamma = 2 R) in (0, 1); NaN where
    there is none (collisions that dissipate nothing: eps = 1 with mu = 0 or B = 1).
    w: the root of <(omega*_B - Omega)^2>(w) = w^2 (eq 9); NaN where collisions
    exert no torque (mu = 0 or B = 1), since eq 9 then leaves w' free.  With
    ``spin=False`` (mean spins only) eq 9 is not solved and there is no "w".
    ``choices`` (:class:`Choices`; the distribution's averages are those of ``gen``).
    ``spins="fluctuating"``: dM1, dM2, dE averaged over the spin signs too, so eq 14
    depends on w and eq 9 on R: eq 14 is solved in R with, at every trial R, the w of
    eq 9 at that R (where no torque acts the spins do not enter, and w = 0 is used);
    first, though, both together by :func:`_coupled_newton`, from ``start`` = (R, w^2)
    where given (else the mean-spin solution).
    ``rate="enskog"``: the shear work in eq 14 is Enskog's, D gamma <V_AN sin(theta) J_1>
    against <V_AN dE> (flux-weighted averages), so dM1 is replaced by dM1_sin.
    """
    transfer = "dM1_sin" if choices.enskog else "dM1"
    at = averages_for(gen, eps, mu, K, B)
    everywhere = np.arange(at.eps.size)

    def balance(R, i):
        a = at.mean(R, i)
        return 2 * R * a[transfer] - a["dE"]

    # the free-path closures' roots are below R_MAX, where the single theta rule holds
    # (:func:`needs_panels`); Enskog's (and the Maxwellian's) reach past 1
    lo = np.full(at.eps.shape, 1e-3)
    hi = np.full(at.eps.shape, R_MAX if not (choices.maxwellian or choices.enskog) else 5.0)
    if choices.fluctuating:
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
