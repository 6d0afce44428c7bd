# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: spherical_pendulum
description: >
  A 3D double pendulum with spatial rotations: a box hangs from a universal joint at
  the origin (swing about the world x axis by alpha, then about the swung y axis by
  beta), and a rod hangs from a revolute joint at the box's lower end whose axis is
  tilted out of the swing plane (axis-angle joint orientation). Gravity is -z. The
  angular velocities add along the tree (eq. 2.51) and the box's full inertia enters
  T through eq. 4.49.
parameters:
  m1: {value: 1.0, unit: kg}
  m2: {value: 0.5, unit: kg}
  a: {value: 0.2, unit: m, description: box edge}
  l1: {value: 1.0, unit: m}
  l2: {value: 0.7, unit: m}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  alpha: {initial: 0.6, rate: 0.3, unit: rad}
  beta: {initial: 0.2, rate: -0.5, unit: rad}
  gamma: {initial: 0.4, rate: 1.0, unit: rad}
bodies:
  gimbal:
    joint: {type: revolute, axis: [1, 0, 0], coordinate: alpha}
    mass: 0
  box:
    parent: gimbal
    joint: {type: revolute, axis: [0, 1, 0], coordinate: beta}
    mass: m1
    centre_of_mass: [0, 0, -l1]
    inertia: shape
    shape: {type: box, size: [a, a, 2*a]}
  rod:
    parent: box
    joint: {type: revolute, axis: [1, 0, 0], coordinate: gamma}
    offset: [0, 0, -l1]
    orientation: {axis: [0, 0, 1], angle: pi/6}
    mass: m2
    centre_of_mass: [0, 0, -l2/2]
    inertia: shape
    shape: {type: rod, length: l2, axis: z}
gravity: [0, 0, -g]
points:
  tip: {body: rod, position: [0, 0, -l2], acceleration: true}
checks:
  expect:
    - name: energy_conserved          # no forces, gravity only
      quantity: E
      reduction: drift
      below: 1.0e-6
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7}
simulate:
  duration: 10.0
  dt: 0.01
