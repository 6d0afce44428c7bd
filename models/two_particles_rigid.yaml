# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: two_particles_rigid
description: >
  Two particles rigidly linked at a fixed distance a in 3D, notes Example 10:
  six Cartesian coordinates with the constraint
  (x1 - x2)^2 + (y1 - y2)^2 + (z1 - z2)^2 - a^2 = 0 (eq. 4.1), so 5 degrees of freedom,
  falling under gravity (z up). The distance is kept, the energy is conserved and the
  centre of mass falls freely; the multiplier `rod` is the rod's force per unit of the
  constraint gradient.
parameters:
  m1: {value: 1.0, unit: kg, description: mass of particle 1}
  m2: {value: 3.0, unit: kg, description: mass of particle 2}
  a: {value: 0.5, unit: m, description: distance between the particles}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration}
coordinates:
  x1: {initial: 0.0, rate: 0.0, unit: m}
  y1: {initial: 0.0, rate: -1.0, unit: m}
  z1: {initial: 0.0, rate: 2.0, unit: m}
  x2: {initial: 0.5, rate: 0.0, unit: m}
  y2: {initial: 0.0, rate: 1.0, unit: m}
  z2: {initial: 0.0, rate: 3.0, unit: m}
lagrangian:
  kinetic: 0.5*m1*(x1_dot**2 + y1_dot**2 + z1_dot**2) + 0.5*m2*(x2_dot**2 + y2_dot**2 + z2_dot**2)
  potential: m1*g*z1 + m2*g*z2
constraints:
  - name: rod
    holonomic: (x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2 - a**2
outputs:
  distance: sqrt((x1 - x2)**2 + (y1 - y2)**2 + (z1 - z2)**2)
checks:
  expect:
    - name: distance_kept             # eq. 4.1: |r1 - r2| = a
      quantity: distance
      equals: a
      rtol: 1.0e-8
    - name: centre_of_mass_falls_freely   # z_c(0) = 0, z_c_dot(0) = (m1 2 + m2 3)/(m1 + m2) = 2.75
      quantity: (m1*z1 + m2*z2)/(m1 + m2)
      equals: 2.75*t - g*t**2/2
      rtol: 1.0e-8
      atol: 1.0e-8
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-7
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
