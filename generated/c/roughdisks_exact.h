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
#ifndef ROUGHDISKS_EXACT_H
#define ROUGHDISKS_EXACT_H

#include <stddef.h>

/* R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless: R = sqrt(2)/(4*v_hat); v_hat = sqrt((-dE_2
   + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
   concentration) */
double roughdisks_exact_R(double epsilon, double concentration, double Co);

/* translational fluctuation v' / (D gamma) (eq 33): v_prime = v_hat; v_hat = sqrt((-dE_2 +
   dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
   concentration) */
double roughdisks_exact_v_prime(double epsilon, double concentration, double Co);

/* rotational fluctuation w' / gamma (eq 34): w_prime = sqrt(v_hat**2*w2_0 + w2_2); v_hat =
   sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
   concentration) */
double roughdisks_exact_w_prime(double epsilon, double concentration, double Co);

/* momentum transfer per collision dM1 / (m D gamma) (eq 23): delta_M1 = dM1_1; v_hat = sqrt((-dE_2
   + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
   concentration) */
double roughdisks_exact_delta_M1(double epsilon, double concentration, double Co);

/* momentum transfer per collision dM2 / (m D gamma) (eq 25), negative: delta_M2 = dM2_R*v_hat;
   v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) +
   sqrt(concentration))/(Co - concentration) */
double roughdisks_exact_delta_M2(double epsilon, double concentration, double Co);

/* energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14: delta_E =
   dE_0*v_hat**2 + dE_2; v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap =
   sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration) */
double roughdisks_exact_delta_E(double epsilon, double concentration, double Co);

/* shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a): T21_star = dM1_1*inv_gap*v_hat; v_hat =
   sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
   concentration) */
double roughdisks_exact_T21_star(double epsilon, double concentration, double Co);

/* normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b): T22_star = -dM2_R*inv_gap*v_hat**2; v_hat
   = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co
   - concentration) */
double roughdisks_exact_T22_star(double epsilon, double concentration, double Co);

/* rotational over translational fluctuation energy (eq 37-38): Tr_over_Tt = w2_0/8 +
   w2_2/(8*v_hat**2); v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) +
   sqrt(concentration))/(Co - concentration) */
double roughdisks_exact_Tr_over_Tt(double epsilon, double concentration, double Co);

/* d T21_star / d concentration */
double roughdisks_exact_dT21_star_dconcentration(double epsilon, double concentration, double Co);

/* d T22_star / d concentration */
double roughdisks_exact_dT22_star_dconcentration(double epsilon, double concentration, double Co);

/* d T21_star / d epsilon */
double roughdisks_exact_dT21_star_depsilon(double epsilon, double concentration, double Co);

/* d T22_star / d epsilon */
double roughdisks_exact_dT22_star_depsilon(double epsilon, double concentration, double Co);

/* Every output at n points (arrays of length n; a NULL output is skipped),
   sharing common subexpressions. */
void roughdisks_exact_evaluate(size_t n, const double *epsilon_, const double *concentration_, double Co, double *R, double *v_prime, double *w_prime, double *delta_M1, double *delta_M2, double *delta_E, double *T21_star, double *T22_star, double *Tr_over_Tt, double *dT21_star_dconcentration, double *dT22_star_dconcentration, double *dT21_star_depsilon, double *dT22_star_depsilon);

#endif /* ROUGHDISKS_EXACT_H */
