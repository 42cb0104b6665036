/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: printed (B=0;K=1/2;asin=linear;averages=printed;contact=rough;distribution=constant;maclaurin_terms=4;name=printed;panel_nodes=40;r_order=2;theta_nodes=64;trig=maclaurin;wedge_nodes=32;weighting=uniform)
 * SymPy 1.14.0; derivation inputs sha256: ecd502b7878590678afd08454371a778ba97d23ec0547dea10f0261d1259d1ba
 * Operation count (after CSE): R: 14, v_prime: 10, w_prime: 10, delta_M1: 2, delta_M2: 15, delta_E: 19, T21_star: 22, T22_star: 19, Tr_over_Tt: 9, dT21_star_dconcentration: 29, dT22_star_dconcentration: 26, dT21_star_depsilon: 34, dT22_star_depsilon: 29, evaluate: 114
 * ---------------------------------------------------------------------------
 * Constitutive relations of the 'printed' model (Shen & Hopkins, rough disks).
 * All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
 * concentration the area concentration C in (0, Co), Co the densest concentration
 * (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
 * R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
 * Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
 * Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
 */
#include <math.h>
#include <stddef.h>

#include "roughdisks_printed.h"

double roughdisks_printed_R(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double v_hat = sqrt(v2_num/v2_den);
    return (1.0/4.0)*sqrt(2)/v_hat;
}

double roughdisks_printed_v_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double v_hat = sqrt(v2_num/v2_den);
    return v_hat;
}

double roughdisks_printed_w_prime(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double w2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double w2_num = (-0.0038 * epsilon + 0.109) * epsilon + 0.128;
    return sqrt(w2_num/w2_den);
}

double roughdisks_printed_delta_M1(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM1_1 = 0.106 * epsilon + 0.124;
    return dM1_1;
}

double roughdisks_printed_delta_M2(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dM2_0 = -0.287 * epsilon - 0.287;
    const double dM2_2 = -0.012;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double v_hat = sqrt(v2_num/v2_den);
    return dM2_0*v_hat + dM2_2/v_hat;
}

double roughdisks_printed_delta_E(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double dE_0 = (-0.244 * epsilon) * epsilon + 0.386;
    const double dE_2 = (-0.0261 * epsilon) * epsilon + 0.0464;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double v_hat = sqrt(v2_num/v2_den);
    return dE_0*pow(v_hat, 2) + dE_2;
}

double roughdisks_printed_T21_star(double epsilon, double concentration, double Co)
{
    const double dM1_1 = 0.106 * epsilon + 0.124;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double x0 = sqrt(concentration);
    const double v_hat = sqrt(v2_num/v2_den);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return dM1_1*inv_gap*v_hat;
}

double roughdisks_printed_T22_star(double epsilon, double concentration, double Co)
{
    const double T22_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027;
    const double x0 = sqrt(concentration);
    const double inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration);
    return T22_num*inv_gap/T22_den;
}

double roughdisks_printed_Tr_over_Tt(double epsilon, double concentration, double Co)
{
    (void)concentration;
    (void)Co;
    const double Tr_0 = 0.128;
    const double Tr_den = (0.3 * epsilon + 1.1) * epsilon + 0.8;
    const double Tr_num = (-0.04 * epsilon) * epsilon + 0.06;
    return Tr_0 + Tr_num/Tr_den;
}

double roughdisks_printed_dT21_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double dM1_1 = 0.106 * epsilon + 0.124;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double x0 = Co - concentration;
    const double x1 = dM1_1*sqrt(v2_num/v2_den);
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_printed_dT22_star_dconcentration(double epsilon, double concentration, double Co)
{
    const double T22_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027;
    const double x0 = Co - concentration;
    const double x1 = T22_num/T22_den;
    const double x2 = (1.0/2.0)*x1/x0;
    const double x3 = sqrt(concentration);
    const double x4 = sqrt(Co) + x3;
    return x2 + x2*x4/x3 + x1*x3*x4/pow(x0, 2);
}

double roughdisks_printed_dT21_star_depsilon(double epsilon, double concentration, double Co)
{
    const double dM1_1 = 0.106 * epsilon + 0.124;
    const double dM1_1_deps = 0.106;
    const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double v2_den_deps = -0.488 * epsilon;
    const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
    const double v2_num_deps = 0.0522 * epsilon + 0.106;
    const double x0 = sqrt(concentration);
    const double x1 = 1.0/v2_den;
    const double x2 = x0*sqrt(v2_num*x1)*(sqrt(Co) + x0)/(Co - concentration);
    const double x3 = (1.0/2.0)*dM1_1*x2;
    return dM1_1_deps*x2 - v2_den_deps*x1*x3 + v2_num_deps*x3/v2_num;
}

