# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: series_r2 (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=series_r2;panel_nodes=40;r_order=2;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
# SymPy 1.14.0; derivation inputs sha256: 39db688111d2e83da5306ac128a0373ae11a79de767a8a90c520b3cf05e11b61
# Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 19, delta_E: 15, T21_star: 22, T22_star: 29, Tr_over_Tt: 17, evaluate: 49, derivatives: 78
# ---------------------------------------------------------------------------
"""Constitutive relations of the 'series_r2' model (Shen & Hopkins, rough disks).

All inputs and outputs are dimensionless: epsilon is the coefficient of
restitution in [0, 1], concentration the area concentration C in (0, Co), Co
the densest concentration.  See each function for the units of its output.

Collision-average blocks (polynomials in epsilon, shown to 6 digits; every
name is <average>_<j>, the coefficient of (D gamma)^j):
    dE_0 = 0.388889 - 0.25*epsilon**2
    dE_0_deps = -0.5*epsilon
    dE_2 = 0.0486111 - 0.03125*epsilon**2
    dE_2_deps = -0.0625*epsilon
    dM1_1 = 0.106103*epsilon + 0.123787
    dM1_1_deps = 0.106103
    dM2_0 = -0.28658*epsilon - 0.28658
    dM2_0_deps = -0.286580
    dM2_2 = -0.00955265*epsilon - 0.0111448
    dM2_2_deps = -0.00955265
    w2_0 = 1.00000
    w2_2 = 0.125000

with dM1: dM1/m, coefficient of (D gamma)^j v'^(1-j), dM2: dM2/m, coefficient of (D gamma)^j v'^(1-j), dE: dE/m, coefficient of (D gamma)^j v'^(2-j), w2: w'^2, coefficient of gamma^j (v'/D)^(2-j).
"""

import numpy

MODEL = 'series_r2'
CONFIG = {'name': 'series_r2', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': '2', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'uniform', 'contact': 'rough', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = '39db688111d2e83da5306ac128a0373ae11a79de767a8a90c520b3cf05e11b61'
OPERATION_COUNT = {'R': 16, 'v_prime': 12, 'w_prime': 17, 'delta_M1': 2, 'delta_M2': 19, 'delta_E': 15, 'T21_star': 22, 'T22_star': 29, 'Tr_over_Tt': 17, 'evaluate': 49, 'derivatives': 78}
OUTPUTS = ('R', 'v_prime', 'w_prime', 'delta_M1', 'delta_M2', 'delta_E', 'T21_star', 'T22_star', 'Tr_over_Tt')

#: the derived coefficients in the report's printed forms (see roughdisks coefficients)
COEFFICIENTS = {
    '23/Dgamma/eps0': 0.12378717796036304,
    '23/Dgamma/eps1': 0.1061032953945969,
    '25/Dgamma2/eps0': 0.011144761604875816,
    '25/Dgamma2/eps1': 0.009552652804179272,
    '25/v2_over_1plus_eps/eps0': 0.28657958412537815,
    '29/gamma2/eps0': 0.125,
    '29/v2_over_D2/eps0': 1.0,
    '32/Dgamma2/eps0': 0.04861111111111111,
    '32/Dgamma2/eps2': -0.03125,
    '32/v2/eps0': 0.3888888888888889,
    '32/v2/eps2': -0.25,
    '33/den/eps0': 0.3888888888888889,
    '33/den/eps2': -0.25,
    '33/num/eps0': 0.07517606684925193,
    '33/num/eps1': 0.1061032953945969,
    '33/num/eps2': 0.03125,
    '34/den/eps0': 0.3888888888888889,
    '34/den/eps2': -0.25,
    '34/num/eps0': 0.12378717796036304,
    '34/num/eps1': 0.1061032953945969,
    '35b/den/eps0': 0.3888888888888889,
    '35b/den/eps2': -0.25,
    '35b/num/eps0': 0.02587799993129195,
    '35b/num/eps1': 0.05566588477731457,
    '35b/num/eps2': 0.036576459871214835,
    '35b/num/eps3': 0.006567448802873249,
    '38/const/eps0': 0.125,
    '38/den/eps0': 0.7517606684925193,
    '38/den/eps1': 1.0610329539459689,
    '38/den/eps2': 0.3125,
    '38/num/eps0': 0.06076388888888889,
    '38/num/eps2': -0.0390625,
    '6/gamma/eps0': -0.5,
}


def R(epsilon):
    """R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless.

    R = sqrt(2)/(4*v_hat)

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return (1/4)*numpy.sqrt(2)/v_hat


def v_prime(epsilon):
    """translational fluctuation v' / (D gamma) (eq 33).

    v_prime = v_hat

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return v_hat


def w_prime(epsilon):
    """rotational fluctuation w' / gamma (eq 34).

    w_prime = sqrt(v_hat**2*w2_0 + w2_2)

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    w2_0 = 1.0
    w2_2 = 0.125
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return numpy.sqrt(v_hat**2*w2_0 + w2_2)


def delta_M1(epsilon):
    """momentum transfer per collision dM1 / (m D gamma) (eq 23).

    delta_M1 = dM1_1

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    return dM1_1


def delta_M2(epsilon):
    """momentum transfer per collision dM2 / (m D gamma) (eq 25), negative.

    delta_M2 = dM2_0*v_hat + dM2_2/v_hat

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815
    dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return dM2_0*v_hat + dM2_2/v_hat


def delta_E(epsilon):
    """energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14.

    delta_E = dE_0*v_hat**2 + dE_2

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return dE_0*v_hat**2 + dE_2


def T21_star(epsilon, concentration, Co):
    """shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a).

    T21_star = dM1_1*inv_gap*v_hat

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return dM1_1*inv_gap*v_hat


def T22_star(epsilon, concentration, Co):
    """normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b).

    T22_star = inv_gap*(-dM2_0*v_hat**2 - dM2_2)

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815
    dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return inv_gap*(-dM2_0*v_hat**2 - dM2_2)


