# expect: 10:11: the mass of `bob` is negative (-0.5)
# hint: a mass is >= 0 (0 for a massless frame)
mechc: 1
name: negative_bob
parameters: {m: -0.5, l: 1.0, g: 9.81}
coordinates: {q: 0.3}
bodies:
  bob:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
simulate: {duration: 1.0, dt: 0.01}
