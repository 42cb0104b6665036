/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: series_r8 (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=series_r8;panel_nodes=40;r_order=8;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
 * SymPy 1.14.0; derivation inputs sha256: a3562dd585e6693d6dc7e8fc6c0a06e17a581a9450ea2890598fc25efc7021d3
 * Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 34, delta_E: 15, T21_star: 22, T22_star: 43, Tr_over_Tt: 17, dT21_star_dconcentration: 29, dT22_star_dconcentration: 52, dT21_star_depsilon: 34, dT22_star_depsilon: 89, evaluate: 177
 * ---------------------------------------------------------------------------
 * Constitutive relations of the 'series_r8' model (Shen & Hopkins, rough disks).
 * All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
 * concentration the area concentration C in (0, Co), Co the densest concentration
 * (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
 * R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
 * Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
 * Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
 */
#include <math.h>
#include <stddef.h>

#include "roughdisks_series_r8.h"

double roughdisks_series_r8_R(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return (1.0/4.0)*sqrt(2)/v_hat;
}

double roughdisks_series_r8_v_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return v_hat;
}

double roughdisks_series_r8_w_prime(double epsilon, double concentration, double Co)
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

double roughdisks_series_r8_delta_M1(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    return dM1_1;
}

double roughdisks_series_r8_delta_M2(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815;
    const double dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816;
    const double dM2_4 = -7.581470479507358e-05 * epsilon - 8.845048892758585e-05;
    const double dM2_6 = -2.3857774236211966e-06 * epsilon - 2.7834069942247293e-06;
    const double dM2_8 = -1.169498737069214e-07 * epsilon - 1.3644151932474163e-07;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dM2_0*v_hat + dM2_2/v_hat + dM2_4/pow(v_hat, 3) + dM2_6/pow(v_hat, 5) + dM2_8/pow(v_hat, 7);
}

double roughdisks_series_r8_delta_E(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    return dE_0*pow(v_hat, 2) + dE_2;
}

double roughdisks_series_r8_T21_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return dM1_1*inv_gap*v_hat;
}

double roughdisks_series_r8_T22_star(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815;
    const double dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816;
    const double dM2_4 = -7.581470479507358e-05 * epsilon - 8.845048892758585e-05;
    const double dM2_6 = -2.3857774236211966e-06 * epsilon - 2.7834069942247293e-06;
    const double dM2_8 = -1.169498737069214e-07 * epsilon - 1.3644151932474163e-07;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt((-dE_2 + dM1_1)/dE_0);
    const double x1 = pow(v_hat, 2);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return inv_gap*(-dM2_0*x1 - dM2_2 - dM2_4/x1 - dM2_6/pow(v_hat, 4) - dM2_8/pow(v_hat, 6));
}

double roughdisks_series_r8_Tr_over_Tt(double epsilon, double concentration, double Co)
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

double roughdisks_series_r8_dT21_star_dconcentration(double epsilon, double concentration, double Co)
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

double roughdisks_series_r8_dT22_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815;
    const double dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816;
    const double dM2_4 = -7.581470479507358e-05 * epsilon - 8.845048892758585e-05;
    const double dM2_6 = -2.3857774236211966e-06 * epsilon - 2.7834069942247293e-06;
    const double dM2_8 = -1.169498737069214e-07 * epsilon - 1.3644151932474163e-07;
    const double x0 = Co - concentration;
    const double x1 = -dE_2 + dM1_1;
    const double x2 = -pow(dE_0, 3)*dM2_8/pow(x1, 3) - pow(dE_0, 2)*dM2_6/pow(x1, 2) - dE_0*dM2_4/x1 - dM2_2 - dM2_0*x1/dE_0;
    const double x3 = (1.0/2.0)*x2/x0;
    const double x4 = sqrt(concentration);
    const double x5 = sqrt(Co) + x4;
    return x3 + x3*x5/x4 + x2*x4*x5/pow(x0, 2);
}

double roughdisks_series_r8_dT21_star_depsilon(double epsilon, double concentration, double Co)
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

double roughdisks_series_r8_dT22_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dE_0 = (-0.25 * epsilon) * epsilon + 0.3888888888888889;
    const double dE_0_deps = -0.5 * epsilon;
    const double dE_2 = (-0.03125 * epsilon) * epsilon + 0.04861111111111111;
    const double dE_2_deps = -0.0625 * epsilon;
    const double dM1_1 = 0.1061032953945969 * epsilon + 0.12378717796036304;
    const double dM1_1_deps = 0.1061032953945969;
    const double dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815;
    const double dM2_0_deps = -0.28657958412537815;
    const double dM2_2_deps = -0.009552652804179272;
    const double dM2_4 = -7.581470479507358e-05 * epsilon - 8.845048892758585e-05;
    const double dM2_4_deps = -7.581470479507358e-05;
    const double dM2_6 = -2.3857774236211966e-06 * epsilon - 2.7834069942247293e-06;
    const double dM2_6_deps = -2.3857774236211966e-06;
    const double dM2_8 = -1.169498737069214e-07 * epsilon - 1.3644151932474163e-07;
    const double dM2_8_deps = -1.169498737069214e-07;
    const double x0 = sqrt(concentration);
    const double x1 = 1.0/(Co - concentration);
    const double x2 = sqrt(Co) + x0;
    const double x3 = x0*x1*x2;
    const double x4 = 1.0/dE_0;
    const double x5 = -dE_2 + dM1_1;
    const double x6 = 1.0/x5;
    const double x7 = pow(x5, -2);
    const double x8 = pow(dE_0, 2);
    const double x9 = pow(x5, -3);
    const double x10 = pow(dE_0, 3);
    const double x11 = dE_0*x7;
    const double x12 = x8*x9;
    const double x13 = 2*dM2_6;
    const double x14 = 3*dM2_8;
    const double x15 = -dM2_0*x4 + dM2_4*x11 + x10*x14/pow(x5, 4) + x12*x13;
    return -dE_0*dM2_4_deps*x3*x6 + dE_0_deps*x0*x1*x2*(dM2_0*x5/x8 - dM2_4*x6 - x11*x13 - x12*x14) - dE_2_deps*x0*x1*x15*x2 + dM1_1_deps*x0*x1*x15*x2 - dM2_0_deps*x3*x4*x5 - dM2_2_deps*x3 - dM2_6_deps*x3*x7*x8 - dM2_8_deps*x10*x3*x9;
}

