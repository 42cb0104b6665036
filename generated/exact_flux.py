# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: exact_flux (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
# SymPy 1.14.0; derivation inputs sha256: bad4b55b8e0d5a099e1f46e05889fb2e021e1be7feb669a45f29adc6c2a3e1aa
# Operation count (after CSE): R: 159, v_prime: 155, w_prime: 229, delta_M1: 293, delta_M2: 224, delta_E: 228, T21_star: 303, T22_star: 235, Tr_over_Tt: 72, evaluate: 526, derivatives: 749
# ---------------------------------------------------------------------------
"""Constitutive relations of the 'exact_flux' model (Shen & Hopkins, rough disks).

All inputs and outputs are dimensionless: epsilon is the coefficient of
restitution in [0, 1], concentration the area concentration C in (0, Co), Co
the densest concentration.  See each function for the units of its output.

Collision-average blocks (polynomials in epsilon, shown to 6 digits; every
name is <average>_<j>, the coefficient of (D gamma)^j):
    dE_R = Chebyshev series in 2 epsilon - 1 (23 terms, dropped terms below 1e-16 relative) of
        -1.41421*epsilon**2*r**3*J_asin(3, 3, sqrt(2)*r/4)/(5.65685*r*J_asin(1, 1, sqrt(2)*r/4) + 8.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 11.0*epsilon**2*r**2*J_sqrt(2, 2, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 4.24264*epsilon**2*r*J_asin(1, 1, sqrt(2)*r/4)/(5.65685*r*J_asin(1, 1, sqrt(2)*r/4) + 8.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 2.0*epsilon**2*J_sqrt(0, 0, sqrt(2)*r/4)/(4.24264*r*J_asin(1, 1, sqrt(2)*r/4) + 6.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 1.41421*r**3*J_asin(1, 1, sqrt(2)*r/4)/(203.647*r*J_asin(1, 1, sqrt(2)*r/4) + 288.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 7.07107*r**3*J_asin(5, 1, sqrt(2)*r/4)/(50.9117*r*J_asin(1, 1, sqrt(2)*r/4) + 72.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 1.41421*r**3*J_asin(3, 1, sqrt(2)*r/4)/(25.4558*r*J_asin(1, 1, sqrt(2)*r/4) + 36.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 1.41421*r**3*J_asin(3, 3, sqrt(2)*r/4)/(5.65685*r*J_asin(1, 1, sqrt(2)*r/4) + 8.0*J_sqrt(0, 0, sqrt(2)*r/4)) - r**2*J_sqrt(0, 0, sqrt(2)*r/4)/(101.823*r*J_asin(1, 1, sqrt(2)*r/4) + 144.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 26.0*r**2*J_sqrt(2, 2, sqrt(2)*r/4)/(38.1838*r*J_asin(1, 1, sqrt(2)*r/4) + 54.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 5.0*r**2*J_sqrt(4, 0, sqrt(2)*r/4)/(25.4558*r*J_asin(1, 1, sqrt(2)*r/4) + 36.0*J_sqrt(0, 0, sqrt(2)*r/4)) - r**2*J_sqrt(2, 0, sqrt(2)*r/4)/(12.7279*r*J_asin(1, 1, sqrt(2)*r/4) + 18.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 11.3137*r*J_asin(1, 1, sqrt(2)*r/4)/(12.7279*r*J_asin(1, 1, sqrt(2)*r/4) + 18.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 23.0*J_sqrt(0, 0, sqrt(2)*r/4)/(38.1838*r*J_asin(1, 1, sqrt(2)*r/4) + 54.0*J_sqrt(0, 0, sqrt(2)*r/4))
        at r = D gamma / v' = 1/v_prime(epsilon)
    dM1_R = Chebyshev series in 2 epsilon - 1 (45 terms, dropped terms below 1e-16 relative) of
        1.41421*epsilon*r**2*J_asin(2, 3, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 3.0*epsilon*r*J_sqrt(1, 2, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 1.41421*epsilon*J_asin(0, 1, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 1.41421*r**2*J_asin(2, 1, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 1.41421*r**2*J_asin(4, 1, sqrt(2)*r/4)/(8.48528*r*J_asin(1, 1, sqrt(2)*r/4) + 12.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 1.41421*r**2*J_asin(2, 3, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) - r*J_sqrt(1, 0, sqrt(2)*r/4)/(8.48528*r*J_asin(1, 1, sqrt(2)*r/4) + 12.0*J_sqrt(0, 0, sqrt(2)*r/4)) + r*J_sqrt(3, 0, sqrt(2)*r/4)/(4.24264*r*J_asin(1, 1, sqrt(2)*r/4) + 6.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 3.0*r*J_sqrt(1, 2, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 1.41421*J_asin(0, 1, sqrt(2)*r/4)/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4))
        at r = D gamma / v' = 1/v_prime(epsilon)
    dM1_R_deps = d dM1_R / d epsilon: its Chebyshev series differentiated term by term
    dM2_R = Chebyshev series in 2 epsilon - 1 (22 terms, dropped terms below 1e-16 relative) of
        -4.44288*epsilon*r**2/(21.2132*r*J_asin(1, 1, sqrt(2)*r/4) + 30.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 4.44288*epsilon/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 57.7575*r**2/(254.558*r*J_asin(1, 1, sqrt(2)*r/4) + 360.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 4.44288/(2.82843*r*J_asin(1, 1, sqrt(2)*r/4) + 4.0*J_sqrt(0, 0, sqrt(2)*r/4))
        at r = D gamma / v' = 1/v_prime(epsilon)
    dM2_R_deps = d dM2_R / d epsilon: its Chebyshev series differentiated term by term
    v_hat = v' / (D gamma): the root of eq 14, D gamma dM1 = dE, tabulated as a Chebyshev series
    v_hat_deps = d v_hat / d epsilon: its Chebyshev series differentiated term by term
    w2_R = Chebyshev series in 2 epsilon - 1 (23 terms, dropped terms below 1e-16 relative) of
        4.24264*r**3*J_asin(1, 1, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 16.9706*r**3*J_asin(3, 1, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 16.9706*r**3*J_asin(5, 1, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 6.0*r**2*J_sqrt(0, 0, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) - 24.0*r**2*J_sqrt(2, 0, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 4.0*r**2*J_sqrt(2, 2, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 24.0*r**2*J_sqrt(4, 0, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 16.9706*r*J_asin(1, 1, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4)) + 16.0*J_sqrt(0, 0, sqrt(2)*r/4)/(16.9706*r*J_asin(1, 1, sqrt(2)*r/4) + 24.0*J_sqrt(0, 0, sqrt(2)*r/4))
        at r = D gamma / v' = 1/v_prime(epsilon)

with dM1: dM1/m, coefficient of (D gamma)^j v'^(1-j), dM2: dM2/m, coefficient of (D gamma)^j v'^(1-j), dE: dE/m, coefficient of (D gamma)^j v'^(2-j), w2: w'^2, coefficient of gamma^j (v'/D)^(2-j).
"""

