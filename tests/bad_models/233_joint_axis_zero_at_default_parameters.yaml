# expect: 15:35: `axis` is the zero vector at the default parameters
# hint: give a direction, e.g. `axis: [0, 0, 1]`
mechc: 1
name: tilted_pendulum
parameters:
  m: 1.0
  l: 0.5
  g: 9.81
  tilt: 0.0
coordinates:
  theta: {initial: 0.1, unit: rad}
bodies:
  bob:
    # the axis leans by `tilt` from y; tilt = 0 leaves nothing to turn about
    joint: {type: revolute, axis: [sin(tilt), 0, 0], coordinate: theta}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate:
  duration: 10.0
  dt: 0.01
