# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: underwater_vehicle_6dof
description: >
  A neutrally buoyant underwater vehicle in 6 DOF with a quaternion attitude (notes eqs. 3.77-3.87;
  illustrative round figures, not a particular vehicle): diagonal added mass M_A with its Coriolis
  matrix C_A(nu), linear and quadratic damping, and restoring forces from the weight m g at the
  centre of mass B and the buoyancy B = m g at the centre of buoyancy BG = 5 cm above it. A thruster
  on the axis pushes it forward until the drag balances the thrust, d_u u + d_uu u^2 = X_T
  (u = 2.3166 m/s); it starts heeled by 0.1 rad and rights itself, the metacentric restoring
  moment -m g BG sin(phi) (period 2 pi sqrt((I_xx + A_p)/(m g BG)) = 2.197 s without roll damping).
parameters:
  m: {value: 100.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  BG: {value: 0.05, unit: m, description: height of the centre of buoyancy above the centre of mass}
  I_xx: {value: 5.0, unit: kg m^2}
  I_yy: {value: 20.0, unit: kg m^2}
  I_zz: {value: 20.0, unit: kg m^2}
  A_u: {value: 5.0, unit: kg}
  A_v: {value: 60.0, unit: kg}
  A_w: {value: 60.0, unit: kg}
  A_p: {value: 1.0, unit: kg m^2}
  A_q: {value: 15.0, unit: kg m^2}
  A_r: {value: 15.0, unit: kg m^2}
  d_u: {value: 20.0, unit: N s/m}
  d_v: {value: 100.0, unit: N s/m}
  d_w: {value: 100.0, unit: N s/m}
  d_p: {value: 5.0, unit: N m s}
  d_q: {value: 30.0, unit: N m s}
  d_r: {value: 30.0, unit: N m s}
  d_uu: {value: 10.0, unit: N s^2/m^2}
  d_vv: {value: 200.0, unit: N s^2/m^2}
  d_ww: {value: 200.0, unit: N s^2/m^2}
  d_pp: {value: 2.0, unit: N m s^2}
  d_qq: {value: 20.0, unit: N m s^2}
  d_rr: {value: 20.0, unit: N m s^2}
  X_T: {value: 100.0, unit: N, description: thrust}
vehicle:
  mass: m
  inertia: [I_xx, I_yy, I_zz]
  added_mass:
    matrix:
      - [A_u, 0, 0, 0, 0, 0]
      - [0, A_v, 0, 0, 0, 0]
      - [0, 0, A_w, 0, 0, 0]
      - [0, 0, 0, A_p, 0, 0]
      - [0, 0, 0, 0, A_q, 0]
      - [0, 0, 0, 0, 0, A_r]
  damping:
    linear:
      - [d_u, 0, 0, 0, 0, 0]
      - [0, d_v, 0, 0, 0, 0]
      - [0, 0, d_w, 0, 0, 0]
      - [0, 0, 0, d_p, 0, 0]
      - [0, 0, 0, 0, d_q, 0]
      - [0, 0, 0, 0, 0, d_r]
    quadratic:
      - [d_uu, 0, 0, 0, 0, 0]
      - [0, d_vv, 0, 0, 0, 0]
      - [0, 0, d_ww, 0, 0, 0]
      - [0, 0, 0, d_pp, 0, 0]
      - [0, 0, 0, 0, d_qq, 0]
      - [0, 0, 0, 0, 0, d_rr]
  restoring:
    gravity: g
    buoyancy: m*g
    centre_of_buoyancy: [0, 0, -BG]
  point_forces:
    thruster: {position: [-1.0, 0, 0], force: [X_T, 0, 0]}  # on the axis: no moment
  initial: {phi: 0.1}
outputs:
  roll: {expression: phi*180/pi, unit: deg}
  heading: {expression: psi*180/pi, unit: deg}
checks:
  expect:
    - name: drag_balances_thrust          # d_u u + d_uu u^2 = X_T: u = (-d_u + sqrt(d_u^2 + 4 d_uu X_T))/(2 d_uu) = 2.3166 m/s
      quantity: u
      reduction: final
      equals: (-d_u + sqrt(d_u**2 + 4*d_uu*X_T))/(2*d_uu)
      rtol: 1.0e-9
    - name: rights_itself                 # W = B, BG above B: the heel of 0.1 rad dies out (roll decay rate d_p/(2 (I_xx + A_p)))
      quantity: phi
      reduction: final
      equals: 0
      atol: 1.0e-8
    - name: starts_heeled
      quantity: phi
      reduction: initial
      equals: 0.1
      rtol: 0
      atol: 1.0e-14
    # (I_xx + A_p) phi_ddot + d_p p + d_pp p|p| = -m g BG sin(phi): an underdamped roll. The linear damping alone,
    # zeta = d_p/(2 sqrt((I_xx + A_p) m g BG)) = 0.1457, swings it back to -0.1 exp(-pi zeta/sqrt(1 - zeta^2))
    # = -0.06295 rad; the quadratic damping only takes more energy away: the first swing ends inside that.
    - name: rolls_back_through_upright
      quantity: phi
      reduction: min
      between: [-0.06295, 0.0]
    - name: unit_quaternion
      quantity: quaternion_norm
      reduction: drift
      below: 1.0e-9
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.2, rtol: 1.0e-6, atol: 1.0e-9}
simulate:
  duration: 60.0
  dt: 0.05
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
