"""Independent references for the collision averages and the outputs.

Nothing here uses the SymPy derivation: the collision map is A1a-f solved
numerically (numpy.linalg.solve, or the mpmath inverse of the A1 matrix) at
every node or sample, and the theta-alpha integrals are taken over the exact
collision domain alpha2 = arccos(R sin 2 theta) (eq 15):

* :func:`averages` -- float64 tensor Gauss-Legendre quadrature;
* :func:`mp_averages` -- mpmath at 30 or more digits;
* :func:`monte_carlo` -- sampling of collisions.

:func:`outputs` closes any of them with the energy balance (eq 14), found by
a secant iteration in R, to give v', w', T21*, T22* and Tr/Tt.
Units: D = 1, v' = 1, so D gamma = 2 sqrt(2) R.
"""

from __future__ import annotations

import numpy as np


def collision_map(VAN, VAP, VBN, VBP, wA, wB, K=0.5, eps=0.8, B=0.0, D=1.0):
    """Post-collision (V*_AN, V*_AP, V*_BN, V*_BP, w*_A, w*_B) from A1a-f."""
    h = K * D / 2
    M = np.array([
        [1, 0, 1, 0, 0, 0],  # A1a
        [0, 1, 0, 1, 0, 0],  # A1b
        [0, -1, 0, 0, h, 0],  # A1c
        [0, 0, 0, 1, 0, h],  # A1d
        [-1, 0, 1, 0, 0, 0],  # A1e
        [0, 1, 0, -1, D / 2, D / 2],  # A1f: slip after
    ], dtype=float)
    slip = VAP - VBP + D / 2 * (wA + wB)
    rhs = np.stack([VAN + VBN, VAP + VBP, h * wA - VAP, h * wB + VBP, eps * (VAN - VBN), B * slip], axis=-1)
    return np.moveaxis(np.linalg.solve(M, rhs[..., None])[..., 0], -1, 0)


def walton_map(VAN, VAP, wA, wB, K=0.5, eps=0.8, B=0.0, mu=np.inf, D=1.0):
    """Post-collision (V*_AN, V*_AP, V*_BN, V*_BP, w*_A, w*_B) of Walton's law, B at rest before.

    Its own code path (impulses, not the A1 matrix): normal impulse
    J_n/m = (1 + eps) V_AN / 2; contact slip g = V_AP + (D/2)(w_A + w_B); the
    contact sticks, leaving slip B g with J_t/m = (1 - B) g K / (2 (1 + K)), when
    (1 - B)|g| <= mu (1 + eps)(1 + 1/K) V_AN, and otherwise slides with
    J_t/m = sign(g) mu J_n/m.  Returns also whether each collision stuck.
    """
    g = VAP + D / 2 * (wA + wB)
    Jn = (1 + eps) * VAN / 2
    stick = (1 - B) * np.abs(g) <= mu * (1 + eps) * (1 + 1 / K) * VAN
    with np.errstate(invalid="ignore"):  # mu = inf: inf * 0 where V_AN = 0 (a grazing contact sticks)
        slide = np.sign(g) * mu * Jn
    Jt = np.where(stick, (1 - B) * g * K / (2 * (1 + K)), slide)
    h = K * D / 2
    return VAN - Jn, VAP - Jt, Jn, Jt, wA - Jt / h, wB - Jt / h, stick


def transfers(VAN, VAP, vAN, vAP, vBN, vBP, st, ct) -> dict:
    """What one collision (B at rest before) carries, per unit mass, from its pre- and
    post-collision velocities and sin, cos of the contact angle: dM1 = -V*_BN cos theta +
    V*_BP sin theta (eq 19-23), dM2 = -V*_BN sin theta - V*_BP cos theta (eq 24-25) and
    dE the translational energy lost (eq 30-32).  numpy arrays and mpmath numbers alike."""
    return {"dM1": -vBN * ct + vBP * st, "dM2": -vBN * st - vBP * ct,
            "dE": (VAN**2 + VAP**2 - vAN**2 - vAP**2 - vBN**2 - vBP**2) / 2}


