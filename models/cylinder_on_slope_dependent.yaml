# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: cylinder_on_slope_dependent
description: >
  A cylinder rolling without slipping down a slope, notes Example 15, Solution II:
  dependent coordinates q1 = x (contact point along the slope) and q2 = theta
  (rolling angle), eq. 4.100, with the constraint f = q1 - r q2 = 0 (eq. 4.101) and
  L = 1/2 m q1_dot^2 + 1/2 m r^2 q2_dot^2 - m g (ell - q1) sin(alpha) (eq. 4.103).
  Then q2_ddot = g sin(alpha) / (2 r) (eq. 4.108) and the multiplier `no_slip` is
  lambda = -m g sin(alpha) / 2 (eq. 4.107). Same parameters as cylinder_on_slope.yaml.
parameters:
  m: {value: 2.0, unit: kg, description: mass of the cylinder}
  r: {value: 0.1, unit: m, description: radius of the cylinder}
  ell: {value: 3.0, unit: m, description: length of the slope}
  alpha: {value: 0.3, unit: rad, description: angle of the slope from the horizontal}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  q1: {initial: 0.0, rate: 0.0, unit: m, description: position of the contact point along the slope}
  q2: {initial: 0.0, rate: 0.0, unit: rad, description: rolling angle of the cylinder}
lagrangian:
  kinetic: 0.5*m*q1_dot**2 + 0.5*m*r**2*q2_dot**2
  potential: m*g*(ell - q1)*sin(alpha)
constraints:
  - name: no_slip
    holonomic: q1 - r*q2
checks:
  outcome: {stop: end_of_slope, between: [2.03, 2.04]}
  expect:
    - name: lambda_eq_4_107           # the no-slip force: lambda = -m g sin(alpha)/2 at every row
      quantity: no_slip
      equals: -m*g*sin(alpha)/2
      rtol: 1.0e-6
    - name: rolls_as_eq_4_108         # q2_ddot = g sin(alpha)/(2 r)
      quantity: q2
      equals: g*sin(alpha)/(4*r)*t**2
      rtol: 1.0e-6
      atol: 1.0e-8
    - name: no_slip_kept
      quantity: no_slip_position_residual
      reduction: max_abs
      below: 1.0e-8
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-8
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
  stop_when:
    - name: end_of_slope
      expression: ell - q1
      direction: falling
