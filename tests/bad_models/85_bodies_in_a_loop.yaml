# expect: 9:13: bodies form a loop of parents: a -> b -> a
# hint: bodies form a tree: follow the parents of every body to `world` (closed loops need constraints)
mechc: 1
name: loop
parameters: {m: 1.0}
coordinates: {q1: 0.1, q2: 0.1}
bodies:
  a:
    parent: b
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m
  b:
    parent: a
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}
    mass: m
simulate: {duration: 1.0, dt: 0.01}
