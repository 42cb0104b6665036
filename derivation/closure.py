"""Step 5: closure and constitutive relations (eq 10-14, 33-38).

The averages of step 4 are written in the report's variables, with
r = D gamma / v' (= 2 sqrt(2) R, eq 16), per unit disk mass m:

    dM1 = v' M1(r),  dM2 = v' M2(r),  dE = v'^2 E(r),  w'^2 = (v'/D)^2 W(r),

each a polynomial in r whose coefficient of r^j is a polynomial in epsilon: the
printed eq 23, 25, 29 and 32 are exactly these coefficients.  The energy
balance D gamma dM1 = dE (eq 14) fixes r, hence v'/(D gamma) = 1/r, as a
function of epsilon alone; every output is a function of epsilon (and C, Co).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import mpmath as mp
import sympy as sp

from . import special
from .averaging import J_asin, J_sqrt
from .config import ModelConfig
from .steps import Pipeline
from .symbols import C, Co, epsilon, r


@dataclass(frozen=True)
class Averages:
    """The four collision averages as polynomials in r = D gamma / v'."""

    dM1: sp.Expr | None  # dM1 / (m v')
    dM2: sp.Expr | None  # dM2 / (m v')
    dE: sp.Expr | None  # dE / (m v'^2)
    w2: sp.Expr | None  # w'^2 / (v'/D)^2  (None: not derived)


AVERAGES = ("dM1", "dM2", "dE", "w2")

#: the averages each output needs; every output needs dM1 and dE for the
#: energy balance (eq 14) that fixes v'
NEEDS: dict[str, tuple[str, ...]] = {
    "R": ("dM1", "dE"), "v_prime": ("dM1", "dE"), "w_prime": ("dM1", "dE", "w2"),
    "delta_M1": ("dM1", "dE"), "delta_M2": ("dM1", "dE", "dM2"), "delta_E": ("dM1", "dE"),
    "T21_star": ("dM1", "dE"), "T22_star": ("dM1", "dE", "dM2"), "Tr_over_Tt": ("dM1", "dE", "w2"),
}


def collision_averages(config: ModelConfig, outputs=None, pipeline: Pipeline | None = None) -> Averages:
    """Steps 1-4 for one configuration, in powers of r = D gamma / v'.

    With ``outputs`` only the averages those outputs need are derived (the
    others are None); ``pipeline`` lets a caller see which steps ran.
    """
    pipeline = pipeline or Pipeline(config)
    needed = set(AVERAGES) if outputs is None else {a for o in outputs for a in NEEDS[o]}
    return Averages(**{a: pipeline.get(a) if a in needed else None for a in AVERAGES})


def coefficient_blocks(avg: Averages) -> tuple[Averages, dict[sp.Symbol, sp.Expr]]:
    """Name each non-zero r-coefficient of the averages (``dM1_1``, ``dE_0``, ...).

    ``dE_2`` is the coefficient of (D gamma)^2 in dE/m, ``dE_0`` that of v'^2,
    and so on (the printed eq 23, 25, 29, 32).  Returns the averages rewritten
    with those symbols and the map from each symbol to its polynomial in
    epsilon, so that the closure stays readable and generated code evaluates
    each polynomial once.

    An average that is not a polynomial in r (the exact model's dM2, which
    holds J_asin and J_sqrt) becomes one opaque block ``<name>_R``: its value,
    per m v'^n, at the model's own R(epsilon); it maps to the full expression
    in epsilon and r.
    """
    blocks: dict[sp.Symbol, sp.Expr] = {}
    named = {}
    for f in fields(avg):
        value = getattr(avg, f.name)
        if value is None:
            named[f.name] = None
            continue
        if is_opaque(value):
            sym = sp.Symbol(f"{f.name}_R", real=True)
            blocks[sym] = value
            named[f.name] = sym
            continue
        poly = sp.Poly(value, r)
        expr = sp.Integer(0)
        for (power,), coeff in sorted(poly.terms()):
            sym = sp.Symbol(f"{f.name}_{power}", real=True)
            blocks[sym] = sp.expand(coeff)
            expr += sym * r**power
        named[f.name] = expr
    return Averages(**named), blocks


