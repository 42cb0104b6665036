! ---------------------------------------------------------------------------
! GENERATED FILE -- DO NOT EDIT.  Regenerate with:  roughdisks derive --lang fortran
! Model: exact_flux (B=0;K=1/2;asin=exact;averages=derived;contact=rough;distribution=constant;maclaurin_terms=4;name=exact_flux;panel_nodes=40;r_order=None;theta_nodes=64;trig=exact;wedge_nodes=32;weighting=flux)
! SymPy 1.14.0; derivation inputs sha256: bad4b55b8e0d5a099e1f46e05889fb2e021e1be7feb669a45f29adc6c2a3e1aa
! Operation count (after CSE): R: 159, v_prime: 155, w_prime: 229, delta_M1: 293, delta_M2: 224, delta_E: 228, T21_star: 303, T22_star: 235, Tr_over_Tt: 72, dT21_star_dconcentration: 310, dT22_star_dconcentration: 242, dT21_star_depsilon: 594, dT22_star_depsilon: 457, evaluate: 905
! ---------------------------------------------------------------------------
! Constitutive relations of the 'exact_flux' model (Shen & Hopkins, rough disks).
! All inputs and outputs are dimensionless: epsilon the restitution in [0, 1],
! concentration the area concentration C in (0, Co), Co the densest concentration
! (0.906 in the report).  Outputs: v_prime = v'/(D gamma), w_prime = w'/gamma,
! R = D gamma/(2 sqrt(2) v'), T21_star and T22_star = T/(rho_s d C D^2 gamma^2),
! Tr_over_Tt, delta_M1 and delta_M2 per m D gamma, delta_E per m (D gamma)^2.
! Inputs are not checked here: the caller keeps them in range (roughdisks.evaluate checks).
module roughdisks_exact_flux
  use, intrinsic :: iso_c_binding, only: c_double
  implicit none
  private
  public :: R, v_prime, w_prime, delta_M1, delta_M2, &
    delta_E, T21_star, T22_star, Tr_over_Tt, dT21_star_dconcentration, &
    dT22_star_dconcentration, dT21_star_depsilon, dT22_star_depsilon, &
    evaluate
  ! Chebyshev series in 2 epsilon - 1 (23 terms)
  real(c_double), parameter :: SERIES_DE_R(23) = [ &
    0.44830137670117365d0, &
    -0.3415803639963667d0, &
    -0.010283193891197697d0, &
    0.0014391342355619579d0, &
    -0.0002007452226457696d0, &
    2.815922476867683d-05, &
    -4.028452643043051d-06, &
    5.993948328267737d-07, &
    -9.483513997415135d-08, &
    1.623122479780335d-08, &
    -3.016892327262598d-09, &
    6.02603427626053d-10, &
    -1.2705642036614317d-10, &
    2.7799961558856813d-11, &
    -6.235175230776316d-12, &
    1.4230292238335532d-12, &
    -3.29196924659444d-13, &
    7.704932369756564d-14, &
    -1.822957061368626d-14, &
    4.357789871019641d-15, &
    -1.0520992052228402d-15, &
    2.564148315375621d-16, &
    -6.305039585988051d-17 ]
  ! Chebyshev series in 2 epsilon - 1 (45 terms)
  real(c_double), parameter :: SERIES_DM1_R(45) = [ &
    0.35047961356227614d0, &
    -0.09505051408960759d0, &
    -0.039178023069630655d0, &
    -0.005838774545637885d0, &
    -0.0019571126492919306d0, &
    -0.0006322874379336629d0, &
    -0.0002332138592986109d0, &
    -8.897434511538952d-05, &
    -3.541902487483016d-05, &
    -1.4454580034211182d-05, &
    -6.030281243520429d-06, &
    -2.5572536254037525d-06, &
    -1.099679134731041d-06, &
    -4.782685549117014d-07, &
    -2.1003779850129106d-07, &
    -9.300434821603261d-08, &
    -4.1479015440656806d-08, &
    -1.861539804517032d-08, &
    -8.400776361022302d-09, &
    -3.809775369464646d-09, &
    -1.735356508077471d-09, &
    -7.935885161073863d-10, &
    -3.6421346422548324d-10, &
    -1.6769838284440472d-10, &
    -7.744460674483078d-11, &
    -3.5862062489111445d-11, &
    -1.664817085651602d-11, &
    -7.746423406067133d-12, &
    -3.6121435324695997d-12, &
    -1.6876850563000705d-12, &
    -7.899887622939638d-13, &
    -3.7042470472538086d-13, &
    -1.739723005634876d-13, &
    -8.183094246812615d-14, &
    -3.8545388193463335d-14, &
    -1.8180606980272626d-14, &
    -8.586025902585061d-15, &
    -4.059695110462426d-15, &
    -1.9216932712346285d-15, &
    -9.106224971579956d-16, &
    -4.319490753132458d-16, &
    -2.0509004770611965d-16, &
    -9.746621382730298d-17, &
    -4.635986289194933d-17, &
    -2.2069429883268062d-17 ]
  ! Chebyshev series in 2 epsilon - 1 (44 terms)
  real(c_double), parameter :: SERIES_DM1_R_DEPS(44) = [ &
    -0.2330346788764121d0, &
    -0.35177772641657223d0, &
    -0.08586730139439383d0, &
    -0.03835354185952702d0, &
    -0.015802006846739207d0, &
    -0.007039739470856126d0, &
    -0.0031562580880659472d0, &
    -0.0014426068476894648d0, &
    -0.0006649764248350405d0, &
    -0.0003091980516948996d0, &
    -0.00014461154360343787d0, &
    -6.798680195408241d-05, &
    -3.209238408567275d-05, &
    -1.5202203486992445d-05, &
    -7.2224192302642745d-06, &
    -3.440086770920144d-06, &
    -1.642158337302317d-06, &
    -7.854297827181085d-07, &
    -3.763112702307351d-07, &
    -1.8057388472450276d-07, &
    -8.676834215142201d-08, &
    -4.1745364078305084d-08, &
    -2.0106906798401562d-08, &
    -9.694579226462562d-09, &
    -4.678655576716327d-09, &
    -2.2598969789588065d-09, &
    -1.0924493278051827d-09, &
    -5.284872098811406d-10, &
    -2.5583559994993253d-10, &
    -1.2392713424454557d-10, &
    -6.006413341912435d-11, &
    -2.91284827692699d-11, &
    -1.4131470033177125d-11, &
    -6.8600282971434865d-12, &
    -3.329785627384473d-12, &
    -1.6178555028324738d-12, &
    -7.845006501463053d-13, &
    -3.81467772860225d-13, &
    -1.8366577379786622d-13, &
    -8.937039563256141d-14, &
    -4.160866424121891d-14, &
    -2.0258543582442077d-14, &
    -7.973896417415285d-15, &
    -3.884219659455179d-15 ]
  ! Chebyshev series in 2 epsilon - 1 (22 terms)
  real(c_double), parameter :: SERIES_DM2_R(22) = [ &
    -0.60516195888539d0, &
    -0.12100966204106067d0, &
    0.0026206731091396474d0, &
    -0.0003574078361052031d0, &
    4.8837231421759475d-05, &
    -6.759430422925064d-06, &
    9.631085373337654d-07, &
    -1.4422054307720167d-07, &
    2.316599362770922d-08, &
    -4.040549148876296d-09, &
    7.63908199890858d-10, &
    -1.5447418142432896d-10, &
    3.2840310148273687d-11, &
    -7.23246907486393d-12, &
    1.6333650489329836d-12, &
    -3.759437509751479d-13, &
    8.787599502825523d-14, &
    -2.08170988866441d-14, &
    4.990818771953568d-15, &
    -1.2096362174679515d-15, &
    2.961095872712417d-16, &
    -7.314356281869313d-17 ]
  ! Chebyshev series in 2 epsilon - 1 (21 terms)
  real(c_double), parameter :: SERIES_DM2_R_DEPS(21) = [ &
    -0.2442334608189809d0, &
    0.021770668722695844d0, &
    -0.004428273473719099d0, &
    0.0008052838495786655d0, &
    -0.00013937944045666124d0, &
    2.3888146830513957d-05, &
    -4.190831998159951d-06, &
    7.735419345035871d-07, &
    -1.5265679199830464d-07, &
    3.2230138416892076d-08, &
    -7.197022638758004d-09, &
    1.6738104212577548d-09, &
    -4.001586560875293d-10, &
    9.747553414061776d-11, &
    -2.4070264194605007d-11, &
    6.007091400370691d-12, &
    -1.5136391360961334d-12, &
    3.830277185623562d-13, &
    -9.807641180433454d-14, &
    2.3688766981699335d-14, &
    -6.144059276770223d-15 ]
  ! Chebyshev series in 2 epsilon - 1 (51 terms)
  real(c_double), parameter :: SERIES_V_HAT(51) = [ &
    1.043067623325508d0, &
    0.6792301889568019d0, &
    0.23104999604546025d0, &
    0.09540613094065181d0, &
    0.04100982548892427d0, &
    0.018199118506325777d0, &
    0.008222552536146656d0, &
    0.003764411901517242d0, &
    0.0017399422901208605d0, &
    0.0008101889740935983d0, &
    0.00037947280894163937d0, &
    0.00017858448834304674d0, &
    8.437653656200488d-05, &
    3.999859006584793d-05, &
    1.9015253196373258d-05, &
    9.062046413096982d-06, &
    4.3279437835420755d-06, &
    2.0708889931211907d-06, &
    9.92566235968119d-07, &
    4.764441861986424d-07, &
    2.2900692686503817d-07, &
    1.1020796304474072d-07, &
    5.309536231687926d-08, &
    2.560574082895406d-08, &
    1.2359999525813945d-08, &
    5.971282025257063d-09, &
    2.8870623923275d-09, &
    1.3968792020256323d-09, &
    6.763212125599322d-10, &
    3.276561948715635d-10, &
    1.5883154365801329d-10, &
    7.703563885063716d-11, &
    3.7382495590935054d-11, &
    1.8149014135147954d-11, &
    8.815229223422854d-12, &
    4.283499728439616d-12, &
    2.0822751929291607d-12, &
    1.012610159825938d-12, &
    4.926091655618927d-13, &
    2.397235506209296d-13, &
    1.1669694344021233d-13, &
    5.6825325781941735d-14, &
    2.7679080817967664d-14, &
    1.3485986505101492d-14, &
    6.5724844029199196d-15, &
    3.203959546587075d-15, &
    1.562249049728636d-15, &
    7.619294817259914d-16, &
    3.7168609469474415d-16, &
    1.813555700654837d-16, &
    8.850642434764397d-17 ]
  ! Chebyshev series in 2 epsilon - 1 (50 terms)
  real(c_double), parameter :: SERIES_V_HAT_DEPS(50) = [ &
    2.185508921330074d0, &
    2.77824346475228d0, &
    1.6540970868329405d0, &
    0.9298434963885978d0, &
    0.5092235155451188d0, &
    0.2736862885658095d0, &
    0.14524114541860325d0, &
    0.07634502769828976d0, &
    0.03983761217612048d0, &
    0.020666874414422224d0, &
    0.010670809108750944d0, &
    0.005487962056756651d0, &
    0.0028130916216568876d0, &
    0.0014378883017804175d0, &
    0.0007331649382327954d0, &
    0.0003730341227835153d0, &
    0.00018944215344697649d0, &
    9.604572063682247d-05, &
    4.86217019147355d-05, &
    2.4580951647117898d-05, &
    1.2411943763638679d-05, &
    6.260397497914843d-06, &
    3.1544748678804607d-06, &
    1.5880056140294682d-06, &
    7.98746711616687d-07, &
    4.014456595513294d-07, &
    2.0161850909098065d-07, &
    1.0119117074926937d-07, &
    5.0755555272212356d-08, &
    2.5443194942556966d-08, &
    1.2747436667110986d-08, &
    6.383409703595369d-09, &
    3.195017449631979d-09, &
    1.5984502679556824d-09, &
    7.99347583792449d-10, &
    3.9957909357017424d-10, &
    1.9965762181090273d-10, &
    9.973146578837513d-11, &
    4.979131815666392d-11, &
    2.4854872622967437d-11, &
    1.2394444259798897d-11, &
    6.1833616725334615d-12, &
    3.0750908315604515d-12, &
    1.5332760951148945d-12, &
    7.555011526829948d-13, &
    3.765188402009887d-13, &
    1.787884342973212d-13, &
    8.906501505091966d-14, &
    3.554569173283481d-14, &
    1.770128486952879d-14 ]
  ! Chebyshev series in 2 epsilon - 1 (23 terms)
  real(c_double), parameter :: SERIES_W2_R(23) = [ &
    0.9256435608764524d0, &
    -0.2523736483492082d0, &
    0.03425752939692219d0, &
    -0.0046304511882622945d0, &
    0.0006224610930685968d0, &
    -8.290409030405165d-05, &
    1.0843519665331301d-05, &
    -1.3659818851556247d-06, &
    1.582976537286954d-07, &
    -1.4663074893008565d-08, &
    3.0631900612055857d-10, &
    3.6683000986328706d-10, &
    -1.4751185752531358d-10, &
    4.3192312619145456d-11, &
    -1.1329675254902925d-11, &
    2.8263114284842377d-12, &
    -6.878960734053317d-13, &
    1.655359428528581d-13, &
    -3.968925719804101d-14, &
    9.52626570399119d-15, &
    -2.2957718224753444d-15, &
    5.5651308089600585d-16, &
    -1.3583192124297283d-16 ]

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

  ! R = D gamma / (2 sqrt(2) v') (eq 16), dimensionless: R = sqrt(2)/(4*v_hat); inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function R(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: v_hat
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    res = (1.0d0/4.0d0)*sqrt(2.0d0)/v_hat
  end function R

  ! translational fluctuation v' / (D gamma) (eq 33): v_prime = v_hat; inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function v_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: v_hat
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    res = v_hat
  end function v_prime

  ! rotational fluctuation w' / gamma (eq 34): w_prime = v_hat*sqrt(w2_R); inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function w_prime(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: v_hat, w2_R
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    w2_R = clenshaw(SERIES_W2_R, epsilon)
    res = v_hat*sqrt(w2_R)
  end function w_prime

  ! momentum transfer per collision dM1 / (m D gamma) (eq 23): delta_M1 = dM1_R*v_hat; inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function delta_M1(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dM1_R, v_hat
    dM1_R = clenshaw(SERIES_DM1_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    res = dM1_R*v_hat
  end function delta_M1

  ! momentum transfer per collision dM2 / (m D gamma) (eq 25), negative: delta_M2 = dM2_R*v_hat;
  ! inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function delta_M2(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dM2_R, v_hat
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    res = dM2_R*v_hat
  end function delta_M2

  ! energy loss per collision dE / (m D^2 gamma^2) (eq 32); equals delta_M1 by eq 14: delta_E =
  ! dE_R*v_hat**2; inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co -
  ! concentration)
  elemental function delta_E(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: dE_R, v_hat
    dE_R = clenshaw(SERIES_DE_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    res = dE_R*v_hat**2
  end function delta_E

  ! shear stress T21 / (rho_s d C D^2 gamma^2) (eq 36a): T21_star = dM1_R*inv_gap*v_hat**2; inv_gap
  ! = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function T21_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_R, v_hat, x0, inv_gap
    dM1_R = clenshaw(SERIES_DM1_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    x0 = sqrt(concentration)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = dM1_R*inv_gap*v_hat**2
  end function T21_star

  ! normal stress T22 / (rho_s d C D^2 gamma^2) (eq 36b): T22_star = -dM2_R*inv_gap*v_hat**2;
  ! inv_gap = sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function T22_star(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM2_R, v_hat, x0, inv_gap
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    x0 = sqrt(concentration)
    inv_gap = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = -dM2_R*inv_gap*v_hat**2
  end function T22_star

  ! rotational over translational fluctuation energy (eq 37-38): Tr_over_Tt = w2_R/8; inv_gap =
  ! sqrt(concentration)*(sqrt(Co) + sqrt(concentration))/(Co - concentration)
  elemental function Tr_over_Tt(epsilon) result(res)
    real(c_double), intent(in) :: epsilon
    real(c_double) :: res
    real(c_double) :: w2_R
    w2_R = clenshaw(SERIES_W2_R, epsilon)
    res = (1.0d0/8.0d0)*w2_R
  end function Tr_over_Tt

  ! d T21_star / d concentration
  elemental function dT21_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_R, v_hat, x0, x1, x2, x3, x4
    dM1_R = clenshaw(SERIES_DM1_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    x0 = Co - concentration
    x1 = dM1_R*v_hat**2
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = x2 + x2*x4/x3 + x1*x3*x4/x0**2
  end function dT21_star_dconcentration

  ! d T22_star / d concentration
  elemental function dT22_star_dconcentration(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM2_R, v_hat, x0, x1, x2, x3, x4
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    x0 = Co - concentration
    x1 = dM2_R*v_hat**2
    x2 = (1.0d0/2.0d0)*x1/x0
    x3 = sqrt(concentration)
    x4 = sqrt(Co) + x3
    res = -x2 - x2*x4/x3 - x1*x3*x4/x0**2
  end function dT22_star_dconcentration

  ! d T21_star / d epsilon
  elemental function dT21_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM1_R, dM1_R_deps, v_hat, v_hat_deps, x0, x1
    dM1_R = clenshaw(SERIES_DM1_R, epsilon)
    dM1_R_deps = clenshaw(SERIES_DM1_R_DEPS, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, epsilon)
    x0 = sqrt(concentration)
    x1 = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = 2*dM1_R*v_hat*v_hat_deps*x1 + dM1_R_deps*v_hat**2*x1
  end function dT21_star_depsilon

  ! d T22_star / d epsilon
  elemental function dT22_star_depsilon(epsilon, concentration, Co) result(res)
    real(c_double), intent(in) :: epsilon, concentration, Co
    real(c_double) :: res
    real(c_double) :: dM2_R, dM2_R_deps, v_hat, v_hat_deps, x0, x1
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, epsilon)
    x0 = sqrt(concentration)
    x1 = x0*(sqrt(Co) + x0)/(Co - concentration)
    res = -2*dM2_R*v_hat*v_hat_deps*x1 - dM2_R_deps*v_hat**2*x1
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
    real(c_double) :: dE_R, dM1_R, dM1_R_deps, dM2_R, dM2_R_deps, v_hat, v_hat_deps, w2_R
    real(c_double) :: x0, x1, x2, x3, x4, x5, x6, x7
    real(c_double) :: x8, x10, x11, x12, x13, x14, x15, x16
    real(c_double) :: x17, x18, inv_gap, x9
    dE_R = clenshaw(SERIES_DE_R, epsilon)
    dM1_R = clenshaw(SERIES_DM1_R, epsilon)
    dM1_R_deps = clenshaw(SERIES_DM1_R_DEPS, epsilon)
    dM2_R = clenshaw(SERIES_DM2_R, epsilon)
    dM2_R_deps = clenshaw(SERIES_DM2_R_DEPS, epsilon)
    v_hat = clenshaw(SERIES_V_HAT, epsilon)
    v_hat_deps = clenshaw(SERIES_V_HAT_DEPS, epsilon)
    w2_R = clenshaw(SERIES_W2_R, epsilon)
    x0 = Co - concentration
    x1 = 1d0/x0
    x2 = sqrt(concentration)
    x3 = sqrt(Co) + x2
    x4 = x2*x3
    x5 = x1*x4
    x6 = dM1_R*v_hat
    x7 = dM2_R*v_hat
    x8 = v_hat**2
    x10 = dM1_R*x8
    x11 = (1.0d0/2.0d0)*x1
    x12 = x10*x11
    x13 = x4/x0**2
    x14 = x3/x2
    x15 = dM2_R*x8
    x16 = x11*x15
    x17 = x5*x8
    x18 = 2*v_hat_deps*x5
    inv_gap = x5
    x9 = inv_gap*x8
    R = (1.0d0/4.0d0)*sqrt(2.0d0)/v_hat
    v_prime = v_hat
    w_prime = v_hat*sqrt(w2_R)
    delta_M1 = x6
    delta_M2 = x7
    delta_E = dE_R*x8
    T21_star = dM1_R*x9
    T22_star = -dM2_R*x9
    Tr_over_Tt = (1.0d0/8.0d0)*w2_R
    dT21_star_dconcentration = x10*x13 + x12*x14 + x12
    dT22_star_dconcentration = -x13*x15 - x14*x16 - x16
    dT21_star_depsilon = dM1_R_deps*x17 + x18*x6
    dT22_star_depsilon = -dM2_R_deps*x17 - x18*x7
  end subroutine evaluate

end module roughdisks_exact_flux
