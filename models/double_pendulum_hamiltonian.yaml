# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: double_pendulum_hamiltonian
description: >
  The double pendulum of models/double_pendulum.yaml (notes Example 5, eq. 2.102:
  theta1 from the downward vertical, theta2 relative to the first rod) written as an
  explicit Hamiltonian H = 1/2 p^T M(q)^-1 p + V(q) (eqs. 4.141, 4.191). M is the mass
  matrix of T = 1/2 qdot^T M qdot; its inverse is written in closed form as the
  adjugate over the determinant, so that the discrete-gradient integrator can use H.
parameters:
  m1: {value: 1.0, unit: kg, description: mass of the first bob}
  m2: {value: 1.0, unit: kg, description: mass of the second bob}
  l1: {value: 1.0, unit: m, description: length of the first rod}
  l2: {value: 1.0, unit: m, description: length of the second rod}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  theta1: {initial: 1.5, unit: rad, description: first rod from the downward vertical}
  theta2: {initial: 0.5, unit: rad, description: second rod relative to the first}
definitions:
  x1: l1*sin(theta1)
  y1: -l1*cos(theta1)
  x2: x1 + l2*sin(theta1 + theta2)
  y2: y1 - l2*cos(theta1 + theta2)
  # mass matrix M(q) of T = 1/2 qdot^T M qdot
  M11: (m1 + m2)*l1**2 + m2*l2**2 + 2*m2*l1*l2*cos(theta2)
  M12: m2*l2**2 + m2*l1*l2*cos(theta2)
  M22: m2*l2**2
  detM: M11*M22 - M12**2
  # M^-1 = adj(M) / det(M)
  Minv11: M22/detM
  Minv12: -M12/detM
  Minv22: M11/detM
hamiltonian:
  momenta: {theta1: 0.0, theta2: 0.0}
  H: 0.5*(Minv11*p_theta1**2 + 2*Minv12*p_theta1*p_theta2 + Minv22*p_theta2**2) + m1*g*y1 + m2*g*y2
outputs:
  bob1_x: x1
  bob1_y: y1
  bob2_x: x2
  bob2_y: y2
checks:
  expect:
    - name: energy_conserved          # the discrete gradient keeps H to its quadrature error
      quantity: H
      reduction: drift
      below: 1.0e-10
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7, time_tolerance: 0.001}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: discrete_gradient
  step: 0.001
