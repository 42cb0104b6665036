/*
 * ---------------------------------------------------------------------------
 * GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang c
 * Model: kinetic (angle_nodes=48;name=kinetic;wedge_nodes=32)
 * SymPy 1.14.0; derivation inputs sha256: 9c5a035d5b91544987ae2bda660123ad90cae1ee93b56371998179ff9fd12dc4
 * Operation count (after CSE): contact: 8, gaussian: 72, averages: 814
 * ---------------------------------------------------------------------------
 * The kinetic model (Enskog's dense-gas theory of rough disks, an anisotropic Gaussian)
 * and its rheology for solvers: the generated per-angle functions (derivation/kinetic.py)
 * and the run time of derivation/templates/kinetic_runtime.c.
 */
#ifndef ROUGHDISKS_KINETIC_H
#define ROUGHDISKS_KINETIC_H

/* The kinetic model of roughdisks (model="kinetic", closure="gaussian", g0="henderson") and
   its rheology for solvers, in C99 (libm only; thread-safe: no state, no printing, no exit).
   The same algorithm as the numpy run time (roughdisks.kinetic.solve: the same start, the
   damped Newton with a forward-difference Jacobian and a pseudo-inverse step, the same stop
   rules; roughdisks.rheology: the same scaling per cell, retries and at-rest rules).

   Status codes (the return value of both entry points): */
#define ROUGHDISKS_OK 0             /* solved (or at rest: no compression and no source) */
#define ROUGHDISKS_BAD_INPUT 1      /* an argument is NaN or out of its range; outputs NaN */
#define ROUGHDISKS_NO_CONVERGENCE 2 /* the balances did not converge from any start; outputs NaN */
#define ROUGHDISKS_WEAK_AT_REST 3   /* a compression below 1e-2 of the rate scale against an
                                       expansion, no root resolved: taken as at rest (outputs
                                       filled, zero stress), as roughdisks.rheology's RuntimeWarning */

/* The stress of a field of rough disks (ice floes) for the velocity gradient
   L = [[Lxx, Lxy], [Lyx, Lyy]], L_ij = du_i/dx_j in 1/s (as roughdisks.rheology, SI units):

   concentration      area fraction C (sea ice: A), in (0, pi/(2 sqrt 3))
   thickness          floe thickness h, m, > 0
   diameter           floe diameter D, m, > 0
   density            floe density rho, kg/m^3, > 0 (917: sea ice)
   epsilon            normal restitution, [0, 1]
   mu, B, K           Walton's contact law: friction mu in [0, inf] (INFINITY: no sliding),
                      tangential restitution B in [-1, 1], K = 4 I / (m D^2) in (0, 1] (0.5: disks);
                      epsilon = 1 with mu = 0, B = 1 or (B = -1, mu = inf) loses no energy: refused
   fluctuation_source supply of fluctuation energy q, W/kg, >= 0 (isotropic; at L = 0 the stress
                      is then the pressure of its temperature)

   Outputs (N/m, tension positive; the stress is symmetric, sigma_yx = sigma_xy):
   sigma_xx, sigma_xy, sigma_yy   vertically integrated Cauchy stress
   pressure            p = n T (1 + (1 + epsilon) C chi), N/m
   shear_viscosity     eta = sigma : D' / (2 D' : D'), N s/m (NaN where D' = 0)
   bulk_viscosity      zeta = (tr(sigma)/2 + p) / tr(D), N s/m (NaN where tr(D) = 0)
   fluctuation_velocity v', m/s (v'^2 = <|v - u|^2>)
   Every output pointer must be valid.  A flow with no compressive direction and no source is
   at rest: zero stress, status 0. */
int roughdisks_rheology(double Lxx, double Lxy, double Lyx, double Lyy, double concentration,
                        double thickness, double diameter, double density, double epsilon, double mu,
                        double B, double K, double fluctuation_source, double *sigma_xx,
                        double *sigma_xy, double *sigma_yy, double *pressure, double *shear_viscosity,
                        double *bulk_viscosity, double *fluctuation_velocity);

/* The kinetic model in simple shear u = (gamma y, 0) at (epsilon, C, mu, B, K), Henderson's chi
   (roughdisks.evaluate(model="kinetic"); the same ranges as roughdisks_rheology).  Outputs
   normalised as eq 36, T / (rho_s d C D^2 gamma^2): T11_star, T21_star, T22_star the collisional
   stresses, T*_total kinetic + collisional; v_prime = v'/(D gamma); w_prime = w'/gamma and
   mean_spin = Omega/gamma (NaN where collisions exert no torque: mu = 0 or B = 1); Tr_over_Tt =
   K w'^2 D^2 / (4 v'^2); collision_rate per disk / gamma.  A NULL output is skipped. */
int roughdisks_kinetic_evaluate(double epsilon, double concentration, double mu, double B, double K,
                                double *T11_star, double *T21_star, double *T22_star,
                                double *T11_star_total, double *T21_star_total, double *T22_star_total,
                                double *v_prime, double *w_prime, double *Tr_over_Tt, double *mean_spin,
                                double *collision_rate);

#endif /* ROUGHDISKS_KINETIC_H */
