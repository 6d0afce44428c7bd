# expect: 9:59: a free joint needs 6 coordinates [x, y, z, phi, theta, psi], got 3
# hint: write `coordinates: [x, y, z, phi, theta, psi]` with your coordinate names
mechc: 1
name: drone
parameters: {m: 1.0}
coordinates: {x: 0, y: 0, z: 0}
bodies:
  frame:
    joint: {type: free, attitude: euler_zyx, coordinates: [x, y, z]}
    mass: m
simulate: {duration: 1.0, dt: 0.01}
