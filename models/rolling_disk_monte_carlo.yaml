# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: rolling_disk_monte_carlo
description: >
  Monte Carlo study of the vertical rolling disk of notes Example 16 (the model
  rolling_disk.yaml) with uncertain mass, radius and heading torque: a uniform disk,
  so J_z = m r^2 / 4 and J_y = m r^2 / 2 follow the drawn m and r. By eqs. 4.123-4.126
  the heading is psi(t) = psi_dot(0) t + tau3 t^2 / (2 J_z) and the rolling angle
  theta(t) = theta_dot(0) t + tau4_0 (1 - cos(omega t)) / ((J_y + m r^2) omega^2).
  `mechc sweep models/rolling_disk_monte_carlo.yaml --out-rrd disk.rrd` runs the
  10,000 draws and records the histograms of the summaries.
parameters:
  m: {value: 1.5, unit: kg, description: mass of the disk}
  r: {value: 0.3, unit: m, description: radius of the disk}
  tau3_0: {value: 0.02, unit: N m, description: heading torque}
  tau4_0: {value: 0.1, unit: N m, description: rolling torque}
  omega: {value: 1.3, unit: rad/s, description: angular frequency of the rolling torque}
coordinates:
  x: {initial: 0.0, rate: r, unit: m, description: contact point q1 = x_P (rolling at theta_dot = 1 without slip)}
  y: {initial: 0.0, rate: 0.0, unit: m, description: contact point q2 = y_P}
  psi: {initial: 0.0, rate: 0.5, unit: rad, description: heading q3}
  theta: {initial: 0.0, rate: 1.0, unit: rad, description: rolling angle q4}
definitions:
  J_z: m*r**2/4
  J_y: m*r**2/2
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
outputs:
  distance: sqrt(x**2 + y**2)
checks:
  expect:
    - name: heading_eq_4_125              # J_z psi_ddot = tau3, J_z = m r^2/4: psi = 0.5 t + tau3_0 t^2/(2 J_z)
      quantity: psi
      equals: 0.5*t + tau3_0*t**2/(2*(m*r**2/4))
      rtol: 1.0e-8
      atol: 1.0e-9
    - name: rolling_eq_4_126              # (J_y + m r^2) theta_ddot = tau4_0 cos(omega t), J_y = m r^2/2
      quantity: theta
      equals: t + tau4_0/((m*r**2/2 + m*r**2)*omega**2)*(1 - cos(omega*t))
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
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
sweep:
  seed: 2026
  random:
    runs: 10000
    m: {normal: [1.5, 0.03]}
    r: {truncated_normal: [0.3, 0.003, 0.29, 0.31]}
    tau3_0: {normal: [0.02, 0.001]}
  summaries:
    - {name: heading, quantity: psi, reduction: final}
    - {name: rolled, quantity: theta, reduction: final}
    - {name: distance_final, quantity: distance, reduction: final}
    - {name: constraint_drift, quantity: x_dot - r*theta_dot*cos(psi), reduction: max_abs}
