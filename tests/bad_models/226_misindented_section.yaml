# expect: 19:2: invalid YAML: the indentation of this line (1 space) matches no level above it
# hint: indent it by 0 spaces like `forces:` (line 17) or by 2 spaces like `theta:` (line 18)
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
# one space too many before `simulate`: YAML cannot tell which section it belongs to

forces:
  theta: -c*theta_dot
 simulate:
  duration: 10.0
  dt: 0.01
