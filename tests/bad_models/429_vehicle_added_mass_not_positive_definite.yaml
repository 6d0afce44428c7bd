# expect: 10:13: M_RB + M_A is not positive definite (its symmetric part)
# hint: M_A = -[X_udot ...] has positive diagonal entries for a body in a fluid: check the signs
mechc: 1
name: boat_with_added_mass_of_the_wrong_sign
vehicle:
  dof: [u, v, r]
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
  added_mass:
    matrix: [[-2.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.5]]
simulate: {duration: 1.0, dt: 0.1}
