"""The dense-gas kinetic theory of rough disks: Enskog's collision integrals for
a homogeneous flow (simple shear, or any 2-D velocity gradient L) with an
anisotropic Gaussian (Jenkins & Richman 1988, for smooth disks in simple shear;
here with spins and Walton's contact law).

Units D = m = 1 and the mean flow's rate scale 1 (gamma in simple shear).
Disk 1 at x, disk 2 at x + k, k = (c_phi, s_phi) the contact vector,
t = (-s_phi, c_phi).  A homogeneous mean flow u = L x (L_ij = du_i/dx_j; simple
shear u = (y, 0) is Lxy = 1, the rest 0) makes the relative velocity
g = c1 - c2 = G - L k, G = C1 - C2 the difference of the peculiar velocities, a
centred Gaussian of covariance 2 M (M the second moment of one disk's velocity
fluctuation).  Spins omega = Omega + xi, xi ~ N(0, W)
independent of the velocities; xi_1 = eta - delta, xi_2 = eta + delta with eta,
delta independent N(0, W/2).  A pair approaches when the normal velocity
g_n = g.k > 0; the contact slips with u_t = g.t + (omega_1 + omega_2)/2
= g_t + Omega + eta.

Pipeline (one function per idea):

1. :func:`collision_change` -- the engine's A1a-f (sticking, slip after = B
   slip before) or Coulomb sliding, solved (:mod:`.collision`), as the velocity
   change of disk 1 and the spin changes in the (k, t) frame.
2. :func:`integrands` -- what one collision changes: the pair's second moment
   G_i D_j + D_i G_j + 2 D_i D_j (the peculiar velocities' change, D = the
   velocity change of disk 1), the collisional stress k_i D_j, the spin
   fluctuation energy, the torque and the energy lost, each times the flux
   weight g_n.
3. :func:`conditioned` -- averaged over delta (Gaussian moments) and over eta
   given (g_n, u_t) (a conditional Gaussian: mean beta_n (g_n - m_n) +
   beta_u (u_t - m_u), variance tau2), leaving polynomials in g_n, u_t.
4. :func:`wedge_averages` -- linear in the moments N_pq = E[g_n^p u_t^q] of
   the Gaussian (g_n, u_t) over the sticking wedge |u_t| <= kappa g_n and the
   two sliding wedges: those, the contact-angle quadrature and the solve of
   the balances are numerics at run time (:mod:`roughdisks.kinetic`).
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict, dataclass

import sympy as sp

from .codegen import REGENERATE, _Printer
from .collision import solve_collision, solve_sliding_collision
from .friction import _function, contact_function
from .inputs import code_hash
from .maxwell_walton import gaussian_moment
from .steps import Pipeline, Step
from .symbols import (
    B, D, K, V_AN, V_AN_s, V_AP, V_AP_s, V_BN, V_BP, epsilon, mu, omega_A, omega_A_s, omega_B, omega_B_s,
    slip_sign,
)

c_phi, s_phi = sp.symbols("c_phi s_phi", real=True)  # contact vector k = (cos phi, sin phi)
g_n, g_t, u_t = sp.symbols("g_n g_t u_t", real=True)  # normal velocity, tangential velocity, contact slip
eta, delta = sp.symbols("eta delta", real=True)  # (xi_1 + xi_2)/2, (xi_2 - xi_1)/2
Omega, W = sp.symbols("Omega W", real=True)  # mean spin, spin variance (units gamma, gamma^2)
m_n, m_u = sp.symbols("m_n m_u", real=True)  # means of g_n and u_t
beta_n, beta_u, tau2 = sp.symbols("beta_n beta_u tau2", real=True)  # eta given (g_n, u_t)
Mxx, Mxy, Myy = sp.symbols("Mxx Mxy Myy", real=True)  # second moment of one disk, units (D gamma)^2
Lxx, Lxy, Lyx, Lyy = sp.symbols("Lxx Lxy Lyx Lyy", real=True)  # the mean velocity gradient, units gamma
rho_spin = sp.Symbol("rho_spin", real=True)  # the spin-velocity correlation of a pair at contact, in (-1, 1)
L_MATRIX = sp.Matrix([[Lxx, Lxy], [Lyx, Lyy]])

#: moments (p, q) of g_n^p u_t^q an integrand needs: degree <= 3, times the flux weight g_n
MONOMIALS = tuple((p, q) for p in range(1, 4) for q in range(4) if p + q <= 3)
#: the quantities of one collision (see :func:`integrands`)
QUANTITIES = ("rate", "Qxx", "Qxy", "Qyy", "Pxx", "Pxy", "Pyx", "Pyy", "spin", "torque", "loss")
#: the arguments of the generated gaussian() and averages(), in order (Python, C and Fortran)
GAUSSIAN_ARGS = ("c_phi", "s_phi", "Mxx", "Mxy", "Myy", "W", "Omega", "Lxx", "Lxy", "Lyx", "Lyy", "rho_spin")
AVERAGES_ARGS = ("N_stick", "N_slide", "N_signed", "c_phi", "s_phi", "m_n", "m_u", "beta_n", "beta_u", "tau2",
                 "W", "Omega", "epsilon", "mu", "K", "B", "Lxx", "Lxy", "Lyx", "Lyy")


@dataclass(frozen=True)
class KineticConfig:
    """Choices of the kinetic model's run-time module.

    angle_nodes: trapezoidal nodes on the contact angle phi in [0, pi) (the
        integrands are smooth and pi-periodic: geometric convergence).
    wedge_nodes: Gauss-Legendre nodes on each sticking or sliding wedge of the
        (g_n, u_t) plane, in the polar angle about the origin.
    """

    name: str = "kinetic"
    angle_nodes: int = 48
    wedge_nodes: int = 32

    def key(self) -> str:
        return ";".join(f"{k}={v}" for k, v in sorted(asdict(self).items()))


KINETIC = KineticConfig()


def collision_change(sliding: bool) -> dict[str, sp.Expr]:
    """Velocity change of disk 1 along k and t and the spin changes of both disks
    (A2a-f, or A1a-e with Coulomb sliding of slip sign s_g), disk 2 at rest before
    contact (a Galilean frame): V_AN = g_n, V_AP = g_t, D = 1."""
    sol = solve_sliding_collision() if sliding else solve_collision()
    at = {V_BN: 0, V_BP: 0, V_AN: g_n, V_AP: g_t, D: 1,
          omega_A: Omega + eta - delta, omega_B: Omega + eta + delta}
    return {"dn": sp.expand(sol[V_AN_s].subs(at) - g_n), "dt": sp.expand(sol[V_AP_s].subs(at) - g_t),
            "dw1": sp.expand(sol[omega_A_s].subs(at) - at[omega_A]),
            "dw2": sp.expand(sol[omega_B_s].subs(at) - at[omega_B])}


def integrands(sliding: bool) -> dict[str, sp.Expr]:
    """Quantity -> its change in one collision times the flux weight g_n.

    rate: 1.  Qij: G_i D_j + D_i G_j + 2 D_i D_j, the change of C1_i C1_j + C2_i C2_j
    (D = the velocity change of disk 1, -D that of disk 2; G = g + L k).
    Pij: k_i D_j (the collisional stress, -n^2 chi D^2 / 2 integrated over k).
    spin: the change of xi_1^2 + xi_2^2.  torque: of omega_1 + omega_2.
    loss: the energy lost per unit mass, -(g.D + |D|^2) - K/8 (change of omega_1^2 + omega_2^2).
    """
    ch = collision_change(sliding)
    k, t = (c_phi, s_phi), (-s_phi, c_phi)
    dv = [ch["dn"] * k[i] + ch["dt"] * t[i] for i in range(2)]
    g = [g_n * k[i] + g_t * t[i] for i in range(2)]
    Lk = L_MATRIX * sp.Matrix(k)
    G = [g[0] + Lk[0], g[1] + Lk[1]]
    xi1, xi2 = eta - delta, eta + delta
    w1, w2 = Omega + xi1, Omega + xi2
    q = {"rate": sp.Integer(1)}
    for name, (i, j) in (("xx", (0, 0)), ("xy", (0, 1)), ("yy", (1, 1))):
        q["Q" + name] = G[i] * dv[j] + dv[i] * G[j] + 2 * dv[i] * dv[j]
    for name, (i, j) in (("xx", (0, 0)), ("xy", (0, 1)), ("yx", (1, 0)), ("yy", (1, 1))):
        q["P" + name] = k[i] * dv[j]
    q["spin"] = (xi1 + ch["dw1"]) ** 2 - xi1**2 + (xi2 + ch["dw2"]) ** 2 - xi2**2
    q["torque"] = ch["dw1"] + ch["dw2"]
    q["loss"] = -(g[0] * dv[0] + g[1] * dv[1] + dv[0] ** 2 + dv[1] ** 2) - K / 8 * (
        (w1 + ch["dw1"]) ** 2 - w1**2 + (w2 + ch["dw2"]) ** 2 - w2**2)
    return {name: sp.expand(g_n * e) for name, e in q.items()}


def _moments_in(expr: sp.Expr, x: sp.Symbol, moment) -> sp.Expr:
    """expr with every power x^k replaced by moment(k)."""
    return sp.expand(sum(c * moment(kk) for (kk,), c in sp.Poly(sp.expand(expr), x).terms()))


def conditioned(expr: sp.Expr) -> sp.Expr:
    """The average over delta ~ N(0, W/2) and over eta given (g_n, u_t) (g_t = u_t - Omega - eta):
    a polynomial in g_n, u_t (and the slip sign)."""
    e = _moments_in(expr, delta, lambda kk: gaussian_moment(kk, 0, W / 2))
    e = sp.expand(e.subs(g_t, u_t - Omega - eta))
    e = _moments_in(e, eta, lambda kk: gaussian_moment(kk, beta_n * (g_n - m_n) + beta_u * (u_t - m_u), tau2))
    if e.has(eta, delta, g_t):
        raise RuntimeError("integrand not reduced to g_n and u_t")
    return e


def moment_symbols(region: str) -> dict[tuple[int, int], sp.Symbol]:
    """N<p><q>_<region>: E[g_n^p u_t^q] over one region of the (g_n, u_t) plane (density included)."""
    return {(p, q): sp.Symbol(f"N{p}{q}_{region}", real=True) for p, q in MONOMIALS}


def wedge_averages() -> dict[str, sp.Expr]:
    """Quantity -> its average over the approaching pairs at one contact angle, linear in the
    wedge moments: N_stick over |u_t| <= kappa g_n, N_slide and N_signed over the sliding
    wedges (unsigned and times their slip sign).  Through the derivation's step cache
    (:mod:`.steps`, step ``kinetic_averages``): derived once per source."""
    cached = pipeline().get(STEP.name)
    if isinstance(cached, dict) and list(cached) == list(QUANTITIES) and all(
            isinstance(e, sp.Expr) for e in cached.values()):
        return cached
    return derive_wedge_averages()  # (an entry of another shape: not these averages)


def cache_symbols() -> tuple:
    """The symbols of :func:`wedge_averages` besides :mod:`.symbols`' (those its cache entry
    may name): this module's and the wedge moments."""
    found = [*globals().values(),
             *(s for region in ("stick", "slide", "signed") for s in moment_symbols(region).values())]
    return tuple(s for s in found if isinstance(s, sp.Symbol))


