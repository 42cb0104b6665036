"""Code generation: one plain-numpy module per model (``generated/<name>.py``).

The emitted module is deterministic (same derivation -> same bytes, whatever
PYTHONHASHSEED): polynomial blocks are printed in Horner form with
shortest-round-trip float literals, outputs go through SymPy's CSE with
canonical ordering, and nothing depends on set or dict iteration order.
"""

from __future__ import annotations

import inspect
import types
from dataclasses import asdict, dataclass

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import precedence

from . import chebyshev, printed
from .closure import DerivedModel
from .config import LADDER
from .inputs import inputs_hash
from .model import CHEBYSHEV_TOL
from .symbols import C, Co, epsilon


REGENERATE = "roughdisks derive"

#: what each output means (units), shown in the generated docstrings
OUTPUT_DOCS = {
    "R": "R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless",
    "v_prime": "translational fluctuation v' / (D gamma) (eq 33)",
    "w_prime": "rotational fluctuation w' / gamma (eq 34)",
    "delta_M1": "momentum transfer per collision dM1 / (m D gamma) (eq 23)",
    "delta_M2": "momentum transfer per collision dM2 / (m D gamma) (eq 25), negative",
    "delta_E": "energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14",
    "T21_star": "shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a)",
    "T22_star": "normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b)",
    "Tr_over_Tt": "rotational over translational fluctuation energy (eq 37-38)",
    "dT21_star_dconcentration": "d T21_star / d concentration",
    "dT22_star_dconcentration": "d T22_star / d concentration",
    "dT21_star_depsilon": "d T21_star / d epsilon",
    "dT22_star_depsilon": "d T22_star / d epsilon",
}

BLOCK_DOCS = {
    "dM1": "dM1/m, coefficient of (D gamma)^j v'^(1-j)",
    "dM2": "dM2/m, coefficient of (D gamma)^j v'^(1-j)",
    "dE": "dE/m, coefficient of (D gamma)^j v'^(2-j)",
    "w2": "w'^2, coefficient of gamma^j (v'/D)^(2-j)",
}


def _float(x: sp.Expr) -> float:
    return float(sp.N(x, 30))


def horner(poly: sp.Expr, literal=repr) -> tuple[str, int]:
    """A polynomial in epsilon in Horner form with round-trip float literals
    (``literal`` prints one; Python's repr by default), and its operation count."""
    coeffs = [_float(c) for c in sp.Poly(poly, epsilon).all_coeffs()]
    text, ops = literal(coeffs[0]), 0
    for c in coeffs[1:]:
        text = f"{text} * epsilon" if ops == 0 else f"({text}) * epsilon"
        ops += 1
        if c:
            text = f"{text} + {literal(c)}" if c > 0 else f"{text} - {literal(-c)}"
            ops += 1
    return text, ops


class _Printer(NumPyPrinter):
    """NumPy printer that names C ``concentration`` and writes 1/x, not x**(-1.0)."""

    def __init__(self):
        super().__init__({"fully_qualified_modules": True, "allow_unknown_functions": False})

    def _print_Symbol(self, expr):
        return "concentration" if expr == C else super()._print_Symbol(expr)

    def _print_Add(self, expr, order=None):
        """Positive terms first, so ``Co - C`` costs one array operation, not two."""
        terms = expr.as_ordered_terms()
        pos = [t for t in terms if not t.could_extract_minus_sign()]
        neg = [-t for t in terms if t.could_extract_minus_sign()]
        if not pos:
            return super()._print_Add(expr, order=order)
        prec = precedence(expr)
        text = " + ".join(self.parenthesize(t, prec) for t in pos)
        return text + "".join(f" - {self.parenthesize(t, prec + 1)}" for t in neg)

    def _print_erfc(self, expr):
        """numpy has no erfc: SciPy's (the Maxwellian averages)."""
        return f"scipy.special.erfc({self._print(expr.args[0])})"

    def _print_Pow(self, expr, rational=False):
        if expr.exp == -1:
            return f"1/{self.parenthesize(expr.base, 1000)}"
        return super()._print_Pow(expr, rational=rational)


_CONCENTRATION = sp.Symbol("concentration", positive=True)


def _formula(expr: sp.Expr) -> str:
    return str(expr.subs(C, _CONCENTRATION))


@dataclass(frozen=True)
class Plan:
    """What one generated function computes, in order, independent of the language:
    the blocks it needs, then CSE temporaries and intermediates, then the results."""

    blocks: list  # block symbols, in emission order
    assignments: list  # (symbol, expression), each using only what precedes it
    results: list  # expressions, one per output
    uses_concentration: bool

    def operation_count(self, block_ops: dict) -> int:
        """Arithmetic operations: the blocks' (Horner or Clenshaw) plus every assignment and result."""
        return int(sum(block_ops[b] for b in self.blocks) + sum(sp.count_ops(e) for _, e in self.assignments)
                   + sum(sp.count_ops(e) for e in self.results))


