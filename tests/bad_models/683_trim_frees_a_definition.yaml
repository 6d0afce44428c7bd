# expect: 28:10: `torque_limit` is not a state, input or parameter
# hint: `torque_limit` is a definition
mechc: 1
name: driven_pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
definitions:
  torque_limit: 2*m*g*l
inputs:
  tau: 0.0
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot + tau
outputs:
  height: l*(1 - cos(theta))
simulate:
  duration: 10.0
  dt: 0.01
trim:
  zero: [theta_dot]
  free: [torque_limit]
