! ---------------------------------------------------------------------------
! GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang fortran
! Model: exact (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
! SymPy 1.14.0; derivation inputs sha256: 3c53691b5951572fec59f9e67e8f5bb84e3e52bf9fde62fe13d8b1a8db1ca532
! Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 87, delta_E: 15, T21_star: 22, T22_star: 98, Tr_over_Tt: 17, dT21_star_dconcentration: 29, dT22_star_dconcentration: 102, dT21_star_depsilon: 34, dT22_star_depsilon: 181, evaluate: 231
! ---------------------------------------------------------------------------
! Constitutive relations of the 'exact' model (Shen & Hopkins, rough disks).
! All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
! concentration the area concentration C in (0, Co), Co the densest concentration
! (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
! R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
! Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
! Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
module roughdisks_exact
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private
  public :: R, v_prime, w_prime, delta_M1, delta_M2, &
    delta_E, T21_star, T22_star, Tr_over_Tt, dT21_star_dconcentration, &
    dT22_star_dconcentration, dT21_star_depsilon, dT22_star_depsilon, &
    evaluate
  ! Chebyshev series in 2 epsilon - 1 (24 terms)
  real(c_double), parameter :: SERIES_DM2_R(24) = [ &
    -0.4678979507025291d0, &
    -0.11976453407884993d0, &
    0.0009568606424983907d0, &
    -4.9528780602404036d-05, &
    -2.9031985528638324d-06, &
    1.7830985814525667d-06, &
    -4.849403113557434d-07, &
    1.1522928331492336d-07, &
    -2.6748095063811124d-08, &
    6.2939711668276345d-09, &
    -1.5218460448255213d-09, &
    3.795536531927016d-10, &
    -9.756502168442443d-11, &
    2.5776813042365515d-11, &
    -6.975827373629825d-12, &
    1.927231663389317d-12, &
    -5.419278488674892d-13, &
    1.5470863674795355d-13, &
    -4.474475356836844d-14, &
    1.3088218664184798d-14, &
    -3.866550054902497d-15, &
    1.1523241751729082d-15, &
    -3.461170046115944d-16, &
    1.0469480372683819d-16 ]
  ! Chebyshev series in 2 epsilon - 1 (23 terms)
  real(c_double), parameter :: SERIES_DM2_R_DEPS(23) = [ &
    -0.23980667427004723d0, &
    0.007595873470772771d0, &
    -0.0005552122246947359d0, &
    -5.90116692143548d-05, &
    3.9133142534112544d-05, &
    -1.2560492368533479d-05, &
    3.471170905061204d-06, &
    -9.219248959956377d-07, &
    2.447509722433501d-07, &
    -6.598585395368173d-08, &
    1.8168010237555235d-08, &
    -5.112012160660883d-09, &
    1.467649497076362d-09, &
    -4.288911198085101d-10, &
    1.272552188733553d-10, &
    -3.8244786885239856d-11, &
    1.162131906999628d-11, &
    -3.561404557720548d-12, &
    1.101131771135438d-12, &
    -3.397823007980201d-13, &
    1.064271526573934d-13, &
    -3.045829640582031d-14, &
    9.631921942869113d-15 ]

contains

  ! sum_k c(k) T_(k-1)(2 epsilon - 1), by Clenshaw's recurrence
  pure function clenshaw(c, epsilon) result(s)
    real(c_double), intent(in) :: c(:), epsilon
    real(c_double) :: s, t2, b0, b1, b2
    integer :: k
    t2 = 4.0d0 * epsilon - 2.0d0
    b1 = 0.0d0
    b2 = 0.0d0
    do k = size(c), 2, -1
      b0 = c(k) + t2 * b1 - b2
      b2 = b1
      b1 = b0
    end do
    s = c(1) + 0.5d0 * t2 * b1 - b2
  end function clenshaw

  ! R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless: R = sqrt(2)/(4*v_hat); v_hat = sqrt((-dE_2
  ! + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function R(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = (1.0d0/4.0d0)*sqrt(2.0d0)/v_hat
  end function R

  ! translational fluctuation v' / (D gamma) (eq 33): v_prime = v_hat; v_hat = sqrt((-dE_2 +
  ! dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function v_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = v_hat
  end function v_prime

  ! rotational fluctuation w' / gamma (eq 34): w_prime = sqrt(v_hat**2*w2_0 + w2_2); v_hat =
  ! sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function w_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, w2_0, w2_2, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    w2_0 = 1.0d0
    w2_2 = 0.125d0
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = sqrt(v_hat**2*w2_0 + w2_2)
  end function w_prime

  ! momentum transfer per collision dM1 / (m D gamma) (eq 23): delta_M1 = dM1_1; v_hat = sqrt((-dE_2
  ! + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function delta_M1(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dM1_1
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    res = dM1_1
  end function delta_M1

  ! momentum transfer per collision dM2 / (m D gamma) (eq 25), negative: delta_M2 = dM2_R*v_hat;
  ! v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) +
  ! sqrt(concentration))/(Co - concentration)
  elemental function delta_M2(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_R, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = dM2_R*v_hat
  end function delta_M2

  ! energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14: delta_E =
  ! dE_0*v_hat**2 + dE_2; v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function delta_E(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = dE_0*v_hat**2 + dE_2
  end function delta_E

  ! shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a): T21_star = dM1_1*inv_gap*v_hat; v_hat =
  ! sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function T21_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, x0, v_hat, inv_gap
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    x0 = sqrt(concentration)
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = dM1_1*inv_gap*v_hat
  end function T21_star

  ! normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b): T22_star = -dM2_R*inv_gap*v_hat**2; v_hat
  ! = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co
  ! - concentration)
  elemental function T22_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_R, x0, v_hat, inv_gap
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    x0 = sqrt(concentration)
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = -dM2_R*inv_gap*v_hat**2
  end function T22_star

  ! rotational over translational fluctuation energy (eq 37-38): Tr_over_Tt = w2_0/8 +
  ! w2_2/(8*v_hat**2); v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap = sqrt(concentration)*(sqrt(Co) +
  ! sqrt(concentration))/(Co - concentration)
  elemental function Tr_over_Tt(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, w2_0, w2_2, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    w2_0 = 1.0d0
    w2_2 = 0.125d0
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = (1.0d0/8.0d0)*w2_0 + (1.0d0/8.0d0)*w2_2/v_hat**2
  end function Tr_over_Tt

  ! d T21_star / d concentration
  elemental function dT21_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, x0, x1, x2, x3, x4
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    x0 = Co - concentration
    x1 = dM1_1*sqrt((-dE_2 + dM1_1)/dE_0)
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = x2 + x2*x4/x3 + x1*x3*x4/x0**2
  end function dT21_star_dconcentration

  ! d T22_star / d concentration
  elemental function dT22_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_R, x0, x1, x2, x3
    real(c_double) :: x4
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    x0 = Co - concentration
    x1 = dM2_R*(-dE_2 + dM1_1)/dE_0
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = -x2 - x2*x4/x3 - x1*x3*x4/x0**2
  end function dT22_star_dconcentration

  ! d T21_star / d epsilon
  elemental function dT21_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_0_deps, dE_2, dE_2_deps, dM1_1, dM1_1_deps, x0, x1
    real(c_double) :: x2, x3, x4, x5
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_0_deps = -0.5d0 * epsilon
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dE_2_deps = -0.0625d0 * epsilon
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM1_1_deps = 0.1061032953945969d0
    x0 = 1d0/dE_0
    x1 = sqrt(concentration)
    x2 = -dE_2 + dM1_1
    x3 = x1*sqrt(x0*x2)*(sqrt(Co) + x1)/(Co - concentration)
    x4 = (1.0d0/2.0d0)*dM1_1*x3
    x5 = x4/x2
    res = -dE_0_deps*x0*x4 - dE_2_deps*x5 + dM1_1_deps*(x3 + x5)
  end function dT21_star_depsilon

  ! d T22_star / d epsilon
  elemental function dT22_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_0_deps, dE_2, dE_2_deps, dM1_1, dM1_1_deps, dM2_R, dM2_R_deps
    real(c_double) :: x0, x1, x2, x3, x4, x5
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_0_deps = -0.5d0 * epsilon
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dE_2_deps = -0.0625d0 * epsilon
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM1_1_deps = 0.1061032953945969d0
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, epsilon)
    x0 = sqrt(concentration)
    x1 = 1d0/(Co - concentration)
    x2 = sqrt(Co) + x0
    x3 = x0*x1*x2/dE_0
    x4 = dM2_R*x3
    x5 = -dE_2 + dM1_1
    res = dE_2_deps*x4 - dM1_1_deps*x4 - dM2_R_deps*x3*x5 + dE_0_deps*dM2_R*x0*x1* &
        x2*x5/dE_0**2
  end function dT22_star_depsilon

  ! Every output at once, sharing common subexpressions.
  elemental subroutine evaluate(epsilon, concentration, Co, &
      R, v_prime, w_prime, delta_M1, &
      delta_M2, delta_E, T21_star, T22_star, &
      Tr_over_Tt, dT21_star_dconcentration, dT22_star_dconcentration, dT21_star_depsilon, &
      dT22_star_depsilon)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double), intent(out) :: R
    real(c_double), intent(out) :: v_prime
    real(c_double), intent(out) :: w_prime
    real(c_double), intent(out) :: delta_M1
    real(c_double), intent(out) :: delta_M2
    real(c_double), intent(out) :: delta_E
    real(c_double), intent(out) :: T21_star
    real(c_double), intent(out) :: T22_star
    real(c_double), intent(out) :: Tr_over_Tt
    real(c_double), intent(out) :: dT21_star_dconcentration
    real(c_double), intent(out) :: dT22_star_dconcentration
    real(c_double), intent(out) :: dT21_star_depsilon
    real(c_double), intent(out) :: dT22_star_depsilon
    real(c_double) :: dE_0, dE_0_deps, dE_2, dE_2_deps, dM1_1, dM1_1_deps, dM2_R, dM2_R_deps
    real(c_double) :: w2_0, w2_2, x0, x1, x2, x3, x4, x5
    real(c_double) :: x6, x7, x8, x9, x11, x12, x13, x14
    real(c_double) :: x15, x16, x17, x18, x19, x20, x21, v_hat
    real(c_double) :: x10, inv_gap
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_0_deps = -0.5d0 * epsilon
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dE_2_deps = -0.0625d0 * epsilon
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM1_1_deps = 0.1061032953945969d0
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, epsilon)
    w2_0 = 1.0d0
    w2_2 = 0.125d0
    x0 = 1d0/dE_0
    x1 = -dE_2 + dM1_1
    x2 = x0*x1
    x3 = sqrt(x2)
    x4 = Co - concentration
    x5 = 1d0/x4
    x6 = sqrt(concentration)
    x7 = sqrt(Co) + x6
    x8 = x6*x7
    x9 = x5*x8
    x11 = dM1_1*x3
    x12 = (1.0d0/2.0d0)*x5
    x13 = x11*x12
    x14 = x8/x4**2
    x15 = x7/x6
    x16 = dM2_R*x2
    x17 = x12*x16
    x18 = (1.0d0/2.0d0)*x11*x9
    x19 = x18/x1
    x20 = dM2_R*x9
    x21 = x0*x20
    v_hat = x3
    x10 = v_hat**2
    inv_gap = x9
    R = (1.0d0/4.0d0)*sqrt(2.0d0)/v_hat
    v_prime = v_hat
    w_prime = sqrt(w2_0*x10 + w2_2)
    delta_M1 = dM1_1
    delta_M2 = dM2_R*v_hat
    delta_E = dE_0*x10 + dE_2
    T21_star = dM1_1*inv_gap*v_hat
    T22_star = -dM2_R*inv_gap*x10
    Tr_over_Tt = (1.0d0/8.0d0)*w2_0 + (1.0d0/8.0d0)*w2_2/x10
    dT21_star_dconcentration = x11*x14 + x13*x15 + x13
    dT22_star_dconcentration = -x14*x16 - x15*x17 - x17
    dT21_star_depsilon = -dE_0_deps*x0*x18 - dE_2_deps*x19 + dM1_1_deps*(x19 + x3*x9)
    dT22_star_depsilon = dE_2_deps*x21 - dM1_1_deps*x21 - dM2_R_deps*x2*x9 + dE_0_deps*x1*x20/ &
        dE_0**2
  end subroutine evaluate

end module roughdisks_exact
