# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: energy_shaping_underactuated
description: >
  Notes Example 20: as Example 19 but only F1 acts (G = [1, 0]^T). The desired energy
  H_d = T + K1/2 (q1 - q1s)^2 + K/2 (q2 - q1 - l0)^2 (eq. 4.207) matches (4.208), and
  mechc derives F1 = -K1 (q1 - q1s); the plant's damping stays (D_d = D).
parameters:
  m1: 1.0
  m2: 2.0
  K: 10.0
  l0: 1.0
  d1: 0.2
  d2: 0.1
  d12: 0.3
  K1: 4.0
  q1s: 0.5
coordinates:
  q1: 0.0
  q2: 1.5
hamiltonian:
  H: p_q1**2/(2*m1) + p_q2**2/(2*m2) + K/2*(q2 - q1 - l0)**2
  D: [[d1 + d12, -d12], [-d12, d2 + d12]]
controller:
  ida_pbc:
    G: [[1], [0]]
    controls: [F1]
    V_d: K1/2*(q1 - q1s)**2 + K/2*(q2 - q1 - l0)**2
    equilibrium: {q1: q1s, q2: q1s + l0}
checks:
  expect:
    - name: reaches_q1_star           # matched (eq. 4.208): F1 = -K1 (q1 - q1s) brings q1 to q1s
      quantity: q1
      reduction: final
      equals: q1s
      atol: 1.0e-2
    - name: spring_relaxes            # and the unactuated mass to q1s + l0
      quantity: q2 - q1
      reduction: final
      equals: l0
      atol: 1.0e-2
    - name: desired_energy_nonnegative
      quantity: H_d
      reduction: min
      above: 0
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 60.0
  dt: 0.01
  integrator: discrete_gradient
  step: 0.01