import numpy

MODEL = 'exact_flux'
CONFIG = {'name': 'exact_flux', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'flux', 'contact': 'rough', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = 'bad4b55b8e0d5a099e1f46e05889fb2e021e1be7feb669a45f29adc6c2a3e1aa'
OPERATION_COUNT = {'R': 159, 'v_prime': 155, 'w_prime': 229, 'delta_M1': 293, 'delta_M2': 224, 'delta_E': 228, 'T21_star': 303, 'T22_star': 235, 'Tr_over_Tt': 72, 'evaluate': 526, 'derivatives': 749}
OUTPUTS = ('R', 'v_prime', 'w_prime', 'delta_M1', 'delta_M2', 'delta_E', 'T21_star', 'T22_star', 'Tr_over_Tt')

#: the derived coefficients in the report's printed forms (see roughdisks coefficients)
COEFFICIENTS = {

}

_DE_R = (
    0.44830137670117365,
    -0.3415803639963667,
    -0.010283193891197697,
    0.0014391342355619579,
    -0.0002007452226457696,
    2.815922476867683e-05,
    -4.028452643043051e-06,
    5.993948328267737e-07,
    -9.483513997415135e-08,
    1.623122479780335e-08,
    -3.016892327262598e-09,
    6.02603427626053e-10,
    -1.2705642036614317e-10,
    2.7799961558856813e-11,
    -6.235175230776316e-12,
    1.4230292238335532e-12,
    -3.29196924659444e-13,
    7.704932369756564e-14,
    -1.822957061368626e-14,
    4.357789871019641e-15,
    -1.0520992052228402e-15,
    2.564148315375621e-16,
    -6.305039585988051e-17,
)

_DM1_R = (
    0.35047961356227614,
    -0.09505051408960759,
    -0.039178023069630655,
    -0.005838774545637885,
    -0.0019571126492919306,
    -0.0006322874379336629,
    -0.0002332138592986109,
    -8.897434511538952e-05,
    -3.541902487483016e-05,
    -1.4454580034211182e-05,
    -6.030281243520429e-06,
    -2.5572536254037525e-06,
    -1.099679134731041e-06,
    -4.782685549117014e-07,
    -2.1003779850129106e-07,
    -9.300434821603261e-08,
    -4.1479015440656806e-08,
    -1.861539804517032e-08,
    -8.400776361022302e-09,
    -3.809775369464646e-09,
    -1.735356508077471e-09,
    -7.935885161073863e-10,
    -3.6421346422548324e-10,
    -1.6769838284440472e-10,
    -7.744460674483078e-11,
    -3.5862062489111445e-11,
    -1.664817085651602e-11,
    -7.746423406067133e-12,
    -3.6121435324695997e-12,
    -1.6876850563000705e-12,
    -7.899887622939638e-13,
    -3.7042470472538086e-13,
    -1.739723005634876e-13,
    -8.183094246812615e-14,
    -3.8545388193463335e-14,
    -1.8180606980272626e-14,
    -8.586025902585061e-15,
    -4.059695110462426e-15,
    -1.9216932712346285e-15,
    -9.106224971579956e-16,
    -4.319490753132458e-16,
    -2.0509004770611965e-16,
    -9.746621382730298e-17,
    -4.635986289194933e-17,
    -2.2069429883268062e-17,
)

_DM1_R_DEPS = (
    -0.2330346788764121,
    -0.35177772641657223,
    -0.08586730139439383,
    -0.03835354185952702,
    -0.015802006846739207,
    -0.007039739470856126,
    -0.0031562580880659472,
    -0.0014426068476894648,
    -0.0006649764248350405,
    -0.0003091980516948996,
    -0.00014461154360343787,
    -6.798680195408241e-05,
    -3.209238408567275e-05,
    -1.5202203486992445e-05,
    -7.2224192302642745e-06,
    -3.440086770920144e-06,
    -1.642158337302317e-06,
    -7.854297827181085e-07,
    -3.763112702307351e-07,
    -1.8057388472450276e-07,
    -8.676834215142201e-08,
    -4.1745364078305084e-08,
    -2.0106906798401562e-08,
    -9.694579226462562e-09,
    -4.678655576716327e-09,
    -2.2598969789588065e-09,
    -1.0924493278051827e-09,
    -5.284872098811406e-10,
    -2.5583559994993253e-10,
    -1.2392713424454557e-10,
    -6.006413341912435e-11,
    -2.91284827692699e-11,
    -1.4131470033177125e-11,
    -6.8600282971434865e-12,
    -3.329785627384473e-12,
    -1.6178555028324738e-12,
    -7.845006501463053e-13,
    -3.81467772860225e-13,
    -1.8366577379786622e-13,
    -8.937039563256141e-14,
    -4.160866424121891e-14,
    -2.0258543582442077e-14,
    -7.973896417415285e-15,
    -3.884219659455179e-15,
)

_DM2_R = (
    -0.60516195888539,
    -0.12100966204106067,
    0.0026206731091396474,
    -0.0003574078361052031,
    4.8837231421759475e-05,
    -6.759430422925064e-06,
    9.631085373337654e-07,
    -1.4422054307720167e-07,
    2.316599362770922e-08,
    -4.040549148876296e-09,
    7.63908199890858e-10,
    -1.5447418142432896e-10,
    3.2840310148273687e-11,
    -7.23246907486393e-12,
    1.6333650489329836e-12,
    -3.759437509751479e-13,
    8.787599502825523e-14,
    -2.08170988866441e-14,
    4.990818771953568e-15,
    -1.2096362174679515e-15,
    2.961095872712417e-16,
    -7.314356281869313e-17,
)

_DM2_R_DEPS = (
    -0.2442334608189809,
    0.021770668722695844,
    -0.004428273473719099,
    0.0008052838495786655,
    -0.00013937944045666124,
    2.3888146830513957e-05,
    -4.190831998159951e-06,
    7.735419345035871e-07,
    -1.5265679199830464e-07,
    3.2230138416892076e-08,
    -7.197022638758004e-09,
    1.6738104212577548e-09,
    -4.001586560875293e-10,
    9.747553414061776e-11,
    -2.4070264194605007e-11,
    6.007091400370691e-12,
    -1.5136391360961334e-12,
    3.830277185623562e-13,
    -9.807641180433454e-14,
    2.3688766981699335e-14,
    -6.144059276770223e-15,
)

_V_HAT = (
    1.043067623325508,
    0.6792301889568019,
    0.23104999604546025,
    0.09540613094065181,
    0.04100982548892427,
    0.018199118506325777,
    0.008222552536146656,
    0.003764411901517242,
    0.0017399422901208605,
    0.0008101889740935983,
    0.00037947280894163937,
    0.00017858448834304674,
    8.437653656200488e-05,
    3.999859006584793e-05,
    1.9015253196373258e-05,
    9.062046413096982e-06,
    4.3279437835420755e-06,
    2.0708889931211907e-06,
    9.92566235968119e-07,
    4.764441861986424e-07,
    2.2900692686503817e-07,
    1.1020796304474072e-07,
    5.309536231687926e-08,
    2.560574082895406e-08,
    1.2359999525813945e-08,
    5.971282025257063e-09,
    2.8870623923275e-09,
    1.3968792020256323e-09,
    6.763212125599322e-10,
    3.276561948715635e-10,
    1.5883154365801329e-10,
    7.703563885063716e-11,
    3.7382495590935054e-11,
    1.8149014135147954e-11,
    8.815229223422854e-12,
    4.283499728439616e-12,
    2.0822751929291607e-12,
    1.012610159825938e-12,
    4.926091655618927e-13,
    2.397235506209296e-13,
    1.1669694344021233e-13,
    5.6825325781941735e-14,
    2.7679080817967664e-14,
    1.3485986505101492e-14,
    6.5724844029199196e-15,
    3.203959546587075e-15,
    1.562249049728636e-15,
    7.619294817259914e-16,
    3.7168609469474415e-16,
    1.813555700654837e-16,
    8.850642434764397e-17,
)

_V_HAT_DEPS = (
    2.185508921330074,
    2.77824346475228,
    1.6540970868329405,
    0.9298434963885978,
    0.5092235155451188,
    0.2736862885658095,
    0.14524114541860325,
    0.07634502769828976,
    0.03983761217612048,
    0.020666874414422224,
    0.010670809108750944,
    0.005487962056756651,
    0.0028130916216568876,
    0.0014378883017804175,
    0.0007331649382327954,
    0.0003730341227835153,
    0.00018944215344697649,
    9.604572063682247e-05,
    4.86217019147355e-05,
    2.4580951647117898e-05,
    1.2411943763638679e-05,
    6.260397497914843e-06,
    3.1544748678804607e-06,
    1.5880056140294682e-06,
    7.98746711616687e-07,
    4.014456595513294e-07,
    2.0161850909098065e-07,
    1.0119117074926937e-07,
    5.0755555272212356e-08,
    2.5443194942556966e-08,
    1.2747436667110986e-08,
    6.383409703595369e-09,
    3.195017449631979e-09,
    1.5984502679556824e-09,
    7.99347583792449e-10,
    3.9957909357017424e-10,
    1.9965762181090273e-10,
    9.973146578837513e-11,
    4.979131815666392e-11,
    2.4854872622967437e-11,
    1.2394444259798897e-11,
    6.1833616725334615e-12,
    3.0750908315604515e-12,
    1.5332760951148945e-12,
    7.555011526829948e-13,
    3.765188402009887e-13,
    1.787884342973212e-13,
    8.906501505091966e-14,
    3.554569173283481e-14,
    1.770128486952879e-14,
)

_W2_R = (
    0.9256435608764524,
    -0.2523736483492082,
    0.03425752939692219,
    -0.0046304511882622945,
    0.0006224610930685968,
    -8.290409030405165e-05,
    1.0843519665331301e-05,
    -1.3659818851556247e-06,
    1.582976537286954e-07,
    -1.4663074893008565e-08,
    3.0631900612055857e-10,
    3.6683000986328706e-10,
    -1.4751185752531358e-10,
    4.3192312619145456e-11,
    -1.1329675254902925e-11,
    2.8263114284842377e-12,
    -6.878960734053317e-13,
    1.655359428528581e-13,
    -3.968925719804101e-14,
    9.52626570399119e-15,
    -2.2957718224753444e-15,
    5.5651308089600585e-16,
    -1.3583192124297283e-16,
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
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    v_hat = _clenshaw(_V_HAT, epsilon)
    return (1/4)*numpy.sqrt(2)/v_hat


def v_prime(epsilon):
    """translational fluctuation v' / (D gamma) (eq 33).

    v_prime = v_hat

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    v_hat = _clenshaw(_V_HAT, epsilon)
    return v_hat


def w_prime(epsilon):
    """rotational fluctuation w' / gamma (eq 34).

    w_prime = v_hat*sqrt(w2_R)

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    v_hat, w2_R = _chebyshev_sums((_V_HAT, _W2_R), epsilon)
    return v_hat*numpy.sqrt(w2_R)


def delta_M1(epsilon):
    """momentum transfer per collision dM1 / (m D gamma) (eq 23).

    delta_M1 = dM1_R*v_hat

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM1_R, v_hat = _chebyshev_sums((_DM1_R, _V_HAT), epsilon)
    return dM1_R*v_hat


def delta_M2(epsilon):
    """momentum transfer per collision dM2 / (m D gamma) (eq 25), negative.

    delta_M2 = dM2_R*v_hat

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM2_R, v_hat = _chebyshev_sums((_DM2_R, _V_HAT), epsilon)
    return dM2_R*v_hat


def delta_E(epsilon):
    """energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14.

    delta_E = dE_R*v_hat**2

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dE_R, v_hat = _chebyshev_sums((_DE_R, _V_HAT), epsilon)
    return dE_R*v_hat**2


def T21_star(epsilon, concentration, Co):
    """shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a).

    T21_star = dM1_R*inv_gap*v_hat**2

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM1_R, v_hat = _chebyshev_sums((_DM1_R, _V_HAT), epsilon)
    x0 = numpy.sqrt(concentration)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return dM1_R*inv_gap*v_hat**2


def T22_star(epsilon, concentration, Co):
    """normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b).

    T22_star = -dM2_R*inv_gap*v_hat**2

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    dM2_R, v_hat = _chebyshev_sums((_DM2_R, _V_HAT), epsilon)
    x0 = numpy.sqrt(concentration)
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    return -dM2_R*inv_gap*v_hat**2


def Tr_over_Tt(epsilon):
    """rotational over translational fluctuation energy (eq 37-38).

    Tr_over_Tt = w2_R/8

    with
    inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)

    Broadcasts like a numpy ufunc over its array arguments.
    """
    w2_R = _clenshaw(_W2_R, epsilon)
    return (1/8)*w2_R


def evaluate(epsilon, concentration, Co):
    """All outputs at once, sharing common subexpressions.

    Returns a dict keyed by output name; see each single-output function.
    """
    dE_R, dM1_R, dM2_R, v_hat, w2_R = _chebyshev_sums((_DE_R, _DM1_R, _DM2_R, _V_HAT, _W2_R), epsilon)
    x0 = numpy.sqrt(concentration)
    x1 = v_hat**2
    inv_gap = x0*(numpy.sqrt(Co) + x0)/(Co - concentration)
    x2 = inv_gap*x1
    return {
        'R': (1/4)*numpy.sqrt(2)/v_hat,
        'v_prime': v_hat,
        'w_prime': v_hat*numpy.sqrt(w2_R),
        'delta_M1': dM1_R*v_hat,
        'delta_M2': dM2_R*v_hat,
        'delta_E': dE_R*x1,
        'T21_star': dM1_R*x2,
        'T22_star': -dM2_R*x2,
        'Tr_over_Tt': (1/8)*w2_R,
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
    dM1_R, dM1_R_deps, dM2_R, dM2_R_deps, v_hat, v_hat_deps = _chebyshev_sums((_DM1_R, _DM1_R_DEPS, _DM2_R, _DM2_R_DEPS, _V_HAT, _V_HAT_DEPS), epsilon)
    x0 = v_hat**2
    x1 = dM1_R*x0
    x2 = Co - concentration
    x3 = 1/(x2)
    x4 = (1/2)*x3
    x5 = x1*x4
    x6 = numpy.sqrt(concentration)
    x7 = numpy.sqrt(Co) + x6
    x8 = x6*x7
    x9 = x8/x2**2
    x10 = x7/x6
    x11 = dM2_R*x0
    x12 = x11*x4
    x13 = x3*x8
    x14 = x0*x13
    x15 = 2*v_hat*v_hat_deps*x13
    return {
        'dT21_star_dconcentration': x1*x9 + x10*x5 + x5,
        'dT22_star_dconcentration': -x10*x12 - x11*x9 - x12,
        'dT21_star_depsilon': dM1_R*x15 + dM1_R_deps*x14,
        'dT22_star_depsilon': -dM2_R*x15 - dM2_R_deps*x14,
    }


#: the statements of `evaluate` as (target, code, names read), the outputs last:
#: roughdisks.kernels builds from them a function of any subset of outputs
STATEMENTS = (
    ('dE_R', '_clenshaw(_DE_R, epsilon)', ('epsilon',)),
    ('dM1_R', '_clenshaw(_DM1_R, epsilon)', ('epsilon',)),
    ('dM2_R', '_clenshaw(_DM2_R, epsilon)', ('epsilon',)),
    ('v_hat', '_clenshaw(_V_HAT, epsilon)', ('epsilon',)),
    ('w2_R', '_clenshaw(_W2_R, epsilon)', ('epsilon',)),
    ('x0', 'numpy.sqrt(concentration)', ('concentration',)),
    ('x1', 'v_hat**2', ('v_hat',)),
    ('inv_gap', 'x0*(numpy.sqrt(Co) + x0)/(Co - concentration)', ('Co', 'concentration', 'x0')),
    ('x2', 'inv_gap*x1', ('inv_gap', 'x1')),
)
RETURNS = (
    ('R', '(1/4)*numpy.sqrt(2)/v_hat', ('v_hat',)),
    ('v_prime', 'v_hat', ('v_hat',)),
    ('w_prime', 'v_hat*numpy.sqrt(w2_R)', ('v_hat', 'w2_R')),
    ('delta_M1', 'dM1_R*v_hat', ('dM1_R', 'v_hat')),
    ('delta_M2', 'dM2_R*v_hat', ('dM2_R', 'v_hat')),
    ('delta_E', 'dE_R*x1', ('dE_R', 'x1')),
    ('T21_star', 'dM1_R*x2', ('dM1_R', 'x2')),
    ('T22_star', '-dM2_R*x2', ('dM2_R', 'x2')),
    ('Tr_over_Tt', '(1/8)*w2_R', ('w2_R',)),
)
