/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: exact_flux (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
 * SymPy 1.14.0; derivation inputs sha256: bad4b55b8e0d5a099e1f46e05889fb2e021e1be7feb669a45f29adc6c2a3e1aa
 * Operation count (after CSE): R: 159, v_prime: 155, w_prime: 229, delta_M1: 293, delta_M2: 224, delta_E: 228, T21_star: 303, T22_star: 235, Tr_over_Tt: 72, dT21_star_dconcentration: 310, dT22_star_dconcentration: 242, dT21_star_depsilon: 594, dT22_star_depsilon: 457, evaluate: 905
 * ---------------------------------------------------------------------------
 * Constitutive relations of the 'exact_flux' model (Shen & Hopkins, rough disks).
 * All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
 * concentration the area concentration C in (0, Co), Co the densest concentration
 * (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
 * R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
 * Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
 * Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
 */
#include <math.h>
#include <stddef.h>

#include "roughdisks_exact_flux.h"

/* Chebyshev series in 2 epsilon - 1 (23 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DE_R[23] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (45 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM1_R[45] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (44 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM1_R_DEPS[44] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (22 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM2_R[22] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (21 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM2_R_DEPS[21] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (51 terms; dropped terms below 1e-16 relative) */
static const double SERIES_V_HAT[51] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (50 terms; dropped terms below 1e-16 relative) */
static const double SERIES_V_HAT_DEPS[50] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (23 terms; dropped terms below 1e-16 relative) */
static const double SERIES_W2_R[23] = {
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
};

/* sum_k c[k] T_k(2 epsilon - 1), by Clenshaw's recurrence */
static double clenshaw(const double *c, int n, double epsilon)
{
    const double t2 = 4.0 * epsilon - 2.0;
    double b1 = 0.0, b2 = 0.0;
    for (int k = n - 1; k > 0; --k) {
        const double b0 = c[k] + t2 * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    return c[0] + 0.5 * t2 * b1 - b2;
}

double roughdisks_exact_flux_R(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    return (1.0/4.0)*sqrt(2)/v_hat;
}

double roughdisks_exact_flux_v_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    return v_hat;
}

double roughdisks_exact_flux_w_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double w2_R = clenshaw(SERIES_W2_R, 23, epsilon);
    return v_hat*sqrt(w2_R);
}

double roughdisks_exact_flux_delta_M1(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM1_R = clenshaw(SERIES_DM1_R, 45, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    return dM1_R*v_hat;
}

double roughdisks_exact_flux_delta_M2(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM2_R = clenshaw(SERIES_DM2_R, 22, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    return dM2_R*v_hat;
}

double roughdisks_exact_flux_delta_E(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_R = clenshaw(SERIES_DE_R, 23, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    return dE_R*pow(v_hat, 2);
}

double roughdisks_exact_flux_T21_star(double epsilon, double concentration, double Co)
{
    const double dM1_R = clenshaw(SERIES_DM1_R, 45, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double x0 = sqrt(concentration);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return dM1_R*inv_gap*pow(v_hat, 2);
}

double roughdisks_exact_flux_T22_star(double epsilon, double concentration, double Co)
{
    const double dM2_R = clenshaw(SERIES_DM2_R, 22, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double x0 = sqrt(concentration);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return -dM2_R*inv_gap*pow(v_hat, 2);
}

double roughdisks_exact_flux_Tr_over_Tt(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double w2_R = clenshaw(SERIES_W2_R, 23, epsilon);
    return (1.0/8.0)*w2_R;
}

double roughdisks_exact_flux_dT21_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dM1_R = clenshaw(SERIES_DM1_R, 45, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double x0 = Co - concentration;
    const double x1 = dM1_R*pow(v_hat, 2);
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_exact_flux_dT22_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dM2_R = clenshaw(SERIES_DM2_R, 22, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double x0 = Co - concentration;
    const double x1 = dM2_R*pow(v_hat, 2);
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return -x2 - x2*x4/x3 - x1*x3*x4/pow(x0, 2);
}

double roughdisks_exact_flux_dT21_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dM1_R = clenshaw(SERIES_DM1_R, 45, epsilon);
    const double dM1_R_deps = clenshaw(SERIES_DM1_R_DEPS, 44, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, 50, epsilon);
    const double x0 = sqrt(concentration);
    const double x1 = x0*(sqrt(Co) + x0)/(Co - concentration);
    return 2*dM1_R*v_hat*v_hat_deps*x1 + dM1_R_deps*pow(v_hat, 2)*x1;
}

double roughdisks_exact_flux_dT22_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dM2_R = clenshaw(SERIES_DM2_R, 22, epsilon);
    const double dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, 21, epsilon);
    const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
    const double v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, 50, epsilon);
    const double x0 = sqrt(concentration);
    const double x1 = x0*(sqrt(Co) + x0)/(Co - concentration);
    return -2*dM2_R*v_hat*v_hat_deps*x1 - dM2_R_deps*pow(v_hat, 2)*x1;
}

void roughdisks_exact_flux_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon)
{
    for (size_t i = 0; i < n; ++i) {
        const double epsilon = epsilon_[i];
        const double concentration = concentration_[i];
        const double dE_R = clenshaw(SERIES_DE_R, 23, epsilon);
        const double dM1_R = clenshaw(SERIES_DM1_R, 45, epsilon);
        const double dM1_R_deps = clenshaw(SERIES_DM1_R_DEPS, 44, epsilon);
        const double dM2_R = clenshaw(SERIES_DM2_R, 22, epsilon);
        const double dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, 21, epsilon);
        const double v_hat = clenshaw(SERIES_V_HAT, 51, epsilon);
        const double v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, 50, epsilon);
        const double w2_R = clenshaw(SERIES_W2_R, 23, epsilon);
        const double x0 = Co - concentration;
        const double x1 = 1.0/x0;
        const double x2 = sqrt(concentration);
        const double x3 = sqrt(Co) + x2;
        const double x4 = x2*x3;
        const double x5 = x1*x4;
        const double x6 = dM1_R*v_hat;
        const double x7 = dM2_R*v_hat;
        const double x8 = pow(v_hat, 2);
        const double x10 = dM1_R*x8;
        const double x11 = (1.0/2.0)*x1;
        const double x12 = x10*x11;
        const double x13 = x4/pow(x0, 2);
        const double x14 = x3/x2;
        const double x15 = dM2_R*x8;
        const double x16 = x11*x15;
        const double x17 = x5*x8;
        const double x18 = 2*v_hat_deps*x5;
        const double inv_gap = x5;
        const double x9 = inv_gap*x8;
        if (R) R[i] = (1.0/4.0)*sqrt(2)/v_hat;
        if (v_prime) v_prime[i] = v_hat;
        if (w_prime) w_prime[i] = v_hat*sqrt(w2_R);
        if (delta_M1) delta_M1[i] = x6;
        if (delta_M2) delta_M2[i] = x7;
        if (delta_E) delta_E[i] = dE_R*x8;
        if (T21_star) T21_star[i] = dM1_R*x9;
        if (T22_star) T22_star[i] = -dM2_R*x9;
        if (Tr_over_Tt) Tr_over_Tt[i] = (1.0/8.0)*w2_R;
        if (dT21_star_dconcentration) dT21_star_dconcentration[i] = x10*x13 + x12*x14 + x12;
        if (dT22_star_dconcentration) dT22_star_dconcentration[i] = -x13*x15 - x14*x16 - x16;
        if (dT21_star_depsilon) dT21_star_depsilon[i] = dM1_R_deps*x17 + x18*x6;
        if (dT22_star_depsilon) dT22_star_depsilon[i] = -dM2_R_deps*x17 - x18*x7;
    }
}
