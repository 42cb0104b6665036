"""Named SymPy symbols shared by every derivation step (report notation).

Named symbols, never ``Dummy``: cached results must compare equal across runs.
"""

import sympy as sp

# material and geometry
epsilon = sp.Symbol("epsilon", nonnegative=True)  # coefficient of restitution
K = sp.Symbol("K", positive=True)  # (radius of gyration / radius)**2
B = sp.Symbol("B", real=True)  # tangential coefficient, slip after = B * slip before
mu = sp.Symbol("mu", nonnegative=True)  # Coulomb friction coefficient (Walton's law)
slip_sign = sp.Symbol("s_g", real=True)  # sign of the contact slip g of a sliding contact
D = sp.Symbol("D", positive=True)  # disk diameter
C = sp.Symbol("C", positive=True)  # area concentration
Co = sp.Symbol("Co", positive=True)  # densest area concentration

# flow
gamma = sp.Symbol("gamma", positive=True)  # shear rate du/dx2
v = sp.Symbol("v_prime", positive=True)  # translational fluctuation v'
w = sp.Symbol("w_prime", positive=True)  # rotational fluctuation w'
Omega = sp.Symbol("Omega", real=True)  # mean spin
R = sp.Symbol("R", positive=True)  # D gamma / (2 sqrt(2) v'), eq 16
r = sp.Symbol("r", positive=True)  # D gamma / v' (= 2 sqrt(2) R), the averages' variable

# collision geometry
theta = sp.Symbol("theta", real=True)  # contact angle, eq 18
alpha = sp.Symbol("alpha", real=True)  # direction of the relative fluctuation

# spin signs of eq 8 / 28: omega_A = Omega + sA w', omega_B = Omega + sB w'
sA = sp.Symbol("s_A", real=True)
sB = sp.Symbol("s_B", real=True)

# pre-collision velocities (normal/tangential components, spins) of A and B
V_AN, V_AP, V_BN, V_BP = sp.symbols("V_AN V_AP V_BN V_BP", real=True)
omega_A, omega_B = sp.symbols("omega_A omega_B", real=True)
# post-collision unknowns of A1a-f
V_AN_s, V_AP_s, V_BN_s, V_BP_s = sp.symbols("V_AN_s V_AP_s V_BN_s V_BP_s", real=True)
omega_A_s, omega_B_s = sp.symbols("omega_A_s omega_B_s", real=True)
