"""The kinetic model as a rheology for solvers: the stress of a field of rough disks
(ice floes, grains) for any homogeneous 2-D velocity gradient, in SI units.

At each cell the velocity fluctuations are the kinetic model's anisotropic
Gaussian (roughdisks.kinetic), their second moment in local balance with the
deformation at that instant: production -(L M + M L^T) by the mean velocity
gradient L, plus an optional isotropic supply of fluctuation energy q (W/kg, for
example wave forcing in a marginal ice zone), against Enskog's collisional source
with the engine's contact law.  Simple shear u = (gamma y, 0) is L = [[0, gamma],
[0, 0]], and there the stress is the kinetic model's: sigma_xy = T21_star_total,
sigma_xx = -T11_star_total, sigma_yy = -T22_star_total, times rho h C D^2 gamma^2.

Homogeneity: without a supply sigma(lambda L) = lambda^2 sigma(L) (the balance
has no time scale of its own), so each cell is solved in units of its rate scale
s = |L| + (q / D^2)^(1/3) (|L| the Frobenius norm) and scaled back.  A flow with
no compressive direction (the symmetric part of L has no negative eigenvalue:
pure expansion, rigid rotation, L = 0) and no supply makes no collisions that
heat the disks: its steady state is at rest, with zero stress.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from . import kinetic, rheology_table
from .api import _filled, _out_arrays
from .checks import _as_float_array, _real

#: a compression below this fraction of the rate scale counts as none (its stress is smaller
#: than ~1e-18 of the scale's: the eigenvalue of a rotated uniaxial extension rounds to -1e-17)
NO_COMPRESSION = 1e-12
#: a cell whose compression is below this fraction of the rate scale and whose balances have no
#: root the quadrature resolves (the approach is confined to a cone narrower than the contact
#: angle rule's spacing) is taken as at rest, with a RuntimeWarning; above it, a RuntimeError
WEAK_COMPRESSION = 1e-2


@dataclass(frozen=True)
class Rheology:
    """The stress and state of the fluctuations for velocity gradients L (SI units; numpy
    float64 arrays of the broadcast shape, ``stress`` with two trailing axes of 2).

    stress           vertically integrated Cauchy stress sigma_ij, N/m, tension positive
    pressure         p = n T (1 + (1 + epsilon) C chi), N/m: the pressure of the isotropic
                     Maxwellian at the solved temperature (kinetic + collisional)
    shear_viscosity  eta = sigma : D' / (2 D' : D'), N s/m (D' the deviatoric strain rate;
                     NaN where D' = 0)
    bulk_viscosity   zeta = (tr(sigma) / 2 + p) / tr(D), N s/m (NaN where tr(D) = 0), so that
                     sigma = -p I + zeta tr(D) I + 2 eta D' + R, R what a viscous-plastic form
                     drops: the normal-stress difference sigma' - 2 eta D' and, where tr(D) = 0,
                     the isotropic -tr(sigma)/2 - p (p is not the mean normal stress there)
    fluctuation_velocity  v', m/s, v'^2 = <|v - u|^2>
    temperature      the granular temperature per unit mass, v'^2 / 2, m^2/s^2
    spin_fluctuation w', rad/s, the standard deviation of the floes' spin (NaN where
                     collisions exert no torque)
    mean_spin        Omega, rad/s (the flow's rotation rate (L_yx - L_xy)/2 where at rest)
    collision_rate   collisions per floe per second
    """

    stress: np.ndarray
    pressure: np.ndarray
    shear_viscosity: np.ndarray
    bulk_viscosity: np.ndarray
    fluctuation_velocity: np.ndarray
    temperature: np.ndarray
    spin_fluctuation: np.ndarray
    mean_spin: np.ndarray
    collision_rate: np.ndarray


def _gradient(L) -> np.ndarray:
    arr = _as_float_array("L", L)
    if arr.ndim < 2 or arr.shape[-2:] != (2, 2):
        raise ValueError(f"L must be a velocity gradient of shape (..., 2, 2), L[..., i, j] = du_i/dx_j in 1/s; "
                         f"got shape {arr.shape}")
    if not np.isfinite(arr).all():
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        raise ValueError(f"L must be finite (1/s); got {arr[bad]} at index {bad}")
    return arr


def _stress_parts(L, sigma, p):
    """(shear viscosity, bulk viscosity) as the projections of sigma on the deviatoric and the
    isotropic strain rate (sigma, L: (..., 2, 2); p the pressure)."""
    Dr = (L + np.swapaxes(L, -1, -2)) / 2
    div = Dr[..., 0, 0] + Dr[..., 1, 1]
    dev = Dr - div[..., None, None] / 2 * np.eye(2)
    dd = (dev * dev).sum(axis=(-2, -1))
    with np.errstate(invalid="ignore", divide="ignore"):
        eta = np.where(dd > 0, (sigma * dev).sum(axis=(-2, -1)) / (2 * dd), np.nan)
        zeta = np.where(div != 0, ((sigma[..., 0, 0] + sigma[..., 1, 1]) / 2 + p) / div, np.nan)
    return eta, zeta


#: further first guesses (temperature relative to kinetic._start's, spin variance / temperature),
#: tried in this order where the first solve does not converge: weakly compressive cells are far
#: colder than their rate scale says, their spins hotter than their velocities
STARTS = tuple((f, r) for f in (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-10) for r in (10.0, 100.0))
#: a root hotter than this multiple of kinetic._start's temperature is not taken: the scaled
#: balances have false roots as T and W/T go to infinity
HOTTEST = 1e3


def _solved(e, C, m, b, k, g0, Lh, qh):
    """kinetic.solve at each cell (Lh: (n, 2, 2) in units of the rate scale, qh the scaled
    supply); where that does not converge, again from each of STARTS in turn until it does.
    Weakly compressive cells against a strong expansion can have more than one steady state:
    the root returned is the first these starts reach (documented in docs/rheology.md)."""
    def run(j, z0=None):
        return kinetic.solve(e[j], C[j], m[j], b[j], k[j], g0, L=(Lh[j, 0, 0], Lh[j, 0, 1], Lh[j, 1, 0], Lh[j, 1, 1]),
                             source=qh[j], z0=z0)

    def accepted(st, norm, hot):
        return (norm < kinetic.CONVERGED) & ((st[0] + st[2]) / 2 < HOTTEST * hot)

    every = np.arange(len(e))
    state, I, nchi, norm = run(every)
    chi = nchi * np.pi / (4 * C)
    first = kinetic._start(nchi, C, chi, e, b, k, tuple(Lh[:, i, j] for i in (0, 1) for j in (0, 1)), qh)
    hot = np.exp(first[0])
    good = accepted(state, norm, hot)
    for factor, ratio in STARTS:
        j = np.nonzero(~good)[0]
        if not len(j):
            break
        z0 = np.stack([first[0, j] + np.log(factor), np.zeros(len(j)), np.zeros(len(j)),
                       np.full(len(j), np.log(ratio)), first[4, j]])
        st, Ij, _, nj = run(j, z0)
        ok = accepted(st, nj, hot[j])
        for v, new in zip(state, st):
            v[j[ok]] = new[ok]
        for name, v in I.items():
            v[j[ok]] = Ij[name][ok]
        norm[j[ok]], good[j[ok]] = nj[ok], True
    norm[~good] = np.inf
    return state, I, nchi, norm


def rheology(L, concentration, *, epsilon, diameter, thickness, density=917.0, mu=math.inf, B=0.0, K=0.5,
             model: str = "kinetic", closure: str = "gaussian", g0: str = "henderson",
             fluctuation_source=0.0, table: bool = False, out=None) -> Rheology:
    """The stress of a field of rough disks for the velocity gradient ``L`` (SI units).

    L                 velocity gradient L[..., i, j] = du_i/dx_j, 1/s, shape (..., 2, 2): any
                      2-D flow (shear, divergence, vorticity)
    concentration     area fraction C of the disks (sea ice: A), in (0, pi/(2 sqrt 3))
    epsilon           normal restitution, [0, 1]
    diameter          disk (floe) diameter D, m, > 0
    thickness         disk thickness h, m, > 0
    density           disk density rho, kg/m^3, > 0 (917: sea ice)
    mu, B, K          the contact law (Walton's friction mu in [0, inf], tangential restitution
                      B in [-1, 1], K = 4 I / (m D^2) in (0, 1]; as model="kinetic")
    model, closure, g0  "kinetic", "gaussian", "henderson" or "shy" (roughdisks.evaluate)
    fluctuation_source  supply of fluctuation energy q, W/kg (m^2/s^3), >= 0, isotropic in
                      the plane: at L = 0 the stress is then the pressure of its temperature
    table             False (default): every cell is a direct solve of the kinetic model's
                      balances; True: cells the law's table serves come from it (below), for
                      speed, at the accuracy docs/rheology.md states (about 2 % of the
                      stress at worst, 2.5e-4 median)
    out               None, or the caller's arrays for every output (a Rheology or a mapping
                      of its field names to float64 arrays: stress of shape (..., 2, 2), the
                      rest of the broadcast shape), checked first and filled (np.copyto;
                      roughdisks.evaluate's out= rules); the returned Rheology holds them

    Every argument but L broadcasts against L's leading axes (L.shape[:-2]).  Returns a
    :class:`Rheology`.  With table=True, without a source, at one law (epsilon, mu, B, K) for
    every compressing cell, cells with C <= 0.85 compressing by at least
    rheology_table.COMPRESSION_MIN of their rate scale come from the law's table (built by
    the first call with at least rheology_table.TABLE_MIN such cells, kept on disk;
    docs/rheology.md states its accuracy); every other cell is a direct solve of the kinetic
    model's balances.
    """
    if not isinstance(table, bool):
        raise ValueError(f"table must be True or False; got {table!r}")
    if (table and out is None and model == "kinetic" and closure == "gaussian" and isinstance(g0, str)
            and all(type(v) is float for v in (concentration, epsilon, diameter, thickness, density, mu, B, K,
                                               fluctuation_source)) and fluctuation_source == 0
            and isinstance(L, (list, tuple, np.ndarray)) and np.shape(L) == (2, 2)):  # one cell: a table if it serves
        cell = rheology_table.one_cell(L, concentration, epsilon, diameter, thickness, density, mu, B, K, g0)
        if cell is not None:
            return Rheology(**cell)
    if model != "kinetic":
        raise ValueError(f"model must be 'kinetic' (the rheology is the kinetic model's); got {model!r}")
    L = _gradient(L)
    given = {"diameter": _real("diameter", diameter, 0.0, math.inf, True, True),
             "thickness": _real("thickness", thickness, 0.0, math.inf, True, True),
             "density": _real("density", density, 0.0, math.inf, True, True),
             "fluctuation_source": _real("fluctuation_source", fluctuation_source, 0.0, math.inf, False, True)}
    e, C, m, b, k = kinetic._checked(epsilon, concentration, closure, g0, mu, B, K)
    try:
        shape = np.broadcast_shapes(L.shape[:-2], e.shape, *(np.shape(v) for v in given.values()))
    except ValueError:
        raise ValueError("L[..., 2, 2] and the other arguments must broadcast together; got L's leading shape "
                         f"{L.shape[:-2]}, the law's {e.shape}, "
                         + ", ".join(f"{n} {np.shape(v)}" for n, v in given.items())) from None
    arrays = None
    if out is not None:
        fields = tuple(Rheology.__dataclass_fields__)
        arrays = _out_arrays(out, fields, fields, {f: shape + (2, 2) if f == "stress" else shape for f in fields},
                             {"L": L, "concentration": concentration, "epsilon": epsilon, **given})
    flat = [np.broadcast_to(v, shape).ravel() for v in (e, C, m, b, k, *given.values())]
    e, C, m, b, k, D, h, rho, q = flat
    Lf = np.broadcast_to(L, shape + (2, 2)).reshape(-1, 2, 2)
    scale = np.sqrt((Lf * Lf).sum(axis=(1, 2))) + np.cbrt(q / D**2)
    sym_mean = (Lf[:, 0, 0] + Lf[:, 1, 1]) / 2
    sym_lowest = sym_mean - np.hypot((Lf[:, 0, 0] - Lf[:, 1, 1]) / 2, (Lf[:, 0, 1] + Lf[:, 1, 0]) / 2)
    unknown = np.isnan(np.stack(flat)).any(axis=0)  # NaN inputs give NaN outputs, silently
    warm = ((q > 0) | (sym_lowest < -NO_COMPRESSION * scale)) & ~unknown
    n = len(e)
    P = np.zeros((n, 2, 2))
    trM, W, Omega = np.zeros(n), np.zeros(n), (Lf[:, 1, 0] - Lf[:, 0, 1]) / 2
    rate, chi = np.zeros(n), np.ones(n)
    tabled = rheology_table.cells(Lf, C, q, warm, e, m, b, k, g0, rheology) if table else None
    direct = warm
    if tabled is not None:
        inside, Pt, trMt, Wt, Omt, ratet = tabled
        direct = warm & ~inside
        P[inside], trM[inside] = Pt[inside] * D[inside, None, None] ** 2, trMt[inside] * D[inside] ** 2
        W[inside], Omega[inside], rate[inside] = Wt[inside], Omt[inside], ratet[inside]
        chi[inside] = kinetic.g0(C[inside], g0)
    if direct.any():
        i, s = np.nonzero(direct)[0], scale[direct]
        Lh = Lf[i] / s[:, None, None]
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            (Mxx, Mxy, Myy, Wh, Om), I, nchi, norm = _solved(e[i], C[i], m[i], b[i], k[i], g0, Lh,
                                                             q[i] / (D[i] ** 2 * s**3))
        failed = ~(norm < kinetic.CONVERGED)
        weak = failed & (sym_lowest[i] > -WEAK_COMPRESSION * s)
        if weak.any():
            warnings.warn(f"{int(weak.sum())} of {n} cells compress by less than {WEAK_COMPRESSION:g} of their "
                          "rate scale against an expansion and have no steady state the contact-angle rule "
                          "resolves: taken as at rest (zero stress)", RuntimeWarning, stacklevel=2)
            warm[i[weak]], failed = False, failed & ~weak
        if failed.any():
            j = i[np.argmax(failed)]
            raise RuntimeError(f"the kinetic model's balances did not converge for L = {Lf[j].tolist()} 1/s at "
                               f"epsilon={e[j]}, C={C[j]}, mu={m[j]}, B={b[j]}, K={k[j]}")
        Pxy = Mxy - nchi * (I["Pxy"] + I["Pyx"]) / 2  # equal at the torque balance's root
        Ph = np.stack([np.stack([Mxx - nchi * I["Pxx"], Pxy], -1), np.stack([Pxy, Myy - nchi * I["Pyy"]], -1)], -2)
        Ph[~warm[i]], Mxx[~warm[i]], Myy[~warm[i]], Wh[~warm[i]], I["rate"][~warm[i]] = 0, 0, 0, 0, 0
        Om[~warm[i]] = Omega[i][~warm[i]] / s[~warm[i]]
        P[i] = Ph * (D[i] * s)[:, None, None] ** 2
        trM[i] = (Mxx + Myy) * (D[i] * s) ** 2
        W[i], Omega[i] = Wh * s**2, Om * s
        rate[i], chi[i] = 2 * nchi * I["rate"] * s, nchi * np.pi / (4 * C[i])
    areal = rho * h * C  # kg/m^2
    sigma = -areal[:, None, None] * P
    p = areal * trM / 2 * (1 + (1 + e) * C * chi)
    eta, zeta = _stress_parts(Lf, sigma, p)
    torque = kinetic.exerts_torque(m, b)
    sigma[unknown], p[unknown], eta[unknown], zeta[unknown], trM[unknown] = np.nan, np.nan, np.nan, np.nan, np.nan
    W[unknown], Omega[unknown], rate[unknown] = np.nan, np.nan, np.nan
    result = {"stress": sigma.reshape(shape + (2, 2)), "pressure": p, "shear_viscosity": eta,
              "bulk_viscosity": zeta, "fluctuation_velocity": np.sqrt(trM), "temperature": trM / 2,
              "spin_fluctuation": np.where(torque, np.sqrt(W), np.nan),
              "mean_spin": np.where(torque | ~warm, Omega, np.nan), "collision_rate": rate}
    result = {name: (v if name == "stress" else v.reshape(shape)) for name, v in result.items()}
    if arrays is not None:
        result = _filled(arrays, result)
    return Rheology(**result)
