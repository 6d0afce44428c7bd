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
simulate:
  duration: 15.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
  max_step: 0.01
