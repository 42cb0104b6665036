# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: exact (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
# SymPy 1.14.0; derivation inputs sha256: 3c53691b5951572fec59f9e67e8f5bb84e3e52bf9fde62fe13d8b1a8db1ca532
# Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 87, delta_E: 15, T21_star: 22, T22_star: 98, Tr_over_Tt: 17, evaluate: 115, derivatives: 211
# ---------------------------------------------------------------------------
"""Constitutive relations of the 'exact' model (Shen & Hopkins, rough disks).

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
    dM2_R = Chebyshev series in 2 epsilon - 1 (24 terms, dropped terms below 1e-16 relative) of
        -0.101321*epsilon*r*J_asin(2, 1, sqrt(2)*r/4) - 0.14329*epsilon*J_sqrt(1, 0, sqrt(2)*r/4) - 0.0168869*r*J_asin(0, 1, sqrt(2)*r/4) - 0.0675475*r*J_asin(2, 1, sqrt(2)*r/4) - 0.14329*J_sqrt(1, 0, sqrt(2)*r/4)
        at r = D gamma / v' = 1/v_prime(epsilon)
    dM2_R_deps = d dM2_R / d epsilon: its Chebyshev series differentiated term by term
    w2_0 = 1.00000
    w2_2 = 0.125000

with dM1: dM1/m, coefficient of (D gamma)^j v'^(1-j), dM2: dM2/m, coefficient of (D gamma)^j v'^(1-j), dE: dE/m, coefficient of (D gamma)^j v'^(2-j), w2: w'^2, coefficient of gamma^j (v'/D)^(2-j).
"""

import numpy

