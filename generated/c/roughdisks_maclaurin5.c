/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: maclaurin5 (B=0;K=1/2;asin=linear;averages=derived;contact=rough;distribution=constant;maclaurin_terms=5;name=maclaurin5;panel_nodes=40;r_order=2;theta_nodes=64;trig=maclaurin;wedge_nodes=32;weighting=uniform)
 * SymPy 1.14.0; derivation inputs sha256: b3f30007dbad79b0e43ff0eb948fd2fa6af991549a5f5a5d4d8a8dbc421b2ae9
 * Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 19, delta_E: 15, T21_star: 22, T22_star: 29, Tr_over_Tt: 17, dT21_star_dconcentration: 29, dT22_star_dconcentration: 33, dT21_star_depsilon: 34, dT22_star_depsilon: 45, evaluate: 104
 * ---------------------------------------------------------------------------
 * Constitutive relations of the 'maclaurin5' model (Shen & Hopkins, rough disks).
 * All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
 * concentration the area concentration C in (0, Co), Co the densest concentration
 * (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
 * R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
 * Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
 * Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
 */
#include <math.h>
#include <stddef.h>

#include "roughdisks_maclaurin5.h"

double roughdisks_maclaurin5_R(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return (1.0/4.0)*sqrt(2)/v_hat;
}

double roughdisks_maclaurin5_v_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return v_hat;
}

double roughdisks_maclaurin5_w_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double w2_0 = 0.9977956178693022;
    const double w2_2 = 0.12200706678913037;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return sqrt(pow(v_hat, 2)*w2_0 + w2_2);
}

double roughdisks_maclaurin5_delta_M1(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    return dM1_1;
}

double roughdisks_maclaurin5_delta_M2(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double dM2_0 = -0.2865805993577096 * epsilon - 0.2865805993577096;
    const double dM2_2 = -0.009554151602035321 * epsilon - 0.011146260402731867;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dM2_0*v_hat + dM2_2/v_hat;
}

double roughdisks_maclaurin5_delta_E(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dE_0*pow(v_hat, 2) + dE_2;
}

double roughdisks_maclaurin5_T21_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return dM1_1*inv_gap*v_hat;
}

double roughdisks_maclaurin5_T22_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double dM2_0 = -0.2865805993577096 * epsilon - 0.2865805993577096;
    const double dM2_2 = -0.009554151602035321 * epsilon - 0.011146260402731867;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return inv_gap*(-dM2_0*pow(v_hat, 2) - dM2_2);
}

double roughdisks_maclaurin5_Tr_over_Tt(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double w2_0 = 0.9977956178693022;
    const double w2_2 = 0.12200706678913037;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return (1.0/8.0)*w2_0 + (1.0/8.0)*w2_2/pow(v_hat, 2);
}

double roughdisks_maclaurin5_dT21_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double x0 = Co - concentration;
    const double x1 = dM1_1*sqrt((-dE_2 + dM1_1)/dE_0);
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_maclaurin5_dT22_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double dM2_0 = -0.2865805993577096 * epsilon - 0.2865805993577096;
    const double dM2_2 = -0.009554151602035321 * epsilon - 0.011146260402731867;
    const double x0 = Co - concentration;
    const double x1 = -dM2_2 - dM2_0*(-dE_2 + dM1_1)/dE_0;
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_maclaurin5_dT21_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_0_deps = -0.5011021910653489 * epsilon;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dE_2_deps = -0.06399843513534084 * epsilon;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double dM1_1_deps = 0.1061049663346778;
    const double x0 = 1.0/dE_0;
    const double x1 = sqrt(concentration);
    const double x2 = -dE_2 + dM1_1;
    const double x3 = x1*sqrt(x0*x2)*(sqrt(Co) + x1)/(Co - concentration);
    const double x4 = (1.0/2.0)*dM1_1*x3;
    const double x5 = x4/x2;
    return -dE_0_deps*x0*x4 - dE_2_deps*x5 + dM1_1_deps*(x3 + x5);
}

