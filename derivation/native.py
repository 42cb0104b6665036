"""C99 and Fortran 2008 code from the same derived expressions as the numpy modules.

``roughdisks derive --lang c`` writes, per model, ``roughdisks_<model>.h`` and
``.c``: one function per output (and per exact derivative),
``double roughdisks_<model>_<output>(double epsilon, double concentration, double Co)``,
and an array form ``roughdisks_<model>_evaluate(n, epsilon, concentration, Co, <outputs>)``
(an output pointer may be NULL); C99, libm only.  ``--lang fortran`` writes
``roughdisks_<model>.f90``: a module ``roughdisks_<model>`` of elemental
functions (an output of epsilon alone takes epsilon alone, the others
``(epsilon, concentration, Co)``) and an elemental subroutine ``evaluate``.

Statements come from :func:`.codegen.plan` (the same CSE as the Python code),
printed with SymPy's C99 and Fortran printers; polynomial blocks in Horner
form and Chebyshev blocks by Clenshaw's recurrence, with round-trip literals.
"""

from __future__ import annotations

import textwrap

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.fortran import FCodePrinter

from .closure import DerivedModel
from .codegen import OUTPUT_DOCS, _formula, horner, plan
from .inputs import inputs_hash
from .model import CHEBYSHEV_TOL
from .symbols import C

LANGS = ("c", "fortran")
_CONC = sp.Symbol("concentration", positive=True)


def _c_literal(x: float) -> str:
    text = repr(float(x))
    return text if any(ch in text for ch in ".en") else text + ".0"


def _f_literal(x: float) -> str:
    text = repr(float(x))
    return text.replace("e", "d") if "e" in text else text + "d0"


class _C(C99CodePrinter):
    def __init__(self):
        super().__init__({"math_macros": {}, "precision": 17})

    def _print_Float(self, expr):
        return _c_literal(float(expr))


class _F(FCodePrinter):
    def __init__(self):
        super().__init__({"standard": 2008, "source_format": "free", "precision": 17})

    def _print_Float(self, expr):
        return _f_literal(float(expr))


def _plans(model: DerivedModel, blocks: dict):
    """One plan per output and derivative (with its doc), the plan of the all-outputs
    ``evaluate``, and every operation count: what the C and Fortran files share."""
    rel = model.relations
    where = "".join(f"; {s} = {_formula(e)}" for s, e in rel.intermediates)
    funcs = {name: (expr, f"{OUTPUT_DOCS[name]}: {name} = {_formula(expr)}{where}")
             for name, expr in rel.outputs.items()}
    funcs.update({name: (expr, OUTPUT_DOCS[name]) for name, expr in model.derivatives.items()})
    block_ops = {b: n for b, (_, n) in blocks.items()}
    per_output = {out: (plan([expr], blocks, rel.intermediates if out in rel.outputs else ()), doc)
                  for out, (expr, doc) in funcs.items()}
    everything = plan([e for e, _ in funcs.values()], blocks, rel.intermediates)
    ops = {out: p.operation_count(block_ops) for out, (p, _) in per_output.items()}
    ops["evaluate"] = everything.operation_count(block_ops)
    return per_output, everything, ops


def _code(printer, expr: sp.Expr) -> str:
    return printer.doprint(expr.subs({C: _CONC}))


def _blocks(model: DerivedModel, lang: str) -> dict:
    """block Symbol -> (code, operation count) in ``lang``."""
    literal = _c_literal if lang == "c" else _f_literal
    out = {}
    for s in sorted(model.blocks, key=lambda s: s.name):
        if s in model.chebyshev:
            n = len(model.chebyshev[s])
            call = f"clenshaw({_series_name(s)}, {n}, epsilon)" if lang == "c" else f"clenshaw({_series_name(s)}, epsilon)"
            out[s] = (call, 3 * n + 2)
        else:
            out[s] = horner(model.blocks[s], literal)
    return out


def _series_name(s) -> str:
    """The coefficient array of a Chebyshev block (distinct from the block in case-blind Fortran)."""
    return f"SERIES_{s.name.upper()}"


