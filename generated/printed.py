# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: printed (B=0;K=1/2;asin=linear;averages=printed;contact=rough;distribution=constant;maclaurin_terms=4;name=printed;panel_nodes=40;r_order=2;theta_nodes=64;trig=maclaurin;wedge_nodes=32;weighting=uniform)
# SymPy 1.14.0; derivation inputs sha256: ecd502b7878590678afd08454371a778ba97d23ec0547dea10f0261d1259d1ba
# Operation count (after CSE): R: 14, v_prime: 10, w_prime: 10, delta_M1: 2, delta_M2: 15, delta_E: 19, T21_star: 22, T22_star: 19, Tr_over_Tt: 9, evaluate: 71, derivatives: 72
# ---------------------------------------------------------------------------
"""Constitutive relations of the 'printed' model (Shen & Hopkins, rough disks).

All inputs and outputs are dimensionless: epsilon is the coefficient of
restitution in [0, 1], concentration the area concentration C in (0, Co), Co
the densest concentration.  See each function for the units of its output.

The report's printed formulas as a model: no derivation, a transcription.

Eq 33 (v'), 34 (w'), 36a (T21*), 36b (T22*) and 38 (Tr/Tt) exactly as printed,
with the printed eq 23 (dM1), 25 (dM2) and 32 (dE) for the per-collision
outputs, digit for digit from the transcription the coefficient table and the
errata use.  One correction: eq 34's denominator constant is printed 0.372,
a misprint for 0.386 (eq 34 is eq 29 over eq 33's denominator 0.386 - 0.244
eps^2; see the errata), so 0.386 is used.  R = D gamma / (2 sqrt(2) v')
(eq 16); D/s as in every model.

Collision-average blocks (polynomials in epsilon, shown to 6 digits; every
name is <average>_<j>, the coefficient of (D gamma)^j):
    T22_den = 0.386 - 0.244*epsilon**2
    T22_den_deps = -0.488*epsilon
    T22_num = 0.0075*epsilon**3 + 0.035*epsilon**2 + 0.053*epsilon + 0.027
    T22_num_deps = 0.0225*epsilon**2 + 0.07*epsilon + 0.053
    Tr_0 = 0.128000
    Tr_den = 0.3*epsilon**2 + 1.1*epsilon + 0.8
    Tr_num = 0.06 - 0.04*epsilon**2
    dE_0 = 0.386 - 0.244*epsilon**2
    dE_2 = 0.0464 - 0.0261*epsilon**2
    dM1_1 = 0.106*epsilon + 0.124
    dM1_1_deps = 0.106000
    dM2_0 = -0.287*epsilon - 0.287
    dM2_2 = -0.0120000
    v2_den = 0.386 - 0.244*epsilon**2
    v2_den_deps = -0.488*epsilon
    v2_num = 0.0261*epsilon**2 + 0.106*epsilon + 0.0776
    v2_num_deps = 0.0522*epsilon + 0.106
    w2_den = 0.386 - 0.244*epsilon**2
    w2_num = -0.0038*epsilon**2 + 0.109*epsilon + 0.128

with dM1: dM1/m, coefficient of (D gamma)^j v'^(1-j), dM2: dM2/m, coefficient of (D gamma)^j v'^(1-j), dE: dE/m, coefficient of (D gamma)^j v'^(2-j), w2: w'^2, coefficient of gamma^j (v'/D)^(2-j).
"""

import numpy

