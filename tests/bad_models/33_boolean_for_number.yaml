# expect: 11:20: expected a number or an expression of the parameters, got the boolean `true`
# hint: YAML reads `true` and `false` as booleans
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: true, rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot
outputs:
  bob_x: l*sin(theta)
simulate:
  duration: 10.0
  dt: 0.01
