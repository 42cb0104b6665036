"""Code generation: one plain-numpy module per model (``generated/<name>.py``).

The emitted module is deterministic (same derivation -> same bytes, whatever
PYTHONHASHSEED): polynomial blocks are printed in Horner form with
shortest-round-trip float literals, outputs go through SymPy's CSE with
canonical ordering, and nothing depends on set or dict iteration order.
"""

from __future__ import annotations

import hashlib
import inspect
import types
from dataclasses import asdict, dataclass, field, replace

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import precedence

from . import cache, chebyshev, special
from .cache import inputs_hash
from .closure import (
    AVERAGES, Averages, ConstitutiveRelations, at_model_R, balance_in_closed_form, coefficient_blocks,
    collision_averages, constitutive_relations, implicit_r, is_opaque, r, v_hat,
)
from .config import ModelConfig
from .report_forms import report_coefficients
from .symbols import C, Co, epsilon

#: relative size of the Chebyshev coefficients dropped from an opaque block
CHEBYSHEV_TOL = 1e-16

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


@dataclass(frozen=True)
class DerivedModel:
    """Everything one derivation produces, ready for printing."""

    config: ModelConfig
    averages: Averages
    blocks: dict  # Symbol -> polynomial in epsilon (exact)
    relations: ConstitutiveRelations  # in terms of the block symbols
    coefficients: dict  # report-form key -> exact number
    chebyshev: dict  # opaque block Symbol -> Chebyshev coefficients in 2 eps - 1
    derivatives: dict = field(default_factory=dict)  # name -> expression (see with_derivatives)
    notes: dict = field(default_factory=dict)  # block Symbol -> text shown instead of its formula


#: the exact derivatives generated for every complete model: name -> (output, variable)
DERIVATIVES = {
    "dT21_star_dconcentration": ("T21_star", C), "dT22_star_dconcentration": ("T22_star", C),
    "dT21_star_depsilon": ("T21_star", epsilon), "dT22_star_depsilon": ("T22_star", epsilon),
}


def derive(config: ModelConfig, outputs=None, pipeline=None) -> DerivedModel:
    """Run the pipeline (steps 1-5) for one configuration: every output, or
    only ``outputs`` and the steps they need (see :mod:`.steps`); with every
    output, also the exact derivatives of the stresses (:func:`with_derivatives`)."""
    model = _derive(config, outputs, pipeline)
    return with_derivatives(model) if outputs is None else model


def with_derivatives(model: DerivedModel) -> DerivedModel:
    """Add dT21*/dC, dT22*/dC, dT21*/deps, dT22*/deps, differentiated symbolically.

    Every block is a function of epsilon alone (a polynomial, or for the exact
    model a Chebyshev series at the model's own R(epsilon)), so
    d/deps = sum over blocks of (d/d block) * block' + the explicit part; each
    block' is a new block: the derivative polynomial, or the Chebyshev series
    differentiated term by term (``chebder``, times 2 for t = 2 eps - 1).
    """
    import numpy as np

    blocks, cheb, notes = dict(model.blocks), dict(model.chebyshev), dict(model.notes)
    prime = {}
    for b in sorted(model.blocks, key=lambda s: s.name):
        db = sp.Symbol(f"{b.name}_deps", real=True)
        prime[b] = db
        if b in model.chebyshev:
            cheb[db] = tuple(float(c) for c in 2 * np.polynomial.chebyshev.chebder(np.array(model.chebyshev[b])))
            blocks[db] = sp.Symbol(f"d{b.name}/depsilon")
            notes[db] = f"d {b.name} / d epsilon: its Chebyshev series differentiated term by term"
        else:
            blocks[db] = sp.expand(sp.diff(model.blocks[b], epsilon))
    derivatives = {}
    for name, (output, var) in DERIVATIVES.items():
        f = model.relations.expanded(output)
        d = sp.diff(f, var)
        if var == epsilon:
            d += sum((sp.diff(f, b) * prime[b] for b in model.blocks), sp.Integer(0))
        derivatives[name] = d
    used = set().union(*(e.free_symbols for e in derivatives.values()))
    blocks = {s: e for s, e in blocks.items() if s in model.blocks or s in used}
    cheb = {s: c for s, c in cheb.items() if s in blocks}
    return replace(model, blocks=blocks, chebyshev=cheb, derivatives=derivatives, notes=notes)


