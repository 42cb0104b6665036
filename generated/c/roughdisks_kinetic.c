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
#include <math.h>
#include <stddef.h>

#include "roughdisks_kinetic.h"

/* ---- generated: output slots, monomials, nodes (derivation/native_kinetic.py) ---- */
enum { AB_a = 0, AB_b = 1, RD_NAB = 2 };
enum { G_m_n = 0, G_m_u = 1, G_S_nn = 2, G_S_nu = 3, G_S_uu = 4, G_beta_n = 5, G_beta_u = 6, G_tau2 = 7, RD_NG = 8 };
enum { I_rate = 0, I_Qxx = 1, I_Qxy = 2, I_Qyy = 3, I_Pxx = 4, I_Pxy = 5, I_Pyx = 6, I_Pyy = 7, I_spin = 8, I_torque = 9, I_loss = 10, RD_NI = 11 };
enum { RD_NMONOMIALS = 6, RD_DEGREE = 3, RD_ANGLE_NODES = 48, RD_WEDGE_NODES = 32 };
/* the wedge moments' monomials g_n^p u_t^q (derivation/kinetic.py, MONOMIALS) */
static const int RD_P[RD_NMONOMIALS] = {1, 1, 1, 2, 2, 3};
static const int RD_Q[RD_NMONOMIALS] = {0, 1, 2, 0, 1, 0};
/* Gauss-Legendre nodes and weights on [-1, 1] (numpy.polynomial.legendre.leggauss) */
static const double RD_GL_X[RD_WEDGE_NODES] = {
    -0.9972638618494816,
    -0.9856115115452684,
    -0.9647622555875064,
    -0.9349060759377397,
    -0.8963211557660521,
    -0.84936761373257,
    -0.7944837959679424,
    -0.7321821187402897,
    -0.6630442669302152,
    -0.5877157572407623,
    -0.5068999089322294,
    -0.42135127613063533,
    -0.33186860228212767,
    -0.23928736225213706,
    -0.1444719615827965,
    -0.048307665687738324,
    0.048307665687738324,
    0.1444719615827965,
    0.23928736225213706,
    0.33186860228212767,
    0.42135127613063533,
    0.5068999089322294,
    0.5877157572407623,
    0.6630442669302152,
    0.7321821187402897,
    0.7944837959679424,
    0.84936761373257,
    0.8963211557660521,
    0.9349060759377397,
    0.9647622555875064,
    0.9856115115452684,
    0.9972638618494816,
};
static const double RD_GL_W[RD_WEDGE_NODES] = {
    0.007018610009470506,
    0.016274394730905743,
    0.025392065309262024,
    0.034273862913021765,
    0.042835898022226836,
    0.05099805926237609,
    0.058684093478535565,
    0.06582222277636168,
    0.07234579410884834,
    0.07819389578707023,
    0.08331192422694671,
    0.08765209300440378,
    0.09117387869576378,
    0.09384439908080451,
    0.09563872007927471,
    0.09654008851472766,
    0.09654008851472766,
    0.09563872007927471,
    0.09384439908080451,
    0.09117387869576378,
    0.08765209300440378,
    0.08331192422694671,
    0.07819389578707023,
    0.07234579410884834,
    0.06582222277636168,
    0.058684093478535565,
    0.05099805926237609,
    0.042835898022226836,
    0.034273862913021765,
    0.025392065309262024,
    0.016274394730905743,
    0.007018610009470506,
};

/* ---- generated: the per-angle functions, printed from derivation/kinetic.py ---- */
static void rd_contact(double epsilon, double K, double B, double res[RD_NAB])
{
    res[AB_a] = -1.0/2.0*K*(B - 1)/(K + 1);
    res[AB_b] = (1.0/2.0)*(epsilon + 1);
}

