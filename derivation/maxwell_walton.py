"""Maxwellian fluctuations with Walton's contact law (friction mu, roughness B, inertia K):
the closure choice distribution="maxwellian" at finite mu.

In the units of :mod:`.friction` (sqrt(2) v' = D = 1) the relative translational
fluctuation (c, s) along N and P has independent N(0, 1/2) components (each disk's
fluctuation a 2-D Gaussian with <|v|^2> = v'^2), and each spin fluctuation xi_A,
xi_B is N(0, w^2), w = w' D / (sqrt(2) v').  A collision then has

    V_AN = c - x0,    g = s + eta - y0,    eta = (xi_A + xi_B)/2,

(x0, y0) the cone's apex with the mean spins (:func:`.friction.apex_and_slip`).
It sticks where |g| <= k V_AN.  The collision outcome depends on the spins through
eta and delta = (xi_B - xi_A)/2, independent N(0, w^2/2) variables; the region
only through G = s + eta.  So every integrand -- a polynomial in cos, sin and the
spin fluctuations (:func:`.friction.integrands`) -- is first averaged over delta
(its Gaussian moments) and over eta given G (Gaussian, mean beta G, variance
tau^2, from the covariances): what is left is a polynomial of degree <= 3 in
V_AN and g (:func:`integrands`), whose averages over the sticking wedge and
the two sliding wedges of the (V_AN, g) plane are moments of the 2-D Gaussian
of (V_AN, g) over wedges.  Those are found at run time
(:func:`roughdisks.friction.wedge_moments`): in polar coordinates about the apex
the radial integral is closed form (erfc and exp), the angle one Gauss-Legendre
on each wedge.  At mu = inf this is the half-plane of :mod:`.maxwell`, which the
tests use as an independent check.
"""

from __future__ import annotations

import sympy as sp

from .codegen import _Printer
from .config import ModelConfig
from .friction import KINDS, MONOMIALS, _function, apex_and_slip, c_alpha, contact_function
from .friction import integrands as arc_integrands
from .friction import module_text, s_alpha
from .symbols import sA, sB, slip_sign, w

V_AN, g = sp.symbols("V_AN g", real=True)
eta, delta = sp.symbols("eta delta", real=True)


def gaussian_moment(k: int, mean: sp.Expr, var: sp.Expr) -> sp.Expr:
    """E[x^k] for x ~ N(mean, var) (binomial sum over the centred moments (j - 1)!! var^(j/2))."""
    total = sp.Integer(0)
    for j in range(0, k + 1, 2):
        total += sp.binomial(k, j) * mean ** (k - j) * sp.factorial2(j - 1) * var ** sp.Rational(j, 2)
    return sp.expand(total)


def spin_statistics() -> dict[str, sp.Expr]:
    """Variances and the conditional law of eta given G = s + eta: var_c = var_s = 1/2
    (sqrt(2) v' = 1), var_eta = var_delta = w^2/2, var_G, beta = cov(eta, G)/var_G,
    tau2 = var_eta - beta cov(eta, G)."""
    var_s, var_xi = sp.Rational(1, 2), w**2
    var_eta = var_delta = var_xi / 2  # (xi_A +- xi_B)/2 of independent xi
    var_G = var_s + var_eta
    cov = var_eta
    beta = sp.simplify(cov / var_G)
    return {"var_c": var_s, "var_G": var_G, "var_delta": var_delta, "beta": beta,
            "tau2": sp.simplify(var_eta - beta * cov)}


def _polynomial_in(expr: sp.Expr, x: sp.Symbol, moment) -> sp.Expr:
    """expr with every power x^k replaced by moment(k)."""
    return sp.expand(sum(c * moment(k) for (k,), c in sp.Poly(sp.expand(expr), x).terms()))


def integrands(config: ModelConfig, kind: str) -> dict[str, dict[str, sp.Expr]]:
    """region -> quantity -> the integrand averaged over the spin fluctuations given
    (V_AN, g): a polynomial in V_AN, g (and the slip sign on the sliding wedges)."""
    x0, y0, _ = apex_and_slip()
    y0m = y0.subs(w, 0)
    st = spin_statistics()
    out = {}
    for region, quantities in arc_integrands(config, kind).items():
        out[region] = {}
        for name, e in quantities.items():
            if KINDS[kind]:  # spins Omega + xi_A, Omega + xi_B: s_A w = eta - delta, s_B w = eta + delta
                e = sp.expand(e.subs({sA: (eta - delta) / w, sB: (eta + delta) / w}, simultaneous=True))
                e = e.subs({c_alpha: V_AN + x0, s_alpha: g + y0m - eta}, simultaneous=True)
                e = _polynomial_in(e, delta, lambda k: gaussian_moment(k, 0, st["var_delta"]))
                e = _polynomial_in(e, eta, lambda k: gaussian_moment(k, st["beta"] * (g + y0m), st["tau2"]))
            else:
                e = e.subs({c_alpha: V_AN + x0.subs(w, 0), s_alpha: g + y0m}, simultaneous=True)
            e = sp.expand(e)
            if e.has(c_alpha, s_alpha, eta, delta, sA, sB):
                raise RuntimeError(f"{region} {name}: integrand not reduced to V_AN and g")
            out[region][name] = e
    return out


