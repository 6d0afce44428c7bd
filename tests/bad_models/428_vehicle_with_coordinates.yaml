# expect: 5:1: a vehicle model has the states η and ν of its `vehicle:` section, not `coordinates`
# hint: remove `coordinates:`; give initial values in `vehicle: initial:`
mechc: 1
name: vehicle_with_coordinates
coordinates:
  s: 0.0
vehicle:
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
simulate: {duration: 1.0, dt: 0.1}
