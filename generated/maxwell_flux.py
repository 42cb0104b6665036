# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: maxwell_flux (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=maxwellian;maclaurin_terms=4;name=maxwell_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
# SymPy 1.14.0; derivation inputs sha256: 93ed8d16145071f865eb3db65ebe1d67ffc4e8d54a3be9ebc1f5177508568f64
# ---------------------------------------------------------------------------
"""Maxwellian fluctuations in the collision averages (report's contact law, K and B at run time).

The Gaussian averages over the approaching pairs at one theta, in closed form
(derivation/maxwell.py); roughdisks.friction integrates over theta and closes
the balances.  Weighting: flux.
"""

import numpy
import scipy.special

MODEL = 'maxwell_flux'
CONFIG = {'name': 'maxwell_flux', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'flux', 'contact': 'rough', 'distribution': 'maxwellian', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = '93ed8d16145071f865eb3db65ebe1d67ffc4e8d54a3be9ebc1f5177508568f64'
#: the theta rules of roughdisks.friction (ModelConfig.theta_nodes, .panel_nodes)
THETA_NODES = 64
PANEL_NODES = 40


def shift(s_theta, c_theta, R):
    """c: the approach condition V_AN > 0 reads u_N > c (units v' = D = 1).

    c = 2*sqrt(2)*R*c_theta*s_theta
    """
    return 2*numpy.sqrt(2)*R*c_theta*s_theta


def moments(c):
    """The truncated Gaussian moments (H0, ..., H3), H_k = int_c^inf u^k phi(u) du.

    Operation count (after CSE): 19.
    """
    x0 = numpy.sqrt(2)
    x1 = (1/2)*x0
    x2 = c*x1
    x3 = (1/2)*scipy.special.erfc(x2)
    x4 = (1/2)*c**2
    x5 = numpy.exp(-x4)/numpy.sqrt(numpy.pi)
    x6 = x0*x5
    return (
        x3,
        x1*x5,
        x2*x5 + x3,
        x4*x6 + x6,
    )


def mean(H, s_theta, c_theta, R, epsilon, K, B):
    """Gaussian averages over the approaching pairs at one theta, mean spins (A5): norm = <V_AN>,
    dM1, dM2, dE = <(V_AN) x> (eq 19-25, 30-32) per unit mass, units v' = D = 1.

    Operation count (after CSE): 296.
    """
    H0, H1, H2, H3 = H
    x0 = R*s_theta
    x1 = numpy.sqrt(2)
    x2 = H0*x1
    x3 = c_theta*x2
    x4 = x0*x3
    x5 = (1/2)*H2
    x6 = c_theta*x5
    x7 = c_theta**2
    x8 = c_theta**3
    x9 = s_theta**2
    x10 = R**2
    x11 = 4*x10
    x12 = H0*x11
    x13 = x12*x8*x9
    x14 = 2*x1
    x15 = 4*K
    x16 = 1/(x15 + 4)
    x17 = K*x16
    x18 = s_theta**3
    x19 = s_theta**4
    x20 = x10*x19
    x21 = H0*x17
    x22 = c_theta*x21
    x23 = H1*R
    x24 = x15*x16*x23
    x25 = x10*x9
    x26 = s_theta*x5
    x27 = x18*x7
    x28 = x12*x27
    x29 = x10*x21
    x30 = c_theta*x1
    x31 = (1/4)*H3
    x32 = epsilon**2
    x33 = (3/2)*H2*x0*x30
    x34 = 6*H1*x25*x7
    x35 = R**3
    x36 = x3*x35
    x37 = s_theta**5*x36
    x38 = 32*K
    x39 = K**2
    x40 = 16*x39
    x41 = 1/(x38 + x40 + 16)
    x42 = H1*x41
    x43 = 8*x42
    x44 = 4*x18*x2*x35*x8
    x45 = K*x43
    x46 = x39*x42
    x47 = 4*x46
    x48 = B**2
    x49 = x10*x39*x43
    x50 = x10*x42
    x51 = 64*x19*x50
    x52 = x4*x41
    x53 = 16*x52
    x54 = x38*x50*x9
    x55 = K*x51
    x56 = K*x53
    x57 = 32*x46
    x58 = x20*x57
    x59 = 8*x39*x52
    x60 = x37*x41
    x61 = 128*x60
    x62 = x25*x57
    x63 = x36*x41
    x64 = 64*x18*x63
    x65 = K*x64
    x66 = K*x61
    x67 = s_theta*x63
    x68 = x40*x67
    x69 = 64*x39*x60
    x70 = x39*x64
    return {
        'norm': H1 - 2*x4,
        'dM1': 16*B*H0*K*c_theta*x10*x16*x19 + 2*B*H1*K*R*s_theta*x1*x16 + 8*H0*K*c_theta*x10*x16*x9 + 4*H1*K*R*x1*x16*x18 + 2*H1*R*epsilon*s_theta*x1*x7 + 2*H1*R*s_theta*x1*x7 - B*x1*x18*x24 - 8*B*x22*x25 - H1*x0*x14*x17 - epsilon*x13 - epsilon*x6 - x13 - 16*x20*x22 - x6,
        'dM2': 8*B*H0*K*s_theta*x10*x16*x7 + 4*B*H1*K*R*c_theta*x1*x16*x9 + 16*H0*K*x10*x16*x18*x7 + 2*H1*K*R*c_theta*x1*x16 + 2*H1*R*c_theta*epsilon*x1*x9 + 2*H1*R*c_theta*x1*x9 - B*c_theta*x14*x17*x23 - 16*B*x27*x29 - epsilon*x26 - epsilon*x28 - 8*s_theta*x29*x7 - x24*x30*x9 - x26 - x28,
        'dE': B*x40*x50 + B*x54 + B*x56 + B*x66 + B*x70 + H1*x11*x19 + (1/2)*H1 + x31 + x32*x33 + x32*x44 + x34 + x48*x59 + x48*x62 + x48*x68 + x48*x69 + x53 + x56 + x59 + x61 + x65 + x66 + x68 + x69 - 32*B*x39*x67 - B*x45 - B*x55 - B*x62 - B*x65 - x31*x32 - x32*x34 - x33 - 8*x37 - x4 - x43 - x44 - x45 - x47*x48 - x47 - x48*x49 - x48*x58 - x48*x70 - x49 - x51 - x54 - x55 - x58,
    }


def fluct(H, s_theta, c_theta, R, epsilon, K, B, w_prime):
    """As `mean`, with the spins Omega + w' N(0, 1) as well (spins='fluctuating').

    Operation count (after CSE): 312.
    """
    H0, H1, H2, H3 = H
    x0 = R*s_theta
    x1 = numpy.sqrt(2)
    x2 = H0*x1
    x3 = c_theta*x2
    x4 = x0*x3
    x5 = (1/2)*H2
    x6 = c_theta*x5
    x7 = c_theta**2
    x8 = c_theta**3
    x9 = s_theta**2
    x10 = R**2
    x11 = 4*x10
    x12 = H0*x11
    x13 = x12*x8*x9
    x14 = 2*x1
    x15 = 4*K
    x16 = 1/(x15 + 4)
    x17 = K*x16
    x18 = s_theta**3
    x19 = s_theta**4
    x20 = x10*x19
    x21 = H0*x17
    x22 = c_theta*x21
    x23 = H1*R
    x24 = x15*x16*x23
    x25 = x10*x9
    x26 = s_theta*x5
    x27 = x18*x7
    x28 = x12*x27
    x29 = x10*x21
    x30 = c_theta*x1
    x31 = (1/4)*H3
    x32 = epsilon**2
    x33 = (3/2)*H2*x0*x30
    x34 = 6*H1*x25*x7
    x35 = R**3
    x36 = x3*x35
    x37 = s_theta**5*x36
    x38 = 32*K
    x39 = K**2
    x40 = 16*x39
    x41 = 1/(x38 + x40 + 16)
    x42 = H1*x41
    x43 = 8*x42
    x44 = 4*x18*x2*x35*x8
    x45 = K*x43
    x46 = x39*x42
    x47 = 4*x46
    x48 = B**2
    x49 = x10*x39*x43
    x50 = w_prime**2
    x51 = 2*x46*x50
    x52 = x10*x42
    x53 = 64*x19*x52
    x54 = x4*x41
    x55 = 16*x54
    x56 = B*x50
    x57 = x38*x52*x9
    x58 = K*x53
    x59 = K*x55
    x60 = 32*x46
    x61 = x20*x60
    x62 = x39*x54
    x63 = 8*x62
    x64 = x37*x41
    x65 = 128*x64
    x66 = x25*x60
    x67 = x36*x41
    x68 = 64*x18*x67
    x69 = K*x68
    x70 = K*x65
    x71 = s_theta*x67
    x72 = x40*x71
    x73 = 4*x50*x62
    x74 = 64*x39*x64
    x75 = x39*x68
    return {
        'norm': H1 - 2*x4,
        'dM1': 16*B*H0*K*c_theta*x10*x16*x19 + 2*B*H1*K*R*s_theta*x1*x16 + 8*H0*K*c_theta*x10*x16*x9 + 4*H1*K*R*x1*x16*x18 + 2*H1*R*epsilon*s_theta*x1*x7 + 2*H1*R*s_theta*x1*x7 - B*x1*x18*x24 - 8*B*x22*x25 - H1*x0*x14*x17 - epsilon*x13 - epsilon*x6 - x13 - 16*x20*x22 - x6,
        'dM2': 8*B*H0*K*s_theta*x10*x16*x7 + 4*B*H1*K*R*c_theta*x1*x16*x9 + 16*H0*K*x10*x16*x18*x7 + 2*H1*K*R*c_theta*x1*x16 + 2*H1*R*c_theta*epsilon*x1*x9 + 2*H1*R*c_theta*x1*x9 - B*c_theta*x14*x17*x23 - 16*B*x27*x29 - epsilon*x26 - epsilon*x28 - 8*s_theta*x29*x7 - x24*x30*x9 - x26 - x28,
        'dE': B*x40*x52 + B*x57 + B*x59 + B*x70 + B*x75 + H1*x11*x19 + (1/2)*H1 + x31 + x32*x33 + x32*x44 + x34 + x47*x56 + x48*x63 + x48*x66 + x48*x72 + x48*x73 + x48*x74 + x55 + x59 + x63 + x65 + x69 + x70 + x72 + x73 + x74 - 32*B*x39*x71 - B*x45 - B*x58 - B*x66 - B*x69 - x31*x32 - x32*x34 - x33 - 8*x37 - x4 - x43 - x44 - x45 - x47*x48 - x47 - x48*x49 - x48*x51 - x48*x61 - x48*x75 - x49 - x51 - x53 - x56*x63 - x57 - x58 - x61,
    }


def spin(H, s_theta, c_theta, R, epsilon, K, B, w_prime):
    """norm = <V_AN>, spin = <(V_AN) (omega*_B - Omega)^2> (eq 9), units (v'/D)^2.

    Operation count (after CSE): 236.
    """
    H0, H1, H2, H3 = H
    x0 = numpy.sqrt(2)
    x1 = H0*c_theta*x0
    x2 = s_theta*x1
    x3 = R*x2
    x4 = R**2
    x5 = R**3
    x6 = x2*x5
    x7 = 8*B
    x8 = 1/(2*K + 2)
    x9 = H1*x4*x8
    x10 = 8*K
    x11 = K**2
    x12 = 1/(x10 + 4*x11 + 4)
    x13 = H1*x12
    x14 = s_theta**2
    x15 = x14*x4
    x16 = B**2
    x17 = w_prime**2
    x18 = s_theta**3
    x19 = s_theta**4
    x20 = x12*x3
    x21 = x1*x5
    x22 = 64*B
    x23 = 32*x13*x15
    x24 = B*K
    x25 = x12*x17*x3
    x26 = 4*x25
    x27 = s_theta**5
    x28 = x12*x21
    x29 = 64*x28
    x30 = x27*x29
    x31 = x12*x6
    x32 = x10*x25
    x33 = 16*x31
    return {
        'norm': H1 - 2*x3,
        'spin': 64*B*H0*K*c_theta*x0*x12*x18*x5 + 16*B*H0*R*c_theta*s_theta*x0*x12 + 16*B*H0*c_theta*s_theta*x0*x5*x8 + 128*B*H0*c_theta*x0*x12*x27*x5 + 4*B*H1*K*x12*x17 + 16*B*H1*K*x12*x4 + 32*B*H1*x12*x14*x4 + 16*B*H1*x14*x4*x8 + 16*H0*K*c_theta*s_theta*x0*x5*x8 + 64*H0*c_theta*x0*x12*x16*x18*x5 + 32*H0*c_theta*x0*x18*x5*x8 + 32*H1*K*x12*x14*x4 + 4*H1*K*x12*x17 + 4*H1*x11*x12*x17 + 8*H1*x11*x12*x4 + 2*H1*x12*x16*x17 + 32*H1*x12*x16*x19*x4 + 8*H1*x12*x16*x4 + 4*H1*x12*x16 + 2*H1*x12*x17 + 32*H1*x12*x19*x4 + 4*H1*x12 + 2*H1*x4 - 32*B*x18*x21*x8 - B*x32 - 16*H1*x15*x8 - K*x18*x29 - x10*x9 - 8*x11*x25 - x11*x33 - x13*x19*x22*x4 - x13*x7 - 8*x16*x20 - x16*x23 - x16*x26 - x16*x30 - x16*x33 - x18*x22*x28 - 8*x20 - x23*x24 - 32*x24*x31 - x26 - x30 - x32 - 4*x6 - x7*x9,
    }
