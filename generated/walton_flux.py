# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: walton_flux (B=0;K=1/2;asin=exact;averages=derived;contact=walton;distribution=constant;maclaurin_terms=4;name=walton_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
# SymPy 1.14.0; derivation inputs sha256: 61bc0ff6c02bea798426588d944b278d8f419df85b8ac2550c45866282eca8bd
# ---------------------------------------------------------------------------
"""Walton's contact law (friction mu, roughness B, inertia K) in the collision averages.

The alpha integrals of every average over the sticking and sliding pieces of
the collision arc, in closed form (derivation/friction.py); roughdisks.friction
finds the pieces, integrates over theta and closes the balances.  Weighting:
flux.
"""

import numpy

MODEL = 'walton_flux'
CONFIG = {'name': 'walton_flux', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'flux', 'contact': 'walton', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = '61bc0ff6c02bea798426588d944b278d8f419df85b8ac2550c45866282eca8bd'
MONOMIALS = ((0, 0), (0, 1), (0, 2), (0, 3), (1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (3, 0))
#: the theta rules of roughdisks.friction (ModelConfig.theta_nodes, .panel_nodes)
THETA_NODES = 64
PANEL_NODES = 40


def contact(epsilon, K, B):
    """(a, b): a sticking contact takes tangential impulse J_t/m = a g, every contact
    normal impulse J_n/m = b V_AN (B at rest); it sticks while a |g| <= mu b V_AN.

    a = -K*(B - 1)/(2*(K + 1))
    b = (epsilon + 1)/2
    """
    return -1/2*K*(B - 1)/(K + 1), (1/2)*(epsilon + 1)


def apex(s_theta, c_theta, R, w_prime, s_A, s_B):
    """(x0, y0): V_AN = cos(alpha) - x0 and g = sin(alpha) - y0 (units sqrt(2) v' = D = 1).

    x0 = 2*R*c_theta*s_theta
    y0 = -2*R*s_theta**2 + R - s_A*w_prime/2 - s_B*w_prime/2
    """
    return 2*R*c_theta*s_theta, R - 2*R*s_theta**2 - (1/2)*s_A*w_prime - (1/2)*s_B*w_prime


def moments(m, h):
    """int cos^p(alpha) sin^q(alpha) dalpha over [m - h, m + h], as the tuple
    (M00, M01, M02, M03, M10, M11, M12, M20, M21, M30) (M<p><q>).

    Operation count (after CSE): 35.
    """
    x0 = 2*h
    x1 = numpy.sin(h)
    x2 = x1*numpy.sin(m)
    x3 = 2*m
    x4 = (1/2)*numpy.sin(x0)
    x5 = x4*numpy.cos(x3)
    x6 = 3*m
    x7 = (1/6)*numpy.sin(3*h)
    x8 = x7*numpy.sin(x6)
    x9 = x1*numpy.cos(m)
    x10 = x7*numpy.cos(x6)
    return (
        x0,
        2*x2,
        h - x5,
        (3/2)*x2 - x8,
        2*x9,
        x4*numpy.sin(x3),
        (1/2)*x9 - x10,
        h + x5,
        (1/2)*x2 + x8,
        x10 + (3/2)*x9,
    )


def mean(M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B):
    """The alpha integrals over the collision arc, mean spins (A5), at one theta:
    norm = int V_AN, dM1, dM2, dE = int (V_AN) x (eq 19-25, 30-32), per unit mass,
    units sqrt(2) v' = D = 1.  M_stick: the moments of cos^p sin^q summed over the
    sticking pieces of the arc; N_slide, N_signed: of V_AN^p g^q over the sliding ones,
    unsigned and times their slip sign.

    Operation count (after CSE): 386.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = c_theta*s_theta
    x1 = R*x0
    x2 = (1/2)*c_theta
    x3 = epsilon*x2
    x4 = -x2 - x3
    x5 = (1/2)*s_theta
    x6 = mu*x5
    x7 = K*s_theta
    x8 = B*x7
    x9 = 2*K
    x10 = 1/(x9 + 2)
    x11 = M11_stick*x10
    x12 = s_theta**2
    x13 = K*c_theta
    x14 = R*x13
    x15 = x12*x14
    x16 = 1/(K + 1)
    x17 = M01_stick*x16
    x18 = R*x7
    x19 = B*x18
    x20 = s_theta**3
    x21 = R*x20
    x22 = c_theta**2
    x23 = 4*R
    x24 = s_theta*x22*x23
    x25 = B*x9
    x26 = 4*x18*x22
    x27 = M10_stick*x10
    x28 = R**2
    x29 = s_theta**4
    x30 = c_theta*x28
    x31 = B*x13
    x32 = x12*x28
    x33 = c_theta**3
    x34 = x32*x33
    x35 = 2*x34
    x36 = x34*x9
    x37 = M00_stick*x16
    x38 = -epsilon*x5 - x5
    x39 = c_theta*x12
    x40 = x23*x39
    x41 = R*x39
    x42 = x22*x28
    x43 = x20*x42
    x44 = 2*x43
    x45 = epsilon**2
    x46 = (1/4)*x45
    x47 = x46 - 1/4
    x48 = (1/2)*mu
    x49 = R*x48
    x50 = (3/2)*x1
    x51 = mu**2
    x52 = 8*K
    x53 = K**2
    x54 = 4*x53
    x55 = 1/(x52 + x54 + 4)
    x56 = B**2
    x57 = x53*x56
    x58 = 4*K
    x59 = 2*x53
    x60 = 1/(x58 + x59 + 2)
    x61 = R*x53
    x62 = R*x12
    x63 = 4*x20
    x64 = x13*x63
    x65 = x28*x53
    x66 = x31*x63
    x67 = x20*x30*x59
    x68 = x56*x65
    x69 = 12*x22
    x70 = R**3
    x71 = x0*x70
    x72 = s_theta**5*x70
    x73 = 8*x72
    x74 = x33*x70
    x75 = x63*x74
    x76 = x20*x74
    x77 = x52*x76
    x78 = c_theta*x54
    x79 = x72*x78
    x80 = x20*x70*x78
    x81 = x54*x76
    return {
        'norm': M10_stick + N10_slide - 2*M00_stick*x1,
        'dM1': M20_stick*x4 + N20_signed*(epsilon*x6 + x6) + N20_slide*x4 + x11*(K*s_theta - x8) + x17*(B*x15 - x15) + x27*(epsilon*x24 + epsilon*x26 + x19 + x21*x9 + x24 + x26 - x18 - x21*x25) + x37*(2*B*K*c_theta*x28*x29 + K*c_theta*x12*x28 - epsilon*x35 - epsilon*x36 - x29*x30*x9 - x31*x32 - x35 - x36),
        'dM2': M20_stick*x38 + N20_signed*(-mu*x2 - mu*x3) + N20_slide*x38 + x11*(x31 - x13) + x17*(K*R*s_theta*x22 - x19*x22) + x27*(4*epsilon*x15 + epsilon*x40 + x14 + x25*x41 + x40 + x41*x9 - B*x14) + x37*(B*K*s_theta*x22*x28 - epsilon*x43*x9 - epsilon*x44 - x25*x43 - x42*x7 - x44),
        'dE': M00_stick*x60*(B*x80 + x31*x73 + x45*x75 + x45*x77 + x45*x81 + x53*x71 + x56*x79 + x57*x71 + x64*x70 - B*x59*x71 - x13*x73 - x56*x80 - x66*x70 - x75 - x77 - x79 - x81) + M01_stick*(B*x0*x65 + x28*x66 + x30*x7 + x56*x67 - x0*x68 - x28*x64 - x30*x8 - x67)/(x53 + x9 + 1) + M02_stick*x60*(R*x0*x57 + x1*x25 - x0*x61 - x1*x9) + M10_stick*x55*(4*B*K*x12*x28 + 2*B*x28*x53 + 24*K*x12*x22*x28 + 8*K*x28*x29 + 12*x12*x22*x28*x53 + 12*x12*x22*x28 + 4*x12*x28*x53*x56 + 4*x28*x29*x53 - B*x28*x29*x52 - B*x32*x54 - 24*K*x22*x32*x45 - x12*x45*x65*x69 - x28*x29*x54*x56 - x32*x45*x69 - x32*x58 - x65 - x68) + M11_stick*x60*(B*K*R + 4*K*R*x12 + 2*R*x12*x53 + R*x53*x56 - B*x58*x62 - B*x61 - K*R - x56*x59*x62) + M12_stick*x55*(2*K + x53 - x25 - x57) + M20_stick*(x45*x50 - x50) + N20_signed*(epsilon*x49 + x49) + N21_signed*(epsilon*x48 + x48) + N30_slide*(-1/2*epsilon*x51 - x46*x51 - x47 - 1/4*x51) - M30_stick*x47,
    }


def fluct(M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime, s_A, s_B):
    """As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'),
    one sign pair (the closure choice spins='fluctuating').

    Operation count (after CSE): 662.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = c_theta*s_theta
    x1 = R*x0
    x2 = (1/2)*c_theta
    x3 = epsilon*x2
    x4 = -x2 - x3
    x5 = (1/2)*s_theta
    x6 = mu*x5
    x7 = K*s_theta
    x8 = B*x7
    x9 = 2*K
    x10 = 1/(x9 + 2)
    x11 = M11_stick*x10
    x12 = K*c_theta
    x13 = s_theta**2
    x14 = R*x13
    x15 = x12*x14
    x16 = B*x12
    x17 = M01_stick/(K + 1)
    x18 = R*x9
    x19 = s_theta*x18
    x20 = w_prime*x7
    x21 = s_A*x20
    x22 = s_B*x20
    x23 = B*x19
    x24 = s_theta**3
    x25 = 4*K
    x26 = x24*x25
    x27 = R*x26
    x28 = c_theta**2
    x29 = R*x28
    x30 = 8*x29
    x31 = s_theta*x30
    x32 = s_A*w_prime
    x33 = x32*x8
    x34 = s_B*w_prime
    x35 = x34*x8
    x36 = x30*x7
    x37 = M10_stick/(x25 + 4)
    x38 = R**2
    x39 = s_theta**4
    x40 = x38*x39
    x41 = 4*x38
    x42 = c_theta**3
    x43 = x13*x42
    x44 = x41*x43
    x45 = B*x9
    x46 = x13*x38
    x47 = x25*x38*x43
    x48 = M00_stick*x10
    x49 = -epsilon*x5 - x5
    x50 = c_theta*x18
    x51 = w_prime*x12
    x52 = s_A*x51
    x53 = s_B*x51
    x54 = x16*x32
    x55 = x16*x34
    x56 = c_theta*x14
    x57 = 8*x56
    x58 = x25*x56
    x59 = x38*x9
    x60 = x24*x28*x41
    x61 = B*x38
    x62 = x26*x28
    x63 = epsilon**2
    x64 = (1/4)*x63
    x65 = x64 - 1/4
    x66 = (1/2)*mu
    x67 = (3/2)*x1
    x68 = mu**2
    x69 = 8*K
    x70 = K**2
    x71 = 4*x70
    x72 = 1/(x69 + x71 + 4)
    x73 = B**2
    x74 = x70*x73
    x75 = (1/4)*mu
    x76 = x32*x75
    x77 = x34*x75
    x78 = 2*x70
    x79 = 1/(x25 + x78 + 2)
    x80 = x1*x70
    x81 = K*w_prime
    x82 = B*x14*x69
    x83 = x32*x74
    x84 = x34*x74
    x85 = R*c_theta
    x86 = x24*x38
    x87 = 8*x86
    x88 = x0*x78
    x89 = B*x80
    x90 = x38*x71
    x91 = c_theta*x24
    x92 = x73*x90
    x93 = 32*K
    x94 = 16*x70
    x95 = 16*K
    x96 = 8*x70
    x97 = B*x96
    x98 = R*x97
    x99 = s_A**2
    x100 = w_prime**2
    x101 = x100*x70
    x102 = x101*x99
    x103 = s_B**2
    x104 = x101*x103
    x105 = x100*x78
    x106 = s_A*s_B
    x107 = x105*x106
    x108 = x100*x74
    x109 = x108*x99
    x110 = x103*x108
    x111 = x107*x73
    x112 = x28*x46
    x113 = 48*x112*x63
    x114 = x73*x96
    x115 = R**3
    x116 = x115*x24
    x117 = 16*x116
    x118 = s_theta**5*x115
    x119 = 32*x118
    x120 = x0*x115
    x121 = x120*x71
    x122 = x116*x42
    x123 = 16*x122
    x124 = x122*x93
    x125 = c_theta*x94
    x126 = x118*x125
    x127 = x0*x90
    x128 = x116*x125
    x129 = x61*x96
    x130 = x0*x129
    x131 = x122*x94
    x132 = B*x105
    x133 = x129*x91
    x134 = x0*x92
    x135 = c_theta*x114*x86
    return {
        'norm': M10_stick + N10_slide - 2*M00_stick*x1,
        'dM1': M20_stick*x4 + N20_signed*(epsilon*x6 + x6) + N20_slide*x4 + x11*(K*s_theta - x8) + x17*(x14*x16 - x15) + x37*(epsilon*x31 + epsilon*x36 + x21 + x22 + x23 + x27 + x31 + x36 - B*x27 - x19 - x33 - x35) + x48*(B*K*R*c_theta*s_A*w_prime*x13 + B*K*R*c_theta*s_B*w_prime*x13 + 4*B*K*c_theta*x38*x39 + 2*K*c_theta*x13*x38 - c_theta*x25*x40 - c_theta*x45*x46 - epsilon*x44 - epsilon*x47 - x15*x32 - x15*x34 - x44 - x47),
        'dM2': M20_stick*x49 + N20_signed*(-mu*x2 - mu*x3) + N20_slide*x49 + x11*(x16 - x12) + x17*(K*R*s_theta*x28 - x29*x8) + x37*(B*x58 + 8*epsilon*x15 + epsilon*x57 + x50 + x54 + x55 + x57 + x58 - B*x50 - x52 - x53) + x48*(2*B*K*s_theta*x28*x38 + K*R*s_A*s_theta*w_prime*x28 + K*R*s_B*s_theta*w_prime*x28 - epsilon*x38*x62 - epsilon*x60 - s_theta*x28*x59 - x29*x33 - x29*x35 - x60 - x61*x62),
        'dE': M00_stick*(B*x128 + x1*x102 + x1*x104 + x1*x107 + x1*x109 + x1*x110 + x1*x111 + x117*x12 + x119*x16 + x121*x73 + x121 + x123*x63 + x124*x63 + x126*x73 + x130*x32 + x130*x34 + x131*x63 + x135*x32 + x135*x34 + x54*x87 + x55*x87 - B*x1*x100*x106*x71 - x1*x103*x132 - x1*x132*x99 - x117*x16 - x119*x12 - x120*x97 - x123 - x124 - x126 - x127*x32 - x127*x34 - x128*x73 - x131 - x133*x32 - x133*x34 - x134*x32 - x134*x34 - x52*x87 - x53*x87)/(x95 + x96 + 8) + M01_stick*x79*(x0*x59 + x1*x83 + x1*x84 + x16*x87 + x33*x85 + x35*x85 + x61*x88 + x91*x92 - x0*x38*x45 - x12*x87 - x21*x85 - x22*x85 - x32*x89 - x34*x89 - x38*x73*x88 - x90*x91) + M02_stick*x79*(c_theta*x23 + x1*x74 - c_theta*x19 - x80) + M10_stick*(16*B*K*x13*x38 + 8*B*R*s_A*w_prime*x13*x70 + 8*B*R*s_B*w_prime*x13*x70 + 4*B*s_A*s_B*x100*x70 + 2*B*x100*x103*x70 + 2*B*x100*x70*x99 + 8*B*x38*x70 + 8*K*R*s_A*w_prime*x13 + 8*K*R*s_B*w_prime*x13 + 96*K*x13*x28*x38 + 32*K*x38*x39 + 4*R*s_A*w_prime*x70*x73 + 4*R*s_A*w_prime*x70 + 4*R*s_B*w_prime*x70*x73 + 4*R*s_B*w_prime*x70 + 48*x13*x28*x38*x70 + 48*x13*x28*x38 + 16*x13*x38*x70*x73 + 16*x38*x39*x70 - B*x46*x94 - 96*K*x112*x63 - x102 - x104 - x107 - x109 - x110 - x111 - x113*x70 - x113 - x114*x14*x32 - x114*x14*x34 - x32*x82 - x32*x98 - x34*x82 - x34*x98 - x39*x61*x93 - x40*x73*x94 - x46*x95 - x90 - x92)/(x93 + x94 + 16) + M11_stick*x72*(2*B*K*R + B*s_A*w_prime*x70 + B*s_B*w_prime*x70 + 8*K*R*x13 + K*s_A*w_prime + K*s_B*w_prime + 4*R*x13*x70 + 2*R*x70*x73 - B*R*x78 - B*s_A*x81 - B*s_B*x81 - x14*x71*x73 - x18 - x82 - x83 - x84) + M12_stick*x72*(2*K + x70 - x45 - x74) + M20_stick*(x63*x67 - x67) + N20_signed*((1/2)*R*epsilon*mu + (1/2)*R*mu - epsilon*x76 - epsilon*x77 - x76 - x77) + N21_signed*(epsilon*x66 + x66) + N30_slide*(-1/2*epsilon*x68 - x64*x68 - x65 - 1/4*x68) - M30_stick*x65,
    }


def spin(M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime, s_A, s_B):
    """As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'):
    norm = int V_AN, spin = int (V_AN) (omega*_B - Omega)^2 (eq 9), in units (sqrt(2) v'/D)^2.

    Operation count (after CSE): 378.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = 2*R
    x1 = c_theta*s_theta
    x2 = x0*x1
    x3 = w_prime**2
    x4 = s_B**2*x3
    x5 = s_B*w_prime
    x6 = mu*x5
    x7 = 2*epsilon
    x8 = 2*B
    x9 = B**2
    x10 = 2*K
    x11 = K**2
    x12 = 1/(x10 + x11 + 1)
    x13 = mu**2
    x14 = x0*x9
    x15 = x1*x14
    x16 = s_A*w_prime
    x17 = 4*R
    x18 = x10*x5
    x19 = s_theta**2
    x20 = x17*x19
    x21 = x16*x9
    x22 = x5*x9
    x23 = 8*B
    x24 = R*x19
    x25 = R**2
    x26 = 8*x25
    x27 = B*x26
    x28 = x1*x27
    x29 = s_theta**3
    x30 = c_theta*x29
    x31 = x26*x30
    x32 = 4*K
    x33 = R*x1
    x34 = 8*K
    x35 = 4*x11
    x36 = 4*x25
    x37 = x34*x5
    x38 = R*x37
    x39 = s_A**2
    x40 = x3*x39
    x41 = s_A*s_B*x3
    x42 = 2*x41
    x43 = 16*x25
    x44 = x19*x43
    x45 = s_theta**4
    x46 = x43*x45
    x47 = x32*x41
    x48 = 8*x24
    x49 = 32*B
    x50 = x25*x49
    x51 = x32*x4
    x52 = B*x47
    x53 = 16*x24
    x54 = B*x53
    x55 = K*x5
    x56 = x40*x9
    x57 = x4*x9
    x58 = B*x51
    x59 = x35*x4
    x60 = R**3
    x61 = c_theta*x60
    x62 = 4*s_theta*x61
    x63 = s_theta**5
    x64 = 16*x61*x63
    return {
        'norm': M10_stick + N10_slide - M00_stick*x2,
        'spin': M00_stick*(8*B*K*c_theta*s_B*s_theta*w_prime*x25 + 2*B*R*c_theta*s_theta*x3*x39 + 16*B*c_theta*s_A*w_prime*x25*x29 + 8*B*c_theta*s_theta*x60 + 32*B*c_theta*x60*x63 + 4*K*R*c_theta*s_A*s_B*s_theta*x3 + 16*K*c_theta*s_B*w_prime*x25*x29 + 2*R*c_theta*s_A*s_B*s_theta*x3 + 4*c_theta*s_A*s_theta*w_prime*x25*x9 + 4*c_theta*s_A*s_theta*w_prime*x25 + 4*c_theta*s_B*s_theta*w_prime*x25*x9 + 8*c_theta*s_B*w_prime*x25*x29 + 16*c_theta*x29*x60*x9 + 16*c_theta*x29*x60 - B*x2*x4 - B*x30*x43*x55 - x1*x25*x37 - x1*x36*x5 - x15*x41 - x16*x28 - x16*x31 - x21*x31 - x22*x31 - x29*x49*x61 - x33*x4 - x33*x40 - x33*x51 - x33*x52 - x33*x56 - x33*x57 - x33*x58 - x33*x59 - x62*x9 - x62 - x64*x9 - x64)/(2*x11 + x32 + 2) + M01_stick*x12*(4*B*R*c_theta*s_A*s_theta*w_prime + 16*B*c_theta*x25*x29 + 4*K*R*c_theta*s_B*s_theta*w_prime + 2*R*c_theta*s_B*s_theta*w_prime + 4*c_theta*s_theta*x25*x9 + 4*c_theta*s_theta*x25 - B*x32*x33*x5 - x15*x16 - x15*x5 - x16*x2 - x28 - x31*x9 - x31) + M02_stick*x12*(4*B*R*c_theta*s_theta - x15 - x2) + M10_stick*(R*x16*x23 + x16*x48 + x17*x5 + x19*x50 + x21*x48 + x22*x48 + x36*x9 + x36 + x38 + x4*x8 + x4 + x40 + x42*x9 + x46*x9 + x46 + x51 + x52 + x54*x55 + x56 + x57 + x58 + x59 - B*x38 - x16*x17 - x16*x54 - x17*x21 - x17*x22 - x27 - x40*x8 - x42 - x44*x9 - x44 - x45*x50 - x47 - x48*x5 - x53*x55)/(x34 + x35 + 4) + M11_stick*x12*(B*x17 + B*x18 + x16 + x20*x9 + x20 + x21 + x22 - x0 - x14 - x16*x8 - x18 - x23*x24 - x5) + M12_stick*x12*(x9 + 1 - x8) + N10_slide*x4 + N30_slide*(epsilon**2*x13 + x13*x7 + x13)/x11 + N20_signed*(-x6*x7 - 2*x6)/K,
    }
