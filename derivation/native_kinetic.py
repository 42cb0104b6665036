"""The kinetic model and its rheology in C99 and Fortran 2008 (``roughdisks_kinetic.{c,h}``,
``roughdisks_kinetic.f90``).

Two parts.  The per-contact-angle functions -- contact (a, b), gaussian (the Gaussian
of the approach at one angle) and averages (each collision quantity's average,
linear in the wedge moments) -- are printed here from the same SymPy expressions as
``generated/kinetic.py`` (:mod:`.kinetic`; the same canonical CSE, SymPy's C99 and
Fortran printers of :mod:`.native`).  The run time -- the Gaussian's wedge moments
(erfc), the trapezoidal contact-angle rule, the damped Newton solve of
:mod:`roughdisks.kinetic` and the rheology of :mod:`roughdisks.rheology` -- is
hand-written once per language in ``derivation/templates/kinetic_runtime.*``, which
this module fills: ``@NAME@`` markers become the generated functions, constants
(node counts, the Gauss-Legendre nodes as round-trip literals from numpy) and every
call of a generated function.  The calls are printed from the derivation's own
argument lists (:data:`.kinetic.GAUSSIAN_ARGS`, :data:`.kinetic.AVERAGES_ARGS`), each
argument a run-time variable of the same name (a gaussian() output: its slot of the
array ``g``); arguments the expressions never read are left out of both the
function and its call (C's and Fortran's warnings of unused arguments).
"""

from __future__ import annotations

import functools
import re
import textwrap
from pathlib import Path

import numpy as np
import sympy as sp

from . import kinetic
from .friction import contact_law
from .native import _C, _F, _c_literal, _f_literal, _wrap

TEMPLATES = Path(__file__).resolve().parent / "templates"
#: the outputs of contact(): J_t/m = a g (sticking), J_n/m = b V_AN
CONTACT_OUTPUTS = ("a", "b")
CONTACT_ARGS = ("epsilon", "K", "B")


@functools.lru_cache(maxsize=1)
def expressions() -> dict:
    """name -> (arguments, {output: SymPy expression}) of the three generated functions;
    the wedge moments N<p><q>_<region> as entries N_<region>[i] of one array per region."""
    a, b = contact_law()
    n = len(kinetic.MONOMIALS)
    index = {s: sp.IndexedBase(f"N_{region}", shape=(n,))[i] for region in ("stick", "slide", "signed")
             for i, s in enumerate(kinetic.moment_symbols(region).values())}
    averages = {k: e.xreplace(index) for k, e in kinetic.wedge_averages().items()}
    return {"contact": (CONTACT_ARGS, dict(zip(CONTACT_OUTPUTS, (a, b)))),
            "gaussian": (kinetic.GAUSSIAN_ARGS, kinetic.gaussian_parameters()),
            "averages": (kinetic.AVERAGES_ARGS, averages)}


def _read(exprs: dict) -> set[str]:
    """The names an output reads (an array entry N_<region>[i]: N_<region>)."""
    names = set()
    for e in exprs.values():
        names |= {str(s) for s in e.free_symbols if not isinstance(s, sp.Indexed)}
        names |= {str(x.base) for x in e.atoms(sp.Indexed)}
    return names


def _used(name: str) -> tuple:
    args, exprs = expressions()[name]
    read = _read(exprs)
    return tuple(a for a in args if a in read)


def _slot(prefix: str, out: str) -> str:
    return f"{prefix}_{out}"