MODEL = 'printed'
CONFIG = {'name': 'printed', 'asin': 'linear', 'trig': 'maclaurin', 'maclaurin_terms': '4', 'r_order': '2', 'K': '1/2', 'B': '0', 'averages': 'printed', 'weighting': 'uniform', 'contact': 'rough', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = 'ecd502b7878590678afd08454371a778ba97d23ec0547dea10f0261d1259d1ba'
OPERATION_COUNT = {'R': 14, 'v_prime': 10, 'w_prime': 10, 'delta_M1': 2, 'delta_M2': 15, 'delta_E': 19, 'T21_star': 22, 'T22_star': 19, 'Tr_over_Tt': 9, 'evaluate': 71, 'derivatives': 72}
OUTPUTS = ('R', 'v_prime', 'w_prime', 'delta_M1', 'delta_M2', 'delta_E', 'T21_star', 'T22_star', 'Tr_over_Tt')

#: the derived coefficients in the report's printed forms (see roughdisks coefficients)
COEFFICIENTS = {
    '23/Dgamma/eps0': 0.124,
    '23/Dgamma/eps1': 0.106,
    '25/Dgamma2/eps0': 0.012,
    '25/Dgamma2/eps1': 0.0,
    '25/v2_over_1plus_eps/eps0': 0.287,
    '29/gamma2/eps0': 0.125,
    '29/v2_over_D2/eps0': 1.024,
    '32/Dgamma2/eps0': 0.0464,
    '32/Dgamma2/eps2': -0.0261,
    '32/v2/eps0': 0.386,
    '32/v2/eps2': -0.244,
    '33/den/eps0': 0.386,
    '33/den/eps2': -0.244,
    '33/num/eps0': 0.0776,
    '33/num/eps1': 0.106,
    '33/num/eps2': 0.0261,
    '34/den/eps0': 0.386,
    '34/den/eps2': -0.244,
    '34/num/eps0': 0.128,
    '34/num/eps1': 0.109,
    '34/num/eps2': -0.0038,
    '35b/den/eps0': 0.386,
    '35b/den/eps2': -0.244,
    '35b/num/eps0': 0.027,
    '35b/num/eps1': 0.053,
    '35b/num/eps2': 0.035,
    '35b/num/eps3': 0.0075,
    '38/const/eps0': 0.128,
    '38/den/eps0': 0.8,
    '38/den/eps1': 1.1,
    '38/den/eps2': 0.3,
    '38/num/eps0': 0.06,
    '38/num/eps2': -0.04,
    '6/gamma/eps0': -0.5,
}


def R(epsilon):
    """R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless.

    R = sqrt(2)/(4*v_hat)

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    v_hat = numpy.sqrt(v2_num/v2_den)
    return (1/4)*numpy.sqrt(2)/v_hat


def v_prime(epsilon):
    """translational fluctuation v' / (D gamma) (eq 33).

    v_prime = v_hat

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    v_hat = numpy.sqrt(v2_num/v2_den)
    return v_hat


def w_prime(epsilon):
    """rotational fluctuation w' / gamma (eq 34).

    w_prime = sqrt(w2_num/w2_den)

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    w2_den = (-0.244 * epsilon) * epsilon + 0.386
    w2_num = (-0.0038 * epsilon + 0.109) * epsilon + 0.128
    return numpy.sqrt(w2_num/w2_den)


def delta_M1(epsilon):
    """momentum transfer per collision dM1 / (m D gamma) (eq 23).

    delta_M1 = dM1_1

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM1_1 = 0.106 * epsilon + 0.124
    return dM1_1


def delta_M2(epsilon):
    """momentum transfer per collision dM2 / (m D gamma) (eq 25), negative.

    delta_M2 = dM2_0*v_hat + dM2_2/v_hat

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM2_0 = -0.287 * epsilon - 0.287
    dM2_2 = -0.012
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    v_hat = numpy.sqrt(v2_num/v2_den)
    return dM2_0*v_hat + dM2_2/v_hat


def delta_E(epsilon):
    """energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14.

    delta_E = dE_0*v_hat**2 + dE_2

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.244 * epsilon) * epsilon + 0.386
    dE_2 = (-0.0261 * epsilon) * epsilon + 0.0464
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    v_hat = numpy.sqrt(v2_num/v2_den)
    return dE_0*v_hat**2 + dE_2


def T21_star(epsilon, concentration, Co):
    """shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a).

    T21_star = dM1_1*inv_gap*v_hat

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM1_1 = 0.106 * epsilon + 0.124
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt(v2_num/v2_den)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return dM1_1*inv_gap*v_hat


def T22_star(epsilon, concentration, Co):
    """normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b).

    T22_star = T22_num*inv_gap/T22_den

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    T22_den = (-0.244 * epsilon) * epsilon + 0.386
    T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027
    x0 = numpy.sqrt(concentration)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return T22_num*inv_gap/T22_den


