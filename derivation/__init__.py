"""The SymPy derivation of the Shen & Hopkins constitutive relations.

A pipeline of small pure steps, one per idea of the report:

1. :mod:`.collision`   -- A1a-f solved for the post-collision state (A2a-f)
2. :mod:`.kinematics`  -- mean spin (eq 4-6) and pre-collision velocities (A4)
3. :mod:`.averaging`   -- the theta-alpha collision average (eq 15-17, App. A)
4. :mod:`.averages`    -- dM1, dM2, w'^2, dE (eq 19-32)
5. :mod:`.closure`     -- v', w', stresses, Tr/Tt (eq 10-14, 33-38)

then :mod:`.report_forms` (the printed forms) and :mod:`.codegen` (numpy
modules).  All approximation choices travel in one
:class:`~.config.ModelConfig`.

The names below are loaded on first use (PEP 562), so that importing a SymPy-free
module of this package (:mod:`.chebyshev`, whose Clenshaw sums the run-time tables
share with the generated code) does not import SymPy.
"""

import importlib

#: name -> the module of this package that defines it
_WHERE = {
    "MODELS": "config", "PAPER": "config", "ModelConfig": "config",
    "DerivedModel": "closure", "derive": "model", "render_model": "codegen",
    "diff_files": "writer", "render_all": "writer", "write_files": "writer",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)


def __dir__():
    return sorted(set(globals()) | set(_WHERE))
