# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: double_pendulum_ida_pbc
description: >
  The double pendulum (a 2-link manipulator with point masses, nonlinear M(q)) with a
  torque at each joint and IDA-PBC potential shaping plus damping injection (eq. 4.196):
  V_d = k1/2 (theta1 - a1)^2 + k2/2 (theta2 - a2)^2, D_d = diag(c1, c2). Simulated in
  (q, p) after the Legendre transform (M(q) q_dot = p solved in the kernel).
parameters:
  m1: 1.0
  m2: 1.0
  l1: 1.0
  l2: 1.0
  g: 9.81
  k1: 60.0
  k2: 30.0
  c1: 4.0
  c2: 2.0
  a1: 0.8
  a2: -0.4
coordinates:
  theta1: {initial: 0.0}
  theta2: {initial: 0.0}
definitions:
  vx1: l1*cos(theta1)*theta1_dot
  vy1: l1*sin(theta1)*theta1_dot
  vx2: vx1 + l2*cos(theta1 + theta2)*(theta1_dot + theta2_dot)
  vy2: vy1 + l2*sin(theta1 + theta2)*(theta1_dot + theta2_dot)
lagrangian:
  kinetic: 0.5*m1*(vx1**2 + vy1**2) + 0.5*m2*(vx2**2 + vy2**2)
  potential: -m1*g*l1*cos(theta1) - m2*g*(l1*cos(theta1) + l2*cos(theta1 + theta2))
formulation: hamiltonian
controller:
  ida_pbc:
    G: [[1, 0], [0, 1]]
    controls: [tau1, tau2]
    V_d: k1/2*(theta1 - a1)**2 + k2/2*(theta2 - a2)**2
    D_d: [[c1, 0], [0, c2]]
    equilibrium: {theta1: a1, theta2: a2}
checks:
  expect:
    - name: reaches_theta1_star       # potential shaping (eq. 4.196) settles at (a1, a2)
      quantity: theta1
      reduction: final
      equals: a1
      atol: 1.0e-3
    - name: reaches_theta2_star
      quantity: theta2
      reduction: final
      equals: a2
      atol: 1.0e-3
    - name: desired_energy_nonnegative
      quantity: H_d
      reduction: min
      above: 0
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 20.0
  dt: 0.01
  integrator: implicit_midpoint
  step: 0.005