def moment_symbols(region: str) -> dict[tuple[int, int], sp.Symbol]:
    """N<p><q>_<region>: E[V_AN^p g^q] over one region (the density included)."""
    return {(p, q): sp.Symbol(f"N{p}{q}_{region}", real=True) for p, q in MONOMIALS}


def theta_integrands(config: ModelConfig, kind: str) -> dict[str, sp.Expr]:
    """quantity -> the average over the approaching pairs at one theta, linear in the
    wedge moments: N_stick (the sticking wedge), N_slide and N_signed (the two
    sliding wedges, unsigned and times their slip sign)."""
    regions = integrands(config, kind)
    stick, slide, signed = (moment_symbols(k) for k in ("stick", "slide", "signed"))
    out = {}
    for name in regions["stick"]:
        total = sp.Integer(0)
        for (p, q), coeff in sp.Poly(regions["stick"][name], V_AN, g).terms():
            total += coeff * stick[(p, q)]
        for (p, q, k), coeff in sp.Poly(regions["slide"][name], V_AN, g, slip_sign).terms():
            total += coeff * (signed if k else slide)[(p, q)]
        out[name] = total
    return out


def expressions(config: ModelConfig) -> dict:
    """Every SymPy expression :func:`render` prints (the costly part, cached by the writer)."""
    x0, y0, _ = apex_and_slip()
    st = spin_statistics()
    return {"apex": {"x0": x0, "y0": y0.subs(w, 0)},
            "scales": {"sx": sp.sqrt(st["var_c"]), "sy": sp.sqrt(st["var_G"])},
            **{kind: theta_integrands(config, kind) for kind in ("mean", "fluct", "spin")}}


def render(config: ModelConfig, exprs: dict | None = None) -> str:
    """The text of ``generated/<name>.py`` for a Maxwellian configuration with Walton's law,
    printed from ``exprs`` (:func:`expressions`, computed when not given)."""
    exprs = expressions(config) if exprs is None else exprs
    printer = _Printer()
    x0, y0 = exprs["apex"]["x0"], exprs["apex"]["y0"]
    sx, sy = exprs["scales"]["sx"], exprs["scales"]["sy"]
    unpack = [f"{', '.join(str(m) for m in moment_symbols(piece).values())} = N_{piece}"
              for piece in ("stick", "slide", "signed")]
    args = "N_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B"
    weight = "V_AN" if config.weighting == "flux" else "1"
    funcs = [
        contact_function(),
        f'''def apex(s_theta, c_theta, R):
    """(x0, y0): V_AN = c - x0 and g = G - y0, (c, G) the centred Gaussian relative
    velocity and slip (units sqrt(2) v' = D = 1, mean spins).

    x0 = {x0}
    y0 = {y0}
    """
    return {printer.doprint(x0)}, {printer.doprint(y0)}
''',
        f'''def scales(w_prime):
    """(sigma_V, sigma_g): the standard deviations of V_AN and of g (w = w' D / (sqrt(2) v');
    w = 0 for the mean spins).

    sigma_V = {sx}
    sigma_g = {sy}
    """
    return {printer.doprint(sx)} + 0 * w_prime, {printer.doprint(sy)}
''',
        _function("mean", args, unpack, exprs["mean"],
                  "The averages over the approaching pairs at one theta, mean spins (A5):\n"
                  f"    norm = <{weight}>, dM1, dM2, dE = <({weight}) x> (eq 19-25, 30-32), per unit mass,\n"
                  "    units sqrt(2) v' = D = 1.  N_stick: E[V_AN^p g^q] over the sticking wedge;\n"
                  "    N_slide, N_signed: over the sliding wedges, unsigned and times their slip sign."),
        _function("fluct", f"{args}, w_prime", unpack, exprs["fluct"],
                  "As `mean`, with Gaussian spin fluctuations of variance w^2 (w = w' D / (sqrt(2) v')),\n"
                  "    averaged given V_AN and g (the closure choice spins='fluctuating')."),
        _function("spin", f"{args}, w_prime", unpack, exprs["spin"],
                  "As `fluct`: norm = <{0}>, spin = <({0}) (omega*_B - Omega)^2> (eq 9),\n"
                  "    units (sqrt(2) v'/D)^2.".format(weight)),
    ]
    doc = f"""Maxwellian fluctuations with Walton's contact law (friction mu, roughness B, inertia K).

The collision averages at one theta as linear combinations of the moments of
the Gaussian (V_AN, g) over the sticking and sliding wedges, the spin
fluctuations averaged out in closed form (derivation/maxwell_walton.py);
roughdisks.friction computes the wedge moments, integrates over theta and
closes the balances.  Weighting: {config.weighting}."""
    constants = f"MONOMIALS = {MONOMIALS!r}\n#: Gauss-Legendre nodes on each wedge (ModelConfig.wedge_nodes)\n" \
                f"WEDGE_NODES = {config.wedge_nodes!r}\n"
    return module_text(config, doc, ("numpy",), constants, funcs)
