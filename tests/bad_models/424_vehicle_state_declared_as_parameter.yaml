# expect: 6:3: `r` is the yaw rate of the vehicle and cannot be declared as a parameter
# hint: rename the parameter, e.g. `r_parameter`
mechc: 1
name: vehicle_with_a_radius_named_r
parameters:
  r: 0.5
vehicle:
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
simulate: {duration: 1.0, dt: 0.1}
