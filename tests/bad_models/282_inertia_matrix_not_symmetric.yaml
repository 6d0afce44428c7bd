# expect: 13:31: the inertia matrix is not symmetric: entry (2, 1) is `0.2` but (1, 2) is `-0.2`
# hint: an inertia matrix is symmetric (eq. 3.36): write the same expression in both
mechc: 1
name: skewed_inertia
parameters: {m: 1.0}
coordinates: {q: 0.0}
bodies:
  block:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    inertia:
      about: centre_of_mass
      matrix: [[1, -0.2, 0], [0.2, 1, 0], [0, 0, 1]]
simulate: {duration: 1.0, dt: 0.01}