def plan(exprs: list, blocks: dict, intermediates: tuple) -> Plan:
    """CSE over ``exprs`` and the intermediates they need (canonical order: deterministic)."""
    free = set().union(*(e.free_symbols for e in exprs))
    needed = [(s, e) for s, e in intermediates if s in free]
    free |= set().union(set(), *(e.free_symbols for _, e in needed))
    replacements, reduced = sp.cse([e for _, e in needed] + list(exprs), symbols=sp.numbered_symbols("x"),
                                   order="canonical")
    reduced_inter, reduced = reduced[:len(needed)], reduced[len(needed):]
    # CSE temporaries and intermediates, each emitted once all it uses is defined
    pending = list(replacements) + [(sym, e) for (sym, _), e in zip(needed, reduced_inter)]
    defined = set(blocks) | {epsilon, C, Co}
    ordered = []
    while pending:
        i = next(i for i, (_, e) in enumerate(pending) if e.free_symbols <= defined)
        sym, e = pending.pop(i)
        ordered.append((sym, e))
        defined.add(sym)
    return Plan(blocks=[b for b in blocks if b in free], assignments=ordered, results=list(reduced),
                uses_concentration=C in free or Co in free)


def _function(name: str, exprs: list, names: list | None, blocks: dict, intermediates: tuple,
              doc: str) -> tuple[str, int, list]:
    """Source of one generated function: the blocks and intermediates it needs,
    CSE temporaries, then the return (a value, or a dict when ``names`` is given).
    Also returns its statements as (target, code, names read) triples, the
    returned values last with their output names as targets."""
    printer = _Printer()
    p = plan(exprs, blocks, intermediates)
    args = "epsilon, concentration, Co" if names or p.uses_concentration else "epsilon"
    lines = [f"def {name}({args}):", f'    """{doc}', '    """']
    statements = []

    def reads(e) -> tuple:
        return tuple(sorted("concentration" if v == C else str(v) for v in e.free_symbols))

    ops = p.operation_count({b: n for b, (_, n) in blocks.items()})
    # several Chebyshev series: evaluated together (chebyshev.chebyshev_sums); the
    # statements keep one per block, for roughdisks.kernels
    series = [sym for sym in p.blocks if blocks[sym][0].startswith("_clenshaw(")]
    if len(series) > 1:
        tables = ", ".join(blocks[sym][0].removeprefix("_clenshaw(").split(",")[0] for sym in series)
        lines.append(f"    {', '.join(map(str, series))} = _chebyshev_sums(({tables}), epsilon)")
    for sym in p.blocks:
        src, _ = blocks[sym]
        if not (len(series) > 1 and sym in series):
            lines.append(f"    {sym} = {src}")
        statements.append((str(sym), src, ("epsilon",)))  # a polynomial or Chebyshev series in epsilon
    for sym, e in p.assignments:
        code = printer.doprint(e)
        lines.append(f"    {sym} = {code}")
        statements.append((str(sym), code, reads(e)))
    results = [printer.doprint(e) for e in p.results]
    if names is None:
        lines.append(f"    return {results[0]}")
    else:
        lines.append("    return {")
        lines += [f"        {n!r}: {code}," for n, code in zip(names, results)]
        lines.append("    }")
        statements += [(n, code, reads(e)) for n, code, e in zip(names, results, p.results)]
    return "\n".join(lines) + "\n", int(ops), statements


