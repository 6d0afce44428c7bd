# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: free_rigid_body_vehicle
description: >
  A torque-free rigid body as a 6-DOF vehicle with a unit-quaternion attitude (Poisson
  kinematics, eq. 2.88): I = diag(10, 20, 26) kg m^2 about its centre of mass, spun at
  omega0 = (1, 15, 1) rad/s, close to the intermediate (pitch) axis. The spin is unstable
  there, so the body flips over again and again (the Dzhanibekov effect); the Euler angles
  pass theta = +-90 deg without any singularity. Euler's equations keep
  T = 1/2 omega^T I omega = 2268 J and |L| = |I omega| = 301.2906 kg m^2/s.
parameters:
  m: {value: 1.0, unit: kg}
  Ixx: {value: 10.0, unit: kg m^2}
  Iyy: {value: 20.0, unit: kg m^2}
  Izz: {value: 26.0, unit: kg m^2}
vehicle:
  mass: m
  inertia: [Ixx, Iyy, Izz]
  initial: {p: 1.0, q: 15.0, r: 1.0}
outputs:
  L_norm: {expression: sqrt((Ixx*p)**2 + (Iyy*q)**2 + (Izz*r)**2), unit: kg m^2/s}
checks:
  expect:
    - name: kinetic_energy_conserved      # torque free: T = 1/2 w.I w = (10 + 20*15^2 + 26)/2 = 2268 J (Euler's eqs.)
      quantity: T
      equals: (Ixx*1**2 + Iyy*15**2 + Izz*1**2)/2
      rtol: 1.0e-9
    - name: angular_momentum_conserved    # |L| = |I w| = sqrt(10^2 + 300^2 + 26^2) = 301.2906 kg m^2/s
      quantity: L_norm
      equals: sqrt((Ixx*1)**2 + (Iyy*15)**2 + (Izz*1)**2)
      rtol: 1.0e-9
    - name: unit_quaternion               # Poisson kinematics (eq. 2.88) keeps |q| = 1
      quantity: quaternion_norm
      reduction: drift
      below: 1.0e-9
    - name: intermediate_axis_spin_reverses   # Dzhanibekov flip: q turns from +15 to below -14 rad/s
      quantity: q
      reduction: min
      below: -14.0
    - name: through_the_pole_upwards      # pitch within 1.5 deg of +90 deg, no Euler-angle singularity stop
      quantity: theta
      reduction: max
      above: 1.5446                       # 88.5 deg
    - name: through_the_pole_downwards
      quantity: theta
      reduction: min
      below: -1.5446
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.5, rtol: 1.0e-5, atol: 1.0e-7}
simulate:
  duration: 100.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-12
  atol: 1.0e-12
