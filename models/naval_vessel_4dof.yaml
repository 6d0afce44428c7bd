# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: naval_vessel_4dof
description: >
  The multipurpose naval vessel of Blanke and Christensen (1993) in surge, sway, roll and yaw
  (notes Example 8, eqs. 3.77-3.84), with the dimensional coefficients of the MSS toolbox's
  model of this vessel (../shared/reference/naval-vessel-4dof.md). A constant surge force of
  1e5 N drives it from 6 m/s to the steady speed sqrt(1e5/1960) = 7.143 m/s while a PD heading
  autopilot turns it to 20 deg. M = M_RB + M_A is not symmetric (the published Y_pdot, K_vdot,
  Y_rdot, N_vdot): mechc solves it by LU and counts the work of its skew part in `power`. The
  hydrodynamic forces hold the added-mass Coriolis terms (X_vr), so C_A is off; C_RB(nu) (3.80)
  gives the rigid-body terms X_c = m (r v + x_G r^2 - z_G p r), Y_c = -m u r, K_c = m z_G u r,
  N_c = -m x_G u r. Kinematics: eq. 2.117 restricted to the 4 DOF (Example 8), psi_dot = r cos(phi)
  (the reference figures used psi_dot = r; |phi| < 0.5 deg here).
parameters:
  rho: {value: 1014.0, unit: kg/m^3}
  g: {value: 9.81, unit: m/s^2}
  nabla: {value: 357.0, unit: m^3, description: displacement}
  I_xx: {value: 2.3763e6, unit: kg m^2}
  I_zz: {value: 47.934e6, unit: kg m^2}
  GM: {value: 1.1, unit: m}
  x_G: {value: -3.38, unit: m}
  draught: {value: 2.3, unit: m}
  VCG: {value: 3.36, unit: m}
  X_udot: -17400.0
  Y_vdot: -393000.0
  Y_pdot: -296000.0
  Y_rdot: -1400000.0
  K_vdot: 296000.0
  K_pdot: -774000.0
  K_rdot: 0.0
  N_vdot: 538000.0
  N_pdot: 0.0
  N_rdot: -38.7e6
  X_uau: -1.96e3
  X_vr_per_m: 0.33
  Y_auv: -11800.0
  Y_ur: 131000.0
  Y_vav: -3700.0
  Y_rar: 0.0
  Y_var: -794000.0
  Y_rav: -182000.0
  Y_bauv: 10800.0
  Y_baur: 251000.0
  Y_buu: -74.0
  K_auv: 9260.0
  K_ur: -102000.0
  K_vav: 29300.0
  K_rar: 0.0
  K_var: 621000.0
  K_rav: 142000.0
  K_bauv: -8400.0
  K_baur: -196000.0
  K_buu: -1180.0
  K_aup: -15500.0
  K_pap: -416000.0
  K_p_lin: -500000.0
  K_bbb_per_mg: -0.325
  N_auv: -92000.0
  N_aur: -4710000.0
  N_vav: 0.0
  N_rar: -202000000.0
  N_var: 0.0
  N_rav: -15600000.0
  N_bauv: -214000.0
  N_buar: -4980000.0
  N_buau: -8000.0
  X_thrust: {value: 1.0e5, unit: N, description: constant surge force}
  psi_d: {value: 0.3490658503988659, unit: rad, description: desired heading (20 deg)}
  K_heading: {value: 1.0e6, unit: N m/rad}
  T_d: {value: 20.0, unit: s}
definitions:
  m: rho*nabla
  z_G: -(VCG - draught)
  X_h: X_uau*u*abs(u) + X_vr_per_m*m*v*r
  Y_h: >-
    Y_auv*abs(u)*v + Y_ur*u*r + Y_vav*v*abs(v) + Y_rar*r*abs(r) + Y_var*v*abs(r) + Y_rav*r*abs(v)
    + Y_bauv*phi*abs(u*v) + Y_baur*phi*abs(u*r) + Y_buu*phi*u**2
  K_h: >-
    K_auv*abs(u)*v + K_ur*u*r + K_vav*v*abs(v) + K_rar*r*abs(r) + K_var*v*abs(r) + K_rav*r*abs(v)
    + K_bauv*phi*abs(u*v) + K_baur*phi*abs(u*r) + K_buu*phi*u**2 + K_aup*abs(u)*p + K_pap*p*abs(p)
    + K_p_lin*p + K_bbb_per_mg*m*g*phi**3 - rho*g*GM*nabla*phi
  N_h: >-
    N_auv*abs(u)*v + N_aur*abs(u)*r + N_rar*r*abs(r) + N_rav*r*abs(v) + N_bauv*phi*abs(u*v)
    + N_buar*phi*u*abs(r) + N_buau*phi*u*abs(u)
inputs:
  heading_error: atan2(sin(psi - psi_d), cos(psi - psi_d))
  N_autopilot: -K_heading*(heading_error + T_d*r)
vehicle:
  dof: [u, v, p, r]
  mass: m
  centre_of_mass: [x_G, 0, z_G]
  inertia: [I_xx, 0, I_zz]  # about B; I_yy is not used by a 4-DOF vehicle
  added_mass:
    matrix:
      - [-X_udot, 0, 0, 0]
      - [0, -Y_vdot, -Y_pdot, -Y_rdot]
      - [0, -K_vdot, -K_pdot, -K_rdot]
      - [0, -N_vdot, -N_pdot, -N_rdot]
    coriolis: false
  initial: {u: 6.0}
  forces:
    X: X_h + X_thrust
    Y: Y_h
    K: K_h
    N: N_h + N_autopilot
outputs:
  heading: {expression: psi*180/pi, unit: deg}
  roll: {expression: phi*180/pi, unit: deg}
checks:
  # Figures of ../shared/reference/naval-vessel-4dof.md (accurate column, DOP853 rtol 1e-10), to the digits shown.
  expect:
    - name: steady_surge_speed            # X_u|u| u|u| + X_thrust = 0: u = sqrt(1e5/1960) = 7.1429 m/s (exact)
      quantity: u
      reduction: final
      equals: sqrt(-X_thrust/X_uau)
      atol: 1.0e-3
    - name: largest_heading               # reference: 20.010 deg (the autopilot's overshoot)
      quantity: heading
      reduction: max
      between: [20.0095, 20.0105]
    - name: settles_on_the_desired_heading   # at rest (v = p = r = phi = 0) N_h = 0: psi -> psi_d = 20 deg
      quantity: heading
      reduction: final
      equals: psi_d*180/pi
      atol: 1.0e-2
    - name: largest_roll                  # reference: 0.455 deg
      quantity: roll
      reduction: max_abs
      between: [0.4545, 0.4555]
    - name: largest_yaw_moment            # reference: 3.49e5 N m
      quantity: N_autopilot
      reduction: max_abs
      between: [3.485e5, 3.495e5]
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 2.0, rtol: 1.0e-6, atol: 1.0e-9}
navigation:
  # The Kattegat, open water east of Anholt (Denmark): a plausible trial area for this Danish vessel.
  origin: {latitude: 56.7, longitude: 11.9, height: 0.0}
simulate:
  duration: 600.0
  dt: 0.05
  integrator: rk4
  step: 0.05