def render_model(model: DerivedModel) -> str:
    """The text of ``generated/<name>.py`` for one derived model."""
    cfg = model.config
    block_syms = sorted(model.blocks, key=lambda s: s.name)
    blocks = {s: (f"_clenshaw(_{s.name.upper()}, epsilon)", 3 * len(model.chebyshev[s]) + 2)
              if s in model.chebyshev else horner(model.blocks[s]) for s in block_syms}
    rel = model.relations.outputs
    inter = model.relations.intermediates
    where = "".join(f"\n    {s} = {_formula(e)}" for s, e in inter)
    funcs, ops = [], {}
    for name, expr in rel.items():
        doc = (f"{OUTPUT_DOCS[name]}.\n\n    {name} = {_formula(expr)}\n\n    with{where}\n\n"
               "    Broadcasts like a numpy ufunc over its array arguments.")
        src, ops[name], _ = _function(name, [expr], None, blocks, inter, doc)
        funcs.append(src)
    doc = ("All outputs at once, sharing common subexpressions.\n\n"
           "    Returns a dict keyed by output name; see each single-output function.")
    src, ops["evaluate"], statements = _function("evaluate", list(rel.values()), list(rel), blocks, inter, doc)
    funcs.append(src)
    if model.derivatives:
        lines = "".join(f"\n    {n} = {OUTPUT_DOCS[n]}" for n in model.derivatives)
        doc = ("Exact derivatives of the stresses, differentiated symbolically when the code\n"
               f"    was generated (for Chebyshev blocks, the series differentiated term by term):{lines}\n\n"
               "    Returns a dict keyed by name; units of T* per unit of C or of epsilon.")
        src, ops["derivatives"], _ = _function("derivatives", list(model.derivatives.values()),
                                               list(model.derivatives), blocks, (), doc)
        funcs.append(src)
    n_out = len(rel)
    kernel = ("#: the statements of `evaluate` as (target, code, names read), the outputs last:\n"
              "#: roughdisks.kernels builds from them a function of any subset of outputs\n"
              "STATEMENTS = (\n" + "".join(f"    {st!r},\n" for st in statements[:-n_out]) + ")\n"
              "RETURNS = (\n" + "".join(f"    {st!r},\n" for st in statements[-n_out:]) + ")\n")

    block_lines = "\n".join(
        f"    {s} = Chebyshev series in 2 epsilon - 1 ({len(model.chebyshev[s])} terms, dropped "
        f"terms below {CHEBYSHEV_TOL:g} relative) of\n"
        f"        {sp.N(model.blocks[s], 6)}\n        at r = D gamma / v' = 1/v_prime(epsilon)"
        if s in model.chebyshev and s not in model.notes else
        f"    {s} = {model.notes[s]}" if s in model.notes else f"    {s} = {sp.N(model.blocks[s], 6)}"
        for s in block_syms
    )
    series_defs = "".join(
        f"_{s.name.upper()} = (\n" + "".join(f"    {c!r},\n" for c in model.chebyshev[s]) + ")\n\n"
        for s in block_syms if s in model.chebyshev
    )
    if series_defs:
        series_defs += CLENSHAW_SOURCE
    config_items = {k: str(v) for k, v in asdict(cfg).items()}
    coeffs = "\n".join(f"    {k!r}: {_float(v)!r}," for k, v in model.coefficients.items())
    ops_text = ", ".join(f"{k}: {v}" for k, v in ops.items())
    note = ""
    if cfg.averages == "printed":
        note = "\n" + "\n\n".join(printed.__doc__.strip().split("\n\n")[:2]).replace(" (``printed``)", "") + "\n"
    header = f'''\
# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  {REGENERATE}
# Model: {cfg.name} ({cfg.key()})
# SymPy {sp.__version__}; derivation inputs sha256: {inputs_hash(cfg)}
# Operation count (after CSE): {ops_text}
# ---------------------------------------------------------------------------
"""Constitutive relations of the '{cfg.name}' model (Shen & Hopkins, rough disks).

All inputs and outputs are dimensionless: epsilon is the coefficient of
restitution in [0, 1], concentration the area concentration C in (0, Co), Co
the densest concentration.  See each function for the units of its output.
{note}
Collision-average blocks (polynomials in epsilon, shown to 6 digits; every
name is <average>_<j>, the coefficient of (D gamma)^j):
{block_lines}

with {", ".join(f"{k}: {v}" for k, v in BLOCK_DOCS.items())}.
"""

import numpy

MODEL = {cfg.name!r}
CONFIG = {config_items!r}
SYMPY_VERSION = {sp.__version__!r}
INPUTS_SHA256 = {inputs_hash(cfg)!r}
OPERATION_COUNT = {ops!r}
OUTPUTS = {tuple(rel)!r}

#: the derived coefficients in the report's printed forms (see roughdisks coefficients)
COEFFICIENTS = {{
{coeffs}
}}

{series_defs}
'''
    return header + "\n\n".join(funcs) + "\n\n" + kernel


#: the generated modules' copies of chebyshev.clenshaw and chebyshev_sums (one definition each, printed)
CLENSHAW_SOURCE = ("\n" + inspect.getsource(chebyshev.clenshaw).replace("def clenshaw(", "def _clenshaw(") + "\n\n"
                   + inspect.getsource(chebyshev.chebyshev_sums).replace("def chebyshev_sums(", "def _chebyshev_sums(")
                   .replace("clenshaw(c, epsilon)", "_clenshaw(c, epsilon)") + "\n")


def load_source(source: str, name: str) -> types.ModuleType:
    """A module made from generated source, without writing it anywhere."""
    module = types.ModuleType(f"roughdisks.generated.{name}")
    exec(compile(source, f"<generated {name}>", "exec"), module.__dict__)
    return module


def render_package_init(names: list[str], contact: list[str] = ()) -> str:
    """``generated/__init__.py``: the generated models, which of them are rungs
    of the approximation ladder (what an accuracy-driven scene may choose from),
    and the contact-law modules used by roughdisks.friction."""
    ladder = tuple(n for n in names if n in {c.name for c in LADDER})
    return (
        f"# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  {REGENERATE}\n"
        '"""Generated constitutive-relation modules, one per model."""\n\n'
        f"MODELS = {tuple(names)!r}\n"
        "#: the approximation ladder from the report's method to the exact model\n"
        f"LADDER = {ladder!r}\n"
        "#: Walton's contact law with mu, B, K at run time (alpha integrals for roughdisks.friction)\n"
        f"CONTACT = {tuple(contact)!r}\n"
    )
