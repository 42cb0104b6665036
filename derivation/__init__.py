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
"""

from .codegen import DerivedModel, derive, render_model
from .config import MODELS, PAPER, ModelConfig
from .writer import diff_files, render_all, write_files

__all__ = [
    "MODELS", "PAPER", "DerivedModel", "ModelConfig", "derive", "diff_files", "render_all",
    "render_model", "write_files",
]