void roughdisks_series_r8_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon)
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
        const double dM2_0 = -0.28657958412537815 * epsilon - 0.28657958412537815;
        const double dM2_0_deps = -0.28657958412537815;
        const double dM2_2 = -0.009552652804179272 * epsilon - 0.011144761604875816;
        const double dM2_2_deps = -0.009552652804179272;
        const double dM2_4 = -7.581470479507358e-05 * epsilon - 8.845048892758585e-05;
        const double dM2_4_deps = -7.581470479507358e-05;
        const double dM2_6 = -2.3857774236211966e-06 * epsilon - 2.7834069942247293e-06;
        const double dM2_6_deps = -2.3857774236211966e-06;
        const double dM2_8 = -1.169498737069214e-07 * epsilon - 1.3644151932474163e-07;
        const double dM2_8_deps = -1.169498737069214e-07;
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
        const double x13 = (1.0/2.0)*x5;
        const double x14 = dM1_1*x3;
        const double x15 = x13*x14;
        const double x16 = x8/pow(x4, 2);
        const double x17 = x7/x6;
        const double x18 = 1.0/x1;
        const double x19 = dM2_4*x18;
        const double x20 = pow(dE_0, 2);
        const double x21 = pow(x1, -2);
        const double x22 = dM2_6*x21;
        const double x23 = pow(dE_0, 3);
        const double x24 = pow(x1, -3);
        const double x25 = dM2_8*x24;
        const double x26 = -dE_0*x19 - dM2_0*x2 - dM2_2 - x20*x22 - x23*x25;
        const double x27 = x13*x26;
        const double x28 = (1.0/2.0)*x14;
        const double x29 = x18*x9;
        const double x30 = dE_0*dM2_4*x21 - dM2_0*x0 + 2*dM2_6*x20*x24 + 3*dM2_8*x23/pow(x1, 4);
        const double v_hat = x3;
        const double x10 = 1.0/v_hat;
        const double x11 = pow(v_hat, 2);
        const double x12 = 1.0/x11;
        const double inv_gap = x9;
        if (R) R[i] = (1.0/4.0)*sqrt(2)*x10;
        if (v_prime) v_prime[i] = v_hat;
        if (w_prime) w_prime[i] = sqrt(w2_0*x11 + w2_2);
        if (delta_M1) delta_M1[i] = dM1_1;
        if (delta_M2) delta_M2[i] = dM2_0*v_hat + dM2_2*x10 + dM2_4/pow(v_hat, 3) + dM2_6/pow(v_hat, 5) + dM2_8/pow(v_hat, 7);
        if (delta_E) delta_E[i] = dE_0*x11 + dE_2;
        if (T21_star) T21_star[i] = dM1_1*inv_gap*v_hat;
        if (T22_star) T22_star[i] = inv_gap*(-dM2_0*x11 - dM2_2 - dM2_4*x12 - dM2_6/pow(v_hat, 4) - dM2_8/pow(v_hat, 6));
        if (Tr_over_Tt) Tr_over_Tt[i] = (1.0/8.0)*w2_0 + (1.0/8.0)*w2_2*x12;
        if (dT21_star_dconcentration) dT21_star_dconcentration[i] = x14*x16 + x15*x17 + x15;
        if (dT22_star_dconcentration) dT22_star_dconcentration[i] = x16*x26 + x17*x27 + x27;
        if (dT21_star_depsilon) dT21_star_depsilon[i] = -dE_0_deps*x0*x28*x9 - dE_2_deps*x18*x28*x9 + dM1_1_deps*(x28*x29 + x3*x9);
        if (dT22_star_depsilon) dT22_star_depsilon[i] = -dE_0*dM2_4_deps*x29 + dE_0_deps*x5*x6*x7*(-2*dE_0*x22 + dM2_0*x1/x20 - x19 - 3*x20*x25) - dE_2_deps*x30*x5*x6*x7 + dM1_1_deps*x30*x5*x6*x7 - dM2_0_deps*x2*x9 - dM2_2_deps*x9 - dM2_6_deps*x20*x21*x9 - dM2_8_deps*x23*x24*x9;
    }
}
