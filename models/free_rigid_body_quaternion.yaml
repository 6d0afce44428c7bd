# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: free_rigid_body_quaternion
description: >
  A torque-free rigid body on a free joint with a quaternion attitude (issue 12): principal
  moments I = diag(10, 20, 26) kg m^2, started spinning mostly about the intermediate axis y
  with omega0 = (1, 15, 1) rad/s. The spin about the intermediate axis is unstable: the body
  flips over again and again (Dzhanibekov effect), passing through every attitude, pitch
  theta = +-90 deg included, with no singularity and no stop. T = 2268 J and
  |L| = sqrt(10^2 + 300^2 + 26^2) = 301.2906 kg m^2/s are conserved.
parameters:
  m: {value: 1.0, unit: kg}
  I1: {value: 10.0, unit: kg m^2}
  I2: {value: 20.0, unit: kg m^2}
  I3: {value: 26.0, unit: kg m^2}
coordinates:
  x: {initial: 0.0, rate: 0.0, unit: m}
  y: {initial: 0.0, rate: 0.0, unit: m}
  z: {initial: 0.0, rate: 0.0, unit: m}
bodies:
  body:
    joint:
      type: free
      coordinates: [x, y, z]      # quaternion attitude (the default with three coordinates)
      initial: {quaternion: [1, 0, 0, 0], angular_velocity: [1, 15, 1]}
    mass: m
    inertia: {about: centre_of_mass, moments: [I1, I2, I3]}
    shape: {type: box, size: [0.9, 0.6, 0.3]}
simulate:
  duration: 100.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-12
  atol: 1.0e-12
