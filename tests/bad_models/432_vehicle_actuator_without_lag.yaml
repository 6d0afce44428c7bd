# expect: 10:43: the `time_constant` of actuator `rudder` must be > 0, got 0
# hint: a first-order lag needs T > 0 (a rate limit, a positive rate)
mechc: 1
name: ship_with_an_instant_rudder
vehicle:
  dof: [u, v, r]
  mass: 1000.0
  inertia: [100.0, 100.0, 400.0]
  actuators:
    rudder: {command: 0.1, time_constant: 0.0}
simulate: {duration: 1.0, dt: 0.1}
