# expect: 11:13: `offset` needs 3 components [x, y, z], got 2
# hint: write a list of three expressions, e.g. `[0, 0, l]`
mechc: 1
name: arm
parameters: {m: 1.0}
coordinates: {q: 0.1}
bodies:
  link:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    offset: [1, 0]
simulate: {duration: 1.0, dt: 0.01}
