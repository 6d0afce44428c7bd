# expect: 14:12: unknown body `hul`
# hint: did you mean `hull`?
mechc: 1
name: boat
parameters: {m: 1.0, g: 9.81}
coordinates: {north: 0.0, east: 0.0, down: 0.0}
bodies:
  hull:
    joint: {type: free, coordinates: [north, east, down]}
    mass: m
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
navigation:
  origin: {latitude: 63.43, longitude: 10.39}
  bodies: [hul]
simulate: {duration: 1.0, dt: 0.01}
