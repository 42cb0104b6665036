! ---------------------------------------------------------------------------
! GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang fortran
! Model: printed (B=0;K=1/2;asin=linear;averages=printed;contact=rough;distribution=constant;maclaurin_terms=4;name=printed;panel_nodes=40;r_order=2;theta_nodes=64;trig=maclaurin;wedge_nodes=32;weighting=uniform)
! SymPy 1.14.0; derivation inputs sha256: ecd502b7878590678afd08454371a778ba97d23ec0547dea10f0261d1259d1ba
! Operation count (after CSE): R: 14, v_prime: 10, w_prime: 10, delta_M1: 2, delta_M2: 15, delta_E: 19, T21_star: 22, T22_star: 19, Tr_over_Tt: 9, dT21_star_dconcentration: 29, dT22_star_dconcentration: 26, dT21_star_depsilon: 34, dT22_star_depsilon: 29, evaluate: 114
! ---------------------------------------------------------------------------
! Constitutive relations of the 'printed' model (Shen & Hopkins, rough disks).
! All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
! concentration the area concentration C in (0, Co), Co the densest concentration
! (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
! R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
! Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
! Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
module roughdisks_printed
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private
  public :: R, v_prime, w_prime, delta_M1, delta_M2, &
    delta_E, T21_star, T22_star, Tr_over_Tt, dT21_star_dconcentration, &
    dT22_star_dconcentration, dT21_star_depsilon, dT22_star_depsilon, &
    evaluate

contains

  ! R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless: R = sqrt(2)/(4*v_hat); v_hat =
  ! sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function R(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: v2_den, v2_num, v_hat
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v_hat = sqrt(v2_num/v2_den)
    res = (1.0d0/4.0d0)*sqrt(2.0d0)/v_hat
  end function R

  ! translational fluctuation v' / (D gamma) (eq 33): v_prime = v_hat; v_hat = sqrt(v2_num/v2_den);
  ! inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function v_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: v2_den, v2_num, v_hat
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v_hat = sqrt(v2_num/v2_den)
    res = v_hat
  end function v_prime

  ! rotational fluctuation w' / gamma (eq 34): w_prime = sqrt(w2_num/w2_den); v_hat =
  ! sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function w_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: w2_den, w2_num
    w2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    w2_num = (-0.0038d0 * epsilon + 0.109d0) * epsilon + 0.128d0
    res = sqrt(w2_num/w2_den)
  end function w_prime

  ! momentum transfer per collision dM1 / (m D gamma) (eq 23): delta_M1 = dM1_1; v_hat =
  ! sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function delta_M1(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dM1_1
    dM1_1 = 0.106d0 * epsilon + 0.124d0
    res = dM1_1
  end function delta_M1

  ! momentum transfer per collision dM2 / (m D gamma) (eq 25), negative: delta_M2 = dM2_0*v_hat +
  ! dM2_2/v_hat; v_hat = sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) +
  ! sqrt(concentration))/(Co - concentration)
  elemental function delta_M2(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dM2_0, dM2_2, v2_den, v2_num, v_hat
    dM2_0 = -0.287d0 * epsilon - 0.287d0
    dM2_2 = -0.012d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v_hat = sqrt(v2_num/v2_den)
    res = dM2_0*v_hat + dM2_2/v_hat
  end function delta_M2

  ! energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14: delta_E =
  ! dE_0*v_hat**2 + dE_2; v_hat = sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) +
  ! sqrt(concentration))/(Co - concentration)
  elemental function delta_E(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_0, dE_2, v2_den, v2_num, v_hat
    dE_0 = (-0.244d0 * epsilon) * epsilon + 0.386d0
    dE_2 = (-0.0261d0 * epsilon) * epsilon + 0.0464d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v_hat = sqrt(v2_num/v2_den)
    res = dE_0*v_hat**2 + dE_2
  end function delta_E

  ! shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a): T21_star = dM1_1*inv_gap*v_hat; v_hat =
  ! sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function T21_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_1, v2_den, v2_num, x0, v_hat, inv_gap
    dM1_1 = 0.106d0 * epsilon + 0.124d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    x0 = sqrt(concentration)
    v_hat = sqrt(v2_num/v2_den)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = dM1_1*inv_gap*v_hat
  end function T21_star

  ! normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b): T22_star = T22_num*inv_gap/T22_den; v_hat
  ! = sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function T22_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: T22_den, T22_num, x0, inv_gap
    T22_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    T22_num = ((0.0075d0 * epsilon + 0.035d0) * epsilon + 0.053d0) * epsilon + 0.027d0
    x0 = sqrt(concentration)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = T22_num*inv_gap/T22_den
  end function T22_star

  ! rotational over translational fluctuation energy (eq 37-38): Tr_over_Tt = Tr_0 + Tr_num/Tr_den;
  ! v_hat = sqrt(v2_num/v2_den); inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co
  ! - concentration)
  elemental function Tr_over_Tt(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: Tr_0, Tr_den, Tr_num
    Tr_0 = 0.128d0
    Tr_den = (0.3d0 * epsilon + 1.1d0) * epsilon + 0.8d0
    Tr_num = (-0.04d0 * epsilon) * epsilon + 0.06d0
    res = Tr_0 + Tr_num/Tr_den
  end function Tr_over_Tt

  ! d T21_star / d concentration
  elemental function dT21_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_1, v2_den, v2_num, x0, x1, x2, x3, x4
    dM1_1 = 0.106d0 * epsilon + 0.124d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    x0 = Co - concentration
    x1 = dM1_1*sqrt(v2_num/v2_den)
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = x2 + x2*x4/x3 + x1*x3*x4/x0**2
  end function dT21_star_dconcentration

  ! d T22_star / d concentration
  elemental function dT22_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: T22_den, T22_num, x0, x1, x2, x3, x4
    T22_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    T22_num = ((0.0075d0 * epsilon + 0.035d0) * epsilon + 0.053d0) * epsilon + 0.027d0
    x0 = Co - concentration
    x1 = T22_num/T22_den
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = x2 + x2*x4/x3 + x1*x3*x4/x0**2
  end function dT22_star_dconcentration

  ! d T21_star / d epsilon
  elemental function dT21_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_1, dM1_1_deps, v2_den, v2_den_deps, v2_num, v2_num_deps, x0, x1
    real(c_double) :: x2, x3
    dM1_1 = 0.106d0 * epsilon + 0.124d0
    dM1_1_deps = 0.106d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_den_deps = -0.488d0 * epsilon
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v2_num_deps = 0.0522d0 * epsilon + 0.106d0
    x0 = sqrt(concentration)
    x1 = 1d0/v2_den
    x2 = x0*sqrt(v2_num*x1)*(sqrt(Co) + x0)/(Co - concentration)
    x3 = (1.0d0/2.0d0)*dM1_1*x2
    res = dM1_1_deps*x2 - v2_den_deps*x1*x3 + v2_num_deps*x3/v2_num
  end function dT21_star_depsilon

  ! d T22_star / d epsilon
  elemental function dT22_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: T22_den, T22_den_deps, T22_num, T22_num_deps, x0, x1
    T22_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    T22_den_deps = -0.488d0 * epsilon
    T22_num = ((0.0075d0 * epsilon + 0.035d0) * epsilon + 0.053d0) * epsilon + 0.027d0
    T22_num_deps = (0.0225d0 * epsilon + 0.07d0) * epsilon + 0.053d0
    x0 = sqrt(concentration)
    x1 = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = T22_num_deps*x1/T22_den - T22_den_deps*T22_num*x1/T22_den**2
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
    real(c_double) :: T22_den, T22_den_deps, T22_num, T22_num_deps, Tr_0, Tr_den, Tr_num, dE_0
    real(c_double) :: dE_2, dM1_1, dM1_1_deps, dM2_0, dM2_2, v2_den, v2_den_deps, v2_num
    real(c_double) :: v2_num_deps, w2_den, w2_num, x0, x1, x2, x3, x4
    real(c_double) :: x5, x6, x7, x9, x10, x11, x12, x13
    real(c_double) :: x14, x15, x16, x17, v_hat, x8, inv_gap
    T22_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    T22_den_deps = -0.488d0 * epsilon
    T22_num = ((0.0075d0 * epsilon + 0.035d0) * epsilon + 0.053d0) * epsilon + 0.027d0
    T22_num_deps = (0.0225d0 * epsilon + 0.07d0) * epsilon + 0.053d0
    Tr_0 = 0.128d0
    Tr_den = (0.3d0 * epsilon + 1.1d0) * epsilon + 0.8d0
    Tr_num = (-0.04d0 * epsilon) * epsilon + 0.06d0
    dE_0 = (-0.244d0 * epsilon) * epsilon + 0.386d0
    dE_2 = (-0.0261d0 * epsilon) * epsilon + 0.0464d0
    dM1_1 = 0.106d0 * epsilon + 0.124d0
    dM1_1_deps = 0.106d0
    dM2_0 = -0.287d0 * epsilon - 0.287d0
    dM2_2 = -0.012d0
    v2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    v2_den_deps = -0.488d0 * epsilon
    v2_num = (0.0261d0 * epsilon + 0.106d0) * epsilon + 0.0776d0
    v2_num_deps = 0.0522d0 * epsilon + 0.106d0
    w2_den = (-0.244d0 * epsilon) * epsilon + 0.386d0
    w2_num = (-0.0038d0 * epsilon + 0.109d0) * epsilon + 0.128d0
    x0 = 1d0/v2_den
    x1 = sqrt(v2_num*x0)
    x2 = Co - concentration
    x3 = 1d0/x2
    x4 = sqrt(concentration)
    x5 = sqrt(Co) + x4
    x6 = x4*x5
    x7 = x3*x6
    x9 = 1d0/T22_den
    x10 = T22_num*x9
    x11 = (1.0d0/2.0d0)*x3
    x12 = dM1_1*x1
    x13 = x11*x12
    x14 = x6/x2**2
    x15 = x5/x4
    x16 = x10*x11
    x17 = (1.0d0/2.0d0)*x12*x7
    v_hat = x1
    x8 = 1d0/v_hat
    inv_gap = x7
    R = (1.0d0/4.0d0)*sqrt(2.0d0)*x8
    v_prime = v_hat
    w_prime = sqrt(w2_num/w2_den)
    delta_M1 = dM1_1
    delta_M2 = dM2_0*v_hat + dM2_2*x8
    delta_E = dE_0*v_hat**2 + dE_2
    T21_star = dM1_1*inv_gap*v_hat
    T22_star = inv_gap*x10
    Tr_over_Tt = Tr_0 + Tr_num/Tr_den
    dT21_star_dconcentration = x12*x14 + x13*x15 + x13
    dT22_star_dconcentration = x10*x14 + x15*x16 + x16
    dT21_star_depsilon = dM1_1_deps*x1*x7 - v2_den_deps*x0*x17 + v2_num_deps*x17/v2_num
    dT22_star_depsilon = T22_num_deps*x7*x9 - T22_den_deps*T22_num*x7/T22_den**2
  end subroutine evaluate

end module roughdisks_printed
