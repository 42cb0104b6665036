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
# # Collision averages: the report's truncated series against the exact averages
#
# Steps 3–4 (`roughdisks.derivation.averaging`, `.averages`). Averages are uniform
# over θ ∈ [0, π] and α ∈ [−α2, α2] with α2 = arccos(R sin 2θ), R = Dγ/(2√2 v′).

# %%
import numpy as np
import sympy as sp
import matplotlib.pyplot as plt

from roughdisks.derivation import averaging
from roughdisks.derivation.closure import collision_averages, r
from roughdisks.derivation.config import EXACT, PAPER, ModelConfig
from roughdisks.derivation.symbols import epsilon
from roughdisks.derivation import special
from roughdisks.notebook import show

# %% [markdown]
# ## The collision domain
# A collision needs V_AN > 0, so α lies between ±α2(θ). The report linearises
# asin (eq 17): α2 ≈ π/2 − R sin 2θ.

# %%
theta = np.linspace(0, np.pi, 400)
fig, ax = plt.subplots(figsize=(6.5, 3.8))
for R, c in zip((0.2, 0.5, 0.8, 0.99), ("C0", "C1", "C2", "C3")):
    ax.plot(theta, np.arccos(R * np.sin(2 * theta)), c, label=f"R = {R}: exact (eq 15)")
    ax.plot(theta, np.pi / 2 - R * np.sin(2 * theta), c + "--", lw=0.8)
ax.set_xlabel("θ")
ax.set_ylabel("α2")
ax.set_title("dashed: linear asin (eq 17)")
ax.legend(fontsize=7)
fig.tight_layout()

# %% [markdown]
# ## The averages in each model
# Per unit mass, in powers of r = Dγ/v′ (so r² = 8R²). Under `paper` (four-term
# Maclaurin polynomials at the multiple angles kα2, truncated after R²):

# %%
paper = collision_averages(PAPER)
for name in ("dM1", "dM2", "dE", "w2"):
    show(sp.Eq(sp.Symbol(name), sp.N(sp.collect(getattr(paper, name), [r, epsilon]), 5)))

# %% [markdown]
# Exactly, ΔM1, ΔE and w′² are polynomials in R (the θ → π − θ parity removes
# every asin and square-root term); ΔM2 keeps three integrals, summed as
# hypergeometric series.

# %%
exact = collision_averages(EXACT)
for name in ("dM1", "dM2", "dE", "w2"):
    show(sp.Eq(sp.Symbol(name), sp.collect(getattr(exact, name), [r, epsilon])))
for kind, a, b in (("asin", 2, 1), ("asin", 0, 1), ("sqrt", 1, 0)):
    t0, up, low = special.hypergeometric_form(kind, a, b)
    print(f"J_{kind}({a}, {b}, R) = {t0} * R^{1 if kind == 'asin' else 0} * pFq({up}; {low}; R^2)")

# %% [markdown]
# ## Where the printed coefficients come from
# The Maclaurin polynomial of sin evaluated at 2α2 ≈ π is −0.0752, not 0. That
# single number moves ⟨sin²α⟩ from ½ to 0.512 (eq 29's 1.024) and the v′² terms of
# ΔE from 7/18, ¼ to 0.386, 0.244 (eq 32).

# %%
sin4 = averaging.maclaurin_sin(sp.pi, 4)
print("sin_4(pi) =", sp.N(sin4, 6))
print("1 - sin_4(pi)/pi =", sp.N(1 - sin4 / sp.pi, 6), "(eq 29 prints 1.024)")
print("7/18 + sin_4(pi)/(9 pi) =", sp.N(sp.Rational(7, 18) + sin4 / (9 * sp.pi), 6), "(eq 32 prints 0.386)")
print("1/4 + sin_4(pi)/(4 pi) =", sp.N(sp.Rational(1, 4) + sin4 / (4 * sp.pi), 6), "(eq 32 prints 0.244)")

# %% [markdown]
# ## ΔM2 against R: truncated series and exact

# %%
Rs = np.linspace(0.01, 0.95, 60)
fig, ax = plt.subplots(figsize=(6.5, 3.8))
f_exact = special.lambdify_mp((r, epsilon), exact.dM2)
ax.plot(Rs, [float(f_exact(2 * np.sqrt(2) * R, 0.8)) for R in Rs], "k", lw=2, label="exact")
for order in (2, 4, 8):
    cfg = ModelConfig(name=f"series_r{order}", trig="exact", asin="exact", r_order=order)
    f = sp.lambdify((r, epsilon), collision_averages(cfg).dM2)
    ax.plot(Rs, f(2 * np.sqrt(2) * Rs, 0.8), "--", label=f"series to R^{order}")
ax.plot(Rs, sp.lambdify((r, epsilon), paper.dM2)(2 * np.sqrt(2) * Rs, 0.8), ":", label="paper")
ax.set_xlabel("R")
ax.set_ylabel("ΔM2 / (m v′), ε = 0.8")
ax.legend()
fig.tight_layout()

# %% [markdown]
# ## Every printed coefficient beside the derived one
# (`roughdisks coefficients`; the "from printed" column recomputes eq 33–38 from
# the report's own printed eq 23, 25, 29 and 32.)

# %%
from roughdisks import coefficients

for row in coefficients.table("paper"):
    print(f"{row['key']:<26} printed {row['printed']:>8}  derived {row['derived']:>10.6g}  "
          f"from printed {row['from_printed']:>8.4g}  {row['status']}")
