# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: quadrotor
description: >
  A quadrotor as a 6-DOF vehicle with a quaternion attitude (NED, z down; notes eqs. 3.77-3.83):
  four rotors at distance l on the body x and y axes, each a point force (0, 0, -T_i) in body axes,
  and the rotors' drag torques k_m T_i about z (rotors 1 and 3 one way, 2 and 4 the other). A PD
  controller (no tilt compensation: the manoeuvres stay level) mixes a total thrust, roll, pitch and
  yaw moments into the four rotor thrusts. It
  hovers 1 m up (T_i = m g/4 exactly), steps its heading to 30 deg at t = 1 s and climbs to 2 m at
  t = 5 s.
parameters:
  m: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
  l: {value: 0.2, unit: m, description: arm length}
  k_m: {value: 0.02, unit: m, description: rotor drag torque per thrust}
  I_xx: {value: 0.01, unit: kg m^2}
  I_yy: {value: 0.01, unit: kg m^2}
  I_zz: {value: 0.02, unit: kg m^2}
  z_hover: {value: -1.0, unit: m, description: hover height (NED down)}
  z_step: {value: -1.0, unit: m, description: altitude change at t_climb (negative is up)}
  psi_step: {value: 0.5235987755982988, unit: rad, description: heading change at t_turn}
  t_turn: {value: 1.0, unit: s}
  t_climb: {value: 5.0, unit: s}
  k_z: {value: 4.0, unit: 1/s^2}
  c_z: {value: 2.8, unit: 1/s}
  k_att: {value: 1.0, unit: N m/rad}
  c_att: {value: 0.14, unit: N m s/rad}
  k_yaw: {value: 0.32, unit: N m/rad}
  c_yaw: {value: 0.112, unit: N m s/rad}
definitions:
  climb_rate_down: 2*(qx*qz - qw*qy)*u + 2*(qy*qz + qw*qx)*v + (1 - 2*(qx**2 + qy**2))*w
inputs:
  z_ref: z_hover + where(t >= t_climb, z_step, 0)
  psi_ref: where(t >= t_turn, psi_step, 0)
  F_total: m*(g + k_z*(z - z_ref) + c_z*climb_rate_down)  # level flight here: no tilt compensation
  K_cmd: -k_att*phi - c_att*p
  M_cmd: -k_att*theta - c_att*q
  N_cmd: -k_yaw*(psi - psi_ref) - c_yaw*r  # psi stays within (-pi, pi) here: no wrapping needed
  T_1: F_total/4 + M_cmd/(2*l) + N_cmd/(4*k_m)
  T_2: F_total/4 - K_cmd/(2*l) - N_cmd/(4*k_m)
  T_3: F_total/4 - M_cmd/(2*l) + N_cmd/(4*k_m)
  T_4: F_total/4 + K_cmd/(2*l) - N_cmd/(4*k_m)
vehicle:
  mass: m
  inertia: [I_xx, I_yy, I_zz]
  restoring: {gravity: g}
  point_forces:
    rotor_1: {position: [l, 0, 0], force: [0, 0, -T_1]}
    rotor_2: {position: [0, l, 0], force: [0, 0, -T_2]}
    rotor_3: {position: [-l, 0, 0], force: [0, 0, -T_3]}
    rotor_4: {position: [0, -l, 0], force: [0, 0, -T_4]}
  forces:
    N: k_m*(T_1 - T_2 + T_3 - T_4)
  initial: {z: z_hover}
outputs:
  altitude: {expression: -z, unit: m}
  heading: {expression: psi*180/pi, unit: deg}
checks:
  # Level flight: z_ddot = -k_z (z - z_ref) - c_z z_dot and I_zz psi_ddot = -k_yaw (psi - psi_ref) - c_yaw r are
  # second-order loops with omega_n = 2 and 4 rad/s, zeta = 0.7 both: step overshoot exp(-pi zeta/sqrt(1 - zeta^2))
  # = 4.60 %, i.e. exp(-pi c/sqrt(4 k I - c^2)).
  expect:
    - name: hovers_before_the_turn        # T_i = m g/4 exactly balances the weight
      quantity: where(t < t_turn, abs(T_1 - m*g/4) + abs(T_2 - m*g/4) + abs(T_3 - m*g/4) + abs(T_4 - m*g/4), 0)
      reduction: max
      below: 1.0e-12
    - name: holds_altitude_before_the_climb
      quantity: where(t < t_climb, altitude + z_hover, 0)
      reduction: max_abs
      below: 1.0e-9
    - name: heading_overshoot             # 30 deg (1 + 0.0460) = 31.380 deg; rows 10 ms apart: within 3e-4 deg
      quantity: heading
      reduction: max
      equals: psi_step*180/pi*(1 + exp(-pi*c_yaw/sqrt(4*k_yaw*I_zz - c_yaw**2)))
      atol: 5.0e-4
    - name: altitude_overshoot            # 1 m + 1 m (1 + 0.0460) = 2.0460 m; rows 10 ms apart: within 3e-6 m
      quantity: altitude
      reduction: max
      equals: -z_hover - z_step*(1 + exp(-pi*c_z/sqrt(4*k_z - c_z**2)))
      atol: 5.0e-6
    - name: heading_settles               # exp(-zeta omega_n 14 s) ~ 1e-17: at 30 deg
      quantity: heading
      reduction: final
      equals: psi_step*180/pi
      atol: 1.0e-3
    - name: altitude_settles              # exp(-zeta omega_n 10 s) = 7e-7: at 2 m
      quantity: altitude
      reduction: final
      equals: -z_hover - z_step
      atol: 1.0e-3
    - name: stays_level                   # a symmetric quadrotor turns and climbs without tilting
      quantity: abs(phi) + abs(theta)
      reduction: max
      below: 1.0e-9
    - name: unit_quaternion
      quantity: quaternion_norm
      reduction: drift
      below: 1.0e-9
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-9}
simulate:
  duration: 15.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
  max_step: 0.01
