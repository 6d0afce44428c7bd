# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: heavy_top
description: >
  A symmetric heavy top on a spherical joint (quaternion attitude, no dummy bodies): the tip
  is fixed at the origin, the centre of mass a distance l up the symmetry axis, started tilted
  by theta0 and spinning fast about that axis. E, the vertical angular momentum L_z and the
  spin component omega_3 are conserved (notes sec. 3.9, Lagrange top).

parameters:
  m: {value: 1.0, unit: kg}
  l: {value: 0.1, unit: m, description: tip to centre of mass}
  g: {value: 9.81, unit: m/s^2}
  A: {value: 0.002, unit: kg m^2, description: transverse moment about the centre of mass}
  C: {value: 0.004, unit: kg m^2, description: moment about the symmetry axis}
  theta0: {value: 0.5, unit: rad, description: initial tilt of the symmetry axis}
  spin: {value: 50.0, unit: rad/s}

bodies:
  top:
    parent: world
    joint:
      type: spherical
      initial: {zyx: [0, theta0, 0], angular_velocity: [0, 0, spin]}
    mass: m
    centre_of_mass: [0, 0, l]
    inertia: {about: centre_of_mass, moments: [A, A, C]}
    shape: {type: cylinder, radius: 0.04, length: 0.02}
gravity: [0, 0, -g]

points:
  tip_of_axis: {body: top, position: [0, 0, 2*l]}

checks:
  expect:
    - name: energy_conserved              # E = C spin^2/2 + m g l cos(theta0) = 5.8609 J; rtol 5e-9
      quantity: E
      reduction: drift
      below: 3.0e-8
    - name: vertical_momentum_conserved   # L_z = e_z . R diag(A + m l^2, A + m l^2, C) w = C spin cos(theta0) (sec. 3.9)
      quantity: >-
        (A + m*l**2)*(2*(top_qx*top_qz - top_qw*top_qy)*top_wx + 2*(top_qy*top_qz + top_qw*top_qx)*top_wy)
        + C*(1 - 2*(top_qx**2 + top_qy**2))*top_wz
      equals: C*spin*cos(theta0)
      rtol: 5.0e-9
    - name: spin_conserved                # A1 = A2: Euler's third equation gives C w3_dot = 0
      quantity: top_wz
      equals: spin
      rtol: 1.0e-10
    - name: upper_turning_point           # released with theta_dot = 0: theta0 is the smallest tilt, tip z = 2 l cos(theta0)
      quantity: tip_of_axis_z
      reduction: max
      equals: 2*l*cos(theta0)
      atol: 1.0e-9
    # The lower turning point u1 = cos(theta1) (theta1 = 68.33 deg): E, L_z conserved and theta_dot = 0 give
    # 2 A' m g l (1 - u^2) = (C spin)^2 (u0 - u), A' = A + m l^2; u1 the root other than u0 = cos(theta0).
    # Rows 5 ms apart miss the turning point by at most 1/2 |z_ddot| (2.5 ms)^2 < 5e-5 m (above it: a minimum).
    - name: lower_turning_point
      quantity: tip_of_axis_z
      reduction: min
      equals: >-
        2*l*((C*spin)**2 - sqrt((C*spin)**4 - 8*(A + m*l**2)*m*g*l*((C*spin)**2*cos(theta0) - 2*(A + m*l**2)*m*g*l)))
        /(4*(A + m*l**2)*m*g*l)
      atol: 5.0e-5
    - name: unit_quaternion               # |q| = 1, kept by projection after every step (round-off)
      quantity: top_quaternion_norm
      equals: 1
      rtol: 0
      atol: 1.0e-14
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-9}
simulate:
  duration: 5.0
  dt: 0.005
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
