# expect: 9:43: a spherical joint has no `coordinates`: it turns about its point by a quaternion
# hint: give its start under `initial: {zyx: [phi, theta, psi], angular_velocity: [wx, wy, wz]}`
mechc: 1
name: top
parameters: {m: 1.0}
coordinates: {phi: 0, theta: 0.3, psi: 0}
bodies:
  top:
    joint: {type: spherical, coordinates: [phi, theta, psi]}
    mass: m
    centre_of_mass: [0, 0, 0.1]
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
simulate: {duration: 1.0, dt: 0.01}
