# expect: 12:22: `navigation.origin.latitude` must be at most 90, got 91
mechc: 1
name: boat
parameters: {m: 1.0}
coordinates: {north: 0.0, east: 0.0, down: 0.0}
bodies:
  hull:
    joint: {type: free, coordinates: [north, east, down]}
    mass: m
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
navigation:
  origin: {latitude: 91.0, longitude: 10.39}
simulate: {duration: 1.0, dt: 0.01}
