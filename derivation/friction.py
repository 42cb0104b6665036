"""Walton's contact law (finite friction mu, roughness B, inertia K) in the report's averages.

A contact sticks -- leaving slip B g, as A1f -- when the tangential impulse it
needs is at most mu times the normal one; otherwise it slides with tangential
impulse sign(g) mu J_n (:func:`.collision.solve_sliding_collision`).  In the
units used here, sqrt(2) v' = 1 and D = 1, a collision at contact angle theta
and fluctuation direction alpha has (eq A4, mean spins Omega = -gamma/2 plus
the fluctuations s_A w, s_B w of eq 8, w = w' D / (sqrt(2) v'))

    V_AN = cos(alpha) - R sin 2theta,    g = sin(alpha) - R cos 2theta + (s_A + s_B) w / 2,

so on the circle (cos alpha, sin alpha) the collision domain is the arc right
of x0 = R sin 2theta and the sticking set is the cone |g| <= k V_AN with apex
(x0, y0 = R cos 2theta - (s_A + s_B) w / 2) and slope k = mu J_n/V_AN / (J_t/g)
(:func:`contact_law`).  Each edge of the cone crosses the circle at most
twice, so the cone cuts the arc into at most five pieces, each sticking or
sliding with one slip sign; on each, every integrand is a polynomial of
degree <= 3 in cos alpha, sin alpha, integrated here in closed form over an
interval given by its midpoint m and half-width h (:func:`alpha_moment`):
the half-width form keeps the thin sliding pieces of large mu accurate.  Where the pieces end is plane geometry, done at run time
(:mod:`roughdisks.friction`), as is the theta quadrature and the closure.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from .codegen import REGENERATE, _Printer
from .collision import contact_slip, solve_collision, solve_sliding_collision
from .config import ModelConfig
from .inputs import inputs_hash
from .kinematics import mean_spin, pre_collision_state
from .symbols import (
    B, D, K, V_AN, V_AP, V_BN, V_BN_s, V_BP, V_BP_s, alpha, epsilon, omega_A, omega_B, slip_sign,
    theta, v, w,
)

c_alpha, s_alpha = sp.symbols("c_alpha s_alpha", real=True)
s_theta, c_theta = sp.symbols("s_theta c_theta", real=True)
m, h = sp.symbols("m h", real=True)  # midpoint and half-width of an alpha interval

#: the alpha-monomials cos^p sin^q any integrand can hold (degree <= 3: quadratic
#: in the velocities, times the flux weight V_AN)
MONOMIALS = tuple((p, q) for p in range(4) for q in range(4) if p + q <= 3)


def contact_law() -> tuple[sp.Expr, sp.Expr]:
    """(a, b) with J_t/m = a g for a sticking contact and J_n/m = b V_AN (B at rest):
    the contact sticks when a |g| <= mu b V_AN, a cone of slope k = mu b / a."""
    stick = solve_collision()
    g = contact_slip(V_AP, 0, omega_A, omega_B)
    at_rest = {V_BN: 0, V_BP: 0}
    a = sp.factor(sp.cancel(stick[V_BP_s].subs(at_rest) / g))
    b = sp.factor(sp.cancel(stick[V_BN_s].subs(at_rest) / V_AN))
    if a.free_symbols - {K, B} or b.free_symbols - {epsilon}:
        raise RuntimeError("the sticking impulse must be proportional to g, the normal one to V_AN")
    return a, b


def _normalised(expr: sp.Expr) -> sp.Expr:
    """sqrt(2) v' = 1, D = 1, w' = sqrt(2) v' w / D; alpha and theta trig as symbols."""
    e = expr.subs({v: 1 / sp.sqrt(2), D: 1})
    e = e.subs({sp.sin(alpha): s_alpha, sp.cos(alpha): c_alpha, sp.sin(theta): s_theta, sp.cos(theta): c_theta})
    return sp.expand(e)


