# expect: 9:21: `w` is not a state of this 3-DOF horizontal vehicle
# hint: initial values are given for `x`, `y`, `psi`, `u`, `v`, `r`
mechc: 1
name: boat_with_heave
vehicle:
  dof: [u, v, r]
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
  initial: {u: 1.0, w: 0.5}
simulate: {duration: 1.0, dt: 0.1}
