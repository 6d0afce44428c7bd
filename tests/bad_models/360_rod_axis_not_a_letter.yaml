# expect: 13:41: unknown axis `1.0`
# hint: choose one of: x, y, z
mechc: 1
name: rod_with_a_numeric_axis
description: A rod whose shape axis was written as a number; the mass-property check must not read it.
parameters: {m: 1.0, l: 1.0, g: 9.81}
coordinates: {q: 0.3}
bodies:
  rod:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    inertia: shape
    shape: {type: rod, length: l, axis: 1.0}
gravity: [0, -g, 0]
simulate: {duration: 1.0, dt: 0.01}
