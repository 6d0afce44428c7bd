# expect: 9:56: the `limits` of actuator `rudder` must be [lowest, highest] with lowest < highest, got [0.6, -0.6]
mechc: 1
name: ship_with_reversed_rudder_limits
vehicle:
  dof: [u, v, r]
  mass: 1000.0
  inertia: [100.0, 100.0, 400.0]
  actuators:
    rudder: {command: 0.1, time_constant: 1.0, limits: [0.6, -0.6]}
simulate: {duration: 1.0, dt: 0.1}
