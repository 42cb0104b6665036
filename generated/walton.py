# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: walton (B=0;K=1/2;asin=exact;averages=derived;contact=walton;distribution=constant;maclaurin_terms=4;name=walton;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
# SymPy 1.14.0; derivation inputs sha256: a061a82933995668fc4c73e9e1f36c2ce786936c93eb99dbb1663421109403cd
# ---------------------------------------------------------------------------
"""Walton's contact law (friction mu, roughness B, inertia K) in the collision averages.

The alpha integrals of every average over the sticking and sliding pieces of
the collision arc, in closed form (derivation/friction.py); roughdisks.friction
finds the pieces, integrates over theta and closes the balances.  Weighting:
uniform.
"""

import numpy

MODEL = 'walton'
CONFIG = {'name': 'walton', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'uniform', 'contact': 'walton', 'distribution': 'constant', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = 'a061a82933995668fc4c73e9e1f36c2ce786936c93eb99dbb1663421109403cd'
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
    norm = int 1, dM1, dM2, dE = int (1) x (eq 19-25, 30-32), per unit mass,
    units sqrt(2) v' = D = 1.  M_stick: the moments of cos^p sin^q summed over the
    sticking pieces of the arc; N_slide, N_signed: of V_AN^p g^q over the sliding ones,
    unsigned and times their slip sign.

    Operation count (after CSE): 227.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = (1/2)*c_theta
    x1 = epsilon*x0
    x2 = -x0 - x1
    x3 = (1/2)*s_theta
    x4 = mu*x3
    x5 = K*s_theta
    x6 = 2*K
    x7 = 1/(x6 + 2)
    x8 = M01_stick*x7
    x9 = R*x5
    x10 = s_theta**3*x6
    x11 = c_theta**2
    x12 = R*s_theta
    x13 = x11*x12
    x14 = 2*x13
    x15 = B*R
    x16 = x13*x6
    x17 = M00_stick*x7
    x18 = -epsilon*x3 - x3
    x19 = K*c_theta
    x20 = R*x19
    x21 = s_theta**2
    x22 = R*x21
    x23 = c_theta*x22
    x24 = 2*x23
    x25 = x15*x21
    x26 = epsilon**2
    x27 = (1/4)*x26
    x28 = x27 - 1/4
    x29 = (1/2)*mu
    x30 = R*x29
    x31 = c_theta*x12
    x32 = mu**2
    x33 = 8*K
    x34 = K**2
    x35 = 4*x34
    x36 = 1/(x33 + x35 + 4)
    x37 = B**2
    x38 = 4*K
    x39 = 2*x34
    x40 = R**2
    x41 = x34*x40
    x42 = x21*x40
    x43 = s_theta**4
    x44 = x40*x43
    x45 = x11*x42
    return {
        'norm': M00_stick + N00_slide,
        'dM1': M10_stick*x2 + N10_signed*(epsilon*x4 + x4) + N10_slide*x2 + x17*(B*x9 + R*x10 + epsilon*x14 + epsilon*x16 + x14 + x16 - x10*x15 - x9) + x8*(K*s_theta - B*x5),
        'dM2': M10_stick*x18 + N10_signed*(-mu*x0 - mu*x1) + N10_slide*x18 + x17*(c_theta*x25*x6 + epsilon*x23*x6 + epsilon*x24 + x20 + x24 - B*x20) + x8*(B*x19 - x19),
        'dE': M00_stick*x36*(4*B*K*x21*x40 + 2*B*x34*x40 + 8*K*x11*x21*x40 + 8*K*x40*x43 + 4*x11*x21*x34*x40 + 4*x11*x21*x40 + 4*x21*x34*x37*x40 + 4*x34*x40*x43 - B*x33*x44 - B*x35*x42 - x26*x33*x45 - x26*x35*x45 - 4*x26*x45 - x35*x37*x44 - x37*x41 - x38*x42 - x41) + M01_stick*(B*K*R + 4*K*R*x21 + 2*R*x21*x34 + R*x34*x37 - K*R - x15*x34 - x22*x37*x39 - x25*x38)/(x38 + x39 + 2) + M02_stick*x36*(2*K + x34 - B*x6 - x34*x37) + M10_stick*(x26*x31 - x31) + N10_signed*(epsilon*x30 + x30) + N11_signed*(epsilon*x29 + x29) + N20_slide*(-1/2*epsilon*x32 - x27*x32 - x28 - 1/4*x32) - M20_stick*x28,
    }


def fluct(M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime, s_A, s_B):
    """As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'),
    one sign pair (the closure choice spins='fluctuating').

    Operation count (after CSE): 387.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = (1/2)*c_theta
    x1 = epsilon*x0
    x2 = -x0 - x1
    x3 = (1/2)*s_theta
    x4 = mu*x3
    x5 = K*s_theta
    x6 = B*x5
    x7 = 2*K
    x8 = M01_stick/(x7 + 2)
    x9 = R*s_theta
    x10 = w_prime*x5
    x11 = B*x7
    x12 = 4*K
    x13 = R*x12
    x14 = s_theta**3*x13
    x15 = c_theta**2
    x16 = x15*x9
    x17 = 4*x16
    x18 = s_A*w_prime
    x19 = s_B*w_prime
    x20 = x12*x16
    x21 = M00_stick/(x12 + 4)
    x22 = -epsilon*x3 - x3
    x23 = K*c_theta
    x24 = B*x23
    x25 = R*x7
    x26 = c_theta*x25
    x27 = w_prime*x23
    x28 = s_theta**2
    x29 = R*x28
    x30 = 4*c_theta*x29
    x31 = c_theta*x13*x28
    x32 = epsilon**2
    x33 = (1/4)*x32
    x34 = x33 - 1/4
    x35 = (1/2)*mu
    x36 = c_theta*x9
    x37 = mu**2
    x38 = 8*K
    x39 = K**2
    x40 = 4*x39
    x41 = 1/(x38 + x40 + 4)
    x42 = B**2
    x43 = x39*x42
    x44 = (1/4)*mu
    x45 = x18*x44
    x46 = x19*x44
    x47 = K*w_prime
    x48 = B*x39
    x49 = B*x29*x38
    x50 = x18*x43
    x51 = x19*x43
    x52 = 32*K
    x53 = 16*x39
    x54 = R**2
    x55 = x40*x54
    x56 = x28*x54
    x57 = 16*x56
    x58 = s_theta**4
    x59 = 8*R*x48
    x60 = s_A**2
    x61 = w_prime**2
    x62 = x39*x61
    x63 = s_B**2
    x64 = x54*x58
    x65 = 2*s_A*s_B
    x66 = x53*x56
    x67 = x43*x61
    x68 = 8*x29
    return {
        'norm': M00_stick + N00_slide,
        'dM1': M10_stick*x2 + N10_signed*(epsilon*x4 + x4) + N10_slide*x2 + x21*(epsilon*x17 + epsilon*x20 + s_A*x10 + s_B*x10 + x11*x9 + x14 + x17 + x20 - B*x14 - x18*x6 - x19*x6 - x7*x9) + x8*(K*s_theta - x6),
        'dM2': M10_stick*x22 + N10_signed*(-mu*x0 - mu*x1) + N10_slide*x22 + x21*(B*x31 + epsilon*x30 + epsilon*x31 + x18*x24 + x19*x24 + x26 + x30 - B*x26 - s_A*x27 - s_B*x27) + x8*(x24 - x23),
        'dE': M00_stick*(16*B*K*x28*x54 + 8*B*R*s_A*w_prime*x28*x39 + 8*B*R*s_B*w_prime*x28*x39 + 4*B*s_A*s_B*x39*x61 + 8*B*x39*x54 + 2*B*x39*x60*x61 + 2*B*x39*x61*x63 + 8*K*R*s_A*w_prime*x28 + 8*K*R*s_B*w_prime*x28 + 32*K*x15*x28*x54 + 32*K*x54*x58 + 4*R*s_A*w_prime*x39*x42 + 4*R*s_A*w_prime*x39 + 4*R*s_B*w_prime*x39*x42 + 4*R*s_B*w_prime*x39 + 16*x15*x28*x39*x54 + 16*x15*x28*x54 + 16*x28*x39*x42*x54 + 16*x39*x54*x58 - B*x52*x64 - B*x66 - K*x57 - x15*x32*x52*x56 - x15*x32*x57 - x15*x32*x66 - x18*x49 - x18*x59 - x19*x49 - x19*x59 - x42*x53*x64 - x42*x55 - x50*x68 - x51*x68 - x55 - x60*x62 - x60*x67 - x62*x63 - x62*x65 - x63*x67 - x65*x67)/(x52 + x53 + 16) + M01_stick*x41*(2*B*K*R + B*s_A*w_prime*x39 + B*s_B*w_prime*x39 + 8*K*R*x28 + K*s_A*w_prime + K*s_B*w_prime + 4*R*x28*x39 + 2*R*x39*x42 - B*s_A*x47 - B*s_B*x47 - 2*R*x48 - x25 - x29*x40*x42 - x49 - x50 - x51) + M02_stick*x41*(2*K + x39 - x11 - x43) + M10_stick*(x32*x36 - x36) + N10_signed*((1/2)*R*epsilon*mu + (1/2)*R*mu - epsilon*x45 - epsilon*x46 - x45 - x46) + N11_signed*(epsilon*x35 + x35) + N20_slide*(-1/2*epsilon*x37 - x33*x37 - x34 - 1/4*x37) - M20_stick*x34,
    }


def spin(M_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime, s_A, s_B):
    """As `mean`, with spins Omega + s_A w, Omega + s_B w (eq 8), w = w' D / (sqrt(2) v'):
    norm = int 1, spin = int (1) (omega*_B - Omega)^2 (eq 9), in units (sqrt(2) v'/D)^2.

    Operation count (after CSE): 158.
    """
    M00_stick, M01_stick, M02_stick, M03_stick, M10_stick, M11_stick, M12_stick, M20_stick, M21_stick, M30_stick = M_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = w_prime**2
    x1 = s_B**2*x0
    x2 = s_B*w_prime
    x3 = mu*x2
    x4 = 2*epsilon
    x5 = 2*B
    x6 = B**2
    x7 = 2*K
    x8 = K**2
    x9 = 1/(x7 + x8 + 1)
    x10 = mu**2
    x11 = 2*R
    x12 = s_A*w_prime
    x13 = 4*R
    x14 = x2*x7
    x15 = s_theta**2
    x16 = x13*x15
    x17 = x12*x6
    x18 = x2*x6
    x19 = R*x15
    x20 = 8*x19
    x21 = 8*K
    x22 = 4*x8
    x23 = R**2
    x24 = 4*x23
    x25 = B*x23
    x26 = B*x12
    x27 = R*x2*x21
    x28 = s_A**2*x0
    x29 = s_A*s_B*x0
    x30 = 2*x29
    x31 = 16*x23
    x32 = x15*x31
    x33 = s_theta**4
    x34 = x31*x33
    x35 = 4*K
    x36 = x29*x35
    x37 = 32*x25
    x38 = x1*x35
    x39 = 16*x19
    x40 = K*x2*x39
    return {
        'norm': M00_stick + N00_slide,
        'spin': M00_stick*(B*x36 + B*x38 + B*x40 + 8*R*x26 + x1*x22 + x1*x5 + x1*x6 + x1 + x12*x20 + x13*x2 + x15*x37 + x17*x20 + x18*x20 + x24*x6 + x24 + x27 + x28*x6 + x28 + x30*x6 + x34*x6 + x34 + x38 - B*x27 - x12*x13 - x13*x17 - x13*x18 - x2*x20 - 8*x25 - x26*x39 - x28*x5 - x30 - x32*x6 - x32 - x33*x37 - x36 - x40)/(x21 + x22 + 4) + M01_stick*x9*(B*x13 + B*x14 + x12 + x16*x6 + x16 + x17 + x18 - B*x20 - x11*x6 - x11 - x12*x5 - x14 - x2) + M02_stick*x9*(x6 + 1 - x5) + N00_slide*x1 + N20_slide*(epsilon**2*x10 + x10*x4 + x10)/x8 + N10_signed*(-x3*x4 - 2*x3)/K,
    }
