"""The three averages the closure needs (mean spins, fluctuating spins, eq 9), for
either distribution, in one set of units (sqrt(2) v' = D = 1), in batches of bounded memory.
"""

from __future__ import annotations

import numpy as np

from .geometry import MU_CAP, cone
from .quadrature import _sums, _theta_rule, fluct_averages, mean_averages, spin_average, wedge_moments


#: points per batch of the theta-alpha averages (:class:`Averages`): their arrays take
#: about 0.85 MB per point for the constant distribution's panels (0.22 MB for the
#: Maxwellian's), so a batch of 10^5 distinct sets would need some 85 GB at once; in
#: batches of 64 the peak stays near 55 MB, and batches of 32-256 points cost the same
#: per point as one of 1024 (measured: 5.1-5.6 against 6.1 ms per eq 9 and fluctuating
#: average)
BATCH = 64


class Averages:
    """The three averages the closure needs, at points ``i`` (an index array) of the
    parameter arrays, in units sqrt(2) v' = D = 1: ``mean(R, i)`` (dM1, dM2, dE with
    the mean spins), ``fluct(R, w, i)`` (the same over the spin fluctuations) and
    ``spin(R, w, i)`` (the eq 9 average); each in batches of at most BATCH points."""

    def __init__(self, gen, eps, mu, K, B):
        self.gen, self.eps, self.mu, self.K, self.B = gen, eps, mu, K, B

    def _p(self, i):
        return self.eps[i], self.mu[i], self.K[i], self.B[i]

    @staticmethod
    def _batched(average, i, *values):
        """average(*values, i) over batches of BATCH points, joined."""
        i = np.asarray(i)
        if i.size <= BATCH:
            return average(*values, i)
        values = [np.broadcast_to(v, i.shape) for v in values]
        parts = [average(*(v[s:s + BATCH] for v in values), i[s:s + BATCH]) for s in range(0, i.size, BATCH)]
        if isinstance(parts[0], dict):
            return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        return np.concatenate(parts)

    def mean(self, R, i):
        return self._batched(self._mean, i, R)

    def fluct(self, R, w, i):
        return self._batched(self._fluct, i, R, w)

    def spin(self, R, w, i):
        return self._batched(self._spin, i, R, w)

    def _mean(self, R, i):
        return mean_averages(self.gen, R, *self._p(i))

    def _fluct(self, R, w, i):
        return fluct_averages(self.gen, R, w, *self._p(i))

    def _spin(self, R, w, i):
        return spin_average(self.gen, R, w, *self._p(i))


class MaxwellAverages(Averages):
    """Maxwellian fluctuations with the report's contact law (generated/maxwell.py, units
    v' = D = 1, converted here: velocities / sqrt 2, energies and spins^2 / 2)."""

    def _theta(self, kind, R, i, w=None):
        theta, weights = _theta_rule(self.gen.THETA_NODES)
        st, ct = np.sin(theta), np.cos(theta)
        R = np.asarray(R, dtype=float)[..., None]
        eps, _, K, B = (a[..., None] for a in self._p(i))
        H = self.gen.moments(self.gen.shift(st, ct, R))
        args = (H, st, ct, R, eps, K, B) + (() if w is None else (np.sqrt(2) * np.asarray(w)[..., None],))
        return _sums(getattr(self.gen, kind)(*args), theta, weights)

    def _units(self, a):
        """v' = 1 to sqrt(2) v' = 1: velocities / sqrt 2, energies / 2; the flux (of V_AN
        under the Gaussian density, per theta) / sqrt 2, and times 2 pi, the alpha
        measure the constant distribution's flux carries (see Averages.enskog_flux)."""
        r2 = np.sqrt(2)
        return {"dM1": a["dM1"] / r2, "dM2": a["dM2"] / r2, "dE": a["dE"] / 2, "dM1_sin": a["dM1_sin"] / r2,
                "dM2_sin": a["dM2_sin"] / r2, "flux": a["flux"] / r2 * 2 * np.pi}

    def _mean(self, R, i):
        return self._units(self._theta("mean", R, i))

    def _fluct(self, R, w, i):
        return self._units(self._theta("fluct", R, i, w))

    def _spin(self, R, w, i):
        return self._theta("spin", R, i, w)["spin"] / 2


class MaxwellWaltonAverages(Averages):
    """Maxwellian fluctuations with Walton's law (generated/maxwell_walton.py), units
    sqrt(2) v' = D = 1: at each theta the moments of the Gaussian (V_AN, g) over the
    sticking wedge |g| <= k V_AN and the two sliding wedges (:func:`wedge_moments`, in
    coordinates scaled by the standard deviations, where the cone's half-angle is
    arctan(k sigma_V / sigma_g)); theta by one Gauss-Legendre rule (the integrand is
    analytic: the wedges do not change with theta, only the Gaussian's centre)."""

    def _theta(self, kind, R, i, w=None):
        gen = self.gen
        theta, weights = _theta_rule(gen.THETA_NODES)
        st, ct = np.sin(theta), np.cos(theta)
        R = np.asarray(R, dtype=float)[..., None]
        eps, mu, K, B = (a[..., None] for a in self._p(i))
        w = 0.0 * R if w is None else np.asarray(w, dtype=float)[..., None]
        x0, y0 = gen.apex(st, ct, R)
        sx, sy = gen.scales(w)
        cphi, sphi = cone(gen, eps, mu, K, B)
        phic = np.broadcast_to(np.arctan2(sphi * sx, cphi * sy), x0.shape)
        P = (x0 / sx, np.broadcast_to(y0 / sy, x0.shape))
        scale = [sx**p * sy**q for p, q in gen.MONOMIALS]
        stick, plus, minus = (wedge_moments(gen.MONOMIALS, *P, lo, hi, gen.WEDGE_NODES)
                              for lo, hi in ((-phic, phic), (phic, np.pi / 2 + 0 * phic), (-np.pi / 2 + 0 * phic, -phic)))
        N_stick = tuple(c * m for c, m in zip(scale, stick))
        N_slide = tuple(c * (a + b) for c, a, b in zip(scale, plus, minus))
        N_signed = tuple(c * (a - b) for c, a, b in zip(scale, plus, minus))
        args = (N_stick, N_slide, N_signed, st, ct, R, eps, np.minimum(mu, MU_CAP), K, B)
        out = _sums(gen.mean(*args) if kind == "mean" else getattr(gen, kind)(*args, w), theta, weights)
        if "flux" in out:
            out["flux"] = out["flux"] * 2 * np.pi  # per unit alpha measure, as the constant distribution's
        return out

    def _mean(self, R, i):
        return self._theta("mean", R, i)

    def _fluct(self, R, w, i):
        return self._theta("fluct", R, i, w)

    def _spin(self, R, w, i):
        return self._theta("spin", R, i, w)["spin"]


def averages_for(gen, eps, mu, K, B) -> Averages:
    """The averaging class of the generated module ``gen`` (by its distribution)."""
    cls = {"maxwell": MaxwellAverages, "maxwell_walton": MaxwellWaltonAverages}.get(gen.MODEL.removesuffix("_flux"),
                                                                                    Averages)
    return cls(gen, *(np.asarray(a, dtype=float) for a in (eps, mu, K, B)))
