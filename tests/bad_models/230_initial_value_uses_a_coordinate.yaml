# expect: 11:25: `initial` of coordinate `phi` may use only parameters and the constants `pi` and `e`, not the coordinate `theta`
# hint: initial values are computed from the parameters before the run starts
mechc: 1
name: two_pendulums
parameters:
  m: 1.0
  g: 9.81
  l: 1.0
coordinates:
  theta: {initial: pi/4, unit: rad}
  phi: {initial: pi/2 - theta, unit: rad}
lagrangian:
  kinetic: 0.5*m*l**2*(theta_dot**2 + phi_dot**2)
  potential: m*g*l*(2 - cos(theta) - cos(phi))
simulate:
  duration: 10.0
  dt: 0.01
