# expect: 18:21: strings are not allowed in expressions
# hint: an expression is arithmetic on numbers and declared names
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
outputs:
  bob_x: __import__('os').system('rm -rf ~')
simulate:
  duration: 10.0
  dt: 0.01
