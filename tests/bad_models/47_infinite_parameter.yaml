# expect: 9:6: must be a finite number
# hint: use a finite value such as `1.0e300`
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: .inf
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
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
