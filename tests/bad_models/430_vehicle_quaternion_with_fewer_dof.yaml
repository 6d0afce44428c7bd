# expect: 7:13: a 4-DOF surge-sway-roll-yaw vehicle turns about fixed axes and has no quaternion attitude
# hint: remove `attitude:`; its angles are states
mechc: 1
name: ship_with_a_quaternion
vehicle:
  dof: [u, v, p, r]
  attitude: quaternion
  mass: 1000.0
  inertia: [100.0, 0.0, 400.0]
simulate: {duration: 1.0, dt: 0.1}