MODEL = 'exact'
CONFIG = {'name': 'exact', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'uniform', 'contact': 'rough', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = '3c53691b5951572fec59f9e67e8f5bb84e3e52bf9fde62fe13d8b1a8db1ca532'
OPERATION_COUNT = {'R': 16, 'v_prime': 12, 'w_prime': 17, 'delta_M1': 2, 'delta_M2': 87, 'delta_E': 15, 'T21_star': 22, 'T22_star': 98, 'Tr_over_Tt': 17, 'evaluate': 115, 'derivatives': 211}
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

_DM2_R = (
    -0.4678979507025291,
    -0.11976453407884993,
    0.0009568606424983907,
    -4.9528780602404036e-05,
    -2.9031985528638324e-06,
    1.7830985814525667e-06,
    -4.849403113557434e-07,
    1.1522928331492336e-07,
    -2.6748095063811124e-08,
    6.2939711668276345e-09,
    -1.5218460448255213e-09,
    3.795536531927016e-10,
    -9.756502168442443e-11,
    2.5776813042365515e-11,
    -6.975827373629825e-12,
    1.927231663389317e-12,
    -5.419278488674892e-13,
    1.5470863674795355e-13,
    -4.474475356836844e-14,
    1.3088218664184798e-14,
    -3.866550054902497e-15,
    1.1523241751729082e-15,
    -3.461170046115944e-16,
    1.0469480372683819e-16,
)

_DM2_R_DEPS = (
    -0.23980667427004723,
    0.007595873470772771,
    -0.0005552122246947359,
    -5.90116692143548e-05,
    3.9133142534112544e-05,
    -1.2560492368533479e-05,
    3.471170905061204e-06,
    -9.219248959956377e-07,
    2.447509722433501e-07,
    -6.598585395368173e-08,
    1.8168010237555235e-08,
    -5.112012160660883e-09,
    1.467649497076362e-09,
    -4.288911198085101e-10,
    1.272552188733553e-10,
    -3.8244786885239856e-11,
    1.162131906999628e-11,
    -3.561404557720548e-12,
    1.101131771135438e-12,
    -3.397823007980201e-13,
    1.064271526573934e-13,
    -3.045829640582031e-14,
    9.631921942869113e-15,
)


def _clenshaw(coeffs, epsilon):
    """sum_k coeffs[k] T_k(2 epsilon - 1), by Clenshaw's recurrence."""
    t2 = 4.0 * epsilon - 2.0
    b1 = b2 = 0.0
    for c in coeffs[:0:-1]:
        b1, b2 = c + t2 * b1 - b2, b1
    return coeffs[0] + 0.5 * t2 * b1 - b2


def _chebyshev_sums(tables, epsilon):
    """(sum_k c[k] T_k(2 epsilon - 1) for each coefficient tuple c in ``tables``), all at
    once: for an array, the polynomials T_k by their three-term recurrence on chunks of
    16384 points (small enough to stay in cache), then one matrix product per chunk;
    for a scalar, Clenshaw's recurrence per series.  Both are stable on [0, 1]."""
    if type(epsilon) is float or numpy.ndim(epsilon) == 0:
        return tuple([_clenshaw(c, epsilon) for c in tables])
    eps = numpy.asarray(epsilon, dtype=float)
    n = max(2, max(len(c) for c in tables))
    coef = numpy.zeros((len(tables), n))
    for j, c in enumerate(tables):
        coef[j, :len(c)] = c
    flat = eps.ravel()
    out = numpy.empty((len(tables), flat.size))
    T = numpy.empty((n, min(16384, flat.size)))
    for start in range(0, flat.size, 16384):
        t = 2.0 * flat[start:start + 16384] - 1.0
        Tm = T[:, :t.size]
        Tm[0], Tm[1] = 1.0, t
        t2 = 2.0 * t
        for k in range(2, n):
            numpy.multiply(t2, Tm[k - 1], out=Tm[k])
            Tm[k] -= Tm[k - 2]
        out[:, start:start + t.size] = coef @ Tm
    return tuple(row.reshape(eps.shape) for row in out)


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

    delta_M2 = dM2_R*v_hat

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM2_R = _clenshaw(_DM2_R, epsilon)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    return dM2_R*v_hat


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

    T22_star = -dM2_R*inv_gap*v_hat**2

    with
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM2_R = _clenshaw(_DM2_R, epsilon)
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return -dM2_R*inv_gap*v_hat**2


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
    dM2_R = _clenshaw(_DM2_R, epsilon)
    w2_0 = 1.0
    w2_2 = 0.125
    x0 = numpy.sqrt(concentration)
    v_hat = numpy.sqrt((dM1_1 - dE_2)/dE_0)
    x1 = v_hat**2
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return {
        'R': (1/4)*numpy.sqrt(2)/v_hat,
        'v_prime': v_hat,
        'w_prime': numpy.sqrt(w2_0*x1 + w2_2),
        'delta_M1': dM1_1,
        'delta_M2': dM2_R*v_hat,
        'delta_E': dE_0*x1 + dE_2,
        'T21_star': dM1_1*inv_gap*v_hat,
        'T22_star': -dM2_R*inv_gap*x1,
        'Tr_over_Tt': (1/8)*w2_0 + (1/8)*w2_2/x1,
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
    dM2_R, dM2_R_deps = _chebyshev_sums((_DM2_R, _DM2_R_DEPS), epsilon)
    dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889
    dE_0_deps = -0.5 * epsilon
    dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111
    dE_2_deps = -0.0625 * epsilon
    dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304
    dM1_1_deps = 0.1061032953945969
    x0 = 1/(dE_0)
    x1 = dM1_1 - dE_2
    x2 = x0*x1
    x3 = numpy.sqrt(x2)
    x4 = Co - concentration
    x5 = 1/(x4)
    x6 = x3*x5
    x7 = (1/2)*dM1_1*x6
    x8 = numpy.sqrt(concentration)
    x9 = numpy.sqrt(Co) + x8
    x10 = x8*x9
    x11 = x10/x4**2
    x12 = x9/x8
    x13 = dM2_R*x2
    x14 = (1/2)*x13*x5
    x15 = x10*x7
    x16 = x15/x1
    x17 = x10*x5
    x18 = dM2_R*x17
    x19 = x0*x18
    return {
        'dT21_star_dconcentration': dM1_1*x11*x3 + x12*x7 + x7,
        'dT22_star_dconcentration': -x11*x13 - x12*x14 - x14,
        'dT21_star_depsilon': dM1_1_deps*(x10*x6 + x16) - dE_0_deps*x0*x15 - dE_2_deps*x16,
        'dT22_star_depsilon': dE_2_deps*x19 + dE_0_deps*x1*x18/dE_0**2 - dM1_1_deps*x19 - dM2_R_deps*x17*x2,
    }


#: the statements of `evaluate` as (target, code, names read), the outputs last:
#: roughdisks.kernels builds from them a function of any subset of outputs
STATEMENTS = (
    ('dE_0', '(-0.25 * epsilon) * epsilon + 0.3888888888888889', ('epsilon',)),
    ('dE_2', '(-0.03125 * epsilon) * epsilon + 0.04861111111111111', ('epsilon',)),
    ('dM1_1', '0.1061032953945969 * epsilon + 0.12378717796036304', ('epsilon',)),
    ('dM2_R', '_clenshaw(_DM2_R, epsilon)', ('epsilon',)),
    ('w2_0', '1.0', ('epsilon',)),
    ('w2_2', '0.125', ('epsilon',)),
    ('x0', 'numpy.sqrt(concentration)', ('concentration',)),
    ('v_hat', 'numpy.sqrt((dM1_1 - dE_2)/dE_0)', ('dE_0', 'dE_2', 'dM1_1')),
    ('x1', 'v_hat**2', ('v_hat',)),
    ('inv_gap', 'x0*(numpy.sqrt(Co) + x0)/(Co - concentration)', ('Co', 'concentration', 'x0')),
)
RETURNS = (
    ('R', '(1/4)*numpy.sqrt(2)/v_hat', ('v_hat',)),
    ('v_prime', 'v_hat', ('v_hat',)),
    ('w_prime', 'numpy.sqrt(w2_0*x1 + w2_2)', ('w2_0', 'w2_2', 'x1')),
    ('delta_M1', 'dM1_1', ('dM1_1',)),
    ('delta_M2', 'dM2_R*v_hat', ('dM2_R', 'v_hat')),
    ('delta_E', 'dE_0*x1 + dE_2', ('dE_0', 'dE_2', 'x1')),
    ('T21_star', 'dM1_1*inv_gap*v_hat', ('dM1_1', 'inv_gap', 'v_hat')),
    ('T22_star', '-dM2_R*inv_gap*x1', ('dM2_R', 'inv_gap', 'x1')),
    ('Tr_over_Tt', '(1/8)*w2_0 + (1/8)*w2_2/x1', ('w2_0', 'w2_2', 'x1')),
)
