# expect: 11:6: the kinetic energy is not quadratic in the rates
# hint: needs T = ½ q̇ᵀ M(q) q̇
# stage: derive
mechc: 1
name: kinetic_energy_not_quadratic
parameters:
  m: 1.0
coordinates:
  x: {initial: 0.1}
lagrangian:
  L: 0.25*m*x_dot**4 - x**2
simulate: {duration: 1.0, dt: 0.1}