def _function(name: str, lang: str) -> tuple[str, int]:
    """One generated function: CSE temporaries, then each output into its slot of ``res``."""
    _, exprs = expressions()[name]
    args = _used(name)
    prefix = {"contact": "AB", "gaussian": "G", "averages": "I"}[name]
    printer = _C() if lang == "c" else _F()
    replacements, reduced = sp.cse(list(exprs.values()), symbols=sp.numbered_symbols("x"), order="canonical")
    ops = int(sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced))
    arrays = [a for a in args if a.startswith("N_")]
    size = f"RD_N{prefix}"
    if lang == "c":
        params = ", ".join(f"const double {a}[RD_NMONOMIALS]" if a in arrays else f"double {a}" for a in args)
        lines = [f"static void rd_{name}({params}, double res[{size}])", "{"]
        lines += [f"    const double {s} = {printer.doprint(e)};" for s, e in replacements]
        lines += [f"    res[{_slot(prefix, o)}] = {printer.doprint(e)};" for o, e in zip(exprs, reduced)]
        return "\n".join(lines) + "\n}\n", ops
    scalars = [a for a in args if a not in arrays]
    lines = [" &\n      ".join(textwrap.wrap(f"  pure subroutine rd_{name}({', '.join(args)}, res)", 100,
                                       break_long_words=False))]
    lines += [f"    real(c_double), intent(in) :: {', '.join(scalars[i:i + 8])}" for i in range(0, len(scalars), 8)]
    lines += [f"    real(c_double), intent(in) :: {a}(0:RD_NMONOMIALS - 1)" for a in arrays]
    lines.append(f"    real(c_double), intent(out) :: res({size})")
    temps = [str(s) for s, _ in replacements]
    lines += [f"    real(c_double) :: {', '.join(temps[i:i + 8])}" for i in range(0, len(temps), 8)]
    lines += [f"    {s} = {_wrap(printer.doprint(e))}" for s, e in replacements]
    lines += [f"    res({_slot(prefix, o)}) = {_wrap(printer.doprint(e))}" for o, e in zip(exprs, reduced)]
    return "\n".join(lines) + f"\n  end subroutine rd_{name}\n", ops


def _call(name: str, lang: str, result: str) -> str:
    """The call of a generated function, its arguments printed from the derivation's list:
    a gaussian() output is read from its slot of ``g``, any other argument is the run-time
    variable of its name."""
    outputs = expressions()["gaussian"][1]
    args = [(f"g[G_{a}]" if lang == "c" else f"g(G_{a})") if a in outputs else a for a in _used(name)]
    if lang == "c":
        return f"rd_{name}({', '.join(args)}, {result});"
    lines = textwrap.wrap(f"call rd_{name}({', '.join(args)}, {result})", 100, break_long_words=False)
    return " &\n          ".join(lines)


def _constants(lang: str) -> str:
    """Slot indices of the generated functions' outputs, the monomials and the rules' nodes."""
    x, w = np.polynomial.legendre.leggauss(kinetic.KINETIC.wedge_nodes)
    p = [m[0] for m in kinetic.MONOMIALS]
    q = [m[1] for m in kinetic.MONOMIALS]
    slots = [(prefix, list(expressions()[name][1])) for name, prefix in
             (("contact", "AB"), ("gaussian", "G"), ("averages", "I"))]
    degree = max(a + b for a, b in kinetic.MONOMIALS)
    if lang == "c":
        lit = _c_literal
        out = [f"enum {{ {', '.join(f'{_slot(pre, o)} = {i}' for i, o in enumerate(outs))}, RD_N{pre} = {len(outs)} }};"
               for pre, outs in slots]
        out += [f"enum {{ RD_NMONOMIALS = {len(p)}, RD_DEGREE = {degree}, "
                f"RD_ANGLE_NODES = {kinetic.KINETIC.angle_nodes}, RD_WEDGE_NODES = {len(x)} }};",
                f"/* the wedge moments' monomials g_n^p u_t^q (derivation/kinetic.py, MONOMIALS) */",
                f"static const int RD_P[RD_NMONOMIALS] = {{{', '.join(map(str, p))}}};",
                f"static const int RD_Q[RD_NMONOMIALS] = {{{', '.join(map(str, q))}}};",
                "/* Gauss-Legendre nodes and weights on [-1, 1] (numpy.polynomial.legendre.leggauss) */",
                "static const double RD_GL_X[RD_WEDGE_NODES] = {\n" + "".join(f"    {lit(v)},\n" for v in x) + "};",
                "static const double RD_GL_W[RD_WEDGE_NODES] = {\n" + "".join(f"    {lit(v)},\n" for v in w) + "};"]
        return "\n".join(out) + "\n"
    lit = _f_literal

    def params(items):
        return "".join(f"  integer, parameter :: {', '.join(items[i:i + 6])}\n" for i in range(0, len(items), 6))

    out = "".join(params([f"{_slot(pre, o)} = {i + 1}" for i, o in enumerate(outs)] + [f"RD_N{pre} = {len(outs)}"])
                  for pre, outs in slots)
    out += params([f"RD_NMONOMIALS = {len(p)}", f"RD_DEGREE = {degree}",
                   f"RD_ANGLE_NODES = {kinetic.KINETIC.angle_nodes}", f"RD_WEDGE_NODES = {len(x)}"])
    out += "  ! the wedge moments' monomials g_n^p u_t^q (derivation/kinetic.py, MONOMIALS)\n"
    out += f"  integer, parameter :: RD_P(RD_NMONOMIALS) = [{', '.join(map(str, p))}]\n"
    out += f"  integer, parameter :: RD_Q(RD_NMONOMIALS) = [{', '.join(map(str, q))}]\n"
    out += "  ! Gauss-Legendre nodes and weights on [-1, 1] (numpy.polynomial.legendre.leggauss)\n"
    for name, v in (("RD_GL_X", x), ("RD_GL_W", w)):
        out += f"  real(c_double), parameter :: {name}(RD_WEDGE_NODES) = [ &\n" + ", &\n".join(
            f"    {lit(t)}" for t in v) + " ]\n"
    return out


