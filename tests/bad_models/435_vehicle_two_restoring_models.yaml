# expect: 9:30: `buoyancy` and `metacentric_height` are two models of the restoring forces; give one
# hint: the metacentric form (small angles, W = B) needs only `gravity` and the heights
mechc: 1
name: ship_with_two_restoring_models
vehicle:
  dof: [u, v, p, r]
  mass: 1000.0
  inertia: [100.0, 0.0, 400.0]
  restoring: {gravity: 9.81, buoyancy: 9810.0, metacentric_height: 0.5}
simulate: {duration: 1.0, dt: 0.1}
