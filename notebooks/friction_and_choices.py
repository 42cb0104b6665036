# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Finite friction and the closure choices, step by step
#
# Walton's law (`roughdisks.derivation.friction`) and the closure choices of
# `docs/assumptions.md`: the sliding collision, the sticking cone on the circle of
# fluctuation directions, the pieces of the collision arc, then the outputs
# against μ and the distribution question.

# %%
import importlib
import math

import matplotlib.pyplot as plt
import numpy as np

import roughdisks
from roughdisks import friction
from roughdisks.derivation import friction as walton
from roughdisks.derivation.collision import solve_sliding_collision
from roughdisks.derivation.symbols import V_BN_s, V_BP_s, omega_B_s
from roughdisks.notebook import show

# %% [markdown]
# ## The sliding collision and the sticking cone
# A1a–e with the tangential impulse s μ times the normal one, solved by SymPy;
# a sticking contact (A2a–f) takes J_t/m = a g and every contact J_n/m = b V_AN,
# so it sticks while a |g| ≤ μ b V_AN.

# %%
sliding = solve_sliding_collision()
show(sliding[V_BN_s], sliding[V_BP_s], sliding[omega_B_s])
a, b = walton.contact_law()
show(a, b)

# %% [markdown]
# ## The pieces of the collision arc at one θ
# On the circle (cos α, sin α) a pair collides right of x0 = R sin 2θ; the sticking
# set is the cone with apex (x0, y0) and slope μ b / a. Plane geometry cuts the arc
# into at most five pieces (`roughdisks.friction.pieces`).

# %%
R, theta, eps, mu, K, B = 0.6, 0.4, 0.8, 0.3, 0.5, 0.0
x0, y0 = R * math.sin(2 * theta), R * math.cos(2 * theta)
cphi, sphi = friction.cone(importlib.import_module("roughdisks.generated.walton"),
                           np.array(eps), np.array(mu), np.array(K), np.array(B))
mid, half, sticks, sign = friction.pieces(np.array([x0]), np.array([y0]), cphi[None], sphi[None])
fig, ax = plt.subplots(figsize=(4.6, 4.6))
t = np.linspace(0, 2 * np.pi, 400)
ax.plot(np.cos(t), np.sin(t), color="0.8")
for m, h, st in zip(mid[0], half[0], sticks[0]):
    if h > 0:
        al = np.linspace(m - h, m + h, 50)
        ax.plot(np.cos(al), np.sin(al), lw=4, color="tab:green" if st else "tab:red")
for tau in (1, -1):
    ax.plot([x0, x0 + 2 * float(cphi)], [y0, y0 + 2 * tau * float(sphi)], "k--", lw=0.8)
ax.plot([x0], [y0], "ko")
ax.set_xlim(-1.2, 1.2), ax.set_ylim(-1.2, 1.2), ax.set_aspect("equal")
ax.set_title("sticking (green) and sliding (red) pieces")
plt.show()

# %% [markdown]
# ## The outputs against μ
# `evaluate(..., model="exact", mu=...)`; μ → ∞ is the report's law.

# %%
mus = np.logspace(-2, 1, 16)
fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
for e in (0.6, 0.8, 1.0):
    res = roughdisks.evaluate(e, 0.5, model="exact", mu=mus)
    axes[0].semilogx(mus, res.Tr_over_Tt, label=f"ε = {e}")
    axes[1].semilogx(mus, res.T21_star, label=f"ε = {e}")
axes[0].set_ylabel("Tr / Tt"), axes[1].set_ylabel("T21* at C = 0.5")
for ax in axes:
    ax.set_xlabel("μ"), ax.legend()
plt.tight_layout()
plt.show()

# %% [markdown]
# ## Does the distribution matter?
# Constant magnitude against Maxwellian, everything else fixed: under the report's
# uniform weighting only T22* changes; under the flux weighting everything does.

# %%
eps = np.linspace(0, 1, 11)
for w in ("uniform", "flux"):
    c = roughdisks.evaluate(eps, 0.5, model="exact", weighting=w)
    m = roughdisks.evaluate(eps, 0.5, model="exact", weighting=w, distribution="maxwellian")
    print(w, {k: f"{np.min(getattr(m, k) / getattr(c, k) - 1):+.3f} .. {np.max(getattr(m, k) / getattr(c, k) - 1):+.3f}"
              for k in ("v_prime", "T21_star", "T22_star", "Tr_over_Tt")})

# %% [markdown]
# ## Maxwellian fluctuations with Walton's law
# With Gaussian fluctuations the sticking set is a wedge |g| <= k V_AN of the
# (V_AN, g) plane. The derivation averages the Gaussian spins out given (V_AN, g),
# which leaves polynomials in V_AN and g on each wedge (derivation/maxwell_walton.py).
# Here is the eq 9 integrand on the sticking wedge, then Tr/Tt against μ for both
# distributions.

# %%
from roughdisks.derivation import maxwell_walton
from roughdisks.derivation.config import MAXWELL_WALTON

stick = maxwell_walton.integrands(MAXWELL_WALTON, "spin")["stick"]["spin"]
show(stick)

# %%
fig, ax = plt.subplots(figsize=(5, 3.5))
for d in ("constant", "maxwellian"):
    res = roughdisks.evaluate(0.8, 0.5, model="exact", weighting="flux", distribution=d, mu=mus)
    ax.semilogx(mus, res.Tr_over_Tt, label=d)
ax.set_xlabel("μ"), ax.set_ylabel("Tr / Tt at ε = 0.8 (flux weighting)"), ax.legend()
plt.show()
