# ---------------------------------------------------------------------------
# GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive
# Model: maxwell_walton_flux (B=0;K=1/2;asin=exact;averages=derived;contact=walton;distribution=maxwellian;maclaurin_terms=4;name=maxwell_walton_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
# SymPy 1.14.0; derivation inputs sha256: de299b198a0c18ee13e66bc392a2d294149a661f9d94f857e72770be1fb3bf00
# ---------------------------------------------------------------------------
"""Maxwellian fluctuations with Walton's contact law (friction mu, roughness B, inertia K).

The collision averages at one theta as linear combinations of the moments of
the Gaussian (V_AN, g) over the sticking and sliding wedges, the spin
fluctuations averaged out in closed form (derivation/maxwell_walton.py);
roughdisks.friction computes the wedge moments, integrates over theta and
closes the balances.  Weighting: flux.
"""

import numpy

MODEL = 'maxwell_walton_flux'
CONFIG = {'name': 'maxwell_walton_flux', 'asin': 'exact', 'trig': 'exact', 'maclaurin_terms': '4', 'r_order': 'None', 'K': '1/2', 'B': '0', 'averages': 'derived', 'weighting': 'flux', 'contact': 'walton', 'distribution': 'maxwellian', 'theta_nodes': '64', 'panel_nodes': '40', 'wedge_nodes': '32'}
SYMPY_VERSION = '1.14.0'
INPUTS_SHA256 = 'de299b198a0c18ee13e66bc392a2d294149a661f9d94f857e72770be1fb3bf00'
MONOMIALS = ((0, 0), (0, 1), (0, 2), (0, 3), (1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (3, 0))
#: Gauss-Legendre nodes on each wedge (ModelConfig.wedge_nodes)
WEDGE_NODES = 32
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


def apex(s_theta, c_theta, R):
    """(x0, y0): V_AN = c - x0 and g = G - y0, (c, G) the centred Gaussian relative
    velocity and slip (units sqrt(2) v' = D = 1, mean spins).

    x0 = 2*R*c_theta*s_theta
    y0 = -2*R*s_theta**2 + R
    """
    return 2*R*c_theta*s_theta, R - 2*R*s_theta**2


def scales(w_prime):
    """(sigma_V, sigma_g): the standard deviations of V_AN and of g (w = w' D / (sqrt(2) v');
    w = 0 for the mean spins).

    sigma_V = sqrt(2)/2
    sigma_g = sqrt(w_prime**2/2 + 1/2)
    """
    return (1/2)*numpy.sqrt(2) + 0 * w_prime, numpy.sqrt((1/2)*w_prime**2 + 1/2)


def mean(N_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B):
    """The averages over the approaching pairs at one theta, mean spins (A5):
    norm = <V_AN>, dM1, dM2, dE = <(V_AN) x> (eq 19-25, 30-32), per unit mass,
    units sqrt(2) v' = D = 1.  N_stick: E[V_AN^p g^q] over the sticking wedge;
    N_slide, N_signed: over the sliding wedges, unsigned and times their slip sign.

    Operation count (after CSE): 87.
    """
    N00_stick, N01_stick, N02_stick, N03_stick, N10_stick, N11_stick, N12_stick, N20_stick, N21_stick, N30_stick = N_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = (1/2)*c_theta
    x1 = epsilon*x0
    x2 = -x0 - x1
    x3 = (1/2)*s_theta
    x4 = mu*x3
    x5 = 2*K
    x6 = N11_stick/(x5 + 2)
    x7 = -epsilon*x3 - x3
    x8 = K*c_theta
    x9 = (1/4)*epsilon**2
    x10 = x9 - 1/4
    x11 = (1/2)*mu
    x12 = R*x11
    x13 = mu**2
    x14 = K**2
    return {
        'norm': N10_slide + N10_stick,
        'dM1': N20_signed*(epsilon*x4 + x4) + N20_slide*x2 + N20_stick*x2 + x6*(K*s_theta - B*K*s_theta),
        'dM2': N20_signed*(-mu*x0 - mu*x1) + N20_slide*x7 + N20_stick*x7 + x6*(B*x8 - x8),
        'dE': N12_stick*(2*K + x14 - B**2*x14 - B*x5)/(8*K + 4*x14 + 4) + N20_signed*(epsilon*x12 + x12) + N21_signed*(epsilon*x11 + x11) + N30_slide*(-1/2*epsilon*x13 - x10 - x13*x9 - 1/4*x13) + x6*(K*R - B*K*R) - N30_stick*x10,
    }


def fluct(N_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime):
    """As `mean`, with Gaussian spin fluctuations of variance w^2 (w = w' D / (sqrt(2) v')),
    averaged given V_AN and g (the closure choice spins='fluctuating').

    Operation count (after CSE): 125.
    """
    N00_stick, N01_stick, N02_stick, N03_stick, N10_stick, N11_stick, N12_stick, N20_stick, N21_stick, N30_stick = N_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = (1/2)*c_theta
    x1 = -epsilon*x0 - x0
    x2 = (1/2)*s_theta
    x3 = epsilon*mu
    x4 = 2*K
    x5 = x4 + 2
    x6 = N11_stick/x5
    x7 = -epsilon*x2 - x2
    x8 = K*c_theta
    x9 = (1/4)*epsilon**2
    x10 = x9 - 1/4
    x11 = w_prime**2
    x12 = 2*x11
    x13 = 1/(x12 + 2)
    x14 = mu**2
    x15 = R*mu
    x16 = epsilon*x15
    x17 = s_theta**2
    x18 = x12*x17
    x19 = x11*x4
    x20 = 8*K
    x21 = K**2
    x22 = 4*x21
    x23 = B**2*x21
    return {
        'norm': N10_slide + N10_stick,
        'dM1': N20_signed*(mu*x2 + x2*x3) + N20_slide*x1 + N20_stick*x1 + x6*(K*s_theta - B*K*s_theta),
        'dM2': N20_signed*(-mu*x0 - x0*x3) + N20_slide*x7 + N20_stick*x7 + x6*(B*x8 - x8),
        'dE': N11_stick*(2*K*R*x11*x17 + K*R - B*K*R - B*R*x17*x19)/(x12 + x19 + x5) + N12_stick*(2*B*x11*x21 + 2*K + x21 - B*x4 - x11*x21 - x11*x23 - x23)/(x11*x20 + x11*x22 + 4*x11 + x20 + x22 + 4) + N20_signed*x13*(x15*x18 + x15 + x16*x18 + x16) + N21_signed*x13*(mu + x3) + N30_slide*(-1/2*epsilon*x14 - x10 - x14*x9 - 1/4*x14) - N30_stick*x10,
    }


def spin(N_stick, N_slide, N_signed, s_theta, c_theta, R, epsilon, mu, K, B, w_prime):
    """As `fluct`: norm = <V_AN>, spin = <(V_AN) (omega*_B - Omega)^2> (eq 9),
    units (sqrt(2) v'/D)^2.

    Operation count (after CSE): 137.
    """
    N00_stick, N01_stick, N02_stick, N03_stick, N10_stick, N11_stick, N12_stick, N20_stick, N21_stick, N30_stick = N_stick
    N00_slide, N01_slide, N02_slide, N03_slide, N10_slide, N11_slide, N12_slide, N20_slide, N21_slide, N30_slide = N_slide
    N00_signed, N01_signed, N02_signed, N03_signed, N10_signed, N11_signed, N12_signed, N20_signed, N21_signed, N30_signed = N_signed
    x0 = w_prime**4
    x1 = w_prime**2
    x2 = 2*x1
    x3 = x0 + x2 + 1
    x4 = 1/(x3)
    x5 = K**2
    x6 = mu**2
    x7 = 1/(K*x1 + K)
    x8 = mu*x2
    x9 = s_theta**2
    x10 = x0*x9
    x11 = 4*R
    x12 = x10*x11
    x13 = R*x2
    x14 = mu*x13
    x15 = 4*x1
    x16 = R*x15*x9
    x17 = mu*x16
    x18 = 2*x0
    x19 = R**2
    x20 = 8*x19
    x21 = (s_theta**4*x0*x20 + w_prime**6 + 3*x0 + x18*x19 + x2 - x10*x20)/(x15 + x18 + 2)
    x22 = K*x0
    x23 = K*x2
    x24 = x0*x5
    x25 = K*x18
    x26 = B**2
    return {
        'norm': N10_slide + N10_stick,
        'spin': N10_slide*x21 + N10_stick*x21 + N11_slide*x4*(2*R*x0 - x12) + N11_stick*(2*B*R*x0 + 2*B*R*x1 + 2*K*R*x0 + 4*R*x1*x9 - B*x12 - B*x16 - x11*x22*x9 - x13)/(K + x22 + x23 + x3) + N12_slide*x0*x4 + N12_stick*(B*x23 + B*x25 + x0*x26 + x2*x26 + x24 + x26 + 1 - B*x2 - 2*B - x23)/(K*x15 + 2*K + x2*x5 + x24 + x25 + x3 + x5) + N20_signed*x7*(epsilon*x17 + x17 - epsilon*x14 - x14) + N21_signed*x7*(-epsilon*x8 - x8) + N30_slide*(epsilon**2*x6 + 2*epsilon*x6 + x6)/x5,
    }