@lru_cache(maxsize=None)
def post_states(spin_fluctuation: bool) -> dict[str, dict[str, sp.Expr]]:
    """Pre- and post-collision state of each region (stick: A2a-f; slide: Coulomb),
    B at rest, in the units above, as functions of cos alpha, sin alpha."""
    spin = mean_spin()
    pre = pre_collision_state(spin, spin_fluctuation)
    # pre_collision_state's w is w'; here w' = sqrt(2) v' w / D
    pre = {k: _normalised(e.subs(w, sp.sqrt(2) * v * w / D)) for k, e in pre.items()}
    subs = {V_AN: pre["V_AN"], V_AP: pre["V_AP"], V_BN: 0, V_BP: 0,
            omega_A: pre["omega_A"], omega_B: pre["omega_B"]}
    states = {}
    for region, solution in (("stick", solve_collision()), ("slide", solve_sliding_collision())):
        post = {str(u).removesuffix("_s") + "_star": sp.expand(_normalised(e.subs(D, 1)).subs(subs))
                for u, e in solution.items()}
        states[region] = {**pre, **post}
    return states


def apex_and_slip() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(x0, y0, g): the cone's apex on the (cos alpha, sin alpha) plane and the slip,
    checked against V_AN = c - x0, g = s - y0."""
    pre = post_states(True)["stick"]
    g = sp.expand(contact_slip(pre["V_AP"], 0, pre["omega_A"], pre["omega_B"]).subs(D, 1))
    x0 = sp.expand(c_alpha - pre["V_AN"])
    y0 = sp.expand(s_alpha - g)
    if x0.has(c_alpha, s_alpha) or y0.has(c_alpha, s_alpha):
        raise RuntimeError("V_AN and g must be cos alpha and sin alpha shifted")
    return x0, y0, g


def _reduce_sign(expr: sp.Expr) -> sp.Expr:
    return sp.expand(expr).subs(slip_sign**2, 1).subs(slip_sign**3, slip_sign)


#: what each kind of generated average holds: the momentum and energy averages with
#: the mean spins (A5, the report's); eq 9's spin average; the momentum and energy
#: averages with the spin fluctuations too (the closure choice spins="fluctuating")
KINDS = {"mean": False, "spin": True, "fluct": True}


def integrands(config: ModelConfig, kind: str) -> dict[str, dict[str, sp.Expr]]:
    """region -> quantity -> integrand, a polynomial in cos alpha, sin alpha.

    ``kind`` "mean" (A5, mean spins) and "fluct" (spins Omega + s_A w', Omega + s_B w'
    of eq 8, one sign pair): norm (the weight), dM1 = <-V*_BN cos theta + V*_BP sin
    theta> (eq 19-23), dM2 = <-V*_BN sin theta - V*_BP cos theta> (eq 24-25), dE the
    translational energy lost (eq 30-32).  ``kind`` "spin": norm and spin =
    (omega*_B - Omega)^2 (eq 9), for one sign pair.  Each is multiplied by the
    weight: 1, or V_AN for the flux weighting.
    """
    out = {}
    for region, s in post_states(KINDS[kind]).items():
        wgt = s["V_AN"] if config.weighting == "flux" else sp.Integer(1)
        if kind == "spin":
            q = {"norm": wgt, "spin": (s["omega_B_star"] - s["Omega"]) ** 2 * wgt}
        else:
            loss = (s["V_AN"] ** 2 + s["V_AP"] ** 2 - s["V_AN_star"] ** 2 - s["V_AP_star"] ** 2
                    - s["V_BN_star"] ** 2 - s["V_BP_star"] ** 2) / 2
            q = {"norm": wgt,
                 "dM1": (-s["V_BN_star"] * c_theta + s["V_BP_star"] * s_theta) * wgt,
                 "dM2": (-s["V_BN_star"] * s_theta - s["V_BP_star"] * c_theta) * wgt,
                 "dE": loss * wgt}
        out[region] = {k: _reduce_sign(e) for k, e in q.items()}
    return out


@lru_cache(maxsize=None)
def alpha_moment(p: int, q: int) -> sp.Expr:
    """int_{m-h}^{m+h} cos^p(alpha) sin^q(alpha) dalpha in closed form.

    cos^p sin^q = sum_k a_k cos(k alpha) + b_k sin(k alpha) (product to sum, via
    z = exp(i alpha)); int cos(k alpha) = 2 cos(k m) sin(k h) / k and
    int sin(k alpha) = 2 sin(k m) sin(k h) / k over the interval, 2 h for k = 0.
    """
    z = sp.Symbol("z")
    e = sp.expand(((z + 1 / z) / 2) ** p * ((z - 1 / z) / (2 * sp.I)) ** q)
    coeff = {int(k): c for c, k in (t.as_coeff_exponent(z) for t in sp.Add.make_args(e))}
    total = 2 * h * coeff.get(0, 0)
    for k in range(1, p + q + 1):
        plus, minus = coeff.get(k, 0), coeff.get(-k, 0)
        a_k, b_k = sp.nsimplify(plus + minus), sp.nsimplify(sp.I * (plus - minus))
        total += 2 * sp.sin(k * h) / k * (a_k * sp.cos(k * m) + b_k * sp.sin(k * m))
    return sp.expand(total)


def moment_symbols(region: str) -> dict[tuple[int, int], sp.Symbol]:
    """The names the generated code gives the alpha moments of one region (M: of
    cos^p sin^q on the sticking pieces; N: of V_AN^p g^q on the sliding ones)."""
    letter = "M" if region == "stick" else "N"
    return {(p, q): sp.Symbol(f"{letter}{p}{q}_{region}", real=True) for p, q in MONOMIALS}


def theta_integrands(config: ModelConfig, kind: str) -> dict[str, sp.Expr]:
    """quantity -> the alpha integral over the whole collision arc.

    The stick integrand is linear in the moments, the slide one linear in the
    moments and in the slip sign, so the arc's pieces enter through three sums:
    ``M_stick`` (moments of cos^p sin^q over the sticking pieces), ``N_slide``
    and ``N_signed`` (moments of V_AN^p g^q over the sliding ones, unsigned and
    times each piece's slip sign).  The sliding integrand is written in V_AN and
    g, not cos and sin: for large mu the sliding pieces hug the collision edge,
    where V_AN ~ 1/mu, and mu^2 V_AN^2 must not come from cancelling moments."""
    regions = integrands(config, kind)
    x0, y0, _ = apex_and_slip()
    if not KINDS[kind]:  # mean spins: the apex of A5
        y0 = y0.subs(w, 0)
    stick, slide, signed = (moment_symbols(k) for k in ("stick", "slide", "signed"))
    out = {}
    for name in regions["stick"]:
        total = sp.Integer(0)
        for (p, q), coeff in sp.Poly(regions["stick"][name], c_alpha, s_alpha).terms():
            total += coeff * stick[(p, q)]
        shifted = sp.expand(regions["slide"][name].subs({c_alpha: c_alpha + x0, s_alpha: s_alpha + y0},
                                                        simultaneous=True))
        for (p, q, k), coeff in sp.Poly(shifted, c_alpha, s_alpha, slip_sign).terms():
            total += coeff * (signed if k else slide)[(p, q)]
        out[name] = total
    return out



# --------------------------------------------------------------------------- generated module

def _function(name: str, args: str, unpack: list[str], exprs: dict[str, sp.Expr], doc: str,
              as_tuple: bool = False) -> str:
    """One generated function: unpack the moment tuples, CSE temporaries, a dict
    (or a tuple) of results."""
    printer = _Printer()
    replacements, reduced = sp.cse(list(exprs.values()), symbols=sp.numbered_symbols("x"), order="canonical")
    ops = sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)
    lines = [f"def {name}({args}):", f'    """{doc}', "", f"    Operation count (after CSE): {ops}.", '    """']
    lines += [f"    {u}" for u in unpack]
    lines += [f"    {s} = {printer.doprint(e)}" for s, e in replacements]
    lines.append("    return (" if as_tuple else "    return {")
    lines += [f"        {printer.doprint(e)}," if as_tuple else f"        {k!r}: {printer.doprint(e)},"
              for k, e in zip(exprs, reduced)]
    lines.append("    )" if as_tuple else "    }")
    return "\n".join(lines) + "\n"


def contact_function() -> str:
    """The generated ``contact(epsilon, K, B)`` of every Walton-law module: :func:`contact_law`
    (not cached: read back from srepr, b = (epsilon + 1)/2 would print distributed)."""
    printer = _Printer()
    a, b = contact_law()
    return f'''def contact(epsilon, K, B):
    """(a, b): a sticking contact takes tangential impulse J_t/m = a g, every contact
    normal impulse J_n/m = b V_AN (B at rest); it sticks while a |g| <= mu b V_AN.

    a = {a}
    b = {b}
    """
    return {printer.doprint(a)}, {printer.doprint(b)}
'''


def expressions(config: ModelConfig) -> dict:
    """Every SymPy expression :func:`render` prints (the costly part, cached by the writer)."""
    x0, y0, _ = apex_and_slip()
    return {"apex": {"x0": x0, "y0": y0},
            "moments": {f"M{p}{q}": alpha_moment(p, q) for p, q in MONOMIALS},
            **{kind: theta_integrands(config, kind) for kind in ("mean", "fluct", "spin")}}


def render(config: ModelConfig, exprs: dict | None = None) -> str:
    """The text of ``generated/<name>.py`` for a Walton-law configuration, printed from
    ``exprs`` (:func:`expressions`, computed when not given)."""
    exprs = expressions(config) if exprs is None else exprs
    printer = _Printer()
    x0, y0 = exprs["apex"]["x0"], exprs["apex"]["y0"]
    names = [f"M{p}{q}" for p, q in MONOMIALS]
    unpack = [f"{', '.join(str(m) for m in moment_symbols(piece).values())} = {'M' if piece == 'stick' else 'N'}_{piece}"
              for piece in ("stick", "slide", "signed")]
    moments = exprs["moments"]
    piece_args = "M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B"
    weight = "V_AN" if config.weighting == "flux" else "1"
    funcs = [
        contact_function(),
        f'''def apex(s_theta, c_theta, R, w_prime, s_A, s_B):
    """(x0, y0): V_AN = cos(alpha) - x0 and g = sin(alpha) - y0 (units sqrt(2) v' = D = 1).

    x0 = {x0}
    y0 = {y0}
    """
    return {printer.doprint(x0)}, {printer.doprint(y0)}
''',
        _function("moments", "m, h", [], moments,
                  "int cos^p(alpha) sin^q(alpha) dalpha over [m - h, m + h], as the tuple\n"
                  f"    ({', '.join(names)}) (M<p><q>).", as_tuple=True),
        _function("mean", piece_args, unpack, exprs["mean"],
                  "The alpha integrals over the collision arc, mean spins (A5), at one theta:\n"
                  f"    norm = int {weight}, dM1, dM2, dE = int ({weight}) x (eq 19-25, 30-32), per unit mass,\n"
                  "    units sqrt(2) v' = D = 1.  M_stick: the moments of cos^p sin^q summed over the\n"
                  "    sticking pieces of the arc; N_slide, N_signed: of V_AN^p g^q over the sliding ones,\n"
                  "    unsigned and times their slip sign."),
        _function("fluct", f"{piece_args}, w_prime, s_A, s_B", unpack, exprs["fluct"],
                  "As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'),\n"
                  "    one sign pair (the closure choice spins='fluctuating')."),
        _function("spin", f"{piece_args}, w_prime, s_A, s_B", unpack, exprs["spin"],
                  "As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'):\n"
                  f"    norm = int {weight}, spin = int ({weight}) (omega*_B - Omega)^2 (eq 9), in units (sqrt(2) v'/D)^2."),
    ]
    doc = f"""Walton's contact law (friction mu, roughness B, inertia K) in the collision averages.

The alpha integrals of every average over the sticking and sliding pieces of
the collision arc, in closed form (derivation/friction.py); roughdisks.friction
finds the pieces, integrates over theta and closes the balances.  Weighting:
{config.weighting}."""
    return module_text(config, doc, ("numpy",), f"MONOMIALS = {MONOMIALS!r}\n", funcs)


def module_text(config: ModelConfig, doc: str, imports: tuple, constants: str, funcs: list[str]) -> str:
    """A run-time module (this file's and :mod:`.maxwell`'s): banner, docstring, imports,
    identification, ``constants``, the theta rules of roughdisks.friction, the functions."""
    import_lines = "".join(f"import {m}\n" for m in imports)
    return f'''\
# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  {REGENERATE}
# Model: {config.name} ({config.key()})
# SymPy {sp.__version__}; derivation inputs sha256: {inputs_hash(config)}
# ---------------------------------------------------------------------------
"""{doc}
"""

{import_lines}
MODEL = {config.name!r}
CONFIG = {({k: str(val) for k, val in config.__dict__.items()})!r}
SYMPY_VERSION = {sp.__version__!r}
INPUTS_SHA256 = {inputs_hash(config)!r}
{constants}#: the theta rules of roughdisks.friction (ModelConfig.theta_nodes, .panel_nodes)
THETA_NODES = {config.theta_nodes!r}
PANEL_NODES = {config.panel_nodes!r}


''' + "\n\n".join(funcs)