def _banner(model: DerivedModel, lang: str, comment: str, ops: dict) -> str:
    cfg = model.config
    ops_text = ", ".join(f"{k}: {v}" for k, v in ops.items())
    lines = [
        "-" * 75,
        f"GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang {lang}",
        f"Model: {cfg.name} ({cfg.key()})",
        f"SymPy {sp.__version__}; derivation inputs sha256: {inputs_hash(cfg)}",
        f"Operation count (after CSE): {ops_text}",
        "-" * 75,
        f"Constitutive relations of the '{cfg.name}' model (Shen & Hopkins, rough disks).",
        "All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],",
        "concentration the area concentration C in (0, Co), Co the densest concentration",
        "(0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,",
        "R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),",
        "Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.",
        "Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).",
    ]
    return "".join(f"{comment} {ln}".rstrip() + "\n" for ln in lines)


def _series(model: DerivedModel, lang: str) -> list[str]:
    out = []
    for s in sorted(model.chebyshev, key=lambda s: s.name):
        c = model.chebyshev[s]
        name = _series_name(s)
        if lang == "c":
            out.append(f"/* Chebyshev series in 2 epsilon - 1 ({len(c)} terms; dropped terms below "
                       f"{CHEBYSHEV_TOL:g} relative) */\nstatic const double {name}[{len(c)}] = {{\n"
                       + "".join(f"    {_c_literal(x)},\n" for x in c) + "};\n")
        else:
            items = ", &\n".join(f"    {_f_literal(x)}" for x in c)
            out.append(f"  ! Chebyshev series in 2 epsilon - 1 ({len(c)} terms)\n"
                       f"  real(c_double), parameter :: {name}({len(c)}) = [ &\n{items} ]\n")
    return out


C_CLENSHAW = """\
/* sum_k c[k] T_k(2 epsilon - 1), by Clenshaw's recurrence */
static double clenshaw(const double *c, int n, double epsilon)
{
    const double t2 = 4.0 * epsilon - 2.0;
    double b1 = 0.0, b2 = 0.0;
    for (int k = n - 1; k > 0; --k) {
        const double b0 = c[k] + t2 * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    return c[0] + 0.5 * t2 * b1 - b2;
}
"""

F_CLENSHAW = """\
  ! sum_k c(k) T_(k-1)(2 epsilon - 1), by Clenshaw's recurrence
  pure function clenshaw(c, epsilon) result(s)
    real(c_double), intent(in) :: c(:), epsilon
    real(c_double) :: s, t2, b0, b1, b2
    integer :: k
    t2 = 4.0d0 * epsilon - 2.0d0
    b1 = 0.0d0
    b2 = 0.0d0
    do k = size(c), 2, -1
      b0 = c(k) + t2 * b1 - b2
      b2 = b1
      b1 = b0
    end do
    s = c(1) + 0.5d0 * t2 * b1 - b2
  end function clenshaw
"""


def _body(p, blocks: dict, printer, lang: str, indent: str) -> list[str]:
    """Declarations and assignments of a plan (C: const locals; Fortran: after the declarations)."""
    if lang == "c":
        return ([f"{indent}const double {s} = {blocks[s][0]};" for s in p.blocks]
                + [f"{indent}const double {s} = {_code(printer, e)};" for s, e in p.assignments])
    return [f"{indent}{s} = {blocks[s][0]}" for s in p.blocks] + \
        [f"{indent}{s} = {_wrap(_code(printer, e))}" for s, e in p.assignments]


def _f_locals(p) -> list[str]:
    """Fortran declarations of a plan's blocks and temporaries, eight names a line."""
    names = [str(s) for s in p.blocks] + [str(s) for s, _ in p.assignments]
    return [f"    real(c_double) :: {', '.join(names[i:i + 8])}" for i in range(0, len(names), 8)]


def _wrap(text: str) -> str:
    """FCodePrinter's own continuation lines, re-indented."""
    return text.replace("&\n      ", "&\n        ")


