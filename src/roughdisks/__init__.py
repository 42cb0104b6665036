"""roughdisks: constitutive relations of rapid granular flow of rough disks.

Derived symbolically (``roughdisks.derivation``) from Shen & Hopkins,
*Constitutive relations for a planar, simple shear flow of rough disks*, and
evaluated through generated numpy code (``roughdisks.generated``).
"""

from .api import CO_DEFAULT, Derivatives, Result, Stresses, derivatives, evaluate, stresses
from .models import available_models, load_model
from .rheology import Rheology, rheology

__all__ = ["CO_DEFAULT", "Derivatives", "Result", "Rheology", "Stresses", "available_models", "derivatives",
           "evaluate", "load_model", "rheology", "stresses"]
__version__ = "0.1.0"