def energy_balance(avg: Averages) -> sp.Expr:
    """(v'/(D gamma))^2 from eq 14, D gamma dM1 = dE, i.e. r M1(r) = E(r).

    Through r^2 this is linear in r^2 and gives eq 33:
    (v'/(D gamma))^2 = (dM1_1 - dE_2) / dE_0.
    """
    eq = sp.Poly(sp.expand(r * avg.dM1 - avg.dE), r)
    if eq.degree() != 2 or eq.coeff_monomial(r) != 0:
        raise NotImplementedError("energy balance must be a quadratic in r without a linear term")
    return eq.coeff_monomial(r**2) / (-eq.coeff_monomial(1))


def gap_ratio() -> sp.Expr:
    """s/D = (Co/C)^(1/2) - 1 (eq 13), written as (Co - C) / (C^(1/2) (C^(1/2) + Co^(1/2))).

    The naive form cancels catastrophically as C -> Co; this one keeps full
    relative precision because Co - C is exact there (Sterbenz).
    """
    return (Co - C) / (sp.sqrt(C) * (sp.sqrt(C) + sp.sqrt(Co)))


#: (v'/(D gamma)) and D/s, the two intermediates every output is written in
v_hat = sp.Symbol("v_hat", positive=True)
inv_gap = sp.Symbol("inv_gap", positive=True)

OUTPUT_NAMES = ("R", "v_prime", "w_prime", "delta_M1", "delta_M2", "delta_E", "T21_star", "T22_star",
                "Tr_over_Tt")


@dataclass(frozen=True)
class ConstitutiveRelations:
    """Dimensionless outputs of one model, as SymPy expressions in the blocks
    and two intermediates: ``v_hat`` = v'/(D gamma) (eq 33) and ``inv_gap`` = D/s.

    Units: v_prime = v'/(D gamma); w_prime = w'/gamma; delta_M1, delta_M2 per
    m D gamma; delta_E per m (D gamma)^2; T21_star, T22_star per
    rho_s d C D^2 gamma^2 (eq 36); Tr_over_Tt the energy partition (eq 37-38);
    R = D gamma / (2 sqrt(2) v') (eq 16).
    """

    intermediates: tuple  # ((symbol, expression), ...) in evaluation order
    outputs: dict  # name -> expression

    def expanded(self, name: str) -> sp.Expr:
        """Output ``name`` with the intermediates substituted (blocks remain)."""
        e = self.outputs[name]
        for sym, value in reversed(self.intermediates):
            e = e.subs(sym, value)
        return e


def _in_v_hat(poly_in_r: sp.Expr) -> sp.Expr:
    """A polynomial in r = D gamma / v' rewritten with r = 1/v_hat."""
    return sp.expand(poly_in_r.subs(r, 1 / v_hat))


def constitutive_relations(avg: Averages, config: ModelConfig, outputs=None) -> ConstitutiveRelations:
    """v' (eq 33), w' (eq 34), stresses (eq 11, 35-36) and Tr/Tt (eq 37-38).

    T21 = p (v'/s) dM1 and T22 = -p (v'/s) dM2 (eq 11a-b, p = 4C/(pi D),
    m = rho_s pi D^2 d/4) give T21* = (v'/(D gamma)) (dM1/(m D gamma)) / (s/D),
    likewise T22*; Tr/Tt = (I w'^2)/(m v'^2) with I/m = K D^2/4.
    ``outputs`` (default: all the derived averages allow) selects what is built.
    """

    def dM1():
        return _in_v_hat(avg.dM1 * v_hat)  # dM1 / (m D gamma)

    def dM2():
        return _in_v_hat(avg.dM2 * v_hat)

    formulas = {
        "R": lambda: 1 / (2 * sp.sqrt(2) * v_hat),
        "v_prime": lambda: v_hat,
        "w_prime": lambda: sp.sqrt(_in_v_hat(avg.w2 * v_hat**2)),
        "delta_M1": dM1,
        "delta_M2": dM2,
        "delta_E": lambda: _in_v_hat(avg.dE * v_hat**2),
        "T21_star": lambda: _in_v_hat(dM1() * v_hat) * inv_gap,
        "T22_star": lambda: -_in_v_hat(dM2() * v_hat) * inv_gap,
        "Tr_over_Tt": lambda: config.K / 4 * _in_v_hat(avg.w2),
    }
    available = [o for o in OUTPUT_NAMES if all(getattr(avg, a) is not None for a in NEEDS[o])]
    outputs = {o: formulas[o]() for o in (available if outputs is None else outputs)}
    if balance_in_closed_form(avg):
        intermediates = ((v_hat, sp.sqrt(energy_balance(avg))), (inv_gap, 1 / gap_ratio()))
    else:  # v_hat is then a block of its own, the root of eq 14 (see implicit_r)
        intermediates = ((inv_gap, 1 / gap_ratio()),)
    return ConstitutiveRelations(intermediates=intermediates, outputs=outputs)