def render_c(model: DerivedModel) -> dict[str, str]:
    """{'roughdisks_<model>.h': ..., 'roughdisks_<model>.c': ...}."""
    name = model.config.name
    printer, blocks = _C(), _blocks(model, "c")
    per_output, p, ops = _plans(model, blocks)
    defs, protos = [], []
    for out, (q, doc) in per_output.items():
        sig = f"double roughdisks_{name}_{out}(double epsilon, double concentration, double Co)"
        protos.append("/* " + "\n   ".join(textwrap.wrap(doc, 96)) + f" */\n{sig};\n")
        unused = [] if q.uses_concentration else ["    (void)concentration;", "    (void)Co;"]
        defs.append(f"{sig}\n{{\n" + "\n".join(unused + _body(q, blocks, printer, "c", "    "))
                    + f"\n    return {_code(printer, q.results[0])};\n}}\n")
    names = list(per_output)
    args = ", ".join(f"double *{n}" for n in names)
    sig = (f"void roughdisks_{name}_evaluate(size_t n, const double *epsilon_, const double *concentration_, "
           f"double Co, {args})")
    protos.append(f"/* Every output at n points (arrays of length n; a NULL output is skipped),\n"
                  f"   sharing common subexpressions. */\n{sig};\n")
    loop = ["    for (size_t i = 0; i < n; ++i) {", "        const double epsilon = epsilon_[i];",
            "        const double concentration = concentration_[i];",
            *_body(p, blocks, printer, "c", "        "),
            *(f"        if ({o}) {o}[i] = {_code(printer, e)};" for o, e in zip(names, p.results)),
            "    }"]
    defs.append(f"{sig}\n{{\n" + "\n".join(loop) + "\n}\n")
    guard = f"ROUGHDISKS_{name.upper()}_H"
    banner = _banner(model, "c", " *", ops)
    header = (f"/*\n{banner} */\n#ifndef {guard}\n#define {guard}\n\n#include <stddef.h>\n\n"
              + "\n".join(protos) + f"\n#endif /* {guard} */\n")
    series = _series(model, "c")
    source = (f"/*\n{banner} */\n#include <math.h>\n#include <stddef.h>\n\n#include \"roughdisks_{name}.h\"\n\n"
              + "".join(s + "\n" for s in series) + (C_CLENSHAW + "\n" if series else "") + "\n".join(defs))
    return {f"roughdisks_{name}.h": header, f"roughdisks_{name}.c": source}


def render_fortran(model: DerivedModel) -> dict[str, str]:
    """{'roughdisks_<model>.f90': module roughdisks_<model>}."""
    name = model.config.name
    printer, blocks = _F(), _blocks(model, "fortran")
    per_output, p, ops = _plans(model, blocks)
    defs = []
    for out, (q, doc) in per_output.items():
        args = "epsilon, concentration, Co" if q.uses_concentration else "epsilon"
        decl = [f"    real(c_double), intent(in) :: {args}", "    real(c_double) :: res", *_f_locals(q)]
        comment = "".join(f"  ! {ln}\n" for ln in textwrap.wrap(doc, 96))
        defs.append(f"{comment}  elemental function {out}({args}) result(res)\n" + "\n".join(decl) + "\n"
                    + "\n".join(_body(q, blocks, printer, "fortran", "    "))
                    + f"\n    res = {_wrap(_code(printer, q.results[0]))}\n  end function {out}\n")
    names = list(per_output)
    decl = ["    real(c_double), intent(in) :: epsilon, concentration, Co",
            *(f"    real(c_double), intent(out) :: {n}" for n in names), *_f_locals(p)]
    arglist = ", &\n      ".join(["epsilon, concentration, Co", *(", ".join(names[i:i + 4])
                                                               for i in range(0, len(names), 4))])
    defs.append("  ! Every output at once, sharing common subexpressions.\n"
                f"  elemental subroutine evaluate({arglist})\n" + "\n".join(decl) + "\n"
                + "\n".join(_body(p, blocks, printer, "fortran", "    ")) + "\n"
                + "".join(f"    {o} = {_wrap(_code(printer, e))}\n" for o, e in zip(names, p.results))
                + "  end subroutine evaluate\n")
    series = _series(model, "fortran")
    public = ", &\n    ".join(", ".join(names[i:i + 5]) for i in range(0, len(names), 5))
    text = (_banner(model, "fortran", "!", ops) + f"module roughdisks_{name}\n"
            "  use, intrinsic :: iso_c_binding, only: c_double\n  implicit none\n  private\n"
            f"  public :: {public}, &\n    evaluate\n" + "".join(series)
            + "\ncontains\n\n" + (F_CLENSHAW + "\n" if series else "") + "\n".join(defs)
            + f"\nend module roughdisks_{name}\n")
    return {f"roughdisks_{name}.f90": text}


RENDER = {"c": render_c, "fortran": render_fortran}
