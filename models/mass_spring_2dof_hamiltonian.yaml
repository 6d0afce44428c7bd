# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: mass_spring_2dof_hamiltonian
description: >
  Notes Example 17: H = p1^2/(2 m1) + p2^2/(2 m2) + K/2 (q2 - q1 - l0)^2 (eq. 4.153),
  with the forces F1, F2 on the masses (eqs. 4.154-4.157).
parameters:
  m1: {value: 1.0, unit: kg}
  m2: {value: 2.0, unit: kg}
  K: {value: 10.0, unit: N/m}
  l0: {value: 1.0, unit: m}
  F1: {value: 0.0, unit: N}
  F2: {value: 0.0, unit: N}
coordinates:
  q1: {initial: 0.0, unit: m}
  q2: {initial: 1.5, unit: m}
hamiltonian:
  momenta: {q1: 0.0, q2: 0.0}
  H: p_q1**2/(2*m1) + p_q2**2/(2*m2) + K/2*(q2 - q1 - l0)**2
forces:
  q1: F1
  q2: F2
checks:
  expect:
    - name: energy_conserved          # implicit midpoint keeps a quadratic H exactly (up to the Newton tolerance)
      quantity: H
      reduction: drift
      below: 1.0e-10
    - name: momentum_conserved        # no external force (eqs. 4.154-4.157 with F = 0)
      quantity: p_q1 + p_q2
      reduction: max_abs
      below: 1.0e-10
    - name: stretch_oscillates        # as in mass_spring_2dof.yaml, with the midpoint rule phase error O(step^2)
      quantity: q2 - q1 - l0
      equals: 0.5*cos(sqrt(K*(m1 + m2)/(m1*m2))*t)
      atol: 1.0e-2
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 20.0
  dt: 0.01
  integrator: implicit_midpoint
  step: 0.001