def balance_in_closed_form(avg: Averages) -> bool:
    """Whether eq 14 is a polynomial in r (all uniform-weight models); with the flux
    weighting dM1 and dE are ratios of J functions and it is solved numerically."""
    return not (isinstance(avg.dM1, sp.Symbol) or isinstance(avg.dE, sp.Symbol))


def implicit_r(named: Averages, blocks: dict):
    """r(epsilon) = D gamma / v' as an mpmath function: the root of eq 14,
    r dM1(r) = dE(r), by the secant method from r = 1.2, 1.8 (R = 0.42, 0.64)."""
    balance = sp.expand(r * named.dM1 - named.dE).subs(blocks)
    F = special.lambdify_mp((r, epsilon), balance, cse=True)
    memo = {}

    def r_of(eps):
        key = (mp.mp.dps, eps)
        if key not in memo:
            # start from the root found nearest in epsilon (the Chebyshev nodes come in order)
            near = min(memo.items(), key=lambda kv: abs(kv[0][1] - eps), default=None)
            start = (mp.mpf("1.2"), mp.mpf("1.8")) if near is None else (near[1], near[1] * (1 + mp.mpf(10) ** -4))
            root = mp.findroot(lambda x: F(x, eps), start, solver="secant", tol=mp.mpf(10) ** (-mp.mp.dps + 3))
            if not 0 < root < 2 * mp.sqrt(2):
                raise ArithmeticError(f"eq 14 has no root with R < 1 at epsilon = {eps}")
            memo[key] = root
        return memo[key]

    return r_of


def is_opaque(block: sp.Expr) -> bool:
    """True for a block that keeps the exact model's J functions (see coefficient_blocks)."""
    return block.has(J_asin, J_sqrt)


def at_model_R(block: sp.Expr, blocks: dict, relations: ConstitutiveRelations) -> sp.Expr:
    """An opaque block (a function of epsilon and r) at the model's own
    r = 1/v_hat(epsilon), as an expression in epsilon alone."""
    polynomial = {s: e for s, e in blocks.items() if not is_opaque(e)}
    v_hat_eps = dict(relations.intermediates)[v_hat].subs(polynomial)
    return block.subs(r, 1 / v_hat_eps)


@dataclass(frozen=True)
class DerivedModel:
    """Everything one derivation produces (:func:`.model.derive`), ready for printing
    (:mod:`.codegen`, :mod:`.native`)."""

    config: ModelConfig
    averages: Averages
    blocks: dict  # Symbol -> polynomial in epsilon (exact)
    relations: ConstitutiveRelations  # in terms of the block symbols
    coefficients: dict  # report-form key -> exact number
    chebyshev: dict  # opaque block Symbol -> Chebyshev coefficients in 2 eps - 1
    derivatives: dict = field(default_factory=dict)  # name -> expression (see with_derivatives)
    notes: dict = field(default_factory=dict)  # block Symbol -> text shown instead of its formula
