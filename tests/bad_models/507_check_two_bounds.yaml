# expect: 23:7: check `energy` has 2 bounds (`below`, `above`); it needs exactly one
# stage: check
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*theta_dot**2
  potential: m*g*l*(1 - cos(theta))
outputs:
  bob_x: l*sin(theta)
simulate:
  duration: 1.0
  dt: 0.01
  stop_when:
    - {name: swung_back, expression: theta, direction: falling}
checks:
  expect:
    - {name: energy, quantity: E, reduction: drift, below: 1.0e-8, above: 0}
