# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: mass_spring_2dof_phs
description: >
  Notes Example 18: Example 17 with viscous friction d1, d2 to the floor and d12
  between the masses, as a port-Hamiltonian system in x = (p1, p2, q1, q2) (eq. 4.179),
  with the forces F1, F2 as port inputs (eqs. 4.180-4.183).
parameters:
  m1: {value: 1.0, unit: kg}
  m2: {value: 2.0, unit: kg}
  K: {value: 10.0, unit: N/m}
  l0: {value: 1.0, unit: m}
  d1: {value: 0.2, unit: N s/m}
  d2: {value: 0.1, unit: N s/m}
  d12: {value: 0.3, unit: N s/m}
inputs:
  F1: 0.0
  F2: 0.0
port_hamiltonian:
  states: {p1: 0.0, p2: 0.0, q1: 0.0, q2: 1.5}
  H: p1**2/(2*m1) + p2**2/(2*m2) + K/2*(q2 - q1 - l0)**2
  J: [[0, 0, -1, 0], [0, 0, 0, -1], [1, 0, 0, 0], [0, 1, 0, 0]]
  R: [[d1 + d12, -d12, 0, 0], [-d12, d2 + d12, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]
  g: [[1, 0], [0, 1], [0, 0], [0, 0]]
  inputs: [F1, F2]
checks:
  expect:
    - name: energy_only_dissipated    # F = 0: dH/dt = -dH^T R dH <= 0 (eq. 4.174)
      quantity: dH_dt
      reduction: max
      below: 1.0e-12
    - name: dissipated_power_nonnegative   # R is positive semi-definite
      quantity: dissipated_power
      reduction: min
      above: 0
    - name: comes_to_rest
      quantity: H
      reduction: final
      below: 0.05
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 20.0
  dt: 0.01
  integrator: discrete_gradient
  step: 0.01
