"""Maxwellian fluctuations (the closure choice distribution="maxwellian") with the
report's contact law (A1a-f, g* = B g: mu = inf; K and B run-time inputs).

Each disk's translational fluctuation is a 2-D Gaussian with <|v|^2> = v'^2, so
the relative one, (u_N, u_P) along N and P, has independent N(0, v'^2)
components; each spin fluctuation is Gaussian with variance w'^2.  In units
v' = D = 1 (D gamma = 2 sqrt(2) R, Omega = -sqrt(2) R):

    V_AN = u_N - c,  c = D gamma sin(theta) cos(theta) = sqrt(2) R sin 2theta,
    V_AP = u_P + D gamma sin^2(theta).

A pair collides when V_AN > 0, i.e. u_N > c.  Every integrand is a polynomial in
u_N, u_P and the spin fluctuations (the collision map is linear), so the
average over the approaching pairs is closed form: u_N^k over the half-line
u_N > c gives the truncated Gaussian moments H_k(c) (:func:`half_moment`, erfc
and exp), u_P^j the full ones (0, 1, 0 for j = 1, 2, 3), and the spins, of
degree <= 2, their Gaussian moments -- which equal those of the report's +-w'
signs, so the spin distribution does not change anything here.  Only the
theta integral is left, done at run time (roughdisks.friction, Gauss-Legendre:
the integrand is analytic in theta).
"""

from __future__ import annotations

from functools import lru_cache
from itertools import product

import sympy as sp

from .codegen import _Printer
from .collision import solve_collision
from .config import ModelConfig
from .friction import _function, module_text
from .kinematics import mean_spin
from .symbols import D, R, V_AN, V_AP, V_BN, V_BP, gamma, omega_A, omega_B, sA, sB, w

u_N, u_P = sp.symbols("u_N u_P", real=True)
c = sp.Symbol("c", real=True)
s_theta, c_theta = sp.symbols("s_theta c_theta", real=True)
#: highest power of u_N any integrand holds (quadratic, times the flux weight)
DEGREE = 3


def half_moment(k: int) -> sp.Expr:
    """H_k(c) = int_c^inf u^k phi(u) du, phi the standard normal density:
    H_0 = erfc(c/sqrt 2)/2, H_1 = phi(c), H_k = c^(k-1) phi(c) + (k-1) H_(k-2)."""
    phi = sp.exp(-c**2 / 2) / sp.sqrt(2 * sp.pi)
    if k == 0:
        return sp.erfc(c / sp.sqrt(2)) / 2
    if k == 1:
        return phi
    return sp.expand(c ** (k - 1) * phi + (k - 1) * half_moment(k - 2))


@lru_cache(maxsize=None)
def post_state(kind: str) -> dict[str, sp.Expr]:
    """Pre- and post-collision state (A2a-f with B at rest), spins Omega + s w' when
    ``kind`` is not "mean"; theta trig as symbols, units v' = D = 1."""
    spin = mean_spin().subs(gamma, 2 * sp.sqrt(2) * R)
    dg = 2 * sp.sqrt(2) * R
    fluct = kind != "mean"
    pre = {"V_AN": u_N - dg * s_theta * c_theta, "V_AP": u_P + dg * s_theta**2,
           "omega_A": spin + (sA * w if fluct else 0), "omega_B": spin + (sB * w if fluct else 0), "Omega": spin}
    subs = {V_AN: pre["V_AN"], V_AP: pre["V_AP"], V_BN: 0, V_BP: 0, omega_A: pre["omega_A"],
            omega_B: pre["omega_B"], D: 1}
    post = {str(u).removesuffix("_s") + "_star": sp.expand(e.subs(subs)) for u, e in solve_collision().items()}
    return {**pre, **post}


def integrands(config: ModelConfig, kind: str) -> dict[str, sp.Expr]:
    """quantity -> integrand (a polynomial in u_N, u_P, the spin signs), times the weight.

    "mean" and "fluct": norm, dM1 (eq 19-23), dM2 (eq 24-25), dE (eq 30-32); "spin":
    norm, spin = (omega*_B - Omega)^2 (eq 9)."""
    s = post_state(kind)
    wgt = s["V_AN"] if config.weighting == "flux" else sp.Integer(1)
    if kind == "spin":
        return {"norm": wgt, "spin": (s["omega_B_star"] - s["Omega"]) ** 2 * wgt}
    loss = (s["V_AN"] ** 2 + s["V_AP"] ** 2 - s["V_AN_star"] ** 2 - s["V_AP_star"] ** 2
            - s["V_BN_star"] ** 2 - s["V_BP_star"] ** 2) / 2
    return {"norm": wgt, "dM1": (-s["V_BN_star"] * c_theta + s["V_BP_star"] * s_theta) * wgt,
            "dM2": (-s["V_BN_star"] * s_theta - s["V_BP_star"] * c_theta) * wgt, "dE": loss * wgt}


