# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: maxwell (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=maxwellian;maclaurin_terms=4;name=maxwell;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
# SymPy 1.14.0; derivation inputs sha256: f7f3a45a0fd359dd443abf9e62889417094ba86ebd83d6ff99e944b146251491
# ---------------------------------------------------------------------------
"""Maxwellian fluctuations in the collision averages (report's contact law, K and B at run time).

The Gaussian averages over the approaching pairs at one theta, in closed form
(derivation/maxwell.py); roughdisks.friction integrates over theta and closes
the balances.  Weighting: uniform.
"""

import numpy
import scipy.special

MODEL = 'maxwell'
CONFIG = {'name': 'maxwell', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'uniform', 'contact': 'rough', 'distribution': 'maxwellian', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = 'f7f3a45a0fd359dd443abf9e62889417094ba86ebd83d6ff99e944b146251491'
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
    """Gaussian averages over the approaching pairs at one theta, mean spins (A5): norm = <1>,
    dM1, dM2, dE = <(1) x> (eq 19-25, 30-32) per unit mass, units v' = D = 1.

    Operation count (after CSE): 163.
    """
    H0, H1, H2, H3 = H
    x0 = (1/2)*H1
    x1 = c_theta*x0
    x2 = numpy.sqrt(2)
    x3 = c_theta**2
    x4 = R*x2
    x5 = s_theta*x4
    x6 = 4*K
    x7 = 1/(x6 + 4)
    x8 = 2*K*x7
    x9 = s_theta**3
    x10 = H0*x4
    x11 = x6*x7
    x12 = s_theta*x0
    x13 = s_theta**2
    x14 = c_theta*x10
    x15 = x13*x14
    x16 = x14*x8
    x17 = x11*x15
    x18 = epsilon**2
    x19 = R**2
    x20 = s_theta**4
    x21 = 32*K
    x22 = K**2
    x23 = 1/(x21 + 16*x22 + 16)
    x24 = H0*x23
    x25 = 8*x24
    x26 = x13*x19
    x27 = K*x25
    x28 = x22*x24
    x29 = 4*x28
    x30 = B**2
    x31 = x19*x22*x25
    x32 = x19*x20
    x33 = 64*x24*x32
    x34 = K*x33
    x35 = 32*x28
    x36 = x32*x35
    return {
        'norm': H0,
        'dM1': 2*B*H0*K*R*s_theta*x2*x7 + 4*H0*K*R*x2*x7*x9 + H0*R*epsilon*s_theta*x2*x3 + H0*R*s_theta*x2*x3 - B*x10*x11*x9 - H0*x5*x8 - epsilon*x1 - x1,
        'dM2': B*x17 + epsilon*x15 + x15 + x16 - B*x16 - epsilon*x12 - x12 - x17,
        'dE': 32*B*H0*K*x13*x19*x23 + 16*B*H0*x19*x22*x23 + 32*H0*x13*x19*x22*x23*x30 + 2*H0*x13*x19*x3 + 4*H0*x19*x20 + (1/2)*H0 + H1*R*c_theta*s_theta*x18*x2 + (1/4)*H2 - B*x26*x35 - B*x27 - B*x34 - 2*H0*x18*x26*x3 - H1*c_theta*x5 - (1/4)*H2*x18 - x21*x24*x26 - x25 - x27 - x29*x30 - x29 - x30*x31 - x30*x36 - x31 - x33 - x34 - x36,
    }


def fluct(H, s_theta, c_theta, R, epsilon, K, B, w_prime):
    """As `mean`, with the spins Omega + w' N(0, 1) as well (spins='fluctuating').

    Operation count (after CSE): 175.
    """
    H0, H1, H2, H3 = H
    x0 = (1/2)*H1
    x1 = c_theta*x0
    x2 = numpy.sqrt(2)
    x3 = c_theta**2
    x4 = R*x2
    x5 = s_theta*x4
    x6 = 4*K
    x7 = 1/(x6 + 4)
    x8 = 2*K*x7
    x9 = s_theta**3
    x10 = H0*x4
    x11 = x6*x7
    x12 = s_theta*x0
    x13 = s_theta**2
    x14 = c_theta*x10
    x15 = x13*x14
    x16 = x14*x8
    x17 = x11*x15
    x18 = epsilon**2
    x19 = R**2
    x20 = s_theta**4
    x21 = 32*K
    x22 = K**2
    x23 = 1/(x21 + 16*x22 + 16)
    x24 = H0*x23
    x25 = 8*x24
    x26 = x13*x19
    x27 = K*x25
    x28 = x22*x24
    x29 = 4*x28
    x30 = B**2
    x31 = x19*x22*x25
    x32 = w_prime**2
    x33 = 2*x28*x32
    x34 = x19*x20
    x35 = 64*x24*x34
    x36 = K*x35
    x37 = 32*x28
    x38 = x34*x37
    return {
        'norm': H0,
        'dM1': 2*B*H0*K*R*s_theta*x2*x7 + 4*H0*K*R*x2*x7*x9 + H0*R*epsilon*s_theta*x2*x3 + H0*R*s_theta*x2*x3 - B*x10*x11*x9 - H0*x5*x8 - epsilon*x1 - x1,
        'dM2': B*x17 + epsilon*x15 + x15 + x16 - B*x16 - epsilon*x12 - x12 - x17,
        'dE': 32*B*H0*K*x13*x19*x23 + 16*B*H0*x19*x22*x23 + 4*B*H0*x22*x23*x32 + 32*H0*x13*x19*x22*x23*x30 + 2*H0*x13*x19*x3 + 4*H0*x19*x20 + (1/2)*H0 + H1*R*c_theta*s_theta*x18*x2 + (1/4)*H2 - B*x26*x37 - B*x27 - B*x36 - 2*H0*x18*x26*x3 - H1*c_theta*x5 - (1/4)*H2*x18 - x21*x24*x26 - x25 - x27 - x29*x30 - x29 - x30*x31 - x30*x33 - x30*x38 - x31 - x33 - x35 - x36 - x38,
    }


def spin(H, s_theta, c_theta, R, epsilon, K, B, w_prime):
    """norm = <1>, spin = <(1) (omega*_B - Omega)^2> (eq 9), units (v'/D)^2.

    Operation count (after CSE): 76.
    """
    H0, H1, H2, H3 = H
    x0 = R**2
    x1 = 2*H0
    x2 = 8*B
    x3 = H0/(2*K + 2)
    x4 = x0*x3
    x5 = 8*K
    x6 = K**2
    x7 = 4*x6
    x8 = 1/(x5 + x7 + 4)
    x9 = H0*x8
    x10 = 4*x9
    x11 = s_theta**2*x0
    x12 = 16*x11*x3
    x13 = B**2
    x14 = w_prime**2
    x15 = x1*x14*x8
    x16 = K*x10*x14
    x17 = x0*x9
    x18 = B*K
    x19 = 8*x17
    x20 = s_theta**4*x17
    x21 = 32*x20
    x22 = 32*x11*x9
    return {
        'norm': H0,
        'spin': B*x12 + B*x16 + B*x22 + K*x22 + x0*x1 + x10*x13 + x10 + x13*x15 + x13*x19 + x13*x21 + x14*x7*x9 + x15 + x16 + 16*x17*x18 + x19*x6 + x21 - 64*B*x20 - x12 - x13*x22 - x18*x22 - x2*x4 - x2*x9 - x4*x5,
    }
