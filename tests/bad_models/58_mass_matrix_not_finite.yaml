# expect: 11:12: the mass matrix is not finite at the initial state
# hint: check the initial values
# stage: derive
mechc: 1
name: mass_matrix_not_finite
parameters:
  m: 1.0
coordinates:
  r: {initial: 0.0, rate: 1.0}
lagrangian:
  kinetic: 0.5*m*r_dot**2/r
simulate: {duration: 1.0, dt: 0.1}
