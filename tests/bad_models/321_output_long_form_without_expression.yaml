# expect: 14:3: missing required field `expression` in output `pull`
# hint: add the logged expression, e.g. `{expression: 2*x, unit: m}`, or write only the expression
mechc: 1
name: spring_outputs
parameters:
  m: 1.0
  k: 4.0
coordinates:
  x: {initial: 0.2, unit: m}
lagrangian:
  kinetic: 0.5*m*x_dot**2
  potential: 0.5*k*x**2
outputs:
  pull: {unit: N}
simulate:
  duration: 1.0
  dt: 0.01
