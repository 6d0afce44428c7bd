# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: damped_pendulum
description: >
  The pendulum of notes Example 1 (eq. 1.19) with viscous friction at the pivot and
  an input torque, both as non-conservative generalised forces Q' (eq. 4.79):
  m l^2 theta_ddot = -m g l sin theta - c theta_dot + tau. The energy balance
  dE/dt = theta_dot Q' (eq. 4.162) is logged as `power` and `power_residual`.
parameters:
  m: {value: 1.0, unit: kg, description: mass of the bob}
  l: {value: 1.0, unit: m, description: length of the rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
  c: {value: 0.2, unit: N m s/rad, description: viscous friction coefficient at the pivot}
  tau_amplitude: {value: 0.0, unit: N m, description: amplitude of the input torque}
  omega: {value: 2.0, unit: rad/s, description: angular frequency of the input torque}
coordinates:
  theta: {initial: 1.0, rate: 0.0, unit: rad, description: angle of the rod from the downward vertical}
inputs:
  tau: tau_amplitude*sin(omega*t)
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot + tau
outputs:
  friction_torque: -c*theta_dot
checks:
  expect:
    - name: friction_only_takes_energy   # with tau = 0, dE/dt = theta_dot Q = -c theta_dot^2 <= 0 (eq. 4.162)
      quantity: power
      reduction: max
      below: 0
    - name: energy_never_above_the_start # E(0) = m g l (1 - cos 1) = 4.50963 J
      quantity: E
      reduction: max
      below: 4.5096344
    - name: energy_dissipated
      quantity: E
      reduction: final
      below: 1.0
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 20.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
