# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: puck_on_incline
description: >
  A puck (a flat cylinder) sliding without friction on a plane tilted by alpha about the
  world x axis, held by a spring of stiffness k from its centre to the origin. A planar
  joint gives the in-plane position (x, y) and the spin angle theta about the plane's
  normal; the joint frame is the tilted plane (axis-angle orientation, eq. 2.56). Gravity
  pulls along the plane's -y with g sin(alpha), so x and y oscillate with
  omega = sqrt(k/m) about (0, -m g sin(alpha)/k) and the spin rate is constant.
parameters:
  m: {value: 0.4, unit: kg}
  r: {value: 0.05, unit: m, description: puck radius}
  h: {value: 0.02, unit: m, description: puck thickness}
  k: {value: 10.0, unit: N/m, description: spring stiffness}
  alpha: {value: 0.3, unit: rad, description: tilt of the plane}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  x: {initial: 0.2, rate: 0.0, unit: m, description: across the slope}
  y: {initial: 0.0, rate: 0.3, unit: m, description: up the slope}
  theta: {initial: 0.0, rate: 4.0, unit: rad, description: spin about the plane normal}
bodies:
  puck:
    joint: {type: planar, coordinates: [x, y, theta]}
    orientation: {axis: [1, 0, 0], angle: alpha}
    mass: m
    inertia: shape
    shape: {type: cylinder, radius: r, length: h, axis: z}
gravity: [0, 0, -g]
lagrangian:
  potential: k/2*(x**2 + y**2)
points:
  centre: {body: puck, position: [0, 0, 0]}
  rim: {body: puck, position: [r, 0, 0]}
checks:
  expect:
    - name: spin_rate_constant        # no torque about the normal: theta_dot stays 4
      quantity: theta_dot
      equals: 4
      rtol: 1.0e-8
    - name: oscillates_across         # omega = sqrt(k/m), x(0) = 0.2 at rest across the slope
      quantity: x
      equals: 0.2*cos(sqrt(k/m)*t)
      atol: 1.0e-6
    - name: oscillates_about_the_sag  # about y* = -m g sin(alpha)/k, with y(0) = 0, y_dot(0) = 0.3
      quantity: y
      equals: -m*g*sin(alpha)/k*(1 - cos(sqrt(k/m)*t)) + 0.3/sqrt(k/m)*sin(sqrt(k/m)*t)
      atol: 1.0e-6
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 5.0
  dt: 0.01
