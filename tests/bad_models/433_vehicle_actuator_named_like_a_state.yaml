# expect: 10:5: actuator `psi` takes the name of the yaw angle
# hint: rename it, e.g. `psi_actuator`
mechc: 1
name: ship_with_a_psi_actuator
vehicle:
  dof: [u, v, r]
  mass: 1000.0
  inertia: [100.0, 100.0, 400.0]
  actuators:
    psi: {command: 0.1, time_constant: 1.0}
simulate: {duration: 1.0, dt: 0.1}
