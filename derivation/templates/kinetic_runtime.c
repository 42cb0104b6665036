@BANNER@#include <math.h>
#include <stddef.h>

#include "roughdisks_kinetic.h"

/* ---- generated: output slots, monomials, nodes (derivation/native_kinetic.py) ---- */
@CONSTANTS@
/* ---- generated: the per-angle functions, printed from derivation/kinetic.py ---- */
@GENERATED@
/* ---- the run time (derivation/templates/kinetic_runtime.c; roughdisks.kinetic's algorithm) ---- */

static const double PI = 3.141592653589793;
#define CONVERGED 1e-9      /* kinetic.CONVERGED: a scaled residual below this is converged */
#define TOL 1e-13           /* kinetic.solve's tol */
#define ITERS 60            /* kinetic.solve's iters */
#define C_CLOSE 0.9068996821171089 /* pi / (2 sqrt 3) */
#define NO_COMPRESSION 1e-12
#define WEAK_COMPRESSION 1e-2
#define HOTTEST 1e3

typedef struct {
    double epsilon, mu, K, B;     /* the contact law */
    double Lxx, Lxy, Lyx, Lyy;    /* the velocity gradient, in units of the rate scale */
    double nchi, source;          /* n chi; the supply of fluctuation energy (scaled) */
    double rho_spin;              /* the pairs' spin-velocity correlation (0: the standard closure) */
    int torque;                   /* whether collisions exert a torque */
} problem;

/* The polar-angle nodes of a wedge [lo, hi]: cos, sin of mid + half x_k and the half-width */
typedef struct {
    double cos[RD_WEDGE_NODES], sin[RD_WEDGE_NODES], half;
} wedge;

static wedge wedge_nodes(double lo, double hi)
{
    wedge w;
    const double half = (hi - lo) / 2, mid = (hi + lo) / 2;
    for (int node = 0; node < RD_WEDGE_NODES; ++node) {
        const double psi = mid + half * RD_GL_X[node];
        w.cos[node] = cos(psi);
        w.sin[node] = sin(psi);
    }
    w.half = half;
    return w;
}

/* E[g_n^p u_t^q; the polar angle of (g_n, u_t) in the wedge] for the Gaussian g (kinetic.wedge_moments) */
static void wedge_moments(const double g[RD_NG], const wedge *w, double out[RD_NMONOMIALS])
{
    const double m_n = g[G_m_n], m_u = g[G_m_u], S_nn = g[G_S_nn], S_nu = g[G_S_nu], S_uu = g[G_S_uu];
    const double half = w->half;
    const double det = S_nn * S_uu - S_nu * S_nu;
    const double i_nn = S_uu / det, i_nu = -S_nu / det, i_uu = S_nn / det;
    const double cc = i_nn * m_n * m_n + 2 * i_nu * m_n * m_u + i_uu * m_u * m_u;
    const double e_c = exp(-cc / 2), norm = 2 * PI * sqrt(det);
    for (int j = 0; j < RD_NMONOMIALS; ++j)
        out[j] = 0.0;
    for (int node = 0; node < RD_WEDGE_NODES; ++node) {
        double ce = w->cos[node], se = w->sin[node];
        const double aa = i_nn * ce * ce + 2 * i_nu * ce * se + i_uu * se * se;
        const double bb = (i_nn * m_n + i_nu * m_u) * ce + (i_nu * m_n + i_uu * m_u) * se;
        const double r = 1 / sqrt(aa);
        const double A = bb * r;
        double F[RD_DEGREE + 2], cp[RD_DEGREE + 1], sq[RD_DEGREE + 1];
        F[0] = sqrt(PI / 2) * erfc(-A / sqrt(2.0)) * exp(-fmax(cc - A * A, 0.0) / 2);
        F[1] = e_c + A * F[0];
        for (int j = 2; j < RD_DEGREE + 2; ++j)
            F[j] = A * F[j - 1] + (j - 1) * F[j - 2];
        ce *= r;
        se *= r;
        cp[0] = half * RD_GL_W[node] * r * r / norm;
        sq[0] = 1.0;
        for (int j = 1; j <= RD_DEGREE; ++j) {
            cp[j] = cp[j - 1] * ce;
            sq[j] = sq[j - 1] * se;
        }
        for (int j = 0; j < RD_NMONOMIALS; ++j)
            out[j] += cp[RD_P[j]] * sq[RD_Q[j]] * F[RD_P[j] + RD_Q[j] + 1];
    }
}

