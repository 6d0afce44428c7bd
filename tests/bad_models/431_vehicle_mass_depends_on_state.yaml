# expect: 6:15: mass properties, added mass, linear and quadratic damping and restoring data are constants: `u` changes during the run
# hint: use parameters (and definitions of parameters) here; write state-dependent terms in `forces:`
mechc: 1
name: vehicle_whose_mass_grows_with_speed
vehicle:
  mass: 1.0 + u
  inertia: [1.0, 1.0, 1.0]
simulate: {duration: 1.0, dt: 0.1}