def _nodes(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return x, w


def averages(R, eps, n=48, K=0.5, B=0.0, weighting="uniform", w=None):
    """dM1/m, dM2/m, dE/m and w'^2 at (R, eps), by quadrature (v' = D = 1); with
    ``weighting="flux"`` every collision counts with its approach speed V_AN; with a
    spin fluctuation ``w`` (= w'), dM1, dM2, dE are averaged over the spins
    Omega +- w' and the four sign pairs too (spins="fluctuating")."""
    x, wq = _nodes(n)
    theta = np.pi / 2 * (x + 1)
    wt = np.pi / 2 * wq
    a2 = np.arccos(R * np.sin(2 * theta))
    alpha = a2[:, None] * x[None, :]
    wa = a2[:, None] * wq[None, :]
    th = theta[:, None] * np.ones_like(x)[None, :]
    weight = wt[:, None] * wa
    u = 2 * np.sqrt(2) * R  # D gamma
    Omega = -u / 2  # mean spin, eq 6 (D = 1)
    VAN = -u * np.sin(th) * np.cos(th) + np.sqrt(2) * np.cos(alpha)
    VAP = u * np.sin(th) ** 2 + np.sqrt(2) * np.sin(alpha)
    zero = np.zeros_like(VAN)
    if weighting == "flux":
        weight = weight * VAN

    def avg(f):
        return (f * weight).sum() / weight.sum()

    dM1 = dM2 = dE = 0.0
    pairs = [(0, 0)] if w is None else [(sa * w, sb * w) for sa in (1, -1) for sb in (1, -1)]
    for fa, fb in pairs:
        vAN, vAP, vBN, vBP, _, _ = collision_map(VAN, VAP, zero, zero, Omega + fa + zero, Omega + fb + zero, K, eps, B)
        tr = transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
        dM1 = dM1 + avg(tr["dM1"]) / len(pairs)
        dM2 = dM2 + avg(tr["dM2"]) / len(pairs)
        dE = dE + avg(tr["dE"]) / len(pairs)

    def spin_fluct(w):
        total = 0.0
        for sa in (1, -1):
            for sb in (1, -1):
                *_, wBs = collision_map(VAN, VAP, zero, zero, Omega + sa * w + zero, Omega + sb * w + zero, K, eps, B)
                total = total + avg((wBs - Omega) ** 2) / 4
        return total

    a0 = spin_fluct(0.0)  # <(w*_B - Omega)^2> = a0 + b w'^2
    b = spin_fluct(1.0) - a0
    return {"dM1": dM1, "dM2": dM2, "dE": dE, "w2": a0 / (1 - b)}


def mp_averages(R, eps, dps=30, K="1/2", B=0, alpha_nodes=40):
    """dM1/m, dM2/m, dE/m, w'^2 at (R, eps) to ~dps digits with mpmath (v' = D = 1).

    The collision map is the inverse of the A1a-f matrix (mpmath), applied at
    every node; alpha by a 40-point Gauss-Legendre rule (the integrands are
    quadratic in cos, sin alpha, so the rule is exact to far below 1e-30),
    theta by tanh-sinh split where R sin 2theta peaks; alpha2 = arccos(R sin 2theta).
    """
    import mpmath as mp

    with mp.workdps(dps + 5):
        R, eps, K, B = mp.mpf(R), mp.mpf(eps), mp.mpf(mp.mpmathify(K)), mp.mpf(B)
        h = K / 2
        M = mp.matrix([[1, 0, 1, 0, 0, 0], [0, 1, 0, 1, 0, 0], [0, -1, 0, 0, h, 0],
                       [0, 0, 0, 1, 0, h], [-1, 0, 1, 0, 0, 0], [0, 1, 0, -1, mp.mpf(1) / 2, mp.mpf(1) / 2]])
        Minv = mp.inverse(M)
        # post spin of B is linear in the pre spins: omega*_B = q(VAN, VAP) + bA omega_A + bB omega_B
        # (rhs rows 2, 3, 5 carry h omega_A, h omega_B, B (omega_A + omega_B)/2)
        bA = Minv[5, 2] * h + Minv[5, 5] * B / 2
        bB = Minv[5, 3] * h + Minv[5, 5] * B / 2
        u = 2 * mp.sqrt(2) * R
        Omega = -u / 2
        s2 = mp.sqrt(2)
        gx, gw = mp.gauss_quadrature(alpha_nodes, "legendre")
        xs, ws = list(gx), list(gw)
        memo = {}

        def inner(t):
            if t in memo:
                return memo[t]
            st, ct = mp.sin(t), mp.cos(t)
            a2 = mp.acos(R * 2 * st * ct)
            acc = [mp.mpf(0)] * 7
            for x, wgt in zip(xs, ws):
                a = a2 * x
                VAN = -u * st * ct + s2 * mp.cos(a)
                VAP = u * st**2 + s2 * mp.sin(a)
                slip = VAP + Omega  # D/2 (omega_A + omega_B) with mean spins, D = 1
                rhs = mp.matrix([VAN, VAP, h * Omega - VAP, h * Omega, eps * VAN, B * slip])
                post = Minv * rhs
                vAN, vAP, vBN, vBP, _, wB = post
                wq = wgt * a2
                tr = transfers(VAN, VAP, vAN, vAP, vBN, vBP, st, ct)
                acc[0] += wq * tr["dM1"]
                acc[1] += wq * tr["dM2"]
                acc[2] += wq * tr["dE"]
                acc[3] += wq * (wB - Omega) ** 2  # spin fluctuation at w' = 0
                acc[4] += wq
            memo[t] = acc
            return acc

        pts = [0, mp.pi / 4, mp.pi / 2, 3 * mp.pi / 4, mp.pi]
        vals = [mp.quad(lambda t, i=i: inner(t)[i], pts) for i in range(5)]
        norm = vals[4]
        a0 = vals[3] / norm
        b = bA**2 + bB**2  # sign average of (bA sA + bB sB)^2 w'^2
        return {"dM1": vals[0] / norm, "dM2": vals[1] / norm, "dE": vals[2] / norm, "w2": a0 / (1 - b)}



def monte_carlo(R, eps, n, seed=0, K=0.5, B=0.0, weighting="uniform"):
    """dM1/m, dM2/m, dE/m and w'^2 at (R, eps) from n sampled collisions, with
    their standard errors.  theta ~ U[0, pi], alpha = alpha2(theta) u with
    u ~ U[-1, 1] and weight 2 alpha2(theta) (uniform over the collision
    domain, and smooth in R for fixed samples, so a secant in R converges)."""
    rng = np.random.default_rng(seed)
    th = rng.uniform(0, np.pi, n)
    un = rng.uniform(-1, 1, n)
    sA, sB = rng.choice([-1.0, 1.0], n), rng.choice([-1.0, 1.0], n)
    a2 = np.arccos(R * np.sin(2 * th))
    al = a2 * un
    wt = a2 / a2.mean()
    u = 2 * np.sqrt(2) * R
    Om = -u / 2
    VAN = -u * np.sin(th) * np.cos(th) + np.sqrt(2) * np.cos(al)
    VAP = u * np.sin(th) ** 2 + np.sqrt(2) * np.sin(al)
    if weighting == "flux":  # each sampled collision counts with its approach speed
        wt = wt * VAN / np.mean(wt * VAN)
    z = np.zeros_like(VAN)
    vAN, vAP, vBN, vBP, _, wB0 = collision_map(VAN, VAP, z, z, Om + z, Om + z, K, eps, B)
    *_, wB1 = collision_map(VAN, VAP, z, z, Om + sA, Om + sB, K, eps, B)  # at w' = 1
    samples = transfers(VAN, VAP, vAN, vAP, vBN, vBP, np.sin(th), np.cos(th))
    out = {k: float((v * wt).mean()) for k, v in samples.items()}
    se = {k: float((v * wt).std(ddof=1) / np.sqrt(n)) for k, v in samples.items()}
    a0 = float(((wB0 - Om) ** 2 * wt).mean())
    b = float(((wB1 - wB0) ** 2 * wt).mean())  # <(omega*_B - Omega)^2> = a0 + b w'^2
    out["w2"] = a0 / (1 - b)
    se["w2"] = float(((wB0 - Om) ** 2 * wt).std(ddof=1) / np.sqrt(n)) / (1 - b)
    return out, se


def fluctuating_outputs(eps, C=0.5, K=0.5, B=0.0, n=64):
    """outputs() with spins="fluctuating" (mu = inf): eq 14 with dM1, dE averaged over the
    spins too, and eq 9 (linear in w'^2 here), solved by alternating the two until
    w' stops moving."""
    w2 = averages(0.4, eps, n=n, K=K, B=B)["w2"]
    for _ in range(200):
        out = outputs(lambda R, e, w2=w2: averages(R, e, n=n, K=K, B=B, w=np.sqrt(w2)), eps, C=C, K=K)
        new = averages(out["R"], eps, n=n, K=K, B=B)["w2"]
        if abs(new - w2) <= 1e-14 * new:
            break
        w2 = new
    return out


def outputs(averages_at, eps, C=0.5, Co=0.906, R0=0.3, R1=0.5, tol=1e-14, K=0.5):
    """v', w', R, T21*, T22*, Tr/Tt from an averaging route ``averages_at(R, eps)``.

    The energy balance D gamma dM1 = dE (eq 14) reads 2 sqrt(2) R dM1 = dE in
    these units; it is solved by a secant iteration in R.
    """
    def g(R):
        a = averages_at(R, eps)
        return 2 * np.sqrt(2) * R * a["dM1"] - a["dE"]

    g0, g1 = g(R0), g(R1)
    for _ in range(60):
        R2 = R1 - g1 * (R1 - R0) / (g1 - g0)
        R0, g0, R1 = R1, g1, R2
        g1 = g(R1)
        if abs(R1 - R0) < tol * abs(R1):
            break
    a = averages_at(R1, eps)
    v_hat = 1 / (2 * np.sqrt(2) * R1)  # v'/(D gamma), with v' = 1
    gap = (Co / C) ** 0.5 - 1
    return {
        "R": R1, "v_prime": v_hat, "w_prime": (a["w2"]) ** 0.5 * v_hat,
        "T21_star": v_hat * (a["dM1"] * v_hat) / gap, "T22_star": -v_hat * (a["dM2"] * v_hat) / gap,
        "Tr_over_Tt": K / 4 * a["w2"],
    }


def mp_walton_averages(R, eps, mu, B=0, K="1/2", w=0, signs=(1, -1), dps=20, weighting="uniform"):
    """dM1/m, dM2/m, dE/m (mean spins), <(omega*_B - Omega)^2> and fluct_dM1, fluct_dM2,
    fluct_dE (with the spins) for one spin-sign pair, and dM1_sin, dM2_sin (the mean-spin
    transfers times sin(theta), Enskog's; fluct_ the same) under Walton's law, at (R, w), to
    ~dps digits with mpmath; ``weighting="flux"`` weights every pair by V_AN.

    Units sqrt(2) v' = D = 1 (so D gamma = 2R, Omega = -R, w = w' D/(sqrt(2) v')).
    Its own route: the impulses of :func:`walton_map` in mpmath; at each theta the
    alpha range [-alpha2, alpha2] (alpha2 = arccos R sin 2theta, clipped to [0, pi])
    is split where (1 - B)|g| = mu (1 + eps)(1 + 1/K) V_AN,
    the roots of sin(alpha) -+ k cos(alpha) = c (k the cone slope), and each
    piece integrated by a 30-point Gauss-Legendre rule (exact to far below 1e-20 for
    these degree-3 trigonometric integrands); theta by tanh-sinh, split where the
    roots of either edge appear or vanish (located by bisection) and where
    R sin 2theta = +-1 (for R > 1).
    """
    import mpmath as mp

    with mp.workdps(dps + 10):
        R, eps, B, K, w = (mp.mpf(mp.mpmathify(x)) for x in (R, eps, B, K, w))
        mu = mp.inf if mu == np.inf else mp.mpf(mp.mpmathify(mu))
        gx, gw = mp.gauss_quadrature(30, "legendre")
        sA, sB = signs

        def law(VAN, g):
            Jn = (1 + eps) * VAN / 2
            if mu == mp.inf or (1 - B) * abs(g) <= mu * (1 + eps) * (1 + 1 / K) * VAN:
                return Jn, (1 - B) * g * K / (2 * (1 + K))
            return Jn, mp.sign(g) * mu * Jn

        def breaks(t, y_shift):
            x0, y0 = R * mp.sin(2 * t), R * mp.cos(2 * t) - y_shift
            a2 = mp.acos(min(max(x0, -1), 1))  # no collision beyond +1, all of the circle beyond -1
            if mu == mp.inf or B == 1:
                return a2, [], ()
            k = mu * (1 + eps) * (1 + 1 / K) / (1 - B)
            roots, tags = [], []
            for sgn in (1, -1):  # sin a - y0 = sgn k (cos a - x0): sin a - sgn k cos a = y0 - sgn k x0
                amp = mp.sqrt(1 + k * k)
                c = (y0 - sgn * k * x0) / amp
                if abs(c) <= 1:
                    phase = mp.atan2(-sgn * k, 1)  # sin a - sgn k cos a = amp sin(a + phase)
                    for base in (mp.asin(c), mp.pi - mp.asin(c)):
                        a = base - phase
                        a = a - 2 * mp.pi * mp.floor((a + mp.pi) / (2 * mp.pi))
                        if -a2 < a < a2:
                            roots.append(a)
                            tags.append(sgn)
            return a2, sorted(roots), tuple(sorted(tags))

        def inner(t, spin):
            st, ct = mp.sin(t), mp.cos(t)
            y_shift = (sA + sB) * w / 2 if spin else 0
            a2, roots, _ = breaks(t, y_shift)
            edges = [-a2, *roots, a2]
            acc = [mp.mpf(0)] * 7
            for lo, hi in zip(edges[:-1], edges[1:]):
                for x, wg in zip(gx, gw):
                    a = (lo + hi) / 2 + (hi - lo) / 2 * x
                    wt = wg * (hi - lo) / 2
                    VAN = mp.cos(a) - R * 2 * st * ct
                    VAP = 2 * R * st**2 + mp.sin(a)
                    wA, wB = -R + (sA * w if spin else 0), -R + (sB * w if spin else 0)
                    g = VAP + (wA + wB) / 2
                    Jn, Jt = law(VAN, g)
                    vAN, vAP, vBN, vBP = VAN - Jn, VAP - Jt, Jn, Jt
                    if weighting == "flux":
                        wt *= VAN
                    acc[0] += wt
                    tr = transfers(VAN, VAP, vAN, vAP, vBN, vBP, st, ct)
                    acc[1] += wt * tr["dM1"]
                    acc[2] += wt * tr["dM2"]
                    acc[3] += wt * tr["dE"]
                    acc[4] += wt * (wB - Jt / (K / 2) + R) ** 2
                    acc[5] += wt * st * tr["dM1"]
                    acc[6] += wt * st * tr["dM2"]
            return acc

        def theta_splits(spin):
            y_shift = (sA + sB) * w / 2 if spin else 0
            grid = [mp.pi * i / 400 for i in range(401)]
            count = [breaks(t, y_shift)[2] for t in grid]  # which cone edges cut the arc
            pts = [mp.mpf(0)]
            for (t0, c0), (t1, c1) in zip(zip(grid, count), zip(grid[1:], count[1:])):
                if c0 != c1:
                    lo, hi = t0, t1
                    for _ in range(80):
                        mid = (lo + hi) / 2
                        lo, hi = (mid, hi) if breaks(mid, y_shift)[2] == c0 else (lo, mid)
                    pts.append((lo + hi) / 2)
            # and where the collision arc vanishes or closes: R sin 2theta = +-1
            for c in (1 / R, -1 / R):
                if abs(c) < 1:
                    a = mp.asin(c) / 2
                    pts += [a % mp.pi, (mp.pi / 2 - a) % mp.pi]
            return sorted(set([*pts, mp.pi]))

        out = {}
        for spin in (False, True):
            memo = {}

            def part(t, i, spin=spin, memo=memo):
                if t not in memo:
                    memo[t] = inner(t, spin)
                return memo[t][i]

            pts = theta_splits(spin)
            norm = mp.quad(lambda t: part(t, 0), pts)
            if spin:  # with the pair's spins: eq 9 and the spins="fluctuating" averages
                out["spin"] = mp.quad(lambda t: part(t, 4), pts) / norm
            for i, k in ((1, "dM1"), (2, "dM2"), (3, "dE"), (5, "dM1_sin"), (6, "dM2_sin")):
                out[("fluct_" if spin else "") + k] = mp.quad(lambda t, i=i: part(t, i), pts) / norm
        return {k: float(v) for k, v in out.items()}



def maxwell_averages(R, eps, K=0.5, B=0.0, w=0.0, weighting="uniform", n_theta=96, n_u=96):
    """dM1/m, dM2/m, dE/m with Gaussian spins Omega + w' z, and the eq 9 average, for
    Maxwellian fluctuations (v' = D = 1), by tensor-product quadrature of the raw
    collision map (collision_map, the A1a-f matrix), its own route to the averages:
    (u_N, u_P) independent N(0, 1); u_P and the spins z_A, z_B by 4-point Gauss-Hermite
    rules (exact: the integrands are polynomials of degree <= 3 in them); u_N over
    (c, inf), c = D gamma sin cos, by Gauss-Legendre in s with u_N = c + s/(1 - s);
    theta by Gauss-Legendre on [0, pi]."""
    x, wq = np.polynomial.legendre.leggauss(n_theta)
    theta, wt = np.pi / 2 * (x + 1), np.pi / 2 * wq
    xs, ws = np.polynomial.legendre.leggauss(n_u)
    s_, ws = (xs + 1) / 2, ws / 2
    hx, hw = np.polynomial.hermite.hermgauss(4)
    z, zw = np.sqrt(2) * hx, hw / np.sqrt(np.pi)
    dg = 2 * np.sqrt(2) * R
    Om = -dg / 2
    th = theta[:, None, None, None, None]
    c = dg * np.sin(th) * np.cos(th)
    u = c + (s_ / (1 - s_))[None, :, None, None, None]
    du = (ws / (1 - s_) ** 2)[None, :, None, None, None]
    uP = z[None, None, :, None, None]
    zA, zB = z[None, None, None, :, None], z[None, None, None, None, :]
    weight = (wt[:, None, None, None, None] * du * zw[None, None, :, None, None] * zw[None, None, None, :, None]
              * zw[None, None, None, None, :] * np.exp(-u**2 / 2) / np.sqrt(2 * np.pi))
    VAN = u - c
    VAP = uP + dg * np.sin(th) ** 2
    VAN, VAP, zA, zB = np.broadcast_arrays(VAN, VAP, zA + 0 * VAN, zB + 0 * VAN)
    if weighting == "flux":
        weight = weight * VAN
    zero = np.zeros_like(VAN)
    vAN, vAP, vBN, vBP, _, wBs = collision_map(VAN, VAP, zero, zero, Om + w * zA, Om + w * zB, K, eps, B)
    st, ct = np.sin(th), np.cos(th)
    samples = {**transfers(VAN, VAP, vAN, vAP, vBN, vBP, st, ct), "spin": (wBs - Om) ** 2}
    norm = (weight * np.ones_like(VAN)).sum()
    return {k: float((v * weight).sum() / norm) for k, v in samples.items()}


def maxwell_walton_averages(R, eps, mu, K=0.5, B=0.0, w=0.0, weighting="uniform", n_theta=64, n_phi=40, n_rho=80):
    """dM1/m, dM2/m, dE/m and dM1_sin, dM2_sin (times sin theta: Enskog's transfer) with the
    mean spins, and with Gaussian spins Omega + xi (xi ~ N(0, w^2)) "spin" (eq 9) and
    the same with prefix fluct_, for Maxwellian
    fluctuations under Walton's law, units sqrt(2) v' = D = 1 (relative velocity
    components N(0, 1/2)), by tensor-product quadrature of the raw impulses
    (:func:`walton_map`), its own route:

    at each theta (Gauss-Legendre on [0, pi]) polar coordinates (rho, phi) about
    V_AN = g = 0, the half-plane V_AN > 0 split at the law's cone |g| = k V_AN,
    k = mu (1 + eps)(1 + 1/K)/(1 - B), each of the three angle ranges by
    Gauss-Legendre and rho by Gauss-Legendre on [0, R + 12 sigma_g]; the density
    of (V_AN, g) is that of (c, G) = (V_AN + R sin 2theta, g + R cos 2theta),
    independent N(0, 1/2) and N(0, (1 + w^2)/2), G = s + eta with eta =
    (xi_A + xi_B)/2; given G, eta is N(beta G, tau^2) and delta = (xi_B - xi_A)/2
    independent N(0, w^2/2), both by Gauss-Hermite (exact: the integrands are
    polynomials in them once V_AN and g are fixed)."""
    out = {}
    for spin, ww in ((False, 0.0), (True, float(w))):
        var_G, var_d = (1 + ww * ww) / 2, ww * ww / 2
        beta, tau = var_d / var_G, np.sqrt(var_d - var_d * var_d / var_G)
        x, wq = np.polynomial.legendre.leggauss(n_theta)
        th = (np.pi / 2 * (x + 1))[:, None, None, None, None]
        wth = (np.pi / 2 * wq)[:, None, None, None, None]
        k = np.inf if mu == np.inf else mu * (1 + eps) * (1 + 1 / K) / (1 - B)
        pk = np.arctan(k)
        xp, wp = np.polynomial.legendre.leggauss(n_phi)
        phis, wphis = [], []
        for lo, hi in ((-np.pi / 2, -pk), (-pk, pk), (pk, np.pi / 2)):
            phis.append((lo + hi) / 2 + (hi - lo) / 2 * xp)
            wphis.append((hi - lo) / 2 * wp)
        phi = np.concatenate(phis)[None, :, None, None, None]
        wphi = np.concatenate(wphis)[None, :, None, None, None]
        rmax = R + 12 * np.sqrt(var_G)
        xr, wr = np.polynomial.legendre.leggauss(n_rho)
        rho = (rmax / 2 * (xr + 1))[None, None, :, None, None]
        wrho = (rmax / 2 * wr)[None, None, :, None, None]
        hx, hw = np.polynomial.hermite.hermgauss(5 if spin else 1)
        z, zw = np.sqrt(2) * hx, hw / np.sqrt(np.pi)
        VAN, g = rho * np.cos(phi), rho * np.sin(phi)
        c, G = VAN + R * np.sin(2 * th), g + R * np.cos(2 * th)
        density = np.exp(-c * c) / np.sqrt(np.pi) * np.exp(-G * G / (2 * var_G)) / np.sqrt(2 * np.pi * var_G)
        eta = beta * G + tau * z[None, None, None, :, None]
        dlt = np.sqrt(var_d) * z[None, None, None, None, :]
        weight = (wth * wphi * wrho * rho * density * zw[None, None, None, :, None] * zw[None, None, None, None, :])
        VAP = G - eta + 2 * R * np.sin(th) ** 2
        wA, wB = -R + eta - dlt, -R + eta + dlt
        VAN, VAP, wA, wB, weight = np.broadcast_arrays(VAN, VAP, wA, wB, weight)
        if weighting == "flux":
            weight = weight * VAN
        vAN, vAP, vBN, vBP, _, wBs, _ = walton_map(VAN, VAP, wA, wB, K, eps, B, mu)
        st, ct = np.sin(th), np.cos(th)
        samples = transfers(VAN, VAP, vAN, vAP, vBN, vBP, st, ct)
        samples.update({"dM1_sin": samples["dM1"] * st, "dM2_sin": samples["dM2"] * st})
        if spin:
            samples = {"fluct_" + k: v for k, v in samples.items()}
            samples["spin"] = (wBs + R) ** 2
        norm = weight.sum()
        out.update({k: float((v * weight).sum() / norm) for k, v in samples.items()})
    return out