/* I_q = int_0^pi E[(g.k)_+ q] dphi of every quantity at the state (kinetic.integrals) */
static void integrals(double Mxx, double Mxy, double Myy, double W, double Omega, const problem *pb,
                      double I[RD_NI])
{
    const double epsilon = pb->epsilon, K = pb->K, B = pb->B;
    const double Lxx = pb->Lxx, Lxy = pb->Lxy, Lyx = pb->Lyx, Lyy = pb->Lyy;
    const double mu = fmin(pb->mu, 1e100), rho_spin = pb->rho_spin;
    double ab[RD_NAB], g[RD_NG], q[RD_NI];
    double N_stick[RD_NMONOMIALS], N_slide[RD_NMONOMIALS], N_signed[RD_NMONOMIALS];
    double up[RD_NMONOMIALS], down[RD_NMONOMIALS];
    @CALL_CONTACT@
    const double psi = atan2(fmin(pb->mu, 1e300) * ab[AB_b], ab[AB_a]); /* the sticking cone */
    const int slides = psi < PI / 2; /* else no contact slides: the sliding wedges are empty */
    /* the wedges' nodes depend on the contact law alone: once for every contact angle */
    const wedge stick = wedge_nodes(-psi, psi), above = wedge_nodes(psi, PI / 2), below = wedge_nodes(-PI / 2, -psi);
    for (int j = 0; j < RD_NI; ++j)
        I[j] = 0.0;
    for (int node = 0; node < RD_ANGLE_NODES; ++node) {
        const double phi = PI * node / RD_ANGLE_NODES;
        const double c_phi = cos(phi), s_phi = sin(phi);
        @CALL_GAUSSIAN@
        wedge_moments(g, &stick, N_stick);
        if (!slides) {
            for (int j = 0; j < RD_NMONOMIALS; ++j)
                N_slide[j] = N_signed[j] = 0.0;
        } else {
            wedge_moments(g, &above, up);
            wedge_moments(g, &below, down);
            for (int j = 0; j < RD_NMONOMIALS; ++j) {
                N_slide[j] = up[j] + down[j];
                N_signed[j] = up[j] - down[j];
            }
        }
        @CALL_AVERAGES@
        for (int j = 0; j < RD_NI; ++j)
            I[j] += q[j];
    }
    for (int j = 0; j < RD_NI; ++j)
        I[j] *= PI / RD_ANGLE_NODES;
}

/* (Mxx, Mxy, Myy, W, Omega) from the unknowns z = (ln T, u, v, ln(W/T), Omega) (kinetic._state) */
static void state(const double z[5], double s[5])
{
    const double T = exp(z[0]);
    const double r = 1 / sqrt(1 + z[1] * z[1] + z[2] * z[2]);
    s[0] = T * (1 + z[1] * r);
    s[1] = T * z[2] * r;
    s[2] = T * (1 - z[1] * r);
    s[3] = T * exp(z[3]);
    s[4] = z[4];
}

/* The five scaled balances (kinetic._residuals) and the integrals there */
static void residuals(const double z[5], const problem *pb, double res[5], double I[RD_NI])
{
    double s[5];
    state(z, s);
    const double Mxx = s[0], Mxy = s[1], Myy = s[2], W = s[3];
    integrals(Mxx, Mxy, Myy, W, s[4], pb, I);
    const double T = exp(z[0]);
    const double sc = pb->nchi * pow(T, 1.5);
    const double nchi = pb->nchi, back = pb->source;
    res[0] = (-2 * (pb->Lxx * Mxx + pb->Lxy * Mxy) + back + nchi * I[I_Qxx]) / sc;
    res[1] = (-2 * (pb->Lyx * Mxy + pb->Lyy * Myy) + back + nchi * I[I_Qyy]) / sc;
    res[2] = (-(pb->Lxx * Mxy + pb->Lxy * Myy + Mxx * pb->Lyx + Mxy * pb->Lyy) + nchi * I[I_Qxy]) / sc;
    res[3] = pb->torque ? I[I_spin] / (T * sqrt(W)) : z[3];
    res[4] = pb->torque ? I[I_torque] / sqrt(T * W) : z[4] - (pb->Lyx - pb->Lxy) / 2;
}

static double norm5(const double r[5])
{
    double s = 0.0;
    for (int i = 0; i < 5; ++i)
        s += r[i] * r[i];
    return sqrt(s);
}

