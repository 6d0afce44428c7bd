# expect: 10:10: the initial value of coordinate `theta`: expected a number or an expression of the parameters, got the text `0.5 rad`
# hint: a unit goes in the long form: `theta: {initial: 0.5, unit: rad}`
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
coordinates:
  theta: 0.5 rad
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
simulate:
  duration: 10.0
  dt: 0.01
