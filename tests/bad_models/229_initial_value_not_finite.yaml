# expect: 12:20: `initial` of coordinate `theta` = `acos(start/l)` is not a finite number: it is not a real number
# hint: it is evaluated at the parameters' values (l = 1, start = 1.5)
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
  start: {value: 1.5, unit: m, description: height of the bob above its lowest point (at most 2 l)}
coordinates:
  theta: {initial: acos(start/l), rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot
simulate:
  duration: 10.0
  dt: 0.01
