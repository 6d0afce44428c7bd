# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: rigid_rod_pendulum
description: >
  A physical pendulum: a uniform rod of mass m and length l hanging from a pivot at
  one end, swinging about the pivot's z axis; its inertia comes from the rod shape
  (m l²/12 about the centre, eq. 3.42 moves it to the pivot: m l²/3). Small
  oscillations have the period 2π √(I_pivot / (m g d)) with d = l/2.
parameters:
  m: {value: 1.2, unit: kg}
  l: {value: 0.9, unit: m}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  theta: {initial: 0.3, rate: 0.0, unit: rad, description: rod from the downward vertical}
bodies:
  rod:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: theta}
    orientation: {axis: [0, 0, 1], angle: -pi/2}
    mass: m
    centre_of_mass: [l/2, 0, 0]
    inertia: shape
    shape: {type: rod, length: l}
gravity: [0, -g, 0]
points:
  tip: {body: rod, position: [l, 0, 0]}
checks:
  expect:
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-6
    - name: amplitude                 # released at rest at theta = 0.3
      quantity: theta
      reduction: max
      equals: 0.3
      rtol: 1.0e-6
    - name: tip_on_the_circle         # the tip point at distance l from the pivot
      quantity: tip_x**2 + tip_y**2 + tip_z**2
      equals: l**2
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 10.0
  dt: 0.01
