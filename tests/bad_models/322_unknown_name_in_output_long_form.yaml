# expect: 14:27: unknown name `xx`
# hint: did you mean `x`?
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
  stretch: {expression: 2*xx, unit: m}
simulate:
  duration: 1.0
  dt: 0.01