def pipeline() -> Pipeline:
    """The step cache's pipeline of :data:`STEP`."""
    return Pipeline(KINETIC, steps={STEP.name: STEP})


def derive_wedge_averages() -> dict[str, sp.Expr]:
    """:func:`wedge_averages` derived (the step cache's computation, :data:`STEP`)."""
    stick, slide, signed = (moment_symbols(r) for r in ("stick", "slide", "signed"))
    st, sl = integrands(False), integrands(True)
    out = {}
    for name in QUANTITIES:
        total = sp.Integer(0)
        for (p, q), coeff in sp.Poly(conditioned(st[name]), g_n, u_t).terms():
            total += coeff * stick[(p, q)]
        for (p, q, s), coeff in sp.Poly(conditioned(sl[name]), g_n, u_t, slip_sign).terms():
            total += coeff * (signed if s % 2 else slide)[(p, q)]
        out[name] = total
    return out


#: :func:`wedge_averages` as a step of the derivation's cache (no configuration field:
#: KineticConfig's choices are the run time's quadratures)
STEP = Step("kinetic_averages", (), (), lambda cfg: derive_wedge_averages(),
            "Enskog's collision integrals at one contact angle, linear in the wedge moments", cache_symbols)


def gaussian_parameters() -> dict[str, sp.Expr]:
    """The Gaussian of (g_n, u_t, eta) at one contact angle from M, W, Omega, L and rho_spin:
    the means m_n = -k.L k and m_u = -t.L k + Omega (the mean flow's difference -L k across
    the pair; in simple shear -k_x k_y and k_y^2 + Omega), the covariance of (G_n, G_t)
    S = 2 (k, t)^T M (k, t), and eta's covariance with the pair's tangential velocity
    c = rho_spin sqrt(W/2 (S_tt - S_nt^2 / S_nn)): rho_spin is the correlation of eta with G_t
    given G_n (the standard closure: 0, spins independent of the velocities; for |rho_spin| < 1
    the covariance of (G_n, G_t, eta) is positive definite at every angle; for an isotropic M,
    S_nt = 0 and it is the plain correlation of eta with G_t).  Then u_t = G_t - t.L k + Omega
    + eta has variance S_tt + W/2 + 2c, covariance S_nt with g_n, and eta's conditional law
    given (g_n, u_t): beta = Sigma^-1 cov(eta, (g_n, u_t)), cov = (0, W/2 + c), tau2 = W/2 - beta . cov."""
    k, t = sp.Matrix([c_phi, s_phi]), sp.Matrix([-s_phi, c_phi])
    M = sp.Matrix([[Mxx, Mxy], [Mxy, Myy]])
    S_nn, S_nt, S_tt = (sp.expand(2 * (a.T * M * b)[0]) for a, b in ((k, k), (k, t), (t, t)))
    det_S = 4 * (Mxx * Myy - Mxy**2)  # S_nn S_tt - S_nt^2: (k, t) is a rotation
    c = rho_spin * sp.sqrt(W / 2 * det_S / S_nn)  # S_tt - S_nt^2 / S_nn = det S / S_nn
    v = W / 2 + c  # cov(eta, u_t)
    det = det_S + S_nn * (W / 2 + 2 * c)  # of Sigma: S_nn (S_tt + W/2 + 2c) - S_nt^2
    Lk = L_MATRIX * k
    # tau2 = W/2 - S_nn v^2 / det, written without its cancellation: (W/2) (1 - rho^2) det S / det
    return {"m_n": sp.expand(-(k.T * Lk)[0]), "m_u": sp.expand(-(t.T * Lk)[0]) + Omega, "S_nn": S_nn, "S_nu": S_nt,
            "S_uu": S_tt + W / 2 + 2 * c, "beta_n": -S_nt * v / det, "beta_u": S_nn * v / det,
            "tau2": W / 2 * (1 - rho_spin**2) * det_S / det}


