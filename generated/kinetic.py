# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: kinetic (angle_nodes=48;name=kinetic;wedge_nodes=32)
# SymPy 1.14.0; derivation inputs sha256: 6907903917f09d52b878a89152e1652525d9c33a108445cbac8638c0009c5106
# ---------------------------------------------------------------------------
"""Enskog's collision integrals of rough disks for an anisotropic Gaussian in simple shear.

The averages at one contact angle as linear combinations of the moments of the
Gaussian (g_n, u_t) over the sticking and sliding wedges, the spin fluctuations
averaged out in closed form (derivation/kinetic.py); roughdisks.kinetic
computes the wedge moments, integrates over the contact angle and solves the
balances.
"""

import numpy

MODEL = 'kinetic'
CONFIG = {'name': 'kinetic', 'angle_nodes': '48', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = '6907903917f09d52b878a89152e1652525d9c33a108445cbac8638c0009c5106'
MONOMIALS = ((1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (3, 0))
QUANTITIES = ('rate', 'Qxx', 'Qxy', 'Qyy', 'Pxx', 'Pxy', 'Pyx', 'Pyy', 'spin', 'torque', 'loss')
#: trapezoidal nodes on the contact angle in [0, pi) (KineticConfig.angle_nodes)
ANGLE_NODES = 48
#: Gauss-Legendre nodes on each wedge (KineticConfig.wedge_nodes)
WEDGE_NODES = 32


def contact(epsilon, K, B):
    """(a, b): a sticking contact takes tangential impulse J_t/m = a g, every contact
    normal impulse J_n/m = b V_AN (B at rest); it sticks while a |g| <= mu b V_AN.

    a = -K*(B - 1)/(2*(K + 1))
    b = (epsilon + 1)/2
    """
    return -1/2*K*(B - 1)/(K + 1), (1/2)*(epsilon + 1)


def gaussian(c_phi, s_phi, Mxx, Mxy, Myy, W, Omega):
    """The Gaussian of the approach at contact angle phi (k = (c_phi, s_phi)):
    means m_n, m_u of (g_n, u_t), their covariance S_nn, S_nu, S_uu, and the law of
    eta given them (mean beta_n (g_n - m_n) + beta_u (u_t - m_u), variance tau2).
    Units D = m = gamma = 1.

    Operation count (after CSE): 76.
    """
    x0 = c_phi*s_phi
    x1 = s_phi**2
    x2 = Mxy*x0
    x3 = 4*x2
    x4 = c_phi**2
    x5 = Mxx*x4
    x6 = Myy*x1
    x7 = 2*Mxx
    x8 = Mxy*x1
    x9 = 2*x2
    x10 = c_phi**4
    x11 = Mxx*Myy
    x12 = 4*x11
    x13 = s_phi**4
    x14 = Mxy**2
    x15 = 4*x14
    x16 = W/(W*x5 + W*x6 + W*x9 + x10*x12 + x12*x13 + 8*x5*x6 - 8*x1*x14*x4 - x10*x15 - x13*x15)
    return {
        'm_n': -x0,
        'm_u': Omega + x1,
        'S_nn': x3 + 2*x5 + 2*x6,
        'S_nu': 2*Mxy*x4 + 2*Myy*c_phi*s_phi - x0*x7 - 2*x8,
        'S_uu': 2*Myy*x4 + (1/2)*W + x1*x7 - x3,
        'beta_n': x16*(Mxx*x0 + x8 - Mxy*x4 - Myy*x0),
        'beta_u': x16*(x5 + x6 + x9),
        'tau2': 2*x16*(x1 + x4)**2*(x11 - x14),
    }


def averages(N_stick, N_slide, N_signed, c_phi, s_phi, m_n, m_u, beta_n, beta_u, tau2, W, Omega, epsilon, mu, K, B):
    """Each quantity of one collision times g_n, averaged over the approaching pairs at
    contact angle phi (derivation/kinetic.py, integrands): rate; Qij, the change of the
    pair's second moment; Pij = k_i D_j, the collisional stress; spin, the change of the
    spin fluctuations' squares; torque; loss, the energy lost per unit mass.
    N_stick: E[g_n^p u_t^q] over the sticking wedge; N_slide, N_signed: over the
    sliding wedges, unsigned and times their slip sign.  Units D = m = gamma = 1.

    Operation count (after CSE): 732.
    """
    N10_stick, N11_stick, N12_stick, N20_stick, N21_stick, N30_stick = N_stick
    N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = c_phi*s_phi
    x1 = beta_u*x0
    x2 = epsilon*x0
    x3 = beta_u*x2
    x4 = x1 + x3 - x0 - x2
    x5 = c_phi**2
    x6 = (1/2)*x5
    x7 = epsilon**2
    x8 = beta_n*x0
    x9 = beta_n*x2
    x10 = x8 + x9
    x11 = (1/2)*x5*x7 - x10 - x6
    x12 = s_phi**2
    x13 = mu*x12
    x14 = beta_u*x13
    x15 = epsilon*x13
    x16 = beta_u*x15
    x17 = beta_n*x13
    x18 = mu*x2
    x19 = -x18
    x20 = beta_n*x15
    x21 = mu*x0
    x22 = x21*x7
    x23 = mu**2
    x24 = (1/2)*x12
    x25 = epsilon*x12
    x26 = x23*x7
    x27 = Omega*x0
    x28 = epsilon*x27
    x29 = m_n*x8
    x30 = m_u*x1
    x31 = m_n*x9
    x32 = beta_u*m_u
    x33 = x2*x32
    x34 = x0 + x2
    x35 = x29 + x30 + x31 + x33 - x27 - x28 - x34
    x36 = Omega*x13
    x37 = epsilon*x36
    x38 = m_n*x17
    x39 = m_u*x14
    x40 = m_n*x20
    x41 = K*x0
    x42 = -x41
    x43 = K*x1
    x44 = K*x3
    x45 = B*K
    x46 = x2*x45
    x47 = K*x12
    x48 = beta_n*x47
    x49 = B*x47
    x50 = beta_n*x49
    x51 = x50 - x48
    x52 = 1/(K + 1)
    x53 = N21_stick*x52
    x54 = x49 - K*x12
    x55 = Omega*x47
    x56 = beta_u*x47
    x57 = B*x55 + m_n*x48 + m_u*x56 - m_n*x50 - x32*x49 - x55
    x58 = N11_stick*x52
    x59 = 2*x47
    x60 = 2*B
    x61 = K**2
    x62 = x12*x61
    x63 = 2*x61
    x64 = beta_u*x12
    x65 = x63*x64
    x66 = B**2
    x67 = beta_u*x59 + x47*x60 + x62*x66 + x65 - B*x65 - x56*x60 - x59 - x62
    x68 = 4*K
    x69 = N12_stick/(x63 + x68 + 2)
    x70 = (1/2)*x0
    x71 = beta_n*x6
    x72 = epsilon*x6
    x73 = beta_n*x72
    x74 = epsilon*x24
    x75 = x7*x70 + x71 + x73 - beta_n*x24 - beta_n*x74 - x70
    x76 = mu*x72
    x77 = (1/2)*x15
    x78 = (1/2)*x13
    x79 = beta_u*x6
    x80 = epsilon*x79
    x81 = x24 + x74
    x82 = (1/2)*mu
    x83 = x2*x82 + (1/2)*x21
    x84 = 2*K
    x85 = B*x84
    x86 = B*x41 + x42
    x87 = 1/(x84 + 2)
    x88 = N11_stick*x87
    x89 = Omega*x24
    x90 = m_n*x71
    x91 = m_u*x79
    x92 = epsilon*x91
    x93 = (1/2)*Omega*epsilon*x5 + (1/2)*Omega*x5 + (1/2)*beta_n*epsilon*m_n*x12 + (1/2)*beta_n*m_n*x12 + (1/2)*beta_u*epsilon*m_u*x12 + (1/2)*beta_u*m_u*x12 - epsilon*x89 - m_n*x73 - x81 - x89 - x90 - x91 - x92
    x94 = beta_u*x5
    x95 = K*x5
    x96 = -x95
    x97 = epsilon*x5
    x98 = K*x94
    x99 = epsilon*x94
    x100 = N21_stick*x87
    x101 = x10 + x24*x7 - x24
    x102 = mu*x5
    x103 = beta_n*x102
    x104 = mu*x97
    x105 = beta_n*x104
    x106 = mu*x94
    x107 = mu*x99
    x108 = x23*x97
    x109 = x27 + x28 - x29 - x30 - x31 - x33
    x110 = Omega*x95
    x111 = beta_n*x95
    x112 = m_n*x111
    x113 = m_u*x98
    x114 = B*x110 + x112 + x113 - B*x112 - B*x113 - x110
    x115 = B*x111 - x111
    x116 = x5*x84
    x117 = x5*x61
    x118 = x63*x94
    x119 = B*x116 + x117*x66 + x118 + x84*x94 - B*x118 - x116 - x117 - x85*x94
    x120 = -x6 - x72
    x121 = mu*x6 + x76
    x122 = -1/2*x2 - x70
    x123 = N20_slide*x122 + N20_stick*x122
    x124 = x77 + x78
    x125 = -x81
    x126 = 1/(K)
    x127 = 4*beta_u
    x128 = mu*x127
    x129 = 4*beta_n
    x130 = mu*x129
    x131 = 4*B
    x132 = beta_n*x131
    x133 = 2*x23
    x134 = beta_u*x131
    x135 = m_n*mu*x129
    x136 = m_u*mu*x127
    x137 = N20_signed*x126
    x138 = beta_u*x68
    x139 = 2*mu
    x140 = (1/4)*x12 + (1/4)*x5 - (1/4)*x12*x7 - (1/4)*x5*x7
    x141 = beta_n*x76
    x142 = K*beta_n
    x143 = beta_u*x82
    x144 = epsilon*x133
    x145 = K*Omega
    x146 = m_n*x142
    x147 = K*x32
    x148 = Omega*x82
    x149 = beta_n*m_n*x82
    x150 = m_u*x143
    x151 = Omega*x6
    return {
        'rate': N10_slide + N10_stick,
        'Qxx': N20_signed*(x13 + x15 + x36 + x37 - x15*x32 - x38 - x39 - x40) + N20_slide*x35 + N20_stick*x35 + N21_signed*(x14 + x16 - x13 - x15) + N30_signed*(x17 + x19 + x20 - x22) + N30_slide*x11 + N30_slide*(x23*x24 + x23*x25 + x24*x26) + N30_stick*x11 + x53*(x46 - x4 - x42 - x43 - x44 - x51) + x58*(-x54 - x57) + x67*x69 - N21_slide*x4,
        'Qxy': N20_signed*(beta_n*c_phi*epsilon*m_n*mu*s_phi + beta_n*c_phi*m_n*mu*s_phi + beta_u*c_phi*epsilon*m_u*mu*s_phi + beta_u*c_phi*m_u*mu*s_phi - mu*x27 - mu*x28 - x83) + N20_slide*x93 + N20_stick*x93 + N21_signed*(c_phi*mu*s_phi - mu*x1 - mu*x3 - x19) + N21_slide*(x79 + x80 + x81 - beta_u*x24 - beta_u*x74 - x6 - x72) + N30_signed*((1/2)*mu*x5*x7 + x76 - beta_n*x18 - mu*x8 - x7*x78 - x77) + N30_slide*x75 + N30_slide*(-x2*x23 - x23*x70 - x26*x70) + N30_stick*x75 + x100*(K*x99 + epsilon*x49 + x12 + x25 + x47 + x8*x85 + x94 + x96 + x98 + x99 - beta_u*x25 - epsilon*x56 - x45*x97 - x5 - x56 - x64 - x8*x84 - x97) + x69*(2*B*K*beta_u*c_phi*s_phi + 2*B*beta_u*c_phi*s_phi*x61 + 2*K*c_phi*s_phi + c_phi*s_phi*x61 - x0*x61*x66 - x0*x85 - x1*x63 - x1*x84) + x88*(x27*x85 + x29*x84 + x30*x84 + x86 - x27*x84 - x29*x85 - x30*x85),
        'Qyy': N20_signed*(Omega*epsilon*mu*x5 + Omega*mu*x5 - m_n*x103 - m_n*x105 - m_u*x106 - m_u*x107) + N20_slide*x109 + N20_stick*x109 + N21_signed*(x106 + x107 - x102 - x104) + N21_slide*x4 + N30_signed*(x103 + x105 + x18 + x22) + N30_slide*x101 + N30_slide*(x108 + x23*x6 + x26*x6) + N30_stick*x101 + x119*x69 + x53*(x1 + x3 + x43 + x44 - x115 - x34 - x41 - x46) - x114*x58,
        'Pxx': N20_signed*x83 + N20_slide*x120 + N20_stick*x120 - x86*x88,
        'Pxy': x123 + x88*(B*x95 + x96) - N20_signed*x121,
        'Pyx': N20_signed*x124 + x123 - x54*x88,
        'Pyy': N20_slide*x125 + N20_stick*x125 + x86*x88 - N20_signed*x83,
        'spin': N12_stick*(B*x138 + x134 + 2*x66 + 2 - x127 - x131 - x138)/(x61 + x84 + 1) + N21_signed*x126*(-epsilon*x128 - x128) + N30_signed*x126*(-epsilon*x130 - x130) + N30_slide*(4*epsilon*x23 + x133*x7 + x133)/x61 + x137*(epsilon*x135 + epsilon*x136 + x135 + x136) + x53*(x132 - x129) + x58*(4*beta_n*m_n + 4*beta_u*m_u - m_n*x132 - m_u*x134),
        'torque': x137*(-epsilon*x139 - x139) + x58*(x60 - 2),
        'loss': N12_stick*(2*B*K + 2*K*beta_u + 2*beta_u*x61 - B*beta_u*x63 - K*x66 - K - beta_u*x85 - x119 - x67)/(8*K + 4*x61 + 4) + N20_signed*(epsilon*x148 + m_n*x141 + mu*x90 + mu*x91 + mu*x92 + x148 + x32*x77 + (1/2)*x38 + (1/2)*x39 + (1/2)*x40 - epsilon*mu*x151 - epsilon*x149 - epsilon*x150 - mu*x151 - x149 - x150 - (1/2)*x36 - (1/2)*x37) + N21_signed*(epsilon*x143 + x121 + x124 + x143 - mu*x79 - mu*x80 - (1/2)*x14 - (1/2)*x16) + N30_signed*((1/2)*beta_n*epsilon*mu + (1/2)*beta_n*mu - mu*x71 - x141 - (1/2)*x17 - (1/2)*x20) + (1/4)*N30_slide*x126*(-x108*x84 - x144*x47 - x144 - x23*x47 - x23*x95 - x23 - x26*x47 - x26*x95 - x26) + N30_slide*x140 + N30_stick*x140 + x100*(x115 + x142 + x51 - B*x142) + x88*(B*x146 + B*x147 + x114 + x145 + x57 - B*x145 - x146 - x147),
    }
