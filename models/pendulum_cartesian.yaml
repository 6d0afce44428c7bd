# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: pendulum_cartesian
description: >
  Fixed pendulum, notes Example 1, Method 2: the bob's Cartesian coordinates
  q1 = x, q2 = y (y downwards) with the rod constraint f = sqrt(x^2 + y^2) - l = 0
  (eq. 1.12) and L = 1/2 m (x_dot^2 + y_dot^2) + m g y (eq. 1.13). The multiplier
  `rod` is the lambda of eqs. 1.14-1.18, lambda = -(m/l)(x_dot^2 + y_dot^2 + g y).
  The initial state is that of pendulum.yaml: theta = 0.5 rad at rest.
parameters:
  m: {value: 1.0, unit: kg, description: mass of the bob}
  l: {value: 1.0, unit: m, description: length of the rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  x: {initial: 0.479425538604203, rate: 0.0, unit: m, description: horizontal position of the bob}
  y: {initial: 0.8775825618903728, rate: 0.0, unit: m, description: depth of the bob below the pivot}
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2)
  potential: -m*g*y
constraints:
  - name: rod
    holonomic: sqrt(x**2 + y**2) - l
outputs:
  theta:
    expression: atan2(x, y)
    unit: rad
    description: angle of the rod from the downward vertical
checks:
  expect:
    - name: lambda_closed_form        # eq. 1.18: lambda = -(m/l)(x_dot^2 + y_dot^2 + g y)
      quantity: rod + (m/l)*(x_dot**2 + y_dot**2 + g*y)
      equals: 0
      atol: 1.0e-6
    - name: rod_pulls                 # lambda < 0 while the rod is in tension (sign convention of eq. 4.87)
      quantity: rod
      reduction: max
      below: 0
    - name: rod_length_kept           # f = sqrt(x^2 + y^2) - l (eq. 1.12), held by Baumgarte stabilisation
      quantity: rod_position_residual
      reduction: max_abs
      below: 1.0e-8
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-8
    - name: amplitude_as_pendulum_yaml
      quantity: theta
      reduction: max
      equals: 0.5
      rtol: 1.0e-6
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
