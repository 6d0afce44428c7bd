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
simulate:
  duration: 20.0
  dt: 0.01
  integrator: implicit_midpoint
  step: 0.001