def _derive(config: ModelConfig, outputs=None, pipeline=None) -> DerivedModel:
    if config.averages == "printed":
        from .printed import printed_model

        return printed_model(config)
    avg = collision_averages(config, outputs, pipeline)
    named, blocks = coefficient_blocks(avg)
    relations = constitutive_relations(named, config, outputs)
    complete = all(getattr(avg, a) is not None for a in AVERAGES)
    # the printed forms are truncated after R^2 by definition; the exact
    # model's are the exact Taylor coefficients
    if complete and config.weighting == "uniform":
        series = avg if config.r_order is not None else collision_averages(replace(config, r_order=2))
        coefficients = report_coefficients(series, config.K)
    else:
        coefficients = {}
    used = set().union(*(e.free_symbols for e in relations.outputs.values()),
                       *(e.free_symbols for _, e in relations.intermediates))
    notes = {}
    closed = balance_in_closed_form(named)
    if not closed:
        blocks = {**blocks, v_hat: sp.Symbol("v_hat_root")}
        notes[v_hat] = "v' / (D gamma): the root of eq 14, D gamma dM1 = dE, tabulated as a Chebyshev series"
        used.add(v_hat)
    tables = _chebyshev_tables(config, named, blocks, relations, used, closed)
    return DerivedModel(
        config=config,
        averages=avg,
        blocks={s: e for s, e in blocks.items() if s in used},
        relations=relations,
        coefficients=coefficients,
        chebyshev=tables,
        notes=notes,
    )


def _chebyshev_tables(config, named, blocks, relations, used, closed: bool) -> dict:
    """Chebyshev coefficients of every opaque block at the model's own R(eps) (and, when
    eq 14 has no closed form, of v_hat itself), through the derivation cache: they take
    seconds at 40 digits and depend only on the derivation's inputs and the blocks used."""
    opaque = sorted((s for s, e in blocks.items() if s in used and (is_opaque(e) or s == v_hat)), key=str)
    key = hashlib.sha256(f"{inputs_hash(config)}\nchebyshev\n{','.join(map(str, opaque))}".encode()).hexdigest()
    stored = cache.load("chebyshev", key)
    if stored is not None:
        try:
            return {s: tuple(float(c) for c in stored[str(s)]) for s in opaque}
        except (TypeError, KeyError, ValueError):  # a forged entry, not these tables: computed again
            pass
    if closed:
        tables = {s: opaque_block_series(blocks[s], blocks, relations) for s in opaque}
    else:  # eq 14 solved numerically at every Chebyshev node; v_hat a series of its own
        r_of = implicit_r(named, blocks)
        tables = {s: chebyshev.truncated(_at_root(blocks[s], r_of), tol=CHEBYSHEV_TOL) for s in opaque if s != v_hat}
        tables[v_hat] = chebyshev.truncated(lambda eps: 1 / r_of(eps), tol=CHEBYSHEV_TOL)
    cache.store("chebyshev", key, {str(s): sp.Tuple(*(sp.Float(c, precision=53) for c in tables[s])) for s in opaque})
    return tables


def _at_root(expr: sp.Expr, r_of):
    """An opaque block (a function of r and epsilon) at r = r_of(epsilon), as an mpmath function."""
    f = special.lambdify_mp((r, epsilon), expr, cse=True)
    return lambda eps: f(r_of(eps), eps)


def opaque_block_series(expr: sp.Expr, blocks: dict, relations: ConstitutiveRelations) -> tuple:
    """Chebyshev coefficients in 2 eps - 1 of an average with J functions, taken
    at the model's own R(eps) (r = 1/v_prime), computed at 40 digits."""
    f = special.lambdify_mp(epsilon, at_model_R(expr, blocks, relations))
    return chebyshev.truncated(f, tol=CHEBYSHEV_TOL)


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
        from . import printed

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
    from .config import LADDER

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
