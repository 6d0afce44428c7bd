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
checks:
  expect:
    - name: kinetic_energy_conserved      # torque free: T = 1/2 w.I w = (10 + 20*15^2 + 26)/2 = 2268 J (Euler's eqs.)
      quantity: T
      equals: (I1*1**2 + I2*15**2 + I3*1**2)/2
      rtol: 1.0e-9
    - name: angular_momentum_conserved    # |L| = |I w| = sqrt(10^2 + 300^2 + 26^2) = 301.2906 kg m^2/s
      quantity: sqrt((I1*body_wx)**2 + (I2*body_wy)**2 + (I3*body_wz)**2)
      equals: sqrt((I1*1)**2 + (I2*15)**2 + (I3*1)**2)
      rtol: 1.0e-9
    - name: unit_quaternion               # |q| = 1, kept by projection after every step (round-off)
      quantity: body_quaternion_norm
      equals: 1
      rtol: 0
      atol: 1.0e-14
    - name: intermediate_axis_spin_reverses   # Dzhanibekov flip: w_y turns from +15 to below -14 rad/s
      quantity: body_wy
      reduction: min
      below: -14.0
    - name: centre_of_mass_at_rest        # no force: the centre of mass stays where it started
      quantity: sqrt(x**2 + y**2 + z**2)
      reduction: max
      below: 1.0e-12
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.5, rtol: 1.0e-5, atol: 1.0e-7}
simulate:
  duration: 100.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-12
  atol: 1.0e-12
