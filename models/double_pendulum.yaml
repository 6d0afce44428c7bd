# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: double_pendulum
description: >
  Two point masses on massless rods in the vertical plane, with the geometry of
  notes Example 5 (eq. 2.102): theta1 is the angle of the first rod from the
  downward vertical and theta2 the angle of the second rod relative to the first.
  T and V are written from the bobs' Cartesian velocities and heights.
parameters:
  m1: {value: 1.0, unit: kg, description: mass of the first bob}
  m2: {value: 1.0, unit: kg, description: mass of the second bob}
  l1: {value: 1.0, unit: m, description: length of the first rod}
  l2: {value: 1.0, unit: m, description: length of the second rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  theta1: {initial: 1.5, rate: 0.0, unit: rad, description: first rod from the downward vertical}
  theta2: {initial: 0.5, rate: 0.0, unit: rad, description: second rod relative to the first}
definitions:
  x1: l1*sin(theta1)
  y1: -l1*cos(theta1)
  x2: x1 + l2*sin(theta1 + theta2)
  y2: y1 - l2*cos(theta1 + theta2)
  vx1: l1*cos(theta1)*theta1_dot
  vy1: l1*sin(theta1)*theta1_dot
  vx2: vx1 + l2*cos(theta1 + theta2)*(theta1_dot + theta2_dot)
  vy2: vy1 + l2*sin(theta1 + theta2)*(theta1_dot + theta2_dot)
lagrangian:
  kinetic: 0.5*m1*(vx1**2 + vy1**2) + 0.5*m2*(vx2**2 + vy2**2)
  potential: m1*g*y1 + m2*g*y2
outputs:
  bob1_x: x1
  bob1_y: y1
  bob2_x: x2
  bob2_y: y2
checks:
  expect:
    - name: energy_conserved          # RK4 at step 1e-3: the energy error is O(step^4)
      quantity: E
      reduction: drift
      below: 1.0e-6
    - name: rods_keep_their_length
      quantity: sqrt((bob2_x - bob1_x)**2 + (bob2_y - bob1_y)**2)
      equals: l2
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7, time_tolerance: 0.001}
simulate:
  duration: 10.0
  dt: 0.001
  integrator: rk4
  step: 0.001
