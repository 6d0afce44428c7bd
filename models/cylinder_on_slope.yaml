# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: cylinder_on_slope
description: >
  A cylinder rolling without slipping down a slope, notes Example 15, Solution I:
  q = theta with x = r q (eq. 4.91), T = m r^2 q_dot^2 (eq. 4.93),
  V = m g (ell - r q) sin(alpha) (eq. 4.94), so q_ddot = g sin(alpha) / (2 r) (eq. 4.99).
  The model is valid only while 0 <= q <= ell/r: the run stops at the end of the slope.
parameters:
  m: {value: 2.0, unit: kg, description: mass of the cylinder}
  r: {value: 0.1, unit: m, description: radius of the cylinder}
  ell: {value: 3.0, unit: m, description: length of the slope}
  alpha: {value: 0.3, unit: rad, description: angle of the slope from the horizontal}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  q: {initial: 0.0, rate: 0.0, unit: rad, description: rolling angle of the cylinder}
lagrangian:
  kinetic: m*r**2*q_dot**2
  potential: m*g*(ell - r*q)*sin(alpha)
outputs:
  x: r*q
checks:
  outcome:                            # the run ends at the end of the slope, q = ell/r, at t = sqrt(4 ell/(g sin(alpha)))
    stop: end_of_slope
    between: [2.03, 2.04]
  expect:
    - name: rolls_as_eq_4_99          # q_ddot = g sin(alpha)/(2 r), from rest: q = g sin(alpha) t^2/(4 r)
      quantity: q
      equals: g*sin(alpha)/(4*r)*t**2
      rtol: 1.0e-8
      atol: 1.0e-10
    - name: reaches_the_end_in_time
      reduction: {time_of: end_of_slope}
      equals: sqrt(4*ell/(g*sin(alpha)))
      rtol: 1.0e-8
    - name: energy_conserved          # rolling without slipping does no work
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
      expression: ell/r - q
      direction: falling
