"""The kinetic model: Enskog's dense-gas theory of rough disks in steady simple shear
(and, for roughdisks.rheology, any homogeneous 2-D velocity gradient L), solved with an
anisotropic Gaussian (model="kinetic", closure="gaussian").

State: each disk's velocity fluctuation is a Gaussian of second moment M
(Mxx, Mxy, Myy), its spin omega = Omega + xi with xi ~ N(0, W) independent of
the velocities (and, unless spin_pair_correlation says otherwise, of each other).  A pair at contact vector k (from disk 1 to disk 2, D apart)
collides at the Enskog rate chi(C) n^2 D (g.k)_+ / 2 per unit area and contact
angle, the relative velocity g carrying the mean flow's difference gamma D k_y
across the pair.  The collision is the engine's (A1a-f with B and K, Walton's
mu).  generated/kinetic.py holds the averages at one contact angle (derived in
derivation/kinetic.py); this module computes the Gaussian's wedge moments, the
contact-angle integral (trapezoidal: the integrand is smooth and pi-periodic)
and solves, together and without linearising in the shear rate, the steady
balances (units D = m = gamma = 1, n = 4C/pi):

    xx:  0 = -2 Mxy + n chi I_Qxx        yy:  0 = n chi I_Qyy
    xy:  0 = -Myy + n chi I_Qxy          spin energy: 0 = I_spin     torque: 0 = I_torque

(I_q = int_0^pi E[(g.k)_+ q] dphi; production by the mean shear on the left,
the collisional source on the right).  For a general gradient L the production is
-(L M + M L^T), plus q I for an isotropic supply of fluctuation energy q per unit mass
(:func:`solve`).  Stresses, normalised as eq 36,
T* = T / (rho_s d C D^2 gamma^2) = T / (n m D^2 gamma^2): collisional
T21* = n chi I_Pxy, T22* = -n chi I_Pyy, T11* = -n chi I_Pxx; kinetic -Mxy,
Myy, Mxx added in the totals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from . import kinetic_table as kt
from .checks import _real
from .friction import exerts_torque
from .kinetic_table import C_TABLE  # the largest concentration of the run-time tables

#: the contact values of the pair distribution chi(C) that g0= names
G0 = ("henderson", "shy")
#: the closures that closure= names
CLOSURES = ("gaussian",)
#: the outputs of the kinetic model
OUTPUTS = ("T11_star", "T21_star", "T22_star", "T11_star_total", "T21_star_total", "T22_star_total",
           "v_prime", "w_prime", "Tr_over_Tt", "mean_spin", "collision_rate")
#: the scaled residual below which a solve is taken as converged (solve() iterates to 1e-13)
CONVERGED = 1e-9
#: the largest contact value g0= takes as a number (a measured one, say)
CHI_MAX = 1e6
#: the largest dissipation_factor (a measured dissipation over Enskog's uncorrelated rate)
DISSIPATION_MAX = 10.0
#: hexagonal close packing of disks, pi / (2 sqrt 3)
C_CLOSE = math.pi / (2 * math.sqrt(3))


@dataclass(frozen=True)
class KineticResult:
    """Outputs of the kinetic model (numpy float64 scalars or arrays).

    T11_star, T21_star, T22_star   collisional stresses / (rho_s d C D^2 gamma^2):
        T21 the shear stress (-P_xy), T22 and T11 the normal stresses across and
        along the flow (P_yy, P_xx), P the pressure tensor (eq 36's scaling).
    T11_star_total, T21_star_total, T22_star_total   kinetic + collisional, same scaling.
    v_prime      v' / (D gamma), v'^2 = <|v|^2> of one disk's velocity fluctuation
    w_prime      w' / gamma, w'^2 the spin variance (NaN where collisions exert no torque)
    Tr_over_Tt   rotational / translational fluctuation energy, K w'^2 D^2 / (4 v'^2)
    mean_spin    Omega / gamma
    collision_rate   collisions per disk per unit time / gamma
    """

    T11_star: np.ndarray
    T21_star: np.ndarray
    T22_star: np.ndarray
    T11_star_total: np.ndarray
    T21_star_total: np.ndarray
    T22_star_total: np.ndarray
    v_prime: np.ndarray
    w_prime: np.ndarray
    Tr_over_Tt: np.ndarray
    mean_spin: np.ndarray
    collision_rate: np.ndarray

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def g0(C, kind: str = "henderson"):
    """Contact value chi of the pair distribution of hard disks at area fraction C.

    henderson: (1 - 7C/16) / (1 - C)^2 (Henderson 1975).
    shy: (Z - 1) / (2C), Z = 1 / (1 - 2C + (2 C0 - 1) C^2 / C0^2), C0 = pi / (2 sqrt 3)
    (Santos, Lopez de Haro & Yuste 1995), written without the cancellation of Z - 1 at
    small C: chi = (1 - (2 C0 - 1) C / (2 C0^2)) / (1 - 2C + (2 C0 - 1) C^2 / C0^2).
    """
    C = np.asarray(C, dtype=float)
    if kind == "henderson":
        return (1 - 7 * C / 16) / (1 - C) ** 2
    if kind == "shy":
        k = (2 * C_CLOSE - 1) / C_CLOSE**2
        return (1 - k * C / 2) / (1 - 2 * C + k * C * C)
    raise ValueError(f"g0 must be {' or '.join(map(repr, G0))}; got {kind!r}")


@lru_cache(maxsize=1)
def _gen():
    from .generated import kinetic

    return kinetic


@lru_cache(maxsize=None)
def _legendre(n: int):
    return np.polynomial.legendre.leggauss(n)


def wedge_moments(monomials, m_n, m_u, S_nn, S_nu, S_uu, lo, hi, n: int) -> list:
    """E[X^p Y^q; the polar angle of (X, Y) in [lo, hi]] for (X, Y) ~ N((m_n, m_u), S)
    (arrays broadcast together; -pi/2 <= lo <= hi <= pi/2).

    In polar coordinates (rho, psi) the exponent is -(a rho^2 - 2 b rho + c)/2 with
    a = e.S^-1 e, b = e.S^-1 m, c = m.S^-1 m (e = (cos psi, sin psi)), so with
    A = b / sqrt(a) the radial integral is closed form: int_0^inf rho^(k+1) e^(...) d rho
    = a^-(k+2)/2 F_(k+1), F_0 = sqrt(pi/2) erfc(-A/sqrt 2) exp(-(c - A^2)/2),
    F_1 = exp(-c/2) + A F_0, F_j = A F_(j-1) + (j - 1) F_(j-2) (c >= A^2: no overflow).
    The angle by an n-point Gauss-Legendre rule (the integrand is analytic in psi).
    """
    from scipy.special import erfc

    x, wq = _legendre(n)
    half, mid = ((hi - lo) / 2)[..., None], ((hi + lo) / 2)[..., None]
    psi = mid + half * x
    ce, se = np.cos(psi), np.sin(psi)
    m_n, m_u, S_nn, S_nu, S_uu = (np.asarray(v)[..., None] for v in (m_n, m_u, S_nn, S_nu, S_uu))
    det = S_nn * S_uu - S_nu * S_nu
    i_nn, i_nu, i_uu = S_uu / det, -S_nu / det, S_nn / det
    a = i_nn * ce * ce + 2 * i_nu * ce * se + i_uu * se * se
    b = (i_nn * m_n + i_nu * m_u) * ce + (i_nu * m_n + i_uu * m_u) * se
    c = i_nn * m_n * m_n + 2 * i_nu * m_n * m_u + i_uu * m_u * m_u
    r = 1 / np.sqrt(a)
    A = b * r
    F = [np.sqrt(np.pi / 2) * erfc(-A / np.sqrt(2)) * np.exp(-np.maximum(c - A * A, 0) / 2)]
    F.append(np.exp(-c / 2) + A * F[0])
    for j in range(2, 5):
        F.append(A * F[-1] + (j - 1) * F[-2])
    ce, se = ce * r, se * r  # X = x ce / sqrt(a), Y = x se / sqrt(a) on the ray, x the scaled radius
    wt = half * wq * r * r / (2 * np.pi * np.sqrt(det))
    cp, sq = [wt], [1.0]  # wt ce^p and se^q by multiplication
    for _ in range(3):
        cp.append(cp[-1] * ce)
        sq.append(sq[-1] * se)
    return [(cp[p] * sq[q] * F[p + q + 1]).sum(axis=-1) for p, q in monomials]


def _angle_rule(n: int):
    """(cos phi, sin phi, weight): the n-point trapezoidal rule on [0, pi)."""
    phi = np.pi * np.arange(n) / n
    return np.cos(phi), np.sin(phi), np.pi / n


#: the velocity gradient (Lxx, Lxy, Lyx, Lyy) of simple shear u = (gamma y, 0), in units of gamma
SIMPLE_SHEAR = (0.0, 1.0, 0.0, 0.0)


def integrals(Mxx, Mxy, Myy, W, Omega, epsilon, mu, K, B, angle_nodes: int | None = None,
              wedge_nodes: int | None = None, L=SIMPLE_SHEAR, rho_spin=0.0) -> dict:
    """I_q = int_0^pi E[(g.k)_+ q] dphi for every quantity q of generated/kinetic.py
    (rate, Qxx, Qxy, Qyy, Pxx, Pxy, Pyx, Pyy, spin, torque, loss) at the state (M, W,
    Omega), contact law (epsilon, mu, K, B) and mean velocity gradient L = (Lxx, Lxy, Lyx,
    Lyy) (simple shear by default) and pair spin-velocity correlation rho_spin (the
    correlation of the pair's spins with its tangential velocity at contact, given the normal
    one; 0: independent); units D = m = 1 and the rate scale of L.  Arrays broadcast.  The
    rules' nodes default to the generated module's (ANGLE_NODES, WEDGE_NODES)."""
    gen = _gen()
    args = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (Mxx, Mxy, Myy, W, Omega, epsilon, mu, K, B,
                                                                      *L, rho_spin)))
    Mxx, Mxy, Myy, W, Omega, eps, mu, K, B, Lxx, Lxy, Lyx, Lyy, rho = (v[..., None] for v in args)
    cp, sp_, weight = _angle_rule(angle_nodes or gen.ANGLE_NODES)
    shape = np.broadcast_shapes(Mxx.shape, cp.shape)
    par = {k: np.broadcast_to(v, shape)
           for k, v in gen.gaussian(cp, sp_, Mxx, Mxy, Myy, W, Omega, Lxx, Lxy, Lyx, Lyy, rho).items()}
    a, b = gen.contact(eps, K, B)
    with np.errstate(invalid="ignore"):
        psi = np.arctan2(np.minimum(mu, 1e300) * b, a)  # the sticking cone |u_t| <= (mu b / a) g_n
    psi = np.broadcast_to(psi, shape)
    gauss = (par["m_n"], par["m_u"], par["S_nn"], par["S_nu"], par["S_uu"])
    top = np.full(psi.shape, np.pi / 2)
    nodes = wedge_nodes or gen.WEDGE_NODES
    stick = wedge_moments(gen.MONOMIALS, *gauss, -psi, psi, nodes)
    if np.all(psi >= np.pi / 2):  # no contact slides (mu = inf, or B = 1): the sliding wedges are empty
        slide = signed = tuple(np.zeros(psi.shape) for _ in gen.MONOMIALS)
    else:
        up, down = (wedge_moments(gen.MONOMIALS, *gauss, lo, hi, nodes) for lo, hi in ((psi, top), (-top, -psi)))
        slide = tuple(u + d for u, d in zip(up, down))
        signed = tuple(u - d for u, d in zip(up, down))
    q = gen.averages(stick, slide, signed, cp, sp_, par["m_n"], par["m_u"], par["beta_n"], par["beta_u"],
                     par["tau2"], W, Omega, eps, np.minimum(mu, 1e100), K, B, Lxx, Lxy, Lyx, Lyy)
    return {k: weight * np.sum(np.broadcast_to(v, psi.shape), axis=-1) for k, v in q.items()}


def loses_no_energy_at_one(mu, B):
    """Whether a contact loses no energy at epsilon = 1 (mu = 0, B = 1, or B = -1 at mu = inf):
    simple shear then has no steady state there (numbers or arrays)."""
    if type(mu) is float and type(B) is float:  # one point (the scalar path): no numpy
        return mu == 0 or B == 1 or (B == -1 and mu == math.inf)
    return (mu == 0) | (B == 1) | ((B == -1) & np.isinf(mu))


def _state(z):
    """(Mxx, Mxy, Myy, W, Omega) from the unknowns z = (ln T, u, v, ln(W / T), Omega):
    Mxx = T (1 + a), Myy = T (1 - a), Mxy = T c with (a, c) = (u, v) / sqrt(1 + u^2 + v^2),
    so that every z is a positive definite M (a^2 + c^2 < 1), however anisotropic."""
    T = np.exp(z[0])
    r = 1 / np.sqrt(1 + z[1] * z[1] + z[2] * z[2])
    return T * (1 + z[1] * r), T * z[2] * r, T * (1 - z[1] * r), T * np.exp(z[3]), z[4]


def _residuals(z, nchi, law, torque, L=SIMPLE_SHEAR, source=0.0, dissipation=1.0, rho_spin=0.0):
    """The five balances, each scaled by its collisional size (n chi T^(3/2), T W^(1/2),
    T^(1/2) W^(1/2)): the second moment's production -(L M + M L^T) + source I plus the
    collisional source, the spin energy, the torque.  Where collisions exert no torque the
    spins are pinned (W = T, Omega = the flow's rotation rate (Lyx - Lxy)/2), their outputs NaN.
    dissipation: the energy loss's factor (1 - dissipation) n chi I_loss is given back to the
    translational fluctuations, isotropically.  rho_spin: as :func:`integrals`."""
    Mxx, Mxy, Myy, W, Omega = _state(z)
    Lxx, Lxy, Lyx, Lyy = L
    I = integrals(Mxx, Mxy, Myy, W, Omega, *law, L=L, rho_spin=rho_spin)
    T = np.exp(z[0])
    s = nchi * T**1.5
    back = source + (1 - dissipation) * nchi * I["loss"]
    r = [(-2 * (Lxx * Mxx + Lxy * Mxy) + back + nchi * I["Qxx"]) / s,
         (-2 * (Lyx * Mxy + Lyy * Myy) + back + nchi * I["Qyy"]) / s,
         (-(Lxx * Mxy + Lxy * Myy + Mxx * Lyx + Mxy * Lyy) + nchi * I["Qxy"]) / s,
         np.where(torque, I["spin"] / (T * np.sqrt(W)), z[3]),  # not W^(3/2): no false root at W = inf
         np.where(torque, I["torque"] / np.sqrt(T * W), z[4] - (Lyx - Lxy) / 2)]
    return np.stack(r), I


def _start(nchi, C, chi, epsilon, B, K, L=SIMPLE_SHEAR, source=0.0, dissipation=1.0):
    """A first guess: an isotropic state whose deformation work (the shear rate
    sqrt(2 D':D') of L's deviatoric strain rate D', and its compression) balances the loss,
    with Gass's Enskog viscosity and the smooth-disk dissipation (B's tangential loss
    added, times the dissipation factor), or whose loss balances the supply, whichever is
    hotter; the spin energy of a rough Maxwellian, W/T = 4 (1 - B) / (1 + 2K + B)."""
    Lxx, Lxy, Lyx, Lyy = L
    rate2 = (Lxx - Lyy) ** 2 + (Lxy + Lyx) ** 2 + np.maximum(-(Lxx + Lyy), 0) ** 2  # 2 D':D' + compression^2
    f = 1 / chi + 2 * C + (1 + 8 / np.pi) * C * C * chi
    loss = dissipation * np.maximum((1 - epsilon**2) + (1 - B**2) * K / (1 + K), 1e-6)
    T = np.maximum(f * rate2 / (8 * nchi**2 * loss), (source / (np.sqrt(np.pi) * nchi * loss)) ** (2 / 3))
    z = np.zeros((5,) + np.shape(T))
    z[0] = np.log(T)
    z[2] = -0.3 * (Lxy + Lyx) / np.sqrt(np.maximum(rate2, 1e-300))
    z[3] = np.log(np.clip(4 * (1 - B) / (1 + 2 * K + B), 1e-3, 1e12))  # a rough Maxwellian's spins
    z[4] = (Lyx - Lxy) / 2
    return z


def solve(epsilon, C, mu, B, K, g0_kind="henderson", tol: float = 1e-13, iters: int = 60, L=SIMPLE_SHEAR,
          source=0.0, z0=None, dissipation=1.0, rho_spin=0.0):
    """The steady state (Mxx, Mxy, Myy, W, Omega), the integrals there, n chi and the
    final residual norm, by damped Newton (forward-difference Jacobian) on all points
    at once.  g0_kind: a name of :data:`G0`, or the contact value chi itself (numbers or
    an array, for example a measured one).  L = (Lxx, Lxy, Lyx, Lyy) the mean velocity
    gradient in units of the rate scale (simple shear by default), source the supply of
    fluctuation energy per unit mass in those units; z0, if given, the first guess of the
    unknowns (ln T, u, v, ln(W/T), Omega of :func:`_state`, one column per point).
    dissipation: a factor on the collisional energy loss (a measured correlation; 1: Enskog's
    uncorrelated pairs); rho_spin: the pairs' spin-velocity correlation (:func:`integrals`).
    Arrays broadcast; the results are flat (one entry per point)."""
    given_chi = not isinstance(g0_kind, str)
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (
        epsilon, C, mu, B, K, *L, source, g0_kind if given_chi else 0.0, dissipation, rho_spin)))
    epsilon, C, mu, B, K, Lxx, Lxy, Lyx, Lyy, source, chi, dissipation, rho = (np.ravel(v) for v in arrays)
    if not given_chi:
        chi = g0(C, g0_kind)
    L = (Lxx, Lxy, Lyx, Lyy)
    nchi = 4 * C / np.pi * chi
    law = (epsilon, mu, K, B)
    torque = exerts_torque(mu, B)
    if z0 is None:
        z = _start(nchi, C, chi, epsilon, B, K, L, source, dissipation)
    else:
        z = np.array(np.broadcast_to(z0, (5,) + epsilon.shape), dtype=float)
    parts = [_newton(z[:, c], nchi[c], tuple(v[c] for v in law), torque[c], tuple(v[c] for v in L), source[c],
                     dissipation[c], rho[c], tol, iters)
             for c in (slice(i, i + SOLVE_CHUNK) for i in range(0, max(len(epsilon), 1), SOLVE_CHUNK))]
    z = np.concatenate([p[0] for p in parts], axis=1)
    I = {k: np.concatenate([p[1][k] for p in parts]) for k in parts[0][1]}
    return _state(z), I, nchi, np.concatenate([p[2] for p in parts])


#: points solved together (the integrals hold arrays of points x angle nodes x wedge nodes)
SOLVE_CHUNK = 256


def _newton(z, nchi, law, torque, L, source, dissipation, rho, tol, iters):
    """Damped Newton on the points of one chunk: (z, the integrals, the residual norm)."""
    r, I = _residuals(z, nchi, law, torque, L, source, dissipation, rho)
    norm = np.sqrt((r * r).sum(axis=0))
    active = np.isfinite(norm) & (norm > tol)
    for _ in range(iters):
        idx = np.nonzero(active)[0]
        if not len(idx):
            break
        zs, rs, ns = z[:, idx], r[:, idx], norm[idx]
        at = (nchi[idx], tuple(v[idx] for v in law), torque[idx], tuple(v[idx] for v in L), source[idx],
              dissipation[idx], rho[idx])
        J = np.empty((len(idx), 5, 5))
        for j in range(5):
            h = 1e-7 * np.maximum(1, np.abs(zs[j]))
            zp = zs.copy()
            zp[j] += h
            J[:, :, j] = ((_residuals(zp, *at)[0] - rs) / h).T
        finite = np.isfinite(J).all(axis=(1, 2))
        J[~finite] = np.eye(5)  # such a point stops below (its step is not finite)
        with np.errstate(invalid="ignore"):
            step = (np.linalg.pinv(J) @ -rs.T[..., None])[..., 0].T  # a singular J: the least-squares step
        step[:, ~finite] = np.nan
        lam = np.ones(len(idx))
        for _ in range(30):  # halve the step until the residual falls
            zt = zs + lam * step
            rt, It = _residuals(zt, *at)
            nt = np.sqrt((rt * rt).sum(axis=0))
            bad = ~(nt < ns) & (lam > 1e-6)
            if not bad.any():
                break
            lam = np.where(bad, lam / 2, lam)
        z[:, idx], r[:, idx], norm[idx] = zt, rt, nt
        for k in I:
            I[k][idx] = It[k]
        # a point stops where it converged, or where the halved steps no longer lower its residual
        active[idx] = (nt > tol) & np.isfinite(nt) & (nt < ns) & (np.abs(lam * step).max(axis=0) > 1e-15)
    return z, I, norm


def kinetic_outputs(epsilon, C, mu=math.inf, B=0.0, K=0.5, g0_kind="henderson", dissipation=1.0,
                    rho_spin=0.0) -> dict:
    """Every output of :class:`KineticResult` as float64 arrays of the broadcast shape
    (g0_kind: a name of :data:`G0` or contact values chi; dissipation, rho_spin: as :func:`solve`)."""
    shape = np.broadcast_shapes(*(np.shape(v) for v in (epsilon, C, mu, B, K, dissipation, rho_spin)),
                                () if isinstance(g0_kind, str) else np.shape(g0_kind))
    (Mxx, Mxy, Myy, W, Omega), I, nchi, norm = solve(epsilon, C, mu, B, K, g0_kind, dissipation=dissipation,
                                                 rho_spin=rho_spin)
    chi = () if isinstance(g0_kind, str) else (g0_kind,)
    given = np.stack([np.broadcast_to(v, shape).ravel() for v in (epsilon, C, mu, B, K, dissipation, rho_spin, *chi)])
    failed = ~(norm < CONVERGED) & ~np.isnan(given).any(axis=0)  # NaN inputs give NaN, silently
    if failed.any():
        i = int(np.argmax(failed))
        raise RuntimeError("the kinetic model's balances did not converge at epsilon={}, C={}, mu={}, B={}, K={} "
                           "(scaled residual {:.2g})".format(*given[:5, i], norm[i]))
    K = np.broadcast_to(K, shape).ravel()
    torque = exerts_torque(np.broadcast_to(mu, shape).ravel(), np.broadcast_to(B, shape).ravel())
    v2 = Mxx + Myy
    W = np.where(torque, W, np.nan)
    T21, T22, T11 = nchi * I["Pxy"], -nchi * I["Pyy"], -nchi * I["Pxx"]
    out = {"T11_star": T11, "T21_star": T21, "T22_star": T22,
           "T11_star_total": T11 + Mxx, "T21_star_total": T21 - Mxy, "T22_star_total": T22 + Myy,
           "v_prime": np.sqrt(v2), "w_prime": np.sqrt(W), "Tr_over_Tt": K * W / (4 * v2),
           "mean_spin": np.where(torque, Omega, np.nan), "collision_rate": 2 * nchi * I["rate"]}
    return {k: v.reshape(shape) for k, v in out.items()}


def _tabled_or_solved(e, C, m, b, k, g0_kind, dissipation=1.0, rho_spin=0.0) -> dict:
    """The outputs at the points: from the law's table (:mod:`roughdisks.kinetic_table`) where
    one law holds for every point, its table exists or the batch is large enough to build it,
    and C <= C_TABLE; solved elsewhere (and wherever chi, the dissipation factor or the spin-velocity
    correlation is given)."""
    law = [np.unique(a[~np.isnan(a)]) if a.size else a for a in (m, b, k)]
    tab = None
    if (isinstance(g0_kind, str) and np.all(dissipation == 1) and np.all(rho_spin == 0) and all(len(v) == 1 for v in law)
            and not loses_no_energy_at_one(law[0][0], law[1][0])):
        mu, B, K = (float(v[0]) for v in law)
        tab = kt.table(mu, B, K, g0_kind, make=e.size >= kt.TABLE_MIN, solve=kinetic_outputs)
    if tab is None:
        return kinetic_outputs(e, C, m, b, k, g0_kind, dissipation, rho_spin)
    shape = e.shape
    e, C, m, b, k = (np.ravel(v) for v in (e, C, m, b, k))
    inside = (C <= kt.C_TABLE) & ~np.isnan(e) & ~np.isnan(C) & ~np.isnan(m) & ~np.isnan(b) & ~np.isnan(k)
    if inside.all():  # (a solver's batch: the table's arrays as they are)
        tabled = tab.values(e, C)
        return {name: tabled[name].reshape(shape) if name in tabled else np.full(shape, np.nan) for name in OUTPUTS}
    out = {name: np.full(e.shape, np.nan) for name in OUTPUTS}
    for name, v in tab.values(e[inside], C[inside]).items():
        out[name][inside] = v
    for name, v in kinetic_outputs(e[~inside], C[~inside], m[~inside], b[~inside], k[~inside], g0_kind).items():
        out[name][~inside] = v
    return {name: v.reshape(shape) for name, v in out.items()}


def _checked(epsilon, concentration, closure, g0, mu, B, K, dissipation_factor=1.0,
             spin_velocity_correlation=0.0, spin_pair_correlation=0.0) -> tuple:
    """The inputs as float64 arrays of the broadcast shape, after the checks of :func:`evaluate`
    (ValueError naming the parameter and its range)."""
    if not isinstance(closure, str) or closure not in CLOSURES:
        raise ValueError(f"closure must be {' or '.join(map(repr, CLOSURES))}; got {closure!r}")
    if isinstance(g0, str) and g0 not in G0:
        raise ValueError(f"g0 must be {' or '.join(map(repr, G0))} or a contact value in [1, {CHI_MAX:g}]; "
                         f"got {g0!r}")
    chi = () if isinstance(g0, str) else (_real("g0", g0, 1.0, CHI_MAX, False, False),)
    chi += (_real("dissipation_factor", dissipation_factor, 0.0, DISSIPATION_MAX, True, False),
            _real("spin_velocity_correlation", spin_velocity_correlation, -1.0, 1.0, True, True),
            _real("spin_pair_correlation", spin_pair_correlation, -1.0, 1.0, True, False))
    values = {"epsilon": _real("epsilon", epsilon, 0.0, 1.0, False, False),
              "concentration": _real("concentration", concentration, 0.0, C_CLOSE, True, True),
              "mu": _real("mu", mu, 0.0, math.inf, False, False, allow_inf=True),
              "B": _real("B", B, -1.0, 1.0, False, False), "K": _real("K", K, 0.0, 1.0, True, False)}
    try:
        arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (*values.values(), *chi)))
    except ValueError:
        raise ValueError("epsilon, concentration, mu, B, K, dissipation_factor, spin_velocity_correlation, "
                         "spin_pair_correlation (and a g0 contact value) must broadcast together; got shapes "
                         + ", ".join(f"{k} {np.shape(v)}" for k, v in values.items())
                         + f", dissipation_factor {np.shape(chi[-3])}, spin_velocity_correlation {np.shape(chi[-2])}"
                         + f", spin_pair_correlation {np.shape(chi[-1])}"
                         + (f", g0 {np.shape(chi[0])}" if len(chi) > 3 else "")) from None
    e, C, m, b, k = arrays[:5]
    lossless = (e == 1) & loses_no_energy_at_one(m, b)
    if lossless.any():
        idx = tuple(int(i) for i in np.argwhere(lossless)[0]) if lossless.ndim else ()
        raise ValueError("epsilon = 1 with mu = 0, B = 1 or B = -1 at mu = inf loses no energy: simple shear has "
                         f"no steady state (epsilon must be < 1 there){f'; at index {idx}' if idx else ''}")
    return e, C, m, b, k


def evaluate(epsilon, concentration, *, closure: str = "gaussian", g0="henderson", mu=math.inf, B=0.0,
             K=0.5, dissipation_factor=1.0, spin_velocity_correlation=0.0,
             spin_pair_correlation=0.0) -> KineticResult:
    """The kinetic model at restitution ``epsilon`` and area concentration (roughdisks.evaluate
    with model="kinetic"; the same input rules).

    epsilon in [0, 1]; concentration in (0, pi/(2 sqrt 3)) (chi of either g0 is finite there);
    mu in [0, inf], B in [-1, 1], K in (0, 1] (Walton's law, as model="exact"); epsilon = 1
    with a contact that loses no energy (mu = 0, B = 1, or B = -1 with mu = inf) has no
    steady state and is refused.  closure: "gaussian" (the anisotropic Gaussian).
    g0: "henderson" or "shy" (:func:`g0`), or the contact value chi itself, a number or an
    array in [1, CHI_MAX] broadcasting with the rest -- for example the pair distribution at
    contact measured in a simulation of the flow (no table then: each point is solved).
    dissipation_factor in (0, DISSIPATION_MAX]: the collisional energy loss's factor against
    Enskog's uncorrelated pairs -- a measured velocity correlation, an input (1: Enskog; other
    values are solved without a table).
    spin_velocity_correlation in (-1, 1): the correlation, at contact, of a pair's spin
    fluctuations (xi_1 + xi_2)/2 with its tangential relative velocity, given the normal
    one -- the spins of colliding neighbours in a dense flow, a measured input (0: the
    standard closure's independent spins; other values are solved without a table).
    spin_pair_correlation in (-1, 1]: the correlation, at contact, of the two partners' spin
    fluctuations xi_1, xi_2 -- neighbours that spin against each other, like meshing gears,
    in a dense flow; a measured input (0: molecular chaos).  Collisions see the spins only
    through the pair's mean eta = (xi_1 + xi_2)/2, of variance w'^2 (1 + r)/2, and never
    change xi_1 - xi_2, so the balances fix w'^2 (1 + r): w_prime and Tr_over_Tt are
    those of r = 0 over sqrt(1 + r) and (1 + r), every other output is unchanged (a table
    still serves).
    Arrays broadcast like a numpy ufunc.
    """
    if (type(epsilon) is float and type(concentration) is float and type(mu) is float and type(B) is float
            and type(K) is float and closure == "gaussian" and isinstance(g0, str) and dissipation_factor == 1
            and spin_velocity_correlation == 0
            and 0 <= epsilon <= 1
            and 0 < concentration <= C_TABLE and 0 <= mu and -1 <= B <= 1 and 0 < K <= 1):  # one point, in range: a table if the law has one
        tab = None if loses_no_energy_at_one(mu, B) else kt.table(mu, B, K, g0, make=False)
        if tab is not None and type(spin_pair_correlation) in (float, int) and -1 < spin_pair_correlation <= 1:
            out = _partnered(tab.values(epsilon, concentration), spin_pair_correlation)
            return KineticResult(*(np.float64(out.get(name, math.nan)) for name in OUTPUTS))
    e, C, m, b, k = _checked(epsilon, concentration, closure, g0, mu, B, K, dissipation_factor,
                             spin_velocity_correlation, spin_pair_correlation)
    if not isinstance(g0, str):
        g0 = np.broadcast_to(np.asarray(g0, dtype=float), e.shape)
    f, rho, r = (np.broadcast_to(np.asarray(v, dtype=float), e.shape)
                 for v in (dissipation_factor, spin_velocity_correlation, spin_pair_correlation))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        out = _partnered(_tabled_or_solved(e, C, m, b, k, g0, f, rho), r)
    shape = e.shape
    return KineticResult(**{name: (np.float64(v) if shape == () else np.asarray(v, dtype=float).reshape(shape))
                            for name, v in out.items()})


def _partnered(out: dict, r) -> dict:
    """The outputs for partners' spins correlated r at contact, from those of uncorrelated ones
    (:func:`evaluate`'s spin_pair_correlation): the balances fix the pair's spin variance
    w'^2 (1 + r) / 2, so w'^2 and Tr/Tt are those of r = 0 over 1 + r; NaN r gives NaN."""
    if np.all(r == 0):
        return out
    unknown = np.where(np.isnan(r), np.nan, 1.0)  # NaN r: every output NaN, as for any NaN input
    return {name: out[name] * unknown / {"w_prime": np.sqrt(1 + r), "Tr_over_Tt": 1 + r}.get(name, 1.0)
            for name in OUTPUTS}


#: the step of the central differences where no table serves (relative to the point)
DIFFERENCE_STEP = 1e-5


def derivatives(epsilon, concentration, *, mu=math.inf, B=0.0, K=0.5, g0: str = "henderson",
                closure: str = "gaussian") -> dict:
    """dT21*/dC, dT22*/dC, dT21*/deps, dT22*/deps of the collisional stresses (the names of
    roughdisks.api.Derivatives): from the law's table (built at the first call at a law),
    differentiated term by term; where no table serves (C > C_TABLE, a law that loses no
    energy at epsilon = 1) by central differences of the solved balances, step
    DIFFERENCE_STEP.  mu, B, K must be one law (numbers)."""
    if not isinstance(g0, str):
        raise ValueError(f"g0 must be {' or '.join(map(repr, G0))} for the kinetic model's derivatives (a given "
                         "contact value has no dependence on C to differentiate)")
    for name, value in (("mu", mu), ("B", B), ("K", K)):
        if np.ndim(value):
            raise ValueError(f"{name} must be one number for the kinetic model's derivatives; got shape "
                             f"{np.shape(value)}")
    e, C, _, _, _ = _checked(epsilon, concentration, closure, g0, mu, B, K)
    shape, e, C = e.shape, e.ravel(), C.ravel()
    mu, B, K = float(mu), float(B), float(K)
    tab = None if loses_no_energy_at_one(mu, B) else kt.table(mu, B, K, g0, make=True, solve=kinetic_outputs)
    inside = (C <= C_TABLE) if tab is not None else np.zeros(e.shape, bool)
    out = {f"d{n}_d{x}": np.full(e.shape, np.nan) for n in ("T21_star", "T22_star")
           for x in ("concentration", "epsilon")}
    if inside.any():
        for (n, x), v in kt.derivatives(tab, e[inside], C[inside]).items():
            out[f"d{n}_d{x}"][inside] = v
    rest = ~inside & ~np.isnan(e) & ~np.isnan(C)
    if rest.any():
        er, Cr = e[rest], C[rest]
        e_lo, e_hi = np.maximum(er - DIFFERENCE_STEP, 0), np.minimum(er + DIFFERENCE_STEP, 1)
        C_lo, C_hi = Cr * (1 - DIFFERENCE_STEP), Cr * (1 + DIFFERENCE_STEP)
        # the four perturbed sets in one solve: C below, C above, eps below, eps above
        solved = kinetic_outputs(np.concatenate([er, er, e_lo, e_hi]), np.concatenate([C_lo, C_hi, Cr, Cr]),
                                 mu, B, K, g0)
        for n in ("T21_star", "T22_star"):
            c_lo, c_hi, x_lo, x_hi = np.split(solved[n], 4)
            out[f"d{n}_dconcentration"][rest] = (c_hi - c_lo) / (C_hi - C_lo)
            out[f"d{n}_depsilon"][rest] = (x_hi - x_lo) / (e_hi - e_lo)
    return {k: (np.float64(v[0]) if shape == () else v.reshape(shape)) for k, v in out.items()}
