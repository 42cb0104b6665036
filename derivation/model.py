"""The derivation of one model, stage by stage: the collision averages (:mod:`.steps`,
through the step cache), their coefficient blocks and the constitutive relations
(:mod:`.closure`), the report's forms (:mod:`.report_forms`), the Chebyshev tables of
the opaque blocks, and the exact derivatives of the stresses.  Takes a
:class:`~.config.ModelConfig`; gives a :class:`~.closure.DerivedModel`, which
:mod:`.codegen` and :mod:`.native` print.
"""

from __future__ import annotations

import hashlib
from dataclasses import replace

import numpy as np
import sympy as sp

from . import cache, chebyshev, special
from .closure import (
    AVERAGES, ConstitutiveRelations, DerivedModel, at_model_R, balance_in_closed_form, coefficient_blocks,
    collision_averages, constitutive_relations, implicit_r, is_opaque, v_hat,
)
from .config import ModelConfig
from .inputs import inputs_hash
from .printed import printed_model
from .report_forms import report_coefficients
from .symbols import C, epsilon, r


#: relative size of the Chebyshev coefficients dropped from an opaque block
CHEBYSHEV_TOL = 1e-16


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
