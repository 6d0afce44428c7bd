# expect: 14:16: the inertia of `plate` about its centre of mass breaks the triangle inequality I1 + I2 >= I3 of principal moments: 1, 1, 3 (1 + 1 < 3)
# hint: a rigid body's principal moments obey I1 + I2 >= I3
mechc: 1
name: impossible_plate
description: A plate whose moments were given as parameters; no body has moments 1, 1, 3.
parameters: {m: 1.0, Ix: 1.0, Iy: 1.0, Iz: 3.0}
coordinates: {q: 0.0}
bodies:
  plate:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    inertia:
      about: centre_of_mass
      moments: [Ix, Iy, Iz]
simulate: {duration: 1.0, dt: 0.01}
