# expect: 10:3: force on unknown coordinate `X`
# hint: a vehicle's forces are given in body axes under `vehicle: forces:` (X, Y, Z, K, M, N)
mechc: 1
name: boat_pushed_from_outside
vehicle:
  dof: [u, v, r]
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
forces:
  X: 1.0
simulate: {duration: 1.0, dt: 0.1}
