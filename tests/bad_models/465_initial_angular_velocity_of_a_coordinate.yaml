# expect: 12:42: an initial attitude or angular velocity may use only parameters and the constants `pi` and `e`, not `x`
# hint: initial values are numbers or expressions of the parameters
mechc: 1
name: drone
parameters: {m: 1.0}
coordinates: {x: 0, y: 0, z: 0}
bodies:
  frame:
    joint:
      type: free
      coordinates: [x, y, z]
      initial: {angular_velocity: [0, 0, x]}
    mass: m
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
simulate: {duration: 1.0, dt: 0.01}
