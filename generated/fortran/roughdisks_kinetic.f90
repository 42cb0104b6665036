! ---------------------------------------------------------------------------
! GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang fortran
! Model: kinetic (angle_nodes=48;name=kinetic;wedge_nodes=32)
! SymPy 1.14.0; derivation inputs sha256: 9c5a035d5b91544987ae2bda660123ad90cae1ee93b56371998179ff9fd12dc4
! Operation count (after CSE): contact: 8, gaussian: 72, averages: 814
! ---------------------------------------------------------------------------
! The kinetic model (Enskog's dense-gas theory of rough disks, an anisotropic Gaussian)
! and its rheology for solvers: the generated per-angle functions (derivation/kinetic.py)
! and the run time of derivation/templates/kinetic_runtime.f90.
!
! module roughdisks_kinetic: the kinetic model of roughdisks (model="kinetic", closure="gaussian",
! g0="henderson") and its rheology for solvers, in Fortran 2008 (no C; thread-safe: no state,
! no printing, no stop).  The same algorithm as the numpy run time (roughdisks.kinetic.solve:
! the same start, the damped Newton with a forward-difference Jacobian and a pseudo-inverse
! step, the same stop rules; roughdisks.rheology: the same scaling, retries and at-rest rules).
!
!   call rheology(Lxx, Lxy, Lyx, Lyy, concentration, thickness, diameter, density, epsilon, mu, B, K,
!                 fluctuation_source, sigma_xx, sigma_xy, sigma_yy, pressure, shear_viscosity,
!                 bulk_viscosity, fluctuation_velocity, status)
!     the stress of a field of rough disks (ice floes) for the velocity gradient
!     L_ij = du_i/dx_j (1/s), as roughdisks.rheology, SI units: concentration C in (0, pi/(2 sqrt 3)),
!     thickness h (m), diameter D (m), density rho (kg/m^3) > 0; epsilon in [0, 1]; Walton's law
!     mu in [0, inf] (ieee +inf: no sliding), B in [-1, 1], K in (0, 1]; fluctuation_source q >= 0
!     (W/kg).  Out: sigma_xx, sigma_xy, sigma_yy (N/m, tension positive, symmetric), pressure
!     p = n T (1 + (1 + epsilon) C chi) (N/m), shear_viscosity eta = sigma : D' / (2 D' : D') and
!     bulk_viscosity zeta = (tr(sigma)/2 + p) / tr(D) (N s/m, NaN where D' = 0 or tr(D) = 0),
!     fluctuation_velocity v' (m/s).
!   call kinetic_evaluate(epsilon, concentration, mu, B, K, T11_star, T21_star, T22_star,
!                         T11_star_total, T21_star_total, T22_star_total, v_prime, w_prime,
!                         Tr_over_Tt, mean_spin, collision_rate, status)
!     simple shear u = (gamma y, 0), outputs as roughdisks.evaluate(model="kinetic"): stresses
!     T / (rho_s d C D^2 gamma^2), v_prime = v'/(D gamma), w_prime = w'/gamma, mean_spin =
!     Omega/gamma (NaN where collisions exert no torque), Tr_over_Tt, collision_rate / gamma.
!   status (integer, intent(out)): ROUGHDISKS_OK = 0; ROUGHDISKS_BAD_INPUT = 1 (an argument NaN
!     or out of range, or epsilon = 1 with a law that loses no energy; outputs NaN);
!     ROUGHDISKS_NO_CONVERGENCE = 2 (outputs NaN); ROUGHDISKS_WEAK_AT_REST = 3 (a compression
!     below 1e-2 of the rate scale against an expansion, no root resolved: taken as at rest,
!     zero stress, as roughdisks.rheology's RuntimeWarning).
!   All reals are real(c_double) (real(8)); c_double is only the kind, nothing is bound to C.
module roughdisks_kinetic
  use, intrinsic :: iso_c_binding, only: c_double
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan, ieee_is_finite, ieee_is_nan
  implicit none
  private
  public :: rheology, kinetic_evaluate
  integer, parameter, public :: ROUGHDISKS_OK = 0, ROUGHDISKS_BAD_INPUT = 1, ROUGHDISKS_NO_CONVERGENCE = 2, &
    ROUGHDISKS_WEAK_AT_REST = 3

  ! ---- generated: output slots, monomials, nodes (derivation/native_kinetic.py) ----
  integer, parameter :: AB_a = 1, AB_b = 2, RD_NAB = 2
  integer, parameter :: G_m_n = 1, G_m_u = 2, G_S_nn = 3, G_S_nu = 4, G_S_uu = 5, G_beta_n = 6
  integer, parameter :: G_beta_u = 7, G_tau2 = 8, RD_NG = 8
  integer, parameter :: I_rate = 1, I_Qxx = 2, I_Qxy = 3, I_Qyy = 4, I_Pxx = 5, I_Pxy = 6
  integer, parameter :: I_Pyx = 7, I_Pyy = 8, I_spin = 9, I_torque = 10, I_loss = 11, RD_NI = 11
  integer, parameter :: RD_NMONOMIALS = 6, RD_DEGREE = 3, RD_ANGLE_NODES = 48, RD_WEDGE_NODES = 32
  ! the wedge moments' monomials g_n^p u_t^q (derivation/kinetic.py, MONOMIALS)
  integer, parameter :: RD_P(RD_NMONOMIALS) = [1, 1, 1, 2, 2, 3]
  integer, parameter :: RD_Q(RD_NMONOMIALS) = [0, 1, 2, 0, 1, 0]
  ! Gauss-Legendre nodes and weights on [-1, 1] (numpy.polynomial.legendre.leggauss)
  real(c_double), parameter :: RD_GL_X(RD_WEDGE_NODES) = [ &
    -0.9972638618494816d0, &
    -0.9856115115452684d0, &
    -0.9647622555875064d0, &
    -0.9349060759377397d0, &
    -0.8963211557660521d0, &
    -0.84936761373257d0, &
    -0.7944837959679424d0, &
    -0.7321821187402897d0, &
    -0.6630442669302152d0, &
    -0.5877157572407623d0, &
    -0.5068999089322294d0, &
    -0.42135127613063533d0, &
    -0.33186860228212767d0, &
    -0.23928736225213706d0, &
    -0.1444719615827965d0, &
    -0.048307665687738324d0, &
    0.048307665687738324d0, &
    0.1444719615827965d0, &
    0.23928736225213706d0, &
    0.33186860228212767d0, &
    0.42135127613063533d0, &
    0.5068999089322294d0, &
    0.5877157572407623d0, &
    0.6630442669302152d0, &
    0.7321821187402897d0, &
    0.7944837959679424d0, &
    0.84936761373257d0, &
    0.8963211557660521d0, &
    0.9349060759377397d0, &
    0.9647622555875064d0, &
    0.9856115115452684d0, &
    0.9972638618494816d0 ]
  real(c_double), parameter :: RD_GL_W(RD_WEDGE_NODES) = [ &
    0.007018610009470506d0, &
    0.016274394730905743d0, &
    0.025392065309262024d0, &
    0.034273862913021765d0, &
    0.042835898022226836d0, &
    0.05099805926237609d0, &
    0.058684093478535565d0, &
    0.06582222277636168d0, &
    0.07234579410884834d0, &
    0.07819389578707023d0, &
    0.08331192422694671d0, &
    0.08765209300440378d0, &
    0.09117387869576378d0, &
    0.09384439908080451d0, &
    0.09563872007927471d0, &
    0.09654008851472766d0, &
    0.09654008851472766d0, &
    0.09563872007927471d0, &
    0.09384439908080451d0, &
    0.09117387869576378d0, &
    0.08765209300440378d0, &
    0.08331192422694671d0, &
    0.07819389578707023d0, &
    0.07234579410884834d0, &
    0.06582222277636168d0, &
    0.058684093478535565d0, &
    0.05099805926237609d0, &
    0.042835898022226836d0, &
    0.034273862913021765d0, &
    0.025392065309262024d0, &
    0.016274394730905743d0, &
    0.007018610009470506d0 ]

  real(c_double), parameter :: PI = 3.141592653589793d0
  real(c_double), parameter :: CONVERGED = 1d-9, TOL = 1d-13, C_CLOSE = 0.9068996821171089d0
  real(c_double), parameter :: NO_COMPRESSION = 1d-12, WEAK_COMPRESSION = 1d-2, HOTTEST = 1d3
  integer, parameter :: ITERS = 60
  ! further first guesses of roughdisks.rheology (STARTS): temperature factor, W / T
  real(c_double), parameter :: START_T(9) = [1d-1, 1d-2, 1d-3, 1d-4, 1d-5, 1d-6, 1d-7, 1d-8, 1d-10]
  real(c_double), parameter :: START_W(2) = [10d0, 100d0]

  type :: problem
    real(c_double) :: epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy, nchi, source
    real(c_double) :: rho_spin  ! the pairs' spin-velocity correlation (0: the standard closure)
    logical :: torque
  end type problem

  type :: wedge  ! the polar-angle nodes of a wedge: cos, sin and the half-width
    real(c_double) :: c(RD_WEDGE_NODES), s(RD_WEDGE_NODES), half
  end type wedge

contains

  ! ---- generated: the per-angle functions, printed from derivation/kinetic.py ----
  pure subroutine rd_contact(epsilon, K, B, res)
    real(c_double), intent(in) :: epsilon, K, B
    real(c_double), intent(out) :: res(RD_NAB)
    res(AB_a) = -1.0d0/2.0d0*K*(B - 1)/(K + 1)
    res(AB_b) = (1.0d0/2.0d0)*(epsilon + 1)
  end subroutine rd_contact

  pure subroutine rd_gaussian(c_phi, s_phi, Mxx, Mxy, Myy, W, Omega, Lxx, Lxy, Lyx, Lyy, rho_spin, &
      res)
    real(c_double), intent(in) :: c_phi, s_phi, Mxx, Mxy, Myy, W, Omega, Lxx
    real(c_double), intent(in) :: Lxy, Lyx, Lyy, rho_spin
    real(c_double), intent(out) :: res(RD_NG)
    real(c_double) :: x0, x1, x2, x3, x4, x5, x6, x7
    real(c_double) :: x8, x9, x10, x11, x12, x13
    x0 = c_phi*s_phi
    x1 = c_phi**2
    x2 = s_phi**2
    x3 = 4*Mxy*x0
    x4 = 2*x1
    x5 = 2*x2
    x6 = Mxx*x4 + Myy*x5 + x3
    x7 = 2*Mxx*x0 - 2*Mxy*x1 + Mxy*x5 - 2*Myy*c_phi*s_phi
    x8 = (1.0d0/2.0d0)*W
    x9 = 4*Mxx*Myy - 4*Mxy**2
    x10 = sqrt(2.0d0)*rho_spin*sqrt(W*x9/x6)
    x11 = x10 + x8
    x12 = 1d0/(x11*x6 + x9)
    x13 = x12*((1.0d0/2.0d0)*x10 + x8)
    res(G_m_n) = -Lxx*x1 - Lxy*x0 - Lyx*x0 - Lyy*x2
    res(G_m_u) = Lxx*x0 + Lxy*x2 - Lyx*x1 - Lyy*x0 + Omega
    res(G_S_nn) = x6
    res(G_S_nu) = -x7
    res(G_S_uu) = Mxx*x5 + Myy*x4 + x11 - x3
    res(G_beta_n) = x13*x7
    res(G_beta_u) = x13*x6
    res(G_tau2) = x12*x8*x9*(1 - rho_spin**2)
  end subroutine rd_gaussian

  pure subroutine rd_averages(N_stick, N_slide, N_signed, c_phi, s_phi, m_n, m_u, beta_n, beta_u, &
      Omega, epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy, res)
    real(c_double), intent(in) :: c_phi, s_phi, m_n, m_u, beta_n, beta_u, Omega, epsilon
    real(c_double), intent(in) :: mu, K, B, Lxx, Lxy, Lyx, Lyy
    real(c_double), intent(in) :: N_stick(0:RD_NMONOMIALS - 1)
    real(c_double), intent(in) :: N_slide(0:RD_NMONOMIALS - 1)
    real(c_double), intent(in) :: N_signed(0:RD_NMONOMIALS - 1)
    real(c_double), intent(out) :: res(RD_NI)
    real(c_double) :: x0, x1, x2, x3, x4, x5, x6, x7
    real(c_double) :: x8, x9, x10, x11, x12, x13, x14, x15
    real(c_double) :: x16, x17, x18, x19, x20, x21, x22, x23
    real(c_double) :: x24, x25, x26, x27, x28, x29, x30, x31
    real(c_double) :: x32, x33, x34, x35, x36, x37, x38, x39
    real(c_double) :: x40, x41, x42, x43, x44, x45, x46, x47
    real(c_double) :: x48, x49, x50, x51, x52, x53, x54, x55
    real(c_double) :: x56, x57, x58, x59, x60, x61, x62, x63
    real(c_double) :: x64, x65, x66, x67, x68, x69, x70, x71
    real(c_double) :: x72, x73, x74, x75, x76, x77, x78, x79
    real(c_double) :: x80, x81, x82, x83, x84, x85, x86, x87
    real(c_double) :: x88, x89, x90, x91, x92, x93, x94, x95
    real(c_double) :: x96, x97, x98, x99, x100, x101, x102, x103
    real(c_double) :: x104, x105, x106, x107, x108, x109, x110, x111
    real(c_double) :: x112, x113, x114, x115, x116, x117, x118, x119
    real(c_double) :: x120, x121, x122, x123, x124, x125, x126, x127
    real(c_double) :: x128, x129, x130, x131, x132, x133, x134, x135
    real(c_double) :: x136, x137, x138, x139, x140, x141, x142, x143
    real(c_double) :: x144, x145, x146, x147, x148, x149, x150, x151
    real(c_double) :: x152, x153, x154, x155, x156, x157, x158, x159
    real(c_double) :: x160, x161, x162, x163, x164, x165
    x0 = c_phi*s_phi
    x1 = beta_u*x0
    x2 = epsilon*x0
    x3 = beta_u*x2
    x4 = -x0 + x1 - x2 + x3
    x5 = c_phi**2
    x6 = (1.0d0/2.0d0)*x5
    x7 = epsilon**2
    x8 = beta_n*x0
    x9 = epsilon*x8
    x10 = x8 + x9
    x11 = -x10 + (1.0d0/2.0d0)*x5*x7 - x6
    x12 = s_phi**2
    x13 = mu*x12
    x14 = beta_u*x13
    x15 = epsilon*x13
    x16 = epsilon*x14
    x17 = mu**2
    x18 = (1.0d0/2.0d0)*x12
    x19 = epsilon*x12
    x20 = x17*x19
    x21 = x17*x7
    x22 = beta_n*x13
    x23 = mu*x2
    x24 = -x23
    x25 = beta_n*x15
    x26 = mu*x0
    x27 = x26*x7
    x28 = Lxy*x0
    x29 = Omega*x0
    x30 = Lxx*x5
    x31 = Lxy*x2
    x32 = Omega*x2
    x33 = m_n*x8
    x34 = m_u*x1
    x35 = m_n*x9
    x36 = beta_u*m_u
    x37 = x2*x36
    x38 = -epsilon*x30 - x28 - x29 - x30 - x31 - x32 + x33 + x34 + x35 + x37
    x39 = K*x0
    x40 = -x39
    x41 = K*x1
    x42 = K*x3
    x43 = B*K
    x44 = x2*x43
    x45 = K*x12
    x46 = beta_n*x45
    x47 = B*x46
    x48 = -x46 + x47
    x49 = 1d0/(K + 1)
    x50 = x49*N_stick(4)
    x51 = Omega*x13
    x52 = Omega*x15
    x53 = m_n*x22
    x54 = m_u*x14
    x55 = m_n*x25
    x56 = m_u*x16
    x57 = Omega*x45
    x58 = beta_u*x45
    x59 = m_u*x58
    x60 = B*x57 - B*x59 + m_n*x46 - m_n*x47 - x57 + x59
    x61 = x49*N_stick(1)
    x62 = 2*K
    x63 = x12*x62
    x64 = beta_u*x12
    x65 = K**2
    x66 = x12*x65
    x67 = B*x62
    x68 = 2*x65
    x69 = x64*x68
    x70 = B**2
    x71 = B*x63 - B*x69 + x62*x64 - x63 - x64*x67 + x66*x70 - x66 + x69
    x72 = 4*K
    x73 = N_stick(2)/(x68 + x72 + 2)
    x74 = (1.0d0/2.0d0)*x0
    x75 = beta_n*x6
    x76 = beta_n*x18
    x77 = epsilon*x75
    x78 = -epsilon*x76 + x7*x74 - x74 + x75 - x76 + x77
    x79 = epsilon*x6
    x80 = mu*x79
    x81 = (1.0d0/2.0d0)*x15
    x82 = (1.0d0/2.0d0)*x13
    x83 = beta_u*x6
    x84 = epsilon*x83
    x85 = epsilon*x18
    x86 = x18 + x85
    x87 = (1.0d0/2.0d0)*mu
    x88 = (1.0d0/2.0d0)*x26
    x89 = mu*x6
    x90 = Lyx*x2
    x91 = Lyx*x39
    x92 = Lyy*x45
    x93 = K*x28
    x94 = K*x30
    x95 = 1d0/(x62 + 2)
    x96 = x95*N_stick(1)
    x97 = beta_u*x5
    x98 = K*x5
    x99 = -x98
    x100 = epsilon*x5
    x101 = K*x97
    x102 = epsilon*x97
    x103 = beta_u*x19
    x104 = x95*N_stick(4)
    x105 = (1.0d0/2.0d0)*x2
    x106 = m_n*x75
    x107 = m_u*x83
    x108 = m_n*x77
    x109 = m_u*x84
    x110 = -Lxx*x105 - Lxx*x74 - Lxy*x18 - Lxy*x85 - Lyx*x6 - Lyx*x79 - Lyy*x105 - &
        Lyy*x74 + (1.0d0/2.0d0)*Omega*epsilon*x5 - Omega*x18 + (1.0d0/ &
        2.0d0)*Omega*x5 - Omega*x85 + (1.0d0/2.0d0)*beta_n*epsilon*m_n* &
        x12 + (1.0d0/2.0d0)*beta_n*m_n*x12 + (1.0d0/2.0d0)*beta_u*epsilon &
        *m_u*x12 + (1.0d0/2.0d0)*beta_u*m_u*x12 - x106 - x107 - x108 - &
        x109
    x111 = x10 + x18*x7 - x18
    x112 = mu*x5
    x113 = beta_n*x112
    x114 = mu*x100
    x115 = beta_n*x114
    x116 = mu*x97
    x117 = mu*x102
    x118 = x100*x17
    x119 = -Lyx*x0 - Lyy*x12 - Lyy*x19 + x29 + x32 - x33 - x34 - x35 - x37 - x90
    x120 = beta_n*x98
    x121 = B*x120
    x122 = -x120 + x121
    x123 = Omega*x98
    x124 = Lyy*x39
    x125 = Lyx*x98
    x126 = B*x123
    x127 = m_n*x120
    x128 = m_u*x101
    x129 = m_n*x121
    x130 = B*x128
    x131 = x5*x62
    x132 = x5*x65
    x133 = x68*x97
    x134 = B*x131 - B*x133 - x131 + x132*x70 - x132 + x133 + x62*x97 - x67*x97
    x135 = -x6 - x79
    x136 = x2*x87 + x88
    x137 = B*x39 + x40
    x138 = x80 + x89
    x139 = -x105 - x74
    x140 = x139*N_slide(3) + x139*N_stick(3)
    x141 = x81 + x82
    x142 = -x86
    x143 = 1d0/K
    x144 = 4*beta_n
    x145 = mu*x144
    x146 = epsilon*x145
    x147 = 4*beta_u
    x148 = mu*x147
    x149 = epsilon*x148
    x150 = B*x144
    x151 = 2*x17
    x152 = 4*B
    x153 = beta_u*x152
    x154 = x143*N_signed(3)
    x155 = beta_u*x72
    x156 = 2*mu
    x157 = -1.0d0/4.0d0*x12*x7 + (1.0d0/4.0d0)*x12 - 1.0d0/4.0d0*x5*x7 + (1.0d0/ &
        4.0d0)*x5
    x158 = K*beta_n
    x159 = B*x158
    x160 = beta_u*x87
    x161 = epsilon*x160
    x162 = K*Omega
    x163 = K*x36
    x164 = Omega*x87
    x165 = beta_n*x87
    res(I_rate) = N_slide(0) + N_stick(0)
    res(I_Qxx) = x11*N_slide(5) + x11*N_stick(5) + x38*N_slide(3) + x38*N_stick(3) - x4* &
        N_slide(4) + x50*(-x4 - x40 - x41 - x42 + x44 - x48) + x61*(-B* &
        Lxx*x39 - B*Lxy*x45 + K*Lxx*c_phi*s_phi + K*Lxy*x12 - x60) + x71* &
        x73 + (x17*x18 + x18*x21 + x20)*N_slide(5) + (-x13 + x14 - x15 + &
        x16)*N_signed(4) + (x22 + x24 + x25 - x27)*N_signed(5) + (Lxx*x23 &
        + Lxx*x26 + Lxy*x13 + Lxy*x15 + x51 + x52 - x53 - x54 - x55 - x56 &
        )*N_signed(3)
    res(I_Qxy) = x104*(K*x102 - K*x103 - x100*x43 - x100 + x101 + x102 - x103 + x12 + x19 &
        *x43 + x19 + x45 - x5 - x58 - x62*x8 - x64 + x67*x8 + x97 + x99) &
        + x110*N_slide(3) + x110*N_stick(3) + x73*(2*B*K*beta_u*c_phi* &
        s_phi + 2*B*beta_u*c_phi*s_phi*x65 + 2*K*c_phi*s_phi + c_phi* &
        s_phi*x65 - x0*x65*x70 - x0*x67 - x1*x62 - x1*x68) + x78*N_slide( &
        5) + x78*N_stick(5) + x96*(-B*x91 - B*x92 + B*x93 + B*x94 - x29* &
        x62 + x29*x67 + x33*x62 - x33*x67 + x34*x62 - x34*x67 + x91 + x92 &
        - x93 - x94) + (-x17*x2 - x17*x74 - x21*x74)*N_slide(5) + (c_phi* &
        mu*s_phi - mu*x1 - mu*x3 - x24)*N_signed(4) + ((1.0d0/2.0d0)*mu* &
        x5*x7 - mu*x8 - mu*x9 - x7*x82 + x80 - x81)*N_signed(5) + ( &
        -beta_u*x18 - beta_u*x85 - x6 - x79 + x83 + x84 + x86)*N_slide(4 &
        ) + (-Lxx*x80 - Lxx*x89 + Lyx*x88 + Lyy*x81 + Lyy*x82 - Omega*x23 &
        - mu*x29 + mu*x33 + mu*x34 + mu*x35 + x23*x36 - x28*x87 - x31*x87 &
        + x87*x90)*N_signed(3)
    res(I_Qyy) = x111*N_slide(5) + x111*N_stick(5) + x119*N_slide(3) + x119*N_stick(3) + &
        x134*x73 + x4*N_slide(4) + x50*(-x0 + x1 - x122 - x2 + x3 - x39 + &
        x41 + x42 - x44) + x61*(B*x124 + B*x125 + x123 - x124 - x125 - &
        x126 - x127 - x128 + x129 + x130) + (x118 + x17*x6 + x21*x6)* &
        N_slide(5) + (-x112 - x114 + x116 + x117)*N_signed(4) + (x113 + &
        x115 + x23 + x27)*N_signed(5) + (-Lyx*x112 - Lyx*x114 - Lyy*x23 - &
        Lyy*x26 + Omega*epsilon*mu*x5 + Omega*mu*x5 - m_n*x113 - m_n*x115 &
        - m_u*x116 - m_u*x117)*N_signed(3)
    res(I_Pxx) = x135*N_slide(3) + x135*N_stick(3) + x136*N_signed(3) - x137*x96
    res(I_Pxy) = -x138*N_signed(3) + x140 + x96*(B*x98 + x99)
    res(I_Pyx) = x140 + x141*N_signed(3) + x96*(-B*x45 + K*x12)
    res(I_Pyy) = -x136*N_signed(3) + x137*x96 + x142*N_slide(3) + x142*N_stick(3)
    res(I_spin) = x143*(-x145 - x146)*N_signed(5) + x143*(-x148 - x149)*N_signed(4) + x154 &
        *(m_n*x145 + m_n*x146 + m_u*x148 + m_u*x149) + x50*(-x144 + x150 &
        ) + x61*(4*beta_n*m_n + 4*beta_u*m_u - m_n*x150 - m_u*x153) + (B* &
        x155 - x147 - x152 + x153 - x155 + 2*x70 + 2)*N_stick(2)/(x62 + &
        x65 + 1) + (4*epsilon*x17 + x151*x7 + x151)*N_slide(5)/x65
    res(I_torque) = x154*(-epsilon*x156 - x156) + x61*(2*B - 2)
    res(I_loss) = x104*(x122 + x158 - x159 + x48) + (1.0d0/4.0d0)*x143*(-epsilon*x151 - &
        x118*x62 - x17*x45 - x17*x98 - x17 - x20*x62 - x21*x45 - x21*x98 &
        - x21)*N_slide(5) + x157*N_slide(5) + x157*N_stick(5) + x96*(-B* &
        x162 + B*x163 - m_n*x158 + m_n*x159 - x123 + x126 + x127 + x128 - &
        x129 - x130 + x162 - x163 + x60) + ((1.0d0/2.0d0)*beta_n*epsilon* &
        mu + (1.0d0/2.0d0)*beta_n*mu - mu*x75 - mu*x77 - 1.0d0/2.0d0*x22 &
        - 1.0d0/2.0d0*x25)*N_signed(5) + (-mu*x83 - mu*x84 + x138 - 1.0d0 &
        /2.0d0*x14 + x141 - 1.0d0/2.0d0*x16 + x160 + x161)*N_signed(4) + &
        (-Omega*mu*x6 - Omega*x80 - epsilon*m_n*x165 + epsilon*x164 - m_n &
        *x165 - m_u*x160 - m_u*x161 + mu*x106 + mu*x107 + mu*x108 + mu* &
        x109 + x164 - 1.0d0/2.0d0*x51 - 1.0d0/2.0d0*x52 + (1.0d0/2.0d0)* &
        x53 + (1.0d0/2.0d0)*x54 + (1.0d0/2.0d0)*x55 + (1.0d0/2.0d0)*x56)* &
        N_signed(3) + (2*B*K - B*beta_u*x68 + 2*K*beta_u - K*x70 - K + 2* &
        beta_u*x65 - beta_u*x67 - x134 - x71)*N_stick(2)/(8*K + 4*x65 + 4 &
        )
  end subroutine rd_averages

  ! ---- the run time (derivation/templates/kinetic_runtime.f90; roughdisks.kinetic's algorithm) ----

  pure function nan() result(x)
    real(c_double) :: x
    x = ieee_value(x, ieee_quiet_nan)
  end function nan

  ! The polar-angle nodes of a wedge [lo, hi]: cos, sin of mid + half x_k and the half-width
  pure function wedge_nodes(lo, hi) result(w)
    real(c_double), intent(in) :: lo, hi
    type(wedge) :: w
    real(c_double) :: mid
    w%half = (hi - lo) / 2
    mid = (hi + lo) / 2
    w%c = cos(mid + w%half * RD_GL_X)
    w%s = sin(mid + w%half * RD_GL_X)
  end function wedge_nodes

  ! E[g_n^p u_t^q; the polar angle of (g_n, u_t) in the wedge] for the Gaussian g (kinetic.wedge_moments)
  pure subroutine wedge_moments(g, w, res)
    real(c_double), intent(in) :: g(RD_NG)
    type(wedge), intent(in) :: w
    real(c_double), intent(out) :: res(RD_NMONOMIALS)
    real(c_double) :: det, i_nn, i_nu, i_uu, cc, e_c, norm, ce, se, aa, bb, r, Aq
    real(c_double) :: F(0:RD_DEGREE + 1), cp(0:RD_DEGREE), sq(0:RD_DEGREE)
    integer :: node, j
    det = g(G_S_nn) * g(G_S_uu) - g(G_S_nu) * g(G_S_nu)
    i_nn = g(G_S_uu) / det
    i_nu = -g(G_S_nu) / det
    i_uu = g(G_S_nn) / det
    cc = i_nn * g(G_m_n) * g(G_m_n) + 2 * i_nu * g(G_m_n) * g(G_m_u) + i_uu * g(G_m_u) * g(G_m_u)
    e_c = exp(-cc / 2)
    norm = 2 * PI * sqrt(det)
    res = 0
    do node = 1, RD_WEDGE_NODES
      ce = w%c(node)
      se = w%s(node)
      aa = i_nn * ce * ce + 2 * i_nu * ce * se + i_uu * se * se
      bb = (i_nn * g(G_m_n) + i_nu * g(G_m_u)) * ce + (i_nu * g(G_m_n) + i_uu * g(G_m_u)) * se
      r = 1 / sqrt(aa)
      Aq = bb * r
      F(0) = sqrt(PI / 2) * erfc(-Aq / sqrt(2d0)) * exp(-max(cc - Aq * Aq, 0d0) / 2)
      F(1) = e_c + Aq * F(0)
      do j = 2, RD_DEGREE + 1
        F(j) = Aq * F(j - 1) + (j - 1) * F(j - 2)
      end do
      ce = ce * r
      se = se * r
      cp(0) = w%half * RD_GL_W(node) * r * r / norm
      sq(0) = 1
      do j = 1, RD_DEGREE
        cp(j) = cp(j - 1) * ce
        sq(j) = sq(j - 1) * se
      end do
      do j = 1, RD_NMONOMIALS
        res(j) = res(j) + cp(RD_P(j)) * sq(RD_Q(j)) * F(RD_P(j) + RD_Q(j) + 1)
      end do
    end do
  end subroutine wedge_moments

  ! I_q = int_0^pi E[(g.k)_+ q] dphi of every quantity at the state (kinetic.integrals)
  pure subroutine integrals(Mxx, Mxy, Myy, W, Omega, pb, res)
    real(c_double), intent(in) :: Mxx, Mxy, Myy, W, Omega
    type(problem), intent(in) :: pb
    real(c_double), intent(out) :: res(RD_NI)
    real(c_double) :: epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy, rho_spin, psi, phi, c_phi, s_phi
    real(c_double) :: ab(RD_NAB), g(RD_NG), q(RD_NI)
    real(c_double), dimension(RD_NMONOMIALS) :: N_stick, N_slide, N_signed, up, down
    type(wedge) :: stick, above, below
    logical :: slides
    integer :: node
    epsilon = pb%epsilon
    K = pb%K
    B = pb%B
    Lxx = pb%Lxx
    Lxy = pb%Lxy
    Lyx = pb%Lyx
    Lyy = pb%Lyy
    mu = min(pb%mu, 1d100)
    rho_spin = pb%rho_spin
    call rd_contact(epsilon, K, B, ab)
    psi = atan2(min(pb%mu, 1d300) * ab(AB_b), ab(AB_a))  ! the sticking cone
    slides = psi < PI / 2  ! else no contact slides: the sliding wedges are empty
    ! the wedges' nodes depend on the contact law alone: once for every contact angle
    stick = wedge_nodes(-psi, psi)
    above = wedge_nodes(psi, PI / 2)
    below = wedge_nodes(-PI / 2, -psi)
    res = 0
    do node = 0, RD_ANGLE_NODES - 1
      phi = PI * node / RD_ANGLE_NODES
      c_phi = cos(phi)
      s_phi = sin(phi)
      call rd_gaussian(c_phi, s_phi, Mxx, Mxy, Myy, W, Omega, Lxx, Lxy, Lyx, Lyy, rho_spin, g)
      call wedge_moments(g, stick, N_stick)
      if (.not. slides) then
        N_slide = 0
        N_signed = 0
      else
        call wedge_moments(g, above, up)
        call wedge_moments(g, below, down)
        N_slide = up + down
        N_signed = up - down
      end if
      call rd_averages(N_stick, N_slide, N_signed, c_phi, s_phi, g(G_m_n), g(G_m_u), g(G_beta_n), &
          g(G_beta_u), Omega, epsilon, mu, K, B, Lxx, Lxy, Lyx, Lyy, q)
      res = res + q
    end do
    res = res * (PI / RD_ANGLE_NODES)
  end subroutine integrals

  ! (Mxx, Mxy, Myy, W, Omega) from the unknowns z = (ln T, u, v, ln(W/T), Omega) (kinetic._state)
  pure subroutine state(z, s)
    real(c_double), intent(in) :: z(5)
    real(c_double), intent(out) :: s(5)
    real(c_double) :: T, r
    T = exp(z(1))
    r = 1 / sqrt(1 + z(2) * z(2) + z(3) * z(3))
    s(1) = T * (1 + z(2) * r)
    s(2) = T * z(3) * r
    s(3) = T * (1 - z(2) * r)
    s(4) = T * exp(z(4))
    s(5) = z(5)
  end subroutine state

  ! The five scaled balances (kinetic._residuals) and the integrals there
  pure subroutine residuals(z, pb, res, I)
    real(c_double), intent(in) :: z(5)
    type(problem), intent(in) :: pb
    real(c_double), intent(out) :: res(5), I(RD_NI)
    real(c_double) :: s(5), T, sc
    call state(z, s)
    call integrals(s(1), s(2), s(3), s(4), s(5), pb, I)
    T = exp(z(1))
    sc = pb%nchi * T**1.5d0
    res(1) = (-2 * (pb%Lxx * s(1) + pb%Lxy * s(2)) + pb%source + pb%nchi * I(I_Qxx)) / sc
    res(2) = (-2 * (pb%Lyx * s(2) + pb%Lyy * s(3)) + pb%source + pb%nchi * I(I_Qyy)) / sc
    res(3) = (-(pb%Lxx * s(2) + pb%Lxy * s(3) + s(1) * pb%Lyx + s(2) * pb%Lyy) + pb%nchi * I(I_Qxy)) / sc
    if (pb%torque) then
      res(4) = I(I_spin) / (T * sqrt(s(4)))
      res(5) = I(I_torque) / sqrt(T * s(4))
    else
      res(4) = z(4)
      res(5) = z(5) - (pb%Lyx - pb%Lxy) / 2
    end if
  end subroutine residuals

  ! x = pinv(J) b (numpy.linalg.pinv's cutoff: singular values <= 1e-15 of the largest dropped),
  ! by one-sided Jacobi rotations: J V = U S
  pure subroutine pinv_solve(J, b, x)
    real(c_double), intent(in) :: J(5, 5), b(5)
    real(c_double), intent(out) :: x(5)
    real(c_double) :: A(5, 5), V(5, 5), s2(5), al, be, ga, zeta, t, c, sn, ap(5), vp(5), smax
    integer :: sweep, p, q, col
    logical :: rotated
    A = J
    V = 0
    do p = 1, 5
      V(p, p) = 1
    end do
    do sweep = 1, 60
      rotated = .false.
      do p = 1, 4
        do q = p + 1, 5
          al = sum(A(:, p) * A(:, p))
          be = sum(A(:, q) * A(:, q))
          ga = sum(A(:, p) * A(:, q))
          if (abs(ga) <= 1d-15 * sqrt(al * be)) cycle
          rotated = .true.
          zeta = (be - al) / (2 * ga)
          t = sign(1d0, zeta) / (abs(zeta) + sqrt(1 + zeta * zeta))
          c = 1 / sqrt(1 + t * t)
          sn = c * t
          ap = A(:, p)
          vp = V(:, p)
          A(:, p) = c * ap - sn * A(:, q)
          A(:, q) = sn * ap + c * A(:, q)
          V(:, p) = c * vp - sn * V(:, q)
          V(:, q) = sn * vp + c * V(:, q)
        end do
      end do
      if (.not. rotated) exit
    end do
    do col = 1, 5
      s2(col) = sum(A(:, col) * A(:, col))
    end do
    smax = sqrt(maxval(s2))
    x = 0
    do col = 1, 5
      if (.not. (sqrt(s2(col)) > 1d-15 * smax)) cycle
      x = x + V(:, col) * (sum(A(:, col) * b) / s2(col))
    end do
  end subroutine pinv_solve

  ! Damped Newton from z (kinetic._newton at one point): z and I at the end, the residual norm
  subroutine newton(z, pb, I, norm)
    real(c_double), intent(inout) :: z(5)
    type(problem), intent(in) :: pb
    real(c_double), intent(out) :: I(RD_NI), norm
    real(c_double) :: r(5), rt(5), Itry(RD_NI), zt(5), zp(5), rp(5), Ip(RD_NI), J(5, 5), step(5), h, lam, nt
    integer :: it, col, half
    logical :: active
    call residuals(z, pb, r, I)
    norm = sqrt(sum(r * r))
    active = ieee_is_finite(norm) .and. norm > TOL
    do it = 1, ITERS
      if (.not. active) exit
      do col = 1, 5
        h = 1d-7 * max(1d0, abs(z(col)))
        zp = z
        zp(col) = zp(col) + h
        call residuals(zp, pb, rp, Ip)
        J(:, col) = (rp - r) / h
      end do
      if (.not. all(ieee_is_finite(J))) then  ! no step: the point stops, unsolved
        z = nan()
        norm = nan()
        return
      end if
      call pinv_solve(J, -r, step)
      lam = 1
      do half = 1, 30  ! halve the step until the residual falls
        zt = z + lam * step
        call residuals(zt, pb, rt, Itry)
        nt = sqrt(sum(rt * rt))
        if (nt < norm .or. .not. (lam > 1d-6)) exit
        lam = lam / 2
      end do
      z = zt
      r = rt
      I = Itry
      active = nt > TOL .and. ieee_is_finite(nt) .and. nt < norm .and. maxval(abs(lam * step)) > 1d-15
      norm = nt
    end do
  end subroutine newton

  pure function henderson(conc) result(chi)
    real(c_double), intent(in) :: conc
    real(c_double) :: chi
    chi = (1 - 7 * conc / 16) / ((1 - conc) * (1 - conc))
  end function henderson

  ! The first guess (kinetic._start)
  pure subroutine start(pb, conc, chi, z)
    type(problem), intent(in) :: pb
    real(c_double), intent(in) :: conc, chi
    real(c_double), intent(out) :: z(5)
    real(c_double) :: comp, rate2, f, loss, T, ws
    comp = max(-(pb%Lxx + pb%Lyy), 0d0)
    rate2 = (pb%Lxx - pb%Lyy)**2 + (pb%Lxy + pb%Lyx)**2 + comp**2
    f = 1 / chi + 2 * conc + (1 + 8 / PI) * conc * conc * chi
    loss = max((1 - pb%epsilon**2) + (1 - pb%B**2) * pb%K / (1 + pb%K), 1d-6)
    T = max(f * rate2 / (8 * pb%nchi**2 * loss), (pb%source / (sqrt(PI) * pb%nchi * loss))**(2d0 / 3))
    ws = 4 * (1 - pb%B) / (1 + 2 * pb%K + pb%B)
    z(1) = log(T)
    z(2) = 0
    z(3) = -0.3d0 * (pb%Lxy + pb%Lyx) / sqrt(max(rate2, 1d-300))
    z(4) = log(min(max(ws, 1d-3), 1d12))
    z(5) = (pb%Lyx - pb%Lxy) / 2
  end subroutine start

  pure function make_problem(epsilon, conc, mu, B, K, L, source) result(pb)
    real(c_double), intent(in) :: epsilon, conc, mu, B, K, L(4), source
    type(problem) :: pb
    pb = problem(epsilon, mu, K, B, L(1), L(2), L(3), L(4), 4 * conc / PI * henderson(conc), source, 0d0, &
                 mu > 0 .and. B < 1)
  end function make_problem

  ! The inputs' checks of kinetic._checked (NaN is refused here)
  pure function law_ok(epsilon, conc, mu, B, K) result(ok)
    real(c_double), intent(in) :: epsilon, conc, mu, B, K
    logical :: ok
    ok = epsilon >= 0 .and. epsilon <= 1 .and. conc > 0 .and. conc < C_CLOSE .and. mu >= 0 &
      .and. B >= -1 .and. B <= 1 .and. K > 0 .and. K <= 1
    if (ok .and. epsilon == 1) ok = .not. (mu == 0 .or. B == 1 .or. (B == -1 .and. mu > huge(mu)))
  end function law_ok

  subroutine kinetic_evaluate(epsilon, concentration, mu, B, K, T11_star, T21_star, T22_star, &
                              T11_star_total, T21_star_total, T22_star_total, v_prime, w_prime, &
                              Tr_over_Tt, mean_spin, collision_rate, status)
    real(c_double), intent(in) :: epsilon, concentration, mu, B, K
    real(c_double), intent(out) :: T11_star, T21_star, T22_star, T11_star_total, T21_star_total, &
      T22_star_total, v_prime, w_prime, Tr_over_Tt, mean_spin, collision_rate
    integer, intent(out) :: status
    real(c_double), parameter :: shear(4) = [0d0, 1d0, 0d0, 0d0]
    real(c_double) :: z(5), s(5), I(RD_NI), norm, W, v2
    type(problem) :: pb
    T11_star = nan(); T21_star = nan(); T22_star = nan()
    T11_star_total = nan(); T21_star_total = nan(); T22_star_total = nan()
    v_prime = nan(); w_prime = nan(); Tr_over_Tt = nan(); mean_spin = nan(); collision_rate = nan()
    if (.not. law_ok(epsilon, concentration, mu, B, K)) then
      status = ROUGHDISKS_BAD_INPUT
      return
    end if
    pb = make_problem(epsilon, concentration, mu, B, K, shear, 0d0)
    call start(pb, concentration, henderson(concentration), z)
    call newton(z, pb, I, norm)
    if (.not. (norm < CONVERGED)) then
      status = ROUGHDISKS_NO_CONVERGENCE
      return
    end if
    call state(z, s)
    v2 = s(1) + s(3)
    W = nan()
    if (pb%torque) W = s(4)
    T11_star = -pb%nchi * I(I_Pxx)
    T21_star = pb%nchi * I(I_Pxy)
    T22_star = -pb%nchi * I(I_Pyy)
    T11_star_total = T11_star + s(1)
    T21_star_total = T21_star - s(2)
    T22_star_total = T22_star + s(3)
    v_prime = sqrt(v2)
    w_prime = sqrt(W)
    Tr_over_Tt = K * W / (4 * v2)
    if (pb%torque) mean_spin = s(5)
    collision_rate = 2 * pb%nchi * I(I_rate)
    status = ROUGHDISKS_OK
  end subroutine kinetic_evaluate

  subroutine rheology(Lxx, Lxy, Lyx, Lyy, concentration, thickness, diameter, density, epsilon, mu, B, K, &
                      fluctuation_source, sigma_xx, sigma_xy, sigma_yy, pressure, shear_viscosity, &
                      bulk_viscosity, fluctuation_velocity, status)
    real(c_double), intent(in) :: Lxx, Lxy, Lyx, Lyy, concentration, thickness, diameter, density, epsilon, &
      mu, B, K, fluctuation_source
    real(c_double), intent(out) :: sigma_xx, sigma_xy, sigma_yy, pressure, shear_viscosity, bulk_viscosity, &
      fluctuation_velocity
    integer, intent(out) :: status
    real(c_double) :: conc, D, q, P(3), trM, chi, scale, lowest, s, L(4), first(5), z(5), st(5), I(RD_NI)
    real(c_double) :: norm, hot, ds2, areal, p_, dxy, div, dxx, dyy, dd
    integer :: tries
    logical :: good
    type(problem) :: pb
    conc = concentration
    D = diameter
    q = fluctuation_source
    P = 0
    trM = 0
    chi = 1
    status = ROUGHDISKS_OK
    sigma_xx = nan(); sigma_xy = nan(); sigma_yy = nan(); pressure = nan()
    shear_viscosity = nan(); bulk_viscosity = nan(); fluctuation_velocity = nan()
    if (.not. (ieee_is_finite(Lxx) .and. ieee_is_finite(Lxy) .and. ieee_is_finite(Lyx) .and. ieee_is_finite(Lyy) &
        .and. law_ok(epsilon, conc, mu, B, K) .and. thickness > 0 .and. ieee_is_finite(thickness) &
        .and. D > 0 .and. ieee_is_finite(D) .and. density > 0 .and. ieee_is_finite(density) &
        .and. q >= 0 .and. ieee_is_finite(q))) then
      status = ROUGHDISKS_BAD_INPUT
      return
    end if
    scale = sqrt(Lxx * Lxx + Lxy * Lxy + Lyx * Lyx + Lyy * Lyy) + (q / (D * D))**(1d0 / 3)
    lowest = (Lxx + Lyy) / 2 - hypot((Lxx - Lyy) / 2, (Lxy + Lyx) / 2)
    if (q > 0 .or. lowest < -NO_COMPRESSION * scale) then
      s = scale
      L = [Lxx, Lxy, Lyx, Lyy] / s
      pb = make_problem(epsilon, conc, mu, B, K, L, q / (D * D * (s * s * s)))
      chi = henderson(conc)
      call start(pb, conc, chi, first)
      hot = exp(first(1))
      good = .false.
      do tries = 0, 18  ! kinetic._start's guess, then each of STARTS, until a root is accepted
        z = first
        if (tries > 0) then
          z(1) = first(1) + log(START_T((tries - 1) / 2 + 1))
          z(2) = 0
          z(3) = 0
          z(4) = log(START_W(mod(tries - 1, 2) + 1))
        end if
        call newton(z, pb, I, norm)
        call state(z, st)
        good = norm < CONVERGED .and. (st(1) + st(3)) / 2 < HOTTEST * hot
        if (good) exit
      end do
      if (good) then
        ds2 = (D * s) * (D * s)
        P(1) = (st(1) - pb%nchi * I(I_Pxx)) * ds2
        P(2) = (st(2) - pb%nchi * (I(I_Pxy) + I(I_Pyx)) / 2) * ds2
        P(3) = (st(3) - pb%nchi * I(I_Pyy)) * ds2
        trM = (st(1) + st(3)) * ds2
        chi = pb%nchi * PI / (4 * conc)
      else if (lowest > -WEAK_COMPRESSION * s) then
        status = ROUGHDISKS_WEAK_AT_REST
      else
        status = ROUGHDISKS_NO_CONVERGENCE
        return
      end if
    end if
    areal = density * thickness * conc  ! kg/m^2
    sigma_xx = -areal * P(1)
    sigma_xy = -areal * P(2)
    sigma_yy = -areal * P(3)
    p_ = areal * trM / 2 * (1 + (1 + epsilon) * conc * chi)
    pressure = p_
    ! the viscosities: projections of sigma on the deviatoric and the isotropic strain rate
    dxy = (Lxy + Lyx) / 2
    div = Lxx + Lyy
    dxx = Lxx - div / 2
    dyy = Lyy - div / 2
    dd = dxx * dxx + 2 * dxy * dxy + dyy * dyy
    if (dd > 0) shear_viscosity = (sigma_xx * dxx + 2 * sigma_xy * dxy + sigma_yy * dyy) / (2 * dd)
    if (div /= 0) bulk_viscosity = ((sigma_xx + sigma_yy) / 2 + p_) / div
    fluctuation_velocity = sqrt(trM)
    if (ieee_is_nan(fluctuation_velocity)) status = ROUGHDISKS_NO_CONVERGENCE
  end subroutine rheology

end module roughdisks_kinetic
