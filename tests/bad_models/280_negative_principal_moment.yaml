# expect: 13:41: the inertia of `wheel` about its centre of mass is not positive semi-definite: its principal moments are -0.01, 0.02, 0.02
# hint: a moment of inertia ∫ (y² + z²) dm is never negative
mechc: 1
name: wheel_with_a_negative_moment
description: A wheel on an axle whose moment about the axle was typed with a sign slip.
parameters: {m: 2.0, g: 9.81}
coordinates: {q: 0.0}
bodies:
  wheel:
    joint: {type: revolute, axis: [1, 0, 0], coordinate: q}
    mass: m
    inertia:
      {about: centre_of_mass, moments: [-0.01, 0.02, 0.02]}
gravity: [0, 0, -g]
simulate: {duration: 1.0, dt: 0.01}
