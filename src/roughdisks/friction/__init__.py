"""The run-time path of model "exact": Walton's contact law (friction mu, roughness B,
inertia K) and the closure choices (weighting, distribution, spins, rate).

The generated modules hold the closed-form alpha integrals of every average:
``generated/walton.py`` (or ``walton_flux.py``) per piece of the collision arc
(derivation/friction.py), ``generated/maxwell.py`` (``maxwell_flux.py``) the
Gaussian averages at one theta with the report's law (derivation/maxwell.py),
``generated/maxwell_walton.py`` (``maxwell_walton_flux.py``) those with Walton's
law as linear combinations of Gaussian wedge moments (derivation/maxwell_walton.py,
:func:`wedge_moments`, :class:`MaxwellWaltonAverages`).  What depends on the
numbers is done here, in one module per concern (:mod:`.choices`, :mod:`.geometry`, :mod:`.quadrature`,
:mod:`.distributions`, :mod:`.balance`, :mod:`.series`, :mod:`.tables`,
:mod:`.spin_tables`, :mod:`.kept`, :mod:`.path`); this package re-exports their public
names:

1. :func:`pieces` -- plane geometry: at each theta the sticking cone
   |g| <= k V_AN cuts the collision arc into at most five sticking and sliding
   pieces, each as its midpoint and half-width, the widths next to the arc's
   edges found from chords so that the thin sliding pieces of large mu keep
   their digits.
2. :func:`mean_averages` -- dM1, dM2, dE with the mean spins (A5): the theta
   integrand is analytic (the cone's apex R(sin 2theta, cos 2theta) lies inside
   the unit circle for R < 1), so one Gauss-Legendre rule on [0, pi] up to
   R_SMOOTH; above it (Enskog's rate at small epsilon) the panels of step 3.
3. :func:`spin_average` and :func:`fluct_averages` -- the eq 9 average and the
   averages with fluctuating spins, over the spin-sign pairs.  For s_A = s_B the
   apex moves by -/+ w and may leave the circle: the pieces then change at angles
   theta known in closed form, which split the theta range into panels
   (:func:`_panels`).
4. :class:`Averages`, :class:`MaxwellAverages` -- the three averages the closure
   needs, for either distribution, in one set of units.
5. :func:`solve` -- eq 14 by Chandrupatla's bracketing method in R, eq 9 by a
   secant in w^2 (coupled, with fluctuating spins); once per distinct
   (epsilon, mu, B, K).
6. :func:`outputs` -- the constitutive relations, free-path or Enskog stresses;
   a large batch at mu = inf from Chebyshev tables in epsilon (:func:`_table`), at
   finite mu with the mean spins from tables in (epsilon, cone angle) of R and the
   averages (:func:`_plane`, :func:`_below_one_fit`) and of w where they hold it
   (:func:`_tabled_spins`, :func:`_inside_fit`, :func:`_outside_fit`,
   :func:`_low_fit`); the per-law values of recent distinct sets kept for later calls
   (:data:`_KEPT`); one point of Python numbers in float arithmetic (:func:`point`).

Units inside: sqrt(2) v' = 1 and D = 1, so D gamma = 2 R and w = w' D / (sqrt(2) v').
"""

from __future__ import annotations

from .choices import Choices
from .geometry import MU_CAP, STICK_ALL, cone, pieces, cone_angle
from .quadrature import (R_SMOOTH, THIN, fluct_averages, mean_averages, needs_panels, pair_sums, spin_average,
                         wedge_moments)
from .distributions import BATCH, Averages, MaxwellAverages, MaxwellWaltonAverages, averages_for
from .balance import R_MAX, R_LOW, R_STEP_TOL, W_STEP_TOL, exerts_torque, steady_spins, solve
from .series import TABLE_TAIL
from .spin_tables import OUTSIDE_EPS, OUTSIDE_DEGREE, INSIDE_DEGREE, LOW_DEGREE
from .tables import TABLE_MIN_DISTINCT, TABLE_DEGREE, ODD, PLANE_DEGREE, PLANE_R_MIN, BELOW_ONE_DEGREE, CURVE_DEGREE
from .kept import KEEP
from .path import henderson_g0, forget, SPIN_OUTPUTS, outputs, point

__all__ = [
    "Choices", "MU_CAP", "STICK_ALL", "cone", "pieces", "cone_angle", "R_SMOOTH", "THIN", "mean_averages",
    "needs_panels", "pair_sums", "spin_average", "fluct_averages", "wedge_moments", "BATCH", "Averages",
    "MaxwellAverages", "MaxwellWaltonAverages", "averages_for", "R_MAX", "R_LOW", "R_STEP_TOL", "W_STEP_TOL",
    "exerts_torque", "steady_spins", "solve", "TABLE_TAIL", "OUTSIDE_EPS", "OUTSIDE_DEGREE", "INSIDE_DEGREE",
    "LOW_DEGREE", "TABLE_MIN_DISTINCT", "TABLE_DEGREE", "ODD", "PLANE_DEGREE", "PLANE_R_MIN",
    "BELOW_ONE_DEGREE", "CURVE_DEGREE", "KEEP", "henderson_g0", "forget", "SPIN_OUTPUTS", "outputs", "point",
]
