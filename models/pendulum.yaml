# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: pendulum
description: >
  Fixed pendulum, notes Example 1, Method 3: a point mass on a massless rod with
  L = 1/2 m l^2 theta_dot^2 - m g l (1 - cos theta) (eq. 1.19), which gives
  theta_ddot = -(g/l) sin theta (eq. 1.20).
parameters:
  m: {value: 1.0, unit: kg, description: mass of the bob}
  l: {value: 1.0, unit: m, description: length of the rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad, description: angle of the rod from the downward vertical}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
outputs:
  bob_x: l*sin(theta)
  bob_y: -l*cos(theta)
checks:                        # what every run must satisfy (mechc check); see README "Checks"
  expect:
    - name: energy_conserved          # no forces: E = T + V is constant (eq. 1.19)
      quantity: E
      reduction: drift
      below: 1.0e-8
    - name: amplitude                 # released at rest at theta = 0.5: the turning points are +-0.5
      quantity: theta
      reduction: max
      equals: 0.5
      rtol: 1.0e-8
    - name: swings_to_the_other_side  # the smallest row, dt = 0.01 apart: within A (omega dt)^2 / 2 = 2.5e-4 of -0.5
      quantity: theta
      reduction: min
      equals: -0.5
      atol: 3.0e-4
    - name: bob_on_the_circle         # the outputs are the bob at distance l from the pivot
      quantity: bob_x**2 + bob_y**2
      equals: l**2
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
