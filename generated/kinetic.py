# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: kinetic (angle_nodes=48;name=kinetic;wedge_nodes=32)
# SymPy 1.14.0; derivation inputs sha256: 9c5a035d5b91544987ae2bda660123ad90cae1ee93b56371998179ff9fd12dc4
# ---------------------------------------------------------------------------
"""Enskog's collision integrals of rough disks for an anisotropic Gaussian in a homogeneous flow.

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
INPUTS_SHA256 = '9c5a035d5b91544987ae2bda660123ad90cae1ee93b56371998179ff9fd12dc4'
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


def gaussian(c_phi, s_phi, Mxx, Mxy, Myy, W, Omega, Lxx, Lxy, Lyx, Lyy, rho_spin):
    """The Gaussian of the approach at contact angle phi (k = (c_phi, s_phi)):
    means m_n, m_u of (g_n, u_t), their covariance S_nn, S_nu, S_uu, and the law of
    eta given them (mean beta_n (g_n - m_n) + beta_u (u_t - m_u), variance tau2).
    L: the mean velocity gradient (simple shear: Lxy = 1, the rest 0); rho_spin: the
    correlation of eta with the pair's tangential velocity G_t given G_n (0: independent).
    Units D = m = 1, rates in the flow's rate scale (gamma in simple shear).

    Operation count (after CSE): 72.
    """
    x0 = c_phi*s_phi
    x1 = c_phi**2
    x2 = s_phi**2
    x3 = 4*Mxy*x0
    x4 = 2*x1
    x5 = 2*x2
    x6 = Mxx*x4 + Myy*x5 + x3
    x7 = 2*Mxx*x0 + Mxy*x5 - 2*Mxy*x1 - 2*Myy*c_phi*s_phi
    x8 = (1/2)*W
    x9 = 4*Mxx*Myy - 4*Mxy**2
    x10 = numpy.sqrt(2)*rho_spin*numpy.sqrt(W*x9/x6)
    x11 = x10 + x8
    x12 = 1/(x11*x6 + x9)
    x13 = x12*((1/2)*x10 + x8)
    return {
        'm_n': -Lxx*x1 - Lxy*x0 - Lyx*x0 - Lyy*x2,
        'm_u': Lxx*x0 + Lxy*x2 + Omega - Lyx*x1 - Lyy*x0,
        'S_nn': x6,
        'S_nu': -x7,
        'S_uu': Mxx*x5 + Myy*x4 + x11 - x3,
        'beta_n': x13*x7,
        'beta_u': x13*x6,
        'tau2': x12*x8*x9*(1 - rho_spin**2),
    }


def averages(N_stick, N_slide, N_signed, c_phi, s_phi, m_n, m_u, beta_n, beta_u, tau2, W, Omega, epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy):
    """Each quantity of one collision times g_n, averaged over the approaching pairs at
    contact angle phi (derivation/kinetic.py, integrands): rate; Qij, the change of the
    pair's second moment; Pij = k_i D_j, the collisional stress; spin, the change of the
    spin fluctuations' squares; torque; loss, the energy lost per unit mass.
    N_stick: E[g_n^p u_t^q] over the sticking wedge; N_slide, N_signed: over the
    sliding wedges, unsigned and times their slip sign; L the mean velocity gradient.
    Units D = m = 1, rates in the flow's rate scale (gamma in simple shear).

    Operation count (after CSE): 816.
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
    x16 = epsilon*x14
    x17 = beta_n*x13
    x18 = mu*x2
    x19 = -x18
    x20 = beta_n*x15
    x21 = mu*x0
    x22 = x21*x7
    x23 = mu**2
    x24 = (1/2)*x12
    x25 = epsilon*x12
    x26 = x23*x25
    x27 = x23*x7
    x28 = Lxy*x0
    x29 = Omega*x0
    x30 = Lxx*x5
    x31 = epsilon*x28
    x32 = epsilon*x29
    x33 = epsilon*x30
    x34 = m_n*x8
    x35 = m_u*x1
    x36 = m_n*x9
    x37 = beta_u*m_u
    x38 = x2*x37
    x39 = x34 + x35 + x36 + x38 - x28 - x29 - x30 - x31 - x32 - x33
    x40 = K*x0
    x41 = -x40
    x42 = K*x1
    x43 = K*x3
    x44 = B*K
    x45 = x2*x44
    x46 = K*x12
    x47 = beta_n*x46
    x48 = B*x47 - x47
    x49 = 1/(K + 1)
    x50 = N21_stick*x49
    x51 = Lxy*x13
    x52 = Omega*x13
    x53 = epsilon*x52
    x54 = m_n*x17
    x55 = m_u*x14
    x56 = m_n*x20
    x57 = epsilon*x55
    x58 = Omega*x46
    x59 = m_n*x47
    x60 = beta_u*x46
    x61 = m_u*x60
    x62 = B*x58 + x59 + x61 - B*x59 - B*x61 - x58
    x63 = N11_stick*x49
    x64 = 2*K
    x65 = x12*x64
    x66 = beta_u*x12
    x67 = K**2
    x68 = x12*x67
    x69 = B*x64
    x70 = 2*x67
    x71 = x66*x70
    x72 = B**2
    x73 = B*x65 + x64*x66 + x68*x72 + x71 - B*x71 - x65 - x66*x69 - x68
    x74 = 4*K
    x75 = N12_stick/(x70 + x74 + 2)
    x76 = (1/2)*x0
    x77 = beta_n*x6
    x78 = epsilon*x6
    x79 = beta_n*x78
    x80 = epsilon*x24
    x81 = x7*x76 + x77 + x79 - beta_n*x24 - beta_n*x80 - x76
    x82 = beta_n*x18
    x83 = mu*x78
    x84 = (1/2)*x15
    x85 = (1/2)*x13
    x86 = beta_u*x6
    x87 = epsilon*x86
    x88 = x24 + x80
    x89 = (1/2)*mu
    x90 = (1/2)*x21
    x91 = Lyx*x2
    x92 = Lyx*x40
    x93 = Lyy*x46
    x94 = K*x28
    x95 = K*x30
    x96 = 1/(x64 + 2)
    x97 = N11_stick*x96
    x98 = beta_u*x5
    x99 = K*x5
    x100 = -x99
    x101 = epsilon*x5
    x102 = K*x98
    x103 = epsilon*x98
    x104 = beta_u*x25
    x105 = N21_stick*x96
    x106 = Lxy*x24
    x107 = Lyx*x6
    x108 = Omega*x24
    x109 = (1/2)*x2
    x110 = m_n*x77
    x111 = m_u*x86
    x112 = epsilon*x111
    x113 = (1/2)*Omega*epsilon*x5 + (1/2)*Omega*x5 + (1/2)*beta_n*epsilon*m_n*x12 + (1/2)*beta_n*m_n*x12 + (1/2)*beta_u*epsilon*m_u*x12 + (1/2)*beta_u*m_u*x12 - Lxx*x109 - Lxx*x76 - Lyy*x109 - Lyy*x76 - epsilon*x106 - epsilon*x107 - epsilon*x108 - m_n*x79 - x106 - x107 - x108 - x110 - x111 - x112
    x114 = x10 + x24*x7 - x24
    x115 = mu*x5
    x116 = beta_n*x115
    x117 = mu*x101
    x118 = beta_n*x117
    x119 = mu*x98
    x120 = mu*x103
    x121 = x101*x23
    x122 = x29 + x32 - Lyx*x0 - Lyy*x12 - Lyy*x25 - x34 - x35 - x36 - x38 - x91
    x123 = beta_n*x99
    x124 = B*x123 - x123
    x125 = Omega*x99
    x126 = Lyy*x40
    x127 = Lyx*x99
    x128 = B*x125
    x129 = m_n*x123
    x130 = m_u*x102
    x131 = B*x129
    x132 = B*x130
    x133 = x5*x64
    x134 = x5*x67
    x135 = x70*x98
    x136 = B*x133 + x134*x72 + x135 + x64*x98 - B*x135 - x133 - x134 - x69*x98
    x137 = x2*x89 + x90
    x138 = -x6 - x78
    x139 = B*x40 + x41
    x140 = mu*x6 + x83
    x141 = -x109 - x76
    x142 = N20_slide*x141 + N20_stick*x141
    x143 = x84 + x85
    x144 = -x88
    x145 = 1/(K)
    x146 = 4*beta_u
    x147 = mu*x146
    x148 = 4*beta_n
    x149 = mu*x148
    x150 = 4*B
    x151 = beta_n*x150
    x152 = 2*x23
    x153 = beta_u*x150
    x154 = m_n*mu*x148
    x155 = m_u*mu*x146
    x156 = N20_signed*x145
    x157 = beta_u*x74
    x158 = 2*mu
    x159 = (1/4)*x12 + (1/4)*x5 - (1/4)*x12*x7 - (1/4)*x5*x7
    x160 = beta_n*x83
    x161 = K*beta_n
    x162 = beta_u*x89
    x163 = K*Omega
    x164 = m_n*x161
    x165 = K*x37
    x166 = Omega*x89
    x167 = beta_n*m_n*x89
    x168 = m_u*x162
    x169 = Omega*x6
    return {
        'rate': N10_slide + N10_stick,
        'Qxx': N20_signed*(Lxx*x18 + Lxx*x21 + epsilon*x51 + x51 + x52 + x53 - x54 - x55 - x56 - x57) + N20_slide*x39 + N20_stick*x39 + N21_signed*(x14 + x16 - x13 - x15) + N30_signed*(x17 + x19 + x20 - x22) + N30_slide*x11 + N30_slide*(x23*x24 + x24*x27 + x26) + N30_stick*x11 + x50*(x45 - x4 - x41 - x42 - x43 - x48) + x63*(K*Lxx*c_phi*s_phi + K*Lxy*x12 - B*Lxx*x40 - B*Lxy*x46 - x62) + x73*x75 - N21_slide*x4,
        'Qxy': N20_signed*(Lyx*x90 + Lyy*x84 + Lyy*x85 + m_n*x82 + mu*x34 + mu*x35 + x18*x37 + x89*x91 - mu*x29 - mu*x32 - x28*x89 - x30*x89 - x31*x89 - x33*x89) + N20_slide*x113 + N20_stick*x113 + N21_signed*(c_phi*mu*s_phi - mu*x1 - mu*x3 - x19) + N21_slide*(x86 + x87 + x88 - beta_u*x24 - beta_u*x80 - x6 - x78) + N30_signed*((1/2)*mu*x5*x7 + x83 - mu*x8 - x7*x85 - x82 - x84) + N30_slide*x81 + N30_slide*(-x2*x23 - x23*x76 - x27*x76) + N30_stick*x81 + x105*(K*x103 + x100 + x102 + x103 + x12 + x25*x44 + x25 + x46 + x69*x8 + x98 - K*x104 - x101*x44 - x101 - x104 - x5 - x60 - x64*x8 - x66) + x75*(2*B*K*beta_u*c_phi*s_phi + 2*B*beta_u*c_phi*s_phi*x67 + 2*K*c_phi*s_phi + c_phi*s_phi*x67 - x0*x67*x72 - x0*x69 - x1*x64 - x1*x70) + x97*(B*x94 + B*x95 + x29*x69 + x34*x64 + x35*x64 + x92 + x93 - B*x92 - B*x93 - x29*x64 - x34*x69 - x35*x69 - x94 - x95),
        'Qyy': N20_signed*(Omega*epsilon*mu*x5 + Omega*mu*x5 - Lyx*x115 - Lyx*x117 - Lyy*x18 - Lyy*x21 - m_n*x116 - m_n*x118 - m_u*x119 - m_u*x120) + N20_slide*x122 + N20_stick*x122 + N21_signed*(x119 + x120 - x115 - x117) + N21_slide*x4 + N30_signed*(x116 + x118 + x18 + x22) + N30_slide*x114 + N30_slide*(x121 + x23*x6 + x27*x6) + N30_stick*x114 + x136*x75 + x50*(x1 + x3 + x42 + x43 - x0 - x124 - x2 - x40 - x45) + x63*(B*x126 + B*x127 + x125 + x131 + x132 - x126 - x127 - x128 - x129 - x130),
        'Pxx': N20_signed*x137 + N20_slide*x138 + N20_stick*x138 - x139*x97,
        'Pxy': x142 + x97*(B*x99 + x100) - N20_signed*x140,
        'Pyx': N20_signed*x143 + x142 + x97*(K*x12 - B*x46),
        'Pyy': N20_slide*x144 + N20_stick*x144 + x139*x97 - N20_signed*x137,
        'spin': N12_stick*(B*x157 + x153 + 2*x72 + 2 - x146 - x150 - x157)/(x64 + x67 + 1) + N21_signed*x145*(-epsilon*x147 - x147) + N30_signed*x145*(-epsilon*x149 - x149) + N30_slide*(4*epsilon*x23 + x152*x7 + x152)/x67 + x156*(epsilon*x154 + epsilon*x155 + x154 + x155) + x50*(x151 - x148) + x63*(4*beta_n*m_n + 4*beta_u*m_u - m_n*x151 - m_u*x153),
        'torque': x156*(-epsilon*x158 - x158) + x63*(2*B - 2),
        'loss': N12_stick*(2*B*K + 2*K*beta_u + 2*beta_u*x67 - B*beta_u*x70 - K*x72 - K - beta_u*x69 - x136 - x73)/(8*K + 4*x67 + 4) + N20_signed*(epsilon*x166 + m_n*x160 + mu*x110 + mu*x111 + mu*x112 + x166 + (1/2)*x54 + (1/2)*x55 + (1/2)*x56 + (1/2)*x57 - epsilon*mu*x169 - epsilon*x167 - epsilon*x168 - mu*x169 - x167 - x168 - (1/2)*x52 - (1/2)*x53) + N21_signed*(epsilon*x162 + x140 + x143 + x162 - mu*x86 - mu*x87 - (1/2)*x14 - (1/2)*x16) + N30_signed*((1/2)*beta_n*epsilon*mu + (1/2)*beta_n*mu - mu*x77 - x160 - (1/2)*x17 - (1/2)*x20) + (1/4)*N30_slide*x145*(-epsilon*x152 - x121*x64 - x23*x46 - x23*x99 - x23 - x26*x64 - x27*x46 - x27*x99 - x27) + N30_slide*x159 + N30_stick*x159 + x105*(x124 + x161 + x48 - B*x161) + x97*(B*x164 + B*x165 + x128 + x129 + x130 + x163 + x62 - B*x163 - x125 - x131 - x132 - x164 - x165),
    }