/* x = pinv(J) b (numpy.linalg.pinv's cutoff: singular values <= 1e-15 of the largest dropped),
   by one-sided Jacobi rotations: J V = U S */
static void pinv_solve(const double J[5][5], const double b[5], double x[5])
{
    double A[5][5], V[5][5], s2[5];
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            A[i][j] = J[i][j];
            V[i][j] = i == j;
        }
    for (int sweep = 0; sweep < 60; ++sweep) {
        int rotated = 0;
        for (int p = 0; p < 4; ++p)
            for (int q = p + 1; q < 5; ++q) {
                double al = 0.0, be = 0.0, ga = 0.0;
                for (int i = 0; i < 5; ++i) {
                    al += A[i][p] * A[i][p];
                    be += A[i][q] * A[i][q];
                    ga += A[i][p] * A[i][q];
                }
                if (ga == 0.0 || fabs(ga) <= 1e-17 * sqrt(al * be))
                    continue;
                rotated = 1;
                const double zeta = (be - al) / (2 * ga);
                const double t = (zeta >= 0 ? 1.0 : -1.0) / (fabs(zeta) + sqrt(1 + zeta * zeta));
                const double c = 1 / sqrt(1 + t * t), sn = c * t;
                for (int i = 0; i < 5; ++i) {
                    const double ap = A[i][p], aq = A[i][q], vp = V[i][p], vq = V[i][q];
                    A[i][p] = c * ap - sn * aq;
                    A[i][q] = sn * ap + c * aq;
                    V[i][p] = c * vp - sn * vq;
                    V[i][q] = sn * vp + c * vq;
                }
            }
        if (!rotated)
            break;
    }
    double smax = 0.0;
    for (int j = 0; j < 5; ++j) {
        s2[j] = 0.0;
        for (int i = 0; i < 5; ++i)
            s2[j] += A[i][j] * A[i][j];
        smax = fmax(smax, sqrt(s2[j]));
    }
    for (int i = 0; i < 5; ++i)
        x[i] = 0.0;
    for (int j = 0; j < 5; ++j) {
        if (!(sqrt(s2[j]) > 1e-15 * smax))
            continue;
        double ub = 0.0;
        for (int i = 0; i < 5; ++i)
            ub += A[i][j] * b[i];
        for (int i = 0; i < 5; ++i)
            x[i] += V[i][j] * ub / s2[j];
    }
}

/* Damped Newton from z (kinetic._newton at one point): z and I at the end, the residual norm */
static double newton(double z[5], const problem *pb, double I[RD_NI])
{
    double r[5], rt[5], It[RD_NI], zt[5], zp[5], rp[5], Ip[RD_NI], J[5][5], step[5], minus[5];
    residuals(z, pb, r, I);
    double norm = norm5(r);
    int active = isfinite(norm) && norm > TOL;
    for (int it = 0; it < ITERS && active; ++it) {
        int finite = 1;
        for (int j = 0; j < 5; ++j) {
            const double h = 1e-7 * fmax(1.0, fabs(z[j]));
            for (int i = 0; i < 5; ++i)
                zp[i] = z[i];
            zp[j] += h;
            residuals(zp, pb, rp, Ip);
            for (int i = 0; i < 5; ++i) {
                J[i][j] = (rp[i] - r[i]) / h;
                finite = finite && isfinite(J[i][j]);
            }
        }
        if (!finite) { /* no step: the point stops, unsolved */
            for (int i = 0; i < 5; ++i)
                z[i] = NAN;
            return NAN;
        }
        for (int i = 0; i < 5; ++i)
            minus[i] = -r[i];
        pinv_solve((const double (*)[5])J, minus, step);
        double lam = 1.0, nt = NAN;
        for (int k = 0; k < 30; ++k) { /* halve the step until the residual falls */
            for (int i = 0; i < 5; ++i)
                zt[i] = z[i] + lam * step[i];
            residuals(zt, pb, rt, It);
            nt = norm5(rt);
            if ((nt < norm) || !(lam > 1e-6))
                break;
            lam /= 2;
        }
        double biggest = 0.0;
        for (int i = 0; i < 5; ++i) {
            z[i] = zt[i];
            r[i] = rt[i];
            biggest = fmax(biggest, fabs(lam * step[i]));
        }
        for (int j = 0; j < RD_NI; ++j)
            I[j] = It[j];
        active = (nt > TOL) && isfinite(nt) && (nt < norm) && (biggest > 1e-15);
        norm = nt;
    }
    return norm;
}