static void rd_gaussian(double c_phi, double s_phi, double Mxx, double Mxy, double Myy, double W, double Omega, double Lxx, double Lxy, double Lyx, double Lyy, double rho_spin, double res[RD_NG])
{
    const double x0 = c_phi*s_phi;
    const double x1 = pow(c_phi, 2);
    const double x2 = pow(s_phi, 2);
    const double x3 = 4*Mxy*x0;
    const double x4 = 2*x1;
    const double x5 = 2*x2;
    const double x6 = Mxx*x4 + Myy*x5 + x3;
    const double x7 = 2*Mxx*x0 - 2*Mxy*x1 + Mxy*x5 - 2*Myy*c_phi*s_phi;
    const double x8 = (1.0/2.0)*W;
    const double x9 = 4*Mxx*Myy - 4*pow(Mxy, 2);
    const double x10 = sqrt(2)*rho_spin*sqrt(W*x9/x6);
    const double x11 = x10 + x8;
    const double x12 = 1.0/(x11*x6 + x9);
    const double x13 = x12*((1.0/2.0)*x10 + x8);
    res[G_m_n] = -Lxx*x1 - Lxy*x0 - Lyx*x0 - Lyy*x2;
    res[G_m_u] = Lxx*x0 + Lxy*x2 - Lyx*x1 - Lyy*x0 + Omega;
    res[G_S_nn] = x6;
    res[G_S_nu] = -x7;
    res[G_S_uu] = Mxx*x5 + Myy*x4 + x11 - x3;
    res[G_beta_n] = x13*x7;
    res[G_beta_u] = x13*x6;
    res[G_tau2] = x12*x8*x9*(1 - pow(rho_spin, 2));
}

