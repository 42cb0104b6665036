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
# # A shear zone of ice floes along a coast, with the kinetic rheology
#
# Wind blows along a straight coast (the x axis, the coast at y = 0, the sea at
# y > 0) and drags a field of ice floes with it; the ocean, at rest, drags them
# back (a quadratic drag), and the coast holds them still. Steady, uniform along
# the coast, the floes' velocity is u(y) along x and the x momentum balance per
# unit area is
#
#     d(sigma_xy)/dy + tau_a - rho_w C_w |u| u = 0,    u(0) = 0,  sigma_xy -> 0 far out,
#
# with sigma_xy the floes' collisional and kinetic shear stress from
# `roughdisks.rheology` for the local velocity gradient L = [[0, du/dy], [0, 0]].
# Far from the coast the floes drift freely, u = sqrt(tau_a / (rho_w C_w)); near it
# the stress carries the wind's push to the coast across a shear zone whose width
# the rheology sets.
#
# The concentration is taken uniform across the zone (a simplification: the
# normal stress sigma_yy the rheology also gives varies across the zone, and
# would redistribute the floes over a longer time).

# %%
import matplotlib.pyplot as plt
import numpy as np
from scipy.integrate import solve_bvp

import roughdisks

ice = dict(diameter=100.0, thickness=1.0, density=917.0, epsilon=0.5, mu=0.5)  # floes: m, m, kg/m^3
tau_a, rho_w, C_w = 0.1, 1026.0, 5.5e-3  # wind stress N/m^2, water density kg/m^3, drag coefficient
u_drift = np.sqrt(tau_a / (rho_w * C_w))
print(f"free drift {u_drift:.3f} m/s")

# %% [markdown]
# Without a supply of fluctuation energy the rheology is homogeneous of degree 2
# in L: in simple shear sigma_xy = A(C) gamma |gamma|. One call at a unit shear
# rate gives A, and the boundary-value problem is then an ordinary one
# (`scipy.integrate.solve_bvp`, on u and s = sigma_xy).

# %%
unit_shear = np.array([[0.0, 1.0], [0.0, 0.0]])  # 1/s
Y = 3000.0  # m of sea, far wider than the shear zone


def shear_zone(C):
    A = float(roughdisks.rheology(unit_shear, C, **ice).stress[0, 1])  # sigma_xy at gamma = 1/s: N s^2/m

    def rhs(y, z):
        u, s = z
        return np.vstack([np.sign(s) * np.sqrt(np.abs(s) / A), rho_w * C_w * np.abs(u) * u - tau_a])

    y = np.linspace(0.0, Y, 200)
    guess = np.vstack([u_drift * (1 - np.exp(-y / 300)), tau_a * 300 * np.exp(-y / 300)])
    sol = solve_bvp(rhs, lambda a, b: np.array([a[0], b[1]]), y, guess, tol=1e-6, max_nodes=20000)
    assert sol.success, sol.message
    return A, sol


profiles = {C: shear_zone(C) for C in (0.6, 0.75)}

# %% [markdown]
# Along each solution, the whole rheology at the local gradient: the stress
# tensor (the pressure against the coast is -sigma_yy) and the floes'
# fluctuation velocity. Its sigma_xy is the A gamma^2 the solve used (a check of
# the homogeneity, printed).

# %%
y = np.linspace(0.0, 600.0, 61)
fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
for (C, (A, sol)), color in zip(profiles.items(), ("C0", "C3")):
    u, s = sol.sol(y)
    gamma = np.sign(s) * np.sqrt(np.abs(s) / A)  # du/dy, from the solved stress
    L = np.zeros((len(y), 2, 2))
    L[:, 0, 1] = gamma
    r = roughdisks.rheology(L, C, **ice)
    warm = gamma > 0
    print(f"C = {C}: shear zone (u < 0.9 u_drift) {y[np.argmax(u > 0.9 * u_drift)]:.0f} m wide; "
          f"largest |sigma_xy / (A gamma^2) - 1| = {np.max(np.abs(r.stress[warm, 0, 1] / s[warm] - 1)):.1e}")
    axes[0].plot(y, u, color, label=f"C = {C}")
    axes[1].plot(y, r.stress[:, 0, 1], color, label=f"σ_xy, C = {C}")
    axes[1].plot(y, -r.stress[:, 1, 1], color + "--", label=f"−σ_yy, C = {C}")
    axes[2].plot(y, r.fluctuation_velocity * 100, color, label=f"C = {C}")
axes[0].axhline(u_drift, color="k", lw=0.5)
axes[0].set_ylabel("floe velocity u (m/s)")
axes[1].set_ylabel("stress (N/m)")
axes[2].set_ylabel("fluctuation velocity v′ (cm/s)")
for ax in axes:
    ax.set_xlabel("distance from the coast y (m)")
    ax.legend(fontsize=8)
fig.tight_layout()