def _banner(lang: str, comment: str, ops: dict) -> str:
    cfg = kinetic.KINETIC
    lines = [
        "-" * 75,
        f"GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang {lang}",
        f"Model: {cfg.name} ({cfg.key()})",
        f"SymPy {sp.__version__}; derivation inputs sha256: {kinetic.inputs_hash(cfg)}",
        "Operation count (after CSE): " + ", ".join(f"{k}: {v}" for k, v in ops.items()),
        "-" * 75,
        "The kinetic model (Enskog's dense-gas theory of rough disks, an anisotropic Gaussian)",
        "and its rheology for solvers: the generated per-angle functions (derivation/kinetic.py)",
        f"and the run time of derivation/templates/kinetic_runtime.{'c' if lang == 'c' else 'f90'}.",
    ]
    return "".join(f"{comment} {ln}".rstrip() + "\n" for ln in lines)


def _fill(template: str, values: dict) -> str:
    def sub(m):
        if m.group(1) not in values:
            raise KeyError(f"unknown template marker @{m.group(1)}@")
        return values[m.group(1)]
    return re.sub(r"@([A-Z_]+)@", sub, template)


def render(lang: str) -> dict[str, str]:
    """File name -> text of the kinetic model's C (``.h``, ``.c``) or Fortran (``.f90``) code."""
    funcs, ops = [], {}
    for name in ("contact", "gaussian", "averages"):
        text, ops[name] = _function(name, lang)
        funcs.append(text)
    calls = {"CALL_CONTACT": _call("contact", lang, "ab"), "CALL_GAUSSIAN": _call("gaussian", lang, "g"),
             "CALL_AVERAGES": _call("averages", lang, "q")}
    if lang == "c":
        banner = f"/*\n{_banner('c', ' *', ops)} */\n"
        values = {"BANNER": banner, "CONSTANTS": _constants("c"), "GENERATED": "\n".join(funcs), **calls}
        return {name: _fill((TEMPLATES / f"kinetic_runtime{suffix}").read_text(encoding="utf-8"), values)
                for name, suffix in (("roughdisks_kinetic.h", ".h"), ("roughdisks_kinetic.c", ".c"))}
    values = {"BANNER": _banner("fortran", "!", ops), "CONSTANTS": _constants("fortran"),
              "GENERATED": "\n".join(funcs), **calls}
    return {"roughdisks_kinetic.f90": _fill((TEMPLATES / "kinetic_runtime.f90").read_text(encoding="utf-8"), values)}
