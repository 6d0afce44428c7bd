# expect: 14:54: `axis` may use only parameters and the constants `pi` and `e`, not `theta`
# hint: a joint axis is fixed in its frame: the motion belongs in the joint coordinate
mechc: 1
name: tilted_pendulum
parameters:
  m: 1.0
  l: 0.5
  g: 9.81
  tilt: 0.3
coordinates:
  theta: {initial: 0.1, unit: rad}
bodies:
  bob:
    joint: {type: revolute, axis: [0, sin(tilt), cos(theta)], coordinate: theta}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate:
  duration: 10.0
  dt: 0.01
