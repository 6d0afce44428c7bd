# expect: 9:3: move without inertia together
# stage: derive
mechc: 1
name: coupled_coordinates_without_inertia
description: Only the sum of the two rates has inertia; their difference has none.
parameters:
  m: 1.0
coordinates:
  a: {initial: 0.0}
  b: {initial: 0.0}
lagrangian:
  kinetic: 0.5*m*(a_dot + b_dot)**2
  potential: 0.5*(a**2 + b**2)
simulate: {duration: 1.0, dt: 0.1}
