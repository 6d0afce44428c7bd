# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: aircraft_navion
description: >
  A light aircraft in level flight (notes Example 7, eq. 3.83): tau = tau_G + tau_P + tau_A with
  gravity, a thrust X_T along the body x axis and aerodynamic forces qbar S C in body axes from
  V_T, alpha and qbar = rho V_T^2 / 2. Mass, geometry, inertia and the longitudinal derivatives are
  the Ryan Navion's at sea level, 176 ft/s (R. C. Nelson, Flight Stability and Automatic Control,
  2nd ed., 1998, Appendix B / Example 4.x: W = 2750 lb, S = 184 ft^2, c = 5.7 ft, b = 33.4 ft,
  I_yy = 3000 slug ft^2, CL = 0.41 + 4.44 alpha, CD_alpha = 0.33, Cm_alpha = -0.683, CL_q = 3.8,
  Cm_q = -9.96, CL_de = 0.355, Cm_de = -0.923), converted to SI. C_L, C_D and C_m over alpha are a
  coefficient table (`tables:`) sampled every 2 deg from those derivatives, alpha measured from the
  body x axis with the reference condition at alpha = 0.05 rad; the drag is the parabolic polar
  CD = 0.0348 + 0.0906 CL^2 fitted to CD = 0.05 and CD_alpha = 0.33 there; above 12 deg the
  lift rolls off (stall, illustrative). Cm_alpha_dot is left out (it only adds short-period damping).
  6-DOF with Euler angles; the lateral states stay at rest (no lateral aerodynamics, the
  longitudinal motion is decoupled at wings level). `mechc trim` finds elevator, thrust and pitch
  for level flight at u = 53.578 m/s (V_T = 53.641 m/s, 176 ft/s; the file starts there);
  `mechc linearize --at trim` gives the phugoid -0.0160 +- 0.2134i (period 29.4 s; Nelson's
  full Navion model: -0.017 +- 0.213i) and the short period -2.06 +- 2.92i (zeta 0.58).
  Lanchester's phugoid period sqrt(2) pi V / g = 24.3 s assumes no pitch damping: with Cm_q =
  CL_q = 0 the model gives 24.4 s; the Navion's pitch damping lengthens it by 21 %.
parameters:
  m: {value: 1247.38, unit: kg, description: "2750 lb"}
  g: {value: 9.81, unit: m/s^2}
  rho: {value: 1.225, unit: kg/m^3, description: sea level}
  S: {value: 17.094, unit: m^2, description: wing area (184 ft^2)}
  c_bar: {value: 1.7374, unit: m, description: mean chord (5.7 ft)}
  I_xx: {value: 1420.9, unit: kg m^2, description: "1048 slug ft^2"}
  I_yy: {value: 4067.5, unit: kg m^2, description: "3000 slug ft^2"}
  I_zz: {value: 4786.0, unit: kg m^2, description: "3530 slug ft^2"}
  CL_q: 3.8
  Cm_q: -9.96
  CL_de: 0.355
  Cm_de: -0.923
  delta_e: {value: 0.001111904613, unit: rad, description: "elevator deflection (the trim: 0.0637 deg)"}
  X_T: {value: 1509.864895, unit: N, description: thrust (the trim)}
tables:
  CL_alpha_table:
    input: alpha
    x: [-0.139626, -0.10472, -0.069813, -0.034907, 0.0, 0.034907, 0.069813, 0.10472, 0.139626,
        0.174533, 0.20944, 0.244346, 0.279253, 0.314159, 0.349066]
    values: [-0.4319, -0.277, -0.122, 0.033, 0.188, 0.343, 0.498, 0.653, 0.8079, 0.9629, 1.1179,
             1.2729, 1.42, 1.3, 1.15]
    outside: clamp
  CD_alpha_table:
    input: alpha
    x: [-0.139626, -0.10472, -0.069813, -0.034907, 0.0, 0.034907, 0.069813, 0.10472, 0.139626,
        0.174533, 0.20944, 0.244346, 0.279253, 0.314159, 0.349066]
    values: [0.0517, 0.04175, 0.03615, 0.0349, 0.038, 0.04546, 0.05727, 0.07343, 0.09394, 0.11881,
             0.14803, 0.1816, 0.21749, 0.25, 0.30]
    outside: clamp
  Cm_alpha_table:
    input: alpha
    x: [-0.139626, -0.10472, -0.069813, -0.034907, 0.0, 0.034907, 0.069813, 0.10472, 0.139626,
        0.174533, 0.20944, 0.244346, 0.279253, 0.314159, 0.349066]
    values: [0.12951, 0.10567, 0.08183, 0.05799, 0.03415, 0.01031, -0.01353, -0.03737, -0.06121,
             -0.08506, -0.1089, -0.13274, -0.15658, -0.18042, -0.20426]
    outside: clamp
inputs:
  elevator: delta_e
  thrust: X_T
definitions:
  q_hat: q*c_bar/(2*V_T)
  C_L0: CL_alpha_table + CL_q*q_hat          # lift coefficient without the elevator
  C_D: CD_alpha_table
  C_m0: Cm_alpha_table + Cm_q*q_hat          # pitching-moment coefficient without the elevator
vehicle:
  attitude: euler
  mass: m
  inertia: [I_xx, I_yy, I_zz]
  restoring: {gravity: g}
  flow: {density: rho}
  initial: {u: 53.578, w: 2.600572684, theta: 0.04850000556, z: -1000.0}  # the trim (`mechc trim`)
  forces:
    X: thrust + qbar*S*((C_L0 + CL_de*elevator)*sin(alpha) - C_D*cos(alpha))
    Z: -qbar*S*((C_L0 + CL_de*elevator)*cos(alpha) + C_D*sin(alpha))
    M: qbar*S*c_bar*(C_m0 + Cm_de*elevator)
outputs:
  airspeed: {expression: V_T, unit: m/s}
  angle_of_attack: {expression: alpha*180/pi, unit: deg}
  altitude: {expression: -z, unit: m}
trim:
  zero: [u, w, q, z]
  free: [theta, w, delta_e, X_T]
simulate:
  duration: 120.0
  dt: 0.05
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-10
checks:
  expect:
    - name: stays_level              # started at the trim: the altitude holds
      quantity: altitude
      reduction: drift
      below: 1.0e-5
    - name: keeps_its_airspeed
      quantity: airspeed
      reduction: drift
      below: 1.0e-6
    - name: keeps_its_pitch
      quantity: theta
      reduction: drift
      below: 1.0e-8
  golden: {dt: 0.5, rtol: 1.0e-6, atol: 1.0e-8}
