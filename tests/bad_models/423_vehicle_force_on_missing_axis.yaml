# expect: 11:5: force on the axis `Z` of the velocity `w`, which this 4-DOF surge-sway-roll-yaw vehicle does not have
# hint: its axes are `X`, `Y`, `K`, `N`; remove the force or add the DOF
mechc: 1
name: ship_pushed_down
vehicle:
  dof: [u, v, p, r]
  mass: 1000.0
  inertia: [100.0, 0.0, 400.0]
  forces:
    X: 10.0
    Z: 50.0
simulate: {duration: 1.0, dt: 0.1}