static double henderson(double C)
{
    return (1 - 7 * C / 16) / ((1 - C) * (1 - C));
}

/* The first guess (kinetic._start) */
static void start(const problem *pb, double C, double chi, double z[5])
{
    const double Lxx = pb->Lxx, Lxy = pb->Lxy, Lyx = pb->Lyx, Lyy = pb->Lyy, nchi = pb->nchi;
    const double comp = fmax(-(Lxx + Lyy), 0.0);
    const double rate2 = (Lxx - Lyy) * (Lxx - Lyy) + (Lxy + Lyx) * (Lxy + Lyx) + comp * comp;
    const double f = 1 / chi + 2 * C + (1 + 8 / PI) * C * C * chi;
    const double loss = fmax((1 - pb->epsilon * pb->epsilon) + (1 - pb->B * pb->B) * pb->K / (1 + pb->K), 1e-6);
    const double T = fmax(f * rate2 / (8 * nchi * nchi * loss), pow(pb->source / (sqrt(PI) * nchi * loss), 2.0 / 3));
    const double w = 4 * (1 - pb->B) / (1 + 2 * pb->K + pb->B);
    z[0] = log(T);
    z[1] = 0.0;
    z[2] = -0.3 * (Lxy + Lyx) / sqrt(fmax(rate2, 1e-300));
    z[3] = log(fmin(fmax(w, 1e-3), 1e12));
    z[4] = (Lyx - Lxy) / 2;
}

static problem make_problem(double epsilon, double C, double mu, double B, double K, const double L[4],
                            double source)
{
    problem pb = {epsilon, mu, K, B, L[0], L[1], L[2], L[3], 4 * C / PI * henderson(C), source, 0.0,
                  mu > 0 && B < 1};
    return pb;
}

/* The inputs' checks of kinetic._checked (NaN is refused here) */
static int law_ok(double epsilon, double C, double mu, double B, double K)
{
    if (!(epsilon >= 0 && epsilon <= 1) || !(C > 0 && C < C_CLOSE) || !(mu >= 0) || !(B >= -1 && B <= 1)
        || !(K > 0 && K <= 1))
        return 0;
    return !(epsilon == 1 && (mu == 0 || B == 1 || (B == -1 && isinf(mu))));
}

int roughdisks_kinetic_evaluate(double epsilon, double concentration, double mu, double B, double K,
                                double *T11_star, double *T21_star, double *T22_star,
                                double *T11_star_total, double *T21_star_total, double *T22_star_total,
                                double *v_prime, double *w_prime, double *Tr_over_Tt, double *mean_spin,
                                double *collision_rate)
{
    double *outs[11] = {T11_star, T21_star, T22_star, T11_star_total, T21_star_total, T22_star_total,
                        v_prime, w_prime, Tr_over_Tt, mean_spin, collision_rate};
    double val[11];
    const double shear[4] = {0.0, 1.0, 0.0, 0.0};
    int status = ROUGHDISKS_OK;
    if (!law_ok(epsilon, concentration, mu, B, K)) {
        status = ROUGHDISKS_BAD_INPUT;
    } else {
        const problem pb = make_problem(epsilon, concentration, mu, B, K, shear, 0.0);
        double z[5], s[5], I[RD_NI];
        start(&pb, concentration, henderson(concentration), z);
        const double norm = newton(z, &pb, I);
        if (!(norm < CONVERGED)) {
            status = ROUGHDISKS_NO_CONVERGENCE;
        } else {
            state(z, s);
            const double nchi = pb.nchi, v2 = s[0] + s[2];
            const double W = pb.torque ? s[3] : NAN;
            val[0] = -nchi * I[I_Pxx];
            val[1] = nchi * I[I_Pxy];
            val[2] = -nchi * I[I_Pyy];
            val[3] = val[0] + s[0];
            val[4] = val[1] - s[1];
            val[5] = val[2] + s[2];
            val[6] = sqrt(v2);
            val[7] = sqrt(W);
            val[8] = K * W / (4 * v2);
            val[9] = pb.torque ? s[4] : NAN;
            val[10] = 2 * nchi * I[I_rate];
        }
    }
    for (int i = 0; i < 11; ++i)
        if (outs[i])
            *outs[i] = status == ROUGHDISKS_OK ? val[i] : NAN;
    return status;
}

/* further first guesses of roughdisks.rheology (STARTS): temperature factor, W / T */
static const double START_T[9] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-10};
static const double START_W[2] = {10.0, 100.0};

