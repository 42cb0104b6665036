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
# # One collision: A1a–f solved into A2a–f
#
# Step 1 of the derivation (`roughdisks.derivation.collision`). Two disks A and B
# touch at contact angle θ; N points from A to B, P = k × N. The six unknowns are
# the post-collision normal and tangential velocities and the spins. The report's
# closure is A1f with B = 0 (no slip after contact); the engine keeps a tangential
# coefficient B (slip after = B × slip before) and the gyration ratio K symbolic.

# %%
import numpy as np
import sympy as sp
import matplotlib.pyplot as plt

from roughdisks.derivation import collision
from roughdisks.derivation.symbols import (
    B, D, K, V_AN, V_AP, V_BN, V_BP, epsilon, omega_A, omega_B,
)
from roughdisks.notebook import show

for eq in collision.collision_equations():
    show(eq)

# %% [markdown]
# ## The solution, and the report's A2a–f (B = 0)

# %%
solution = collision.solve_collision()
for unknown, value in solution.items():
    show(sp.Eq(unknown, sp.factor(value.subs(B, 0))))

# %% [markdown]
# With B at rest (V_B = 0) and a uniform disk (K = ½) this is A3/A5: for example
# V*_BN = (1+ε) V_AN / 2 and ω*_B = (−ω_A + 2ω_B − 2V_AP/D)/3.

# %%
at_rest = {B: 0, K: sp.Rational(1, 2), V_BN: 0, V_BP: 0}
for unknown in (collision.V_BN_s, collision.V_BP_s, collision.omega_B_s):
    show(sp.Eq(unknown, sp.factor(solution[unknown].subs(at_rest))))

# %% [markdown]
# ## The invariants
# Linear momentum and each disk's angular momentum about the contact point are
# conserved by construction (A1a–d). The kinetic energy lost is a sum of two
# squares: the normal relative velocity, weighted by 1 − ε², and the contact
# slip g, weighted by 1 − B². So it is never negative for 0 ≤ ε ≤ 1, −1 ≤ B ≤ 1,
# and vanishes for ε = 1 with B = ±1.

# %%
def kinetic(VAN, VAP, VBN, VBP, wA, wB):
    return (VAN**2 + VAP**2 + VBN**2 + VBP**2) / 2 + K * (D / 2) ** 2 * (wA**2 + wB**2) / 2


loss = sp.expand(kinetic(V_AN, V_AP, V_BN, V_BP, omega_A, omega_B)
                 - kinetic(*(solution[u] for u in collision.UNKNOWNS)))
g = collision.contact_slip(V_AP, V_BP, omega_A, omega_B)
claimed = (1 - epsilon**2) * (V_AN - V_BN) ** 2 / 4 + K * (1 - B**2) * g**2 / (4 * (1 + K))
show(sp.Eq(sp.Symbol("Delta_E"), sp.factor(claimed)))
print("loss - claimed simplifies to", sp.simplify(loss - claimed))

# %% [markdown]
# ## What K and B change
# The share of the slip energy lost, K(1 − B²)/(4(1 + K)) per unit g², against B for
# three gyration ratios (a ring K = 1, the uniform disk K = ½, a disk heavy at its centre).

# %%
b = np.linspace(-1, 1, 201)
fig, ax = plt.subplots(figsize=(6, 3.5))
for k in (0.25, 0.5, 1.0):
    ax.plot(b, k * (1 - b**2) / (4 * (1 + k)), label=f"K = {k}")
ax.set_xlabel("tangential coefficient B")
ax.set_ylabel("slip energy lost per g²")
ax.legend()
fig.tight_layout()