def inputs_hash(config: KineticConfig = KINETIC) -> str:
    """sha256 of the derivation's modules as code (:func:`.inputs.code_hash`) and the choices."""
    return hashlib.sha256(f"{code_hash()}\n{config.key()}".encode()).hexdigest()


def render(config: KineticConfig = KINETIC) -> str:
    """The text of ``generated/kinetic.py``."""
    printer = _Printer()
    params = gaussian_parameters()
    unpack = [f"{', '.join(str(s) for s in moment_symbols(r).values())} = N_{r}"
              for r in ("stick", "slide", "signed")]
    funcs = [
        contact_function(),
        _function("gaussian", ", ".join(GAUSSIAN_ARGS), [], params,
                  "The Gaussian of the approach at contact angle phi (k = (c_phi, s_phi)):\n"
                  "    means m_n, m_u of (g_n, u_t), their covariance S_nn, S_nu, S_uu, and the law of\n"
                  "    eta given them (mean beta_n (g_n - m_n) + beta_u (u_t - m_u), variance tau2).\n"
                  "    L: the mean velocity gradient (simple shear: Lxy = 1, the rest 0); rho_spin: the\n"
                  "    correlation of eta with the pair's tangential velocity G_t given G_n (0: independent).\n"
                  "    Units D = m = 1, rates in the flow's rate scale (gamma in simple shear)."),
        _function("averages", ", ".join(AVERAGES_ARGS), unpack, wedge_averages(),
                  "Each quantity of one collision times g_n, averaged over the approaching pairs at\n"
                  "    contact angle phi (derivation/kinetic.py, integrands): rate; Qij, the change of the\n"
                  "    pair's second moment; Pij = k_i D_j, the collisional stress; spin, the change of the\n"
                  "    spin fluctuations' squares; torque; loss, the energy lost per unit mass.\n"
                  "    N_stick: E[g_n^p u_t^q] over the sticking wedge; N_slide, N_signed: over the\n"
                  "    sliding wedges, unsigned and times their slip sign; L the mean velocity gradient.\n"
                  "    Units D = m = 1, rates in the flow's rate scale (gamma in simple shear)."),
    ]
    h = inputs_hash(config)
    return f'''\
# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  {REGENERATE}
# Model: {config.name} ({config.key()})
# SymPy {sp.__version__}; derivation inputs sha256: {h}
# ---------------------------------------------------------------------------
"""Enskog's collision integrals of rough disks for an anisotropic Gaussian in a homogeneous flow.

The averages at one contact angle as linear combinations of the moments of the
Gaussian (g_n, u_t) over the sticking and sliding wedges, the spin fluctuations
averaged out in closed form (derivation/kinetic.py); roughdisks.kinetic
computes the wedge moments, integrates over the contact angle and solves the
balances.
"""

import numpy

MODEL = {config.name!r}
CONFIG = {({k: str(val) for k, val in asdict(config).items()})!r}
SYMPY_VERSION = {sp.__version__!r}
INPUTS_SHA256 = {h!r}
MONOMIALS = {MONOMIALS!r}
QUANTITIES = {QUANTITIES!r}
#: trapezoidal nodes on the contact angle in [0, pi) (KineticConfig.angle_nodes)
ANGLE_NODES = {config.angle_nodes!r}
#: Gauss-Legendre nodes on each wedge (KineticConfig.wedge_nodes)
WEDGE_NODES = {config.wedge_nodes!r}


''' + "\n\n".join(funcs)
