# expect: 10:53: the free joint of `box` starts at the Euler-angle singularity
# hint: start `theta` away from ±π/2
# stage: derive
mechc: 1
name: box_at_the_pole
parameters: {m: 1.0, a: 0.1, b: 0.3, c: 0.2}
coordinates: {x: 0, y: 0, z: 0, phi: 0, theta: 1.5707963267948966, psi: 0}
bodies:
  box:
    joint: {type: free, coordinates: [x, y, z, phi, theta, psi]}
    mass: m
    inertia: shape
    shape: {type: box, size: [a, b, c]}
simulate: {duration: 1.0, dt: 0.01}
