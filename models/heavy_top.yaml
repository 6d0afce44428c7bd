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

simulate:
  duration: 5.0
  dt: 0.005
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
