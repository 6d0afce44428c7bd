# expect: 12:3: coordinate `y` has no inertia
# hint: the kinetic energy must depend on `y_dot`
# stage: derive
mechc: 1
name: coordinate_without_inertia
description: The kinetic energy forgets the rate of y, so the mass matrix is singular.
parameters:
  m: 1.0
  k: 2.0
coordinates:
  x: {initial: 0.1}
  y: {initial: 0.0}
lagrangian:
  kinetic: 0.5*m*x_dot**2
  potential: 0.5*k*(x**2 + y**2)
simulate: {duration: 1.0, dt: 0.1}
