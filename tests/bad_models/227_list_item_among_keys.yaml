# expect: 21:3: invalid YAML: a list item `-` cannot stand among the keys of a mapping
# hint: put the list under a key of its own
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
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot
simulate:
  duration: 1.0
  dt: 0.01
  # a stop condition without `stop_when:` above it
  - {name: swung, expression: theta - 3}
