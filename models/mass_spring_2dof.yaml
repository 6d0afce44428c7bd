# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: mass_spring_2dof
description: >
  Two masses joined by a spring, notes Example 17 in Lagrangian form:
  L = 1/2 m1 q1_dot^2 + 1/2 m2 q2_dot^2 - 1/2 K (q2 - q1 - l0)^2 (eq. 4.150),
  with external forces F1 and F2 on the masses, so that
  m1 q1_ddot = K (q2 - q1 - l0) + F1 and m2 q2_ddot = -K (q2 - q1 - l0) + F2.
parameters:
  m1: {value: 1.0, unit: kg, description: first mass}
  m2: {value: 2.0, unit: kg, description: second mass}
  K: {value: 10.0, unit: N/m, description: spring stiffness}
  l0: {value: 1.0, unit: m, description: unstretched length of the spring}
  F1: {value: 0.0, unit: N, description: constant force on the first mass}
  F2: {value: 0.0, unit: N, description: constant force on the second mass}
coordinates:
  q1: {initial: 0.0, rate: 0.0, unit: m, description: position of the first mass}
  q2: {initial: 1.5, rate: 0.0, unit: m, description: position of the second mass}
lagrangian:
  kinetic: 0.5*m1*q1_dot**2 + 0.5*m2*q2_dot**2
  potential: 0.5*K*(q2 - q1 - l0)**2
forces:
  q1: F1
  q2: F2
outputs:
  spring_force: K*(q2 - q1 - l0)
checks:
  expect:
    - name: stretch_oscillates        # F = 0: q2 - q1 - l0 = 0.5 cos(omega t), omega^2 = K (m1 + m2)/(m1 m2)
      quantity: q2 - q1 - l0
      equals: 0.5*cos(sqrt(K*(m1 + m2)/(m1*m2))*t)
      atol: 1.0e-7
    - name: centre_of_mass_at_rest    # no external force: (m1 q1 + m2 q2)/(m1 + m2) stays at 1
      quantity: (m1*q1 + m2*q2)/(m1 + m2)
      reduction: drift
      below: 1.0e-8
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-7
    - name: spring_force_amplitude    # K times the initial stretch 0.5
      quantity: spring_force
      reduction: max
      equals: 0.5*K
      rtol: 1.0e-8
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 20.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
