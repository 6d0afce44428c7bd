# expect: 9:13: the matrix must be 3 x 3 (n x n over the DOF: u, v, r); got 2 x 2
mechc: 1
name: boat_with_a_small_added_mass
vehicle:
  dof: [u, v, r]
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
  added_mass:
    matrix: [[0.1, 0.0], [0.0, 0.2]]
simulate: {duration: 1.0, dt: 0.1}
