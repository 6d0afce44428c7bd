# expect: 9:56: `attitude` belongs to a free joint, not to a revolute joint
# hint: a spherical joint always turns by a quaternion; remove `attitude`
mechc: 1
name: arm
parameters: {m: 1.0}
coordinates: {q: 0}
bodies:
  link:
    joint: {type: revolute, axis: [0, 0, 1], attitude: quaternion, coordinate: q}
    mass: m
    centre_of_mass: [1, 0, 0]
simulate: {duration: 1.0, dt: 0.01}
