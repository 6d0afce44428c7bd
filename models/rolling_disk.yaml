# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: rolling_disk
description: >
  The vertical rolling disk, notes Example 16: q1 = x_P, q2 = y_P (contact point),
  q3 = psi (heading), q4 = theta (rolling angle), with the nonholonomic no-slip
  constraints q1_dot - r q4_dot cos q3 = 0 and q2_dot - r q4_dot sin q3 = 0
  (eqs. 4.109-4.110), L = T of eq. 4.114, and the torques tau3 (heading) and tau4
  (rolling) of eq. 4.111. The results satisfy eqs. 4.123-4.126:
  J_z q3_ddot = tau3 and (J_y + m r^2) q4_ddot = tau4.
parameters:
  m: {value: 1.5, unit: kg, description: mass of the disk}
  r: {value: 0.3, unit: m, description: radius of the disk}
  J_z: {value: 0.03375, unit: kg m^2, description: moment of inertia about the vertical axis (m r^2 / 4)}
  J_y: {value: 0.0675, unit: kg m^2, description: moment of inertia about the rolling axis (m r^2 / 2)}
  tau3_0: {value: 0.02, unit: N m, description: heading torque}
  tau4_0: {value: 0.1, unit: N m, description: rolling torque}
  omega: {value: 1.3, unit: rad/s, description: angular frequency of the rolling torque}
coordinates:
  x: {initial: 0.0, rate: 0.3, unit: m, description: contact point q1 = x_P}
  y: {initial: 0.0, rate: 0.0, unit: m, description: contact point q2 = y_P}
  psi: {initial: 0.0, rate: 0.5, unit: rad, description: heading q3}
  theta: {initial: 0.0, rate: 1.0, unit: rad, description: rolling angle q4}
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2) + 0.5*J_z*psi_dot**2 + 0.5*J_y*theta_dot**2
inputs:
  tau3: tau3_0
  tau4: tau4_0*cos(omega*t)
forces:
  psi: tau3
  theta: tau4
constraints:
  - name: roll_x
    nonholonomic: x_dot - r*theta_dot*cos(psi)
  - name: roll_y
    nonholonomic: y_dot - r*theta_dot*sin(psi)
checks:
  expect:
    - name: heading_eq_4_125          # J_z q3_ddot = tau3: psi = 0.5 t + tau3_0 t^2 / (2 J_z)
      quantity: psi
      equals: 0.5*t + tau3_0*t**2/(2*J_z)
      rtol: 1.0e-8
      atol: 1.0e-9
    - name: rolling_eq_4_126          # (J_y + m r^2) q4_ddot = tau4_0 cos(omega t)
      quantity: theta
      equals: t + tau4_0/((J_y + m*r**2)*omega**2)*(1 - cos(omega*t))
      rtol: 1.0e-8
      atol: 1.0e-9
    - name: rolls_without_slipping_x
      quantity: roll_x_velocity_residual
      reduction: max_abs
      below: 1.0e-8
    - name: rolls_without_slipping_y
      quantity: roll_y_velocity_residual
      reduction: max_abs
      below: 1.0e-8
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
