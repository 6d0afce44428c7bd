# expect: 9:60: a free joint with a quaternion attitude needs 3 coordinates [x, y, z], got 6
# hint: write `coordinates: [x, y, z]`, or `attitude: euler_zyx` with `coordinates: [x, y, z, phi, theta, psi]`
mechc: 1
name: drone
parameters: {m: 1.0}
coordinates: {x: 0, y: 0, z: 0, phi: 0, theta: 0, psi: 0}
bodies:
  frame:
    joint: {type: free, attitude: quaternion, coordinates: [x, y, z, phi, theta, psi]}
    mass: m
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
simulate: {duration: 1.0, dt: 0.01}