static void rd_averages(const double N_stick[RD_NMONOMIALS], const double N_slide[RD_NMONOMIALS], const double N_signed[RD_NMONOMIALS], double c_phi, double s_phi, double m_n, double m_u, double beta_n, double beta_u, double Omega, double epsilon, double mu, double K, double B, double Lxx, double Lxy, double Lyx, double Lyy, double res[RD_NI])
{
    const double x0 = c_phi*s_phi;
    const double x1 = beta_u*x0;
    const double x2 = epsilon*x0;
    const double x3 = beta_u*x2;
    const double x4 = -x0 + x1 - x2 + x3;
    const double x5 = pow(c_phi, 2);
    const double x6 = (1.0/2.0)*x5;
    const double x7 = pow(epsilon, 2);
    const double x8 = beta_n*x0;
    const double x9 = epsilon*x8;
    const double x10 = x8 + x9;
    const double x11 = -x10 + (1.0/2.0)*x5*x7 - x6;
    const double x12 = pow(s_phi, 2);
    const double x13 = mu*x12;
    const double x14 = beta_u*x13;
    const double x15 = epsilon*x13;
    const double x16 = epsilon*x14;
    const double x17 = pow(mu, 2);
    const double x18 = (1.0/2.0)*x12;
    const double x19 = epsilon*x12;
    const double x20 = x17*x19;
    const double x21 = x17*x7;
    const double x22 = beta_n*x13;
    const double x23 = mu*x2;
    const double x24 = -x23;
    const double x25 = beta_n*x15;
    const double x26 = mu*x0;
    const double x27 = x26*x7;
    const double x28 = Lxy*x0;
    const double x29 = Omega*x0;
    const double x30 = Lxx*x5;
    const double x31 = Lxy*x2;
    const double x32 = Omega*x2;
    const double x33 = m_n*x8;
    const double x34 = m_u*x1;
    const double x35 = m_n*x9;
    const double x36 = beta_u*m_u;
    const double x37 = x2*x36;
    const double x38 = -epsilon*x30 - x28 - x29 - x30 - x31 - x32 + x33 + x34 + x35 + x37;
    const double x39 = K*x0;
    const double x40 = -x39;
    const double x41 = K*x1;
    const double x42 = K*x3;
    const double x43 = B*K;
    const double x44 = x2*x43;
    const double x45 = K*x12;
    const double x46 = beta_n*x45;
    const double x47 = B*x46;
    const double x48 = -x46 + x47;
    const double x49 = 1.0/(K + 1);
    const double x50 = x49*N_stick[4];
    const double x51 = Omega*x13;
    const double x52 = Omega*x15;
    const double x53 = m_n*x22;
    const double x54 = m_u*x14;
    const double x55 = m_n*x25;
    const double x56 = m_u*x16;
    const double x57 = Omega*x45;
    const double x58 = beta_u*x45;
    const double x59 = m_u*x58;
    const double x60 = B*x57 - B*x59 + m_n*x46 - m_n*x47 - x57 + x59;
    const double x61 = x49*N_stick[1];
    const double x62 = 2*K;
    const double x63 = x12*x62;
    const double x64 = beta_u*x12;
    const double x65 = pow(K, 2);
    const double x66 = x12*x65;
    const double x67 = B*x62;
    const double x68 = 2*x65;
    const double x69 = x64*x68;
    const double x70 = pow(B, 2);
    const double x71 = B*x63 - B*x69 + x62*x64 - x63 - x64*x67 + x66*x70 - x66 + x69;
    const double x72 = 4*K;
    const double x73 = N_stick[2]/(x68 + x72 + 2);
    const double x74 = (1.0/2.0)*x0;
    const double x75 = beta_n*x6;
    const double x76 = beta_n*x18;
    const double x77 = epsilon*x75;
    const double x78 = -epsilon*x76 + x7*x74 - x74 + x75 - x76 + x77;
    const double x79 = epsilon*x6;
    const double x80 = mu*x79;
    const double x81 = (1.0/2.0)*x15;
    const double x82 = (1.0/2.0)*x13;
    const double x83 = beta_u*x6;
    const double x84 = epsilon*x83;
    const double x85 = epsilon*x18;
    const double x86 = x18 + x85;
    const double x87 = (1.0/2.0)*mu;
    const double x88 = (1.0/2.0)*x26;
    const double x89 = mu*x6;
    const double x90 = Lyx*x2;
    const double x91 = Lyx*x39;
    const double x92 = Lyy*x45;
    const double x93 = K*x28;
    const double x94 = K*x30;
    const double x95 = 1.0/(x62 + 2);
    const double x96 = x95*N_stick[1];
    const double x97 = beta_u*x5;
    const double x98 = K*x5;
    const double x99 = -x98;
    const double x100 = epsilon*x5;
    const double x101 = K*x97;
    const double x102 = epsilon*x97;
    const double x103 = beta_u*x19;
    const double x104 = x95*N_stick[4];
    const double x105 = (1.0/2.0)*x2;
    const double x106 = m_n*x75;
    const double x107 = m_u*x83;
    const double x108 = m_n*x77;
    const double x109 = m_u*x84;
    const double x110 = -Lxx*x105 - Lxx*x74 - Lxy*x18 - Lxy*x85 - Lyx*x6 - Lyx*x79 - Lyy*x105 - Lyy*x74 + (1.0/2.0)*Omega*epsilon*x5 - Omega*x18 + (1.0/2.0)*Omega*x5 - Omega*x85 + (1.0/2.0)*beta_n*epsilon*m_n*x12 + (1.0/2.0)*beta_n*m_n*x12 + (1.0/2.0)*beta_u*epsilon*m_u*x12 + (1.0/2.0)*beta_u*m_u*x12 - x106 - x107 - x108 - x109;
    const double x111 = x10 + x18*x7 - x18;
    const double x112 = mu*x5;
    const double x113 = beta_n*x112;
    const double x114 = mu*x100;
    const double x115 = beta_n*x114;
    const double x116 = mu*x97;
    const double x117 = mu*x102;
    const double x118 = x100*x17;
    const double x119 = -Lyx*x0 - Lyy*x12 - Lyy*x19 + x29 + x32 - x33 - x34 - x35 - x37 - x90;
    const double x120 = beta_n*x98;
    const double x121 = B*x120;
    const double x122 = -x120 + x121;
    const double x123 = Omega*x98;
    const double x124 = Lyy*x39;
    const double x125 = Lyx*x98;
    const double x126 = B*x123;
    const double x127 = m_n*x120;
    const double x128 = m_u*x101;
    const double x129 = m_n*x121;
    const double x130 = B*x128;
    const double x131 = x5*x62;
    const double x132 = x5*x65;
    const double x133 = x68*x97;
    const double x134 = B*x131 - B*x133 - x131 + x132*x70 - x132 + x133 + x62*x97 - x67*x97;
    const double x135 = -x6 - x79;
    const double x136 = x2*x87 + x88;
    const double x137 = B*x39 + x40;
    const double x138 = x80 + x89;
    const double x139 = -x105 - x74;
    const double x140 = x139*N_slide[3] + x139*N_stick[3];
    const double x141 = x81 + x82;
    const double x142 = -x86;
    const double x143 = 1.0/K;
    const double x144 = 4*beta_n;
    const double x145 = mu*x144;
    const double x146 = epsilon*x145;
    const double x147 = 4*beta_u;
    const double x148 = mu*x147;
    const double x149 = epsilon*x148;
    const double x150 = B*x144;
    const double x151 = 2*x17;
    const double x152 = 4*B;
    const double x153 = beta_u*x152;
    const double x154 = x143*N_signed[3];
    const double x155 = beta_u*x72;
    const double x156 = 2*mu;
    const double x157 = -1.0/4.0*x12*x7 + (1.0/4.0)*x12 - 1.0/4.0*x5*x7 + (1.0/4.0)*x5;
    const double x158 = K*beta_n;
    const double x159 = B*x158;
    const double x160 = beta_u*x87;
    const double x161 = epsilon*x160;
    const double x162 = K*Omega;
    const double x163 = K*x36;
    const double x164 = Omega*x87;
    const double x165 = beta_n*x87;
    res[I_rate] = N_slide[0] + N_stick[0];
    res[I_Qxx] = x11*N_slide[5] + x11*N_stick[5] + x38*N_slide[3] + x38*N_stick[3] - x4*N_slide[4] + x50*(-x4 - x40 - x41 - x42 + x44 - x48) + x61*(-B*Lxx*x39 - B*Lxy*x45 + K*Lxx*c_phi*s_phi + K*Lxy*x12 - x60) + x71*x73 + (x17*x18 + x18*x21 + x20)*N_slide[5] + (-x13 + x14 - x15 + x16)*N_signed[4] + (x22 + x24 + x25 - x27)*N_signed[5] + (Lxx*x23 + Lxx*x26 + Lxy*x13 + Lxy*x15 + x51 + x52 - x53 - x54 - x55 - x56)*N_signed[3];
    res[I_Qxy] = x104*(K*x102 - K*x103 - x100*x43 - x100 + x101 + x102 - x103 + x12 + x19*x43 + x19 + x45 - x5 - x58 - x62*x8 - x64 + x67*x8 + x97 + x99) + x110*N_slide[3] + x110*N_stick[3] + x73*(2*B*K*beta_u*c_phi*s_phi + 2*B*beta_u*c_phi*s_phi*x65 + 2*K*c_phi*s_phi + c_phi*s_phi*x65 - x0*x65*x70 - x0*x67 - x1*x62 - x1*x68) + x78*N_slide[5] + x78*N_stick[5] + x96*(-B*x91 - B*x92 + B*x93 + B*x94 - x29*x62 + x29*x67 + x33*x62 - x33*x67 + x34*x62 - x34*x67 + x91 + x92 - x93 - x94) + (-x17*x2 - x17*x74 - x21*x74)*N_slide[5] + (c_phi*mu*s_phi - mu*x1 - mu*x3 - x24)*N_signed[4] + ((1.0/2.0)*mu*x5*x7 - mu*x8 - mu*x9 - x7*x82 + x80 - x81)*N_signed[5] + (-beta_u*x18 - beta_u*x85 - x6 - x79 + x83 + x84 + x86)*N_slide[4] + (-Lxx*x80 - Lxx*x89 + Lyx*x88 + Lyy*x81 + Lyy*x82 - Omega*x23 - mu*x29 + mu*x33 + mu*x34 + mu*x35 + x23*x36 - x28*x87 - x31*x87 + x87*x90)*N_signed[3];
    res[I_Qyy] = x111*N_slide[5] + x111*N_stick[5] + x119*N_slide[3] + x119*N_stick[3] + x134*x73 + x4*N_slide[4] + x50*(-x0 + x1 - x122 - x2 + x3 - x39 + x41 + x42 - x44) + x61*(B*x124 + B*x125 + x123 - x124 - x125 - x126 - x127 - x128 + x129 + x130) + (x118 + x17*x6 + x21*x6)*N_slide[5] + (-x112 - x114 + x116 + x117)*N_signed[4] + (x113 + x115 + x23 + x27)*N_signed[5] + (-Lyx*x112 - Lyx*x114 - Lyy*x23 - Lyy*x26 + Omega*epsilon*mu*x5 + Omega*mu*x5 - m_n*x113 - m_n*x115 - m_u*x116 - m_u*x117)*N_signed[3];
    res[I_Pxx] = x135*N_slide[3] + x135*N_stick[3] + x136*N_signed[3] - x137*x96;
    res[I_Pxy] = -x138*N_signed[3] + x140 + x96*(B*x98 + x99);
    res[I_Pyx] = x140 + x141*N_signed[3] + x96*(-B*x45 + K*x12);
    res[I_Pyy] = -x136*N_signed[3] + x137*x96 + x142*N_slide[3] + x142*N_stick[3];
    res[I_spin] = x143*(-x145 - x146)*N_signed[5] + x143*(-x148 - x149)*N_signed[4] + x154*(m_n*x145 + m_n*x146 + m_u*x148 + m_u*x149) + x50*(-x144 + x150) + x61*(4*beta_n*m_n + 4*beta_u*m_u - m_n*x150 - m_u*x153) + (B*x155 - x147 - x152 + x153 - x155 + 2*x70 + 2)*N_stick[2]/(x62 + x65 + 1) + (4*epsilon*x17 + x151*x7 + x151)*N_slide[5]/x65;
    res[I_torque] = x154*(-epsilon*x156 - x156) + x61*(2*B - 2);
    res[I_loss] = x104*(x122 + x158 - x159 + x48) + (1.0/4.0)*x143*(-epsilon*x151 - x118*x62 - x17*x45 - x17*x98 - x17 - x20*x62 - x21*x45 - x21*x98 - x21)*N_slide[5] + x157*N_slide[5] + x157*N_stick[5] + x96*(-B*x162 + B*x163 - m_n*x158 + m_n*x159 - x123 + x126 + x127 + x128 - x129 - x130 + x162 - x163 + x60) + ((1.0/2.0)*beta_n*epsilon*mu + (1.0/2.0)*beta_n*mu - mu*x75 - mu*x77 - 1.0/2.0*x22 - 1.0/2.0*x25)*N_signed[5] + (-mu*x83 - mu*x84 + x138 - 1.0/2.0*x14 + x141 - 1.0/2.0*x16 + x160 + x161)*N_signed[4] + (-Omega*mu*x6 - Omega*x80 - epsilon*m_n*x165 + epsilon*x164 - m_n*x165 - m_u*x160 - m_u*x161 + mu*x106 + mu*x107 + mu*x108 + mu*x109 + x164 - 1.0/2.0*x51 - 1.0/2.0*x52 + (1.0/2.0)*x53 + (1.0/2.0)*x54 + (1.0/2.0)*x55 + (1.0/2.0)*x56)*N_signed[3] + (2*B*K - B*beta_u*x68 + 2*K*beta_u - K*x70 - K + 2*beta_u*x65 - beta_u*x67 - x134 - x71)*N_stick[2]/(8*K + 4*x65 + 4);
}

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
    rd_contact(epsilon, K, B, ab);
    const double psi = atan2(fmin(pb->mu, 1e300) * ab[AB_b], ab[AB_a]); /* the sticking cone */
    const int slides = psi < PI / 2; /* else no contact slides: the sliding wedges are empty */
    /* the wedges' nodes depend on the contact law alone: once for every contact angle */
    const wedge stick = wedge_nodes(-psi, psi), above = wedge_nodes(psi, PI / 2), below = wedge_nodes(-PI / 2, -psi);
    for (int j = 0; j < RD_NI; ++j)
        I[j] = 0.0;
    for (int node = 0; node < RD_ANGLE_NODES; ++node) {
        const double phi = PI * node / RD_ANGLE_NODES;
        const double c_phi = cos(phi), s_phi = sin(phi);
        rd_gaussian(c_phi, s_phi, Mxx, Mxy, Myy, W, Omega, Lxx, Lxy, Lyx, Lyy, rho_spin, g);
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
        rd_averages(N_stick, N_slide, N_signed, c_phi, s_phi, g[G_m_n], g[G_m_u], g[G_beta_n], g[G_beta_u], Omega, epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy, q);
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