def moment_symbols() -> dict[int, sp.Symbol]:
    return {k: sp.Symbol(f"H{k}", real=True) for k in range(DEGREE + 1)}


def gaussian_average(expr: sp.Expr) -> sp.Expr:
    """The average over u_P ~ N(0, 1), the spin fluctuations (the four sign pairs, whose
    moments of degree <= 2 are the Gaussian ones) and u_N > c (H_k symbols)."""
    e = sp.expand(expr)
    e = sp.expand(sum(e.subs({sA: a, sB: b}) for a, b in product((1, -1), repeat=2)) / 4)
    gauss = {0: 1, 1: 0, 2: 1, 3: 0, 4: 3}
    H = moment_symbols()
    total = sp.Integer(0)
    for (kn, kp), coeff in sp.Poly(e, u_N, u_P).terms():
        if kn > DEGREE:
            raise RuntimeError("integrand of higher degree in u_N than expected")
        total += coeff * gauss[kp] * H[kn]
    return sp.expand(total)


def theta_integrands(config: ModelConfig, kind: str) -> dict[str, sp.Expr]:
    """quantity -> the Gaussian average at one theta, in terms of H_k(c)."""
    return {k: gaussian_average(e) for k, e in integrands(config, kind).items()}


def expressions(config: ModelConfig) -> dict:
    """Every SymPy expression :func:`render` prints (the costly part, cached by the writer)."""
    H = moment_symbols()
    return {"moments": {str(H[k]): half_moment(k) for k in range(DEGREE + 1)},
            **{kind: theta_integrands(config, kind) for kind in ("mean", "fluct", "spin")}}


def render(config: ModelConfig, exprs: dict | None = None) -> str:
    """The text of ``generated/<name>.py`` for a Maxwellian configuration, printed from
    ``exprs`` (:func:`expressions`, computed when not given)."""
    exprs = expressions(config) if exprs is None else exprs
    printer = _Printer()
    H = moment_symbols()
    unpack = [f"{', '.join(str(H[k]) for k in range(DEGREE + 1))} = H"]
    moments = exprs["moments"]
    args = "H, s_theta, c_theta, R, epsilon, K, B"
    weight = "V_AN" if config.weighting == "flux" else "1"
    funcs = [
        f'''def shift(s_theta, c_theta, R):
    """c: the approach condition V_AN > 0 reads u_N > c (units v' = D = 1).

    c = {sp.sqrt(2) * R * 2 * s_theta * c_theta}
    """
    return {printer.doprint(2 * sp.sqrt(2) * R * s_theta * c_theta)}
''',
        _function("moments", "c", [], moments,
                  "The truncated Gaussian moments (H0, ..., H3), H_k = int_c^inf u^k phi(u) du.", as_tuple=True),
        _function("mean", args, unpack, exprs["mean"],
                  f"Gaussian averages over the approaching pairs at one theta, mean spins (A5): norm = <{weight}>,\n"
                  f"    dM1, dM2, dE = <({weight}) x> (eq 19-25, 30-32) per unit mass, units v' = D = 1."),
        _function("fluct", f"{args}, w_prime", unpack, exprs["fluct"],
                  "As `mean`, with the spins Omega + w' N(0, 1) as well (spins='fluctuating')."),
        _function("spin", f"{args}, w_prime", unpack, exprs["spin"],
                  f"norm = <{weight}>, spin = <({weight}) (omega*_B - Omega)^2> (eq 9), units (v'/D)^2."),
    ]
    doc = f"""Maxwellian fluctuations in the collision averages (report's contact law, K and B at run time).

The Gaussian averages over the approaching pairs at one theta, in closed form
(derivation/maxwell.py); roughdisks.friction integrates over theta and closes
the balances.  Weighting: {config.weighting}."""
    return module_text(config, doc, ("numpy", "scipy.special"), "", funcs)
