# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: pendulum_hamiltonian
description: >
  The simple pendulum by Method 4 of the notes (eqs. 1.21-1.22):
  H = p_theta^2 / (2 m l^2) + m g l (1 - cos theta), so that
  theta_dot = p_theta / (m l^2) and p_theta_dot = -m g l sin theta.
parameters:
  m: {value: 1.0, unit: kg}
  l: {value: 1.0, unit: m}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  theta: {initial: 0.5, unit: rad}
hamiltonian:
  momenta: {theta: 0.0}
  H: p_theta**2/(2*m*l**2) + m*g*l*(1 - cos(theta))
checks:
  expect:
    - name: energy_bounded            # Stormer-Verlet is symplectic: the energy error stays bounded, O(step^2)
      quantity: H
      reduction: drift
      below: 1.0e-5
    - name: amplitude                 # eqs. 1.21-1.22, released at rest at theta = 0.5
      quantity: theta
      reduction: max
      equals: 0.5
      rtol: 1.0e-4
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: stormer_verlet
  step: 0.001
