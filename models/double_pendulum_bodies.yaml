# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: double_pendulum_bodies
description: >
  The system of double_pendulum.yaml built from bodies instead of hand-written T and V:
  two point masses on massless rods, theta1 of the first rod from the downward vertical,
  theta2 of the second relative to the first (notes Example 5, eq. 2.102), gravity -y.
parameters:
  m1: {value: 1.0, unit: kg, description: mass of the first bob}
  m2: {value: 1.0, unit: kg, description: mass of the second bob}
  l1: {value: 1.0, unit: m, description: length of the first rod}
  l2: {value: 1.0, unit: m, description: length of the second rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  theta1: {initial: 1.5, rate: 0.0, unit: rad, description: first rod from the downward vertical}
  theta2: {initial: 0.5, rate: 0.0, unit: rad, description: second rod relative to the first}
bodies:
  rod1:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: theta1}
    mass: m1
    centre_of_mass: [0, -l1, 0]
    shape: {type: sphere, radius: 0.05}
  rod2:
    parent: rod1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: theta2}
    offset: [0, -l1, 0]
    mass: m2
    centre_of_mass: [0, -l2, 0]
    shape: {type: sphere, radius: 0.05}
gravity: [0, -g, 0]
points:
  bob1: {body: rod1, position: [0, -l1, 0]}
  bob2: {body: rod2, position: [0, -l2, 0]}
checks:
  expect:
    - name: energy_conserved          # the same system as double_pendulum.yaml, T and V from the bodies
      quantity: E
      reduction: drift
      below: 1.0e-6
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7, time_tolerance: 0.001}
simulate:
  duration: 10.0
  dt: 0.001
  integrator: rk4
  step: 0.001
