@BANNER@!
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
@CONSTANTS@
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
@GENERATED@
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
    @CALL_CONTACT@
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
      @CALL_GAUSSIAN@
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
      @CALL_AVERAGES@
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
