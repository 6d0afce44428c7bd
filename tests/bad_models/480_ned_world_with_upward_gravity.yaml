# expect: 12:10: with `navigation` the world is North-East-Down (z points down), but gravity is [0, 0, -9.81]
# hint: gravity points down, along +z: write `gravity: [0, 0, g]`
mechc: 1
name: drone
parameters: {m: 1.0, g: 9.81}
coordinates: {north: 0.0, east: 0.0, down: 0.0}
bodies:
  frame:
    joint: {type: free, coordinates: [north, east, down]}
    mass: m
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
gravity: [0, 0, -g]
navigation:
  origin: {latitude: 63.43, longitude: 10.39}
simulate: {duration: 1.0, dt: 0.01}
