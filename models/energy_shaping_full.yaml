# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: energy_shaping_full
description: >
  Notes Example 19: the two masses of Example 18 (damping d1, d2, d12), both actuated;
  IDA-PBC with H_d = T + K1/2 (q1 - q1s)^2 + K2/2 (q2 - q2s)^2 (eq. 4.199) and
  damping D_d = diag(d1d, d2d); mechc derives the forces (4.203).
parameters:
  m1: 1.0
  m2: 2.0
  K: 10.0
  l0: 1.0
  d1: 0.2
  d2: 0.1
  d12: 0.3
  K1: 4.0
  K2: 6.0
  d1d: 2.0
  d2d: 3.0
  q1s: 0.5
  q2s: 2.0
coordinates:
  q1: 0.0
  q2: 1.5
hamiltonian:
  H: p_q1**2/(2*m1) + p_q2**2/(2*m2) + K/2*(q2 - q1 - l0)**2
  D: [[d1 + d12, -d12], [-d12, d2 + d12]]
controller:
  ida_pbc:
    G: [[1, 0], [0, 1]]
    controls: [F1, F2]
    V_d: K1/2*(q1 - q1s)**2 + K2/2*(q2 - q2s)**2
    D_d: [[d1d, 0], [0, d2d]]
    equilibrium: {q1: q1s, q2: q2s}
checks:
  expect:
    - name: reaches_q1_star           # IDA-PBC (eq. 4.203): the closed loop settles at q* = (q1s, q2s)
      quantity: q1
      reduction: final
      equals: q1s
      atol: 1.0e-3
    - name: reaches_q2_star
      quantity: q2
      reduction: final
      equals: q2s
      atol: 1.0e-3
    - name: desired_energy_decays     # H_d is a Lyapunov function with minimum 0 at q* (eq. 4.185)
      quantity: H_d
      reduction: final
      below: 1.0e-5
    - name: desired_energy_nonnegative
      quantity: H_d
      reduction: min
      above: 0
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 30.0
  dt: 0.01
  integrator: discrete_gradient
  step: 0.01
