# expect: 9:12: a quaternion attitude does not combine with `constraints` yet
mechc: 1
name: top
parameters: {m: 1.0}
coordinates: {s: 0}
bodies:
  top:
    parent: world
    joint: {type: spherical}
    mass: m
    centre_of_mass: [0, 0, 0.1]
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
lagrangian: {kinetic: 0.5*s_dot**2}
constraints:
  - {name: c, holonomic: s}
simulate: {duration: 1.0, dt: 0.01}
