# expect: 9:13: unknown body `lnk1`
# hint: did you mean `link1`?
mechc: 1
name: arm
parameters: {m: 1.0, l: 1.0}
coordinates: {q1: 0.1, q2: 0.2}
bodies:
  link2:
    parent: lnk1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q2}
    mass: m
  link1:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q1}
    mass: m
    centre_of_mass: [l, 0, 0]
simulate: {duration: 1.0, dt: 0.01}
