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
# # Constitutive relations: v′, w′, T21*, T22*, Tr/Tt; `paper` against `exact`
#
# Step 5 (`roughdisks.derivation.closure`) and the generated code, through the
# public API `roughdisks.evaluate`.

# %%
import numpy as np
import matplotlib.pyplot as plt

import roughdisks
from roughdisks import errata
from roughdisks.derivation.closure import collision_averages, coefficient_blocks, constitutive_relations
from roughdisks.derivation.config import PAPER
from roughdisks.notebook import show

named, _ = coefficient_blocks(collision_averages(PAPER))
relations = constitutive_relations(named, PAPER)
for sym, value in relations.intermediates:
    show(sym, value)
for name, value in relations.outputs.items():
    print(name, "=", value)

# %% [markdown]
# ## Against ε (C = 0.5)

# %%
eps = np.linspace(0, 1, 201)
fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
for model, style in (("paper", "--"), ("exact", "-")):
    res = roughdisks.evaluate(eps, 0.5, model=model)
    axes[0].plot(eps, res.v_prime, style, label=f"v′/(Dγ) {model}")
    axes[0].plot(eps, res.w_prime, style, label=f"w′/γ {model}")
    axes[1].plot(eps, res.T21_star, style, label=f"T21* {model}")
    axes[1].plot(eps, res.T22_star, style, label=f"T22* {model}")
    axes[2].plot(eps, res.Tr_over_Tt, style, label=model)
for ax, title in zip(axes, ("fluctuations", "stresses at C = 0.5", "Tr/Tt")):
    ax.set_xlabel("ε")
    ax.set_title(title)
    ax.legend(fontsize=7)
fig.tight_layout()

# %% [markdown]
# ## Against C (the layout of the report's Figure 7), ε = 0.8

# %%
C = np.linspace(0.05, 0.85, 200)
fig, ax = plt.subplots(figsize=(6, 4))
for model, style in (("paper", "--"), ("exact", "-")):
    res = roughdisks.evaluate(0.8, C, model=model)
    ax.semilogy(C, res.T21_star, "C0" + style, label=f"T21* {model}")
    ax.semilogy(C, res.T22_star, "C1" + style, label=f"T22* {model}")
ax.set_xlabel("area concentration C")
ax.set_ylabel("T / (ρs d C D² γ²)")
ax.legend()
fig.tight_layout()

# %% [markdown]
# ## How far `paper` is from `exact`, and the errata

# %%
for row in errata.consequences():
    print(f"{row['output']:6} max relative difference {row['max_rel_diff']:.3g} at ε = {row['epsilon']:g}")
for row in errata.rows():
    if not row["verdict"].startswith(("exact", "rounding")):
        print(f"eq {row['eq']:4} {row['printed']:>8}  {row['verdict']}")