double roughdisks_printed_dT22_star_depsilon(double epsilon, double concentration, double Co)
{
    const double T22_den = (-0.244 * epsilon) * epsilon + 0.386;
    const double T22_den_deps = -0.488 * epsilon;
    const double T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027;
    const double T22_num_deps = (0.0225 * epsilon + 0.07) * epsilon + 0.053;
    const double x0 = sqrt(concentration);
    const double x1 = x0*(sqrt(Co) + x0)/(Co - concentration);
    return T22_num_deps*x1/T22_den - T22_den_deps*T22_num*x1/pow(T22_den, 2);
}

void roughdisks_printed_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon)
{
    for (size_t i = 0; i < n; ++i) {
        const double epsilon = epsilon_[i];
        const double concentration = concentration_[i];
        const double T22_den = (-0.244 * epsilon) * epsilon + 0.386;
        const double T22_den_deps = -0.488 * epsilon;
        const double T22_num = ((0.0075 * epsilon + 0.035) * epsilon + 0.053) * epsilon + 0.027;
        const double T22_num_deps = (0.0225 * epsilon + 0.07) * epsilon + 0.053;
        const double Tr_0 = 0.128;
        const double Tr_den = (0.3 * epsilon + 1.1) * epsilon + 0.8;
        const double Tr_num = (-0.04 * epsilon) * epsilon + 0.06;
        const double dE_0 = (-0.244 * epsilon) * epsilon + 0.386;
        const double dE_2 = (-0.0261 * epsilon) * epsilon + 0.0464;
        const double dM1_1 = 0.106 * epsilon + 0.124;
        const double dM1_1_deps = 0.106;
        const double dM2_0 = -0.287 * epsilon - 0.287;
        const double dM2_2 = -0.012;
        const double v2_den = (-0.244 * epsilon) * epsilon + 0.386;
        const double v2_den_deps = -0.488 * epsilon;
        const double v2_num = (0.0261 * epsilon + 0.106) * epsilon + 0.0776;
        const double v2_num_deps = 0.0522 * epsilon + 0.106;
        const double w2_den = (-0.244 * epsilon) * epsilon + 0.386;
        const double w2_num = (-0.0038 * epsilon + 0.109) * epsilon + 0.128;
        const double x0 = 1.0/v2_den;
        const double x1 = sqrt(v2_num*x0);
        const double x2 = Co - concentration;
        const double x3 = 1.0/x2;
        const double x4 = sqrt(concentration);
        const double x5 = sqrt(Co) + x4;
        const double x6 = x4*x5;
        const double x7 = x3*x6;
        const double x9 = 1.0/T22_den;
        const double x10 = T22_num*x9;
        const double x11 = (1.0/2.0)*x3;
        const double x12 = dM1_1*x1;
        const double x13 = x11*x12;
        const double x14 = x6/pow(x2, 2);
        const double x15 = x5/x4;
        const double x16 = x10*x11;
        const double x17 = (1.0/2.0)*x12*x7;
        const double v_hat = x1;
        const double x8 = 1.0/v_hat;
        const double inv_gap = x7;
        if (R) R[i] = (1.0/4.0)*sqrt(2)*x8;
        if (v_prime) v_prime[i] = v_hat;
        if (w_prime) w_prime[i] = sqrt(w2_num/w2_den);
        if (delta_M1) delta_M1[i] = dM1_1;
        if (delta_M2) delta_M2[i] = dM2_0*v_hat + dM2_2*x8;
        if (delta_E) delta_E[i] = dE_0*pow(v_hat, 2) + dE_2;
        if (T21_star) T21_star[i] = dM1_1*inv_gap*v_hat;
        if (T22_star) T22_star[i] = inv_gap*x10;
        if (Tr_over_Tt) Tr_over_Tt[i] = Tr_0 + Tr_num/Tr_den;
        if (dT21_star_dconcentration) dT21_star_dconcentration[i] = x12*x14 + x13*x15 + x13;
        if (dT22_star_dconcentration) dT22_star_dconcentration[i] = x10*x14 + x15*x16 + x16;
        if (dT21_star_depsilon) dT21_star_depsilon[i] = dM1_1_deps*x1*x7 - v2_den_deps*x0*x17 + v2_num_deps*x17/v2_num;
        if (dT22_star_depsilon) dT22_star_depsilon[i] = T22_num_deps*x7*x9 - T22_den_deps*T22_num*x7/pow(T22_den, 2);
    }
}