def Tr_over_Tt(epsilon):
    """rotational over translational fluctuation energy (eq 37-38).

    Tr_over_Tt = w2_0/8 + w2_2/(8*v_hat**2)

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    w2_0 = 1.0
    w2_2 = 0.125
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return (1/8)*w2_0 + (1/8)*w2_2/v_hat**2


def evaluate(epsilon, concentration, Co):
    """All outputs at once, sharing common subexpressions.

    Returns a dict keyed by output name; see each single-output function.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815
    dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816
    w2_0 = 1.0
    w2_2 = 0.125
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    x1 = 1/(v_hat)
    x2 = v_hat**2
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return {
        'R': (1/4)*numpy.sqrt(2)*x1,
        'v_prime': v_hat,
        'w_prime': numpy.sqrt(w2_0*x2 + w2_2),
        'delta_M1': dM1_1,
        'delta_M2': dM2_0*v_hat + dM2_2*x1,
        'delta_E': dE_0*x2 + dE_2,
        'T21_star': dM1_1*inv_gap*v_hat,
        'T22_star': inv_gap*(-dM2_0*x2 - dM2_2),
        'Tr_over_Tt': (1/8)*w2_0 + (1/8)*w2_2/x2,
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
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_0_deps = -0.5 * epsilon
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dE_2_deps = -0.0625 * epsilon
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM1_1_deps = 0.1061032953945969
    dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815
    dM2_0_deps = -0.28657958412537815
    dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816
    dM2_2_deps = -0.009552652804179272
    x0 = Co - concentration
    x1 = 1/(x0)
    x2 = (1/2)*x1
    x3 = 1/(dE_0)
    x4 = dM1_1 - dE_2
    x5 = x3*x4
    x6 = numpy.sqrt(x5)
    x7 = dM1_1*x6
    x8 = x2*x7
    x9 = numpy.sqrt(concentration)
    x10 = numpy.sqrt(Co) + x9
    x11 = x10*x9
    x12 = x11/x0**2
    x13 = x10/x9
    x14 = -dM2_0*x5 - dM2_2
    x15 = x14*x2
    x16 = x11*x8
    x17 = x16/x4
    x18 = x1*x11
    return {
        'dT21_star_dconcentration': x12*x7 + x13*x8 + x8,
        'dT22_star_dconcentration': x12*x14 + x13*x15 + x15,
        'dT21_star_depsilon': dM1_1_deps*(x17 + x18*x6) - dE_0_deps*x16*x3 - dE_2_deps*x17,
        'dT22_star_depsilon': dE_2_deps*dM2_0*x1*x10*x3*x9 + dE_0_deps*dM2_0*x1*x10*x4*x9/dE_0**2 - dM1_1_deps*dM2_0*x18*x3 - dM2_0_deps*x18*x5 - dM2_2_deps*x18,
    }


#: the statements of `evaluate` as (target, code, names read), the outputs last:
#: roughdisks.kernels builds from them a function of any subset of outputs
STATEMENTS = (
    ('dE_0', '(-0.25 * epsilon) * epsilon + 0.3888888888888889', ('epsilon',)),
    ('dE_2', '(-0.03125 * epsilon) * epsilon + 0.04861111111111111', ('epsilon',)),
    ('dM1_1', '0.1061032953945969 * epsilon + 0.12378717796036304', ('epsilon',)),
    ('dM2_0', '-0.28657958412537815 * epsilon - 0.28657958412537815', ('epsilon',)),
    ('dM2_2', '-0.009552652804179272 * epsilon - 0.011144761604875816', ('epsilon',)),
    ('w2_0', '1.0', ('epsilon',)),
    ('w2_2', '0.125', ('epsilon',)),
    ('x0', 'numpy.sqrt(concentration)', ('concentration',)),
    ('v_hat', 'numpy.sqrt((dM1_1 - dE_2)/dE_0)', ('dE_0', 'dE_2', 'dM1_1')),
    ('x1', '1/(v_hat)', ('v_hat',)),
    ('x2', 'v_hat**2', ('v_hat',)),
    ('inv_gap', 'x0*(numpy.sqrt(Co) + x0)/(Co - concentration)', ('Co', 'concentration', 'x0')),
)
RETURNS = (
    ('R', '(1/4)*numpy.sqrt(2)*x1', ('x1',)),
    ('v_prime', 'v_hat', ('v_hat',)),
    ('w_prime', 'numpy.sqrt(w2_0*x2 + w2_2)', ('w2_0', 'w2_2', 'x2')),
    ('delta_M1', 'dM1_1', ('dM1_1',)),
    ('delta_M2', 'dM2_0*v_hat + dM2_2*x1', ('dM2_0', 'dM2_2', 'v_hat', 'x1')),
    ('delta_E', 'dE_0*x2 + dE_2', ('dE_0', 'dE_2', 'x2')),
    ('T21_star', 'dM1_1*inv_gap*v_hat', ('dM1_1', 'inv_gap', 'v_hat')),
    ('T22_star', 'inv_gap*(-dM2_0*x2 - dM2_2)', ('dM2_0', 'dM2_2', 'inv_gap', 'x2')),
    ('Tr_over_Tt', '(1/8)*w2_0 + (1/8)*w2_2/x2', ('w2_0', 'w2_2', 'x2')),
)
