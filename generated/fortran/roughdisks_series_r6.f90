! ---------------------------------------------------------------------------
! GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang fortran
! Model: series_r6 (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=series_r6;panel_nodes=40;r_order=6;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=uniform)
! SymPy 1.14.0; derivation inputs sha256: 6470f88398f7c799fec9b34622b9b401347d3deb08133fea67b7bc58dfcd33cf
! Operation count (after CSE): R: 16, v_prime: 12, w_prime: 17, delta_M1: 2, delta_M2: 29, delta_E: 15, T21_star: 22, T22_star: 38, Tr_over_Tt: 17, dT21_star_dconcentration: 29, dT22_star_dconcentration: 45, dT21_star_depsilon: 34, dT22_star_depsilon: 74, evaluate: 152
! ---------------------------------------------------------------------------
! Constitutive relations of the 'series_r6' model (Shen & Hopkins, rough disks).
! All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
! concentration the area concentration C in (0, Co), Co the densest concentration
! (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
! R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
! Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
! Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
module roughdisks_series_r6
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private
  public :: R, v_prime, w_prime, delta_M1, delta_M2, &
    delta_E, T21_star, T22_star, Tr_over_Tt, dT21_star_dconcentration, &
    dT22_star_dconcentration, dT21_star_depsilon, dT22_star_depsilon, &
    evaluate

contains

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

  ! momentum transfer per collision dM2 / (m D gamma) (eq 25), negative: delta_M2 = dM2_0*v_hat +
  ! dM2_2/v_hat + dM2_4/v_hat**3 + dM2_6/v_hat**5; v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function delta_M2(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_0, dM2_2, dM2_4, dM2_6, v_hat
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_0 = -0.28657958412537815d0 * epsilon - 0.28657958412537815d0
    dM2_2 = -0.009552652804179272d0 * epsilon - 0.011144761604875816d0
    dM2_4 = -7.581470479507358d-05 * epsilon - 8.845048892758585d-05
    dM2_6 = -2.3857774236211966d-06 * epsilon - 2.7834069942247293d-06
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    res = dM2_0*v_hat + dM2_2/v_hat + dM2_4/v_hat**3 + dM2_6/v_hat**5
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

  ! normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b): T22_star = inv_gap*(-dM2_0*v_hat**2 -
  ! dM2_2 - dM2_4/v_hat**2 - dM2_6/v_hat**4); v_hat = sqrt((-dE_2 + dM1_1)/dE_0); inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function T22_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_0, dM2_2, dM2_4, dM2_6, x0
    real(c_double) :: v_hat, x1, inv_gap
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_0 = -0.28657958412537815d0 * epsilon - 0.28657958412537815d0
    dM2_2 = -0.009552652804179272d0 * epsilon - 0.011144761604875816d0
    dM2_4 = -7.581470479507358d-05 * epsilon - 8.845048892758585d-05
    dM2_6 = -2.3857774236211966d-06 * epsilon - 2.7834069942247293d-06
    x0 = sqrt(concentration)
    v_hat = sqrt((-dE_2 + dM1_1)/dE_0)
    x1 = v_hat**2
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = inv_gap*(-dM2_0*x1 - dM2_2 - dM2_4/x1 - dM2_6/v_hat**4)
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
    real(c_double) :: dE_0, dE_2, dM1_1, dM2_0, dM2_2, dM2_4, dM2_6, x0
    real(c_double) :: x1, x2, x3, x4, x5
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM2_0 = -0.28657958412537815d0 * epsilon - 0.28657958412537815d0
    dM2_2 = -0.009552652804179272d0 * epsilon - 0.011144761604875816d0
    dM2_4 = -7.581470479507358d-05 * epsilon - 8.845048892758585d-05
    dM2_6 = -2.3857774236211966d-06 * epsilon - 2.7834069942247293d-06
    x0 = Co - concentration
    x1 = -dE_2 + dM1_1
    x2 = -dE_0**2*dM2_6/x1**2 - dE_0*dM2_4/x1 - dM2_2 - dM2_0*x1/dE_0
    x3 = (1.0d0/2.0d0)*x2/x0
    x4 = sqrt(concentration)
    x5 = sqrt(Co) + x4
    res = x3 + x3*x5/x4 + x2*x4*x5/x0**2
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
    real(c_double) :: dE_0, dE_0_deps, dE_2, dE_2_deps, dM1_1, dM1_1_deps, dM2_0, dM2_0_deps
    real(c_double) :: dM2_2_deps, dM2_4, dM2_4_deps, dM2_6, dM2_6_deps, x0, x1, x2
    real(c_double) :: x3, x4, x5, x6, x7, x8, x9, x10
    real(c_double) :: x11
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_0_deps = -0.5d0 * epsilon
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dE_2_deps = -0.0625d0 * epsilon
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM1_1_deps = 0.1061032953945969d0
    dM2_0 = -0.28657958412537815d0 * epsilon - 0.28657958412537815d0
    dM2_0_deps = -0.28657958412537815d0
    dM2_2_deps = -0.009552652804179272d0
    dM2_4 = -7.581470479507358d-05 * epsilon - 8.845048892758585d-05
    dM2_4_deps = -7.581470479507358d-05
    dM2_6 = -2.3857774236211966d-06 * epsilon - 2.7834069942247293d-06
    dM2_6_deps = -2.3857774236211966d-06
    x0 = sqrt(concentration)
    x1 = 1d0/(Co - concentration)
    x2 = sqrt(Co) + x0
    x3 = x0*x1*x2
    x4 = 1d0/dE_0
    x5 = -dE_2 + dM1_1
    x6 = 1d0/x5
    x7 = x5**(-2)
    x8 = dE_0**2
    x9 = dE_0*x7
    x10 = 2*dM2_6
    x11 = -dM2_0*x4 + dM2_4*x9 + x10*x8/x5**3
    res = -dE_0*dM2_4_deps*x3*x6 + dE_0_deps*x0*x1*x2*(dM2_0*x5/x8 - dM2_4*x6 - &
        x10*x9) - dE_2_deps*x0*x1*x11*x2 + dM1_1_deps*x0*x1*x11*x2 - &
        dM2_0_deps*x3*x4*x5 - dM2_2_deps*x3 - dM2_6_deps*x3*x7*x8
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
    real(c_double) :: dE_0, dE_0_deps, dE_2, dE_2_deps, dM1_1, dM1_1_deps, dM2_0, dM2_0_deps
    real(c_double) :: dM2_2, dM2_2_deps, dM2_4, dM2_4_deps, dM2_6, dM2_6_deps, w2_0, w2_2
    real(c_double) :: x0, x1, x2, x3, x4, x5, x6, x7
    real(c_double) :: x8, x9, x13, x14, x15, x16, x17, x18
    real(c_double) :: x19, x20, x21, x22, x23, x24, x25, x26
    real(c_double) :: x27, v_hat, x10, x11, x12, inv_gap
    dE_0 = (-0.25d0 * epsilon) * epsilon + 0.3888888888888889d0
    dE_0_deps = -0.5d0 * epsilon
    dE_2 = (-0.03125d0 * epsilon) * epsilon + 0.04861111111111111d0
    dE_2_deps = -0.0625d0 * epsilon
    dM1_1 = 0.1061032953945969d0 * epsilon + 0.12378717796036304d0
    dM1_1_deps = 0.1061032953945969d0
    dM2_0 = -0.28657958412537815d0 * epsilon - 0.28657958412537815d0
    dM2_0_deps = -0.28657958412537815d0
    dM2_2 = -0.009552652804179272d0 * epsilon - 0.011144761604875816d0
    dM2_2_deps = -0.009552652804179272d0
    dM2_4 = -7.581470479507358d-05 * epsilon - 8.845048892758585d-05
    dM2_4_deps = -7.581470479507358d-05
    dM2_6 = -2.3857774236211966d-06 * epsilon - 2.7834069942247293d-06
    dM2_6_deps = -2.3857774236211966d-06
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
    x13 = (1.0d0/2.0d0)*x5
    x14 = dM1_1*x3
    x15 = x13*x14
    x16 = x8/x4**2
    x17 = x7/x6
    x18 = 1d0/x1
    x19 = dM2_4*x18
    x20 = dE_0**2
    x21 = x1**(-2)
    x22 = dM2_6*x21
    x23 = -dE_0*x19 - dM2_0*x2 - dM2_2 - x20*x22
    x24 = x13*x23
    x25 = (1.0d0/2.0d0)*x14
    x26 = x18*x9
    x27 = dE_0*dM2_4*x21 - dM2_0*x0 + 2*dM2_6*x20/x1**3
    v_hat = x3
    x10 = 1d0/v_hat
    x11 = v_hat**2
    x12 = 1d0/x11
    inv_gap = x9
    R = (1.0d0/4.0d0)*sqrt(2.0d0)*x10
    v_prime = v_hat
    w_prime = sqrt(w2_0*x11 + w2_2)
    delta_M1 = dM1_1
    delta_M2 = dM2_0*v_hat + dM2_2*x10 + dM2_4/v_hat**3 + dM2_6/v_hat**5
    delta_E = dE_0*x11 + dE_2
    T21_star = dM1_1*inv_gap*v_hat
    T22_star = inv_gap*(-dM2_0*x11 - dM2_2 - dM2_4*x12 - dM2_6/v_hat**4)
    Tr_over_Tt = (1.0d0/8.0d0)*w2_0 + (1.0d0/8.0d0)*w2_2*x12
    dT21_star_dconcentration = x14*x16 + x15*x17 + x15
    dT22_star_dconcentration = x16*x23 + x17*x24 + x24
    dT21_star_depsilon = -dE_0_deps*x0*x25*x9 - dE_2_deps*x18*x25*x9 + dM1_1_deps*(x25*x26 + x3* &
        x9)
    dT22_star_depsilon = -dE_0*dM2_4_deps*x26 + dE_0_deps*x5*x6*x7*(-2*dE_0*x22 + dM2_0*x1/x20 - &
        x19) - dE_2_deps*x27*x5*x6*x7 + dM1_1_deps*x27*x5*x6*x7 - &
        dM2_0_deps*x2*x9 - dM2_2_deps*x9 - dM2_6_deps*x20*x21*x9
  end subroutine evaluate

end module roughdisks_series_r6
