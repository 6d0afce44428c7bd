# expect: 6:6: `010` is the number 8 in YAML 1.1 (octal) but the number 10 in YAML 1.2
# hint: write `10` or `8`, the number you mean
mechc: 1
name: pendulum
parameters:
  m: 010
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
  duration: 10.0
  dt: 0.01
  constraint_projection: false
