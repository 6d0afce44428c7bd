# expect: 10:14: `inertia: shape` needs a `shape` to compute the inertia from
# hint: add e.g. `shape: {type: rod, length: l}`, or give `inertia: {about: ..., moments: [...]}`
mechc: 1
name: rod
parameters: {m: 1.0}
coordinates: {q: 0.1}
bodies:
  rod:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    inertia: shape
    mass: m
simulate: {duration: 1.0, dt: 0.01}
