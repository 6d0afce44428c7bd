# expect: 13:39: `tan(pi/2)` is at a pole of `tan` (its cosine is zero)
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta)) + tan(pi/2)*theta**2
forces:
  theta: -c*theta_dot
simulate:
  duration: 10.0
  dt: 0.01