def Tr_over_Tt(epsilon):
    """rotational over translational fluctuation energy (eq 37-38).

    Tr_over_Tt = Tr_0 + Tr_num/Tr_den

    with
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    Tr_0 = 0.128
    Tr_den = (0.3 * epsilon + 1.1) * epsilon + 0.8
    Tr_num = (-0.04 * epsilon) * epsilon + 0.06
    return Tr_0 + Tr_num/Tr_den


def evaluate(epsilon, concentration, Co):
    """All outputs at once, sharing common subexpressions.

    Returns a dict keyed by output name; see each single-output function.
    """
    T22_den = (-0.244 * epsilon) * epsilon + 0.386
    T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027
    Tr_0 = 0.128
    Tr_den = (0.3 * epsilon + 1.1) * epsilon + 0.8
    Tr_num = (-0.04 * epsilon) * epsilon + 0.06
    dE_0 = (-0.244 * epsilon) * epsilon + 0.386
    dE_2 = (-0.0261 * epsilon) * epsilon + 0.0464
    dM1_1 = 0.106 * epsilon + 0.124
    dM2_0 = -0.287 * epsilon - 0.287
    dM2_2 = -0.012
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    w2_den = (-0.244 * epsilon) * epsilon + 0.386
    w2_num = (-0.0038 * epsilon + 0.109) * epsilon + 0.128
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt(v2_num/v2_den)
    x1 = 1/(v_hat)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return {
        'R': (1/4)*numpy.sqrt(2)*x1,
        'v_prime': v_hat,
        'w_prime': numpy.sqrt(w2_num/w2_den),
        'delta_M1': dM1_1,
        'delta_M2': dM2_0*v_hat + dM2_2*x1,
        'delta_E': dE_0*v_hat**2 + dE_2,
        'T21_star': dM1_1*inv_gap*v_hat,
        'T22_star': T22_num*inv_gap/T22_den,
        'Tr_over_Tt': Tr_0 + Tr_num/Tr_den,
    }


def derivatives(epsilon, concentration, Co):
    """Exact derivatives of the stresses, differentiated symbolically when the code
    was generated (for Chebyshev blocks, the series differentiated term by term):
    dT21_star_dconcentration = d T21_star / d concentration
    dT22_star_dconcentration = d T22_star / d concentration
    dT21_star_depsilon = d T21_star / d epsilon
    dT22_star_depsilon = d T22_star / d epsilon

    Returns a dict keyed by name; units of T* per unit of C or of epsilon.
    """
    T22_den = (-0.244 * epsilon) * epsilon + 0.386
    T22_den_deps = -0.488 * epsilon
    T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027
    T22_num_deps = (0.0225 * epsilon + 0.07) * epsilon + 0.053
    dM1_1 = 0.106 * epsilon + 0.124
    dM1_1_deps = 0.106
    v2_den = (-0.244 * epsilon) * epsilon + 0.386
    v2_den_deps = -0.488 * epsilon
    v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776
    v2_num_deps = 0.0522 * epsilon + 0.106
    x0 = Co - concentration
    x1 = 1/(x0)
    x2 = (1/2)*x1
    x3 = 1/(v2_den)
    x4 = numpy.sqrt(v2_num*x3)
    x5 = dM1_1*x4
    x6 = x2*x5
    x7 = numpy.sqrt(concentration)
    x8 = numpy.sqrt(Co) + x7
    x9 = x7*x8
    x10 = x9/x0**2
    x11 = x8/x7
    x12 = 1/(T22_den)
    x13 = T22_num*x12
    x14 = x13*x2
    x15 = x1*x9
    x16 = x6*x9
    return {
        'dT21_star_dconcentration': x10*x5 + x11*x6 + x6,
        'dT22_star_dconcentration': x10*x13 + x11*x14 + x14,
        'dT21_star_depsilon': dM1_1_deps*x15*x4 + v2_num_deps*x16/v2_num - v2_den_deps*x16*x3,
        'dT22_star_depsilon': T22_num_deps*x12*x15 - T22_den_deps*T22_num*x15/T22_den**2,
    }


#: the statements of `evaluate` as (target, code, names read), the outputs last:
#: roughdisks.kernels builds from them a function of any subset of outputs
STATEMENTS = (
    ('T22_den', '(-0.244 * epsilon) * epsilon + 0.386', ('epsilon',)),
    ('T22_num', '((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027', ('epsilon',)),
    ('Tr_0', '0.128', ('epsilon',)),
    ('Tr_den', '(0.3 * epsilon + 1.1) * epsilon + 0.8', ('epsilon',)),
    ('Tr_num', '(-0.04 * epsilon) * epsilon + 0.06', ('epsilon',)),
    ('dE_0', '(-0.244 * epsilon) * epsilon + 0.386', ('epsilon',)),
    ('dE_2', '(-0.0261 * epsilon) * epsilon + 0.0464', ('epsilon',)),
    ('dM1_1', '0.106 * epsilon + 0.124', ('epsilon',)),
    ('dM2_0', '-0.287 * epsilon - 0.287', ('epsilon',)),
    ('dM2_2', '-0.012', ('epsilon',)),
    ('v2_den', '(-0.244 * epsilon) * epsilon + 0.386', ('epsilon',)),
    ('v2_num', '(0.0261 * epsilon + 0.106) * epsilon + 0.0776', ('epsilon',)),
    ('w2_den', '(-0.244 * epsilon) * epsilon + 0.386', ('epsilon',)),
    ('w2_num', '(-0.0038 * epsilon + 0.109) * epsilon + 0.128', ('epsilon',)),
    ('x0', 'numpy.sqrt(concentration)', ('concentration',)),
    ('v_hat', 'numpy.sqrt(v2_num/v2_den)', ('v2_den', 'v2_num')),
    ('x1', '1/(v_hat)', ('v_hat',)),
    ('inv_gap', 'x0*(numpy.sqrt(Co) + x0)/(Co - concentration)', ('Co', 'concentration', 'x0')),
)
RETURNS = (
    ('R', '(1/4)*numpy.sqrt(2)*x1', ('x1',)),
    ('v_prime', 'v_hat', ('v_hat',)),
    ('w_prime', 'numpy.sqrt(w2_num/w2_den)', ('w2_den', 'w2_num')),
    ('delta_M1', 'dM1_1', ('dM1_1',)),
    ('delta_M2', 'dM2_0*v_hat + dM2_2*x1', ('dM2_0', 'dM2_2', 'v_hat', 'x1')),
    ('delta_E', 'dE_0*v_hat**2 + dE_2', ('dE_0', 'dE_2', 'v_hat')),
    ('T21_star', 'dM1_1*inv_gap*v_hat', ('dM1_1', 'inv_gap', 'v_hat')),
    ('T22_star', 'T22_num*inv_gap/T22_den', ('T22_den', 'T22_num', 'inv_gap')),
    ('Tr_over_Tt', 'Tr_0 + Tr_num/Tr_den', ('Tr_0', 'Tr_den', 'Tr_num')),
)
