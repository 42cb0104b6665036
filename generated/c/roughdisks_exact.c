/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: exact (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
 * SymPy 1.14.0; derivation inputs sha256: 3c53691b5951572fec59f9e67e8f5bb84e3e52bf9fde62fe13d8b1a8db1ca532
 * Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 87, delta_E: 15, T21_star: 22, T22_star: 98, Tr_over_Tt: 17, dT21_star_dconcentration: 29, dT22_star_dconcentration: 102, dT21_star_depsilon: 34, dT22_star_depsilon: 181, evaluate: 231
 * ---------------------------------------------------------------------------
 * Constitutive relations of the 'exact' model (Shen & Hopkins, rough disks).
 * All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
 * concentration the area concentration C in (0, Co), Co the densest concentration
 * (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
 * R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
 * Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
 * Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
 */
#include <math.h>
#include <stddef.h>

#include "roughdisks_exact.h"

/* Chebyshev series in 2 epsilon - 1 (24 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM2_R[24] = {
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
};

/* Chebyshev series in 2 epsilon - 1 (23 terms; dropped terms below 1e-16 relative) */
static const double SERIES_DM2_R_DEPS[23] = {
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

double roughdisks_exact_R(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return (1.0/4.0)*sqrt(2)/v_hat;
}

double roughdisks_exact_v_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return v_hat;
}

double roughdisks_exact_w_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double w2_0 = 1.0;
    const double w2_2 = 0.125;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return sqrt(pow(v_hat, 2)*w2_0 + w2_2);
}

double roughdisks_exact_delta_M1(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    return dM1_1;
}

double roughdisks_exact_delta_M2(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_R = clenshaw(SERIES_DM2_R, 24, epsilon);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dM2_R*v_hat;
}

double roughdisks_exact_delta_E(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dE_0*pow(v_hat, 2) + dE_2;
}

double roughdisks_exact_T21_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return dM1_1*inv_gap*v_hat;
}

double roughdisks_exact_T22_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_R = clenshaw(SERIES_DM2_R, 24, epsilon);
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return -dM2_R*inv_gap*pow(v_hat, 2);
}

double roughdisks_exact_Tr_over_Tt(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double w2_0 = 1.0;
    const double w2_2 = 0.125;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return (1.0/8.0)*w2_0 + (1.0/8.0)*w2_2/pow(v_hat, 2);
}

double roughdisks_exact_dT21_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double x0 = Co - concentration;
    const double x1 = dM1_1*sqrt((-dE_2 + dM1_1)/dE_0);
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_exact_dT22_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_R = clenshaw(SERIES_DM2_R, 24, epsilon);
    const double x0 = Co - concentration;
    const double x1 = dM2_R*(-dE_2 + dM1_1)/dE_0;
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return -x2 - x2*x4/x3 - x1*x3*x4/pow(x0, 2);
}

double roughdisks_exact_dT21_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_0_deps = -0.5 * epsilon;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dE_2_deps = -0.0625 * epsilon;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM1_1_deps = 0.1061032953945969;
    const double x0 = 1.0/dE_0;
    const double x1 = sqrt(concentration);
    const double x2 = -dE_2 + dM1_1;
    const double x3 = x1*sqrt(x0*x2)*(sqrt(Co) + x1)/(Co - concentration);
    const double x4 = (1.0/2.0)*dM1_1*x3;
    const double x5 = x4/x2;
    return -dE_0_deps*x0*x4 - dE_2_deps*x5 + dM1_1_deps*(x3 + x5);
}

double roughdisks_exact_dT22_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_0_deps = -0.5 * epsilon;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dE_2_deps = -0.0625 * epsilon;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM1_1_deps = 0.1061032953945969;
    const double dM2_R = clenshaw(SERIES_DM2_R, 24, epsilon);
    const double dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, 23, epsilon);
    const double x0 = sqrt(concentration);
    const double x1 = 1.0/(Co - concentration);
    const double x2 = sqrt(Co) + x0;
    const double x3 = x0*x1*x2/dE_0;
    const double x4 = dM2_R*x3;
    const double x5 = -dE_2 + dM1_1;
    return dE_2_deps*x4 - dM1_1_deps*x4 - dM2_R_deps*x3*x5 + dE_0_deps*dM2_R*x0*x1*x2*x5/pow(dE_0, 2);
}

void roughdisks_exact_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon)
{
    for (size_t i = 0; i < n; ++i) {
        const double epsilon = epsilon_[i];
        const double concentration = concentration_[i];
        const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
        const double dE_0_deps = -0.5 * epsilon;
        const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
        const double dE_2_deps = -0.0625 * epsilon;
        const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
        const double dM1_1_deps = 0.1061032953945969;
        const double dM2_R = clenshaw(SERIES_DM2_R, 24, epsilon);
        const double dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, 23, epsilon);
        const double w2_0 = 1.0;
        const double w2_2 = 0.125;
        const double x0 = 1.0/dE_0;
        const double x1 = -dE_2 + dM1_1;
        const double x2 = x0*x1;
        const double x3 = sqrt(x2);
        const double x4 = Co - concentration;
        const double x5 = 1.0/x4;
        const double x6 = sqrt(concentration);
        const double x7 = sqrt(Co) + x6;
        const double x8 = x6*x7;
        const double x9 = x5*x8;
        const double x11 = dM1_1*x3;
        const double x12 = (1.0/2.0)*x5;
        const double x13 = x11*x12;
        const double x14 = x8/pow(x4, 2);
        const double x15 = x7/x6;
        const double x16 = dM2_R*x2;
        const double x17 = x12*x16;
        const double x18 = (1.0/2.0)*x11*x9;
        const double x19 = x18/x1;
        const double x20 = dM2_R*x9;
        const double x21 = x0*x20;
        const double v_hat = x3;
        const double x10 = pow(v_hat, 2);
        const double inv_gap = x9;
        if (R) R[i] = (1.0/4.0)*sqrt(2)/v_hat;
        if (v_prime) v_prime[i] = v_hat;
        if (w_prime) w_prime[i] = sqrt(w2_0*x10 + w2_2);
        if (delta_M1) delta_M1[i] = dM1_1;
        if (delta_M2) delta_M2[i] = dM2_R*v_hat;
        if (delta_E) delta_E[i] = dE_0*x10 + dE_2;
        if (T21_star) T21_star[i] = dM1_1*inv_gap*v_hat;
        if (T22_star) T22_star[i] = -dM2_R*inv_gap*x10;
        if (Tr_over_Tt) Tr_over_Tt[i] = (1.0/8.0)*w2_0 + (1.0/8.0)*w2_2/x10;
        if (dT21_star_dconcentration) dT21_star_dconcentration[i] = x11*x14 + x13*x15 + x13;
        if (dT22_star_dconcentration) dT22_star_dconcentration[i] = -x14*x16 - x15*x17 - x17;
        if (dT21_star_depsilon) dT21_star_depsilon[i] = -dE_0_deps*x0*x18 - dE_2_deps*x19 + dM1_1_deps*(x19 + x3*x9);
        if (dT22_star_depsilon) dT22_star_depsilon[i] = dE_2_deps*x21 - dM1_1_deps*x21 - dM2_R_deps*x2*x9 + dE_0_deps*x1*x20/pow(dE_0, 2);
    }
}