double roughdisks_maclaurin5_dT22_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
    const double dE_0_deps = -0.5011021910653489 * epsilon;
    const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
    const double dE_2_deps = -0.06399843513534084 * epsilon;
    const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
    const double dM1_1_deps = 0.1061049663346778;
    const double dM2_0 = -0.2865805993577096 * epsilon - 0.2865805993577096;
    const double dM2_0_deps = -0.2865805993577096;
    const double dM2_2_deps = -0.009554151602035321;
    const double x0 = sqrt(concentration);
    const double x1 = 1.0/(Co - concentration);
    const double x2 = sqrt(Co) + x0;
    const double x3 = x0*x1*x2;
    const double x4 = 1.0/dE_0;
    const double x5 = x3*x4;
    const double x6 = -dE_2 + dM1_1;
    return dE_2_deps*dM2_0*x0*x1*x2*x4 - dM1_1_deps*dM2_0*x5 - dM2_0_deps*x5*x6 - dM2_2_deps*x3 + dE_0_deps*dM2_0*x0*x1*x2*x6/pow(dE_0, 2);
}

void roughdisks_maclaurin5_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon)
{
    for (size_t i = 0; i < n; ++i) {
        const double epsilon = epsilon_[i];
        const double concentration = concentration_[i];
        const double dE_0 = (-0.25055109553267446 * epsilon) * epsilon + 0.3891338202367442;
        const double dE_0_deps = -0.5011021910653489 * epsilon;
        const double dE_2 = (-0.03199921756767042 * epsilon) * epsilon + 0.0489446435106052;
        const double dE_2_deps = -0.06399843513534084 * epsilon;
        const double dM1_1 = 0.1061049663346778 * epsilon + 0.12378884890044395;
        const double dM1_1_deps = 0.1061049663346778;
        const double dM2_0 = -0.2865805993577096 * epsilon - 0.2865805993577096;
        const double dM2_0_deps = -0.2865805993577096;
        const double dM2_2 = -0.009554151602035321 * epsilon - 0.011146260402731867;
        const double dM2_2_deps = -0.009554151602035321;
        const double w2_0 = 0.9977956178693022;
        const double w2_2 = 0.12200706678913037;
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
        const double x12 = (1.0/2.0)*x5;
        const double x13 = dM1_1*x3;
        const double x14 = x12*x13;
        const double x15 = x8/pow(x4, 2);
        const double x16 = x7/x6;
        const double x17 = -dM2_0*x2 - dM2_2;
        const double x18 = x12*x17;
        const double x19 = (1.0/2.0)*x13*x9;
        const double x20 = x19/x1;
        const double v_hat = x3;
        const double x10 = 1.0/v_hat;
        const double x11 = pow(v_hat, 2);
        const double inv_gap = x9;
        if (R) R[i] = (1.0/4.0)*sqrt(2)*x10;
        if (v_prime) v_prime[i] = v_hat;
        if (w_prime) w_prime[i] = sqrt(w2_0*x11 + w2_2);
        if (delta_M1) delta_M1[i] = dM1_1;
        if (delta_M2) delta_M2[i] = dM2_0*v_hat + dM2_2*x10;
        if (delta_E) delta_E[i] = dE_0*x11 + dE_2;
        if (T21_star) T21_star[i] = dM1_1*inv_gap*v_hat;
        if (T22_star) T22_star[i] = inv_gap*(-dM2_0*x11 - dM2_2);
        if (Tr_over_Tt) Tr_over_Tt[i] = (1.0/8.0)*w2_0 + (1.0/8.0)*w2_2/x11;
        if (dT21_star_dconcentration) dT21_star_dconcentration[i] = x13*x15 + x14*x16 + x14;
        if (dT22_star_dconcentration) dT22_star_dconcentration[i] = x15*x17 + x16*x18 + x18;
        if (dT21_star_depsilon) dT21_star_depsilon[i] = -dE_0_deps*x0*x19 - dE_2_deps*x20 + dM1_1_deps*(x20 + x3*x9);
        if (dT22_star_depsilon) dT22_star_depsilon[i] = dE_2_deps*dM2_0*x0*x5*x6*x7 - dM1_1_deps*dM2_0*x0*x9 - dM2_0_deps*x2*x9 - dM2_2_deps*x9 + dE_0_deps*dM2_0*x1*x5*x6*x7/pow(dE_0, 2);
    }
}
