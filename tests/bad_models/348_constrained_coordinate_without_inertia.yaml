# expect: 15:3: coordinate `y` has no inertia
# hint: the kinetic energy must depend on `y_dot`
# stage: derive
mechc: 1
name: constrained_coordinate_without_inertia
description: >
  The kinetic energy forgets y_dot. Without the constraint this is refused at the coordinate;
  with it, the matrix of the linear solve is the KKT matrix [[M, -G^T], [G, 0]], which is
  regular here, but the equations of motion need M itself positive definite.
parameters:
  m: 1.0
  k: 2.0
coordinates:
  x: {initial: 0.1}
  y: {initial: 0.0}
  z: {initial: 0.0}
lagrangian:
  kinetic: 0.5*m*x_dot**2 + 0.5*m*z_dot**2
  potential: 0.5*k*(x**2 + y**2)
constraints:
  - {name: tie, holonomic: z - x + 0.1}
simulate: {duration: 1.0, dt: 0.1}