int roughdisks_rheology(double Lxx, double Lxy, double Lyx, double Lyy, double concentration,
                        double thickness, double diameter, double density, double epsilon, double mu,
                        double B, double K, double fluctuation_source, double *sigma_xx,
                        double *sigma_xy, double *sigma_yy, double *pressure, double *shear_viscosity,
                        double *bulk_viscosity, double *fluctuation_velocity)
{
    const double C = concentration, D = diameter, q = fluctuation_source;
    double P[3] = {0.0, 0.0, 0.0}, trM = 0.0, chi = 1.0; /* P: xx, xy, yy, m^2/s^2 */
    int status = ROUGHDISKS_OK;
    *sigma_xx = *sigma_xy = *sigma_yy = *pressure = *shear_viscosity = *bulk_viscosity
        = *fluctuation_velocity = NAN;
    if (!isfinite(Lxx) || !isfinite(Lxy) || !isfinite(Lyx) || !isfinite(Lyy) || !law_ok(epsilon, C, mu, B, K)
        || !(thickness > 0 && isfinite(thickness)) || !(D > 0 && isfinite(D))
        || !(density > 0 && isfinite(density)) || !(q >= 0 && isfinite(q)))
        return ROUGHDISKS_BAD_INPUT;
    const double scale = sqrt(Lxx * Lxx + Lxy * Lxy + Lyx * Lyx + Lyy * Lyy) + cbrt(q / (D * D));
    const double lowest = (Lxx + Lyy) / 2 - hypot((Lxx - Lyy) / 2, (Lxy + Lyx) / 2);
    if (q > 0 || lowest < -NO_COMPRESSION * scale) {
        const double s = scale, L[4] = {Lxx / s, Lxy / s, Lyx / s, Lyy / s};
        const problem pb = make_problem(epsilon, C, mu, B, K, L, q / (D * D * (s * s * s)));
        double first[5], z[5], st[5], I[RD_NI], norm;
        chi = henderson(C);
        start(&pb, C, chi, first);
        const double hot = exp(first[0]);
        int tries = 0, good = 0;
        do { /* kinetic._start's guess, then each of STARTS, until a root is accepted */
            for (int i = 0; i < 5; ++i)
                z[i] = first[i];
            if (tries > 0) {
                z[0] = first[0] + log(START_T[(tries - 1) / 2]);
                z[1] = z[2] = 0.0;
                z[3] = log(START_W[(tries - 1) % 2]);
            }
            norm = newton(z, &pb, I);
            state(z, st);
            good = (norm < CONVERGED) && ((st[0] + st[2]) / 2 < HOTTEST * hot);
        } while (!good && ++tries <= 18);
        if (good) {
            const double nchi = pb.nchi, ds2 = (D * s) * (D * s);
            P[0] = (st[0] - nchi * I[I_Pxx]) * ds2;
            P[1] = (st[1] - nchi * (I[I_Pxy] + I[I_Pyx]) / 2) * ds2;
            P[2] = (st[2] - nchi * I[I_Pyy]) * ds2;
            trM = (st[0] + st[2]) * ds2;
            chi = nchi * PI / (4 * C);
        } else if (lowest > -WEAK_COMPRESSION * s) {
            status = ROUGHDISKS_WEAK_AT_REST;
        } else {
            return ROUGHDISKS_NO_CONVERGENCE;
        }
    }
    const double areal = density * thickness * C; /* kg/m^2 */
    const double sxx = -areal * P[0], sxy = -areal * P[1], syy = -areal * P[2];
    const double p = areal * trM / 2 * (1 + (1 + epsilon) * C * chi);
    /* the viscosities: projections of sigma on the deviatoric and the isotropic strain rate */
    const double dxy = (Lxy + Lyx) / 2, div = Lxx + Lyy;
    const double dxx = Lxx - div / 2, dyy = Lyy - div / 2;
    const double dd = dxx * dxx + 2 * dxy * dxy + dyy * dyy;
    *sigma_xx = sxx;
    *sigma_xy = sxy;
    *sigma_yy = syy;
    *pressure = p;
    *shear_viscosity = dd > 0 ? (sxx * dxx + 2 * sxy * dxy + syy * dyy) / (2 * dd) : NAN;
    *bulk_viscosity = div != 0 ? ((sxx + syy) / 2 + p) / div : NAN;
    *fluctuation_velocity = sqrt(trM);
    return status;
}
