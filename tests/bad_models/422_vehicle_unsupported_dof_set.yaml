# expect: 6:8: unsupported DOF set ['u', 'v', 'w']: mechc has the 6-DOF, 4-DOF (surge-sway-roll-yaw) and 3-DOF (horizontal) vehicles
# hint: write `dof: [u, v, w, p, q, r]`, `dof: [u, v, p, r]` or `dof: [u, v, r]` (each velocity once)
mechc: 1
name: vehicle_in_three_translations
vehicle:
  dof: [u, v, w]
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
simulate: {duration: 1.0, dt: 0.1}
